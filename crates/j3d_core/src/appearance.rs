//! `javax.media.j3d.Appearance`: the bundle of node components a Shape3D is drawn with.
//! Each component has its module, named for its Java class: [`crate::material`],
//! [`crate::coloring_attributes`], [`crate::polygon_attributes`],
//! [`crate::rendering_attributes`], [`crate::transparency_attributes`],
//! [`crate::line_attributes`], [`crate::point_attributes`], and the texture's in
//! [`crate::texture`] and [`crate::tex_coord_generation`].
//!
//! Every component is a shared handle: two shapes given the same `Material` see the same
//! changes, as in Java. Getters and setters check the capability bits once the component is
//! live or compiled. `values()` returns a plain copy of the fields for the renderer.

use crate::coloring_attributes::ColoringAttributes;
use crate::component::{Component, bits, component_capabilities};
use crate::error::Result;
use crate::line_attributes::LineAttributes;
use crate::material::Material;
use crate::point_attributes::PointAttributes;
use crate::polygon_attributes::PolygonAttributes;
use crate::rendering_attributes::RenderingAttributes;
use crate::transparency_attributes::TransparencyAttributes;

/// The components of an [`Appearance`]; `None` means "that component's defaults".
#[derive(Clone, Default)]
pub struct AppearanceValues {
    /// The material; `None` switches lighting off.
    pub material: Option<Material>,
    /// Unlit colour and shade model.
    pub coloring_attributes: Option<ColoringAttributes>,
    /// Cull face and polygon mode.
    pub polygon_attributes: Option<PolygonAttributes>,
    /// Depth and vertex-colour switches.
    pub rendering_attributes: Option<RenderingAttributes>,
    /// Transparency mode and value.
    pub transparency_attributes: Option<TransparencyAttributes>,
    /// The texture.
    pub texture: Option<crate::texture::Texture>,
    /// How the texture combines with the colour (REPLACE when `None`).
    pub texture_attributes: Option<crate::texture::TextureAttributes>,
    /// Texture coordinates computed from positions.
    pub tex_coord_generation: Option<crate::tex_coord_generation::TexCoordGeneration>,
    /// Bump or normal map (our extension).
    pub bump_map: Option<crate::texture::BumpMap>,
    /// Line width.
    pub line_attributes: Option<LineAttributes>,
    /// Point size.
    pub point_attributes: Option<PointAttributes>,
    /// Reflectivity, transmissivity and index of refraction for the ray tracer (our
    /// extension; the rasterizer ignores it).
    pub optical_attributes: Option<crate::optical_attributes::OpticalAttributes>,
}

/// `javax.media.j3d.Appearance`: the bundle of node components a Shape3D is drawn with.
#[derive(Clone)]
pub struct Appearance(pub(crate) Component<AppearanceValues>);
component_capabilities!(Appearance);

impl Default for Appearance {
    fn default() -> Self {
        Self::new()
    }
}

macro_rules! appearance_slot {
    ($set:ident, $get:ident, $field:ident, $ty:ty, $read:expr, $write:expr, $jset:literal, $jget:literal) => {
        #[doc = concat!("`", $jset, "`: installs (or with `None` removes) the component.")]
        pub fn $set(&self, c: impl Into<Option<$ty>>) -> Result<()> {
            let c = c.into();
            let mut v = self.0.write_checked($write, $jset)?;
            // The live users of this appearance now use the new component instead of the old.
            let users = self.0.live_count();
            if let Some(old) = &v.$field {
                old.0.adjust_live(users, false);
            }
            if let Some(new) = &c {
                new.0.adjust_live(users, true);
            }
            v.$field = c;
            Ok(())
        }
        #[doc = concat!("`", $jget, "`.")]
        pub fn $get(&self) -> Result<Option<$ty>> {
            Ok(self.0.read_checked($read, $jget)?.$field.clone())
        }
    };
}

