//! `Appearance` and its node components, textures apart.

use super::{Located, TexCoordGenerationDesc, TextureAttributesDesc, TextureDesc, Triple, one};
use serde::Deserialize;

/// `Appearance` and its node components.
#[derive(Debug, Default, Deserialize)]
#[serde(rename = "Appearance", deny_unknown_fields, default)]
pub struct AppearanceDesc {
    /// `Material` (lighting on).
    pub material: Option<MaterialDesc>,
    /// `ColoringAttributes`.
    pub coloring_attributes: Option<ColoringDesc>,
    /// `TransparencyAttributes`.
    pub transparency_attributes: Option<TransparencyDesc>,
    /// `PolygonAttributes`.
    pub polygon_attributes: Option<PolygonDesc>,
    /// `RenderingAttributes`.
    pub rendering_attributes: Option<RenderingDesc>,
    /// A `Texture2D` loaded by TextureLoader from an image file, or a `TextureCubeMap` of
    /// six (relative to the scene file).
    pub texture: Option<Located<TextureDesc>>,
    /// `TextureAttributes`.
    pub texture_attributes: Option<Located<TextureAttributesDesc>>,
    /// `TexCoordGeneration`.
    pub tex_coord_generation: Option<TexCoordGenerationDesc>,
    /// `LineAttributes`.
    pub line_attributes: Option<LineAttributesDesc>,
    /// `PointAttributes`.
    pub point_attributes: Option<PointAttributesDesc>,
    /// `OpticalAttributes` (our extension, for the ray tracer).
    pub optical_attributes: Option<OpticalAttributesDesc>,
}

/// `OpticalAttributes(reflectivity, transmissivity, indexOfRefraction)` and the Fresnel
/// switch, for the ray tracer; the defaults show the local colour only.
#[derive(Debug, Deserialize)]
#[serde(rename = "OpticalAttributes", deny_unknown_fields, default)]
pub struct OpticalAttributesDesc {
    /// `k_r` in [0, 1] (0).
    pub reflectivity: f32,
    /// `k_t` in [0, 1] (0).
    pub transmissivity: f32,
    /// The index of refraction in [1, 10] (1).
    pub index_of_refraction: f32,
    /// Schlick's Fresnel weighting (false).
    pub fresnel: bool,
}

impl Default for OpticalAttributesDesc {
    fn default() -> OpticalAttributesDesc {
        OpticalAttributesDesc {
            reflectivity: 0.0,
            transmissivity: 0.0,
            index_of_refraction: 1.0,
            fresnel: false,
        }
    }
}

/// `LineAttributes(lineWidth, …)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "LineAttributes", deny_unknown_fields)]
pub struct LineAttributesDesc {
    /// Width in pixels (1).
    #[serde(default = "one")]
    pub line_width: f32,
}

/// `PointAttributes(pointSize, …)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "PointAttributes", deny_unknown_fields)]
pub struct PointAttributesDesc {
    /// Size in pixels (1).
    #[serde(default = "one")]
    pub point_size: f32,
}

/// `Material`, with Java's defaults.
#[derive(Debug, Deserialize)]
#[serde(rename = "Material", deny_unknown_fields, default)]
pub struct MaterialDesc {
    /// Ka (0.2, 0.2, 0.2).
    pub ambient_color: Triple,
    /// Ke (0, 0, 0).
    pub emissive_color: Triple,
    /// Kd (1, 1, 1).
    pub diffuse_color: Triple,
    /// Ks (1, 1, 1).
    pub specular_color: Triple,
    /// Shininess (64), clamped to [1, 128] as Java does.
    pub shininess: f32,
    /// Lighting on (true).
    pub lighting_enable: bool,
}

impl Default for MaterialDesc {
    fn default() -> MaterialDesc {
        MaterialDesc {
            ambient_color: (0.2, 0.2, 0.2),
            emissive_color: (0.0, 0.0, 0.0),
            diffuse_color: (1.0, 1.0, 1.0),
            specular_color: (1.0, 1.0, 1.0),
            shininess: 64.0,
            lighting_enable: true,
        }
    }
}

