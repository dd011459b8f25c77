//! The hot loop of the rasterizer, four pixels at a time: opaque, depth-tested spans of
//! Gouraud- or flat-shaded triangles (the common case, and all of the fill-bound
//! benchmarks). It computes exactly what the scalar loop in `raster.rs` computes, with the
//! same floating-point operations in the same order, so a pixel's value does not depend on
//! which loop drew it; SSE2 is part of every x86-64 CPU, so no detection is needed.

use glam::Vec4;

/// The per-span inputs: barycentrics of vertices 1 and 2 at the span start and their steps
/// per pixel, the depth plane, 1/w at the vertices and the colour planes.
pub struct SpanParams {
    /// λ1 at the first pixel.
    pub l1s: f32,
    /// λ2 at the first pixel.
    pub l2s: f32,
    /// λ1 step per pixel.
    pub dl1: f32,
    /// λ2 step per pixel.
    pub dl2: f32,
    /// Depth at vertex 0 and its differences to vertices 1 and 2.
    pub z: [f32; 3],
    /// 1/w at the three vertices (perspective correction).
    pub inv_w: [f32; 3],
    /// Colour at vertex 0 and its differences to vertices 1 and 2.
    pub color: [Vec4; 3],
    /// Write depth for passing pixels.
    pub depth_write: bool,
}

/// Draws the longest prefix of the span whose length is a multiple of 4; returns how many
/// pixels it covered and how many passed the depth test. The caller finishes the rest.
#[cfg(target_arch = "x86_64")]
pub fn opaque_span<const PERSP: bool>(p: &SpanParams, depth: &mut [f32], color: &mut [u32]) -> (usize, u64) {
    // SAFETY: SSE2 is part of the x86-64 baseline, so every x86-64 CPU has it.
    unsafe { opaque_span_sse2::<PERSP>(p, depth, color) }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn opaque_span_sse2<const PERSP: bool>(p: &SpanParams, depth: &mut [f32], color: &mut [u32]) -> (usize, u64) {
    use std::arch::x86_64::*;
    let n = depth.len().min(color.len()) & !3;
    let mut passed = 0u64;
    let splat = _mm_set1_ps;
    let lane = _mm_setr_ps(0.0, 1.0, 2.0, 3.0);
    let (l1s, l2s, dl1, dl2) = (splat(p.l1s), splat(p.l2s), splat(p.dl1), splat(p.dl2));
    let (z0, dz1, dz2) = (splat(p.z[0]), splat(p.z[1]), splat(p.z[2]));
    let (w0, w1, w2) = (splat(p.inv_w[0]), splat(p.inv_w[1]), splat(p.inv_w[2]));
    let one = splat(1.0);
    let planes: [[__m128; 3]; 4] = std::array::from_fn(|ch| [splat(p.color[0][ch]), splat(p.color[1][ch]), splat(p.color[2][ch])]);
    let (zero, max) = (_mm_setzero_ps(), splat(255.0));
    let mut k = 0;
    while k < n {
        let kf = _mm_add_ps(splat(k as f32), lane);
        let l1 = _mm_add_ps(l1s, _mm_mul_ps(dl1, kf));
        let l2 = _mm_add_ps(l2s, _mm_mul_ps(dl2, kf));
        let z = _mm_add_ps(_mm_add_ps(z0, _mm_mul_ps(dz1, l1)), _mm_mul_ps(dz2, l2));
        // SAFETY: k + 4 <= n <= depth.len(), so the four floats are in bounds.
        let d = unsafe { _mm_loadu_ps(depth.as_ptr().add(k)) };
        let pass = _mm_cmple_ps(z, d);
        let bits = _mm_movemask_ps(pass);
        if bits != 0 {
            passed += bits.count_ones() as u64;
            let (p1, p2) = if PERSP {
                let l0 = _mm_sub_ps(_mm_sub_ps(one, l1), l2);
                let q = _mm_div_ps(one, _mm_add_ps(_mm_add_ps(_mm_mul_ps(l0, w0), _mm_mul_ps(l1, w1)), _mm_mul_ps(l2, w2)));
                (_mm_mul_ps(_mm_mul_ps(l1, w1), q), _mm_mul_ps(_mm_mul_ps(l2, w2), q))
            } else {
                (l1, l2)
            };
            // One channel: ×255, clamp (NaN becomes 0), round half to even (the default
            // MXCSR rounding), as 32-bit integers.
            let channel = |pl: &[__m128; 3]| {
                let v = _mm_add_ps(_mm_add_ps(pl[0], _mm_mul_ps(pl[1], p1)), _mm_mul_ps(pl[2], p2));
                _mm_cvtps_epi32(_mm_min_ps(_mm_max_ps(_mm_mul_ps(v, max), zero), max))
            };
            let rgba = _mm_or_si128(
                _mm_or_si128(channel(&planes[0]), _mm_slli_epi32::<8>(channel(&planes[1]))),
                _mm_or_si128(_mm_slli_epi32::<16>(channel(&planes[2])), _mm_slli_epi32::<24>(channel(&planes[3]))),
            );
            let m = _mm_castps_si128(pass);
            // SAFETY: k + 4 <= n <= color.len() and depth.len().
            unsafe {
                let cp = color.as_mut_ptr().add(k) as *mut __m128i;
                let old = _mm_loadu_si128(cp);
                _mm_storeu_si128(cp, _mm_or_si128(_mm_and_si128(m, rgba), _mm_andnot_si128(m, old)));
                if p.depth_write {
                    _mm_storeu_ps(depth.as_mut_ptr().add(k), _mm_or_ps(_mm_and_ps(pass, z), _mm_andnot_ps(pass, d)));
                }
            }
        }
        k += 4;
    }
    (n, passed)
}

/// Without SSE2 every pixel goes through the scalar loop.
#[cfg(not(target_arch = "x86_64"))]
pub fn opaque_span<const PERSP: bool>(_: &SpanParams, _: &mut [f32], _: &mut [u32]) -> (usize, u64) {
    (0, 0)
}
