//! The ray tracer (j3d_raytrace) against the rasterizer and against analytic answers.
//!
//! * Consistency: with depth 1 and no shadows, a ray-traced picture is the rasterizer's
//!   per-pixel Phong picture within ±1 level except on silhouette pixels, for every lecture
//!   port and scene file (`-- --nocapture` prints the counts).
//! * Optics: a glass slab shifts a ray by Snell's law; a mirror sphere shows the analytic
//!   reflection of a checkerboard; two facing mirrors add `e·r^k` per bounce, so the energy
//!   added never grows with depth.
//! * Robustness: degenerate triangles give no NaN and no panic; the picture is the same for
//!   any number of threads; bad options are refused.

use crate::common::*;
use glam::{Vec2, Vec3};
use image::RgbImage;
use j3d::core::*;
use j3d::raytrace::camera_rays::primary_ray;
use j3d::raytrace::ray_tree::TreeRecorder;
use j3d::raytrace::whitted::{Level, Whitted};
use j3d::raytrace::{
    Branch, BvhCache, Progress, Ray, RayTraceError, RayTraceOptions, RayTracer, TraceScene,
};
use j3d::render::{RenderOptions, Renderer, Snapshot, Texels, Transparency};
use j3d::utils::universe::SimpleUniverse;
use std::cell::Cell;

/// Ray traces `u` with `options`.
fn trace(u: &SimpleUniverse, (w, h): (u32, u32), t: f64, options: RayTraceOptions) -> RgbImage {
    let tracer = RayTracer::new(options).unwrap();
    let frame = tracer
        .render(
            u.get_locale(),
            u.get_viewer().get_view(),
            (w, h),
            t,
            &Progress::default(),
        )
        .unwrap();
    image::DynamicImage::ImageRgba8(frame.image).to_rgb8()
}

/// Depth 1, no shadows: the local illumination of what the eye sees.
fn local_only() -> RayTraceOptions {
    RayTraceOptions {
        depth: 1,
        shadows: false,
        ..Default::default()
    }
}

/// What each pixel centre sees (culled as the rasterizer culls), through BLENDED and
/// SCREEN_DOOR surfaces up to the first opaque one: each shape, and for a shape with
/// per-vertex colours the triangle too (its edges may be colour edges).
fn seen(snap: &Snapshot) -> Vec<Vec<(usize, u32)>> {
    let scene = TraceScene::new(snap);
    let cam = &snap.camera;
    let mut ids = Vec::new();
    for y in 0..cam.height {
        for x in 0..cam.width {
            let mut ray = primary_ray(cam, Vec2::new(x as f32 + 0.5, y as f32 + 0.5));
            let mut layers = Vec::new();
            while let Some(h) = scene.closest(&ray, true) {
                let s = scene.surface(&ray, &h);
                let app = &snap.shapes[s.shape].appearance;
                layers.push((s.shape, if app.vertex_colors { h.triangle } else { 0 }));
                if app.transparency == Transparency::Opaque || layers.len() == 8 {
                    break;
                }
                ray.t_min = h.t * (1.0 + 1e-5);
            }
            ids.push(layers);
        }
    }
    ids
}

/// Whether the nearest shape at a pixel has a cube-map texture.
fn cube_mapped(snap: &Snapshot, seen: &[(usize, u32)]) -> bool {
    seen.first().is_some_and(|&(s, _)| {
        snap.shapes[s]
            .appearance
            .texturing
            .as_ref()
            .is_some_and(|t| matches!(*t.texels, Texels::CubeMap(_)))
    })
}

/// Pixels whose 3×3 neighbourhood sees more than one thing: the silhouettes (a shape and
/// another, or the background) and the colour edges between triangles of vertex-coloured
/// shapes, where the rasterizer's top-left rule and the ray's inside test may pick
/// different sides.
fn edges(ids: &[Vec<(usize, u32)>], w: u32, h: u32) -> Vec<bool> {
    let at = |x: i64, y: i64| {
        let (x, y) = (x.clamp(0, w as i64 - 1), y.clamp(0, h as i64 - 1));
        &ids[(y * w as i64 + x) as usize]
    };
    (0..h as i64)
        .flat_map(|y| (0..w as i64).map(move |x| (x, y)))
        .map(|(x, y)| {
            let me = at(x, y);
            (-1..=1).any(|dy| (-1..=1).any(|dx| at(x + dx, y + dy) != me))
        })
        .collect()
}

/// The frame of `u` at `t` as the ray tracer sees it: the snapshot without what it leaves
/// out (lines, points, shapes drawn as lines or points), so that the rasterizer draws the
/// same triangles.
fn triangles_only(u: &SimpleUniverse, (w, h): (u32, u32), t: f64) -> Snapshot {
    let (locale, view) = (u.get_locale(), u.get_viewer().get_view());
    run_behaviors(locale, view, t);
    let mut snap = Snapshot::take(locale, view, w, h);
    snap.shapes
        .retain(|s| s.appearance.polygon_mode == PolygonAttributes::POLYGON_FILL);
    for s in &mut snap.shapes {
        if !s.mesh.lines.is_empty() || !s.mesh.points.is_empty() {
            let mut mesh = (*s.mesh).clone();
            mesh.lines.clear();
            mesh.points.clear();
            s.mesh = std::sync::Arc::new(mesh);
        }
    }
    snap
}

/// How a depth-1 ray-traced frame differs from the per-pixel Phong raster frame.
#[derive(Debug)]
struct Mismatch {
    /// Pixels differing by more than 1 level.
    over: usize,
    /// Of them, those off the silhouettes and colour edges.
    inside: usize,
    /// Of those, the pixels of cube-mapped shapes (reported, not held to ±1: a direction
    /// near a face seam may pick the other face, and λ comes from the rasterizer's snapped
    /// screen positions).
    cube_mapped: usize,
    /// The largest difference off the edges, and where.
    worst: (u8, (u32, u32)),
}

