//! `javax.media.j3d.Transform3D`: a 4×4 double-precision matrix with Java 3D's semantics.
//!
//! The two pitfalls the lectures rely on are kept on purpose:
//! * [`Transform3D::rot_x`], `rot_y` and `rot_z` **overwrite the whole matrix** with a pure
//!   rotation: calling `rot_y(a)` and then `rot_x(b)` leaves only the X rotation, and any
//!   translation is lost.
//! * [`Transform3D::set_translation`] changes only the translation column.
//!
//! `a.mul(&b)` sets `a = a·b`, so `b` acts first on the points of the child nodes.

use crate::error::{J3dError, Result};
use crate::vecmath::AxisAngle4f;
use glam::{DMat3, DMat4, DVec3, DVec4, Vec3};

/// A 4×4 transform, double precision, points as column vectors: `p' = M·p`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform3D {
    m: DMat4,
}

impl Default for Transform3D {
    fn default() -> Self {
        Self::new()
    }
}

impl Transform3D {
    /// `new Transform3D()`: the identity.
    pub fn new() -> Self {
        Self { m: DMat4::IDENTITY }
    }

    /// `new Transform3D(double[16])`: from 16 values in Java's **row-major** order.
    pub fn from_row_major(v: [f64; 16]) -> Self {
        Self {
            m: DMat4::from_cols_array(&v).transpose(),
        }
    }

    /// The matrix as glam stores it (column-major).
    pub fn from_matrix(m: DMat4) -> Self {
        Self { m }
    }

    /// A pure translation (the same as `new Transform3D()` followed by `set(Vector3d)`).
    pub fn translation(v: impl Into<DVec3>) -> Self {
        Self {
            m: DMat4::from_translation(v.into()),
        }
    }

    /// The matrix (column-major, glam).
    pub fn matrix(&self) -> DMat4 {
        self.m
    }

    /// The 16 values in Java's row-major order (`get(double[])`).
    pub fn to_row_major(&self) -> [f64; 16] {
        self.m.transpose().to_cols_array()
    }

    /// `setIdentity()`.
    pub fn set_identity(&mut self) {
        self.m = DMat4::IDENTITY;
    }

    /// `rotX(angle)`: the **whole** matrix becomes a rotation about X (translation is lost).
    pub fn rot_x(&mut self, angle: f64) {
        self.m = DMat4::from_rotation_x(angle);
    }

    /// `rotY(angle)`: the **whole** matrix becomes a rotation about Y (translation is lost).
    pub fn rot_y(&mut self, angle: f64) {
        self.m = DMat4::from_rotation_y(angle);
    }

    /// `rotZ(angle)`: the **whole** matrix becomes a rotation about Z (translation is lost).
    pub fn rot_z(&mut self, angle: f64) {
        self.m = DMat4::from_rotation_z(angle);
    }

    /// `set(AxisAngle4f)`: the whole matrix becomes the rotation; a zero axis gives the identity.
    pub fn set_axis_angle(&mut self, a: AxisAngle4f) {
        let axis = DVec3::new(a.x as f64, a.y as f64, a.z as f64);
        let len = axis.length();
        self.m = if len > 0.0 && len.is_finite() {
            DMat4::from_axis_angle(axis / len, a.angle as f64)
        } else {
            DMat4::IDENTITY
        };
    }

    /// `set(Vector3d)`: the whole matrix becomes a pure translation.
    pub fn set_translation_only(&mut self, v: impl Into<DVec3>) {
        self.m = DMat4::from_translation(v.into());
    }

    /// `setTranslation(Vector3d)`: changes only the translation column, keeps rotation and scale.
    pub fn set_translation(&mut self, v: impl Into<DVec3>) {
        let v = v.into();
        self.m.w_axis = DVec4::new(v.x, v.y, v.z, self.m.w_axis.w);
    }

    /// `get(Vector3d)`: the translation column.
    pub fn get_translation(&self) -> DVec3 {
        self.m.w_axis.truncate()
    }

    /// `set(double scale)`: the whole matrix becomes a uniform scale.
    pub fn set_uniform_scale_only(&mut self, s: f64) {
        self.m = DMat4::from_scale(DVec3::splat(s));
    }

    /// `setScale(double)`: replaces the scale, keeps rotation and translation.
    pub fn set_scale(&mut self, s: f64) {
        self.set_scale_xyz(DVec3::splat(s));
    }

    /// `setScale(Vector3d)`: replaces the scale per axis, keeps rotation and translation.
    pub fn set_scale_xyz(&mut self, s: DVec3) {
        let r = self.rotation_part();
        let t = self.get_translation();
        let m3 = r * DMat3::from_diagonal(s);
        self.m = DMat4::from_mat3(m3);
        self.m.w_axis = DVec4::new(t.x, t.y, t.z, 1.0);
    }

