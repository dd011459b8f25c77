//! Benchmarks of the hot stages: the vertex stage of a dense sphere, the rasterization of
//! full-screen layers, blending, and a whole lecture-sized frame.
//! `cargo bench -p j3d_render` (the end-to-end workloads are `j3d bench -w W1…W4`).

use criterion::{Criterion, criterion_group, criterion_main};
use j3d_core::*;
use j3d_render::{Renderer, Snapshot};
use j3d_utils::geometry::{Box, Primitive, Sphere};
use j3d_utils::universe::SimpleUniverse;
use std::hint::black_box;

fn universe(root: &BranchGroup) -> SimpleUniverse {
    let u = SimpleUniverse::new().unwrap();
    u.get_viewing_platform()
        .set_nominal_viewing_transform()
        .unwrap();
    u.add_branch_graph(root).unwrap();
    u
}

fn lit_sphere_scene(divisions: i32, alpha: Option<f32>) -> SimpleUniverse {
    let root = BranchGroup::new();
    let ap = Appearance::new();
    ap.set_material(Material::new()).unwrap();
    if let Some(a) = alpha {
        ap.set_transparency_attributes(
            TransparencyAttributes::with_mode(TransparencyAttributes::BLENDED, 1.0 - a).unwrap(),
        )
        .unwrap();
    }
    root.add_child(
        &Sphere::with_divisions(0.8, Primitive::GENERATE_NORMALS, divisions, Some(ap)).unwrap(),
    )
    .unwrap();
    let l =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(-1.0, -1.0, -1.0)).unwrap();
    l.set_influencing_bounds(Bounds::from(BoundingSphere::max()))
        .unwrap();
    root.add_child(&l).unwrap();
    universe(&root)
}

fn layers(n: usize) -> SimpleUniverse {
    let root = BranchGroup::new();
    for k in 0..n {
        let q = QuadArray::new(4, GeometryArray::COORDINATES | GeometryArray::COLOR_3).unwrap();
        let z = -((n - k) as f32) * 0.01;
        q.set_coordinates(
            0,
            &[
                Point3f::new(-3.0, -3.0, z),
                Point3f::new(3.0, -3.0, z),
                Point3f::new(3.0, 3.0, z),
                Point3f::new(-3.0, 3.0, z),
            ],
        )
        .unwrap();
        q.set_colors3(
            0,
            &[
                Color3f::new(1.0, 0.0, 0.0),
                Color3f::new(0.0, 1.0, 0.0),
                Color3f::new(0.0, 0.0, 1.0),
                Color3f::ONE,
            ],
        )
        .unwrap();
        root.add_child(&Shape3D::new(Some(q), None)).unwrap();
    }
    universe(&root)
}

/// A full-screen box seen from inside, textured with a bilinear 6 × 256² cube map by its own
/// coordinates (a sky box): one cube-map lookup per pixel.
fn sky_box() -> SimpleUniverse {
    let cube = TextureCubeMap::new(Texture::BASE_LEVEL, Texture::RGB, 256).unwrap();
    cube.set_mag_filter(Texture::BASE_LEVEL_LINEAR).unwrap();
    for face in 0..6 {
        let pixels = (0..256 * 256)
            .map(|k| [(k % 256) as u8, (k / 256) as u8, 40 * face as u8, 255])
            .collect();
        let image = ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, 256, 256, pixels).unwrap();
        cube.set_image(0, face, &image).unwrap();
    }
    let ap = Appearance::new();
    ap.set_texture(cube).unwrap();
    ap.set_tex_coord_generation(
        TexCoordGeneration::with_planes(
            TexCoordGeneration::OBJECT_LINEAR,
            TexCoordGeneration::TEXTURE_COORDINATE_3,
            [Vector4f::X, Vector4f::Y, Vector4f::Z, Vector4f::ZERO],
        )
        .unwrap(),
    )
    .unwrap();
    let inside = PolygonAttributes::new();
    inside.set_cull_face(PolygonAttributes::CULL_FRONT).unwrap();
    ap.set_polygon_attributes(inside).unwrap();
    let root = BranchGroup::new();
    root.add_child(&Box::with_flags(8.0, 8.0, 8.0, 0, Some(ap)).unwrap())
        .unwrap();
    universe(&root)
}

fn frame(c: &mut Criterion, name: &str, u: &SimpleUniverse, w: u32, h: u32) {
    let mut r = Renderer::default();
    c.bench_function(name, |b| {
        b.iter(|| {
            black_box(
                r.render(u.get_locale(), u.get_viewer().get_view(), w, h, 0.0)
                    .unwrap()
                    .stats,
            )
        })
    });
}

fn stages(c: &mut Criterion) {
    let dense = lit_sphere_scene(400, None);
    c.bench_function("snapshot dense sphere", |b| {
        b.iter(|| {
            black_box(
                Snapshot::take(dense.get_locale(), dense.get_viewer().get_view(), 1280, 720)
                    .shapes
                    .len(),
            )
        })
    });
    frame(
        c,
        "frame dense sphere (320k triangles, vertex bound) 1280x720",
        &dense,
        1280,
        720,
    );
    frame(
        c,
        "frame 16 full-screen layers (fill bound) 1280x720",
        &layers(16),
        1280,
        720,
    );
    frame(
        c,
        "frame blended sphere 1280x720",
        &lit_sphere_scene(64, Some(0.5)),
        1280,
        720,
    );
    let sky = sky_box();
    c.bench_function("snapshot 6 x 256^2 cube map, converted afresh", |b| {
        b.iter(|| {
            black_box(
                Snapshot::take(sky.get_locale(), sky.get_viewer().get_view(), 700, 700)
                    .shapes
                    .len(),
            )
        })
    });
    frame(c, "frame cube-mapped sky box 700x700", &sky, 700, 700);
    frame(
        c,
        "frame 100-division sphere 700x700",
        &lit_sphere_scene(100, None),
        700,
        700,
    );
}

criterion_group!(benches, stages);
criterion_main!(benches);
