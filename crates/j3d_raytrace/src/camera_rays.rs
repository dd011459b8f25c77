//! Primary rays: from the eye through points of a pixel, in eye coordinates, for the
//! snapshot's [`Camera`]. The projection is the rasterizer's: a canvas point `(x, y)` has
//! normalized device coordinates `x_ndc = 2x/w − 1`, `y_ndc = 1 − 2y/h`, and
//!
//! * perspective: the ray from the eye along `(x_ndc·hw, y_ndc·hh, −1)` (`hw`, `hh` the
//!   frustum's half extents at distance 1), so its parameter `t` is the eye-space depth
//!   and the near and far clip distances bound it;
//! * parallel: the ray from `(x_ndc·hw, y_ndc·hh, 0)` along `−z`.
//!
//! With `n × n` samples a pixel is cut into `n²` equal cells and each ray goes through a
//! point of its cell jittered by a hash of (pixel, cell): stratified sampling, the same for
//! any number of threads. One sample is the pixel centre, as the rasterizer samples.

use crate::ray::Ray;
use glam::{Vec2, Vec3};
use j3d_render::Camera;

/// The primary ray through canvas point `at` (pixels from the top left).
pub fn primary_ray(cam: &Camera, at: Vec2) -> Ray {
    let f = &cam.frustum;
    let ndc = Vec2::new(
        2.0 * at.x / cam.width as f32 - 1.0,
        1.0 - 2.0 * at.y / cam.height as f32,
    );
    let (hw, hh) = (f.half_width as f32, f.half_height as f32);
    let (near, far) = (f.near as f32, f.far as f32);
    if f.parallel {
        Ray::new(Vec3::new(ndc.x * hw, ndc.y * hh, 0.0), -Vec3::Z, near, far)
    } else {
        Ray::new(
            Vec3::ZERO,
            Vec3::new(ndc.x * hw, ndc.y * hh, -1.0),
            near,
            far,
        )
    }
}

/// A hash of four numbers to [0, 1) in steps of 2⁻²⁴ (PCG's output permutation on a mixed
/// seed).
fn hash01(a: u32, b: u32, c: u32, d: u32) -> f32 {
    let mut h = a
        .wrapping_mul(0x9E37_79B9)
        .wrapping_add(b.wrapping_mul(0x85EB_CA6B))
        .wrapping_add(c.wrapping_mul(0xC2B2_AE35))
        .wrapping_add(d.wrapping_mul(0x27D4_EB2F));
    h = h.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
    let word = ((h >> ((h >> 28) + 4)) ^ h).wrapping_mul(277_803_737);
    (((word >> 22) ^ word) >> 8) as f32 * (1.0 / 16_777_216.0)
}

/// Sample `(i, j)` of an `n × n` stratification of pixel `(x, y)`: a canvas point.
pub fn sample_point(x: u32, y: u32, i: u32, j: u32, n: u32) -> Vec2 {
    if n == 1 {
        return Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
    }
    let jx = hash01(x, y, i, j * 2);
    let jy = hash01(x, y, i, j * 2 + 1);
    Vec2::new(
        x as f32 + (i as f32 + jx) / n as f32,
        y as f32 + (j as f32 + jy) / n as f32,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_stay_in_their_cells() {
        for (x, y) in [(0, 0), (17, 3), (799, 599)] {
            for i in 0..4 {
                for j in 0..4 {
                    let p = sample_point(x, y, i, j, 4);
                    let cell = (p - Vec2::new(x as f32, y as f32)) * 4.0;
                    assert_eq!((cell.x as u32, cell.y as u32), (i, j));
                }
            }
        }
        assert_eq!(sample_point(2, 3, 0, 0, 1), Vec2::new(2.5, 3.5));
    }
}
