//! The scene file format: one Rust type per Java 3D class, with the Java field names in
//! snake_case and Java's defaults (docs/scene-files.md is the reference). Java constants are
//! spelled as in Java (`SHADE_FLAT`, `BLENDED`, `POLYGON_LINE`).
//!
//! Each node is built through the API while the file is read (see [`crate::build`]), so a
//! value the API refuses is reported at its place in the file.

use crate::build::{BuiltAppearance, BuiltBranch, BuiltGeometry, BuiltNode};
use serde::Deserialize;

/// `(x, y, z)`: a point, vector or colour.
pub type Triple = (f32, f32, f32);

/// The whole file: `Scene(…)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "Scene", deny_unknown_fields)]
pub struct SceneDesc {
    /// The window title.
    #[serde(default)]
    pub title: String,
    /// The canvas size `j3d render` uses by default.
    #[serde(default = "default_window")]
    pub window: (u32, u32),
    /// The View and the view platform.
    #[serde(default)]
    pub view: ViewDesc,
    /// The branch graphs, added to the Locale in this order.
    pub branch_graphs: Vec<BuiltBranch>,
}

fn default_window() -> (u32, u32) {
    (700, 700)
}

/// `View` settings and where the view platform stands.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ViewDesc {
    /// Horizontal field of view in radians (π/4).
    pub field_of_view: f64,
    /// Front clip distance (0.1, PHYSICAL_EYE policy: metres).
    pub front_clip_distance: f64,
    /// Back clip distance (10).
    pub back_clip_distance: f64,
    /// PERSPECTIVE_PROJECTION or PARALLEL_PROJECTION.
    pub projection_policy: ProjectionPolicy,
    /// Local eye lighting (false: the infinite viewer).
    pub local_eye_lighting: bool,
    /// `setNominalViewingTransform()` (true), unless `view_platform_transform` is given.
    pub nominal_viewing_transform: bool,
    /// The view platform's transform, as Transform3D steps.
    pub view_platform_transform: Option<Vec<Step>>,
}

impl Default for ViewDesc {
    fn default() -> ViewDesc {
        ViewDesc {
            field_of_view: std::f64::consts::FRAC_PI_4,
            front_clip_distance: 0.1,
            back_clip_distance: 10.0,
            projection_policy: ProjectionPolicy::PERSPECTIVE_PROJECTION,
            local_eye_lighting: false,
            nominal_viewing_transform: true,
            view_platform_transform: None,
        }
    }
}

/// `View.setProjectionPolicy`.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
pub enum ProjectionPolicy {
    /// Perspective.
    PERSPECTIVE_PROJECTION,
    /// Parallel.
    PARALLEL_PROJECTION,
}

/// One step of a Transform3D. A list of steps is multiplied in order, `T = S₁·S₂·…·Sₙ`, as
/// Java's `t1.mul(t2)` does: the **last** step acts first on the children's vertices.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename = "Transform3D step")]
pub enum Step {
    /// `rotX(angle)` (radians).
    RotX(f64),
    /// `rotY(angle)`.
    RotY(f64),
    /// `rotZ(angle)`.
    RotZ(f64),
    /// `set(new Vector3d(x, y, z))`: a translation.
    Translation(f64, f64, f64),
    /// `setScale(s)`: a uniform scale.
    Scale(f64),
    /// `setScale(new Vector3d(x, y, z))`.
    ScaleXYZ(f64, f64, f64),
    /// `set(new AxisAngle4d(x, y, z, angle))`.
    AxisAngle(f64, f64, f64, f64),
    /// `lookAt(eye, center, up)` (a view matrix: its inverse places a view platform).
    LookAt {
        /// Where the eye is.
        eye: (f64, f64, f64),
        /// What it looks at.
        center: (f64, f64, f64),
        /// Up.
        up: (f64, f64, f64),
    },
    /// A whole matrix, 16 numbers row by row.
    Matrix(Vec<f64>),
}

