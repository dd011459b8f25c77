//! Textures, `TextureAttributes` (with COMBINE) and `TexCoordGeneration`.

use super::Step;
use serde::Deserialize;

/// A texture: one image file (a Texture2D, as `new TextureLoader(file, format,
/// flags).getTexture()` makes it) or six (a TextureCubeMap), and the texture's modes.
#[derive(Debug, Deserialize)]
#[serde(rename = "Texture", deny_unknown_fields)]
pub struct TextureDesc {
    /// The PNG or JPEG file of a Texture2D, relative to the scene file.
    #[serde(default)]
    pub file: Option<String>,
    /// Instead of `file`: the six square faces of a TextureCubeMap, in the order
    /// POSITIVE_X, NEGATIVE_X, POSITIVE_Y, NEGATIVE_Y, POSITIVE_Z, NEGATIVE_Z (exactly six).
    #[serde(default)]
    pub cube_faces: Option<Vec<String>>,
    /// TextureLoader's format string: "RGB", "RGBA", "LUMINANCE", "ALPHA", "LUM8_ALPHA8", …
    /// (by the image when absent: RGBA if it has alpha, else RGB).
    #[serde(default)]
    pub format: Option<String>,
    /// TextureLoader's GENERATE_MIPMAP flag (a single file only).
    #[serde(default)]
    pub generate_mipmap: bool,
    /// TextureLoader's Y_UP flag: the image's first row is t = 0.
    #[serde(default)]
    pub y_up: bool,
    /// `setBoundaryModeS` (WRAP).
    #[serde(default = "wrap")]
    pub boundary_mode_s: BoundaryModeDesc,
    /// `setBoundaryModeT` (WRAP).
    #[serde(default = "wrap")]
    pub boundary_mode_t: BoundaryModeDesc,
    /// `setBoundaryColor` (transparent black).
    #[serde(default)]
    pub boundary_color: Option<(f32, f32, f32, f32)>,
    /// `setMinFilter`. When absent, the texture keeps what it was made with:
    /// BASE_LEVEL_LINEAR from getTexture, BASE_LEVEL_POINT for a cube map.
    #[serde(default)]
    pub min_filter: Option<FilterDesc>,
    /// `setMagFilter` (the same defaults).
    #[serde(default)]
    pub mag_filter: Option<FilterDesc>,
}

fn wrap() -> BoundaryModeDesc {
    BoundaryModeDesc::WRAP
}

/// Texture boundary modes.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "boundary mode")]
pub enum BoundaryModeDesc {
    /// Repeat.
    WRAP,
    /// OpenGL's GL_CLAMP (the boundary colour blends in under linear filtering).
    CLAMP,
    /// Clamp to the edge texels.
    CLAMP_TO_EDGE,
    /// Clamp to the boundary colour.
    CLAMP_TO_BOUNDARY,
}

/// Texture filters.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "filter")]
pub enum FilterDesc {
    /// Nearest texel (Java's FASTEST picks it too).
    FASTEST,
    /// Bilinear (Java's NICEST picks it too).
    NICEST,
    /// Nearest texel of the base level.
    BASE_LEVEL_POINT,
    /// Bilinear on the base level.
    BASE_LEVEL_LINEAR,
    /// The nearest texel of the nearest mipmap level.
    MULTI_LEVEL_POINT,
    /// Bilinear in the two nearest mipmap levels, mixed.
    MULTI_LEVEL_LINEAR,
}

/// `TextureAttributes` modes.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "texture mode")]
pub enum TextureModeDesc {
    /// Texel × colour.
    MODULATE,
    /// The texel over the colour by its alpha.
    DECAL,
    /// Towards the blend colour.
    BLEND,
    /// The texel alone.
    REPLACE,
    /// What `combine` says.
    COMBINE,
}

/// `TextureAttributes`.
#[derive(Debug, Deserialize)]
#[serde(rename = "TextureAttributes", deny_unknown_fields)]
pub struct TextureAttributesDesc {
    /// The mode.
    pub texture_mode: TextureModeDesc,
    /// `setTextureBlendColor` (transparent black): BLEND's colour, COMBINE's constant.
    #[serde(default)]
    pub blend_color: Option<(f32, f32, f32, f32)>,
    /// `setTextureTransform`, as steps (identity when empty).
    #[serde(default)]
    pub transform: Vec<Step>,
    /// The COMBINE settings (Java's defaults when absent).
    #[serde(default)]
    pub combine: Option<CombineDesc>,
}

/// COMBINE: for the colour and for the alpha, an operation on up to three arguments.
#[derive(Debug, Deserialize)]
#[serde(rename = "combine", deny_unknown_fields)]
pub struct CombineDesc {
    /// `setCombineRgbMode` (COMBINE_MODULATE).
    #[serde(default = "modulate")]
    pub rgb_mode: CombineModeDesc,
    /// `setCombineAlphaMode` (COMBINE_MODULATE).
    #[serde(default = "modulate")]
    pub alpha_mode: CombineModeDesc,
    /// `setCombineRgbSource` 0, 1, 2: three entries (texture, previous unit, constant colour).
    #[serde(default = "sources")]
    pub rgb_source: Vec<CombineSourceDesc>,
    /// `setCombineAlphaSource` 0, 1, 2: three entries (the same).
    #[serde(default = "sources")]
    pub alpha_source: Vec<CombineSourceDesc>,
    /// `setCombineRgbFunction` 0, 1, 2: three entries (COMBINE_SRC_COLOR each).
    #[serde(default = "src_color")]
    pub rgb_function: Vec<CombineFunctionDesc>,
    /// `setCombineAlphaFunction` 0, 1, 2: three entries (COMBINE_SRC_ALPHA each).
    #[serde(default = "src_alpha")]
    pub alpha_function: Vec<CombineFunctionDesc>,
    /// `setCombineRgbScale`: 1, 2 or 4 (1).
    #[serde(default = "scale_one")]
    pub rgb_scale: i32,
    /// `setCombineAlphaScale`: 1, 2 or 4 (1).
    #[serde(default = "scale_one")]
    pub alpha_scale: i32,
}

