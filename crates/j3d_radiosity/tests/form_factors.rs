//! Hemicube form factors against the analytic values of the standard catalogue (Howell, A
//! Catalog of Radiation Heat Transfer Configuration Factors: C-11 parallel directly opposed
//! rectangles, C-14 perpendicular rectangles with a common edge, C-41 coaxial parallel
//! discs), reciprocity, and rows summing to 1 in a closed box.

mod common;
use common::*;
use glam::Vec3;

/// The hemicube resolution of these tests (cells along the top face's edge).
const RESOLUTION: u32 = 128;

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z)
}

fn close(got: f64, want: f64, relative: f64) {
    let err = (got - want).abs() / want;
    assert!(
        err <= relative,
        "F = {got:.5}, analytic {want:.5}: error {:.3} %",
        err * 100.0
    );
}

/// Howell C-11: two directly opposed unit squares at distance 1, F = 0.19982.
#[test]
fn parallel_unit_squares() {
    let bottom = quad(v(0., 0., 0.), v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.));
    let top = quad(v(0., 0., 1.), v(0., 1., 1.), v(1., 1., 1.), v(1., 0., 1.));
    let mut ff = form_factors(
        &[surface(bottom, 0.5, 1.0), surface(top, 0.5, 0.0)],
        1.0 / 256.0,
        RESOLUTION,
    );
    let f = surface_factor(&mut ff, 0, 1);
    println!("parallel unit squares: F = {f:.5} (analytic 0.19982)");
    close(f, 0.19982, 0.01);
}

/// Howell C-14: two unit squares at right angles sharing an edge, F = 0.20004.
#[test]
fn perpendicular_squares_sharing_an_edge() {
    let floor = quad(v(0., 0., 0.), v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.));
    let wall = quad(v(0., 0., 0.), v(0., 1., 0.), v(0., 1., 1.), v(0., 0., 1.));
    let mut ff = form_factors(
        &[surface(floor, 0.5, 1.0), surface(wall, 0.5, 0.0)],
        1.0 / 256.0,
        RESOLUTION,
    );
    let f = surface_factor(&mut ff, 0, 1);
    println!("perpendicular squares: F = {f:.5} (analytic 0.20004)");
    assert!((perpendicular_rectangles(1.0, 1.0) - 0.20004).abs() < 1e-5);
    close(f, 0.20004, 0.01);
}

/// Howell C-41: coaxial parallel discs of radii r1 = 1 and r2 = 0.5 at distance h = 1:
/// R = r/h, X = 1 + (1 + R2²)/R1², F = ½(X − sqrt(X² − 4 (R2/R1)²)).
#[test]
fn coaxial_parallel_discs() {
    let (r1, r2) = (1.0f64, 0.5f64);
    let x = 1.0 + (1.0 + r2 * r2) / (r1 * r1);
    let want = 0.5 * (x - (x * x - 4.0 * (r2 / r1).powi(2)).sqrt());
    let lower = disc(r1 as f32, 0.0, true, 128);
    let upper = disc(r2 as f32, 1.0, false, 128);
    let mut ff = form_factors(
        &[surface(lower, 0.5, 1.0), surface(upper, 0.5, 0.0)],
        0.004,
        RESOLUTION,
    );
    let f = surface_factor(&mut ff, 0, 1);
    println!("coaxial discs: F = {f:.5} (analytic {want:.5})");
    close(f, want, 0.01);
}

/// Howell C-14: from a rectangle of width w to a rectangle of height h at right angles to
/// it, sharing an edge of length l; W = w/l, H = h/l.
fn perpendicular_rectangles(w: f64, h: f64) -> f64 {
    let s = (h * h + w * w).sqrt();
    let a = w * (1.0 / w).atan() + h * (1.0 / h).atan() - s * (1.0 / s).atan();
    let (w2, h2) = (w * w, h * h);
    let t1 = (1.0 + w2) * (1.0 + h2) / (1.0 + w2 + h2);
    let t2 = (w2 * (1.0 + w2 + h2) / ((1.0 + w2) * (w2 + h2))).powf(w2);
    let t3 = (h2 * (1.0 + h2 + w2) / ((1.0 + h2) * (h2 + w2))).powf(h2);
    (a + 0.25 * (t1 * t2 * t3).ln()) / (std::f64::consts::PI * w)
}

