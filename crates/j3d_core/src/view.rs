//! `javax.media.j3d.View` and `Screen3D`: how the virtual world is projected onto a canvas.
//!
//! Java 3D's defaults are kept: a **horizontal** field of view of π/4 across the canvas
//! width, and clip distances of 0.1 m and 10 m measured in physical metres from the eye
//! (`PHYSICAL_EYE`). Metres become virtual-world units through the physical width of the
//! screen, `W_s = pixels · 0.0254 / 90`: `d_vworld = d · 2 / W_s`. On a 1024-pixel screen
//! that puts the near plane 0.692 and the far plane 69.2 units from the eye.

use crate::bounds::{BoundingSphere, Bounds};
use crate::error::{J3dError, Result};
use crate::node::{Node, NodeKind, node_handle};
use crate::transform3d::Transform3D;
use crate::vecmath::Point3d;
use parking_lot::RwLock;
use std::sync::Arc;

/// `javax.media.j3d.Screen3D`: the physical screen the canvas is on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Screen3D {
    /// Width of the screen in pixels (default 1024, the Xvfb screen of the Java 3D references).
    pub width_px: u32,
    /// Height of the screen in pixels (default 768).
    pub height_px: u32,
    /// Dots per inch (default 90, Java 3D's `METERS_PER_PIXEL = 0.0254/90`).
    pub dpi: f64,
}

impl Default for Screen3D {
    fn default() -> Self {
        Self {
            width_px: 1024,
            height_px: 768,
            dpi: 90.0,
        }
    }
}

impl Screen3D {
    /// The physical width of the screen in metres.
    pub fn physical_width(&self) -> f64 {
        self.width_px as f64 * 0.0254 / self.dpi
    }
}

/// The fields of a [`View`].
#[derive(Clone, Debug)]
pub struct ViewValues {
    /// PARALLEL_PROJECTION or PERSPECTIVE_PROJECTION (default).
    pub projection_policy: i32,
    /// Horizontal field of view in radians (default π/4).
    pub field_of_view: f64,
    /// Front clip distance (default 0.1, in the unit of the front clip policy).
    pub front_clip_distance: f64,
    /// Back clip distance (default 10.0).
    pub back_clip_distance: f64,
    /// PHYSICAL_EYE (default) or VIRTUAL_EYE.
    pub front_clip_policy: i32,
    /// PHYSICAL_EYE (default) or VIRTUAL_EYE.
    pub back_clip_policy: i32,
    /// Local viewer for specular highlights (default false: infinite viewer).
    pub local_eye_lighting: bool,
    /// TRANSPARENCY_SORT_NONE (default) or TRANSPARENCY_SORT_GEOMETRY.
    pub transparency_sorting_policy: i32,
    /// Depth writes off for transparent shapes (default true).
    pub depth_buffer_freeze_transparent: bool,
    /// The screen whose physical width converts PHYSICAL_EYE clip distances.
    pub screen: Screen3D,
}

impl ViewValues {
    /// A clip distance of `policy` in virtual-world units (for a view platform without
    /// scale).
    fn clip_to_vworld(&self, d: f64, policy: i32) -> f64 {
        if policy == View::PHYSICAL_EYE {
            d * 2.0 / self.screen.physical_width()
        } else {
            d
        }
    }
}

/// The projection a view gives on a canvas, in virtual-world units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frustum {
    /// True for a parallel (orthographic) projection.
    pub parallel: bool,
    /// Horizontal half-extent at distance 1 (perspective: tan(fov/2)); for parallel
    /// projection the half-width of the view volume.
    pub half_width: f64,
    /// Vertical half-extent (as `half_width`, scaled by height/width).
    pub half_height: f64,
    /// Distance of the near plane from the eye.
    pub near: f64,
    /// Distance of the far plane from the eye.
    pub far: f64,
}

/// `javax.media.j3d.View`.
#[derive(Clone, Debug)]
pub struct View(Arc<RwLock<(ViewValues, Option<ViewPlatform>)>>);

impl Default for View {
    fn default() -> Self {
        Self::new()
    }
}

impl View {
    /// `PARALLEL_PROJECTION`.
    pub const PARALLEL_PROJECTION: i32 = 0;
    /// `PERSPECTIVE_PROJECTION`.
    pub const PERSPECTIVE_PROJECTION: i32 = 1;
    /// `VIRTUAL_EYE`: clip distances in virtual-world units from the eye.
    pub const VIRTUAL_EYE: i32 = 2;
    /// `PHYSICAL_EYE`: clip distances in metres from the eye (the default).
    pub const PHYSICAL_EYE: i32 = 3;
    /// `TRANSPARENCY_SORT_NONE`.
    pub const TRANSPARENCY_SORT_NONE: i32 = 0;
    /// `TRANSPARENCY_SORT_GEOMETRY`.
    pub const TRANSPARENCY_SORT_GEOMETRY: i32 = 1;

