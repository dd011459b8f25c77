//! The hot loop of the rasterizer, four pixels at a time: depth-tested spans of Gouraud- or
//! flat-shaded triangles, opaque or blended (the common case, and all of the fill-bound
//! benchmarks). It computes exactly what the scalar loop in `raster.rs` computes, with the
//! same floating-point operations in the same order, so a pixel's value does not depend on
//! which loop drew it; SSE2 is part of every x86-64 CPU, so no detection is needed.

use glam::Vec4;

/// The per-span inputs.
pub enum SpanParams {
    /// Constant w: depth and colour (scaled to 0..255) are `start + step·k` at pixel k.
    Affine {
        /// Depth at the first pixel.
        z: f32,
        /// Depth step per pixel.
        dz: f32,
        /// Colour at the first pixel, scaled to 0..255.
        color: Vec4,
        /// Colour step per pixel, scaled to 0..255.
        dcolor: Vec4,
    },
    /// Perspective-correct: barycentrics λ1, λ2 at the first pixel and their steps, the
    /// depth plane, 1/w at the vertices and the colour planes `c0 + d1·p1 + d2·p2`.
    Perspective {
        /// λ1 at the first pixel.
        l1s: f32,
        /// λ2 at the first pixel.
        l2s: f32,
        /// λ1 step per pixel.
        dl1: f32,
        /// λ2 step per pixel.
        dl2: f32,
        /// Depth at vertex 0 and its differences to vertices 1 and 2.
        z: [f32; 3],
        /// 1/w at the three vertices.
        inv_w: [f32; 3],
        /// Colour at vertex 0 and its differences to vertices 1 and 2.
        color: [Vec4; 3],
    },
}

