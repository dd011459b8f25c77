//! Alpha blending as Mesa llvmpipe does it: `src·α + dst·(1 − α)` in 8-bit fixed point,
//! `out = mul8(s, a) + mul8(d, 255 − a)` with `mul8(a, b) = round(a·b / 255)`, on the
//! quantised source colour (TransparencyAttributes BLENDED with the default factors). Blending
//! in float instead would be off by one on about 5 % of the pixels of the oracle's Blended
//! scene.

/// `round(a·b/255)` for bytes a, b (a·b/255 is never exactly halfway).
#[inline(always)]
pub fn mul8(a: u32, b: u32) -> u32 {
    div255(a * b + 127)
}

/// `⌊x/255⌋` for 0 ≤ x < 65535, without a division (the SIMD loop uses the same identity).
#[inline(always)]
pub fn div255(x: u32) -> u32 {
    (x + 1 + (x >> 8)) >> 8
}

/// Blends the packed RGBA8 source over the packed destination, every channel (alpha too)
/// weighted by the source alpha.
#[inline(always)]
pub fn blend(src: u32, dst: u32) -> u32 {
    let s = src.to_le_bytes();
    let d = dst.to_le_bytes();
    let a = s[3] as u32;
    let mut out = [0u8; 4];
    for k in 0..4 {
        out[k] = (mul8(s[k] as u32, a) + mul8(d[k] as u32, 255 - a)).min(255) as u8;
    }
    u32::from_le_bytes(out)
}

/// The blend factors of TransparencyAttributes (`src·Fs + dst·Fd`).
pub type BlendFactors = (i32, i32);

/// Java 3D's default blend factors (SRC_ALPHA, ONE_MINUS_SRC_ALPHA): what the scalar `blend` and the
/// SIMD span loop compute.
pub const DEFAULT_FACTORS: BlendFactors = (
    j3d_core::TransparencyAttributes::BLEND_SRC_ALPHA,
    j3d_core::TransparencyAttributes::BLEND_ONE_MINUS_SRC_ALPHA,
);

/// The factor bytes of one blend function for source `s` over destination `d`.
fn factor(f: i32, s: [u8; 4], d: [u8; 4]) -> [u32; 4] {
    use j3d_core::TransparencyAttributes as T;
    let a = s[3] as u32;
    let each = |g: &dyn Fn(usize) -> u32| [g(0), g(1), g(2), g(3)];
    match f {
        T::BLEND_ZERO => [0; 4],
        T::BLEND_ONE => [255; 4],
        T::BLEND_SRC_ALPHA => [a; 4],
        T::BLEND_ONE_MINUS_SRC_ALPHA => [255 - a; 4],
        T::BLEND_DST_COLOR => each(&|k| d[k] as u32),
        T::BLEND_ONE_MINUS_DST_COLOR => each(&|k| 255 - d[k] as u32),
        T::BLEND_SRC_COLOR => each(&|k| s[k] as u32),
        _ => each(&|k| 255 - s[k] as u32),
    }
}

/// Blends with any factors, in the same 8-bit fixed point as [`blend`].
pub fn blend_with(src: u32, dst: u32, (fs, fd): BlendFactors) -> u32 {
    let (s, d) = (src.to_le_bytes(), dst.to_le_bytes());
    let (a, b) = (factor(fs, s, d), factor(fd, s, d));
    let mut out = [0u8; 4];
    for k in 0..4 {
        out[k] = (mul8(s[k] as u32, a[k]) + mul8(d[k] as u32, b[k])).min(255) as u8;
    }
    u32::from_le_bytes(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn div255_is_exact() {
        for x in 0..65535u32 {
            assert_eq!(div255(x), x / 255, "x = {x}");
        }
    }

    #[test]
    fn mul8_rounds_to_nearest() {
        for a in 0..=255u32 {
            for b in 0..=255u32 {
                assert_eq!(mul8(a, b), ((a * b) as f64 / 255.0).round() as u32);
            }
        }
    }

    #[test]
    fn general_factors_agree_with_the_default_blend() {
        use j3d_core::TransparencyAttributes as T;
        let (src, dst) = (
            u32::from_le_bytes([200, 100, 0, 128]),
            u32::from_le_bytes([0, 50, 250, 255]),
        );
        assert_eq!(blend_with(src, dst, DEFAULT_FACTORS), blend(src, dst));
        // Additive: ONE, ONE saturates.
        assert_eq!(
            blend_with(src, dst, (T::BLEND_ONE, T::BLEND_ONE)).to_le_bytes(),
            [200, 150, 250, 255]
        );
        // Multiplicative: DST_COLOR, ZERO.
        assert_eq!(
            blend_with(src, dst, (T::BLEND_DST_COLOR, T::BLEND_ZERO)).to_le_bytes()[..3],
            [0, 20, 0]
        );
    }

    #[test]
    fn half_over_known_background() {
        // 50 % of (200, 100, 0) over (0, 50, 250): mul8(200,128)=100, mul8(0,127)=0 → 100;
        // 100·128/255 = 50.2 → 50, 50·127/255 = 24.9 → 25 → 75; 0 + 250·127/255 = 124.5… → 125.
        let src = u32::from_le_bytes([200, 100, 0, 128]);
        let dst = u32::from_le_bytes([0, 50, 250, 255]);
        assert_eq!(blend(src, dst).to_le_bytes()[..3], [100, 75, 125]);
    }
}
