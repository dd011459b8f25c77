//! RayTracingExample (our addition, not a lecture program): the classic scene of the
//! lecture's ray-tracing chapter, a mirror sphere and a glass sphere over a checkered
//! floor, lit by two lights. The rasterizer draws it with local illumination only;
//! `j3d render ray_tracing_example --renderer raytrace` shows the shadows, the reflections
//! and the refraction the spheres' OpticalAttributes ask for.

use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{Primitive, Sphere};
use j3d_utils::universe::SimpleUniverse;

/// Tiles of the checkered floor along each side.
const TILES: usize = 10;

/// The floor: a square of 10 × 10 quads at y = −0.5 from (−2.5, −3) to (2.5, 2) in (x, z),
/// alternately light and dark grey (vertex colours, which take the place of the Material's
/// diffuse colour), normals up.
fn checkered_floor() -> Result<Shape3D> {
    let quads = QuadArray::new(
        (TILES * TILES * 4) as i32,
        GeometryArray::COORDINATES | GeometryArray::NORMALS | GeometryArray::COLOR_3,
    )?;
    let size = 5.0 / TILES as f32;
    let (mut coords, mut colors) = (Vec::new(), Vec::new());
    for i in 0..TILES {
        for k in 0..TILES {
            let (x, z) = (-2.5 + i as f32 * size, -3.0 + k as f32 * size);
            // Counter-clockwise seen from above, so the front faces up.
            for (dx, dz) in [(0.0, size), (size, size), (size, 0.0), (0.0, 0.0)] {
                coords.push(Point3f::new(x + dx, -0.5, z + dz));
            }
            let grey = if (i + k) % 2 == 0 { 0.9 } else { 0.2 };
            colors.extend([c(grey, grey, grey); 4]);
        }
    }
    quads.set_coordinates(0, &coords)?;
    quads.set_normals(0, &vec![Vector3f::Y; coords.len()])?;
    quads.set_colors3(0, &colors)?;
    let floor = app(
        c(0.3, 0.3, 0.3),
        BLACK,
        c(0.8, 0.8, 0.8),
        c(0.2, 0.2, 0.2),
        20.0,
    )?;
    Ok(Shape3D::new(Some(quads), Some(floor)))
}

/// A sphere of radius 0.4 (60 divisions) at (x, y, z) with this appearance.
fn sphere_at(x: f32, y: f32, z: f32, appearance: Appearance) -> Result<TransformGroup> {
    let s = Sphere::with_divisions(0.4, Primitive::GENERATE_NORMALS, 60, Some(appearance))?;
    tg(&translation(x, y, z), &[&s])
}

/// RayTracingExample: the mirror sphere (reflectivity 0.8) on the left, the glass sphere
/// (transmissivity 0.9, index of refraction 1.5, Schlick's Fresnel) on the right, over the
/// checkered floor; a white directional light from the upper left and a point light at the
/// upper right front, a little ambient light, a sky-blue background.
pub fn ray_tracing_example() -> Result<SimpleUniverse> {
    let the_scene = BranchGroup::new();
    the_scene.add_child(&checkered_floor()?)?;

    let mirror = app(
        c(0.05, 0.05, 0.05),
        BLACK,
        c(0.1, 0.1, 0.1),
        c(0.8, 0.8, 0.8),
        100.0,
    )?;
    mirror.set_optical_attributes(OpticalAttributes::with_values(0.8, 0.0, 1.0)?)?;
    the_scene.add_child(&sphere_at(-0.5, -0.1, -0.4, mirror)?)?;

    let glass = app(BLACK, BLACK, c(0.05, 0.05, 0.05), c(0.9, 0.9, 0.9), 120.0)?;
    let optics = OpticalAttributes::with_values(0.05, 0.9, 1.5)?;
    optics.set_fresnel_enable(true)?;
    glass.set_optical_attributes(optics)?;
    the_scene.add_child(&sphere_at(0.5, -0.1, 0.2, glass)?)?;
    the_scene.add_child(&background(c(0.45, 0.65, 0.9), bounds_max())?)?;

    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(
        c(0.7, 0.7, 0.7),
        0.5,
        -1.0,
        -0.6,
        bounds_max(),
    )?)?;
    let pl = PointLight::with_position(
        c(0.5, 0.5, 0.5),
        Point3f::new(1.5, 1.5, 1.5),
        Point3f::new(1.0, 0.0, 0.0),
    )?;
    pl.set_influencing_bounds(bounds_max())?;
    bg_light.add_child(&pl)?;
    bg_light.add_child(&ambient(c(0.2, 0.2, 0.2), bounds_max())?)?;
    standard_universe(&the_scene, &bg_light)
}
