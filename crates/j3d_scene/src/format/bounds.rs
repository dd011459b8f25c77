//! Bounds: spheres, boxes, everywhere.

use serde::Deserialize;

/// `BoundingSphere`, `BoundingBox`, or a sphere reaching everywhere.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename = "bounds")]
pub enum BoundsDesc {
    /// `new BoundingSphere(center, radius)`.
    BoundingSphere {
        /// Centre.
        center: (f64, f64, f64),
        /// Radius.
        radius: f64,
    },
    /// `new BoundingBox(lower, upper)`.
    BoundingBox {
        /// Lower corner.
        lower: (f64, f64, f64),
        /// Upper corner.
        upper: (f64, f64, f64),
    },
    /// A BoundingSphere of radius Double.MAX_VALUE (the lectures' "bounds everywhere").
    Everywhere,
}