impl Appearance {
    /// `ALLOW_MATERIAL_READ`.
    pub const ALLOW_MATERIAL_READ: u32 = 0;
    /// `ALLOW_MATERIAL_WRITE`.
    pub const ALLOW_MATERIAL_WRITE: u32 = 1;
    /// `ALLOW_COLORING_ATTRIBUTES_READ`.
    pub const ALLOW_COLORING_ATTRIBUTES_READ: u32 = 8;
    /// `ALLOW_COLORING_ATTRIBUTES_WRITE`.
    pub const ALLOW_COLORING_ATTRIBUTES_WRITE: u32 = 9;
    /// `ALLOW_TRANSPARENCY_ATTRIBUTES_READ`.
    pub const ALLOW_TRANSPARENCY_ATTRIBUTES_READ: u32 = 10;
    /// `ALLOW_TRANSPARENCY_ATTRIBUTES_WRITE`.
    pub const ALLOW_TRANSPARENCY_ATTRIBUTES_WRITE: u32 = 11;
    /// `ALLOW_RENDERING_ATTRIBUTES_READ`.
    pub const ALLOW_RENDERING_ATTRIBUTES_READ: u32 = 12;
    /// `ALLOW_RENDERING_ATTRIBUTES_WRITE`.
    pub const ALLOW_RENDERING_ATTRIBUTES_WRITE: u32 = 13;
    /// `ALLOW_POLYGON_ATTRIBUTES_READ`.
    pub const ALLOW_POLYGON_ATTRIBUTES_READ: u32 = 14;
    /// `ALLOW_POLYGON_ATTRIBUTES_WRITE`.
    pub const ALLOW_POLYGON_ATTRIBUTES_WRITE: u32 = 15;
    /// `ALLOW_OPTICAL_ATTRIBUTES_READ` (our extension).
    pub const ALLOW_OPTICAL_ATTRIBUTES_READ: u32 = 22;
    /// `ALLOW_OPTICAL_ATTRIBUTES_WRITE` (our extension).
    pub const ALLOW_OPTICAL_ATTRIBUTES_WRITE: u32 = 23;

    /// `new Appearance()`: every component null.
    pub fn new() -> Self {
        Self(Component::new(
            "Appearance",
            AppearanceValues::default(),
            bits(&[0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22]),
        ))
    }

    /// The components, without a capability check (for renderers).
    pub fn values(&self) -> AppearanceValues {
        self.0.read().clone()
    }

    appearance_slot!(
        set_material,
        get_material,
        material,
        Material,
        0,
        1,
        "setMaterial",
        "getMaterial"
    );
    appearance_slot!(
        set_line_attributes,
        get_line_attributes,
        line_attributes,
        LineAttributes,
        16,
        17,
        "setLineAttributes",
        "getLineAttributes"
    );
    appearance_slot!(
        set_point_attributes,
        get_point_attributes,
        point_attributes,
        PointAttributes,
        18,
        19,
        "setPointAttributes",
        "getPointAttributes"
    );
    appearance_slot!(
        set_coloring_attributes,
        get_coloring_attributes,
        coloring_attributes,
        ColoringAttributes,
        8,
        9,
        "setColoringAttributes",
        "getColoringAttributes"
    );
    appearance_slot!(
        set_transparency_attributes,
        get_transparency_attributes,
        transparency_attributes,
        TransparencyAttributes,
        10,
        11,
        "setTransparencyAttributes",
        "getTransparencyAttributes"
    );
    appearance_slot!(
        set_rendering_attributes,
        get_rendering_attributes,
        rendering_attributes,
        RenderingAttributes,
        12,
        13,
        "setRenderingAttributes",
        "getRenderingAttributes"
    );
    appearance_slot!(
        set_polygon_attributes,
        get_polygon_attributes,
        polygon_attributes,
        PolygonAttributes,
        14,
        15,
        "setPolygonAttributes",
        "getPolygonAttributes"
    );

    appearance_slot!(
        set_texture,
        get_texture,
        texture,
        crate::texture::Texture,
        2,
        3,
        "setTexture",
        "getTexture"
    );
    appearance_slot!(
        set_texture_attributes,
        get_texture_attributes,
        texture_attributes,
        crate::texture::TextureAttributes,
        6,
        7,
        "setTextureAttributes",
        "getTextureAttributes"
    );
    appearance_slot!(
        set_tex_coord_generation,
        get_tex_coord_generation,
        tex_coord_generation,
        crate::tex_coord_generation::TexCoordGeneration,
        4,
        5,
        "setTexCoordGeneration",
        "getTexCoordGeneration"
    );

    appearance_slot!(
        set_bump_map,
        get_bump_map,
        bump_map,
        crate::texture::BumpMap,
        2,
        3,
        "setBumpMap",
        "getBumpMap"
    );

    appearance_slot!(
        set_optical_attributes,
        get_optical_attributes,
        optical_attributes,
        crate::optical_attributes::OpticalAttributes,
        22,
        23,
        "setOpticalAttributes",
        "getOpticalAttributes"
    );

    /// Applies `mark` to the appearance and to every component it holds.
    pub(crate) fn mark(&self, mark: crate::node::Mark) {
        mark.apply(&self.0);
        let v = self.0.read();
        if let Some(c) = &v.material {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.coloring_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.polygon_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.rendering_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.transparency_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.texture {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.texture_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.tex_coord_generation {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.bump_map {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.line_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.point_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.optical_attributes {
            mark.apply(&c.0)
        }
    }
}
