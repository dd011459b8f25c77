//! `javax.media.j3d.PointAttributes`: the size points are drawn with.

use crate::component::{Component, bits, check_pixels, component_capabilities};
use crate::error::Result;

/// What a PointAttributes holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointValues {
    /// The size in pixels (1).
    pub point_size: f32,
}

/// `javax.media.j3d.PointAttributes`: how big points are drawn (PointArrays, and the vertices
/// of POLYGON_POINT polygons): squares of the size rounded to whole pixels (at least 1),
/// centred on the vertex, as OpenGL draws points without antialiasing.
#[derive(Clone)]
pub struct PointAttributes(pub(crate) Component<PointValues>);
component_capabilities!(PointAttributes);

impl Default for PointAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl PointAttributes {
    /// `ALLOW_SIZE_READ`.
    pub const ALLOW_SIZE_READ: u32 = 0;
    /// `ALLOW_SIZE_WRITE`.
    pub const ALLOW_SIZE_WRITE: u32 = 1;

    /// `new PointAttributes()`: size 1.
    pub fn new() -> Self {
        Self(Component::new(
            "PointAttributes",
            PointValues { point_size: 1.0 },
            bits(&[Self::ALLOW_SIZE_READ, 2]),
        ))
    }

    /// `new PointAttributes(size, false)`.
    pub fn with_size(size: f32) -> Result<Self> {
        let p = Self::new();
        p.set_point_size(size)?;
        Ok(p)
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> PointValues {
        *self.0.read()
    }

    /// `setPointSize(float)`: a finite size > 0.
    pub fn set_point_size(&self, size: f32) -> Result<()> {
        let size = check_pixels(size, "PointAttributes.setPointSize")?;
        self.0
            .write_checked(Self::ALLOW_SIZE_WRITE, "setPointSize")?
            .point_size = size;
        Ok(())
    }
}