/// `BoundingSphere`, `BoundingBox`, or a sphere reaching everywhere.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename = "bounds")]
pub enum BoundsDesc {
    /// `new BoundingSphere(center, radius)`.
    BoundingSphere {
        /// Centre.
        center: (f64, f64, f64),
        /// Radius.
        radius: f64,
    },
    /// `new BoundingBox(lower, upper)`.
    BoundingBox {
        /// Lower corner.
        lower: (f64, f64, f64),
        /// Upper corner.
        upper: (f64, f64, f64),
    },
    /// A BoundingSphere of radius Double.MAX_VALUE (the lectures' "bounds everywhere").
    Everywhere,
}

/// A node of the graph.
#[derive(Debug, Deserialize)]
#[serde(rename = "node")]
pub enum NodeDesc {
    /// `BranchGroup`.
    BranchGroup(GroupDesc),
    /// `Group`.
    Group(GroupDesc),
    /// `TransformGroup`.
    TransformGroup(TransformGroupDesc),
    /// `Switch`.
    Switch(SwitchDesc),
    /// `Shape3D`.
    Shape3D(ShapeDesc),
    /// `com.sun.j3d.utils.geometry.Sphere`.
    Sphere(SphereDesc),
    /// `com.sun.j3d.utils.geometry.Box` (half-extents).
    Box(BoxDesc),
    /// `com.sun.j3d.utils.geometry.Cylinder`.
    Cylinder(RoundDesc),
    /// `com.sun.j3d.utils.geometry.Cone`.
    Cone(RoundDesc),
    /// `com.sun.j3d.utils.geometry.ColorCube`.
    ColorCube(ColorCubeDesc),
    /// `AmbientLight`.
    AmbientLight(AmbientLightDesc),
    /// `DirectionalLight`.
    DirectionalLight(DirectionalLightDesc),
    /// `PointLight`.
    PointLight(PointLightDesc),
    /// `SpotLight`.
    SpotLight(SpotLightDesc),
    /// `Background`.
    Background(BackgroundDesc),
    /// `LinearFog`.
    LinearFog(LinearFogDesc),
    /// `ExponentialFog`.
    ExponentialFog(ExponentialFogDesc),
}

/// `Group` and `BranchGroup`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroupDesc {
    /// `setName`.
    #[serde(default)]
    pub name: Option<String>,
    /// The children.
    #[serde(default)]
    pub children: Vec<BuiltNode>,
}

/// `TransformGroup`, with the interpolators that turn it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransformGroupDesc {
    /// `setName`.
    #[serde(default)]
    pub name: Option<String>,
    /// The transform, as steps (identity when empty).
    #[serde(default)]
    pub transform: Vec<Step>,
    /// Interpolators added as children of this group, with this group as their target
    /// (the group gets ALLOW_TRANSFORM_WRITE).
    #[serde(default)]
    pub interpolators: Vec<InterpolatorDesc>,
    /// The children.
    #[serde(default)]
    pub children: Vec<BuiltNode>,
}

/// `Switch`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwitchDesc {
    /// `setName`.
    #[serde(default)]
    pub name: Option<String>,
    /// `setWhichChild`: a child index, -1 (CHILD_NONE) or -2 (CHILD_ALL).
    pub which_child: i32,
    /// The children.
    #[serde(default)]
    pub children: Vec<BuiltNode>,
}

/// `Alpha`: the ten-argument constructor, with Java's defaults (`new Alpha()`).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AlphaDesc {
    /// Loops (-1: for ever).
    pub loop_count: i32,
    /// INCREASING_ENABLE (1), DECREASING_ENABLE (2) or both (3).
    pub mode: i32,
    /// Milliseconds before the first loop.
    pub trigger_time: i64,
    /// Milliseconds of delay after the trigger.
    pub phase_delay_duration: i64,
    /// Milliseconds from 0 to 1.
    pub increasing_alpha_duration: i64,
    /// Acceleration ramp of the increasing phase.
    pub increasing_alpha_ramp_duration: i64,
    /// Milliseconds at 1.
    pub alpha_at_one_duration: i64,
    /// Milliseconds from 1 to 0.
    pub decreasing_alpha_duration: i64,
    /// Acceleration ramp of the decreasing phase.
    pub decreasing_alpha_ramp_duration: i64,
    /// Milliseconds at 0.
    pub alpha_at_zero_duration: i64,
}