fn compare(u: &SimpleUniverse, size: (u32, u32), t: f64) -> Mismatch {
    let mut snap = triangles_only(u, size, t);
    // The depth-1 tracer here casts no shadow rays: the rasterizer draws no shadow maps.
    for light in &mut snap.lights {
        light.values.shadow = None;
    }
    let mut raster = Renderer::new(RenderOptions {
        shade_override: Some(ShadeModel::Phong),
        ..Default::default()
    });
    let ours =
        image::DynamicImage::ImageRgba8(raster.render_snapshot(&snap).image.clone()).to_rgb8();
    let tracer = RayTracer::new(local_only()).unwrap();
    let traced = tracer.trace(&snap, &Progress::default()).unwrap().image;
    let seen = seen(&snap);
    let edge = edges(&seen, size.0, size.1);
    let mut m = Mismatch {
        over: 0,
        inside: 0,
        cube_mapped: 0,
        worst: (0, (0, 0)),
    };
    for (x, y, p) in ours.enumerate_pixels() {
        let q = traced.get_pixel(x, y);
        let d = (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap();
        if d > 1 {
            m.over += 1;
            let k = (y * size.0 + x) as usize;
            if !edge[k] {
                m.inside += 1;
                if cube_mapped(&snap, &seen[k]) {
                    m.cube_mapped += 1;
                    continue;
                }
                if std::env::var_os("J3D_RT_DEBUG").is_some() {
                    println!("  ({x}, {y}): raster {:?} traced {:?}", p.0, q.0);
                }
                if d > m.worst.0 {
                    m.worst = (d, (x, y));
                }
            }
        }
    }
    m
}

#[test]
fn depth_one_equals_per_pixel_phong_off_the_silhouettes() {
    let size = (160, 120);
    let mut report = Vec::new();
    let frames = every_scene();
    for (name, u, t) in &frames {
        let m = compare(u, size, *t);
        println!(
            "{name:<28} |d|>1: {:>5} pixels, {:>4} off the edges ({} cube-mapped; worst other {} at {:?})",
            m.over, m.inside, m.cube_mapped, m.worst.0, m.worst.1
        );
        report.push((name.clone(), m));
    }
    let bad: Vec<_> = report
        .iter()
        .filter(|r| r.1.inside > r.1.cube_mapped)
        .collect();
    assert!(bad.is_empty(), "differences off the edges: {bad:#?}");
}

/// An unlit appearance of colour `c` with these optics.
fn unlit(c: Color3f, optics: Option<OpticalAttributes>) -> Appearance {
    let a = Appearance::new();
    a.set_coloring_attributes(
        ColoringAttributes::with_color(c, ColoringAttributes::SHADE_GOURAUD).unwrap(),
    )
    .unwrap();
    if let Some(o) = optics {
        a.set_optical_attributes(o).unwrap();
    }
    a
}

/// A quad with corners `p` (counter-clockwise seen from its front), per-vertex colours
/// `colors` (or none) and an appearance.
fn quad(p: [Point3f; 4], colors: Option<[Color3f; 4]>, app: Appearance) -> Shape3D {
    let format = GeometryArray::COORDINATES
        | if colors.is_some() {
            GeometryArray::COLOR_3
        } else {
            0
        };
    let g = QuadArray::new(4, format).unwrap();
    g.set_coordinates(0, &p).unwrap();
    if let Some(c) = colors {
        g.set_colors3(0, &c).unwrap();
    }
    Shape3D::new(Some(g), Some(app))
}

/// A universe in the standard frame (eye at z = 2.414 looking down −z) over `children`, with
/// a Background of colour `sky`.
fn universe(children: &[&Node], sky: Color3f) -> SimpleUniverse {
    let scene = BranchGroup::new();
    for c in children {
        scene.add_child(*c).unwrap();
    }
    let bg = Background::with_color(sky).unwrap();
    bg.set_application_bounds(Bounds::from(BoundingSphere::max()))
        .unwrap();
    scene.add_child(&bg).unwrap();
    j3d::lectures::frame::standard_universe(&scene, &BranchGroup::new()).unwrap()
}

/// The snapshot of `u` on a `w × h` canvas.
fn snapshot(u: &SimpleUniverse, w: u32, h: u32) -> Snapshot {
    Snapshot::take(u.get_locale(), u.get_viewer().get_view(), w, h)
}

/// A recursion over `scene` to `max_depth`, every ray cast (minimum contribution 0), no
/// shadow rays.
fn whitted<'s, 'a>(scene: &'s TraceScene<'a>, max_depth: u32) -> Whitted<'s, 'a> {
    Whitted {
        scene,
        lighting: Default::default(),
        max_depth,
        min_contribution: 0.0,
        shadows: false,
        counts: Cell::new([0; 3]),
    }
}

/// The standard frame's eye in virtual-world coordinates (nominal viewing transform).
const EYE_Z: f32 = 2.414_213_6;

/// A glass slab (index 1.5, k_t = 1, black itself) between z = −0.1 and 0.1, and behind it at
/// z = −1 an unlit plane whose red channel is (x + 4)/8: the radiance of a ray through the
/// slab says exactly where it lands. Snell: inside, sin θ_t = sin θ / 1.5; the ray leaves
/// parallel to itself, shifted by 0.2·(tan θ − tan θ_t) along x.
#[test]
fn a_glass_slab_shifts_a_ray_by_snells_law() {
    let glass = unlit(
        Color3f::ZERO,
        Some(OpticalAttributes::with_values(0.0, 1.0, 1.5).unwrap()),
    );
    let slab = j3d::utils::geometry::Box::with_size(3.0, 3.0, 0.1, Some(glass)).unwrap();
    let red = |x: f32| Color3f::new((x + 4.0) / 8.0, 0.0, 0.0);
    let plane = quad(
        [(-4.0, -4.0), (4.0, -4.0), (4.0, 4.0), (-4.0, 4.0)].map(|(x, y)| Point3f::new(x, y, -1.0)),
        Some([red(-4.0), red(4.0), red(4.0), red(-4.0)]),
        unlit(Color3f::ONE, None),
    );
    let u = universe(&[slab.as_ref(), plane.as_ref()], Color3f::ZERO);
    let snap = snapshot(&u, 8, 8);
    let scene = TraceScene::new(&snap);
    let w = whitted(&scene, 3);
    for degrees in [0.0f32, 10.0, 30.0, 45.0] {
        let theta = degrees.to_radians();
        let theta_t = (theta.sin() / 1.5).asin();
        // From (0, 0, 1) in the world, in eye coordinates.
        let origin = Vec3::new(0.0, 0.0, 1.0 - EYE_Z);
        let ray = Ray::new(
            origin,
            Vec3::new(theta.sin(), 0.0, -theta.cos()),
            0.0,
            f32::INFINITY,
        );
        let lands = 0.9 * theta.tan() + 0.2 * theta_t.tan() + 0.9 * theta.tan();
        let got = w.radiance(&ray, Level::primary((0, 0)), Vec3::ZERO);
        let x = got.x * 8.0 - 4.0;
        assert!(
            (x - lands).abs() < 1e-5,
            "{degrees}°: lands at {x}, Snell says {lands}"
        );
        let straight = 2.0 * theta.tan();
        if degrees > 0.0 {
            assert!((straight - x - 0.2 * (theta.tan() - theta_t.tan())).abs() < 1e-5);
        }
    }
}

/// Inside glass (index 1.5) a ray meets the face at θ: below the critical angle
/// asin(1/1.5) = 41.8° it leaves and sees the green sky; beyond it reflects totally, back
/// and forth between the faces, until the depth limit ends it in the black glass.
#[test]
fn beyond_the_critical_angle_the_ray_reflects_totally() {
    let glass = unlit(
        Color3f::ZERO,
        Some(OpticalAttributes::with_values(0.0, 1.0, 1.5).unwrap()),
    );
    let slab = j3d::utils::geometry::Box::with_size(10.0, 10.0, 0.1, Some(glass)).unwrap();
    let u = universe(&[slab.as_ref()], Color3f::new(0.0, 1.0, 0.0));
    let snap = snapshot(&u, 8, 8);
    let scene = TraceScene::new(&snap);
    let w = whitted(&scene, 6);
    let critical = (1.0f32 / 1.5).asin().to_degrees();
    for (degrees, sky) in [
        (critical - 1.0, true),
        (critical + 1.0, false),
        (70.0, false),
    ] {
        let theta = degrees.to_radians();
        let ray = Ray::new(
            Vec3::new(0.0, 0.0, -EYE_Z),
            Vec3::new(theta.sin(), 0.0, theta.cos()),
            0.0,
            f32::INFINITY,
        );
        // Depth 2: a ray already inside the glass, which sees both sides of every face.
        let level = Level {
            depth: 2,
            ..Level::primary((0, 0))
        };
        let got = w.radiance(&ray, level, snap.clear_color);
        let expected = if sky {
            Vec3::new(0.0, 1.0, 0.0)
        } else {
            Vec3::ZERO
        };
        assert!((got - expected).length() < 1e-6, "{degrees}°: {got}");
    }
}

/// Two parallel mirrors (k_r = 0.8, each glowing 0.1) facing each other, the eye between
/// them looking straight at one: the ray bounces back and forth and collects
/// I_d = 0.1·(1 + 0.8 + … + 0.8^(d−1)) at depth d. What each level adds never grows.
#[test]
fn energy_never_grows_with_depth() {
    let mirror = || Some(OpticalAttributes::with_values(0.8, 0.0, 1.0).unwrap());
    let glow = Color3f::splat(0.1);
    let corners = |z: f32| {
        [(-5.0, -5.0), (5.0, -5.0), (5.0, 5.0), (-5.0, 5.0)].map(|(x, y)| Point3f::new(x, y, z))
    };
    let front = quad(corners(0.0), None, unlit(glow, mirror()));
    let mut back_corners = corners(3.0);
    back_corners.reverse();
    let back = quad(back_corners, None, unlit(glow, mirror()));
    let u = universe(&[front.as_ref(), back.as_ref()], Color3f::ZERO);
    let snap = snapshot(&u, 1, 1);
    let scene = TraceScene::new(&snap);
    let ray = primary_ray(&snap.camera, Vec2::new(0.5, 0.5));
    let mut previous = (0.0f32, f32::INFINITY);
    for depth in 1..=30 {
        let got = whitted(&scene, depth)
            .radiance(&ray, Level::primary((0, 0)), Vec3::ZERO)
            .x;
        let analytic = 0.1 * (1.0 - 0.8f32.powi(depth as i32)) / 0.2;
        assert!(
            (got - analytic).abs() < 1e-5,
            "depth {depth}: {got}, analytic {analytic}"
        );
        let added = got - previous.0;
        assert!(
            added <= previous.1 + 1e-7,
            "depth {depth} adds {added} after {}",
            previous.1
        );
        previous = (got, added);
    }
}

/// A mirror sphere (k_r = 1, black itself) over an unlit black-and-white checkerboard under
/// a blue sky, compared with the analytic reflection: the exact sphere, the exact normal,
/// `r = d − 2(d·n)n`, the plane y = −1. The sphere is tessellated (128 divisions, normals
/// interpolated), so a pixel whose reflected ray lands within a hair of a checker edge may
/// fall on the other side: the pixels off the sphere's rim must match exactly except for
/// those, and the test asserts at least 98% of them do (it prints the count).
#[test]
fn a_mirror_sphere_reflects_the_checkerboard_analytically() {
    let mirror = unlit(
        Color3f::ZERO,
        Some(OpticalAttributes::with_values(1.0, 0.0, 1.0).unwrap()),
    );
    let sphere = j3d::utils::geometry::Sphere::with_divisions(
        0.5,
        j3d::utils::geometry::Primitive::GENERATE_NORMALS,
        128,
        Some(mirror),
    )
    .unwrap();
    let checker = |x: f32, z: f32| ((x / 0.5).floor() + (z / 0.5).floor()) as i64 % 2 == 0;
    let (mut coords, mut colors) = (Vec::new(), Vec::new());
    for i in -8..8 {
        for k in -12..4 {
            let (x, z) = (i as f32 * 0.5, k as f32 * 0.5);
            for (dx, dz) in [(0.0, 0.5), (0.5, 0.5), (0.5, 0.0), (0.0, 0.0)] {
                coords.push(Point3f::new(x + dx, -1.0, z + dz));
            }
            let c = if checker(x + 0.25, z + 0.25) {
                Color3f::ONE
            } else {
                Color3f::ZERO
            };
            colors.extend([c; 4]);
        }
    }
    let g = QuadArray::new(
        coords.len() as i32,
        GeometryArray::COORDINATES | GeometryArray::COLOR_3,
    )
    .unwrap();
    g.set_coordinates(0, &coords).unwrap();
    g.set_colors3(0, &colors).unwrap();
    let floor = Shape3D::new(Some(g), Some(unlit(Color3f::ONE, None)));
    let sky = Color3f::new(0.0, 0.0, 1.0);
    let u = universe(&[sphere.as_ref(), floor.as_ref()], sky);
    let (w, h) = (200, 200);
    let traced = trace(
        &u,
        (w, h),
        0.0,
        RayTraceOptions {
            depth: 2,
            shadows: false,
            ..Default::default()
        },
    );
    let snap = snapshot(&u, w, h);
    let centre = Vec3::new(0.0, 0.0, -EYE_Z);
    let (mut total, mut same) = (0, 0);
    for y in 0..h {
        for x in 0..w {
            let ray = primary_ray(&snap.camera, Vec2::new(x as f32 + 0.5, y as f32 + 0.5));
            let d = ray.dir.normalize();
            // The exact sphere: |o + t·d − c| = 0.5.
            let oc = ray.origin - centre;
            let b = oc.dot(d);
            let disc = b * b - (oc.length_squared() - 0.25);
            if disc <= 0.0 {
                continue;
            }
            let p = ray.origin + d * (-b - disc.sqrt());
            let n = (p - centre) / 0.5;
            if n.dot(-d) < 0.3 {
                continue; // the rim, where the tessellation shows
            }
            let r = d - 2.0 * d.dot(n) * n;
            // The floor y = −1 in eye coordinates (the eye is at y = 0).
            let expected = if r.y < 0.0 {
                let t = (-1.0 - p.y) / r.y;
                let q = p + r * t;
                let (xw, zw) = (q.x, q.z + EYE_Z);
                if (-4.0..4.0).contains(&xw) && (-6.0..2.0).contains(&zw) {
                    if checker(xw, zw) {
                        [255, 255, 255]
                    } else {
                        [0, 0, 0]
                    }
                } else {
                    [0, 0, 255]
                }
            } else {
                [0, 0, 255]
            };
            total += 1;
            same += usize::from(traced.get_pixel(x, y).0 == expected);
        }
    }
    println!("mirror sphere: {same} of {total} pixels as the analytic reflection");
    assert!(total > 5000);
    assert!(same * 100 >= total * 98, "{same} of {total}");
}

/// Zero-area, collinear and needle triangles, and zero normals, on reflective and
/// refractive surfaces: every radiance is finite and nothing panics.
#[test]
fn degenerate_triangles_give_no_nan() {
    let p = |x: f32, y: f32, z: f32| Point3f::new(x, y, z);
    let mut coords = vec![
        p(0.0, 0.0, 0.0),
        p(0.0, 0.0, 0.0),
        p(0.0, 0.0, 0.0), // a point
        p(-1.0, 0.0, 0.0),
        p(0.0, 0.0, 0.0),
        p(1.0, 0.0, 0.0), // a line
        p(-1.0, -0.5, 0.0),
        p(1.0, -0.5, 1e-7),
        p(1.0, -0.5, 0.0), // a needle
        p(-1.0, 0.3, 0.0),
        p(1.0, 0.3, 0.0),
        p(1e-6, 0.3 + 1e-7, 0.0), // another needle
    ];
    for k in 0..40 {
        let a = k as f32 * 0.3;
        let q = p(a.cos() * 0.5, a.sin() * 0.5, -0.2);
        coords.extend([
            q,
            p(q.x + 1e-6, q.y, q.z),
            p(q.x, q.y + 1e-6 * (k % 2) as f32, q.z),
        ]);
    }
    let g = TriangleArray::new(
        coords.len() as i32,
        GeometryArray::COORDINATES | GeometryArray::NORMALS,
    )
    .unwrap();
    g.set_coordinates(0, &coords).unwrap();
    let normals: Vec<Vector3f> = (0..coords.len())
        .map(|i| {
            if i % 3 == 0 {
                Vector3f::ZERO
            } else {
                Vector3f::Z
            }
        })
        .collect();
    g.set_normals(0, &normals).unwrap();
    let app = Appearance::new();
    app.set_material(Material::new()).unwrap();
    app.set_optical_attributes(OpticalAttributes::with_values(0.5, 0.5, 1.5).unwrap())
        .unwrap();
    let pa = PolygonAttributes::new();
    pa.set_cull_face(PolygonAttributes::CULL_NONE).unwrap();
    app.set_polygon_attributes(pa).unwrap();
    let shape = Shape3D::new(Some(g), Some(app));
    let light =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, -1.0)).unwrap();
    light
        .set_influencing_bounds(Bounds::from(BoundingSphere::max()))
        .unwrap();
    let u = universe(&[shape.as_ref(), light.as_ref()], Color3f::splat(0.5));
    let (w, h) = (64, 64);
    let snap = snapshot(&u, w, h);
    let scene = TraceScene::new(&snap);
    let mut tracer = whitted(&scene, 8);
    tracer.shadows = true;
    for y in 0..h {
        for x in 0..w {
            let ray = primary_ray(&snap.camera, Vec2::new(x as f32 + 0.5, y as f32 + 0.5));
            let c = tracer.radiance(&ray, Level::primary((x, y)), snap.clear_color);
            assert!(c.is_finite(), "pixel ({x}, {y}): {c}");
        }
    }
    trace(
        &u,
        (w, h),
        0.0,
        RayTraceOptions {
            depth: 8,
            samples: 3,
            ..Default::default()
        },
    );
}

