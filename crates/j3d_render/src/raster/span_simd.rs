//! The hot loop of the rasterizer, several pixels at a time: depth-tested spans of Gouraud-
//! or flat-shaded triangles, opaque or blended (the common case, and all of the fill-bound
//! benchmarks). It computes exactly what the scalar loop in `raster.rs` computes, with the
//! same floating-point operations in the same order (no fused multiply-add), so a pixel's
//! value does not depend on which loop drew it, nor on the CPU.
//!
//! The loop is written once, over the [`Lanes`] operations, and compiled twice: for SSE2
//! (4 pixels; part of every x86-64 CPU) and for AVX2 (8 pixels; used when the CPU has it).
//!
//! **Why it is sound.** The operations are methods of a *token*: a zero-sized value that
//! only feature detection can make (`Avx2::detect` returns one only when the CPU has AVX2;
//! `Sse2::new` exists because SSE2 is part of x86-64). Holding the token proves that the
//! instructions exist, so the operations are safe functions; only the loads and stores are
//! `unsafe`, for their pointers, and the loop checks their bounds (`debug_assert!`) where
//! it makes them.

use glam::Vec4;

/// The loop that draws depth-tested Gouraud and flat spans.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SpanLoop {
    /// The widest the CPU has: AVX2 (8 pixels) or SSE2 (4 pixels).
    #[default]
    Auto,
    /// SSE2 (4 pixels), even where AVX2 is available.
    Sse2,
    /// One pixel at a time.
    Scalar,
}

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
    match x86::Avx2::detect() {
        Some(avx2) if !sse2_only => {
            // SAFETY: the token exists, so the CPU has AVX2 (what rows_avx2 is compiled for).
            unsafe { rows_avx2(avx2, p, blend, depth_write, rows, depth, color) }
        }
        _ => {
            let sse2 = x86::Sse2::new();
            // SAFETY: the token exists, so the CPU has SSE2 (what rows_sse2 is compiled for).
            unsafe { rows_sse2(sse2, p, blend, depth_write, rows, depth, color) }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn rows_avx2(
    lanes: x86::Avx2,
    p: &TriangleParams,
    blend: bool,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    dispatch(lanes, p, blend, depth_write, rows, depth, color)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn rows_sse2(
    lanes: x86::Sse2,
    p: &TriangleParams,
    blend: bool,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    dispatch(lanes, p, blend, depth_write, rows, depth, color)
}

#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn dispatch<L: Lanes>(
    l: L,
    p: &TriangleParams,
    blend: bool,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    let persp = matches!(p, TriangleParams::Perspective { .. });
    match (persp, blend) {
        (false, false) => draw::<L, false, false>(l, p, depth_write, rows, depth, color),
        (true, false) => draw::<L, true, false>(l, p, depth_write, rows, depth, color),
        (false, true) => draw::<L, false, true>(l, p, depth_write, rows, depth, color),
        (true, true) => draw::<L, true, true>(l, p, depth_write, rows, depth, color),
    }
}

/// The vector operations the loop needs, on `N` lanes of f32 (`F`) or i32 (`I`), as methods
/// of a token whose existence proves that the CPU has the instructions.
trait Lanes: Copy {
    /// Lanes per vector.
    const N: usize;
    /// A vector of f32 (or a lane mask).
    type F: Copy;
    /// A vector of i32.
    type I: Copy;
    /// All lanes `x`.
    fn splat(self, x: f32) -> Self::F;
    /// Lane i holds i.
    fn index(self) -> Self::F;
    /// a + b.
    fn add(self, a: Self::F, b: Self::F) -> Self::F;
    /// a − b.
    fn sub(self, a: Self::F, b: Self::F) -> Self::F;
    /// a · b.
    fn mul(self, a: Self::F, b: Self::F) -> Self::F;
    /// a / b.
    fn div(self, a: Self::F, b: Self::F) -> Self::F;
    /// max(a, b), b when either is NaN.
    fn max(self, a: Self::F, b: Self::F) -> Self::F;
    /// min(a, b), b when either is NaN.
    fn min(self, a: Self::F, b: Self::F) -> Self::F;
    /// Mask of a ≤ b.
    fn le(self, a: Self::F, b: Self::F) -> Self::F;
    /// Mask of a < b.
    fn lt(self, a: Self::F, b: Self::F) -> Self::F;
    /// Bitwise and of masks.
    fn and(self, a: Self::F, b: Self::F) -> Self::F;
    /// `m ? a : b` per lane.
    fn select(self, m: Self::F, a: Self::F, b: Self::F) -> Self::F;
    /// One bit per lane of the mask.
    fn bits(self, m: Self::F) -> u32;
    /// Round half to even to i32.
    fn round(self, a: Self::F) -> Self::I;
    /// Loads N floats.
    ///
    /// # Safety
    /// `p` must point to N readable floats.
    unsafe fn load(self, p: *const f32) -> Self::F;
    /// Stores N floats.
    ///
    /// # Safety
    /// `p` must point to N writable floats.
    unsafe fn store(self, p: *mut f32, v: Self::F);
    /// Loads N words.
    ///
    /// # Safety
    /// `p` must point to N readable words.
    unsafe fn load_i(self, p: *const u32) -> Self::I;
    /// Stores N words.
    ///
    /// # Safety
    /// `p` must point to N writable words.
    unsafe fn store_i(self, p: *mut u32, v: Self::I);
    /// All lanes `x`.
    fn splat_i(self, x: i32) -> Self::I;
    /// a + b.
    fn add_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// a − b.
    fn sub_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// a · b for values below 2¹⁶ whose product fits 16 bits.
    fn mul16(self, a: Self::I, b: Self::I) -> Self::I;
    /// Bitwise and.
    fn and_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// Bitwise or.
    fn or_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// Mask of a > b (signed).
    fn gt_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// `m ? a : b` per lane.
    fn select_i(self, m: Self::I, a: Self::I, b: Self::I) -> Self::I;
    /// Logical shift right by S bits.
    fn shr<const S: i32>(self, a: Self::I) -> Self::I;
    /// Shift left by S bits.
    fn shl<const S: i32>(self, a: Self::I) -> Self::I;
    /// A float mask as an integer mask.
    fn mask_i(self, m: Self::F) -> Self::I;
}

/// The loop itself, for any lane width.
#[inline(always)]
fn draw<L: Lanes, const PERSP: bool, const BLEND: bool>(
    l: L,
    p: &TriangleParams,
    depth_write: bool,
    rows: &mut [Row],
    depth: &mut [f32],
    color: &mut [u32],
) -> u64 {
    let room = depth.len().min(color.len());
    let mut passed = 0u64;
    let splat = |x: f32| l.splat(x);
    let (zero, one) = (splat(0.0), splat(1.0));
    let c255 = l.splat_i(255);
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
        debug_assert!(base <= room, "a row starts inside the tile's buffers");
        // The whole groups of N pixels from `base` that stay inside the buffers.
        let n = if base + len.next_multiple_of(L::N) <= room {
            len.next_multiple_of(L::N)
        } else {
            (len.min(room.saturating_sub(base)) / L::N) * L::N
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
            let kf = l.add(splat(k as f32), l.index());
            let (z, l1, l2) = if PERSP {
                let l1 = l.add(l1s, l.mul(persp[0], kf));
                let l2 = l.add(l2s, l.mul(persp[1], kf));
                (
                    l.add(l.add(persp[2], l.mul(persp[3], l1)), l.mul(persp[4], l2)),
                    l1,
                    l2,
                )
            } else {
                (l.add(start[0], l.mul(step[0], kf)), zero, zero)
            };
            debug_assert!(base + k + L::N <= room);
            // SAFETY: k < n and both are multiples of N, so base + k + N ≤ base + n ≤ room,
            // and room is the length of the shorter buffer: both offsets stay inside.
            let (dp, cp) = unsafe {
                (
                    depth.as_mut_ptr().add(base + k),
                    color.as_mut_ptr().add(base + k),
                )
            };
            // SAFETY: dp points to N floats of `depth` (above).
            let d = unsafe { l.load(dp) };
            let pass = l.and(l.le(z, d), l.lt(kf, len_f));
            let bits = l.bits(pass);
            if bits != 0 {
                passed += bits.count_ones() as u64;
                let (p1, p2) = if PERSP {
                    let l0 = l.sub(l.sub(one, l1), l2);
                    let sum = l.add(
                        l.add(l.mul(l0, persp[5]), l.mul(l1, persp[6])),
                        l.mul(l2, persp[7]),
                    );
                    let q = l.div(one, sum);
                    (l.mul(l.mul(l1, persp[6]), q), l.mul(l.mul(l2, persp[7]), q))
                } else {
                    (zero, zero)
                };
                let channel = |ch: usize| {
                    if PERSP {
                        persp_channel(l, &planes[ch], p1, p2)
                    } else {
                        l.add(start[ch + 1], l.mul(step[ch + 1], kf))
                    }
                };
                // SAFETY: cp points to N words of `color` (above).
                let old = unsafe { l.load_i(cp) };
                let (r, g, b, a) = (
                    to_byte(l, channel(0)),
                    to_byte(l, channel(1)),
                    to_byte(l, channel(2)),
                    to_byte(l, channel(3)),
                );
                let (r, g, b, a) = if BLEND {
                    let inv = l.sub_i(c255, a);
                    (
                        mix(l, r, a, old, inv),
                        mix(l, g, a, l.shr::<8>(old), inv),
                        mix(l, b, a, l.shr::<16>(old), inv),
                        mix(l, a, a, l.shr::<24>(old), inv),
                    )
                } else {
                    (r, g, b, a)
                };
                let rgba = l.or_i(
                    l.or_i(r, l.shl::<8>(g)),
                    l.or_i(l.shl::<16>(b), l.shl::<24>(a)),
                );
                // SAFETY: the same N words and N floats as the loads above, which nothing else
                // borrows while the loop runs.
                unsafe {
                    l.store_i(cp, l.select_i(l.mask_i(pass), rgba, old));
                    if depth_write {
                        l.store(dp, l.select(pass, z, d));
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
fn persp_channel<L: Lanes>(l: L, pl: &[L::F; 3], p1: L::F, p2: L::F) -> L::F {
    l.mul(
        l.add(l.add(pl[0], l.mul(pl[1], p1)), l.mul(pl[2], p2)),
        l.splat(255.0),
    )
}

/// A channel scaled to 0..255, clamped (NaN becomes 0) and rounded half to even.
#[inline(always)]
fn to_byte<L: Lanes>(l: L, v: L::F) -> L::I {
    l.round(l.min(l.max(v, l.splat(0.0)), l.splat(255.0)))
}

/// `round(x·y/255)` for bytes, with ⌊t/255⌋ = (t + 1 + (t >> 8)) >> 8 (as in `blend.rs`).
#[inline(always)]
fn mul8<L: Lanes>(l: L, x: L::I, y: L::I) -> L::I {
    let t = l.add_i(l.mul16(x, y), l.splat_i(127));
    l.shr::<8>(l.add_i(l.add_i(t, l.splat_i(1)), l.shr::<8>(t)))
}

/// One channel of the 8-bit blend of `blend.rs`: min(mul8(s, α) + mul8(d, 255 − α), 255),
/// with the destination channel in the low byte of `dst`.
#[inline(always)]
fn mix<L: Lanes>(l: L, s: L::I, alpha: L::I, dst: L::I, inv: L::I) -> L::I {
    let bytes = l.splat_i(0xFF);
    let v = l.add_i(mul8(l, s, alpha), mul8(l, l.and_i(dst, bytes), inv));
    l.select_i(l.gt_i(v, bytes), bytes, v)
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Lanes;
    use std::arch::x86_64::*;

    /// SSE2, four lanes: the token that proves the CPU has SSE2 (every x86-64 CPU does). Its
    /// field is private, so [`Sse2::new`] is the only way to make one.
    #[derive(Clone, Copy)]
    pub struct Sse2(());

    impl Sse2 {
        /// The SSE2 token: SSE2 is part of the x86-64 instruction set.
        pub fn new() -> Sse2 {
            Sse2(())
        }
    }

    /// AVX2, eight lanes: the token that proves the CPU has AVX2. Its field is private, so
    /// [`Avx2::detect`] is the only way to make one.
    #[derive(Clone, Copy)]
    pub struct Avx2(());

    impl Avx2 {
        /// The AVX2 token, when the CPU running this has AVX2.
        pub fn detect() -> Option<Avx2> {
            std::is_x86_feature_detected!("avx2").then_some(Avx2(()))
        }
    }

    /// An SSE2 intrinsic that needs nothing but SSE2.
    macro_rules! sse2 {
        ($e:expr) => {
            // SAFETY: the intrinsic needs only SSE2, and an `Sse2` token exists (only on
            // x86-64, which has SSE2).
            unsafe { $e }
        };
    }

    /// An AVX2 (or AVX) intrinsic that needs nothing but AVX2.
    macro_rules! avx2 {
        ($e:expr) => {
            // SAFETY: the intrinsic needs only AVX2 (AVX2 implies AVX), and an `Avx2` token
            // exists, which `Avx2::detect` makes only when the CPU has AVX2.
            unsafe { $e }
        };
    }

    impl Lanes for Sse2 {
        const N: usize = 4;
        type F = __m128;
        type I = __m128i;
        #[inline(always)]
        fn splat(self, x: f32) -> __m128 {
            sse2!(_mm_set1_ps(x))
        }
        #[inline(always)]
        fn index(self) -> __m128 {
            sse2!(_mm_setr_ps(0.0, 1.0, 2.0, 3.0))
        }
        #[inline(always)]
        fn add(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_add_ps(a, b))
        }
        #[inline(always)]
        fn sub(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_sub_ps(a, b))
        }
        #[inline(always)]
        fn mul(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_mul_ps(a, b))
        }
        #[inline(always)]
        fn div(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_div_ps(a, b))
        }
        #[inline(always)]
        fn max(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_max_ps(a, b))
        }
        #[inline(always)]
        fn min(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_min_ps(a, b))
        }
        #[inline(always)]
        fn le(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_cmple_ps(a, b))
        }
        #[inline(always)]
        fn lt(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_cmplt_ps(a, b))
        }
        #[inline(always)]
        fn and(self, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_and_ps(a, b))
        }
        #[inline(always)]
        fn select(self, m: __m128, a: __m128, b: __m128) -> __m128 {
            sse2!(_mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)))
        }
        #[inline(always)]
        fn bits(self, m: __m128) -> u32 {
            sse2!(_mm_movemask_ps(m) as u32)
        }
        #[inline(always)]
        fn round(self, a: __m128) -> __m128i {
            sse2!(_mm_cvtps_epi32(a))
        }
        #[inline(always)]
        unsafe fn load(self, p: *const f32) -> __m128 {
            // SAFETY: the caller keeps this function's pointer contract; the token
            // proves the CPU feature.
            unsafe { _mm_loadu_ps(p) }
        }
        #[inline(always)]
        unsafe fn store(self, p: *mut f32, v: __m128) {
            // SAFETY: the caller keeps this function's pointer contract; the token
            // proves the CPU feature.
            unsafe { _mm_storeu_ps(p, v) }
        }
        #[inline(always)]
        unsafe fn load_i(self, p: *const u32) -> __m128i {
            // SAFETY: the caller keeps this function's pointer contract; the token
            // proves the CPU feature.
            unsafe { _mm_loadu_si128(p as *const __m128i) }
        }
        #[inline(always)]
        unsafe fn store_i(self, p: *mut u32, v: __m128i) {
            // SAFETY: the caller keeps this function's pointer contract; the token
            // proves the CPU feature.
            unsafe { _mm_storeu_si128(p as *mut __m128i, v) }
        }
        #[inline(always)]
        fn splat_i(self, x: i32) -> __m128i {
            sse2!(_mm_set1_epi32(x))
        }
        #[inline(always)]
        fn add_i(self, a: __m128i, b: __m128i) -> __m128i {
            sse2!(_mm_add_epi32(a, b))
        }
        #[inline(always)]
        fn sub_i(self, a: __m128i, b: __m128i) -> __m128i {
            sse2!(_mm_sub_epi32(a, b))
        }
        #[inline(always)]
        fn mul16(self, a: __m128i, b: __m128i) -> __m128i {
            sse2!(_mm_mullo_epi16(a, b))
        }
        #[inline(always)]
        fn and_i(self, a: __m128i, b: __m128i) -> __m128i {
            sse2!(_mm_and_si128(a, b))
        }
        #[inline(always)]
        fn or_i(self, a: __m128i, b: __m128i) -> __m128i {
            sse2!(_mm_or_si128(a, b))
        }
        #[inline(always)]
        fn gt_i(self, a: __m128i, b: __m128i) -> __m128i {
            sse2!(_mm_cmpgt_epi32(a, b))
        }
        #[inline(always)]
        fn select_i(self, m: __m128i, a: __m128i, b: __m128i) -> __m128i {
            sse2!(_mm_or_si128(_mm_and_si128(m, a), _mm_andnot_si128(m, b)))
        }
        #[inline(always)]
        fn shr<const S: i32>(self, a: __m128i) -> __m128i {
            sse2!(_mm_srli_epi32::<S>(a))
        }
        #[inline(always)]
        fn shl<const S: i32>(self, a: __m128i) -> __m128i {
            sse2!(_mm_slli_epi32::<S>(a))
        }
        #[inline(always)]
        fn mask_i(self, m: __m128) -> __m128i {
            sse2!(_mm_castps_si128(m))
        }
    }

    impl Lanes for Avx2 {
        const N: usize = 8;
        type F = __m256;
        type I = __m256i;
        #[inline(always)]
        fn splat(self, x: f32) -> __m256 {
            avx2!(_mm256_set1_ps(x))
        }
        #[inline(always)]
        fn index(self) -> __m256 {
            avx2!(_mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0))
        }
        #[inline(always)]
        fn add(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_add_ps(a, b))
        }
        #[inline(always)]
        fn sub(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_sub_ps(a, b))
        }
        #[inline(always)]
        fn mul(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_mul_ps(a, b))
        }
        #[inline(always)]
        fn div(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_div_ps(a, b))
        }
        #[inline(always)]
        fn max(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_max_ps(a, b))
        }
        #[inline(always)]
        fn min(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_min_ps(a, b))
        }
        #[inline(always)]
        fn le(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_cmp_ps::<_CMP_LE_OS>(a, b))
        }
        #[inline(always)]
        fn lt(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_cmp_ps::<_CMP_LT_OS>(a, b))
        }
        #[inline(always)]
        fn and(self, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_and_ps(a, b))
        }
        #[inline(always)]
        fn select(self, m: __m256, a: __m256, b: __m256) -> __m256 {
            avx2!(_mm256_blendv_ps(b, a, m))
        }
        #[inline(always)]
        fn bits(self, m: __m256) -> u32 {
            avx2!(_mm256_movemask_ps(m) as u32)
        }
        #[inline(always)]
        fn round(self, a: __m256) -> __m256i {
            avx2!(_mm256_cvtps_epi32(a))
        }
        #[inline(always)]
        unsafe fn load(self, p: *const f32) -> __m256 {
            // SAFETY: the caller keeps this function's pointer contract; the token
            // proves the CPU feature.
            unsafe { _mm256_loadu_ps(p) }
        }
        #[inline(always)]
        unsafe fn store(self, p: *mut f32, v: __m256) {
            // SAFETY: the caller keeps this function's pointer contract; the token
            // proves the CPU feature.
            unsafe { _mm256_storeu_ps(p, v) }
        }
        #[inline(always)]
        unsafe fn load_i(self, p: *const u32) -> __m256i {
            // SAFETY: the caller keeps this function's pointer contract; the token
            // proves the CPU feature.
            unsafe { _mm256_loadu_si256(p as *const __m256i) }
        }
        #[inline(always)]
        unsafe fn store_i(self, p: *mut u32, v: __m256i) {
            // SAFETY: the caller keeps this function's pointer contract; the token
            // proves the CPU feature.
            unsafe { _mm256_storeu_si256(p as *mut __m256i, v) }
        }
        #[inline(always)]
        fn splat_i(self, x: i32) -> __m256i {
            avx2!(_mm256_set1_epi32(x))
        }
        #[inline(always)]
        fn add_i(self, a: __m256i, b: __m256i) -> __m256i {
            avx2!(_mm256_add_epi32(a, b))
        }
        #[inline(always)]
        fn sub_i(self, a: __m256i, b: __m256i) -> __m256i {
            avx2!(_mm256_sub_epi32(a, b))
        }
        #[inline(always)]
        fn mul16(self, a: __m256i, b: __m256i) -> __m256i {
            avx2!(_mm256_mullo_epi16(a, b))
        }
        #[inline(always)]
        fn and_i(self, a: __m256i, b: __m256i) -> __m256i {
            avx2!(_mm256_and_si256(a, b))
        }
        #[inline(always)]
        fn or_i(self, a: __m256i, b: __m256i) -> __m256i {
            avx2!(_mm256_or_si256(a, b))
        }
        #[inline(always)]
        fn gt_i(self, a: __m256i, b: __m256i) -> __m256i {
            avx2!(_mm256_cmpgt_epi32(a, b))
        }
        #[inline(always)]
        fn select_i(self, m: __m256i, a: __m256i, b: __m256i) -> __m256i {
            avx2!(_mm256_blendv_epi8(b, a, m))
        }
        #[inline(always)]
        fn shr<const S: i32>(self, a: __m256i) -> __m256i {
            avx2!(_mm256_srli_epi32::<S>(a))
        }
        #[inline(always)]
        fn shl<const S: i32>(self, a: __m256i) -> __m256i {
            avx2!(_mm256_slli_epi32::<S>(a))
        }
        #[inline(always)]
        fn mask_i(self, m: __m256) -> __m256i {
            avx2!(_mm256_castps_si256(m))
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
