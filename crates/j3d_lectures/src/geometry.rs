//! The geometry examples (EXAMPLES-SPEC.md §3.22–3.23): a tetrahedron built with
//! GeometryInfo, with facet normals (GeomArrayExample) and with smoothed normals
//! (NormalsForGeomArrays).

use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{GeometryInfo, NormalGenerator};
use j3d_utils::universe::SimpleUniverse;
use std::f64::consts::PI;

fn tetrahedron(crease_angle: Option<f64>) -> Result<SimpleUniverse> {
    // P0 = (0.5, 0, 0) as in the sibling example; one copy of the original has 2.5 (spec §3.22).
    let pts = [
        Point3f::new(0.5, 0.0, 0.0),
        Point3f::new(-0.5, 0.0, 0.0),
        Point3f::new(0.0, 0.0, -0.6),
        Point3f::new(0.0, 0.7, 0.0),
    ];
    let indices = [0, 3, 1, 0, 2, 3, 0, 1, 2, 1, 3, 2];
    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    gi.set_coordinates(&pts);
    gi.set_coordinate_indices(&indices)?;
    let mut ng = NormalGenerator::new();
    if let Some(a) = crease_angle {
        ng.set_crease_angle(a);
    }
    ng.generate_normals(&mut gi)?;
    let tetra = Shape3D::new(
        Some(gi.get_geometry_array()?),
        Some(my_default(c(0.5, 0.5, 0.0), 120.0)?),
    );
    let the_scene = BranchGroup::new();
    the_scene.add_child(&tg(&rot_x(0.4 * PI), &[&tetra])?)?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, -1.0, 0.0, -0.5, bounds_max())?)?;
    bg_light.add_child(&directional(WHITE, 1.0, 0.0, 0.5, bounds_max())?)?;
    standard_universe(&the_scene, &bg_light)
}

/// §3.22 "A tetrahedron": NormalGenerator with its default crease angle of 44°, so every
/// face keeps its own normal.
pub fn geom_array_example() -> Result<SimpleUniverse> {
    tetrahedron(None)
}

/// §3.23 NormalsForGeomArrays: the same tetrahedron with `setCreaseAngle(π)`: normals
/// averaged across every edge, so the faces blend into each other.
pub fn normals_for_geom_arrays() -> Result<SimpleUniverse> {
    tetrahedron(Some(PI))
}