/// Each pixel is computed by one task from its own samples: 1 and 3 threads give the same
/// bytes, with several samples per pixel and deep rays.
#[test]
fn ray_traced_pictures_do_not_depend_on_the_thread_count() {
    let u = (j3d::lectures::find("ray_tracing_example").unwrap().build)().unwrap();
    let options = RayTraceOptions {
        depth: 6,
        samples: 2,
        ..Default::default()
    };
    let in_pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| trace(&u, (97, 75), 0.0, options))
    };
    assert_eq!(in_pool(1), in_pool(3));
}

/// The golden of RayTracingExample ray traced at depth 5 with 2×2 samples (looked at:
/// the mirror sphere on the left shows the floor below its equator and the glass sphere in
/// it, the glass sphere on the right shows the floor upside down, both cast hard shadows).
/// Regenerate on purpose only: `J3D_UPDATE_GOLDEN=1 cargo test --test integration raytrace`.
#[test]
fn ray_tracing_example_golden() {
    let u = (j3d::lectures::find("ray_tracing_example").unwrap().build)().unwrap();
    let ours = trace(
        &u,
        (300, 300),
        0.0,
        RayTraceOptions {
            depth: 5,
            samples: 2,
            ..Default::default()
        },
    );
    let path = root().join("tests/golden/raytrace/ray_tracing_example.png");
    if std::env::var_os("J3D_UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        ours.save(&path).unwrap();
        return;
    }
    let d = diff(&ours, &load(&path));
    if d.max != 0 {
        save_for_inspection("raytrace_ray_tracing_example", &ours);
    }
    assert_eq!(d.max, 0, "differs from its golden: {d:?}");
}

