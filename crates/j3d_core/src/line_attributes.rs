//! `javax.media.j3d.LineAttributes`: the width lines are drawn with.

use crate::component::{Component, bits, check_pixels, component_capabilities};
use crate::error::Result;

/// What a LineAttributes holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineValues {
    /// The width in pixels (1).
    pub line_width: f32,
}

/// `javax.media.j3d.LineAttributes`: how wide lines are drawn (LineArrays, and the edges of
/// POLYGON_LINE polygons). As in OpenGL without antialiasing, the width is rounded to whole
/// pixels (at least 1) and a line is widened across its minor axis.
#[derive(Clone)]
pub struct LineAttributes(pub(crate) Component<LineValues>);
component_capabilities!(LineAttributes);

impl Default for LineAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl LineAttributes {
    /// `ALLOW_WIDTH_READ`.
    pub const ALLOW_WIDTH_READ: u32 = 0;
    /// `ALLOW_WIDTH_WRITE`.
    pub const ALLOW_WIDTH_WRITE: u32 = 1;

    /// `new LineAttributes()`: width 1.
    pub fn new() -> Self {
        Self(Component::new(
            "LineAttributes",
            LineValues { line_width: 1.0 },
            bits(&[Self::ALLOW_WIDTH_READ, 2, 4]),
        ))
    }

    /// `new LineAttributes(width, PATTERN_SOLID, false)`.
    pub fn with_width(width: f32) -> Result<Self> {
        let l = Self::new();
        l.set_line_width(width)?;
        Ok(l)
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> LineValues {
        *self.0.read()
    }

    /// `setLineWidth(float)`: a finite width > 0 (OpenGL refuses others).
    pub fn set_line_width(&self, width: f32) -> Result<()> {
        let width = check_pixels(width, "LineAttributes.setLineWidth")?;
        self.0
            .write_checked(Self::ALLOW_WIDTH_WRITE, "setLineWidth")?
            .line_width = width;
        Ok(())
    }
}
