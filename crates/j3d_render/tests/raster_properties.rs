//! Properties of the rasterizer checked on random scenes:
//!
//! * a shared edge is drawn exactly once (no double blending, no gaps);
//! * triangles crossing the near plane are clipped, not dropped or wrapped;
//! * attributes are interpolated perspective-correctly;
//! * the picture does not depend on the number of threads.
//!
//! Expected values come from the camera model of JAVA3D-REFERENCE.md §1.7 (eye at
//! z = 1/tan(π/8) after `set_nominal_viewing_transform`, horizontal field of view π/4,
//! PHYSICAL_EYE clip distances converted with a 1024-pixel, 90-dpi screen), computed here in
//! double precision, independently of the renderer.

use glam::DVec3;
use j3d_core::*;
use j3d_render::{FrameStats, Renderer};
use j3d_utils::geometry::{Primitive, Sphere};
use j3d_utils::universe::SimpleUniverse;
use proptest::prelude::*;
use std::f64::consts::PI;

/// `cases` random cases, and no regression files written next to the tests.
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------------------------------------
// The camera model, by hand

/// tan(fov/2) for the default horizontal field of view π/4.
fn half_width() -> f64 {
    (PI / 8.0).tan()
}

/// The nominal eye distance 1/tan(fov/2).
fn eye_z() -> f64 {
    1.0 / half_width()
}

/// Physical screen width of the default Screen3D (1024 px at 90 dpi), metres.
fn screen_width_m() -> f64 {
    1024.0 * 0.0254 / 90.0
}

/// The default front clip distance in virtual-world units (0.1 m, PHYSICAL_EYE).
fn near() -> f64 {
    0.1 * 2.0 / screen_width_m()
}

/// The default back clip distance in virtual-world units (10 m, PHYSICAL_EYE).
fn far() -> f64 {
    10.0 * 2.0 / screen_width_m()
}

/// The eye-space ray direction through the centre of pixel (px, py) of a `w × h` canvas.
fn pixel_ray(px: u32, py: u32, w: u32, h: u32) -> DVec3 {
    let hw = half_width();
    let hh = hw * h as f64 / w as f64;
    let xn = 2.0 * (px as f64 + 0.5) / w as f64 - 1.0;
    let yn = 1.0 - 2.0 * (py as f64 + 0.5) / h as f64;
    DVec3::new(xn * hw, yn * hh, -1.0)
}

/// Pixel coordinates (x right, y down) of a point of the z = 0 plane, square canvas `s`.
fn to_world(px: f64, py: f64, s: u32) -> Point3f {
    let s = s as f64;
    Point3f::new(
        (2.0 * px / s - 1.0) as f32,
        (1.0 - 2.0 * py / s) as f32,
        0.0,
    )
}

/// OpenGL's float-to-byte conversion: ×255 in single precision, ties to even.
fn quantize(c: f64) -> u8 {
    ((c.clamp(0.0, 1.0) as f32) * 255.0).round_ties_even() as u8
}

// ---------------------------------------------------------------------------------------------
// Scene helpers

fn universe(root: &BranchGroup) -> SimpleUniverse {
    let u = SimpleUniverse::new().unwrap();
    u.get_viewing_platform()
        .set_nominal_viewing_transform()
        .unwrap();
    u.add_branch_graph(root).unwrap();
    u
}

fn render(u: &SimpleUniverse, w: u32, h: u32) -> (image::RgbaImage, FrameStats) {
    let mut r = Renderer::default();
    let f = r
        .render(u.get_locale(), u.get_viewer().get_view(), w, h, 0.0)
        .unwrap();
    (f.image.clone(), f.stats)
}

fn rgb(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 3] {
    let p = img.get_pixel(x, y);
    [p[0], p[1], p[2]]
}