#[test]
fn bad_options_are_refused_and_a_frame_can_be_cancelled() {
    for (options, message) in [
        (
            RayTraceOptions {
                depth: 0,
                ..Default::default()
            },
            "ray depth 0",
        ),
        (
            RayTraceOptions {
                depth: 65,
                ..Default::default()
            },
            "ray depth 65",
        ),
        (
            RayTraceOptions {
                samples: 0,
                ..Default::default()
            },
            "samples 0",
        ),
        (
            RayTraceOptions {
                samples: 65,
                ..Default::default()
            },
            "samples 65",
        ),
        (
            RayTraceOptions {
                min_contribution: f32::NAN,
                ..Default::default()
            },
            "minimum contribution NaN",
        ),
    ] {
        let e = RayTracer::new(options).unwrap_err().to_string();
        assert!(e.starts_with(message), "{e}");
    }
    let u = (j3d::lectures::find("ray_tracing_example").unwrap().build)().unwrap();
    let progress = Progress::default();
    progress.cancel();
    let e = RayTracer::default()
        .render(
            u.get_locale(),
            u.get_viewer().get_view(),
            (64, 64),
            0.0,
            &progress,
        )
        .err();
    assert_eq!(e, Some(RayTraceError::Cancelled));
    let e = RayTracer::default()
        .render(
            u.get_locale(),
            u.get_viewer().get_view(),
            (0, 64),
            0.0,
            &Progress::default(),
        )
        .err()
        .unwrap();
    assert!(e.to_string().contains("canvas size 0x64"), "{e}");
}

