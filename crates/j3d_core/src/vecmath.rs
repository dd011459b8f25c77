//! `javax.vecmath`: the small vector types of Java 3D, as glam types.
//!
//! Java writes `new Color3f(1.0f, 0.5f, 0.0f)`; Rust writes `Color3f::new(1.0, 0.5, 0.0)`.
//! The types are plain aliases of glam's, so all of glam's arithmetic is available.
//! Single precision (`…3f`) maps to `Vec3`, double precision (`…3d`) to `DVec3`.

/// An RGB colour with float components, nominally in [0, 1] (`javax.vecmath.Color3f`).
pub type Color3f = glam::Vec3;
/// An RGBA colour with float components (`javax.vecmath.Color4f`).
pub type Color4f = glam::Vec4;
/// A point in single precision (`javax.vecmath.Point3f`).
pub type Point3f = glam::Vec3;
/// A point in double precision (`javax.vecmath.Point3d`).
pub type Point3d = glam::DVec3;
/// A direction in single precision (`javax.vecmath.Vector3f`).
pub type Vector3f = glam::Vec3;
/// A direction in double precision (`javax.vecmath.Vector3d`).
pub type Vector3d = glam::DVec3;
/// A 4-vector in single precision, used for planes (`javax.vecmath.Vector4f`).
pub type Vector4f = glam::Vec4;
/// A 4-vector in double precision, used for bounding-polytope planes (`javax.vecmath.Vector4d`).
pub type Vector4d = glam::DVec4;
/// A 2D texture coordinate (`javax.vecmath.TexCoord2f`).
pub type TexCoord2f = glam::Vec2;

/// A rotation by `angle` radians about the axis `(x, y, z)` (`javax.vecmath.AxisAngle4f`).
///
/// The axis need not be unit length; [`crate::Transform3D::set_axis_angle`] normalises it, and a
/// zero axis gives the identity, as in Java 3D.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct AxisAngle4f {
    /// Axis x component.
    pub x: f32,
    /// Axis y component.
    pub y: f32,
    /// Axis z component.
    pub z: f32,
    /// Rotation angle in radians, counter-clockwise about the axis.
    pub angle: f32,
}

impl AxisAngle4f {
    /// `new AxisAngle4f(x, y, z, angle)`.
    pub const fn new(x: f32, y: f32, z: f32, angle: f32) -> Self {
        Self { x, y, z, angle }
    }

    /// `new AxisAngle4f(Vector3f axis, float angle)`.
    pub fn from_axis(axis: Vector3f, angle: f32) -> Self {
        Self::new(axis.x, axis.y, axis.z, angle)
    }
}

/// True when every component of the colour or vector is finite (neither NaN nor infinite).
pub fn all_finite3(v: glam::Vec3) -> bool {
    v.is_finite()
}
