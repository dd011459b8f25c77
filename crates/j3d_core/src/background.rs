//! `Background` (the colour the canvas is cleared to) and `BoundingLeaf` (a region that
//! moves with its own place in the graph).

use crate::bounds::Bounds;
use crate::component::check_color;
use crate::error::Result;
use crate::node::{BackgroundData, Node, NodeKind, check_cap_state, node_handle};
use crate::vecmath::Color3f;

node_handle!(
    /// `javax.media.j3d.Background`. It is used only while its application region contains
    /// the viewer; the default region is `None`, so a Background without
    /// `set_application_bounds` is never used and the canvas stays black.
    Background
);

/// The fields of a [`Background`].
#[derive(Clone, Debug)]
pub struct BackgroundValues {
    /// The clear colour.
    pub color: Color3f,
    /// The image drawn over the colour, if any.
    pub image: Option<crate::texture::ImageComponent2D>,
    /// How the image is fitted to the canvas (default SCALE_NONE).
    pub image_scale_mode: i32,
    /// The application region in local coordinates.
    pub application_bounds: Option<Bounds>,
    /// The application bounding leaf (overrides the bounds when set).
    pub application_bounding_leaf: Option<BoundingLeaf>,
}

impl Default for Background {
    fn default() -> Self {
        Self::new()
    }
}

impl Background {
    /// `ALLOW_APPLICATION_BOUNDS_WRITE`.
    pub const ALLOW_APPLICATION_BOUNDS_WRITE: u32 = 13;
    /// `ALLOW_COLOR_WRITE`.
    pub const ALLOW_COLOR_WRITE: u32 = 17;

    /// `new Background()`: black.
    pub fn new() -> Self {
        Background(Node::create(
            "Background",
            NodeKind::Background(BackgroundData {
                color: Color3f::ZERO,
                image: None,
                image_scale_mode: Self::SCALE_NONE,
                application_bounds: None,
                application_leaf: None,
            }),
            (1 << 12) | (1 << 14) | (1 << 16) | (1 << 18) | (1 << 20),
        ))
    }

    /// `SCALE_NONE` (the default): the image at its own size, top-left aligned, cropped.
    pub const SCALE_NONE: i32 = 0;
    /// `SCALE_FIT_MIN`: scaled uniformly to fit inside the canvas, top-left aligned.
    pub const SCALE_FIT_MIN: i32 = 1;
    /// `SCALE_FIT_MAX`: scaled uniformly to cover the canvas, top-left aligned, cropped.
    pub const SCALE_FIT_MAX: i32 = 2;
    /// `SCALE_FIT_ALL`: stretched to the canvas.
    pub const SCALE_FIT_ALL: i32 = 3;
    /// `SCALE_REPEAT`: tiled at its own size from the top-left corner.
    pub const SCALE_REPEAT: i32 = 4;
    /// `SCALE_NONE_CENTER`: at its own size, centred.
    pub const SCALE_NONE_CENTER: i32 = 5;
    /// `ALLOW_IMAGE_WRITE`.
    pub const ALLOW_IMAGE_WRITE: u32 = 15;
    /// `ALLOW_IMAGE_SCALE_MODE_WRITE`.
    pub const ALLOW_IMAGE_SCALE_MODE_WRITE: u32 = 21;

    /// `new Background(ImageComponent2D image)`: the image over black.
    pub fn with_image(image: &crate::texture::ImageComponent2D) -> Self {
        let b = Self::new();
        if let NodeKind::Background(d) = &mut b.0.0.state.write().kind {
            d.image = Some(image.clone());
        }
        b
    }

    /// `setImage(ImageComponent2D)`.
    pub fn set_image(&self, image: Option<&crate::texture::ImageComponent2D>) -> Result<()> {
        let image = image.cloned();
        self.update(Self::ALLOW_IMAGE_WRITE, "setImage", |b| b.image = image)
    }

