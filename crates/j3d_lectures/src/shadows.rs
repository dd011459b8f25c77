//! ShadowExample (our addition, not a lecture program): the lecture's two-pass z-buffer
//! shadows in the spirit of MovingLight. A directional light shines down at 39° from the
//! vertical (towards −x at 0 ms, towards the viewer at 2000 ms) and turns
//! about it once every 8 s, so the shadows of a sphere, a box and a cylinder
//! sweep round them over the floor. Every shape is Phong shaded (S_j per pixel); try
//! `j3d render shadow_example --shading gouraud` for the coarse per-vertex shadows.

use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{Box, Cylinder, Primitive, Sphere};
use j3d_utils::universe::SimpleUniverse;
use std::f64::consts::PI;

/// A Phong-shaded Appearance of diffuse colour `d` with a grey highlight `s`.
fn phong(d: Color3f, s: f32, shininess: f32) -> Result<Appearance> {
    let ap = app(d * 0.5, BLACK, d, c(s, s, s), shininess)?;
    ap.set_coloring_attributes(ColoringAttributes::with_color(
        WHITE,
        ColoringAttributes::SHADE_PHONG,
    )?)?;
    Ok(ap)
}

/// The floor (its top at y = −0.4) and the three objects standing on it.
fn shadow_scene() -> Result<BranchGroup> {
    let scene = BranchGroup::new();
    let floor = Box::with_size(1.3, 0.02, 1.3, Some(phong(c(0.7, 0.7, 0.65), 0.1, 8.0)?))?;
    scene.add_child(&tg(&translation(0.0, -0.42, 0.0), &[&floor])?)?;
    let sphere = Sphere::with_divisions(
        0.22,
        Primitive::GENERATE_NORMALS,
        60,
        Some(phong(c(0.9, 0.3, 0.2), 0.4, 40.0)?),
    )?;
    scene.add_child(&tg(&translation(-0.45, -0.1, 0.1), &[&sphere])?)?;
    let mut tf_box = rot_y(PI / 5.0);
    tf_box.set_translation(Vector3f::new(0.35, -0.22, 0.25));
    let b = Box::with_size(0.18, 0.18, 0.18, Some(phong(c(0.2, 0.5, 0.9), 0.4, 20.0)?))?;
    scene.add_child(&tg(&tf_box, &[&b])?)?;
    let cylinder = Cylinder::with_appearance(0.1, 0.6, Some(phong(c(0.3, 0.8, 0.3), 0.4, 20.0)?))?;
    scene.add_child(&tg(&translation(0.05, -0.1, -0.45), &[&cylinder])?)?;
    scene.add_child(&background(c(0.85, 0.9, 1.0), bounds_max())?)?;
    Ok(scene)
}

/// The light rig: a directional light casting shadows (a 1024² map, PCF 3×3), turned about
/// Y once every 8 s, and a dim ambient light so that the shadows are not black.
fn orbiting_sun() -> Result<BranchGroup> {
    let sun = directional(c(0.9, 0.9, 0.85), -0.8, -1.0, 0.0, bounds_max())?;
    sun.set_shadow(Some(&ShadowAttributes::new()))?;
    let turning = TransformGroup::new();
    turning.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    turning.add_child(&sun)?;
    let alpha = Alpha::with_loop(-1, 8000)?;
    let rot = RotationInterpolator::with_axis(
        &alpha,
        &turning,
        &Transform3D::new(),
        0.0,
        (PI * 2.0) as f32,
    )?;
    rot.set_scheduling_bounds(bounds_max())?;
    turning.add_child(&rot)?;
    let rig = BranchGroup::new();
    rig.add_child(&turning)?;
    rig.add_child(&ambient(c(0.35, 0.35, 0.35), bounds_max())?)?;
    Ok(rig)
}

/// ShadowExample: the scene seen from above the front edge of the floor.
pub fn shadow_example() -> Result<SimpleUniverse> {
    let u = SimpleUniverse::new()?;
    let mut view = Transform3D::new();
    view.look_at(
        glam::DVec3::new(0.0, 1.1, 2.3),
        glam::DVec3::new(0.0, -0.3, 0.0),
        glam::DVec3::Y,
    )?;
    view.invert()?;
    u.get_viewing_platform()
        .get_view_platform_transform()
        .set_transform(&view)?;
    let scene = shadow_scene()?;
    scene.compile()?;
    u.add_branch_graph(&scene)?;
    u.add_branch_graph(&orbiting_sun()?)?;
    Ok(u)
}
