//! The shading examples: ShadingExample (flat) and TesselationResolution (Gouraud)
//! (EXAMPLES-SPEC.md §3.5–3.6): five spheres from an octahedron to a smooth ball.

use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{Primitive, Sphere};
use j3d_utils::universe::SimpleUniverse;

fn spheres(flat: bool) -> Result<SimpleUniverse> {
    let ap = app(
        c(0.2, 0.2, 0.2),
        BLACK,
        c(0.6, 0.6, 0.6),
        c(0.5, 0.5, 0.5),
        20.0,
    )?;
    if flat {
        let ca = ColoringAttributes::new();
        ca.set_shade_model(ColoringAttributes::SHADE_FLAT)?;
        ap.set_coloring_attributes(ca)?;
    }
    let the_scene = BranchGroup::new();
    let n = 5;
    let r = 0.15f32;
    let shift = 2.0 * r + 0.05f32;
    for i in 0..n {
        // 4 + i³ divisions: 4, 5, 12, 31, 68, which Java 3D rounds up to 4, 8, 12, 32, 68.
        let div = 4 + i * i * i;
        let s = Sphere::with_divisions(r, Primitive::GENERATE_NORMALS, div, Some(ap.clone()))?;
        the_scene.add_child(&tg(
            &translation(-0.95 + r + shift * i as f32, 0.0, 0.0),
            &[&s],
        )?)?;
    }
    the_scene.add_child(&background(WHITE, bounds(1000.0))?)?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, 1.0, -1.0, -1.0, bounds_max())?)?;
    bg_light.add_child(&ambient(c(0.5, 0.5, 0.5), bounds_max())?)?;
    standard_universe(&the_scene, &bg_light)
}

/// §3.5 "Sphere rendered with constant shading in different tesselations" (SHADE_FLAT: each
/// triangle takes the colour of its last vertex).
pub fn shading_example() -> Result<SimpleUniverse> {
    spheres(true)
}

/// §3.6 "Sphere with different tesselations" (Gouraud).
pub fn tesselation_resolution() -> Result<SimpleUniverse> {
    spheres(false)
}
