//! TransparencyExample (EXAMPLES-SPEC.md §3.7): the lecture's two kinds of transparency side
//! by side. On the left a BLENDED cube, the interpolated transparency
//! I = (1 − k)·I_object + k·I_behind with k = 0.8; on the right a SCREEN_DOOR cube, which
//! keeps ⌊(1 − 0.8)·16⌋ = 3 of every 16 pixels. Green spheres stand behind both.

use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{Box, Sphere};
use j3d_utils::universe::SimpleUniverse;
use std::f64::consts::PI;

fn cube_appearance(mode: i32, transparency: f32) -> Result<Appearance> {
    let ap = app(
        c(0.3, 0.0, 0.0),
        BLACK,
        c(0.6, 0.0, 0.0),
        c(0.8, 0.0, 0.0),
        128.0,
    )?;
    let ta = TransparencyAttributes::new();
    ta.set_transparency_mode(mode)?;
    ta.set_transparency(transparency)?;
    ap.set_transparency_attributes(ta)?;
    Ok(ap)
}

/// §3.7 "Interpolated and screen door transparency".
pub fn transparency_example() -> Result<SimpleUniverse> {
    let (
        half_cube,
        r_sphere,
        x_shift,
        x_shift_sphere,
        sphere_lift,
        sphere_back_shift,
        transparency,
    ) = (0.2f32, 0.4f32, 0.6f32, -0.4f32, 0.5f32, -2.5f32, 0.8f32);
    let sphere_app = app(
        c(0.0, 0.7, 0.0),
        BLACK,
        c(0.0, 0.7, 0.0),
        c(0.0, 0.9, 0.0),
        120.0,
    )?;
    let the_scene = BranchGroup::new();
    for (side, mode) in [
        (-1.0f32, TransparencyAttributes::BLENDED),
        (1.0, TransparencyAttributes::SCREEN_DOOR),
    ] {
        let cube = Box::with_size(
            half_cube,
            half_cube,
            half_cube,
            Some(cube_appearance(mode, transparency)?),
        )?;
        let sphere = Sphere::with_appearance(r_sphere, Some(sphere_app.clone()))?;
        let tg_side = tg(&translation(side * x_shift, 0.0, 0.0), &[])?;
        tg_side.add_child(&tg(&rot_x(-PI / 5.0), &[&cube])?)?;
        // The left sphere sits at −0.4 from its group, the right one at +0.4.
        tg_side.add_child(&tg(
            &translation(-side * x_shift_sphere, sphere_lift, sphere_back_shift),
            &[&sphere],
        )?)?;
        the_scene.add_child(&tg_side)?;
    }
    the_scene.add_child(&background(WHITE, bounds_max())?)?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, 0.0, 0.0, -0.1, bounds_max())?)?;
    bg_light.add_child(&ambient(c(0.5, 0.5, 0.5), bounds_max())?)?;
    standard_universe(&the_scene, &bg_light)
}