/// Draws the first `len` pixels of `depth` and `color` (the rest of the tile row and beyond
/// it), four at a time. The last group of four may reach past `len`: those lanes are masked
/// and their pixels written back unchanged; where it would reach past the slices it is left
/// out. Returns how many pixels it drew and how many passed the depth test; the caller draws
/// the rest.
/// Draws the first `len` pixels of `depth` and `color` (the rest of the tile row and beyond
/// it), four at a time. The last group of four may reach past `len`: those lanes are masked
/// and their pixels written back unchanged; where it would reach past the slices it is left
/// out. Returns how many pixels it drew and how many passed the depth test; the caller draws
/// the rest.
#[cfg(target_arch = "x86_64")]
pub fn span(
    p: &SpanParams,
    blend: bool,
    depth_write: bool,
    len: usize,
    depth: &mut [f32],
    color: &mut [u32],
) -> (usize, u64) {
    let persp = matches!(p, SpanParams::Perspective { .. });
    // SAFETY: SSE2 is part of the x86-64 baseline, so every x86-64 CPU has it.
    unsafe {
        match (persp, blend) {
            (false, false) => span_sse2::<false, false>(p, depth_write, len, depth, color),
            (true, false) => span_sse2::<true, false>(p, depth_write, len, depth, color),
            (false, true) => span_sse2::<false, true>(p, depth_write, len, depth, color),
            (true, true) => span_sse2::<true, true>(p, depth_write, len, depth, color),
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn span_sse2<const PERSP: bool, const BLEND: bool>(
    p: &SpanParams,
    depth_write: bool,
    len: usize,
    depth: &mut [f32],
    color: &mut [u32],
) -> (usize, u64) {
    use std::arch::x86_64::*;
    let room = depth.len().min(color.len());
    let n = if len.next_multiple_of(4) <= room {
        len.next_multiple_of(4)
    } else {
        len.min(room) & !3
    };
    let len_f = _mm_set1_ps(len as f32);
    let mut passed = 0u64;
    let splat = _mm_set1_ps;
    let lane = _mm_setr_ps(0.0, 1.0, 2.0, 3.0);
    let (zero, max, one) = (_mm_setzero_ps(), splat(255.0), splat(1.0));
    // Affine: start (a) and step (b) of depth and the four channels. Perspective: the
    // barycentric and 1/w values, the depth plane in a[0], b[0], b[1], and the colour planes.
    let (mut a, mut b) = ([zero; 5], [zero; 5]);
    let mut persp = [zero; 7];
    let mut planes = [[zero; 3]; 4];
    match p {
        SpanParams::Affine {
            z,
            dz,
            color,
            dcolor,
        } => {
            a[0] = splat(*z);
            b[0] = splat(*dz);
            for ch in 0..4 {
                a[ch + 1] = splat(color[ch]);
                b[ch + 1] = splat(dcolor[ch]);
            }
        }
        SpanParams::Perspective {
            l1s,
            l2s,
            dl1,
            dl2,
            z,
            inv_w,
            color,
        } => {
            persp = [
                splat(*l1s),
                splat(*l2s),
                splat(*dl1),
                splat(*dl2),
                splat(inv_w[0]),
                splat(inv_w[1]),
                splat(inv_w[2]),
            ];
            a[0] = splat(z[0]);
            b[0] = splat(z[1]);
            b[1] = splat(z[2]);
            planes = std::array::from_fn(|ch| {
                [
                    splat(color[0][ch]),
                    splat(color[1][ch]),
                    splat(color[2][ch]),
                ]
            });
        }
    }
    let bytes = _mm_set1_epi32(0xFF);
    let c127 = _mm_set1_epi32(127);
    let c1 = _mm_set1_epi32(1);
    let mut k = 0;
    while k < n {
        let kf = _mm_add_ps(splat(k as f32), lane);
        let (z, l1, l2) = if PERSP {
            let l1 = _mm_add_ps(persp[0], _mm_mul_ps(persp[2], kf));
            let l2 = _mm_add_ps(persp[1], _mm_mul_ps(persp[3], kf));
            (
                _mm_add_ps(_mm_add_ps(a[0], _mm_mul_ps(b[0], l1)), _mm_mul_ps(b[1], l2)),
                l1,
                l2,
            )
        } else {
            (_mm_add_ps(a[0], _mm_mul_ps(b[0], kf)), zero, zero)
        };
        // SAFETY: k + 4 <= n <= depth.len(), so the four floats are in bounds.
        let d = unsafe { _mm_loadu_ps(depth.as_ptr().add(k)) };
        let pass = _mm_and_ps(_mm_cmple_ps(z, d), _mm_cmplt_ps(kf, len_f));
        let bits = _mm_movemask_ps(pass);
        if bits != 0 {
            passed += bits.count_ones() as u64;
            let (p1, p2) = if PERSP {
                let l0 = _mm_sub_ps(_mm_sub_ps(one, l1), l2);
                let sum = _mm_add_ps(
                    _mm_add_ps(_mm_mul_ps(l0, persp[4]), _mm_mul_ps(l1, persp[5])),
                    _mm_mul_ps(l2, persp[6]),
                );
                let q = _mm_div_ps(one, sum);
                (
                    _mm_mul_ps(_mm_mul_ps(l1, persp[5]), q),
                    _mm_mul_ps(_mm_mul_ps(l2, persp[6]), q),
                )
            } else {
                (zero, zero)
            };
            // One channel scaled to 0..255, clamped (NaN becomes 0) and rounded half to even
            // (the default MXCSR rounding) to a 32-bit integer.
            let channel = |ch: usize| {
                let v = if PERSP {
                    let pl = &planes[ch];
                    _mm_mul_ps(
                        _mm_add_ps(
                            _mm_add_ps(pl[0], _mm_mul_ps(pl[1], p1)),
                            _mm_mul_ps(pl[2], p2),
                        ),
                        max,
                    )
                } else {
                    _mm_add_ps(a[ch + 1], _mm_mul_ps(b[ch + 1], kf))
                };
                _mm_cvtps_epi32(_mm_min_ps(_mm_max_ps(v, zero), max))
            };
            let cp = color.as_mut_ptr().wrapping_add(k) as *mut __m128i;
            // SAFETY: k + 4 <= n <= color.len().
            let old = unsafe { _mm_loadu_si128(cp) };
            let (r, g, bl, al) = (channel(0), channel(1), channel(2), channel(3));
            let (r, g, bl, al) = if BLEND {
                // The 8-bit blend of `blend.rs`: min(mul8(s, α) + mul8(d, 255 − α), 255).
                let inv = _mm_sub_epi32(_mm_set1_epi32(255), al);
                // Products of bytes fit in 16 bits, so the 16-bit multiply is exact;
                // ⌊x/255⌋ = (x + 1 + (x >> 8)) >> 8.
                let mul8 = |x: __m128i, y: __m128i| {
                    let t = _mm_add_epi32(_mm_mullo_epi16(x, y), c127);
                    _mm_srli_epi32::<8>(_mm_add_epi32(_mm_add_epi32(t, c1), _mm_srli_epi32::<8>(t)))
                };
                let mix = |s: __m128i, dst: __m128i| {
                    let v = _mm_add_epi32(mul8(s, al), mul8(_mm_and_si128(dst, bytes), inv));
                    let over = _mm_cmpgt_epi32(v, bytes);
                    _mm_or_si128(_mm_andnot_si128(over, v), _mm_and_si128(over, bytes))
                };
                (
                    mix(r, old),
                    mix(g, _mm_srli_epi32::<8>(old)),
                    mix(bl, _mm_srli_epi32::<16>(old)),
                    mix(al, _mm_srli_epi32::<24>(old)),
                )
            } else {
                (r, g, bl, al)
            };
            let rgba = _mm_or_si128(
                _mm_or_si128(r, _mm_slli_epi32::<8>(g)),
                _mm_or_si128(_mm_slli_epi32::<16>(bl), _mm_slli_epi32::<24>(al)),
            );
            let m = _mm_castps_si128(pass);
            // SAFETY: k + 4 <= n <= color.len() and depth.len().
            unsafe {
                _mm_storeu_si128(
                    cp,
                    _mm_or_si128(_mm_and_si128(m, rgba), _mm_andnot_si128(m, old)),
                );
                if depth_write {
                    _mm_storeu_ps(
                        depth.as_mut_ptr().add(k),
                        _mm_or_ps(_mm_and_ps(pass, z), _mm_andnot_ps(pass, d)),
                    );
                }
            }
        }
        k += 4;
    }
    (n.min(len), passed)
}

/// Without SSE2 every pixel goes through the scalar loop.
#[cfg(not(target_arch = "x86_64"))]
pub fn span(
    _: &SpanParams,
    _: bool,
    _: bool,
    _: usize,
    _: &mut [f32],
    _: &mut [u32],
) -> (usize, u64) {
    (0, 0)
}
