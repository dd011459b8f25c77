//! The fog examples (EXAMPLES-SPEC.md §3.10–3.11): a 40 × 20 grid of small spheres — 800
//! Links to one SharedGroup — receding into grey fog.
//!
//! Java 3D applies the fog distances in virtual units (measured on Java 3D 1.5.2), so the
//! exponential fog of density 6 leaves almost nothing but fog colour; set
//! `RenderOptions::fog_in_metres` to see what the 2005-era Java 3D showed.

use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::Sphere;
use j3d_utils::universe::SimpleUniverse;

fn sphere_grid(fog: Fog) -> Result<SimpleUniverse> {
    let ap = app(BLACK, BLACK, c(0.9, 0.9, 0.9), c(0.9, 0.9, 0.9), 128.0)?;
    let sg = SharedGroup::new();
    sg.add_child(&Sphere::with_appearance(0.1, Some(ap))?)?;
    let the_scene = BranchGroup::new();
    let (row_step, column_step) = (0.3f32, 0.25f32);
    for i in 0..40 {
        for j in 0..20 {
            let link = Link::new(&sg);
            let t = translation(
                row_step * i as f32 - 2.0,
                0.1 * j as f32 - 0.5,
                -column_step * j as f32,
            );
            the_scene.add_child(&tg(&t, &[&link])?)?;
        }
    }
    the_scene.add_child(&background(c(0.5, 0.5, 0.5), bounds_max())?)?;
    fog.set_influencing_bounds(bounds_max())?;
    the_scene.add_child(&fog)?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, -1.0, 0.0, -0.5, bounds(100.0))?)?;
    standard_universe(&the_scene, &bg_light)
}

/// §3.10 "Linear fog": front distance 0.1, back distance 4.0.
pub fn lin_fog_example() -> Result<SimpleUniverse> {
    sphere_grid(LinearFog::with_distances(c(0.5, 0.5, 0.5), 0.1, 4.0)?)
}

/// §3.11 "Exponential fog": density 6.
pub fn exp_fog_example() -> Result<SimpleUniverse> {
    sphere_grid(ExponentialFog::with_density(c(0.5, 0.5, 0.5), 6.0)?)
}