/// `ColoringAttributes(color, shadeModel)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "ColoringAttributes", deny_unknown_fields, default)]
pub struct ColoringDesc {
    /// The colour of unlit shapes (white).
    pub color: Triple,
    /// SHADE_GOURAUD (default), SHADE_FLAT, FASTEST, NICEST, or our SHADE_PHONG.
    pub shade_model: ShadeModelDesc,
}

impl Default for ColoringDesc {
    fn default() -> ColoringDesc {
        ColoringDesc {
            color: (1.0, 1.0, 1.0),
            shade_model: ShadeModelDesc::SHADE_GOURAUD,
        }
    }
}

/// `ColoringAttributes` shade models.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "shade model")]
pub enum ShadeModelDesc {
    /// FASTEST.
    FASTEST,
    /// NICEST.
    NICEST,
    /// SHADE_FLAT.
    SHADE_FLAT,
    /// SHADE_GOURAUD.
    SHADE_GOURAUD,
    /// Per-pixel lighting (our addition).
    SHADE_PHONG,
}

/// `TransparencyAttributes(mode, transparency)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "TransparencyAttributes", deny_unknown_fields)]
pub struct TransparencyDesc {
    /// The mode.
    pub transparency_mode: TransparencyModeDesc,
    /// 0 opaque … 1 invisible.
    pub transparency: f32,
}

/// Transparency modes.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "transparency mode")]
pub enum TransparencyModeDesc {
    /// FASTEST.
    FASTEST,
    /// NICEST.
    NICEST,
    /// SCREEN_DOOR.
    SCREEN_DOOR,
    /// BLENDED.
    BLENDED,
    /// NONE.
    NONE,
}

/// `PolygonAttributes`.
#[derive(Debug, Deserialize)]
#[serde(rename = "PolygonAttributes", deny_unknown_fields, default)]
pub struct PolygonDesc {
    /// POLYGON_FILL (default), POLYGON_LINE or POLYGON_POINT.
    pub polygon_mode: PolygonModeDesc,
    /// CULL_BACK (default), CULL_FRONT or CULL_NONE.
    pub cull_face: CullFaceDesc,
    /// Back faces lit with the flipped normal.
    pub back_face_normal_flip: bool,
}

impl Default for PolygonDesc {
    fn default() -> PolygonDesc {
        PolygonDesc {
            polygon_mode: PolygonModeDesc::POLYGON_FILL,
            cull_face: CullFaceDesc::CULL_BACK,
            back_face_normal_flip: false,
        }
    }
}

/// Polygon modes.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "polygon mode")]
pub enum PolygonModeDesc {
    /// Points at the vertices.
    POLYGON_POINT,
    /// Edges.
    POLYGON_LINE,
    /// Filled.
    POLYGON_FILL,
}

/// Face culling.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "cull face")]
pub enum CullFaceDesc {
    /// Draw both sides.
    CULL_NONE,
    /// Cull back faces.
    CULL_BACK,
    /// Cull front faces.
    CULL_FRONT,
}

/// `RenderingAttributes`.
#[derive(Debug, Deserialize)]
#[serde(rename = "RenderingAttributes", deny_unknown_fields, default)]
pub struct RenderingDesc {
    /// The depth test (true).
    pub depth_buffer_enable: bool,
    /// Depth writes (true).
    pub depth_buffer_write_enable: bool,
    /// Ignore per-vertex colours (false).
    pub ignore_vertex_colors: bool,
    /// Drawn at all (true).
    pub visible: bool,
    /// Casts shadows (true; our extension).
    pub casts_shadows: bool,
    /// Shadows fall on it (true; our extension).
    pub receives_shadows: bool,
}

impl Default for RenderingDesc {
    fn default() -> RenderingDesc {
        RenderingDesc {
            depth_buffer_enable: true,
            depth_buffer_write_enable: true,
            ignore_vertex_colors: false,
            visible: true,
            casts_shadows: true,
            receives_shadows: true,
        }
    }
}