    /// `new View()` with every Java 3D default.
    pub fn new() -> Self {
        View(Arc::new(RwLock::new((
            ViewValues {
                projection_policy: Self::PERSPECTIVE_PROJECTION,
                field_of_view: std::f64::consts::FRAC_PI_4,
                front_clip_distance: 0.1,
                back_clip_distance: 10.0,
                front_clip_policy: Self::PHYSICAL_EYE,
                back_clip_policy: Self::PHYSICAL_EYE,
                local_eye_lighting: false,
                transparency_sorting_policy: Self::TRANSPARENCY_SORT_NONE,
                depth_buffer_freeze_transparent: true,
                screen: Screen3D::default(),
            },
            None,
        ))))
    }

    /// The fields.
    pub fn values(&self) -> ViewValues {
        self.0.read().0.clone()
    }

    fn set(&self, f: impl FnOnce(&mut ViewValues)) {
        f(&mut self.0.write().0);
    }

    /// Sets what `f` changes of the clip distances, their policies or the screen, unless the
    /// front clip plane would then not be nearer than the back one (Java 3D leaves that
    /// undefined: the picture is empty). The two are compared in virtual-world units, as
    /// [`View::frustum`] places them.
    fn set_clipping(&self, f: impl FnOnce(&mut ViewValues)) -> Result<()> {
        let mut guard = self.0.write();
        let mut v = guard.0.clone();
        f(&mut v);
        let (near, far) = (
            v.clip_to_vworld(v.front_clip_distance, v.front_clip_policy),
            v.clip_to_vworld(v.back_clip_distance, v.back_clip_policy),
        );
        if near >= far {
            return Err(J3dError::IllegalArgument(format!(
                "the front clip distance {} must be nearer than the back clip distance {} \
                 ({near:.3} and {far:.3} virtual-world units from the eye), or nothing is drawn; \
                 when moving both, set first the one that keeps them in this order",
                v.front_clip_distance, v.back_clip_distance
            )));
        }
        guard.0 = v;
        Ok(())
    }

    /// `setProjectionPolicy(int)`.
    pub fn set_projection_policy(&self, p: i32) -> Result<()> {
        if p != Self::PARALLEL_PROJECTION && p != Self::PERSPECTIVE_PROJECTION {
            return Err(J3dError::IllegalArgument(format!(
                "projection policy {p} is neither PARALLEL_PROJECTION nor PERSPECTIVE_PROJECTION"
            )));
        }
        self.set(|v| v.projection_policy = p);
        Ok(())
    }

    /// `setFieldOfView(double)`: the horizontal field of view, in (0, π).
    pub fn set_field_of_view(&self, fov: f64) -> Result<()> {
        if !(fov > 0.0 && fov < std::f64::consts::PI) {
            return Err(J3dError::IllegalArgument(format!(
                "field of view {fov} is not in (0, π)"
            )));
        }
        self.set(|v| v.field_of_view = fov);
        Ok(())
    }

    /// `setFrontClipDistance(double)`: must be positive and finite, and nearer than the back
    /// clip distance.
    pub fn set_front_clip_distance(&self, d: f64) -> Result<()> {
        if !(d > 0.0 && d.is_finite()) {
            return Err(J3dError::IllegalArgument(format!(
                "front clip distance {d} must be positive"
            )));
        }
        self.set_clipping(|v| v.front_clip_distance = d)
    }

    /// `setBackClipDistance(double)`: must be positive and finite, and farther than the front
    /// clip distance.
    pub fn set_back_clip_distance(&self, d: f64) -> Result<()> {
        if !(d > 0.0 && d.is_finite()) {
            return Err(J3dError::IllegalArgument(format!(
                "back clip distance {d} must be positive"
            )));
        }
        self.set_clipping(|v| v.back_clip_distance = d)
    }

    /// `setFrontClipPolicy(int)`: PHYSICAL_EYE or VIRTUAL_EYE.
    pub fn set_front_clip_policy(&self, p: i32) -> Result<()> {
        Self::check_clip_policy(p)?;
        self.set_clipping(|v| v.front_clip_policy = p)
    }

    /// `setBackClipPolicy(int)`: PHYSICAL_EYE or VIRTUAL_EYE.
    pub fn set_back_clip_policy(&self, p: i32) -> Result<()> {
        Self::check_clip_policy(p)?;
        self.set_clipping(|v| v.back_clip_policy = p)
    }

