//! What the renderer shows of its own work for teaching: the probe's shadow depth test, the
//! per-pixel shade counts and the G-buffer, each checked against values known by hand.

use glam::{DVec3, Vec3};
use j3d_core::*;
use j3d_render::{RenderOptions, Renderer};
use j3d_utils::geometry::Box;
use j3d_utils::universe::SimpleUniverse;

const W: u32 = 200;
const H: u32 = 150;

/// A diffuse material without ambient or specular: a shadowed point is black.
fn matte(diffuse: f32) -> Appearance {
    let app = Appearance::new();
    app.set_material(
        Material::with_colors(
            Color3f::ZERO,
            Color3f::ZERO,
            Color3f::splat(diffuse),
            Color3f::ZERO,
            1.0,
        )
        .unwrap(),
    )
    .unwrap();
    app
}

fn everywhere() -> Bounds {
    BoundingSphere::new(Point3d::ZERO, 100.0).into()
}

/// A universe seeing `scene` from `eye`, looking at the origin.
fn universe(scene: &BranchGroup, eye: DVec3) -> SimpleUniverse {
    let u = SimpleUniverse::new().unwrap();
    let mut t = Transform3D::new();
    t.look_at(eye, DVec3::ZERO, DVec3::Y).unwrap();
    t.invert().unwrap();
    u.get_viewing_platform()
        .get_view_platform_transform()
        .set_transform(&t)
        .unwrap();
    u.add_branch_graph(scene).unwrap();
    u
}

/// The floor y = 0 over [−2, 2]², normals up.
fn floor() -> Shape3D {
    let g = QuadArray::new(4, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
    g.set_coordinates(
        0,
        &[
            Point3f::new(-2.0, 0.0, 2.0),
            Point3f::new(2.0, 0.0, 2.0),
            Point3f::new(2.0, 0.0, -2.0),
            Point3f::new(-2.0, 0.0, -2.0),
        ],
    )
    .unwrap();
    g.set_normals(0, &[Vector3f::Y; 4]).unwrap();
    Shape3D::new(Some(g), Some(matte(0.8)))
}

/// A cube of half-size 0.3 from y = 0.3 to 0.9 over the floor, under a light shining
/// straight down: its shadow is the square |x|, |z| < 0.3 of the floor, and the light's map
/// stores the cube's top face (y = 0.9, the face it turns towards the light) over it.
#[test]
fn the_probe_shows_the_depths_the_shadow_test_compared() {
    let scene = BranchGroup::new();
    scene.add_child(&floor()).unwrap();
    let mut t = Transform3D::new();
    t.set_translation(DVec3::new(0.0, 0.6, 0.0));
    let tg = TransformGroup::with_transform(&t).unwrap();
    tg.add_child(&Box::with_size(0.3, 0.3, 0.3, Some(matte(0.8))).unwrap())
        .unwrap();
    scene.add_child(&tg).unwrap();
    let light =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, -1.0, 0.0)).unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    let shadow = ShadowAttributes::new();
    shadow.set_filter(ShadowFilter::Hard).unwrap();
    light.set_shadow(Some(&shadow)).unwrap();
    scene.add_child(&light).unwrap();
    // Low enough that the floor under the floating cube shows.
    let u = universe(&scene, DVec3::new(0.0, 1.6, 4.0));
    let mut r = Renderer::new(RenderOptions {
        shade_override: Some(ShadeModel::Phong),
        ..RenderOptions::default()
    });
    let snap = r.snapshot(u.get_locale(), u.get_viewer().get_view(), W, H);
    r.render_snapshot(&snap);
    let world_from_eye = snap.camera.view.matrix().inverse();
    let (mut inside, mut outside) = (0, 0);
    for y in 0..H {
        for x in 0..W {
            let Some(p) = r.probe(&snap, x, y) else {
                continue;
            };
            if p.shape != 0 {
                continue;
            }
            let e = p.at_pixel.as_ref().unwrap();
            let w = world_from_eye.transform_point3(e.position.as_dvec3());
            let share = &e.lights[0];
            let (ax, az) = (w.x.abs(), w.z.abs());
            if ax < 0.25 && az < 0.25 {
                inside += 1;
                assert_eq!(share.shadow, 0.0, "({x}, {y}) at {w}");
                let test = share.shadow_test.expect("the map covers the shadow");
                let stored = test.stored.expect("the cube is stored there");
                assert!(stored < test.fragment - test.bias, "{test:?}");
                // The light sees the cube's top face 0.9 above the floor.
                let gap = test.fragment - stored;
                assert!((gap - 0.9).abs() < 0.02, "({x}, {y}): {test:?}");
                assert_eq!(test.factor, share.shadow);
            } else if ax > 0.35 || az > 0.35 {
                outside += 1;
                assert_eq!(share.shadow, 1.0, "({x}, {y}) at {w}");
                if let Some(t) = share.shadow_test {
                    assert!(t.stored.is_none_or(|s| s >= t.fragment - t.bias), "{t:?}");
                }
            }
        }
    }
    assert!(
        inside > 100 && outside > 1000,
        "{inside} pixels in the shadow, {outside} out of it"
    );
}