#[test]
fn the_command_refuses_bad_ray_tracing_flags() {
    for args in [
        &["--renderer", "raytrace", "--depth", "0"][..],
        &["--renderer", "raytrace", "--depth", "65"],
        &["--renderer", "raytrace", "--samples", "0"],
        &["--renderer", "raytrace", "--samples", "65"],
        &["--renderer", "pathtrace"],
        &["--depth", "3"],
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_j3d"))
            .args(["render", "lighting_example", "-o", "/nonexistent/never.png"])
            .args(args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    }
}

/// `j3d bench -w R2` casts the rays of shared/perf/raycast on W1's geometry through the
/// toolkit's BVH: Embree finds 257,735 hits with triangle ids adding up to 420,154,853, and
/// so must we (to within a ray that grazes an edge two triangles share: one id apart).
#[test]
fn the_r2_workload_hits_what_embree_hits() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_j3d"))
        .args(["bench", "-w", "R2", "-n", "1"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let line = String::from_utf8_lossy(&out.stdout).into_owned();
    let field = |k: &str| -> u64 {
        let v = line.split(' ').find_map(|f| f.strip_prefix(k)).unwrap();
        v.trim().parse().unwrap()
    };
    assert_eq!(field("rays="), 921_600, "{line}");
    assert_eq!(field("hits="), 257_735, "{line}");
    assert!(field("checksum=").abs_diff(420_154_853) <= 1, "{line}");
}

/// Issue 12's cross-check: the rasterizer's shadow maps (one-tap, hard) against the ray
/// tracer's shadow rays (depth 1), per-pixel Phong, on the scenes that cast shadows. Off the
/// silhouettes and more than a pixel from any shadow edge (where either renderer's shadow
/// starts or ends), the pictures agree within one level on nearly every pixel; the share is
/// printed for the record.
#[test]
fn shadow_maps_agree_with_ray_traced_shadows_off_their_edges() {
    let size = (320, 240);
    let scenes: Vec<(&str, SimpleUniverse, f64)> = vec![
        (
            "shadow_example",
            (j3d::lectures::find("shadow_example").unwrap().build)().unwrap(),
            2000.0,
        ),
        (
            "shadows.ron",
            j3d::scene::load(&root().join("examples/scenes/shadows.ron"))
                .unwrap()
                .universe,
            0.0,
        ),
    ];
    for (name, u, t) in &scenes {
        let mut snap = triangles_only(u, size, *t);
        let mut unshadowed = triangles_only(u, size, *t);
        for light in &mut unshadowed.lights {
            light.values.shadow = None;
        }
        for light in &mut snap.lights {
            if let Some(a) = &light.values.shadow {
                let hard = ShadowValues {
                    filter: ShadowFilter::Hard,
                    ..a.values()
                };
                light.values.shadow = Some(ShadowAttributes::with_values(hard).unwrap());
            }
        }
        let phong = RenderOptions {
            shade_override: Some(ShadeModel::Phong),
            ..Default::default()
        };
        let raster = |s: &Snapshot| {
            let image = Renderer::new(phong).render_snapshot(s).image.clone();
            image::DynamicImage::ImageRgba8(image).to_rgb8()
        };
        let trace = |s: &Snapshot, shadows: bool| {
            let options = RayTraceOptions {
                shadows,
                ..local_only()
            };
            let image = RayTracer::new(options).unwrap();
            let image = image.trace(s, &Progress::default()).unwrap().image;
            image::DynamicImage::ImageRgba8(image).to_rgb8()
        };
        let (mapped, lit) = (raster(&snap), raster(&unshadowed));
        let (rayed, unrayed) = (trace(&snap, true), trace(&snap, false));
        // Where each renderer darkens a pixel by a shadow, and the pixels within one of a
        // change of either.
        let dark = |a: &RgbImage, b: &RgbImage| -> Vec<bool> {
            a.pixels().zip(b.pixels()).map(|(p, q)| p != q).collect()
        };
        let (by_map, by_ray) = (dark(&mapped, &lit), dark(&rayed, &unrayed));
        let (w, h) = (size.0 as i64, size.1 as i64);
        let near_edge = |k: usize| {
            let (x, y) = (k as i64 % w, k as i64 / w);
            let at = |dx: i64, dy: i64| {
                ((y + dy).clamp(0, h - 1) * w + (x + dx).clamp(0, w - 1)) as usize
            };
            (-1..=1).any(|dy| {
                (-1..=1)
                    .any(|dx| by_map[at(dx, dy)] != by_map[k] || by_ray[at(dx, dy)] != by_ray[k])
            })
        };
        let silhouette = edges(&seen(&snap), size.0, size.1);
        let (mut compared, mut agree, mut shadowed) = (0u32, 0u32, 0u32);
        for (k, (p, q)) in mapped.pixels().zip(rayed.pixels()).enumerate() {
            if silhouette[k] || near_edge(k) {
                continue;
            }
            compared += 1;
            shadowed += u32::from(by_ray[k]);
            let d = (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap();
            agree += u32::from(d <= 1);
        }
        let share = 100.0 * agree as f64 / compared as f64;
        println!(
            "{name}: {agree} of {compared} pixels agree ({share:.2} %), {shadowed} of them in a ray-traced shadow"
        );
        assert!(
            shadowed > 1000,
            "{name}: the scene casts too little shadow to compare"
        );
        assert!(share >= 99.0, "{name}: only {share:.2} % agree");
    }
}

/// The ray tree of a pixel (`RayTracer::probe`) adds up to the rendered pixel within one
/// level, for every pixel of every lecture port and scene file (and of RayTracingExample at
/// a larger size), depth 5, one sample: the probe records the same recursion that renders.
#[test]
fn the_ray_tree_adds_up_to_the_rendered_pixel() {
    let tracer = RayTracer::default();
    let (mut probed, mut deep, mut shadowed, mut worst) = (0usize, 0usize, 0usize, 0u8);
    let mut frames = every_scene();
    let example = (j3d::lectures::find("ray_tracing_example").unwrap().build)().unwrap();
    frames.push(("ray_tracing_example 96×96".into(), example, 0.0));
    for (name, u, t) in &frames {
        let size = if name.ends_with("96×96") {
            (96, 96)
        } else {
            (40, 30)
        };
        let (locale, view) = (u.get_locale(), u.get_viewer().get_view());
        run_behaviors(locale, view, *t);
        let snap = Snapshot::take(locale, view, size.0, size.1);
        let scene = TraceScene::new(&snap);
        let image = tracer
            .trace_scene(&scene, &Progress::default(), |_| {})
            .unwrap()
            .image;
        for (x, y, p) in image.enumerate_pixels() {
            let tree = tracer.probe(&scene, x, y).unwrap();
            let sum = tree.rgb8();
            let d = (0..3).map(|c| p[c].abs_diff(sum[c])).max().unwrap();
            assert!(
                d <= 1,
                "{name} ({x}, {y}): drawn {:?}, tree adds up to {sum:?}",
                p.0
            );
            assert!((tree.sum() - tree.radiance).abs().max_element() < 1e-4);
            worst = worst.max(d);
            probed += 1;
            deep += usize::from(tree.nodes.iter().any(|n| n.depth > 1));
            shadowed += usize::from(
                tree.nodes
                    .iter()
                    .any(|n| n.shadow_rays.iter().any(|s| s.blocked)),
            );
        }
    }
    println!(
        "{probed} pixels probed over {} frames: {deep} with reflected or refracted rays, \
         {shadowed} with a blocked shadow ray; largest difference {worst} level(s)",
        frames.len()
    );
    assert!(probed > 50_000 && deep > 2_000 && shadowed > 1_000);
    assert!(tracer.probe(&scene_of_one_pixel(), 1, 0).is_none());
}

/// A snapshot of an empty scene, one pixel.
fn scene_of_one_pixel() -> TraceScene<'static> {
    let u = universe(&[], Color3f::ZERO);
    TraceScene::new(Box::leak(Box::new(snapshot(&u, 1, 1))))
}

/// Two facing mirrors (k_r = 0.8, glowing 0.1), depth 3: the tree is a chain, primary →
/// reflected → reflected, each node with one reflected child and no refracted one, the
/// contributions 0.1, 0.08 and 0.064 (`0.1 · 0.8^k`), adding up to the pixel.
#[test]
fn a_mirrors_ray_tree_has_one_reflected_child_per_node() {
    let mirror = || Some(OpticalAttributes::with_values(0.8, 0.0, 1.0).unwrap());
    let glow = Color3f::splat(0.1);
    let corners = |z: f32| {
        [(-5.0, -5.0), (5.0, -5.0), (5.0, 5.0), (-5.0, 5.0)].map(|(x, y)| Point3f::new(x, y, z))
    };
    let front = quad(corners(0.0), None, unlit(glow, mirror()));
    let mut back_corners = corners(3.0);
    back_corners.reverse();
    let back = quad(back_corners, None, unlit(glow, mirror()));
    let u = universe(&[front.as_ref(), back.as_ref()], Color3f::ZERO);
    let snap = snapshot(&u, 1, 1);
    let scene = TraceScene::new(&snap);
    let tracer = RayTracer::new(RayTraceOptions {
        depth: 3,
        min_contribution: 0.0,
        ..Default::default()
    })
    .unwrap();
    let tree = tracer.probe(&scene, 0, 0).unwrap();
    assert_eq!(tree.nodes.len(), 3);
    for (k, node) in tree.nodes.iter().enumerate() {
        let branch = if k == 0 {
            Branch::Primary
        } else {
            Branch::Reflected
        };
        assert_eq!(node.branch, branch);
        assert_eq!(node.depth, k as u32 + 1);
        assert_eq!(node.parent, k.checked_sub(1));
        let expected = 0.1 * 0.8f32.powi(k as i32);
        assert!(
            (node.contribution().x - expected).abs() < 1e-6,
            "{k}: {node:?}"
        );
        if k < 2 {
            assert_eq!(node.children, vec![k + 1]);
            let o = node.optics.unwrap();
            assert_eq!(
                (o.k_r, o.k_t, o.total_internal_reflection),
                (0.8, 0.0, false)
            );
        } else {
            assert!(node.children.is_empty() && node.optics.is_none());
        }
    }
    assert!((tree.sum().x - 0.244).abs() < 1e-6);
    let drawn = tracer
        .trace_scene(&scene, &Progress::default(), |_| {})
        .unwrap();
    assert_eq!(drawn.image.get_pixel(0, 0).0[..3], tree.rgb8());
}

/// Inside glass, beyond the critical angle, the tree records total internal reflection:
/// `k_t = 0`, all of it reflected, no refracted child; below the critical angle the ray
/// also refracts out (a refracted child that sees the sky).
#[test]
fn beyond_the_critical_angle_the_ray_tree_has_no_refracted_child() {
    let glass = unlit(
        Color3f::ZERO,
        Some(OpticalAttributes::with_values(0.0, 1.0, 1.5).unwrap()),
    );
    let slab = j3d::utils::geometry::Box::with_size(10.0, 10.0, 0.1, Some(glass)).unwrap();
    let u = universe(&[slab.as_ref()], Color3f::new(0.0, 1.0, 0.0));
    let snap = snapshot(&u, 8, 8);
    let scene = TraceScene::new(&snap);
    let w = whitted(&scene, 3);
    let critical = (1.0f32 / 1.5).asin().to_degrees();
    for (degrees, total) in [(critical - 1.0, false), (critical + 1.0, true)] {
        let theta = degrees.to_radians();
        let ray = Ray::new(
            Vec3::new(0.0, 0.0, -EYE_Z),
            Vec3::new(theta.sin(), 0.0, theta.cos()),
            0.0,
            f32::INFINITY,
        );
        let level = Level {
            depth: 2,
            ..Level::primary((0, 0))
        };
        let mut rec = TreeRecorder::default();
        let radiance =
            w.radiance_recorded(&mut rec, Branch::Refracted, &ray, level, snap.clear_color);
        let tree = rec.into_tree((0, 0), radiance);
        let root = &tree.nodes[0];
        let o = root.optics.unwrap();
        assert_eq!(o.total_internal_reflection, total, "{degrees}°");
        let branches: Vec<Branch> = root
            .children
            .iter()
            .map(|&c| tree.nodes[c].branch)
            .collect();
        if total {
            assert_eq!((o.k_r, o.k_t), (1.0, 0.0));
            assert_eq!(branches, vec![Branch::Reflected]);
        } else {
            assert_eq!((o.k_r, o.k_t), (0.0, 1.0));
            assert_eq!(branches, vec![Branch::Refracted]);
            assert_eq!(tree.nodes[root.children[0]].hit.map(|h| h.shape), None);
        }
        assert!((tree.sum() - radiance).length() < 1e-6);
    }
}

/// SimpleAnimation3D turns its cube every frame: with a `BvhCache` the first frame builds
/// every shape's BVH and the later frames build none (the trees are refitted to where the
/// shapes are now), and every frame is byte for byte the frame of a scene built from
/// scratch.
#[test]
fn an_animation_rebuilds_no_bvh_and_draws_what_a_fresh_build_draws() {
    let u = (j3d::lectures::find("simple_animation3d").unwrap().build)().unwrap();
    let (locale, view) = (u.get_locale(), u.get_viewer().get_view());
    let tracer = RayTracer::default();
    let mut cache = BvhCache::default();
    let (mut built, mut frames) = (Vec::new(), Vec::new());
    for t in [1000.0, 2300.0, 4100.0, 7000.0] {
        run_behaviors(locale, view, t);
        let snap = Snapshot::take(locale, view, 64, 48);
        let scene = TraceScene::with_cache(&snap, &mut cache);
        let frame = tracer
            .trace_scene(&scene, &Progress::default(), |_| {})
            .unwrap();
        built.push((frame.stats.shapes_built, frame.stats.shapes_traced));
        let fresh = tracer.trace(&snap, &Progress::default()).unwrap();
        assert!(
            frame.image == fresh.image,
            "t = {t}: not the fresh build's picture"
        );
        assert_eq!(fresh.stats.shapes_built, fresh.stats.shapes_traced);
        frames.push(frame.image);
    }
    println!("shapes built, traced per frame: {built:?}");
    let n = built[0].1;
    assert!(n > 0);
    assert_eq!(built, vec![(n, n), (0, n), (0, n), (0, n)]);
    assert!(frames.windows(2).any(|w| w[0] != w[1]), "the cube turns");
}

/// A shape whose geometry is replaced between frames gets a new BVH; the shape that did not
/// change keeps its own.
#[test]
fn a_new_geometry_rebuilds_the_bvh_of_its_shape_only() {
    let corners = |x: f32, z: f32| {
        [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
            .map(|(dx, y)| Point3f::new(x + dx, y, z))
    };
    let still = quad(
        corners(-0.6, 0.0),
        None,
        unlit(Color3f::new(1.0, 0.0, 0.0), None),
    );
    let changing = quad(
        corners(0.6, 0.0),
        None,
        unlit(Color3f::new(0.0, 1.0, 0.0), None),
    );
    changing
        .set_capability(Shape3D::ALLOW_GEOMETRY_WRITE)
        .unwrap();
    let u = universe(&[still.as_ref(), changing.as_ref()], Color3f::ZERO);
    let tracer = RayTracer::default();
    let mut cache = BvhCache::default();
    let frame = |cache: &mut BvhCache| {
        let snap = snapshot(&u, 32, 32);
        let scene = TraceScene::with_cache(&snap, cache);
        let image = tracer
            .trace_scene(&scene, &Progress::default(), |_| {})
            .unwrap()
            .image;
        assert_eq!(
            image,
            tracer.trace(&snap, &Progress::default()).unwrap().image
        );
        (scene.shapes_built, scene.shapes_traced)
    };
    assert_eq!(frame(&mut cache), (2, 2));
    assert_eq!(frame(&mut cache), (0, 2));
    let moved = quad(corners(0.6, -0.5), None, unlit(Color3f::ONE, None));
    changing
        .set_geometry(moved.get_geometry().unwrap())
        .unwrap();
    assert_eq!(frame(&mut cache), (1, 2));
    assert_eq!(frame(&mut cache), (0, 2));
}

/// A mirror floor (k_r = 1, black itself) under a Background image: a reflected ray sees
/// the image where a ray from the eye in its direction sees it, so pixel (x, y) of the
/// floor shows the image's pixel (x, h − 1 − y), mirrored about the horizon.
#[test]
fn a_mirror_reflects_the_background_image() {
    let (w, h) = (64u32, 48u32);
    let pixels: Vec<[u8; 4]> = (0..w * h)
        .map(|k| [(k % w * 4) as u8, (k / w * 5) as u8, 200, 255])
        .collect();
    let image = ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, w, h, pixels.clone()).unwrap();
    let mirror = Some(OpticalAttributes::with_values(1.0, 0.0, 1.0).unwrap());
    let floor = quad(
        [(-50.0, 2.4), (50.0, 2.4), (50.0, -100.0), (-50.0, -100.0)]
            .map(|(x, z)| Point3f::new(x, -0.3, z)),
        None,
        unlit(Color3f::ZERO, mirror),
    );
    let scene = BranchGroup::new();
    scene.add_child(&floor).unwrap();
    let bg = Background::with_image(&image);
    bg.set_application_bounds(Bounds::from(BoundingSphere::max()))
        .unwrap();
    scene.add_child(&bg).unwrap();
    let u = j3d::lectures::frame::standard_universe(&scene, &BranchGroup::new()).unwrap();
    let traced = trace(&u, (w, h), 0.0, RayTraceOptions::default());
    let mut checked = 0;
    for y in h / 2 + 4..h {
        for x in 0..w {
            let [r, g, b, _] = pixels[((h - 1 - y) * w + x) as usize];
            assert_eq!(traced.get_pixel(x, y).0, [r, g, b], "({x}, {y})");
            checked += 1;
        }
    }
    assert_eq!(checked, 64 * 20);
    // Above the horizon the eye sees the image itself.
    assert_eq!(
        traced.get_pixel(5, 3).0[..],
        pixels[(3 * w + 5) as usize][..3]
    );
}

/// Exponential fog (black, density 0.3) over a white plane at eye depth 3.414 seen through
/// a clear slab (index 1, k_t = 1, black itself): the fog grows along the whole path, so
/// the plane is fogged exactly as if the slab were not there, `e^(−0.3·3.414)`, and the ray
/// tree's contributions (each weakened by the fog before it) add up to it.
#[test]
fn fog_applies_along_the_whole_path_of_a_ray() {
    let clear = unlit(
        Color3f::ZERO,
        Some(OpticalAttributes::with_values(0.0, 1.0, 1.0).unwrap()),
    );
    let slab = j3d::utils::geometry::Box::with_size(3.0, 3.0, 0.1, Some(clear)).unwrap();
    let plane = quad(
        [(-4.0, -4.0), (4.0, -4.0), (4.0, 4.0), (-4.0, 4.0)].map(|(x, y)| Point3f::new(x, y, -1.0)),
        None,
        unlit(Color3f::ONE, None),
    );
    let fog = ExponentialFog::with_density(Color3f::ZERO, 0.3).unwrap();
    fog.set_influencing_bounds(Bounds::from(BoundingSphere::max()))
        .unwrap();
    let u = universe(
        &[slab.as_ref(), plane.as_ref(), fog.as_ref()],
        Color3f::ZERO,
    );
    let snap = snapshot(&u, 8, 8);
    let scene = TraceScene::new(&snap);
    let w = whitted(&scene, 5);
    let ray = Ray::new(Vec3::ZERO, -Vec3::Z, 0.0, f32::INFINITY);
    let mut rec = TreeRecorder::default();
    let got = w.radiance_recorded(
        &mut rec,
        Branch::Primary,
        &ray,
        Level::primary((0, 0)),
        Vec3::ZERO,
    );
    let expected = (-0.3f32 * (EYE_Z + 1.0)).exp();
    assert!(
        (got - Vec3::splat(expected)).abs().max_element() < 1e-5,
        "{got} vs {expected}"
    );
    let tree = rec.into_tree((0, 0), got);
    assert_eq!(tree.nodes.len(), 3, "{:?}", tree.nodes);
    assert!((tree.sum() - got).abs().max_element() < 1e-6);
}