    /// `getScale()`: the largest scale factor of the upper 3×3, i.e. its largest singular
    /// value (Java 3D takes it from an SVD). For a rotation with uniform scale s it is s;
    /// under shear it exceeds every column length.
    pub fn get_scale(&self) -> f64 {
        let m3 = DMat3::from_mat4(self.m);
        largest_eigenvalue_symmetric(m3.transpose() * m3)
            .max(0.0)
            .sqrt()
    }

    /// The length of each column of the upper 3×3: the scale along each local axis.
    pub fn scale_xyz(&self) -> DVec3 {
        DVec3::new(
            self.m.x_axis.truncate().length(),
            self.m.y_axis.truncate().length(),
            self.m.z_axis.truncate().length(),
        )
    }

    /// True when the upper 3×3 scales all axes alike (up to rounding).
    pub fn is_uniform_scale(&self) -> bool {
        let m3 = DMat3::from_mat4(self.m);
        let mtm = m3.transpose() * m3;
        let s2 = mtm.x_axis.x;
        let tol = 1e-6 * s2.abs().max(1e-300);
        (mtm.y_axis.y - s2).abs() <= tol
            && (mtm.z_axis.z - s2).abs() <= tol
            && mtm.x_axis.y.abs() <= tol
            && mtm.x_axis.z.abs() <= tol
            && mtm.y_axis.z.abs() <= tol
    }

    fn rotation_part(&self) -> DMat3 {
        let m3 = DMat3::from_mat4(self.m);
        let s = self.scale_xyz();
        let inv = |v: f64| if v > 0.0 { 1.0 / v } else { 0.0 };
        DMat3::from_cols(
            m3.x_axis * inv(s.x),
            m3.y_axis * inv(s.y),
            m3.z_axis * inv(s.z),
        )
    }

    /// `setEuler(Vector3d)`: the whole matrix becomes `Rz(z)·Ry(y)·Rx(x)`.
    pub fn set_euler(&mut self, e: DVec3) {
        self.m =
            DMat4::from_rotation_z(e.z) * DMat4::from_rotation_y(e.y) * DMat4::from_rotation_x(e.x);
    }

    /// `mul(t1)`: `this = this · t1` (t1 acts on points first).
    pub fn mul(&mut self, t1: &Transform3D) {
        self.m *= t1.m;
    }

    /// `mul(t1, t2)`: `this = t1 · t2`.
    pub fn mul_of(&mut self, t1: &Transform3D, t2: &Transform3D) {
        self.m = t1.m * t2.m;
    }

    /// `mulInverse(t1)`: `this = this · t1⁻¹`.
    pub fn mul_inverse(&mut self, t1: &Transform3D) -> Result<()> {
        let inv = t1.inverse()?;
        self.m *= inv.m;
        Ok(())
    }

    /// `invert()`: replaces the matrix by its inverse; a singular matrix is an error and
    /// leaves the matrix as it was.
    pub fn invert(&mut self) -> Result<()> {
        *self = self.inverse()?;
        Ok(())
    }

    /// The inverse, or `SingularMatrix` when there is none.
    pub fn inverse(&self) -> Result<Transform3D> {
        let det = self.m.determinant();
        if !det.is_finite() || det.abs() < 1e-300 {
            return Err(J3dError::SingularMatrix(format!(
                "Transform3D has determinant {det} and cannot be inverted"
            )));
        }
        Ok(Self {
            m: self.m.inverse(),
        })
    }

    /// `lookAt(eye, center, up)`: a **view** matrix (world to eye). Invert it before putting
    /// it into a view platform's TransformGroup, as in Java 3D.
    ///
    /// Java 3D fills the matrix with NaN when the three points give no frame (its javadoc
    /// defines nothing), and the scene vanishes; here that is an IllegalArgument and the
    /// matrix stays as it was: `eye` and `center` must differ, `up` must not be zero nor
    /// parallel to the direction of view, and all must be finite.
    pub fn look_at(&mut self, eye: DVec3, center: DVec3, up: DVec3) -> Result<()> {
        let refuse = |why: &str| {
            Err(J3dError::IllegalArgument(format!(
                "Transform3D.lookAt(eye {eye}, center {center}, up {up}): {why}"
            )))
        };
        if !(eye.is_finite() && center.is_finite() && up.is_finite()) {
            return refuse("every coordinate must be finite");
        }
        let view = eye - center;
        if !view.is_finite() {
            return refuse("eye and center are too far apart for a finite direction");
        }
        let Some(f) = view.try_normalize() else {
            return refuse(
                "eye and center are the same point, so there is no direction to look in",
            );
        };
        if up == DVec3::ZERO {
            return refuse("the up vector is zero");
        }
        // Less than a millionth of a radian off the direction of view, the side vector would
        // be rounding noise (`up` is scaled to a largest coordinate of 1 first, so that no
        // length overflows).
        let up_1 = up / up.abs().max_element();
        let across = up_1.cross(f);
        if across.length() <= 1e-6 * up_1.length() {
            return refuse(
                "the up vector is parallel to the direction of view, so it does not say which way is up",
            );
        }
        let side = across.normalize();
        let u = f.cross(side);
        let r = DMat3::from_cols(side, u, f).transpose();
        let t = -(r * eye);
        if !t.is_finite() {
            return refuse("the eye is too far from the origin for a finite matrix");
        }
        self.m = DMat4::from_mat3(r);
        self.m.w_axis = DVec4::new(t.x, t.y, t.z, 1.0);
        Ok(())
    }