impl Default for AlphaDesc {
    fn default() -> AlphaDesc {
        AlphaDesc {
            loop_count: -1,
            mode: 1,
            trigger_time: 0,
            phase_delay_duration: 0,
            increasing_alpha_duration: 1000,
            increasing_alpha_ramp_duration: 0,
            alpha_at_one_duration: 0,
            decreasing_alpha_duration: 0,
            decreasing_alpha_ramp_duration: 0,
            alpha_at_zero_duration: 0,
        }
    }
}

/// An interpolator of its TransformGroup.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename = "interpolator")]
pub enum InterpolatorDesc {
    /// `RotationInterpolator(alpha, target, axisOfTransform, minimumAngle, maximumAngle)`:
    /// about the Y axis of `axis`.
    RotationInterpolator {
        /// Its Alpha.
        alpha: AlphaDesc,
        /// `axisOfTransform` as steps (identity: about Y).
        #[serde(default)]
        axis: Vec<Step>,
        /// Radians at alpha 0.
        #[serde(default)]
        minimum_angle: f32,
        /// Radians at alpha 1 (2π).
        #[serde(default = "full_turn")]
        maximum_angle: f32,
        /// Where it is active (Java 3D never runs a behaviour without scheduling bounds).
        scheduling_bounds: BoundsDesc,
    },
    /// `PositionInterpolator`: along the X axis of `axis`.
    PositionInterpolator {
        /// Its Alpha.
        alpha: AlphaDesc,
        /// `axisOfTransform` as steps.
        #[serde(default)]
        axis: Vec<Step>,
        /// Position at alpha 0.
        #[serde(default)]
        start_position: f32,
        /// Position at alpha 1.
        #[serde(default = "one")]
        end_position: f32,
        /// Where it is active.
        scheduling_bounds: BoundsDesc,
    },
    /// `ScaleInterpolator`.
    ScaleInterpolator {
        /// Its Alpha.
        alpha: AlphaDesc,
        /// `axisOfTransform` as steps.
        #[serde(default)]
        axis: Vec<Step>,
        /// Scale at alpha 0 (0.1).
        #[serde(default = "tenth")]
        minimum_scale: f32,
        /// Scale at alpha 1.
        #[serde(default = "one")]
        maximum_scale: f32,
        /// Where it is active.
        scheduling_bounds: BoundsDesc,
    },
}

fn full_turn() -> f32 {
    std::f32::consts::TAU
}
fn one() -> f32 {
    1.0
}
fn tenth() -> f32 {
    0.1
}

/// `Shape3D(geometry, appearance)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeDesc {
    /// `setName`.
    #[serde(default)]
    pub name: Option<String>,
    /// The geometry.
    pub geometry: BuiltGeometry,
    /// The appearance (`None`: white, unlit).
    #[serde(default)]
    pub appearance: Option<BuiltAppearance>,
}

/// The geometry arrays, with their per-vertex data (their format follows from which lists
/// are given).
#[derive(Debug, Deserialize)]
#[serde(rename = "geometry")]
pub enum GeometryDesc {
    /// `TriangleArray`.
    TriangleArray(VertexData),
    /// `QuadArray`.
    QuadArray(VertexData),
    /// `LineArray`.
    LineArray(VertexData),
    /// `PointArray`.
    PointArray(VertexData),
}

/// The vertex lists of a geometry array.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VertexData {
    /// Positions.
    pub coordinates: Vec<Triple>,
    /// Normals (makes the shape lightable).
    #[serde(default)]
    pub normals: Vec<Triple>,
    /// Colours (COLOR_3).
    #[serde(default)]
    pub colors: Vec<Triple>,
    /// Texture coordinates (TEXTURE_COORDINATE_2).
    #[serde(default)]
    pub texture_coordinates: Vec<(f32, f32)>,
}

/// `Sphere(radius, flags, divisions, appearance)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SphereDesc {
    /// Radius (1).
    #[serde(default = "one")]
    pub radius: f32,
    /// Divisions (15, rounded up to a multiple of 4 as Java does).
    #[serde(default = "fifteen")]
    pub divisions: i32,
    /// GENERATE_NORMALS, GENERATE_TEXTURE_COORDS, … (GENERATE_NORMALS when empty).
    #[serde(default)]
    pub flags: Vec<PrimitiveFlag>,
    /// The appearance.
    #[serde(default)]
    pub appearance: Option<BuiltAppearance>,
}

