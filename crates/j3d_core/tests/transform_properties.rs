//! Properties of `Transform3D` and of bounds moved by transforms, checked on random inputs.
//!
//! Expected values are built here independently of the library: rotations from the row
//! formulas of JAVA3D-REFERENCE.md §1.5, products by hand where it matters.

use glam::{DMat3, DMat4, DVec3, DVec4};
use j3d_core::*;
use proptest::prelude::*;

/// `cases` random cases, and no regression files written next to the tests.
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------------------------------------
// Helpers

/// Largest absolute element difference of two matrices.
fn max_diff(a: DMat4, b: DMat4) -> f64 {
    a.to_cols_array()
        .iter()
        .zip(b.to_cols_array().iter())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn max_abs(m: DMat4) -> f64 {
    m.to_cols_array()
        .iter()
        .map(|x| x.abs())
        .fold(0.0, f64::max)
}

/// Java's rotX as rows `[1 0 0; 0 c −s; 0 s c]`, written row-major.
fn java_rot_x(a: f64) -> [f64; 16] {
    let (s, c) = a.sin_cos();
    [
        1.0, 0.0, 0.0, 0.0, //
        0.0, c, -s, 0.0, //
        0.0, s, c, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    ]
}

/// Java's rotY as rows `[c 0 s; 0 1 0; −s 0 c]`.
fn java_rot_y(a: f64) -> [f64; 16] {
    let (s, c) = a.sin_cos();
    [
        c, 0.0, s, 0.0, //
        0.0, 1.0, 0.0, 0.0, //
        -s, 0.0, c, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    ]
}

/// Java's rotZ as rows `[c −s 0; s c 0; 0 0 1]`.
fn java_rot_z(a: f64) -> [f64; 16] {
    let (s, c) = a.sin_cos();
    [
        c, -s, 0.0, 0.0, //
        s, c, 0.0, 0.0, //
        0.0, 0.0, 1.0, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    ]
}

fn rows_diff(a: [f64; 16], b: [f64; 16]) -> f64 {
    a.iter()
        .zip(b.iter())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// A rotation from Euler angles, as a plain 3×3 (independent of Transform3D).
fn rotation3(e: DVec3) -> DMat3 {
    DMat3::from_rotation_z(e.z) * DMat3::from_rotation_y(e.y) * DMat3::from_rotation_x(e.x)
}

/// `T · R · S` as a 4×4.
fn trs(t: DVec3, e: DVec3, s: DVec3) -> DMat4 {
    let m3 = rotation3(e) * DMat3::from_diagonal(s);
    let mut m = DMat4::from_mat3(m3);
    m.w_axis = DVec4::new(t.x, t.y, t.z, 1.0);
    m
}

fn angle() -> impl Strategy<Value = f64> {
    -std::f64::consts::PI..std::f64::consts::PI
}

fn euler() -> impl Strategy<Value = DVec3> {
    (angle(), angle(), angle()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn vec3(r: f64) -> impl Strategy<Value = DVec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn scale3() -> impl Strategy<Value = DVec3> {
    (0.5f64..2.0, 0.5f64..2.0, 0.5f64..2.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A well-conditioned affine transform `T·R·S` (scales in [0.5, 2]).
fn affine() -> impl Strategy<Value = Transform3D> {
    (vec3(10.0), euler(), scale3()).prop_map(|(t, e, s)| Transform3D::from_matrix(trs(t, e, s)))
}

/// A rigid transform `T·R`.
fn rigid() -> impl Strategy<Value = Transform3D> {
    (vec3(10.0), euler()).prop_map(|(t, e)| Transform3D::from_matrix(trs(t, e, DVec3::ONE)))
}

/// A general well-conditioned affine map with shear: the product of two `T·R·S`.
fn sheared() -> impl Strategy<Value = Transform3D> {
    (affine(), affine()).prop_map(|(a, b)| a * b)
}

/// A unit vector from two angles.
fn unit() -> impl Strategy<Value = DVec3> {
    (0.0f64..std::f64::consts::TAU, -1.0f64..1.0).prop_map(|(phi, z)| {
        let r = (1.0 - z * z).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

// ---------------------------------------------------------------------------------------------
// Transform3D algebra

proptest! {
    #![proptest_config(config(256))]

    /// inverse · t = identity and t · inverse = identity for well-conditioned affine t.
    #[test]
    fn inverse_times_t_is_identity(t in affine()) {
        let inv = t.inverse().expect("a well-conditioned transform has an inverse");
        let left = (inv * t).matrix();
        let right = (t * inv).matrix();
        prop_assert!(max_diff(left, DMat4::IDENTITY) < 1e-9, "inv·t = {left:?}");
        prop_assert!(max_diff(right, DMat4::IDENTITY) < 1e-9, "t·inv = {right:?}");
        // invert() in place gives the same matrix.
        let mut t2 = t;
        t2.invert().unwrap();
        prop_assert!(max_diff(t2.matrix(), inv.matrix()) < 1e-12);
        // The inverse of an affine transform is affine (up to rounding).
        let bottom = inv.matrix().row(3);
        prop_assert!((bottom - DVec4::new(0.0, 0.0, 0.0, 1.0)).abs().max_element() < 1e-12);
    }

    /// Matrix products associate: (a·b)·c = a·(b·c), both with `*` and with `mul`.
    #[test]
    fn product_is_associative(a in affine(), b in affine(), c in affine()) {
        let left = (a * b) * c;
        let right = a * (b * c);
        let scale = max_abs(left.matrix()).max(1.0);
        prop_assert!(max_diff(left.matrix(), right.matrix()) <= 1e-12 * scale);

        let mut m1 = a;
        m1.mul(&b);
        m1.mul(&c);
        let mut bc = b;
        bc.mul(&c);
        let mut m2 = a;
        m2.mul(&bc);
        prop_assert!(max_diff(m1.matrix(), m2.matrix()) <= 1e-12 * scale);
        prop_assert!(max_diff(m1.matrix(), left.matrix()) <= 1e-12 * scale);
    }

    /// `t.mul(b)` sets t = t·b: b acts on points first. `mul_of(x, y)` = x·y.
    #[test]
    fn mul_applies_the_argument_first(a in affine(), b in affine(), p in vec3(5.0)) {
        let mut t = a;
        t.mul(&b);
        let expect = a.transform_point(b.transform_point(p));
        let got = t.transform_point(p);
        prop_assert!((got - expect).length() <= 1e-9 * expect.length().max(1.0),
            "t.mul(b)·p = {got:?}, a·(b·p) = {expect:?}");
        // And it is not the other order (unless a and b happen to commute).
        let other = b.transform_point(a.transform_point(p));
        if (other - expect).length() > 1e-6 {
            prop_assert!((got - other).length() > 1e-7);
        }
        let mut u = Transform3D::new();
        u.mul_of(&a, &b);
        prop_assert!(max_diff(u.matrix(), t.matrix()) < 1e-12);
        // Compare with the hand-written product of the row-major arrays.
        let (ra, rb) = (a.to_row_major(), b.to_row_major());
        let mut rc = [0.0; 16];
        for i in 0..4 {
            for j in 0..4 {
                rc[4 * i + j] = (0..4).map(|k| ra[4 * i + k] * rb[4 * k + j]).sum();
            }
        }
        prop_assert!(rows_diff(rc, t.to_row_major()) < 1e-9);
    }

    /// `mul_inverse(b)` sets t = t·b⁻¹, so (t·b).mul_inverse(b) gives t back.
    #[test]
    fn mul_inverse_undoes_mul(a in affine(), b in affine()) {
        let mut t = a;
        t.mul(&b);
        t.mul_inverse(&b).unwrap();
        prop_assert!(max_diff(t.matrix(), a.matrix()) < 1e-9 * max_abs(a.matrix()).max(1.0));
    }

    /// rot_x / rot_y / rot_z replace the whole matrix with Java's rotation: translation and
    /// scale are lost.
    #[test]
    fn rotations_overwrite_the_whole_matrix(start in affine(), a in angle()) {
        prop_assume!(start.get_translation().length() > 0.1);
        let mut t = start;
        t.rot_x(a);
        prop_assert!(rows_diff(t.to_row_major(), java_rot_x(a)) < 1e-15);
        prop_assert_eq!(t.get_translation(), DVec3::ZERO);
        let mut t = start;
        t.rot_y(a);
        prop_assert!(rows_diff(t.to_row_major(), java_rot_y(a)) < 1e-15);
        prop_assert_eq!(t.get_translation(), DVec3::ZERO);
        let mut t = start;
        t.rot_z(a);
        prop_assert!(rows_diff(t.to_row_major(), java_rot_z(a)) < 1e-15);
        prop_assert_eq!(t.get_translation(), DVec3::ZERO);
        // The lecture's trap: rot_y then rot_x leaves only the X rotation.
        let mut t = start;
        t.rot_y(a);
        t.rot_x(0.3);
        prop_assert!(rows_diff(t.to_row_major(), java_rot_x(0.3)) < 1e-15);
        // Scale is gone too.
        prop_assert!((t.get_scale() - 1.0).abs() < 1e-12);
    }

    /// set_translation changes only the translation column.
    #[test]
    fn set_translation_keeps_rotation_and_scale(start in affine(), v in vec3(20.0)) {
        let mut t = start;
        t.set_translation(v);
        prop_assert_eq!(t.get_translation(), v);
        let (m0, m1) = (start.matrix(), t.matrix());
        prop_assert_eq!(m0.x_axis, m1.x_axis);
        prop_assert_eq!(m0.y_axis, m1.y_axis);
        prop_assert_eq!(m0.z_axis, m1.z_axis);
        prop_assert_eq!(m1.w_axis.w, 1.0);
        // set_translation_only is the whole-matrix version.
        let mut u = start;
        u.set_translation_only(v);
        prop_assert_eq!(u.matrix(), DMat4::from_translation(v));
    }

    /// set_scale replaces the scale and keeps rotation and translation.
    #[test]
    fn set_scale_keeps_rotation_and_translation(
        t in vec3(10.0), e in euler(), s in scale3(), new_s in 0.1f64..5.0,
    ) {
        let mut m = Transform3D::from_matrix(trs(t, e, s));
        m.set_scale(new_s);
        let expect = trs(t, e, DVec3::splat(new_s));
        prop_assert!(max_diff(m.matrix(), expect) < 1e-9, "{:?} vs {expect:?}", m.matrix());
        prop_assert!((m.get_scale() - new_s).abs() < 1e-9);
        prop_assert!((m.get_translation() - t).length() < 1e-12);
        // Per-axis version.
        let mut m = Transform3D::from_matrix(trs(t, e, s));
        let ns = DVec3::new(new_s, 1.0, 2.0);
        m.set_scale_xyz(ns);
        prop_assert!(max_diff(m.matrix(), trs(t, e, ns)) < 1e-9);
    }

    /// A singular matrix cannot be inverted: Err(SingularMatrix), and invert() leaves the
    /// matrix as it was.
    #[test]
    fn singular_invert_is_an_error_and_changes_nothing(
        t in vec3(10.0), e in euler(), s in scale3(), axis in 0usize..3, how in 0usize..3,
    ) {
        let mut m = trs(t, e, s);
        match how {
            // A zero column: a zero scale along one axis.
            0 => *m.col_mut(axis) = DVec4::ZERO,
            // A zero row of the upper 3×3 (everything flattened onto a plane).
            1 => {
                for c in 0..3 {
                    m.col_mut(c)[axis] = 0.0;
                }
            }
            // Two equal columns.
            _ => {
                let other = (axis + 1) % 3;
                let c = m.col(axis);
                *m.col_mut(other) = c;
            }
        }
        let before = Transform3D::from_matrix(m);
        prop_assume!(before.matrix().determinant() == 0.0);
        let mut x = before;
        let r = x.invert();
        prop_assert!(matches!(r, Err(J3dError::SingularMatrix(_))), "{r:?}");
        prop_assert_eq!(x, before);
        prop_assert!(matches!(before.inverse(), Err(J3dError::SingularMatrix(_))));
        let mut y = Transform3D::new();
        prop_assert!(matches!(y.mul_inverse(&before), Err(J3dError::SingularMatrix(_))));
        prop_assert_eq!(y, Transform3D::new());
    }

    /// transform_normal keeps normals perpendicular to the moved tangents, even under
    /// non-uniform scale (where transform_vector would not).
    #[test]
    fn normals_stay_perpendicular(t in sheared(), n in unit(), r in unit()) {
        let tangent = n.cross(r);
        prop_assume!(tangent.length() > 0.1);
        let n2 = t.transform_normal(n);
        let t2 = t.transform_vector(tangent);
        let cos = n2.dot(t2) / (n2.length() * t2.length());
        prop_assert!(cos.abs() < 1e-9, "cos(n', t') = {cos}");
    }

    /// transform_point is M·(p, 1) and transform_vector is the upper 3×3 only.
    #[test]
    fn point_and_vector_transforms(t in affine(), p in vec3(5.0)) {
        let m = t.to_row_major();
        let expect = DVec3::new(
            m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3],
            m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
            m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11],
        );
        prop_assert!((t.transform_point(p) - expect).length() < 1e-12 * expect.length().max(1.0));
        let ev = DVec3::new(
            m[0] * p.x + m[1] * p.y + m[2] * p.z,
            m[4] * p.x + m[5] * p.y + m[6] * p.z,
            m[8] * p.x + m[9] * p.y + m[10] * p.z,
        );
        prop_assert!((t.transform_vector(p) - ev).length() < 1e-12 * ev.length().max(1.0));
    }
}

// ---------------------------------------------------------------------------------------------
// Bounds under transforms

proptest! {
    #![proptest_config(config(256))]

    /// A sphere moved by a rigid transform contains the moved points it contained.
    #[test]
    fn sphere_moved_rigidly_contains_moved_points(
        t in rigid(), c in vec3(5.0), r in 0.1f64..5.0, u in unit(), k in 0.0f64..0.999,
    ) {
        let s = Bounds::from(BoundingSphere::new(c, r));
        let p = c + u * (r * k);
        prop_assert!(s.contains_point(p));
        let moved = s.transform(&t);
        prop_assert!(moved.contains_point(t.transform_point(p)), "{moved:?} misses {:?}", t.transform_point(p));
        // A rigid motion keeps the radius.
        match moved {
            Bounds::Sphere(m) => prop_assert!((m.radius - r).abs() < 1e-9),
            other => prop_assert!(false, "a sphere became {other:?}"),
        }
    }

    /// A box moved by a rigid transform contains the moved points it contained.
    #[test]
    fn box_moved_rigidly_contains_moved_points(
        t in rigid(), lo in vec3(5.0), ext in (0.1f64..4.0, 0.1f64..4.0, 0.1f64..4.0),
        f in (0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0),
    ) {
        let hi = lo + DVec3::new(ext.0, ext.1, ext.2);
        let b = Bounds::from(BoundingBox::new(lo, hi));
        let p = lo + (hi - lo) * DVec3::new(f.0, f.1, f.2);
        prop_assert!(b.contains_point(p));
        let moved = b.transform(&t);
        let q = t.transform_point(p);
        // The moved box is the axis-aligned box of the moved corners: it contains q, up to
        // rounding at its faces.
        let bb = moved.bounding_box();
        let eps = 1e-9;
        prop_assert!(q.cmpge(bb.lower - DVec3::splat(eps)).all() && q.cmple(bb.upper + DVec3::splat(eps)).all(),
            "{bb:?} misses {q:?}");
        // It also contains every moved corner, and the moved centre.
        prop_assert!(moved.contains_point(t.transform_point((lo + hi) * 0.5)));
    }

    /// A sphere moved by a similarity or an axis-aligned-then-rotated scale (T·R·S) still
    /// contains the moved points.
    #[test]
    fn sphere_moved_by_scaled_transform_contains_moved_points(
        t in affine(), c in vec3(5.0), r in 0.1f64..5.0, u in unit(), k in 0.0f64..0.999,
    ) {
        let s = Bounds::from(BoundingSphere::new(c, r));
        let p = c + u * (r * k);
        let moved = s.transform(&t);
        prop_assert!(moved.contains_point(t.transform_point(p)));
    }

    /// A box moved by any affine map contains the moved points.
    #[test]
    fn box_moved_by_affine_contains_moved_points(
        t in sheared(), lo in vec3(5.0), ext in (0.1f64..4.0, 0.1f64..4.0, 0.1f64..4.0),
        f in (0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0),
    ) {
        let hi = lo + DVec3::new(ext.0, ext.1, ext.2);
        let b = Bounds::from(BoundingBox::new(lo, hi));
        let p = lo + (hi - lo) * DVec3::new(f.0, f.1, f.2);
        let bb = b.transform(&t).bounding_box();
        let q = t.transform_point(p);
        let eps = 1e-9 * q.length().max(1.0);
        prop_assert!(q.cmpge(bb.lower - DVec3::splat(eps)).all() && q.cmple(bb.upper + DVec3::splat(eps)).all());
    }

    /// A polytope moved by a rigid transform contains the moved points it contained.
    #[test]
    fn polytope_moved_rigidly_contains_moved_points(
        t in rigid(), f in (-0.99f64..0.99, -0.99f64..0.99, -0.99f64..0.99),
    ) {
        let poly = Bounds::from(BoundingPolytope::default());
        let p = DVec3::new(f.0, f.1, f.2);
        prop_assert!(poly.contains_point(p));
        prop_assert!(poly.transform(&t).contains_point(t.transform_point(p)));
    }
}

proptest! {
    #![proptest_config(config(256))]

    /// A sphere moved by a general affine map (with shear) must still contain the moved
    /// points. Java 3D's `getScale()` is the largest singular value (an SVD), which bounds
    /// how far any point can move from the centre; the largest column length does not.
    #[test]
    fn sphere_moved_by_sheared_transform_contains_moved_points(
        t in sheared(), c in vec3(5.0), r in 0.1f64..5.0, u in unit(), k in 0.0f64..0.999,
    ) {
        let s = Bounds::from(BoundingSphere::new(c, r));
        let p = c + u * (r * k);
        let moved = s.transform(&t);
        prop_assert!(moved.contains_point(t.transform_point(p)),
            "{moved:?} misses {:?}", t.transform_point(p));
    }
}

/// The smallest example of the shear problem above, without randomness.
#[test]
fn get_scale_of_a_shear_is_its_largest_singular_value() {
    // Rows [1 1 0; 0 1 0; 0 0 1]: singular values (1+√5)/2, 1, (√5−1)/2.
    let t = Transform3D::from_row_major([
        1.0, 1.0, 0.0, 0.0, //
        0.0, 1.0, 0.0, 0.0, //
        0.0, 0.0, 1.0, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    ]);
    let golden = (1.0 + 5f64.sqrt()) / 2.0;
    assert!(
        (t.get_scale() - golden).abs() < 1e-9,
        "get_scale() = {}, largest singular value = {golden}",
        t.get_scale()
    );
    let s = Bounds::from(BoundingSphere::new(DVec3::ZERO, 1.0));
    let dir = {
        // Right singular vector of the largest singular value: eigenvector of MᵀM = [1 1; 1 2].
        let l = golden * golden;
        DVec3::new(1.0, l - 1.0, 0.0).normalize()
    };
    let p = dir * 0.999;
    assert!(
        s.transform(&t).contains_point(t.transform_point(p)),
        "the moved sphere {:?} misses {:?}",
        s.transform(&t),
        t.transform_point(p)
    );
}

// ---------------------------------------------------------------------------------------------
// Fixed cases

#[test]
fn identity_defaults_and_row_major_round_trip() {
    let t = Transform3D::new();
    assert_eq!(t.matrix(), DMat4::IDENTITY);
    assert!(t.is_affine());
    let rows: [f64; 16] = std::array::from_fn(|i| i as f64);
    let m = Transform3D::from_row_major(rows);
    assert_eq!(m.to_row_major(), rows);
    // Row-major: element [3] is the x translation.
    let tr = Transform3D::translation(DVec3::new(1.0, 2.0, 3.0));
    let r = tr.to_row_major();
    assert_eq!((r[3], r[7], r[11]), (1.0, 2.0, 3.0));
}

#[test]
fn non_finite_matrix_cannot_be_inverted() {
    let mut rows = java_rot_x(0.3);
    rows[5] = f64::NAN;
    let t = Transform3D::from_row_major(rows);
    let mut x = t;
    assert!(matches!(x.invert(), Err(J3dError::SingularMatrix(_))));
    // NaN != NaN, so compare the bits.
    assert_eq!(
        x.to_row_major().map(f64::to_bits),
        t.to_row_major().map(f64::to_bits)
    );
    rows[5] = f64::INFINITY;
    assert!(Transform3D::from_row_major(rows).inverse().is_err());
}

#[test]
fn set_scale_zero_makes_a_singular_matrix() {
    let mut t = Transform3D::new();
    t.rot_y(0.7);
    t.set_translation(DVec3::new(1.0, 2.0, 3.0));
    t.set_scale(0.0);
    assert!(matches!(t.inverse(), Err(J3dError::SingularMatrix(_))));
    assert_eq!(t.get_translation(), DVec3::new(1.0, 2.0, 3.0));
}

#[test]
fn euler_is_z_y_x_and_axis_angle_normalises() {
    let e = DVec3::new(0.3, -0.5, 1.1);
    let mut t = Transform3D::new();
    t.set_euler(e);
    let mut rz = Transform3D::new();
    rz.rot_z(e.z);
    let mut ry = Transform3D::new();
    ry.rot_y(e.y);
    let mut rx = Transform3D::new();
    rx.rot_x(e.x);
    assert!(max_diff(t.matrix(), (rz * ry * rx).matrix()) < 1e-15);

    let mut a = Transform3D::new();
    a.set_axis_angle(AxisAngle4f::new(0.0, 3.0, 0.0, 0.5));
    let mut b = Transform3D::new();
    b.rot_y(0.5f32 as f64);
    assert!(max_diff(a.matrix(), b.matrix()) < 1e-7);
    let mut z = Transform3D::translation(DVec3::ONE);
    z.set_axis_angle(AxisAngle4f::new(0.0, 0.0, 0.0, 1.0));
    assert_eq!(z, Transform3D::new());
}

#[test]
fn transform_normal_of_nonuniform_scale_differs_from_transform_vector() {
    let mut t = Transform3D::new();
    t.set_scale_xyz(DVec3::new(1.0, 4.0, 1.0));
    // A 45° normal in the XY plane: the inverse transpose flattens it toward X.
    let n = DVec3::new(1.0, 1.0, 0.0);
    let tn = t.transform_normal(n);
    assert!((tn - DVec3::new(1.0, 0.25, 0.0)).length() < 1e-12, "{tn:?}");
    assert!((t.transform_vector(n) - DVec3::new(1.0, 4.0, 0.0)).length() < 1e-12);
}
