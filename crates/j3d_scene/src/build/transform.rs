//! Transform3D steps and bounds.

use super::{Built, invalid};
use crate::format::{BoundsDesc, Step};
use glam::{DMat4, DVec3};
use j3d_core::{BoundingBox, BoundingSphere, Bounds, Transform3D};

fn d3(t: (f64, f64, f64)) -> DVec3 {
    DVec3::new(t.0, t.1, t.2)
}

/// The Transform3D of a list of steps, `S₁·S₂·…·Sₙ`.
pub(super) fn transform(steps: &[Step]) -> Built<Transform3D> {
    let mut m = DMat4::IDENTITY;
    for s in steps {
        let step = match s {
            Step::RotX(a) => DMat4::from_rotation_x(*a),
            Step::RotY(a) => DMat4::from_rotation_y(*a),
            Step::RotZ(a) => DMat4::from_rotation_z(*a),
            Step::Translation(x, y, z) => DMat4::from_translation(DVec3::new(*x, *y, *z)),
            Step::Scale(s) => DMat4::from_scale(DVec3::splat(*s)),
            Step::ScaleXYZ(x, y, z) => DMat4::from_scale(DVec3::new(*x, *y, *z)),
            Step::AxisAngle(x, y, z, a) => {
                let axis = DVec3::new(*x, *y, *z);
                if axis.length_squared() == 0.0 || !axis.is_finite() {
                    return Err(invalid(
                        "AxisAngle",
                        format!("the axis {axis} has no direction"),
                    ));
                }
                DMat4::from_axis_angle(axis.normalize(), *a)
            }
            Step::LookAt { eye, center, up } => {
                let mut t = Transform3D::new();
                t.look_at(d3(*eye), d3(*center), d3(*up))?;
                t.matrix()
            }
            Step::Matrix(v) => {
                let v: [f64; 16] = v
                    .as_slice()
                    .try_into()
                    .map_err(|_| invalid("Matrix", format!("needs 16 numbers, got {}", v.len())))?;
                Transform3D::from_row_major(v).matrix()
            }
            Step::Invert => {
                let det = m.determinant();
                if det == 0.0 || !det.is_finite() {
                    return Err(invalid(
                        "Invert",
                        "the steps before it have no inverse (a zero scale?)",
                    ));
                }
                m = m.inverse();
                continue;
            }
        };
        m *= step;
    }
    let t = Transform3D::from_matrix(m);
    t.validate_for_transform_group()?;
    Ok(t)
}

/// The Bounds of a description.
pub(super) fn bounds(b: &BoundsDesc) -> Built<Bounds> {
    match b {
        BoundsDesc::BoundingSphere { center, radius } => {
            if !(radius.is_finite() || *radius == f64::INFINITY) || !d3(*center).is_finite() {
                return Err(invalid(
                    "BoundingSphere",
                    format!("at {center:?} with radius {radius} is not finite"),
                ));
            }
            Ok(BoundingSphere::new(d3(*center), *radius).into())
        }
        BoundsDesc::BoundingBox { lower, upper } => {
            if !d3(*lower).is_finite() || !d3(*upper).is_finite() {
                return Err(invalid("BoundingBox", "the corners must be finite"));
            }
            Ok(BoundingBox::new(d3(*lower), d3(*upper)).into())
        }
        BoundsDesc::Everywhere => Ok(BoundingSphere::new(DVec3::ZERO, f64::MAX).into()),
    }
}
