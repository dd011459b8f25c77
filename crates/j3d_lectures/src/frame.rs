//! The standard program frame of the lecture examples and the small helpers they share
//! (EXAMPLES-SPEC.md §1.1): a SimpleUniverse with the nominal viewing transform, the scene
//! branch compiled and added first, the light branch added second.

use j3d_core::*;
use j3d_utils::universe::SimpleUniverse;

/// "bounds MAX": `new BoundingSphere(new Point3d(0,0,0), Double.MAX_VALUE)`.
pub fn bounds_max() -> Bounds {
    BoundingSphere::max().into()
}

/// `new BoundingSphere(new Point3d(0,0,0), r)`.
pub fn bounds(r: f64) -> Bounds {
    BoundingSphere::new(Point3d::ZERO, r).into()
}

/// `new Color3f(r, g, b)`.
pub fn c(r: f32, g: f32, b: f32) -> Color3f {
    Color3f::new(r, g, b)
}

/// An Appearance holding `new Material(ambient, emissive, diffuse, specular, shininess)`.
pub fn app(a: Color3f, e: Color3f, d: Color3f, s: Color3f, shininess: f32) -> Result<Appearance> {
    let ap = Appearance::new();
    ap.set_material(Material::with_colors(a, e, d, s, shininess)?)?;
    Ok(ap)
}

/// The examples' `setToMyDefaultAppearance(app, c)`: **all four** colours set to `c`, the
/// emissive one included, so such objects glow even without light.
pub fn set_to_my_default_appearance(ap: &Appearance, col: Color3f, shininess: f32) -> Result<()> {
    ap.set_material(Material::with_colors(col, col, col, col, shininess)?)
}

/// A fresh Appearance after `setToMyDefaultAppearance`.
pub fn my_default(col: Color3f, shininess: f32) -> Result<Appearance> {
    let ap = Appearance::new();
    set_to_my_default_appearance(&ap, col, shininess)?;
    Ok(ap)
}

/// `Transform3D t = new Transform3D(); t.setTranslation(new Vector3f(x, y, z));`
pub fn translation(x: f32, y: f32, z: f32) -> Transform3D {
    let mut t = Transform3D::new();
    t.set_translation(Vector3f::new(x, y, z));
    t
}

/// `t.rotX(a)` on a fresh Transform3D.
pub fn rot_x(a: f64) -> Transform3D {
    let mut t = Transform3D::new();
    t.rot_x(a);
    t
}

/// `t.rotY(a)` on a fresh Transform3D.
pub fn rot_y(a: f64) -> Transform3D {
    let mut t = Transform3D::new();
    t.rot_y(a);
    t
}

/// `t.rotZ(a)` on a fresh Transform3D.
pub fn rot_z(a: f64) -> Transform3D {
    let mut t = Transform3D::new();
    t.rot_z(a);
    t
}

/// A TransformGroup with transform `t` holding `children`.
pub fn tg(t: &Transform3D, children: &[&Node]) -> Result<TransformGroup> {
    let g = TransformGroup::with_transform(t)?;
    for ch in children {
        g.add_child(*ch)?;
    }
    Ok(g)
}

/// `new Background(col)` with application bounds `b`.
pub fn background(col: Color3f, b: Bounds) -> Result<Background> {
    let bg = Background::with_color(col)?;
    bg.set_application_bounds(b)?;
    Ok(bg)
}

/// `new DirectionalLight(col, new Vector3f(x, y, z))` with influencing bounds `b`.
pub fn directional(col: Color3f, x: f32, y: f32, z: f32, b: Bounds) -> Result<DirectionalLight> {
    let l = DirectionalLight::with_direction(col, Vector3f::new(x, y, z))?;
    l.set_influencing_bounds(b)?;
    Ok(l)
}

/// `new AmbientLight(col)` with influencing bounds `b`.
pub fn ambient(col: Color3f, b: Bounds) -> Result<AmbientLight> {
    let l = AmbientLight::with_color(col)?;
    l.set_influencing_bounds(b)?;
    Ok(l)
}

/// White, `new Color3f(1, 1, 1)`.
pub const WHITE: Color3f = Color3f::ONE;
/// Black, `new Color3f(0, 0, 0)`.
pub const BLACK: Color3f = Color3f::ZERO;

/// The standard frame: a SimpleUniverse, `setNominalViewingTransform()`, the scene branch
/// compiled and added first, the light branch added second.
pub fn standard_universe(scene: &BranchGroup, lights: &BranchGroup) -> Result<SimpleUniverse> {
    let u = SimpleUniverse::new()?;
    u.get_viewing_platform().set_nominal_viewing_transform()?;
    scene.compile()?;
    u.add_branch_graph(scene)?;
    u.add_branch_graph(lights)?;
    Ok(u)
}
