//! Float colour to 8 bits, the way Java 3D on Mesa does it.
//!
//! OpenGL stores a colour channel c ∈ [0, 1] as `round(c · 255)` with ties to **even**, computed
//! in single precision: 0.5 → 127.5 → 128, 0.1 → 25.5 → 26, 0.3 → 76.5 → 76. Plain
//! round-half-up would be off by one on such values.

/// Adding and subtracting 1.5·2²³ rounds an f32 in [0, 2²²) to an integer with ties to even
/// (the default IEEE rounding), without a call to a rounding function.
const ROUND_MAGIC: f32 = 12_582_912.0;

/// One channel: clamp to [0, 1], scale by 255 in f32, round half to even.
#[inline(always)]
pub fn unorm8(c: f32) -> u8 {
    byte_of_scaled(c * 255.0)
}

/// One channel already scaled to 0..255: clamp, round half to even.
#[inline(always)]
pub fn byte_of_scaled(v: f32) -> u8 {
    // max/min (not clamp) so that NaN becomes 0 instead of staying NaN.
    #[allow(clippy::manual_clamp)]
    let v = v.max(0.0).min(255.0);
    // After the addition the integer sits in the low mantissa bits.
    ((v + ROUND_MAGIC).to_bits() & 0xFF) as u8
}

/// An RGBA colour whose channels are already scaled to 0..255, packed as bytes R, G, B, A.
#[inline(always)]
pub fn pack_scaled(c: glam::Vec4) -> u32 {
    u32::from_le_bytes([
        byte_of_scaled(c.x),
        byte_of_scaled(c.y),
        byte_of_scaled(c.z),
        byte_of_scaled(c.w),
    ])
}

/// An RGBA colour packed as little-endian bytes R, G, B, A.
#[inline(always)]
pub fn pack_rgba(r: f32, g: f32, b: f32, a: f32) -> u32 {
    u32::from_le_bytes([unorm8(r), unorm8(g), unorm8(b), unorm8(a)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ties_go_to_even() {
        assert_eq!(unorm8(0.5), 128);
        assert_eq!(unorm8(0.1), 26);
        assert_eq!(unorm8(0.3), 76);
        assert_eq!(unorm8(0.2), 51);
        assert_eq!(unorm8(1.0), 255);
        assert_eq!(unorm8(0.0), 0);
        assert_eq!(unorm8(-3.0), 0);
        assert_eq!(unorm8(7.0), 255);
        assert_eq!(unorm8(f32::NAN), 0);
    }

    #[test]
    fn matches_round_ties_even_everywhere() {
        for i in 0..=100_000 {
            let c = i as f32 / 100_000.0;
            assert_eq!(unorm8(c), (c * 255.0).round_ties_even() as u8, "c = {c}");
        }
    }
}