    /// `transform(Point3d)`: `p' = M·(p, 1)`.
    pub fn transform_point(&self, p: impl Into<DVec3>) -> DVec3 {
        self.m.transform_point3(p.into())
    }

    /// `transform(Point3f)` in single precision.
    pub fn transform_point_f(&self, p: Vec3) -> Vec3 {
        self.transform_point(p).as_vec3()
    }

    /// `transform(Vector3d)`: the upper 3×3 only (w = 0). Not the inverse transpose.
    pub fn transform_vector(&self, v: impl Into<DVec3>) -> DVec3 {
        self.m.transform_vector3(v.into())
    }

    /// `transform(Vector3f)` in single precision.
    pub fn transform_vector_f(&self, v: Vec3) -> Vec3 {
        self.transform_vector(v).as_vec3()
    }

    /// A normal moved by the inverse transpose of the upper 3×3 (what a renderer needs,
    /// and what `transform(Vector3d)` does not do).
    pub fn transform_normal(&self, n: impl Into<DVec3>) -> DVec3 {
        self.normal_matrix() * n.into()
    }

    /// The inverse transpose of the upper 3×3 (the identity when it is singular).
    pub fn normal_matrix(&self) -> DMat3 {
        let m3 = DMat3::from_mat4(self.m);
        let det = m3.determinant();
        if det.abs() < 1e-300 || !det.is_finite() {
            DMat3::IDENTITY
        } else {
            m3.inverse().transpose()
        }
    }

    /// True when the bottom row is (0, 0, 0, 1), Java 3D's test for an affine transform.
    pub fn is_affine(&self) -> bool {
        let r = self.m.row(3);
        r == DVec4::new(0.0, 0.0, 0.0, 1.0)
    }

    /// True when every element is finite.
    pub fn is_finite(&self) -> bool {
        self.m.is_finite()
    }

    /// Err(BadTransform) unless the matrix is affine and finite: the check that
    /// `TransformGroup.setTransform` makes.
    pub fn validate_for_transform_group(&self) -> Result<()> {
        if !self.is_finite() {
            return Err(J3dError::BadTransform(format!(
                "Transform3D contains NaN or infinite values: {:?}",
                self.to_row_major()
            )));
        }
        if !self.is_affine() {
            return Err(J3dError::BadTransform(
                "non-affine transform: the bottom row must be (0, 0, 0, 1)".into(),
            ));
        }
        Ok(())
    }
}

/// The largest eigenvalue of a symmetric 3×3 matrix, in closed form (the trigonometric
/// solution of the characteristic cubic).
fn largest_eigenvalue_symmetric(a: DMat3) -> f64 {
    let (a00, a11, a22) = (a.x_axis.x, a.y_axis.y, a.z_axis.z);
    let (a01, a02, a12) = (a.y_axis.x, a.z_axis.x, a.z_axis.y);
    let off = a01 * a01 + a02 * a02 + a12 * a12;
    if off == 0.0 {
        return a00.max(a11).max(a22);
    }
    let q = (a00 + a11 + a22) / 3.0;
    let p = (((a00 - q).powi(2) + (a11 - q).powi(2) + (a22 - q).powi(2) + 2.0 * off) / 6.0).sqrt();
    if p == 0.0 || !p.is_finite() {
        return q;
    }
    let b = (a - DMat3::from_diagonal(DVec3::splat(q))) * (1.0 / p);
    let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
    q + 2.0 * p * (r.acos() / 3.0).cos()
}

impl std::ops::Mul for Transform3D {
    type Output = Transform3D;
    fn mul(self, rhs: Transform3D) -> Transform3D {
        Transform3D { m: self.m * rhs.m }
    }
}