/// Unlit appearance: a ColoringAttributes colour, optional 50 % blending, no culling.
fn unlit(color: Color3f, blended: bool) -> Appearance {
    let app = Appearance::new();
    app.set_coloring_attributes(
        ColoringAttributes::with_color(color, ColoringAttributes::SHADE_GOURAUD).unwrap(),
    )
    .unwrap();
    app.set_polygon_attributes(
        PolygonAttributes::with_modes(
            PolygonAttributes::POLYGON_FILL,
            PolygonAttributes::CULL_NONE,
            0.0,
        )
        .unwrap(),
    )
    .unwrap();
    if blended {
        app.set_transparency_attributes(
            TransparencyAttributes::with_mode(TransparencyAttributes::BLENDED, 0.5).unwrap(),
        )
        .unwrap();
    }
    app
}

fn triangles(points: &[Point3f]) -> GeometryArray {
    let g = TriangleArray::new(points.len() as i32, GeometryArray::COORDINATES).unwrap();
    g.set_coordinates(0, points).unwrap();
    g
}

fn scene_of(g: GeometryArray, app: Appearance) -> SimpleUniverse {
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(g), Some(app))).unwrap();
    universe(&root)
}

// ---------------------------------------------------------------------------------------------
// 1. A shared edge is drawn exactly once

/// Signed distance (pixels) of `p` from the directed edge a→b, positive on the left in
/// y-down pixel coordinates when the polygon runs counter-clockwise on screen... the sign
/// convention is fixed by `polygon_side`.
fn edge_distance(a: (f64, f64), b: (f64, f64), p: (f64, f64)) -> f64 {
    let (ex, ey) = (b.0 - a.0, b.1 - a.1);
    let len = (ex * ex + ey * ey).sqrt();
    (ex * (p.1 - a.1) - ey * (p.0 - a.0)) / len
}

/// Where a pixel centre lies relative to a convex polygon (vertices in order).
#[derive(Debug, PartialEq, Eq, Clone, Copy)]
enum Side {
    Inside,
    Outside,
    OnEdge,
}

fn polygon_side(poly: &[(f64, f64)], p: (f64, f64), margin: f64) -> Side {
    // Orientation of the polygon, so that "inside" is positive.
    let mut area = 0.0;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        area += a.0 * b.1 - b.0 * a.1;
    }
    let sign = if area > 0.0 { 1.0 } else { -1.0 };
    let mut min = f64::INFINITY;
    for i in 0..poly.len() {
        let d = sign * edge_distance(poly[i], poly[(i + 1) % poly.len()], p);
        min = min.min(d);
    }
    if min > margin {
        Side::Inside
    } else if min < -margin {
        Side::Outside
    } else {
        Side::OnEdge
    }
}

/// Checks a blended picture of a convex region: every covered pixel has the same colour,
/// which is the single-blend colour over black; pixels well inside are covered, pixels well
/// outside are not; and the fragment count equals the number of covered pixels.
fn check_single_coverage(
    img: &image::RgbaImage,
    stats: FrameStats,
    poly: &[(f64, f64)],
    color: Color3f,
) -> std::result::Result<(), TestCaseError> {
    let bg = [0u8; 3];
    // The ideal single blend over black: c·α with α = 0.5.
    let ideal = [color.x, color.y, color.z].map(|c| c as f64 * 0.5 * 255.0);
    let mut single: Option<[u8; 3]> = None;
    let mut covered = 0u64;
    for (x, y, _) in img.enumerate_pixels() {
        let p = rgb(img, x, y);
        let side = polygon_side(poly, (x as f64 + 0.5, y as f64 + 0.5), 0.02);
        if p == bg {
            prop_assert!(
                side != Side::Inside,
                "gap: pixel ({x}, {y}) inside the polygon is background"
            );
            continue;
        }
        prop_assert!(
            side != Side::Outside,
            "pixel ({x}, {y}) outside the polygon is drawn: {p:?}"
        );
        covered += 1;
        match single {
            None => {
                for k in 0..3 {
                    prop_assert!(
                        (p[k] as f64 - ideal[k]).abs() <= 1.0,
                        "pixel ({x}, {y}) = {p:?} is not the single blend {ideal:?}"
                    );
                }
                single = Some(p);
            }
            Some(v) => prop_assert_eq!(
                p,
                v,
                "pixel ({}, {}) differs from the other covered pixels: blended twice?",
                x,
                y
            ),
        }
    }
    prop_assert_eq!(
        stats.fragments,
        covered,
        "fragments counted vs. pixels covered"
    );
    Ok(())
}