fn fifteen() -> i32 {
    15
}

/// `Box(xdim, ydim, zdim, flags, appearance)`: half-extents.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxDesc {
    /// Half-extent along X.
    #[serde(default = "one")]
    pub xdim: f32,
    /// Half-extent along Y.
    #[serde(default = "one")]
    pub ydim: f32,
    /// Half-extent along Z.
    #[serde(default = "one")]
    pub zdim: f32,
    /// Flags (GENERATE_NORMALS when empty).
    #[serde(default)]
    pub flags: Vec<PrimitiveFlag>,
    /// The appearance.
    #[serde(default)]
    pub appearance: Option<BuiltAppearance>,
}

/// `Cylinder(radius, height, flags, appearance)` and `Cone(…)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoundDesc {
    /// Radius (1).
    #[serde(default = "one")]
    pub radius: f32,
    /// Height (2).
    #[serde(default = "two")]
    pub height: f32,
    /// Flags (GENERATE_NORMALS when empty).
    #[serde(default)]
    pub flags: Vec<PrimitiveFlag>,
    /// The appearance.
    #[serde(default)]
    pub appearance: Option<BuiltAppearance>,
}

fn two() -> f32 {
    2.0
}

/// `ColorCube(scale)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ColorCubeDesc {
    /// Half-extent (1).
    #[serde(default = "one_f64")]
    pub scale: f64,
}

fn one_f64() -> f64 {
    1.0
}
fn front_fog() -> f64 {
    0.1
}

/// The Primitive flags.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
pub enum PrimitiveFlag {
    /// Normals.
    GENERATE_NORMALS,
    /// Texture coordinates.
    GENERATE_TEXTURE_COORDS,
    /// Normals pointing inwards.
    GENERATE_NORMALS_INWARD,
    /// Texture coordinates with the image upright.
    GENERATE_TEXTURE_COORDS_Y_UP,
}

/// `Appearance` and its node components.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, default)]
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
    pub texture: Option<TextureDesc>,
    /// `TextureAttributes`.
    pub texture_attributes: Option<TextureAttributesDesc>,
    /// `TexCoordGeneration`.
    pub tex_coord_generation: Option<TexCoordGenerationDesc>,
    /// `LineAttributes`.
    pub line_attributes: Option<LineAttributesDesc>,
    /// `PointAttributes`.
    pub point_attributes: Option<PointAttributesDesc>,
}

/// `LineAttributes(lineWidth, …)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineAttributesDesc {
    /// Width in pixels (1).
    #[serde(default = "one")]
    pub line_width: f32,
}

/// `PointAttributes(pointSize, …)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointAttributesDesc {
    /// Size in pixels (1).
    #[serde(default = "one")]
    pub point_size: f32,
}

/// `Material`, with Java's defaults.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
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
#[serde(deny_unknown_fields, default)]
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
#[serde(deny_unknown_fields)]
pub struct TransparencyDesc {
    /// The mode.
    pub transparency_mode: TransparencyModeDesc,
    /// 0 opaque … 1 invisible.
    pub transparency: f32,
}

/// Transparency modes.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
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
#[serde(deny_unknown_fields, default)]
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
#[serde(deny_unknown_fields, default)]
pub struct RenderingDesc {
    /// The depth test (true).
    pub depth_buffer_enable: bool,
    /// Depth writes (true).
    pub depth_buffer_write_enable: bool,
    /// Ignore per-vertex colours (false).
    pub ignore_vertex_colors: bool,
    /// Drawn at all (true).
    pub visible: bool,
}

impl Default for RenderingDesc {
    fn default() -> RenderingDesc {
        RenderingDesc {
            depth_buffer_enable: true,
            depth_buffer_write_enable: true,
            ignore_vertex_colors: false,
            visible: true,
        }
    }
}

/// A texture: one image file (a Texture2D, as `new TextureLoader(file, format,
/// flags).getTexture()` makes it) or six (a TextureCubeMap), and the texture's modes.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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

/// `AmbientLight`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AmbientLightDesc {
    /// On (true).
    #[serde(default = "yes")]
    pub enable: bool,
    /// Colour (white).
    #[serde(default = "white")]
    pub color: Triple,
    /// Where it lights (none: it lights nothing, as in Java 3D).
    #[serde(default)]
    pub influencing_bounds: Option<BoundsDesc>,
}