/// Reciprocity A_1 F_12 = A_2 F_21 for surfaces of different sizes (a 2 × 1 floor and a
/// 1 × 1 wall on its short edge), and both against Howell C-14 (W = 2, H = 1).
#[test]
fn reciprocity() {
    let floor = quad(v(0., 0., 0.), v(2., 0., 0.), v(2., 1., 0.), v(0., 1., 0.));
    let wall = quad(v(0., 0., 0.), v(0., 1., 0.), v(0., 1., 1.), v(0., 0., 1.));
    let mut ff = form_factors(
        &[surface(floor, 0.5, 1.0), surface(wall, 0.5, 1.0)],
        1.0 / 256.0,
        RESOLUTION,
    );
    let (a1, a2) = (2.0, 1.0);
    let f12 = surface_factor(&mut ff, 0, 1);
    let f21 = surface_factor(&mut ff, 1, 0);
    println!(
        "reciprocity: A1 F12 = {:.5}, A2 F21 = {:.5}",
        a1 * f12,
        a2 * f21
    );
    close(a1 * f12, a2 * f21, 0.01);
    let want = a1 * perpendicular_rectangles(2.0, 1.0);
    close(a1 * f12, want, 0.01);
    close(a2 * f21, want, 0.01);
}

/// Inside a closed box every patch sees only the box: its row sums to 1.
#[test]
fn rows_sum_to_one_in_a_closed_box() {
    let mut ff = form_factors(&closed_box(0.5, 1.0), 1.0 / 32.0, 64);
    for i in 0..ff.mesh().patches.len() {
        let sum: f64 = ff.row(i).iter().map(|&(_, f)| f as f64).sum();
        assert!((sum - 1.0).abs() < 1e-3, "patch {i}: Σ F = {sum}");
    }
}

/// The analytic delta form factors of the hemicube cells (before scaling) sum to 1 as the
/// resolution grows; the table used is scaled to sum to 1 exactly.
#[test]
fn hemicube_delta_form_factors_sum_to_one() {
    let h = j3d_radiosity::Hemicube::new(64).unwrap();
    let sum: f64 = h.top().iter().map(|&f| f as f64).sum::<f64>()
        + 4.0 * h.side().iter().map(|&f| f as f64).sum::<f64>();
    assert!((sum - 1.0).abs() < 1e-5, "{sum}");
    // The centre cell of the top face: 1/(π (x² + y² + 1)²) ΔA with x, y = ±1/64.
    let centre = j3d_radiosity::delta_form_factor(
        glam::DVec3::new(1.0 / 64.0, 1.0 / 64.0, 1.0),
        glam::DVec3::Z,
        glam::DVec3::Z,
        (2.0f64 / 64.0).powi(2),
    );
    let want = (2.0f64 / 64.0).powi(2) / (std::f64::consts::PI * (2.0f64 / 4096.0 + 1.0).powi(2));
    assert!((centre - want).abs() < 1e-15);
}