/// `n` full-canvas squares facing the viewer at z = −1 … −n·0.1 − 0.9, drawn back to front
/// (each nearer than the last, so every fragment passes the depth test), lit per pixel.
fn layers(n: usize) -> SimpleUniverse {
    let scene = BranchGroup::new();
    for i in 0..n {
        let z = -1.0 - 0.1 * (n - 1 - i) as f32;
        let g = QuadArray::new(4, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
        g.set_coordinates(
            0,
            &[
                Point3f::new(-50.0, -50.0, z),
                Point3f::new(50.0, -50.0, z),
                Point3f::new(50.0, 50.0, z),
                Point3f::new(-50.0, 50.0, z),
            ],
        )
        .unwrap();
        g.set_normals(0, &[Vector3f::Z; 4]).unwrap();
        scene
            .add_child(&Shape3D::new(Some(g), Some(matte(0.5))))
            .unwrap();
    }
    let light =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, -1.0)).unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    scene.add_child(&light).unwrap();
    universe(&scene, DVec3::new(0.0, 0.0, 2.0))
}

fn render(u: &SimpleUniverse, options: RenderOptions) -> (Renderer, j3d_render::Snapshot, u64) {
    let mut r = Renderer::new(options);
    let snap = r.snapshot(u.get_locale(), u.get_viewer().get_view(), W, H);
    let shaded = r.render_snapshot(&snap).stats.fragments_shaded;
    (r, snap, shaded)
}

#[test]
fn forward_shades_every_layer_and_deferred_each_pixel_once() {
    let u = layers(5);
    let phong = RenderOptions {
        shade_override: Some(ShadeModel::Phong),
        count_shading: true,
        ..RenderOptions::default()
    };
    let (forward, _, forward_shaded) = render(&u, phong);
    let (deferred, _, deferred_shaded) = render(
        &u,
        RenderOptions {
            deferred: true,
            ..phong
        },
    );
    let (fc, dc) = (
        forward.shade_counts().unwrap(),
        deferred.shade_counts().unwrap(),
    );
    assert_eq!(fc.size(), (W, H));
    for y in 0..H {
        for x in 0..W {
            assert_eq!(fc.get(x, y), 5, "forward at ({x}, {y})");
            assert_eq!(dc.get(x, y), 1, "deferred at ({x}, {y})");
        }
    }
    assert_eq!(fc.total(), forward_shaded);
    assert_eq!(dc.total(), deferred_shaded);
    assert_eq!(forward_shaded, 5 * (W * H) as u64);
    assert_eq!(deferred_shaded, (W * H) as u64);
    // Counting changes nothing in the picture, and off it counts nothing.
    let (mut plain, snap, _) = render(
        &u,
        RenderOptions {
            count_shading: false,
            ..phong
        },
    );
    assert!(plain.shade_counts().is_none());
    let image = plain.render_snapshot(&snap).image.clone();
    let (mut counted, snap, _) = render(&u, phong);
    assert!(counted.render_snapshot(&snap).image == &image);
}

#[test]
fn layers_shaded_at_once_are_each_counted() {
    // The layers as the scene says (Gouraud), drawn back to front: every one is shaded.
    let u = layers(3);
    let (r, _, shaded) = render(
        &u,
        RenderOptions {
            count_shading: true,
            ..RenderOptions::default()
        },
    );
    let counts = r.shade_counts().unwrap();
    assert_eq!(counts.get(W / 2, H / 2), 3);
    assert_eq!(counts.total(), shaded);
    // Off the canvas: nothing.
    assert_eq!(counts.get(W, 0), 0);
}

#[test]
fn the_gbuffer_holds_each_visible_pixels_normal_depth_and_albedo() {
    let u = layers(3);
    let (r, snap, _) = render(
        &u,
        RenderOptions {
            deferred: true,
            ..RenderOptions::default()
        },
    );
    let g = r.gbuffer(&snap);
    assert_eq!(g.size(), (W, H));
    let t = g.texel(W / 2, H / 2).expect("a surface");
    // The nearest layer (the last drawn) at z = −1, seen from z = 2: 3 units away.
    assert_eq!(t.shape, 2);
    assert!((t.normal - Vec3::Z).length() < 1e-5, "{t:?}");
    assert!((t.position.z + 3.0).abs() < 1e-4, "{t:?}");
    assert_eq!(t.albedo, Vec3::splat(0.5));
    let d = g.depth(W / 2, H / 2);
    assert!(d > 0.0 && d < 1.0, "{d}");
    // A forward frame keeps its depths but no G-buffer.
    let (r, snap, _) = render(&u, RenderOptions::default());
    let g = r.gbuffer(&snap);
    assert!(g.texel(W / 2, H / 2).is_none());
    assert_eq!(g.depth(W / 2, H / 2), d);
}
