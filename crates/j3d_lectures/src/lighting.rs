//! The illumination examples: LightingExample, LightingExample2, MovingLight and
//! MovingSpotLight (EXAMPLES-SPEC.md §3.1–3.4).

use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{Box, Primitive, Sphere};
use j3d_utils::universe::SimpleUniverse;
use std::f64::consts::PI;

/// LightingExample and LightingExample2 share the scene and differ in materials and lights.
fn lighting_scene(box_app: Appearance, sphere_app: Appearance) -> Result<BranchGroup> {
    let the_scene = BranchGroup::new();
    let mut tf_box = Transform3D::new();
    tf_box.rot_y(PI / 6.0);
    // Java 3D trap (spec §1.3): rotX overwrites the whole matrix, so the Y rotation is lost.
    tf_box.rot_x(PI / 9.0);
    tf_box.mul(&translation(-0.6, -0.2, 0.1));
    let b = Box::with_size(0.2, 0.2, 0.2, Some(box_app))?;
    the_scene.add_child(&tg(&tf_box, &[&b])?)?;
    let s = Sphere::with_divisions(0.3, Primitive::GENERATE_NORMALS, 100, Some(sphere_app))?;
    the_scene.add_child(&tg(&translation(0.0, 0.0, -1.0), &[&s])?)?;
    the_scene.add_child(&background(WHITE, bounds_max())?)?;
    Ok(the_scene)
}

/// §3.1 "Various illumination effects": a red cube and a shiny yellow sphere with three
/// highlights, one each from a directional, a point and a spot light.
pub fn lighting_example() -> Result<SimpleUniverse> {
    let scene = lighting_scene(
        app(
            c(0.8, 0.0, 0.0),
            BLACK,
            c(0.8, 0.0, 0.0),
            c(1.0, 0.0, 0.0),
            10.0,
        )?,
        app(
            c(0.2, 0.2, 0.0),
            BLACK,
            c(0.4, 0.4, 0.0),
            c(0.8, 0.8, 0.0),
            120.0,
        )?,
    )?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(
        c(0.8, 0.8, 0.8),
        0.0,
        4.0,
        -1.0,
        bounds_max(),
    )?)?;
    let pl = PointLight::with_position(
        c(0.3, 0.3, 0.3),
        Point3f::new(1.0, 1.0, 1.0),
        Point3f::new(0.2, 0.01, 0.01),
    )?;
    pl.set_influencing_bounds(bounds_max())?;
    bg_light.add_child(&pl)?;
    let sl = SpotLight::with_cone(
        c(0.3, 0.3, 0.3),
        Point3f::new(0.0, 0.0, 1.0),
        Point3f::new(0.1, 0.1, 0.01),
        Vector3f::new(0.0, 0.0, -1.0),
        (PI / 20.0) as f32,
        0.0,
    )?;
    sl.set_influencing_bounds(bounds_max())?;
    bg_light.add_child(&sl)?;
    bg_light.add_child(&ambient(c(0.2, 0.2, 0.2), bounds_max())?)?;
    standard_universe(&scene, &bg_light)
}

/// The rotating light rigs of §3.2–3.4: `light` under a TransformGroup that a
/// RotationInterpolator turns about Y once every 4 s (Alpha(−1, 4000), 0 → 2π), plus a fixed
/// grey ambient light (0.5) outside the turning group.
fn rotating_light_rig(light: &impl AsRef<Node>) -> Result<BranchGroup> {
    let bg_light = BranchGroup::new();
    let tfm_light = TransformGroup::new();
    tfm_light.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    tfm_light.add_child(light)?;
    let alpha = Alpha::with_loop(-1, 4000)?;
    let rot = RotationInterpolator::with_axis(
        &alpha,
        &tfm_light,
        &Transform3D::new(),
        0.0,
        (PI * 2.0) as f32,
    )?;
    rot.set_scheduling_bounds(bounds_max())?;
    tfm_light.add_child(&rot)?;
    bg_light.add_child(&tfm_light)?;
    bg_light.add_child(&ambient(c(0.5, 0.5, 0.5), bounds_max())?)?;
    Ok(bg_light)
}

/// Rig R1 (§3.2): a white directional light travelling along −Z, turning about Y.
fn rotating_directional_light() -> Result<BranchGroup> {
    rotating_light_rig(&directional(WHITE, 0.0, 0.0, -1.0, bounds_max())?)
}

/// §3.2 "Unrealistic illumination effects": materials whose four colours all differ.
pub fn lighting_example2() -> Result<SimpleUniverse> {
    let scene = lighting_scene(
        app(
            c(1.0, 0.0, 0.0),
            BLACK,
            c(0.0, 1.0, 0.0),
            c(0.0, 0.0, 1.0),
            10.0,
        )?,
        app(
            c(1.0, 0.0, 0.0),
            c(0.3, 0.0, 0.0),
            c(0.0, 1.0, 0.0),
            c(0.0, 0.0, 1.0),
            20.0,
        )?,
    )?;
    standard_universe(&scene, &rotating_directional_light()?)
}

/// The scene of MovingLight and MovingSpotLight: a cyan sphere and cube.
fn moving_light_scene() -> Result<BranchGroup> {
    let shaded = app(
        c(0.0, 0.4, 0.4),
        BLACK,
        c(0.0, 0.7, 0.7),
        c(0.0, 0.5, 0.5),
        20.0,
    )?;
    let r = 0.3f32;
    let box_hl = 0.7f32 * r;
    let shift = 3.0f32 * r;
    let the_scene = BranchGroup::new();
    let s = Sphere::with_divisions(r, Primitive::GENERATE_NORMALS, 100, Some(shaded.clone()))?;
    the_scene.add_child(&tg(&translation(-0.95 + r, 0.0, 0.0), &[&s])?)?;
    let mut tf_box2 = rot_y(PI / 4.0);
    tf_box2.mul(&rot_x(PI / 6.0));
    tf_box2.set_translation(Vector3f::new(-0.95 + r + shift, 0.0, 0.0));
    let b = Box::with_size(box_hl, box_hl, box_hl, Some(shaded))?;
    the_scene.add_child(&tg(&tf_box2, &[&b])?)?;
    the_scene.add_child(&background(WHITE, bounds_max())?)?;
    Ok(the_scene)
}

/// §3.3 "A moving light source": the directional light of rig R1 circles the objects.
pub fn moving_light() -> Result<SimpleUniverse> {
    standard_universe(&moving_light_scene()?, &rotating_directional_light()?)
}

/// §3.4 "A moving spotlight": a hard-edged (concentration 0) 45° spot circling at radius 1.
pub fn moving_spot_light() -> Result<SimpleUniverse> {
    let sl = SpotLight::with_cone(
        c(0.3, 0.3, 0.3),
        Point3f::new(0.0, 0.0, 1.0),
        Point3f::new(0.1, 0.1, 0.01),
        Vector3f::new(0.0, 0.0, -1.0),
        (PI / 4.0) as f32,
        0.0,
    )?;
    sl.set_influencing_bounds(bounds_max())?;
    standard_universe(&moving_light_scene()?, &rotating_light_rig(&sl)?)
}