/// The item buffer of a hemicube on the floor of a closed box: every cell of the five faces
/// sees an element, none sees the floor itself (it lies in the hemicube's base plane), and
/// the top face's centre cell sees the ceiling element straight above the patch.
#[test]
fn the_item_buffer_sees_the_closed_box() {
    use j3d_radiosity::{Hemicube, ItemBuffer, MeshOptions, PatchMesh, Placement};
    let snap = snapshot(&closed_box(0.5, 1.0));
    let options = MeshOptions {
        patch_area: 1.0 / 8.0,
        element_subdivision: 1,
    };
    let mesh = PatchMesh::new(&snap, options).unwrap();
    let mut buffer = ItemBuffer::new(&mesh, std::sync::Arc::new(Hemicube::new(32).unwrap()));
    let (floor, ceiling) = (&mesh.surfaces[0].elements, &mesh.surfaces[1].elements);
    let patch = &mesh.patches[floor.start as usize];
    let faces = buffer.faces(&Placement {
        center: patch.center,
        normal: patch.normal,
        area: patch.area,
    });
    assert_eq!(faces[0].len(), 32 * 32);
    for face in &faces[1..] {
        assert_eq!(face.len(), 32 * 16);
    }
    for face in &faces {
        for id in face {
            let e = id.expect("a closed box fills every cell");
            assert!(!floor.contains(&e), "the floor sees itself");
        }
    }
    // The four cells around the top face's centre: the point straight above the patch.
    let above = patch.center + Vec3::Z;
    for cell in [15 * 32 + 15, 15 * 32 + 16, 16 * 32 + 15, 16 * 32 + 16] {
        let e = faces[0][cell].unwrap();
        assert!(ceiling.contains(&e));
        let el = &mesh.elements[e as usize];
        // Within the ceiling element's patch neighbourhood (half a patch edge).
        let centre = (el.vertices[0] + el.vertices[1] + el.vertices[2]) / 3.0;
        assert!((centre - above).length() < 0.6, "{centre} vs {above}");
    }
}

/// The same catalogue cases (Howell C-11, C-14, C-41) by ray casting through the ray
/// tracer's BVH: within 0.5 % with 400 000 quasi-random cosine-weighted rays per surface
/// (each surface one patch per triangle, the rays spread over the patch).
#[test]
fn ray_cast_form_factors_match_the_catalogue() {
    let bottom = quad(v(0., 0., 0.), v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.));
    let top = quad(v(0., 0., 1.), v(0., 1., 1.), v(1., 1., 1.), v(1., 0., 1.));
    let mut ff = ray_cast_form_factors(
        &[surface(bottom.clone(), 0.5, 1.0), surface(top, 0.5, 0.0)],
        1.0,
        200_000,
    );
    let f = surface_factor(&mut ff, 0, 1);
    println!("ray cast, parallel unit squares: F = {f:.5} (analytic 0.19982)");
    close(f, 0.19982, 0.005);

    let wall = quad(v(0., 0., 0.), v(0., 1., 0.), v(0., 1., 1.), v(0., 0., 1.));
    let mut ff = ray_cast_form_factors(
        &[surface(bottom, 0.5, 1.0), surface(wall, 0.5, 0.0)],
        1.0,
        200_000,
    );
    let f = surface_factor(&mut ff, 0, 1);
    println!("ray cast, perpendicular squares: F = {f:.5} (analytic 0.20004)");
    close(f, 0.20004, 0.005);

    let (r1, r2) = (1.0f64, 0.5f64);
    let x = 1.0 + (1.0 + r2 * r2) / (r1 * r1);
    let want = 0.5 * (x - (x * x - 4.0 * (r2 / r1).powi(2)).sqrt());
    let lower = disc(r1 as f32, 0.0, true, 128);
    let upper = disc(r2 as f32, 1.0, false, 128);
    let mut ff = ray_cast_form_factors(
        &[surface(lower, 0.5, 1.0), surface(upper, 0.5, 0.0)],
        1.0,
        4_000,
    );
    let f = surface_factor(&mut ff, 0, 1);
    println!("ray cast, coaxial discs: F = {f:.5} (analytic {want:.5})");
    close(f, want, 0.005);
}

/// Rays per patch out of range are refused.
#[test]
fn ray_counts_are_checked() {
    let mesh = std::sync::Arc::new(
        j3d_radiosity::PatchMesh::new(
            &snapshot(&closed_box(0.5, 1.0)),
            j3d_radiosity::MeshOptions::default(),
        )
        .unwrap(),
    );
    for bad in [0, j3d_radiosity::ray_cast::MAX_RAYS + 1] {
        let e = j3d_radiosity::FormFactors::by_ray_casting(mesh.clone(), bad)
            .err()
            .unwrap();
        assert!(e.to_string().contains("rays per patch"), "{e}");
    }
}
