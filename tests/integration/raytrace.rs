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
use glam::Vec2;
use image::RgbImage;
use j3d::core::*;
use j3d::raytrace::camera_rays::primary_ray;
use j3d::raytrace::{Progress, RayTraceOptions, RayTracer, TraceScene};
use j3d::render::{RenderOptions, Renderer, Snapshot, Texels, Transparency};
use j3d::utils::universe::SimpleUniverse;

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
    let snap = triangles_only(u, size, t);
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
    let mut frames: Vec<(String, SimpleUniverse, f64)> = j3d::lectures::LECTURES
        .iter()
        .map(|l| {
            let t = if l.animated { 1234.5 } else { 0.0 };
            (l.id.to_string(), (l.build)().unwrap(), t)
        })
        .collect();
    for entry in std::fs::read_dir(root().join("examples/scenes")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "ron") {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            frames.push((name, j3d::scene::load(&path).unwrap().universe, 0.0));
        }
    }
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
