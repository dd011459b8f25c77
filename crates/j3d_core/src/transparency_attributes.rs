//! `javax.media.j3d.TransparencyAttributes`: the transparency mode (blended or screen
//! door), the transparency value and the blend functions.

use crate::component::{Component, bits, component_capabilities};
use crate::error::{J3dError, Result};

/// The fields of a [`TransparencyAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransparencyValues {
    /// FASTEST, NICEST, BLENDED, SCREEN_DOOR or NONE (default).
    pub mode: i32,
    /// 0 = opaque, 1 = fully transparent; alpha = 1 − transparency.
    pub transparency: f32,
    /// Source blend factor (default BLEND_SRC_ALPHA).
    pub src_blend: i32,
    /// Destination blend factor (default BLEND_ONE_MINUS_SRC_ALPHA).
    pub dst_blend: i32,
}

impl TransparencyValues {
    /// True for FASTEST, NICEST and BLENDED: alpha blending in the transparent pass,
    /// whatever the transparency value (Java 3D's `useAlpha`).
    pub fn is_blended(&self) -> bool {
        self.mode < TransparencyAttributes::SCREEN_DOOR
    }
}

/// `javax.media.j3d.TransparencyAttributes`.
#[derive(Clone)]
pub struct TransparencyAttributes(pub(crate) Component<TransparencyValues>);
component_capabilities!(TransparencyAttributes);

impl Default for TransparencyAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl TransparencyAttributes {
    /// `FASTEST` (blended).
    pub const FASTEST: i32 = 0;
    /// `NICEST` (blended).
    pub const NICEST: i32 = 1;
    /// `BLENDED`.
    pub const BLENDED: i32 = 2;
    /// `SCREEN_DOOR`: a stipple pattern, drawn as opaque.
    pub const SCREEN_DOOR: i32 = 3;
    /// `NONE` (the default).
    pub const NONE: i32 = 4;
    /// `BLEND_ZERO`.
    pub const BLEND_ZERO: i32 = 0;
    /// `BLEND_ONE`.
    pub const BLEND_ONE: i32 = 1;
    /// `BLEND_SRC_ALPHA`.
    pub const BLEND_SRC_ALPHA: i32 = 2;
    /// `BLEND_ONE_MINUS_SRC_ALPHA`.
    pub const BLEND_ONE_MINUS_SRC_ALPHA: i32 = 3;
    /// `BLEND_DST_COLOR` (source factor only).
    pub const BLEND_DST_COLOR: i32 = 4;
    /// `BLEND_ONE_MINUS_DST_COLOR` (source factor only).
    pub const BLEND_ONE_MINUS_DST_COLOR: i32 = 5;
    /// `BLEND_SRC_COLOR` (destination factor only).
    pub const BLEND_SRC_COLOR: i32 = 6;
    /// `BLEND_ONE_MINUS_SRC_COLOR` (destination factor only).
    pub const BLEND_ONE_MINUS_SRC_COLOR: i32 = 7;
    /// `ALLOW_MODE_WRITE`.
    pub const ALLOW_MODE_WRITE: u32 = 1;
    /// `ALLOW_VALUE_WRITE`.
    pub const ALLOW_VALUE_WRITE: u32 = 3;
    /// `ALLOW_BLEND_FUNCTION_WRITE`.
    pub const ALLOW_BLEND_FUNCTION_WRITE: u32 = 5;

    /// `new TransparencyAttributes(int tMode, float tVal, int srcBlendFunction, int dstBlendFunction)`.
    pub fn with_blend_functions(mode: i32, transparency: f32, src: i32, dst: i32) -> Result<Self> {
        let t = Self::with_mode(mode, transparency)?;
        t.set_src_blend_function(src)?;
        t.set_dst_blend_function(dst)?;
        Ok(t)
    }

    /// `setSrcBlendFunction(int)`: ZERO, ONE, SRC_ALPHA, ONE_MINUS_SRC_ALPHA, DST_COLOR or
    /// ONE_MINUS_DST_COLOR.
    pub fn set_src_blend_function(&self, f: i32) -> Result<()> {
        if !(0..=5).contains(&f) {
            return Err(J3dError::IllegalArgument(format!(
                "source blend function {f} is not allowed"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_BLEND_FUNCTION_WRITE, "setSrcBlendFunction")?
            .src_blend = f;
        Ok(())
    }

    /// `setDstBlendFunction(int)`: ZERO, ONE, SRC_ALPHA, ONE_MINUS_SRC_ALPHA, SRC_COLOR or
    /// ONE_MINUS_SRC_COLOR.
    pub fn set_dst_blend_function(&self, f: i32) -> Result<()> {
        if !matches!(f, 0..=3 | 6 | 7) {
            return Err(J3dError::IllegalArgument(format!(
                "destination blend function {f} is not allowed"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_BLEND_FUNCTION_WRITE, "setDstBlendFunction")?
            .dst_blend = f;
        Ok(())
    }

    /// `new TransparencyAttributes()`: NONE, 0.0.
    pub fn new() -> Self {
        Self::wrap(TransparencyValues {
            mode: Self::NONE,
            transparency: 0.0,
            src_blend: Self::BLEND_SRC_ALPHA,
            dst_blend: Self::BLEND_ONE_MINUS_SRC_ALPHA,
        })
    }

    fn wrap(v: TransparencyValues) -> Self {
        Self(Component::new(
            "TransparencyAttributes",
            v,
            bits(&[0, 2, 4]),
        ))
    }

    /// `new TransparencyAttributes(int tMode, float tVal)`.
    pub fn with_mode(mode: i32, transparency: f32) -> Result<Self> {
        if !(0..=4).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "transparency mode {mode} is not in 0..4"
            )));
        }
        if !transparency.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "transparency must be finite, got {transparency}"
            )));
        }
        let t = Self::new();
        {
            let mut v = t.0.write_unchecked();
            v.mode = mode;
            v.transparency = transparency;
        }
        Ok(t)
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> TransparencyValues {
        *self.0.read()
    }

    /// `setTransparency(float)` (not clamped, as in Java 3D; NaN is rejected).
    pub fn set_transparency(&self, t: f32) -> Result<()> {
        if !t.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "transparency must be finite, got {t}"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_VALUE_WRITE, "setTransparency")?
            .transparency = t;
        Ok(())
    }

    /// `setTransparencyMode(int)`.
    pub fn set_transparency_mode(&self, mode: i32) -> Result<()> {
        if !(0..=4).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "transparency mode {mode} is not in 0..4"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_MODE_WRITE, "setTransparencyMode")?
            .mode = mode;
        Ok(())
    }
}