    /// `setImageScaleMode(int)`: SCALE_NONE … SCALE_NONE_CENTER.
    pub fn set_image_scale_mode(&self, mode: i32) -> Result<()> {
        if !(0..=5).contains(&mode) {
            return Err(crate::J3dError::IllegalArgument(format!(
                "image scale mode {mode} is not in 0..5"
            )));
        }
        self.update(
            Self::ALLOW_IMAGE_SCALE_MODE_WRITE,
            "setImageScaleMode",
            |b| b.image_scale_mode = mode,
        )
    }

    /// `new Background(Color3f)`.
    pub fn with_color(c: Color3f) -> Result<Self> {
        let b = Self::new();
        b.set_color(c)?;
        Ok(b)
    }

    fn update(&self, bit: u32, method: &str, f: impl FnOnce(&mut BackgroundData)) -> Result<()> {
        let mut s = self.0.0.state.write();
        check_cap_state(&s, "Background", bit, method)?;
        if let NodeKind::Background(b) = &mut s.kind {
            f(b);
        }
        Ok(())
    }

    /// `setColor(Color3f)`.
    pub fn set_color(&self, c: Color3f) -> Result<()> {
        let c = check_color(c, "background colour")?;
        self.update(Self::ALLOW_COLOR_WRITE, "setColor", |b| b.color = c)
    }

    /// `setApplicationBounds(Bounds)`.
    pub fn set_application_bounds(&self, bounds: impl Into<Option<Bounds>>) -> Result<()> {
        let bounds = bounds.into();
        self.update(
            Self::ALLOW_APPLICATION_BOUNDS_WRITE,
            "setApplicationBounds",
            |b| b.application_bounds = bounds,
        )
    }

    /// `setApplicationBoundingLeaf(BoundingLeaf)`.
    pub fn set_application_bounding_leaf(&self, leaf: Option<&BoundingLeaf>) -> Result<()> {
        let leaf = leaf.map(|l| l.0.clone());
        self.update(
            Self::ALLOW_APPLICATION_BOUNDS_WRITE,
            "setApplicationBoundingLeaf",
            |b| b.application_leaf = leaf,
        )
    }

    /// The fields, without a capability check (for renderers).
    pub fn values(&self) -> BackgroundValues {
        match &self.0.0.state.read().kind {
            NodeKind::Background(b) => BackgroundValues {
                color: b.color,
                image: b.image.clone(),
                image_scale_mode: b.image_scale_mode,
                application_bounds: b.application_bounds.clone(),
                application_bounding_leaf: b.application_leaf.clone().map(BoundingLeaf),
            },
            _ => unreachable!("a Background handle always holds a background"),
        }
    }
}

node_handle!(
    /// `javax.media.j3d.BoundingLeaf`: a region given in the leaf's own local coordinates,
    /// which lights, backgrounds and behaviours can use instead of their own bounds.
    BoundingLeaf
);

impl BoundingLeaf {
    /// `new BoundingLeaf(Bounds region)`.
    pub fn new(region: impl Into<Option<Bounds>>) -> Self {
        BoundingLeaf(Node::create(
            "BoundingLeaf",
            NodeKind::BoundingLeaf(region.into()),
            1 << 12,
        ))
    }

    /// `setRegion(Bounds)`.
    pub fn set_region(&self, region: impl Into<Option<Bounds>>) -> Result<()> {
        let region = region.into();
        let mut s = self.0.0.state.write();
        check_cap_state(&s, "BoundingLeaf", 13, "setRegion")?;
        s.kind = NodeKind::BoundingLeaf(region);
        Ok(())
    }

    /// The region in the leaf's local coordinates.
    pub fn region(&self) -> Option<Bounds> {
        match &self.0.0.state.read().kind {
            NodeKind::BoundingLeaf(r) => r.clone(),
            _ => None,
        }
    }

    /// The region moved to virtual-world coordinates by the leaf's place in the graph.
    pub fn vworld_region(&self) -> Option<Bounds> {
        let r = self.region()?;
        let m = self.0.get_local_to_vworld().ok()?;
        Some(r.transform(&m))
    }
}
