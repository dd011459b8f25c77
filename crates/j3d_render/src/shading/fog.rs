//! Fog: the Fog node's law gives a factor f at the fragment's fog depth (linear
//! `f = (back − z)/(back − front)`, exponential `f = e^(−density·z)`, both clamped to [0, 1]:
//! `j3d_core::FogKind::factor`), and the fragment is mixed towards the fog colour,
//! `C' = f·C + (1 − f)·C_fog`, as OpenGL's fixed-function fog does after texturing.

use glam::{Vec3, Vec4};
use j3d_core::FogKind;

/// A fog as the pipeline applies it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EyeFog {
    /// Fog colour.
    pub color: Vec3,
    /// The law and its parameters, in the fog node's units.
    pub kind: FogKind,
    /// Fog units per eye-space unit (the inverse of the fog node's scale to the eye).
    pub per_eye_unit: f32,
}

impl EyeFog {
    /// The fogged colour `f·C + (1 − f)·C_fog` of a fragment whose colour `c` is scaled to
    /// 0..255, at fog depth `depth` (the alpha is kept).
    #[inline]
    pub fn apply(&self, c: Vec4, depth: f32) -> Vec4 {
        let f = self.kind.factor(depth);
        (c.truncate() * f + self.color * (255.0 * (1.0 - f))).extend(c.w)
    }
}
