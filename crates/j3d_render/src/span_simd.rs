//! The hot loop of the rasterizer, four pixels at a time: depth-tested spans of Gouraud- or
//! flat-shaded triangles, opaque or blended (the common case, and all of the fill-bound
//! benchmarks). It computes exactly what the scalar loop in `raster.rs` computes, with the
//! same floating-point operations in the same order, so a pixel's value does not depend on
//! which loop drew it; SSE2 is part of every x86-64 CPU, so no detection is needed.

use glam::Vec4;

/// One row of a triangle inside a tile: where its span starts in the tile buffer, its
/// length, and the values at its first pixel.
#[derive(Clone, Copy, Debug, Default)]
pub struct Row {
    /// Index of the span's first pixel in the tile buffers.
    pub base: usize,
    /// Pixels in the span.
    pub len: usize,
    /// Pixels already drawn (set by [`span_rows`]).
    pub done: usize,
    /// Canvas column of the first pixel.
    pub x: i64,
    /// Canvas row counted from the bottom (for the screen door).
    pub y_gl: i64,
    /// λ1 at the first pixel.
    pub l1: f32,
    /// λ2 at the first pixel.
    pub l2: f32,
    /// Depth at the first pixel (affine triangles).
    pub z: f32,
    /// Colour at the first pixel scaled to 0..255 (affine triangles).
    pub color: Vec4,
}