/// A convex polygon in pixel space: `n` points on an ellipse, at angles spread by random gaps.
fn convex_polygon(n: usize) -> impl Strategy<Value = Vec<(f64, f64)>> {
    (
        (30.0f64..66.0, 30.0f64..66.0),
        (10.0f64..45.0, 10.0f64..45.0),
        0.0f64..PI,
        proptest::collection::vec(0.3f64..1.0, n),
    )
        .prop_map(move |((cx, cy), (rx, ry), phase, gaps)| {
            let total: f64 = gaps.iter().sum();
            let mut a = phase;
            gaps.iter()
                .map(|g| {
                    let p = (cx + rx * a.cos(), cy + ry * a.sin());
                    a += 2.0 * PI * g / total;
                    p
                })
                .collect()
        })
}

fn color() -> impl Strategy<Value = Color3f> {
    (0.25f32..1.0, 0.25f32..1.0, 0.25f32..1.0).prop_map(|(r, g, b)| Color3f::new(r, g, b))
}

const S: u32 = 96;

proptest! {
    #![proptest_config(config(48))]

    /// A random convex quad drawn as a QuadArray (two triangles sharing a diagonal).
    #[test]
    fn quad_diagonal_is_drawn_once(poly in convex_polygon(4), c in color()) {
        let g = QuadArray::new(4, GeometryArray::COORDINATES).unwrap();
        let pts: Vec<Point3f> = poly.iter().map(|&(x, y)| to_world(x, y, S)).collect();
        g.set_coordinates(0, &pts).unwrap();
        let u = scene_of(g, unlit(c, true));
        let (img, stats) = render(&u, S, S);
        check_single_coverage(&img, stats, &poly, c)?;
    }

    /// A triangle fan around a random interior point of a random convex polygon, drawn as
    /// separate triangles with random windings: every internal edge is shared.
    #[test]
    fn fan_edges_are_drawn_once(
        poly in convex_polygon(7),
        weights in proptest::collection::vec(0.05f64..1.0, 7),
        flips in proptest::collection::vec(any::<bool>(), 7),
        c in color(),
    ) {
        let total: f64 = weights.iter().sum();
        let centre = poly.iter().zip(&weights).fold((0.0, 0.0), |acc, (p, w)| {
            (acc.0 + p.0 * w / total, acc.1 + p.1 * w / total)
        });
        let mut pts = Vec::new();
        for i in 0..poly.len() {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            let tri = if flips[i] { [centre, b, a] } else { [centre, a, b] };
            pts.extend(tri.iter().map(|&(x, y)| to_world(x, y, S)));
        }
        let u = scene_of(triangles(&pts), unlit(c, true));
        let (img, stats) = render(&u, S, S);
        check_single_coverage(&img, stats, &poly, c)?;
    }

    /// A jittered grid of quads as an IndexedTriangleArray: edges shared by two triangles and
    /// vertices shared by up to six.
    #[test]
    fn grid_mesh_covers_each_pixel_once(
        (x0, y0) in (4.0f64..20.0, 4.0f64..20.0),
        (x1, y1) in (70.0f64..92.0, 70.0f64..92.0),
        (nx, ny) in (2usize..7, 2usize..7),
        jitter in proptest::collection::vec((-0.2f64..0.2, -0.2f64..0.2), 64),
        c in color(),
    ) {
        let (cw, ch) = ((x1 - x0) / nx as f64, (y1 - y0) / ny as f64);
        let mut pts = Vec::new();
        for j in 0..=ny {
            for i in 0..=nx {
                let (mut x, mut y) = (x0 + cw * i as f64, y0 + ch * j as f64);
                if i > 0 && i < nx && j > 0 && j < ny {
                    let (jx, jy) = jitter[(j * (nx + 1) + i) % jitter.len()];
                    x += jx * cw;
                    y += jy * ch;
                }
                pts.push(to_world(x, y, S));
            }
        }
        let id = |i: usize, j: usize| (j * (nx + 1) + i) as i32;
        let mut idx = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                let (a, b, cc, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
                // Alternate the diagonal from cell to cell.
                if (i + j) % 2 == 0 {
                    idx.extend([a, b, cc, a, cc, d]);
                } else {
                    idx.extend([a, b, d, b, cc, d]);
                }
            }
        }
        let g = IndexedTriangleArray::new(
            pts.len() as i32,
            GeometryArray::COORDINATES,
            idx.len() as i32,
        )
        .unwrap();
        g.set_coordinates(0, &pts).unwrap();
        g.set_coordinate_indices(0, &idx).unwrap();
        let u = scene_of(g, unlit(c, true));
        let (img, stats) = render(&u, S, S);
        let outline = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)];
        check_single_coverage(&img, stats, &outline, c)?;
    }
}