fn yes() -> bool {
    true
}
fn white() -> Triple {
    (1.0, 1.0, 1.0)
}
fn down_z() -> Triple {
    (0.0, 0.0, -1.0)
}
fn no_attenuation() -> Triple {
    (1.0, 0.0, 0.0)
}

/// `DirectionalLight`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectionalLightDesc {
    /// On.
    #[serde(default = "yes")]
    pub enable: bool,
    /// Colour (white).
    #[serde(default = "white")]
    pub color: Triple,
    /// The way the light travels (0, 0, −1).
    #[serde(default = "down_z")]
    pub direction: Triple,
    /// Where it lights.
    #[serde(default)]
    pub influencing_bounds: Option<BoundsDesc>,
}

/// `PointLight`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointLightDesc {
    /// On.
    #[serde(default = "yes")]
    pub enable: bool,
    /// Colour (white).
    #[serde(default = "white")]
    pub color: Triple,
    /// Position (0, 0, 0).
    #[serde(default)]
    pub position: Triple,
    /// (constant, linear, quadratic) attenuation, (1, 0, 0).
    #[serde(default = "no_attenuation")]
    pub attenuation: Triple,
    /// Where it lights.
    #[serde(default)]
    pub influencing_bounds: Option<BoundsDesc>,
}

/// `SpotLight`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpotLightDesc {
    /// On.
    #[serde(default = "yes")]
    pub enable: bool,
    /// Colour (white).
    #[serde(default = "white")]
    pub color: Triple,
    /// Position (0, 0, 0).
    #[serde(default)]
    pub position: Triple,
    /// (constant, linear, quadratic) attenuation, (1, 0, 0).
    #[serde(default = "no_attenuation")]
    pub attenuation: Triple,
    /// The cone's axis (0, 0, −1).
    #[serde(default = "down_z")]
    pub direction: Triple,
    /// Half-angle of the cone in radians (π: no cone).
    #[serde(default = "pi")]
    pub spread_angle: f32,
    /// Spot exponent in [0, 128] (0).
    #[serde(default)]
    pub concentration: f32,
    /// Where it lights.
    #[serde(default)]
    pub influencing_bounds: Option<BoundsDesc>,
}

fn pi() -> f32 {
    std::f32::consts::PI
}

/// `Background`: a colour, or an image file (relative to the scene file).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BackgroundDesc {
    /// The colour (black).
    #[serde(default)]
    pub color: Triple,
    /// An image drawn over the colour.
    #[serde(default)]
    pub image: Option<String>,
    /// `setImageScaleMode` (SCALE_NONE).
    #[serde(default = "scale_none")]
    pub image_scale_mode: ScaleModeDesc,
    /// Where the viewer must be for it to show.
    pub application_bounds: BoundsDesc,
}

fn scale_none() -> ScaleModeDesc {
    ScaleModeDesc::SCALE_NONE
}

/// Background image scale modes.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
pub enum ScaleModeDesc {
    /// At its own size from the top left.
    SCALE_NONE,
    /// Scaled to fit the smaller side.
    SCALE_FIT_MIN,
    /// Scaled to fill the larger side.
    SCALE_FIT_MAX,
    /// Stretched to the canvas.
    SCALE_FIT_ALL,
    /// Tiled.
    SCALE_REPEAT,
    /// At its own size, centred.
    SCALE_NONE_CENTER,
}

/// `LinearFog(color, frontDistance, backDistance)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearFogDesc {
    /// Fog colour (black).
    #[serde(default)]
    pub color: Triple,
    /// Where the fog starts (0.1).
    #[serde(default = "front_fog")]
    pub front_distance: f64,
    /// Where it is complete (1).
    #[serde(default = "one_f64")]
    pub back_distance: f64,
    /// Which shapes it reaches.
    pub influencing_bounds: BoundsDesc,
}

/// `ExponentialFog(color, density)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExponentialFogDesc {
    /// Fog colour (black).
    #[serde(default)]
    pub color: Triple,
    /// Density (1).
    #[serde(default = "one")]
    pub density: f32,
    /// Which shapes it reaches.
    pub influencing_bounds: BoundsDesc,
}