/// What stays the same over all rows of a triangle.
pub enum TriangleParams {
    /// Constant w: depth and colour (scaled to 0..255) are `row start + step·k` at pixel k.
    Affine {
        /// Depth step per pixel.
        dz: f32,
        /// Colour step per pixel, scaled to 0..255.
        dcolor: Vec4,
    },
    /// Perspective-correct: λ steps, the depth plane, 1/w at the vertices and the colour
    /// planes `c0 + d1·p1 + d2·p2`.
    Perspective {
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

/// Draws the rows of a triangle into the tile buffers, four pixels at a time, and sets
/// each row's `done`. A row's last group of four may reach past its end: those lanes are
/// masked and their pixels written back unchanged; where the group would leave the buffers
/// it is left to the caller. Returns the number of pixels that passed the depth test.
#[cfg(target_arch = "x86_64")]
pub fn span_rows(
    p: &TriangleParams,
    blend: bool,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    let persp = matches!(p, TriangleParams::Perspective { .. });
    // SAFETY: SSE2 is part of the x86-64 baseline, so every x86-64 CPU has it.
    unsafe {
        match (persp, blend) {
            (false, false) => rows_sse2::<false, false>(p, depth_write, rows, depth, color),
            (true, false) => rows_sse2::<true, false>(p, depth_write, rows, depth, color),
            (false, true) => rows_sse2::<false, true>(p, depth_write, rows, depth, color),
            (true, true) => rows_sse2::<true, true>(p, depth_write, rows, depth, color),
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn rows_sse2<const PERSP: bool, const BLEND: bool>(
    p: &TriangleParams,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    use std::arch::x86_64::*;
    let room = depth.len().min(color.len());
    let mut passed = 0u64;
    let splat = _mm_set1_ps;
    let lane = _mm_setr_ps(0.0, 1.0, 2.0, 3.0);
    let (zero, max, one) = (_mm_setzero_ps(), splat(255.0), splat(1.0));
    let (bytes, c127, c1) = (_mm_set1_epi32(0xFF), _mm_set1_epi32(127), _mm_set1_epi32(1));
    // Affine: the steps of depth and the four channels. Perspective: λ steps, the depth
    // plane, 1/w and the colour planes.
    let mut step = [zero; 5];
    let mut persp = [zero; 8];
    let mut planes = [[zero; 3]; 4];
    match p {
        TriangleParams::Affine { dz, dcolor } => {
            step[0] = splat(*dz);
            for ch in 0..4 {
                step[ch + 1] = splat(dcolor[ch]);
            }
        }
        TriangleParams::Perspective {
            dl1,
            dl2,
            z,
            inv_w,
            color,
        } => {
            persp = [
                splat(*dl1),
                splat(*dl2),
                splat(z[0]),
                splat(z[1]),
                splat(z[2]),
                splat(inv_w[0]),
                splat(inv_w[1]),
                splat(inv_w[2]),
            ];
            planes = std::array::from_fn(|ch| {
                [
                    splat(color[0][ch]),
                    splat(color[1][ch]),
                    splat(color[2][ch]),
                ]
            });
        }
    }
    for row in rows.iter_mut() {
        let (base, len) = (row.base, row.len);
        let n = if base + len.next_multiple_of(4) <= room {
            len.next_multiple_of(4)
        } else {
            len.min(room - base) & !3
        };
        let len_f = splat(len as f32);
        let (l1s, l2s) = (splat(row.l1), splat(row.l2));
        let start = [
            splat(row.z),
            splat(row.color.x),
            splat(row.color.y),
            splat(row.color.z),
            splat(row.color.w),
        ];
        let mut k = 0;
        while k < n {
            let kf = _mm_add_ps(splat(k as f32), lane);
            let (z, l1, l2) = if PERSP {
                let l1 = _mm_add_ps(l1s, _mm_mul_ps(persp[0], kf));
                let l2 = _mm_add_ps(l2s, _mm_mul_ps(persp[1], kf));
                (
                    _mm_add_ps(
                        _mm_add_ps(persp[2], _mm_mul_ps(persp[3], l1)),
                        _mm_mul_ps(persp[4], l2),
                    ),
                    l1,
                    l2,
                )
            } else {
                (_mm_add_ps(start[0], _mm_mul_ps(step[0], kf)), zero, zero)
            };
            // SAFETY: base + k + 4 <= base + n <= room <= depth.len().
            let dp = unsafe { depth.as_mut_ptr().add(base + k) };
            let d = unsafe { _mm_loadu_ps(dp) };
            let pass = _mm_and_ps(_mm_cmple_ps(z, d), _mm_cmplt_ps(kf, len_f));
            let bits = _mm_movemask_ps(pass);
            if bits != 0 {
                passed += bits.count_ones() as u64;
                let (p1, p2) = if PERSP {
                    let l0 = _mm_sub_ps(_mm_sub_ps(one, l1), l2);
                    let sum = _mm_add_ps(
                        _mm_add_ps(_mm_mul_ps(l0, persp[5]), _mm_mul_ps(l1, persp[6])),
                        _mm_mul_ps(l2, persp[7]),
                    );
                    let q = _mm_div_ps(one, sum);
                    (
                        _mm_mul_ps(_mm_mul_ps(l1, persp[6]), q),
                        _mm_mul_ps(_mm_mul_ps(l2, persp[7]), q),
                    )
                } else {
                    (zero, zero)
                };
                // One channel scaled to 0..255, clamped (NaN becomes 0) and rounded half to
                // even (the default MXCSR rounding) to a 32-bit integer.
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
                        _mm_add_ps(start[ch + 1], _mm_mul_ps(step[ch + 1], kf))
                    };
                    _mm_cvtps_epi32(_mm_min_ps(_mm_max_ps(v, zero), max))
                };
                // SAFETY: base + k + 4 <= room <= color.len().
                let cp = unsafe { color.as_mut_ptr().add(base + k) } as *mut __m128i;
                let old = unsafe { _mm_loadu_si128(cp) };
                let (r, g, bl, al) = (channel(0), channel(1), channel(2), channel(3));
                let (r, g, bl, al) = if BLEND {
                    // The 8-bit blend of `blend.rs`: min(mul8(s, α) + mul8(d, 255 − α), 255).
                    let inv = _mm_sub_epi32(_mm_set1_epi32(255), al);
                    // Products of bytes fit in 16 bits, so the 16-bit multiply is exact;
                    // ⌊x/255⌋ = (x + 1 + (x >> 8)) >> 8.
                    let mul8 = |x: __m128i, y: __m128i| {
                        let t = _mm_add_epi32(_mm_mullo_epi16(x, y), c127);
                        _mm_srli_epi32::<8>(_mm_add_epi32(
                            _mm_add_epi32(t, c1),
                            _mm_srli_epi32::<8>(t),
                        ))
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
                // SAFETY: the same four pixels as the loads above.
                unsafe {
                    _mm_storeu_si128(
                        cp,
                        _mm_or_si128(_mm_and_si128(m, rgba), _mm_andnot_si128(m, old)),
                    );
                    if depth_write {
                        _mm_storeu_ps(dp, _mm_or_ps(_mm_and_ps(pass, z), _mm_andnot_ps(pass, d)));
                    }
                }
            }
            k += 4;
        }
        row.done = n.min(len);
    }
    passed
}

/// Without SSE2 every pixel goes through the scalar loop.
#[cfg(not(target_arch = "x86_64"))]
pub fn span_rows(
    _: &TriangleParams,
    _: bool,
    _: bool,
    _: &mut [Row],
    _: &mut [f32],
    _: &mut [u32],
) -> u64 {
    0
}