    fn check_clip_policy(p: i32) -> Result<()> {
        if p == Self::PHYSICAL_EYE || p == Self::VIRTUAL_EYE {
            Ok(())
        } else {
            Err(J3dError::IllegalArgument(format!(
                "clip policy {p}: only PHYSICAL_EYE and VIRTUAL_EYE are supported"
            )))
        }
    }

    /// `setLocalEyeLightingEnable(boolean)`.
    pub fn set_local_eye_lighting_enable(&self, on: bool) {
        self.set(|v| v.local_eye_lighting = on);
    }

    /// `setTransparencySortingPolicy(int)`.
    pub fn set_transparency_sorting_policy(&self, p: i32) -> Result<()> {
        if p != Self::TRANSPARENCY_SORT_NONE && p != Self::TRANSPARENCY_SORT_GEOMETRY {
            return Err(J3dError::IllegalArgument(format!(
                "transparency sorting policy {p} is not NONE or GEOMETRY"
            )));
        }
        self.set(|v| v.transparency_sorting_policy = p);
        Ok(())
    }

    /// `setDepthBufferFreezeTransparent(boolean)`.
    pub fn set_depth_buffer_freeze_transparent(&self, on: bool) {
        self.set(|v| v.depth_buffer_freeze_transparent = on);
    }

    /// The screen used for PHYSICAL_EYE clip distances (default: 1024 × 768 pixels at 90 dpi).
    pub fn set_screen(&self, screen: Screen3D) -> Result<()> {
        if screen.width_px == 0 || !(screen.dpi > 0.0 && screen.dpi.is_finite()) {
            return Err(J3dError::IllegalArgument(format!(
                "screen {screen:?} needs a positive width and dpi"
            )));
        }
        self.set_clipping(|v| v.screen = screen)
    }

    /// `attachViewPlatform(ViewPlatform)`.
    pub fn attach_view_platform(&self, vp: &ViewPlatform) {
        self.0.write().1 = Some(vp.clone());
    }

    /// `getViewPlatform()`.
    pub fn get_view_platform(&self) -> Option<ViewPlatform> {
        self.0.read().1.clone()
    }

    /// The attached view platform's local-to-vworld transform (the eye's frame); the
    /// identity without a view platform, or one that is not live.
    pub fn view_platform_transform(&self) -> Transform3D {
        self.get_view_platform()
            .and_then(|vp| vp.get_local_to_vworld().ok())
            .unwrap_or_default()
    }

    /// The view platform's activation sphere ([`ViewPlatform::ACTIVATION_RADIUS`] around
    /// it) in virtual-world coordinates: the Backgrounds and behaviours whose regions meet it
    /// are active.
    pub fn activation_sphere(&self) -> Bounds {
        Bounds::from(BoundingSphere::new(
            Point3d::ZERO,
            ViewPlatform::ACTIVATION_RADIUS,
        ))
        .transform(&self.view_platform_transform())
    }

    /// The projection on a `width × height` canvas, with clip distances in virtual-world units
    /// (`vp_scale` is the scale of the view platform's transform).
    pub fn frustum(&self, width: u32, height: u32, vp_scale: f64) -> Frustum {
        let v = self.values();
        let to_vworld = |d: f64, policy: i32| v.clip_to_vworld(d, policy) * vp_scale;
        let aspect = height.max(1) as f64 / width.max(1) as f64;
        let parallel = v.projection_policy == Self::PARALLEL_PROJECTION;
        // The parallel view volume spans the perspective view's extent at the image plate
        // (x in [-1, 1] for the nominal viewing transform): Java 3D's RELATIVE_TO_FIELD_OF_VIEW.
        let half_width = if parallel {
            vp_scale
        } else {
            (v.field_of_view / 2.0).tan()
        };
        Frustum {
            parallel,
            half_width,
            half_height: half_width * aspect,
            near: to_vworld(v.front_clip_distance, v.front_clip_policy),
            far: to_vworld(v.back_clip_distance, v.back_clip_policy),
        }
    }
}

node_handle!(
    /// `javax.media.j3d.ViewPlatform`: where the viewer stands; the eye is at its origin,
    /// looking down its −Z axis.
    ViewPlatform
);

impl Default for ViewPlatform {
    fn default() -> Self {
        Self::new()
    }
}

impl ViewPlatform {
    /// The activation radius (62, in view-platform coordinates): backgrounds and behaviours
    /// whose regions meet this sphere are active.
    pub const ACTIVATION_RADIUS: f64 = 62.0;

    /// `new ViewPlatform()`.
    pub fn new() -> Self {
        ViewPlatform(Node::create("ViewPlatform", NodeKind::ViewPlatform, 0))
    }
}
