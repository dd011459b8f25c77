//! The nodes of the graph: groups, shapes, the geometry primitives, and the list of every
//! node a file can hold.

use super::{
    AmbientLightDesc, AppearanceDesc, BackgroundDesc, DirectionalLightDesc, ExponentialFogDesc,
    GeometryDesc, InterpolatorDesc, LinearFogDesc, Located, PointLightDesc, SpotLightDesc, Step,
    one, one_f64,
};
use serde::Deserialize;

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
    /// `Link`: an instance of one of the file's `shared_groups`.
    Link(LinkDesc),
    /// `com.sun.j3d.loaders.objectfile.ObjectFile`: a Wavefront OBJ model, its scene group.
    ObjectFile(ObjectFileDesc),
}

impl Drop for NodeDesc {
    /// Drops the children on a stack that grows when it runs low, so that a deep graph
    /// cannot overflow it.
    fn drop(&mut self) {
        let children = match self {
            NodeDesc::BranchGroup(g) | NodeDesc::Group(g) => std::mem::take(&mut g.children),
            NodeDesc::TransformGroup(t) => std::mem::take(&mut t.children),
            NodeDesc::Switch(s) => std::mem::take(&mut s.children),
            _ => return,
        };
        super::grow(|| drop(children));
    }
}

/// `Group` and `BranchGroup`.
#[derive(Debug, Deserialize)]
#[serde(rename = "Group", deny_unknown_fields)]
pub struct GroupDesc {
    /// `setName`.
    #[serde(default)]
    pub name: Option<String>,
    /// The children.
    #[serde(default)]
    pub children: Vec<Located<NodeDesc>>,
}

/// `SharedGroup`: a subgraph drawn wherever a [`LinkDesc`] names it.
#[derive(Debug, Deserialize)]
#[serde(rename = "SharedGroup", deny_unknown_fields)]
pub struct SharedGroupDesc {
    /// The name Links refer to it by (also its `setName`).
    pub name: String,
    /// The children.
    #[serde(default)]
    pub children: Vec<Located<NodeDesc>>,
}

/// `Link(sharedGroup)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "Link", deny_unknown_fields)]
pub struct LinkDesc {
    /// `setName`.
    #[serde(default)]
    pub name: Option<String>,
    /// The name of the SharedGroup it instances.
    pub shared_group: String,
}

/// `new ObjectFile(flags, creaseAngle).load(file)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "ObjectFile", deny_unknown_fields)]
pub struct ObjectFileDesc {
    /// `setName` of the model's scene group.
    #[serde(default)]
    pub name: Option<String>,
    /// The OBJ file, relative to the scene file (its MTL files relative to it).
    pub file: String,
    /// RESIZE, TRIANGULATE, REVERSE, STRIPIFY (none when empty).
    #[serde(default)]
    pub flags: Vec<ObjectFileFlag>,
    /// The NormalGenerator's crease angle in radians, 0 to π, for groups without normals
    /// (1, as Java 3D really uses).
    #[serde(default = "one_f64")]
    pub crease_angle: f64,
}

/// The ObjectFile flags.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "ObjectFile flag")]
pub enum ObjectFileFlag {
    /// Centre the model and scale it into [−1, 1]³.
    RESIZE,
    /// Split faces into triangles (always done).
    TRIANGULATE,
    /// Flip the winding of every face.
    REVERSE,
    /// Accepted and ignored.
    STRIPIFY,
}

/// `TransformGroup`, with the interpolators that turn it.
#[derive(Debug, Deserialize)]
#[serde(rename = "TransformGroup", deny_unknown_fields)]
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
    pub interpolators: Vec<Located<InterpolatorDesc>>,
    /// The children.
    #[serde(default)]
    pub children: Vec<Located<NodeDesc>>,
}

/// `Switch`.
#[derive(Debug, Deserialize)]
#[serde(rename = "Switch", deny_unknown_fields)]
pub struct SwitchDesc {
    /// `setName`.
    #[serde(default)]
    pub name: Option<String>,
    /// `setWhichChild`: a child index, -1 (CHILD_NONE) or -2 (CHILD_ALL).
    pub which_child: i32,
    /// The children.
    #[serde(default)]
    pub children: Vec<Located<NodeDesc>>,
}

/// `Shape3D(geometry, appearance)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "Shape3D", deny_unknown_fields)]
pub struct ShapeDesc {
    /// `setName`.
    #[serde(default)]
    pub name: Option<String>,
    /// The geometry.
    pub geometry: Located<GeometryDesc>,
    /// The appearance (`None`: white, unlit).
    #[serde(default)]
    pub appearance: Option<Located<AppearanceDesc>>,
}

/// `Sphere(radius, flags, divisions, appearance)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "Sphere", deny_unknown_fields)]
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
    pub appearance: Option<Located<AppearanceDesc>>,
}

fn fifteen() -> i32 {
    15
}

/// `Box(xdim, ydim, zdim, flags, appearance)`: half-extents.
#[derive(Debug, Deserialize)]
#[serde(rename = "Box", deny_unknown_fields)]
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
    pub appearance: Option<Located<AppearanceDesc>>,
}

/// `Cylinder(radius, height, flags, appearance)` and `Cone(…)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "Cylinder or Cone", deny_unknown_fields)]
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
    pub appearance: Option<Located<AppearanceDesc>>,
}

fn two() -> f32 {
    2.0
}

/// `ColorCube(scale)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "ColorCube", deny_unknown_fields)]
pub struct ColorCubeDesc {
    /// Half-extent (1).
    #[serde(default = "one_f64")]
    pub scale: f64,
}

/// The Primitive flags.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "Primitive flag")]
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