/// Two triangles meeting exactly on pixel centres (a vertical and a horizontal shared edge
/// through centres): the top-left rule gives each such pixel to exactly one triangle.
#[test]
fn shared_edges_through_pixel_centres_are_drawn_once() {
    // A square from (10.5, 10.5) to (50.5, 50.5) cut along its diagonal, plus a second
    // square beside it sharing the vertical edge x = 50.5 (pixel centres of column 50).
    let sq = |x0: f64, y0: f64, x1: f64, y1: f64| {
        [(x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)]
    };
    let mut pts: Vec<Point3f> = sq(10.5, 10.5, 50.5, 50.5)
        .iter()
        .map(|&(x, y)| to_world(x, y, S))
        .collect();
    pts.extend(
        sq(50.5, 10.5, 80.5, 50.5)
            .iter()
            .map(|&(x, y)| to_world(x, y, S)),
    );
    let c = Color3f::ONE;
    let u = scene_of(triangles(&pts), unlit(c, true));
    let (img, stats) = render(&u, S, S);
    let single = rgb(&img, 30, 30);
    assert!(single.iter().all(|&v| v.abs_diff(128) <= 1), "{single:?}");
    let mut covered = 0;
    for (x, y, _) in img.enumerate_pixels() {
        let p = rgb(&img, x, y);
        if p != [0, 0, 0] {
            assert_eq!(p, single, "pixel ({x}, {y})");
            covered += 1;
        }
    }
    // The outline runs through pixel centres: of each pair of opposite edges exactly one is
    // kept (whichever the fill convention picks), so 70 columns × 40 rows are covered.
    assert_eq!(covered, 70 * 40);
    assert_eq!(stats.fragments, 70 * 40);
}

// ---------------------------------------------------------------------------------------------
// 2. Near-plane clipping

/// A floor y = −h from z_front (in front of the eye) to z_back (behind it), x ∈ [−200, 200].
fn floor_scene(h: f64, z_front: f64, z_back: f64, c: Color3f, as_quad: bool) -> SimpleUniverse {
    let (x, y) = (200.0f32, -h as f32);
    let (zf, zb) = (z_front as f32, z_back as f32);
    let corners = [
        Point3f::new(-x, y, zb),
        Point3f::new(x, y, zb),
        Point3f::new(x, y, zf),
        Point3f::new(-x, y, zf),
    ];
    let g = if as_quad {
        let g = QuadArray::new(4, GeometryArray::COORDINATES).unwrap();
        g.set_coordinates(0, &corners).unwrap();
        g
    } else {
        let [a, b, cc, d] = corners;
        triangles(&[a, b, cc, a, cc, d])
    };
    scene_of(g, unlit(c, false))
}

