//! Transform3D steps.

use serde::Deserialize;

/// One step of a Transform3D. A list of steps is multiplied in order, `T = S₁·S₂·…·Sₙ`, as
/// Java's `t1.mul(t2)` does: the **last** step acts first on the children's vertices.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename = "Transform3D step")]
pub enum Step {
    /// `rotX(angle)` (radians).
    RotX(f64),
    /// `rotY(angle)`.
    RotY(f64),
    /// `rotZ(angle)`.
    RotZ(f64),
    /// `set(new Vector3d(x, y, z))`: a translation.
    Translation(f64, f64, f64),
    /// `setScale(s)`: a uniform scale.
    Scale(f64),
    /// `setScale(new Vector3d(x, y, z))`.
    ScaleXYZ(f64, f64, f64),
    /// `set(new AxisAngle4d(x, y, z, angle))`.
    AxisAngle(f64, f64, f64, f64),
    /// `lookAt(eye, center, up)` (a view matrix: its inverse places a view platform).
    LookAt {
        /// Where the eye is.
        eye: (f64, f64, f64),
        /// What it looks at.
        center: (f64, f64, f64),
        /// Up.
        up: (f64, f64, f64),
    },
    /// A whole matrix, 16 numbers row by row.
    Matrix(Vec<f64>),
    /// `invert()`: the inverse of the steps before it. `[LookAt(…), Invert]` is Java's idiom
    /// for placing a view platform: lookAt gives the view matrix, its inverse the platform.
    Invert,
}