fn modulate() -> CombineModeDesc {
    CombineModeDesc::COMBINE_MODULATE
}

fn sources() -> Vec<CombineSourceDesc> {
    vec![
        CombineSourceDesc::COMBINE_TEXTURE_COLOR,
        CombineSourceDesc::COMBINE_PREVIOUS_TEXTURE_UNIT_STATE,
        CombineSourceDesc::COMBINE_CONSTANT_COLOR,
    ]
}

fn src_color() -> Vec<CombineFunctionDesc> {
    vec![CombineFunctionDesc::COMBINE_SRC_COLOR; 3]
}

fn src_alpha() -> Vec<CombineFunctionDesc> {
    vec![CombineFunctionDesc::COMBINE_SRC_ALPHA; 3]
}

fn scale_one() -> i32 {
    1
}

/// COMBINE operations.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "COMBINE mode")]
pub enum CombineModeDesc {
    /// Argument 0.
    COMBINE_REPLACE,
    /// 0 × 1.
    COMBINE_MODULATE,
    /// 0 + 1.
    COMBINE_ADD,
    /// 0 + 1 − ½.
    COMBINE_ADD_SIGNED,
    /// 0 − 1.
    COMBINE_SUBTRACT,
    /// 0 × 2 + 1 × (1 − 2).
    COMBINE_INTERPOLATE,
    /// 4 (0 − ½)·(1 − ½).
    COMBINE_DOT3,
}

/// COMBINE argument sources.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "COMBINE source")]
pub enum CombineSourceDesc {
    /// The fragment's colour.
    COMBINE_OBJECT_COLOR,
    /// The texel.
    COMBINE_TEXTURE_COLOR,
    /// The blend colour.
    COMBINE_CONSTANT_COLOR,
    /// The previous texture unit (the fragment, with one unit).
    COMBINE_PREVIOUS_TEXTURE_UNIT_STATE,
}

/// COMBINE argument functions.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "COMBINE function")]
pub enum CombineFunctionDesc {
    /// The colour.
    COMBINE_SRC_COLOR,
    /// One minus the colour.
    COMBINE_ONE_MINUS_SRC_COLOR,
    /// The alpha.
    COMBINE_SRC_ALPHA,
    /// One minus the alpha.
    COMBINE_ONE_MINUS_SRC_ALPHA,
}

/// `TexCoordGeneration(mode, format, planeS, planeT, planeR, planeQ)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "TexCoordGeneration", deny_unknown_fields)]
pub struct TexCoordGenerationDesc {
    /// OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, NORMAL_MAP or REFLECTION_MAP.
    pub gen_mode: GenModeDesc,
    /// How many coordinates: TEXTURE_COORDINATE_2 (default), _3 (for cube maps) or _4.
    #[serde(default = "two_coordinates")]
    pub format: CoordinatesDesc,
    /// The s plane (1, 0, 0, 0).
    #[serde(default = "plane_s")]
    pub plane_s: (f32, f32, f32, f32),
    /// The t plane (0, 1, 0, 0).
    #[serde(default = "plane_t")]
    pub plane_t: (f32, f32, f32, f32),
    /// The r plane (0, 0, 0, 0).
    #[serde(default)]
    pub plane_r: (f32, f32, f32, f32),
    /// The q plane (0, 0, 0, 0).
    #[serde(default)]
    pub plane_q: (f32, f32, f32, f32),
}

fn two_coordinates() -> CoordinatesDesc {
    CoordinatesDesc::TEXTURE_COORDINATE_2
}

/// How many texture coordinates are generated.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "texture coordinate format")]
pub enum CoordinatesDesc {
    /// s, t.
    TEXTURE_COORDINATE_2,
    /// s, t, r.
    TEXTURE_COORDINATE_3,
    /// s, t, r, q.
    TEXTURE_COORDINATE_4,
}

fn plane_s() -> (f32, f32, f32, f32) {
    (1.0, 0.0, 0.0, 0.0)
}

fn plane_t() -> (f32, f32, f32, f32) {
    (0.0, 1.0, 0.0, 0.0)
}

/// Texture coordinate generation modes.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "generation mode")]
pub enum GenModeDesc {
    /// From object coordinates.
    OBJECT_LINEAR,
    /// From eye coordinates.
    EYE_LINEAR,
    /// Sphere map.
    SPHERE_MAP,
    /// The eye-space normal (for cube maps).
    NORMAL_MAP,
    /// The eye-space reflection vector (for cube maps).
    REFLECTION_MAP,
}