proptest! {
    #![proptest_config(config(32))]

    /// Every pixel whose ray meets the floor between the near and far planes shows it;
    /// every other pixel (clearly) does not: the parts behind the eye are clipped away, the
    /// rest is drawn.
    #[test]
    fn floor_through_the_eye_is_clipped_not_dropped(
        // Up to 1.5 below the eye the floor is always in view: the lowest ray of the 64×48
        // canvas falls 0.31 per unit and meets it within the 5.4 units to z_front ≤ −3.
        h in 0.15f64..1.5,
        z_front in -40.0f64..-3.0,
        behind in 0.5f64..60.0,
        c in color(),
        as_quad in any::<bool>(),
    ) {
        const W: u32 = 64;
        const H: u32 = 48;
        let e = eye_z();
        let u = floor_scene(h, z_front, e + behind, c, as_quad);
        let (img, stats) = render(&u, W, H);
        let want = [c.x, c.y, c.z].map(|v| quantize(v as f64));
        let mut floor_pixels = 0u64;
        for py in 0..H {
            for px in 0..W {
                let d = pixel_ray(px, py, W, H);
                let got = rgb(&img, px, py);
                // Eye-space distance along −z to the floor plane (the eye is at height 0).
                let t = if d.y < 0.0 { h / -d.y } else { f64::INFINITY };
                let t_end = far().min(e - z_front);
                let inside = t > near() * 1.01 && t < t_end * 0.99;
                let outside = t < near() * 0.99 || t > t_end * 1.01;
                if inside {
                    prop_assert_eq!(got, want, "pixel ({}, {}) should show the floor (t = {})", px, py, t);
                    floor_pixels += 1;
                } else if outside {
                    prop_assert_eq!(got, [0, 0, 0], "pixel ({}, {}) should be background (t = {})", px, py, t);
                }
            }
        }
        prop_assert!(floor_pixels > 0);
        prop_assert!(stats.fragments >= floor_pixels);
    }

    /// A triangle entirely behind the eye, or entirely between the eye and the near plane,
    /// draws nothing.
    #[test]
    fn triangle_behind_the_eye_draws_nothing(
        pts in proptest::collection::vec((-6.0f64..6.0, -6.0f64..6.0, 0.0f64..1.0), 3),
        behind in any::<bool>(),
    ) {
        let e = eye_z();
        let vs: Vec<Point3f> = pts
            .iter()
            .map(|&(x, y, f)| {
                // Behind: world z in (e + 0.01, e + 30). Before the near plane: eye distance
                // in (0, 0.98·near).
                let z = if behind { e + 0.01 + 30.0 * f } else { e - 0.98 * near() * f };
                Point3f::new(x as f32, y as f32, z as f32)
            })
            .collect();
        let u = scene_of(triangles(&vs), unlit(Color3f::ONE, false));
        let (img, stats) = render(&u, 48, 48);
        prop_assert_eq!(stats.fragments, 0);
        prop_assert!(img.pixels().all(|p| p[0] == 0 && p[1] == 0 && p[2] == 0));
    }
}

