//! Form factors by ray casting through the ray tracer's BVH ([`crate::ElementRays`]), the
//! second method, to compare with the hemicube. From patch i, N rays start at points spread
//! evenly over the patch, in directions spread over its hemisphere with density cos θ / π
//! (Malley's method: cosine-weighted directions). A ray that first meets the front of
//! element j counts for j; one that meets a back face is blocked. Then
//!
//! ```text
//! F_ij ≈ (rays whose first hit is the front of j) / N
//! ```
//!
//! since F_ij = (1/A_i) ∫_{A_i} ∫_{Ω} (cos θ / π) H_ij dω dA. The points and directions come
//! from the 4-dimensional Halton sequence (bases 2, 3, 5, 7): quasi-random, so the error
//! falls nearly as 1/N rather than 1/√N, and the same rays every run.

use crate::element_rays::ElementRays;
use crate::patches::PatchMesh;
use glam::Vec3;
use j3d_raytrace::Ray;

/// The most rays a patch may cast.
pub const MAX_RAYS: u32 = 100_000_000;

/// The radical inverse of `k` in `base`: the digits of k mirrored about the point.
fn radical_inverse(mut k: u64, base: u64) -> f64 {
    let (mut inv, mut f) = (0.0, 1.0 / base as f64);
    while k > 0 {
        inv += (k % base) as f64 * f;
        k /= base;
        f /= base as f64;
    }
    inv
}

/// Casts `rays` rays from patch `i` of `mesh` through `elements` and adds each hit's share
/// 1/`rays` to `row[element]` (`row` has one entry per element). Returns the rays that hit
/// nothing (that left the scene).
pub fn cast_row(
    elements: &ElementRays,
    mesh: &PatchMesh,
    i: usize,
    rays: u32,
    row: &mut [f32],
) -> u32 {
    let p = &mesh.patches[i];
    let [a, b, c] = p.corners;
    let n = p.normal;
    let helper = if n.x.abs() < 0.6 { Vec3::X } else { Vec3::Y };
    let t = n.cross(helper).normalize();
    let bt = n.cross(t);
    // Off the surface by a little, so that a ray does not hit its own patch.
    let lift = 1e-5 * (b - a).length().max((c - a).length());
    let share = 1.0 / rays as f32;
    let mut missed = 0;
    for k in 1..=u64::from(rays) {
        let (mut u, mut v) = (radical_inverse(k, 2), radical_inverse(k, 3));
        if u + v > 1.0 {
            (u, v) = (1.0 - u, 1.0 - v);
        }
        let origin = a + (b - a) * u as f32 + (c - a) * v as f32 + n * lift;
        let (r2, phi) = (
            radical_inverse(k, 5),
            std::f64::consts::TAU * radical_inverse(k, 7),
        );
        let r = r2.sqrt();
        let dir = t * (r * phi.cos()) as f32
            + bt * (r * phi.sin()) as f32
            + n * (1.0 - r2).max(0.0).sqrt() as f32;
        match elements.closest(&Ray::new(origin, dir, 0.0, f32::INFINITY)) {
            Some((j, _)) if mesh.elements[j].normal.dot(dir) < 0.0 => row[j] += share,
            Some(_) => {}
            None => missed += 1,
        }
    }
    missed
}
