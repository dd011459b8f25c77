//! The hot loop of the rasterizer, several pixels at a time: depth-tested spans of Gouraud-
//! or flat-shaded triangles, opaque or blended (the common case, and all of the fill-bound
//! benchmarks). It computes exactly what the scalar loop in `raster.rs` computes, with the
//! same floating-point operations in the same order (no fused multiply-add), so a pixel's
//! value does not depend on which loop drew it, nor on the CPU.
//!
//! The loop is written once, over the [`Lanes`] operations, and compiled twice: for SSE2
//! (4 pixels; part of every x86-64 CPU) and for AVX2 (8 pixels; used when the CPU has it).

use glam::Vec4;

/// One row of a triangle inside a tile: where its span starts in the tile buffer, its
/// length, and the values at its first pixel.
#[derive(Clone, Copy, Debug, Default)]
pub struct Row {
    /// Index of the span's first pixel in the tile buffers.
    pub base: usize,
    /// Pixels in the span.
    pub len: usize,
    /// Pixels already drawn (set by `span_rows`).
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

/// Draws the rows of a triangle into the tile buffers and sets each row's `done`. A row's
/// last group of pixels may reach past its end: those lanes are masked and their pixels
/// written back unchanged; where the group would leave the buffers it is left to the caller.
/// Returns the number of pixels that passed the depth test. `sse2_only` keeps to SSE2 on
/// a CPU with AVX2.
#[cfg(target_arch = "x86_64")]
pub(crate) fn span_rows(
    sse2_only: bool,
    p: &TriangleParams,
    blend: bool,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    if !sse2_only && std::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        unsafe { rows_avx2(p, blend, depth_write, rows, depth, color) }
    } else {
        // SAFETY: SSE2 is part of the x86-64 baseline.
        unsafe { rows_sse2(p, blend, depth_write, rows, depth, color) }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn rows_avx2(
    p: &TriangleParams,
    blend: bool,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    dispatch::<x86::Avx2>(p, blend, depth_write, rows, depth, color)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn rows_sse2(
    p: &TriangleParams,
    blend: bool,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    dispatch::<x86::Sse2>(p, blend, depth_write, rows, depth, color)
}

#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn dispatch<L: Lanes>(
    p: &TriangleParams,
    blend: bool,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    let persp = matches!(p, TriangleParams::Perspective { .. });
    match (persp, blend) {
        (false, false) => draw::<L, false, false>(p, depth_write, rows, depth, color),
        (true, false) => draw::<L, true, false>(p, depth_write, rows, depth, color),
        (false, true) => draw::<L, false, true>(p, depth_write, rows, depth, color),
        (true, true) => draw::<L, true, true>(p, depth_write, rows, depth, color),
    }
}

/// The vector operations the loop needs, on `N` lanes of f32 (`F`) or i32 (`I`).
///
/// # Safety
/// Implementations use CPU-specific instructions: call them only from code compiled for a
/// CPU that has them (the `#[target_feature]` functions above).
pub unsafe trait Lanes {
    /// Lanes per vector.
    const N: usize;
    /// A vector of f32 (or a lane mask).
    type F: Copy;
    /// A vector of i32.
    type I: Copy;
    /// All lanes `x`.
    fn splat(x: f32) -> Self::F;
    /// Lane i holds i.
    fn index() -> Self::F;
    /// a + b.
    fn add(a: Self::F, b: Self::F) -> Self::F;
    /// a − b.
    fn sub(a: Self::F, b: Self::F) -> Self::F;
    /// a · b.
    fn mul(a: Self::F, b: Self::F) -> Self::F;
    /// a / b.
    fn div(a: Self::F, b: Self::F) -> Self::F;
    /// max(a, b), b when either is NaN.
    fn max(a: Self::F, b: Self::F) -> Self::F;
    /// min(a, b), b when either is NaN.
    fn min(a: Self::F, b: Self::F) -> Self::F;
    /// Mask of a ≤ b.
    fn le(a: Self::F, b: Self::F) -> Self::F;
    /// Mask of a < b.
    fn lt(a: Self::F, b: Self::F) -> Self::F;
    /// Bitwise and of masks.
    fn and(a: Self::F, b: Self::F) -> Self::F;
    /// `m ? a : b` per lane.
    fn select(m: Self::F, a: Self::F, b: Self::F) -> Self::F;
    /// One bit per lane of the mask.
    fn bits(m: Self::F) -> u32;
    /// Round half to even to i32.
    fn round(a: Self::F) -> Self::I;
    /// Loads N floats.
    ///
    /// # Safety
    /// `p` must point to N readable floats.
    unsafe fn load(p: *const f32) -> Self::F;
    /// Stores N floats.
    ///
    /// # Safety
    /// `p` must point to N writable floats.
    unsafe fn store(p: *mut f32, v: Self::F);
    /// Loads N words.
    ///
    /// # Safety
    /// `p` must point to N readable words.
    unsafe fn load_i(p: *const u32) -> Self::I;
    /// Stores N words.
    ///
    /// # Safety
    /// `p` must point to N writable words.
    unsafe fn store_i(p: *mut u32, v: Self::I);
    /// All lanes `x`.
    fn splat_i(x: i32) -> Self::I;
    /// a + b.
    fn add_i(a: Self::I, b: Self::I) -> Self::I;
    /// a − b.
    fn sub_i(a: Self::I, b: Self::I) -> Self::I;
    /// a · b for values below 2¹⁶ whose product fits 16 bits.
    fn mul16(a: Self::I, b: Self::I) -> Self::I;
    /// Bitwise and.
    fn and_i(a: Self::I, b: Self::I) -> Self::I;
    /// Bitwise or.
    fn or_i(a: Self::I, b: Self::I) -> Self::I;
    /// Mask of a > b (signed).
    fn gt_i(a: Self::I, b: Self::I) -> Self::I;
    /// `m ? a : b` per lane.
    fn select_i(m: Self::I, a: Self::I, b: Self::I) -> Self::I;
    /// Logical shift right by S bits.
    fn shr<const S: i32>(a: Self::I) -> Self::I;
    /// Shift left by S bits.
    fn shl<const S: i32>(a: Self::I) -> Self::I;
    /// A float mask as an integer mask.
    fn mask_i(m: Self::F) -> Self::I;
}

/// The loop itself, for any lane width.
#[inline(always)]
fn draw<L: Lanes, const PERSP: bool, const BLEND: bool>(
    p: &TriangleParams,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    let room = depth.len().min(color.len());
    let mut passed = 0u64;
    let splat = L::splat;
    let (zero, one) = (splat(0.0), splat(1.0));
    let c255 = L::splat_i(255);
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
        let n = if base + len.next_multiple_of(L::N) <= room {
            len.next_multiple_of(L::N)
        } else {
            (len.min(room - base) / L::N) * L::N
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
            let kf = L::add(splat(k as f32), L::index());
            let (z, l1, l2) = if PERSP {
                let l1 = L::add(l1s, L::mul(persp[0], kf));
                let l2 = L::add(l2s, L::mul(persp[1], kf));
                (
                    L::add(L::add(persp[2], L::mul(persp[3], l1)), L::mul(persp[4], l2)),
                    l1,
                    l2,
                )
            } else {
                (L::add(start[0], L::mul(step[0], kf)), zero, zero)
            };
            // SAFETY: base + k + N <= base + n <= room <= depth.len(), color.len().
            let (dp, cp) = unsafe {
                (
                    depth.as_mut_ptr().add(base + k),
                    color.as_mut_ptr().add(base + k),
                )
            };
            let d = unsafe { L::load(dp) };
            let pass = L::and(L::le(z, d), L::lt(kf, len_f));
            let bits = L::bits(pass);
            if bits != 0 {
                passed += bits.count_ones() as u64;
                let (p1, p2) = if PERSP {
                    let l0 = L::sub(L::sub(one, l1), l2);
                    let sum = L::add(
                        L::add(L::mul(l0, persp[5]), L::mul(l1, persp[6])),
                        L::mul(l2, persp[7]),
                    );
                    let q = L::div(one, sum);
                    (
                        L::mul(L::mul(l1, persp[6]), q),
                        L::mul(L::mul(l2, persp[7]), q),
                    )
                } else {
                    (zero, zero)
                };
                let channel = |ch: usize| {
                    if PERSP {
                        persp_channel::<L>(&planes[ch], p1, p2)
                    } else {
                        L::add(start[ch + 1], L::mul(step[ch + 1], kf))
                    }
                };
                // SAFETY: as above.
                let old = unsafe { L::load_i(cp) };
                let (r, g, b, a) = (
                    to_byte::<L>(channel(0)),
                    to_byte::<L>(channel(1)),
                    to_byte::<L>(channel(2)),
                    to_byte::<L>(channel(3)),
                );
                let (r, g, b, a) = if BLEND {
                    let inv = L::sub_i(c255, a);
                    (
                        mix::<L>(r, a, old, inv),
                        mix::<L>(g, a, L::shr::<8>(old), inv),
                        mix::<L>(b, a, L::shr::<16>(old), inv),
                        mix::<L>(a, a, L::shr::<24>(old), inv),
                    )
                } else {
                    (r, g, b, a)
                };
                let rgba = L::or_i(
                    L::or_i(r, L::shl::<8>(g)),
                    L::or_i(L::shl::<16>(b), L::shl::<24>(a)),
                );
                // SAFETY: the same pixels as the loads above.
                unsafe {
                    L::store_i(cp, L::select_i(L::mask_i(pass), rgba, old));
                    if depth_write {
                        L::store(dp, L::select(pass, z, d));
                    }
                }
            }
            k += L::N;
        }
        row.done = n.min(len);
    }
    passed
}

/// A colour plane `c0 + d1·p1 + d2·p2` at the perspective-correct weights, scaled to 0..255.
#[inline(always)]
fn persp_channel<L: Lanes>(pl: &[L::F; 3], p1: L::F, p2: L::F) -> L::F {
    L::mul(
        L::add(L::add(pl[0], L::mul(pl[1], p1)), L::mul(pl[2], p2)),
        L::splat(255.0),
    )
}

/// A channel scaled to 0..255, clamped (NaN becomes 0) and rounded half to even.
#[inline(always)]
fn to_byte<L: Lanes>(v: L::F) -> L::I {
    L::round(L::min(L::max(v, L::splat(0.0)), L::splat(255.0)))
}

/// `round(x·y/255)` for bytes, with ⌊t/255⌋ = (t + 1 + (t >> 8)) >> 8 (as in `blend.rs`).
#[inline(always)]
fn mul8<L: Lanes>(x: L::I, y: L::I) -> L::I {
    let t = L::add_i(L::mul16(x, y), L::splat_i(127));
    L::shr::<8>(L::add_i(L::add_i(t, L::splat_i(1)), L::shr::<8>(t)))
}

/// One channel of the 8-bit blend of `blend.rs`: min(mul8(s, α) + mul8(d, 255 − α), 255),
/// with the destination channel in the low byte of `dst`.
#[inline(always)]
fn mix<L: Lanes>(s: L::I, alpha: L::I, dst: L::I, inv: L::I) -> L::I {
    let bytes = L::splat_i(0xFF);
    let v = L::add_i(mul8::<L>(s, alpha), mul8::<L>(L::and_i(dst, bytes), inv));
    L::select_i(L::gt_i(v, bytes), bytes, v)
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Lanes;
    use std::arch::x86_64::*;

    /// SSE2: four lanes.
    pub struct Sse2;
    /// AVX2: eight lanes.
    pub struct Avx2;

    // SAFETY: only used inside `#[target_feature(enable = "sse2")]` code (and SSE2 is part of
    // every x86-64 CPU).
    unsafe impl Lanes for Sse2 {
        const N: usize = 4;
        type F = __m128;
        type I = __m128i;
        #[inline(always)]
        fn splat(x: f32) -> __m128 {
            unsafe { _mm_set1_ps(x) }
        }
        #[inline(always)]
        fn index() -> __m128 {
            unsafe { _mm_setr_ps(0.0, 1.0, 2.0, 3.0) }
        }
        #[inline(always)]
        fn add(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_add_ps(a, b) }
        }
        #[inline(always)]
        fn sub(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_sub_ps(a, b) }
        }
        #[inline(always)]
        fn mul(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_mul_ps(a, b) }
        }
        #[inline(always)]
        fn div(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_div_ps(a, b) }
        }
        #[inline(always)]
        fn max(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_max_ps(a, b) }
        }
        #[inline(always)]
        fn min(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_min_ps(a, b) }
        }
        #[inline(always)]
        fn le(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_cmple_ps(a, b) }
        }
        #[inline(always)]
        fn lt(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_cmplt_ps(a, b) }
        }
        #[inline(always)]
        fn and(a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_and_ps(a, b) }
        }
        #[inline(always)]
        fn select(m: __m128, a: __m128, b: __m128) -> __m128 {
            unsafe { _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)) }
        }
        #[inline(always)]
        fn bits(m: __m128) -> u32 {
            unsafe { _mm_movemask_ps(m) as u32 }
        }
        #[inline(always)]
        fn round(a: __m128) -> __m128i {
            unsafe { _mm_cvtps_epi32(a) }
        }
        #[inline(always)]
        unsafe fn load(p: *const f32) -> __m128 {
            unsafe { _mm_loadu_ps(p) }
        }
        #[inline(always)]
        unsafe fn store(p: *mut f32, v: __m128) {
            unsafe { _mm_storeu_ps(p, v) }
        }
        #[inline(always)]
        unsafe fn load_i(p: *const u32) -> __m128i {
            unsafe { _mm_loadu_si128(p as *const __m128i) }
        }
        #[inline(always)]
        unsafe fn store_i(p: *mut u32, v: __m128i) {
            unsafe { _mm_storeu_si128(p as *mut __m128i, v) }
        }
        #[inline(always)]
        fn splat_i(x: i32) -> __m128i {
            unsafe { _mm_set1_epi32(x) }
        }
        #[inline(always)]
        fn add_i(a: __m128i, b: __m128i) -> __m128i {
            unsafe { _mm_add_epi32(a, b) }
        }
        #[inline(always)]
        fn sub_i(a: __m128i, b: __m128i) -> __m128i {
            unsafe { _mm_sub_epi32(a, b) }
        }
        #[inline(always)]
        fn mul16(a: __m128i, b: __m128i) -> __m128i {
            unsafe { _mm_mullo_epi16(a, b) }
        }
        #[inline(always)]
        fn and_i(a: __m128i, b: __m128i) -> __m128i {
            unsafe { _mm_and_si128(a, b) }
        }
        #[inline(always)]
        fn or_i(a: __m128i, b: __m128i) -> __m128i {
            unsafe { _mm_or_si128(a, b) }
        }
        #[inline(always)]
        fn gt_i(a: __m128i, b: __m128i) -> __m128i {
            unsafe { _mm_cmpgt_epi32(a, b) }
        }
        #[inline(always)]
        fn select_i(m: __m128i, a: __m128i, b: __m128i) -> __m128i {
            unsafe { _mm_or_si128(_mm_and_si128(m, a), _mm_andnot_si128(m, b)) }
        }
        #[inline(always)]
        fn shr<const S: i32>(a: __m128i) -> __m128i {
            unsafe { _mm_srli_epi32::<S>(a) }
        }
        #[inline(always)]
        fn shl<const S: i32>(a: __m128i) -> __m128i {
            unsafe { _mm_slli_epi32::<S>(a) }
        }
        #[inline(always)]
        fn mask_i(m: __m128) -> __m128i {
            unsafe { _mm_castps_si128(m) }
        }
    }

    // SAFETY: only used inside `#[target_feature(enable = "avx2")]` code, which runs only
    // after `is_x86_feature_detected!("avx2")`.
    unsafe impl Lanes for Avx2 {
        const N: usize = 8;
        type F = __m256;
        type I = __m256i;
        #[inline(always)]
        fn splat(x: f32) -> __m256 {
            unsafe { _mm256_set1_ps(x) }
        }
        #[inline(always)]
        fn index() -> __m256 {
            unsafe { _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0) }
        }
        #[inline(always)]
        fn add(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_add_ps(a, b) }
        }
        #[inline(always)]
        fn sub(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_sub_ps(a, b) }
        }
        #[inline(always)]
        fn mul(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_mul_ps(a, b) }
        }
        #[inline(always)]
        fn div(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_div_ps(a, b) }
        }
        #[inline(always)]
        fn max(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_max_ps(a, b) }
        }
        #[inline(always)]
        fn min(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_min_ps(a, b) }
        }
        #[inline(always)]
        fn le(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_cmp_ps::<_CMP_LE_OS>(a, b) }
        }
        #[inline(always)]
        fn lt(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_cmp_ps::<_CMP_LT_OS>(a, b) }
        }
        #[inline(always)]
        fn and(a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_and_ps(a, b) }
        }
        #[inline(always)]
        fn select(m: __m256, a: __m256, b: __m256) -> __m256 {
            unsafe { _mm256_blendv_ps(b, a, m) }
        }
        #[inline(always)]
        fn bits(m: __m256) -> u32 {
            unsafe { _mm256_movemask_ps(m) as u32 }
        }
        #[inline(always)]
        fn round(a: __m256) -> __m256i {
            unsafe { _mm256_cvtps_epi32(a) }
        }
        #[inline(always)]
        unsafe fn load(p: *const f32) -> __m256 {
            unsafe { _mm256_loadu_ps(p) }
        }
        #[inline(always)]
        unsafe fn store(p: *mut f32, v: __m256) {
            unsafe { _mm256_storeu_ps(p, v) }
        }
        #[inline(always)]
        unsafe fn load_i(p: *const u32) -> __m256i {
            unsafe { _mm256_loadu_si256(p as *const __m256i) }
        }
        #[inline(always)]
        unsafe fn store_i(p: *mut u32, v: __m256i) {
            unsafe { _mm256_storeu_si256(p as *mut __m256i, v) }
        }
        #[inline(always)]
        fn splat_i(x: i32) -> __m256i {
            unsafe { _mm256_set1_epi32(x) }
        }
        #[inline(always)]
        fn add_i(a: __m256i, b: __m256i) -> __m256i {
            unsafe { _mm256_add_epi32(a, b) }
        }
        #[inline(always)]
        fn sub_i(a: __m256i, b: __m256i) -> __m256i {
            unsafe { _mm256_sub_epi32(a, b) }
        }
        #[inline(always)]
        fn mul16(a: __m256i, b: __m256i) -> __m256i {
            unsafe { _mm256_mullo_epi16(a, b) }
        }
        #[inline(always)]
        fn and_i(a: __m256i, b: __m256i) -> __m256i {
            unsafe { _mm256_and_si256(a, b) }
        }
        #[inline(always)]
        fn or_i(a: __m256i, b: __m256i) -> __m256i {
            unsafe { _mm256_or_si256(a, b) }
        }
        #[inline(always)]
        fn gt_i(a: __m256i, b: __m256i) -> __m256i {
            unsafe { _mm256_cmpgt_epi32(a, b) }
        }
        #[inline(always)]
        fn select_i(m: __m256i, a: __m256i, b: __m256i) -> __m256i {
            unsafe { _mm256_blendv_epi8(b, a, m) }
        }
        #[inline(always)]
        fn shr<const S: i32>(a: __m256i) -> __m256i {
            unsafe { _mm256_srli_epi32::<S>(a) }
        }
        #[inline(always)]
        fn shl<const S: i32>(a: __m256i) -> __m256i {
            unsafe { _mm256_slli_epi32::<S>(a) }
        }
        #[inline(always)]
        fn mask_i(m: __m256) -> __m256i {
            unsafe { _mm256_castps_si256(m) }
        }
    }
}

/// Without x86-64 SIMD every pixel goes through the scalar loop.
#[cfg(not(target_arch = "x86_64"))]
pub(crate) fn span_rows(
    _: bool,
    _: &TriangleParams,
    _: bool,
    _: bool,
    _: &mut [Row],
    _: &mut [f32],
    _: &mut [u32],
) -> u64 {
    0
}