/// A large triangle with one vertex behind the eye and two in front: the visible part is
/// drawn, and nothing appears where the part behind the eye would wrap around.
#[test]
fn triangle_with_a_vertex_behind_the_eye() {
    let e = eye_z() as f32;
    // A floor-like triangle at y = −0.5: two vertices far ahead, one behind the eye.
    let tri = [
        Point3f::new(-30.0, -0.5, -20.0),
        Point3f::new(30.0, -0.5, -20.0),
        Point3f::new(0.0, -0.5, e + 5.0),
    ];
    let u = scene_of(triangles(&tri), unlit(Color3f::ONE, false));
    let (img, _) = render(&u, 64, 64);
    // The row just below the centre and the bottom row, centre column: floor.
    assert_eq!(rgb(&img, 32, 63), [255, 255, 255]);
    assert_eq!(rgb(&img, 32, 40), [255, 255, 255]);
    // Everything above the horizon is background.
    for y in 0..32 {
        for x in 0..64 {
            assert_eq!(
                rgb(&img, x, y),
                [0, 0, 0],
                "pixel ({x}, {y}) above the horizon"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Perspective-correct interpolation

proptest! {
    #![proptest_config(config(32))]

    /// A receding floor quad whose per-vertex colours are an affine function of the
    /// object-space position: red follows z, green follows x, blue is constant. The colour at
    /// each pixel must be the colour of the object-space point its centre sees.
    #[test]
    fn colours_are_interpolated_perspective_correctly(
        h in 0.3f64..1.5,
        near_dist in 1.0f64..3.0,
        depth in 5.0f64..40.0,
        half_x in 1.0f64..6.0,
        yaw in -0.6f64..0.6,
        (r1, r2) in (0.0f64..1.0, 0.0f64..1.0),
        (g1, g2) in (0.0f64..1.0, 0.0f64..1.0),
        b in 0.0f64..1.0,
    ) {
        const W: u32 = 80;
        const H: u32 = 60;
        let e = eye_z();
        let (z1, z2) = (e - near_dist, e - near_dist - depth);
        let y = -h;
        let corner = |x: f64, z: f64| Point3f::new(x as f32, y as f32, z as f32);
        let col = |r: f64, g: f64| Color3f::new(r as f32, g as f32, b as f32);
        let g = QuadArray::new(4, GeometryArray::COORDINATES | GeometryArray::COLOR_3).unwrap();
        g.set_coordinates(0, &[
            corner(-half_x, z1), corner(half_x, z1), corner(half_x, z2), corner(-half_x, z2),
        ]).unwrap();
        g.set_colors3(0, &[col(r1, g1), col(r1, g2), col(r2, g2), col(r2, g1)]).unwrap();
        // Turned about the world Y axis (through the origin) by `yaw`.
        let mut rot = Transform3D::new();
        rot.rot_y(yaw);
        let tg = TransformGroup::with_transform(&rot).unwrap();
        tg.add_child(&Shape3D::new(Some(g), Some(unlit(Color3f::ONE, false)))).unwrap();
        let root = BranchGroup::new();
        root.add_child(&tg).unwrap();
        let u = universe(&root);
        let (img, _) = render(&u, W, H);

        let mut checked = 0;
        for py in 0..H {
            for px in 0..W {
                let d = pixel_ray(px, py, W, H);
                if d.y >= 0.0 {
                    continue;
                }
                let t = h / -d.y; // eye-space depth
                if !(t > near() * 1.01 && t < far() * 0.99) {
                    continue;
                }
                // World point, then the quad's own (object) coordinates: undo the yaw.
                let world = DVec3::new(d.x * t, y, e - t);
                let (s, c) = yaw.sin_cos();
                // rotY(yaw)·(x, z) = (c·x + s·z, −s·x + c·z); its inverse:
                let lx = c * world.x - s * world.z;
                let lz = s * world.x + c * world.z;
                let mx = half_x * 0.02;
                let mz = depth * 0.02;
                if !(lx > -half_x + mx && lx < half_x - mx && lz < z1 - mz && lz > z2 + mz) {
                    continue;
                }
                let fz = (lz - z1) / (z2 - z1);
                let fx = (lx + half_x) / (2.0 * half_x);
                let want = [r1 + (r2 - r1) * fz, g1 + (g2 - g1) * fx, b];
                let got = rgb(&img, px, py);
                for k in 0..3 {
                    let w8 = quantize(want[k]);
                    prop_assert!(
                        got[k].abs_diff(w8) <= 1,
                        "pixel ({}, {}) channel {}: got {}, the object point (x {:.3}, z {:.3}) has {} ({:.4})",
                        px, py, k, got[k], lx, lz, w8, want[k]
                    );
                }
                checked += 1;
            }
        }
        prop_assume!(checked > 20);
    }
}

/// A fixed case that shows the difference: a floor from 1 to 41 units ahead, red 0 at the
/// near edge and 1 at the far edge. Halfway down the screen between the two edges' rows the
/// object-space point is much nearer the near edge than screen-space interpolation says.
#[test]
fn receding_ramp_at_known_pixels() {
    const W: u32 = 64;
    const H: u32 = 64;
    let e = eye_z();
    let h = 0.5;
    let (z1, z2) = (e - 1.0, e - 41.0);
    let g = QuadArray::new(4, GeometryArray::COORDINATES | GeometryArray::COLOR_3).unwrap();
    let p = |x: f64, z: f64| Point3f::new(x as f32, -h as f32, z as f32);
    g.set_coordinates(0, &[p(-50.0, z1), p(50.0, z1), p(50.0, z2), p(-50.0, z2)])
        .unwrap();
    g.set_colors3(
        0,
        &[
            Color3f::new(0.0, 0.0, 0.0),
            Color3f::new(0.0, 0.0, 0.0),
            Color3f::new(1.0, 0.0, 0.0),
            Color3f::new(1.0, 0.0, 0.0),
        ],
    )
    .unwrap();
    let u = scene_of(g, unlit(Color3f::ONE, false));
    let (img, _) = render(&u, W, H);
    for py in [40u32, 44, 50, 56] {
        let d = pixel_ray(32, py, W, H);
        let t = h / -d.y;
        let z = e - t;
        let want = quantize((z - z1) / (z2 - z1));
        let got = rgb(&img, 32, py)[0];
        assert!(
            got.abs_diff(want) <= 1,
            "row {py}: red {got}, expected {want} (eye distance {t:.3})"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 4. The picture does not depend on the number of threads

fn busy_scene() -> SimpleUniverse {
    let root = BranchGroup::new();
    // Lit spheres of several tessellations, overlapping and crossing tile borders.
    for (i, (x, y, z, r)) in [
        (-0.6, 0.3, 0.0, 0.45),
        (0.5, -0.2, -0.5, 0.6),
        (0.0, 0.0, 0.3, 0.3),
        (0.9, 0.6, -1.0, 0.5),
    ]
    .into_iter()
    .enumerate()
    {
        let app = Appearance::new();
        app.set_material(
            Material::with_colors(
                Color3f::new(0.2, 0.1, 0.1),
                Color3f::ZERO,
                Color3f::new(0.3 + 0.2 * i as f32, 0.5, 0.9 - 0.2 * i as f32),
                Color3f::splat(0.8),
                32.0,
            )
            .unwrap(),
        )
        .unwrap();
        if i == 2 {
            app.set_coloring_attributes(
                ColoringAttributes::with_color(Color3f::ONE, ColoringAttributes::SHADE_PHONG)
                    .unwrap(),
            )
            .unwrap();
        }
        let s =
            Sphere::with_divisions(r, Primitive::GENERATE_NORMALS, 8 + 12 * i as i32, Some(app))
                .unwrap();
        let tg =
            TransformGroup::with_transform(&Transform3D::translation(DVec3::new(x, y, z))).unwrap();
        tg.add_child(&s).unwrap();
        root.add_child(&tg).unwrap();
    }
    // A blended quad over everything.
    let g = QuadArray::new(4, GeometryArray::COORDINATES | GeometryArray::COLOR_3).unwrap();
    g.set_coordinates(
        0,
        &[
            Point3f::new(-1.2, -0.9, 0.5),
            Point3f::new(1.1, -0.8, 0.2),
            Point3f::new(1.0, 0.9, 0.4),
            Point3f::new(-1.1, 0.7, 0.6),
        ],
    )
    .unwrap();
    g.set_colors3(
        0,
        &[
            Color3f::new(1.0, 0.0, 0.0),
            Color3f::new(0.0, 1.0, 0.0),
            Color3f::new(0.0, 0.0, 1.0),
            Color3f::new(1.0, 1.0, 0.0),
        ],
    )
    .unwrap();
    let app = unlit(Color3f::ONE, false);
    app.set_transparency_attributes(
        TransparencyAttributes::with_mode(TransparencyAttributes::BLENDED, 0.6).unwrap(),
    )
    .unwrap();
    root.add_child(&Shape3D::new(Some(g), Some(app))).unwrap();
    // Lights.
    let everywhere = Bounds::from(BoundingSphere::new(Point3d::ZERO, 100.0));
    let a = AmbientLight::with_color(Color3f::splat(0.3)).unwrap();
    a.set_influencing_bounds(everywhere.clone()).unwrap();
    root.add_child(&a).unwrap();
    let d = DirectionalLight::with_direction(Color3f::splat(0.8), Vector3f::new(-1.0, -1.0, -1.0))
        .unwrap();
    d.set_influencing_bounds(everywhere.clone()).unwrap();
    root.add_child(&d).unwrap();
    let p = PointLight::with_position(
        Color3f::new(0.7, 0.6, 0.5),
        Point3f::new(1.0, 1.0, 1.5),
        Point3f::new(1.0, 0.2, 0.0),
    )
    .unwrap();
    p.set_influencing_bounds(everywhere).unwrap();
    root.add_child(&p).unwrap();
    universe(&root)
}

#[test]
fn image_is_identical_for_any_number_of_threads() {
    let u = busy_scene();
    let (w, h) = (203, 151);
    let frame_in = |n: usize, r: &mut Renderer| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| {
                let f = r
                    .render(u.get_locale(), u.get_viewer().get_view(), w, h, 0.0)
                    .unwrap();
                (f.image.as_raw().clone(), f.stats)
            })
    };
    let (reference, ref_stats) = frame_in(1, &mut Renderer::default());
    // Not a blank picture.
    let distinct: std::collections::HashSet<&[u8]> = reference.chunks(4).collect();
    assert!(distinct.len() > 100, "only {} colours", distinct.len());
    let mut reused = Renderer::default();
    for n in [2, 3, 7, 1, 7] {
        let (img, stats) = frame_in(n, &mut Renderer::default());
        assert!(img == reference, "{n} threads: the picture differs");
        assert_eq!(stats, ref_stats, "{n} threads: the counts differ");
        let (img, stats) = frame_in(n, &mut reused);
        assert!(
            img == reference,
            "{n} threads, reused renderer: the picture differs"
        );
        assert_eq!(stats, ref_stats);
    }
}

proptest! {
    #![proptest_config(config(16))]

    /// Random overlapping triangles, blended (so the drawing order shows in the picture) and
    /// opaque, at random depths: the same bytes from 1, 2 and 5 threads.
    #[test]
    fn random_triangle_soup_is_identical_for_any_number_of_threads(
        tris in proptest::collection::vec(
            (
                proptest::collection::vec((-1.5f32..1.5, -1.2f32..1.2, -3.0f32..0.5), 3),
                color(),
                any::<bool>(),
            ),
            1..40,
        ),
    ) {
        let root = BranchGroup::new();
        for (pts, c, blended) in &tris {
            let p: Vec<Point3f> = pts.iter().map(|&(x, y, z)| Point3f::new(x, y, z)).collect();
            root.add_child(&Shape3D::new(Some(triangles(&p)), Some(unlit(*c, *blended))))
                .unwrap();
        }
        let u = universe(&root);
        let (w, h) = (150, 110);
        let shoot = |n: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
                .install(|| {
                    let mut r = Renderer::default();
                    let f = r
                        .render(u.get_locale(), u.get_viewer().get_view(), w, h, 0.0)
                        .unwrap();
                    (f.image.as_raw().clone(), f.stats)
                })
        };
        let (one, s1) = shoot(1);
        for n in [2, 5] {
            let (img, s) = shoot(n);
            prop_assert!(img == one, "{} threads: the picture differs", n);
            prop_assert_eq!(s, s1);
        }
    }
}
