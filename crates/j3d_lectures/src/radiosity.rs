//! RadiosityExample (our addition): the Cornell box, with the geometry published by the
//! Cornell Program of Computer Graphics (the "Cornell Box Data", in millimetres), seen from
//! its open front with the red wall on the left and the green wall on the right.
//!
//! The box is turned 180° about the vertical (x → −x, z → −z, which keeps every face's
//! winding) so that Java 3D's camera, looking down −z, sees it as in the published
//! pictures, and scaled by 1/278 so its opening spans x ∈ [−1, 1] at z = 0, which the
//! nominal viewing transform fits to the canvas width. Reflectances are the RGB values
//! usually given for the published spectra: white 0.73, red (0.63, 0.065, 0.05), green
//! (0.14, 0.45, 0.091). The light is the emissive square under the ceiling, of emission
//! (40, 36, 30): a warm white, bright enough for a picture shown without a tone curve (the
//! common RGB versions of the scene use (17, 12, 4) and a gamma curve).
//!
//! With `--renderer radiosity` the emissive square is the only light. The ordinary
//! rasterizer has no interreflection, so the example also holds a PointLight at the lamp
//! and a dim AmbientLight, for the Java 3D picture (radiosity ignores both).

use crate::frame::*;
use j3d_core::*;
use j3d_utils::universe::SimpleUniverse;

/// A published Cornell box point (mm) in the example's coordinates.
fn p(x: f32, y: f32, z: f32) -> Point3f {
    Point3f::new((278.0 - x) / 278.0, (y - 274.4) / 278.0, -z / 278.0)
}

/// A Shape3D of quads (four corners each, in any winding) turned to face `toward(centre)`,
/// with the Material of diffuse colour `diffuse` and emissive colour `emissive`.
fn quads(
    faces: &[[Point3f; 4]],
    toward: impl Fn(Point3f) -> Vector3f,
    diffuse: Color3f,
    emissive: Color3f,
) -> Result<Shape3D> {
    let mut coords = Vec::new();
    let mut normals = Vec::new();
    for f in faces {
        let centre = (f[0] + f[1] + f[2] + f[3]) / 4.0;
        let want = toward(centre);
        let n = (f[1] - f[0]).cross(f[2] - f[0]).normalize();
        let mut f = *f;
        if n.dot(want) < 0.0 {
            f.reverse();
        }
        coords.extend(f);
        normals.extend([if n.dot(want) < 0.0 { -n } else { n }; 4]);
    }
    let q = QuadArray::new(
        coords.len() as i32,
        GeometryArray::COORDINATES | GeometryArray::NORMALS,
    )?;
    q.set_coordinates(0, &coords)?;
    q.set_normals(0, &normals)?;
    let ap = app(diffuse, emissive, diffuse, BLACK, 1.0)?;
    Ok(Shape3D::new(Some(q), Some(ap)))
}

/// A block: its top quad (mm), standing on the floor; its four sides and top face out.
fn block(top: [[f32; 3]; 4], white: Color3f) -> Result<Shape3D> {
    let t = top.map(|[x, y, z]| p(x, y, z));
    let b = top.map(|[x, _, z]| p(x, 0.0, z));
    let centre = (t[0] + t[1] + t[2] + t[3] + b[0] + b[1] + b[2] + b[3]) / 8.0;
    let mut faces = vec![t];
    for k in 0..4 {
        let l = (k + 1) % 4;
        faces.push([b[k], b[l], t[l], t[k]]);
    }
    quads(&faces, |c| c - centre, white, BLACK)
}

/// The Cornell box, from its open front.
pub fn radiosity_example() -> Result<SimpleUniverse> {
    let white = c(0.73, 0.73, 0.73);
    let red = c(0.63, 0.065, 0.05);
    let green = c(0.14, 0.45, 0.091);
    let inside = |centre: Point3f| p(278.0, 274.4, 279.6) - centre;
    let scene = BranchGroup::new();
    let floor = [
        p(552.8, 0.0, 0.0),
        p(0.0, 0.0, 0.0),
        p(0.0, 0.0, 559.2),
        p(549.6, 0.0, 559.2),
    ];
    let ceiling = [
        p(556.0, 548.8, 0.0),
        p(556.0, 548.8, 559.2),
        p(0.0, 548.8, 559.2),
        p(0.0, 548.8, 0.0),
    ];
    let back = [
        p(549.6, 0.0, 559.2),
        p(0.0, 0.0, 559.2),
        p(0.0, 548.8, 559.2),
        p(556.0, 548.8, 559.2),
    ];
    let red_wall = [
        p(552.8, 0.0, 0.0),
        p(549.6, 0.0, 559.2),
        p(556.0, 548.8, 559.2),
        p(556.0, 548.8, 0.0),
    ];
    let green_wall = [
        p(0.0, 0.0, 559.2),
        p(0.0, 0.0, 0.0),
        p(0.0, 548.8, 0.0),
        p(0.0, 548.8, 559.2),
    ];
    let light = [
        p(343.0, 548.7, 227.0),
        p(343.0, 548.7, 332.0),
        p(213.0, 548.7, 332.0),
        p(213.0, 548.7, 227.0),
    ];
    scene.add_child(&quads(&[floor, ceiling, back], inside, white, BLACK)?)?;
    scene.add_child(&quads(&[red_wall], inside, red, BLACK)?)?;
    scene.add_child(&quads(&[green_wall], inside, green, BLACK)?)?;
    scene.add_child(&quads(
        &[light],
        inside,
        c(0.78, 0.78, 0.78),
        c(40.0, 36.0, 30.0),
    )?)?;
    scene.add_child(&block(
        [
            [130.0, 165.0, 65.0],
            [82.0, 165.0, 225.0],
            [240.0, 165.0, 272.0],
            [290.0, 165.0, 114.0],
        ],
        white,
    )?)?;
    scene.add_child(&block(
        [
            [423.0, 330.0, 247.0],
            [265.0, 330.0, 296.0],
            [314.0, 330.0, 456.0],
            [472.0, 330.0, 406.0],
        ],
        white,
    )?)?;
    let lights = BranchGroup::new();
    let lamp = PointLight::with_position(
        c(0.9, 0.85, 0.75),
        p(278.0, 500.0, 279.5),
        Point3f::new(1.0, 0.0, 0.0),
    )?;
    lamp.set_influencing_bounds(bounds_max())?;
    lights.add_child(&lamp)?;
    lights.add_child(&ambient(c(0.3, 0.3, 0.3), bounds_max())?)?;
    standard_universe(&scene, &lights)
}
