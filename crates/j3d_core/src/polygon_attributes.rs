//! `javax.media.j3d.PolygonAttributes`: how polygons are drawn (points, lines or filled),
//! which faces are culled, and whether back faces are lit with a flipped normal.

use crate::component::{Component, bits, component_capabilities};
use crate::error::{J3dError, Result};

/// The fields of a [`PolygonAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonValues {
    /// POLYGON_POINT, POLYGON_LINE or POLYGON_FILL (default).
    pub polygon_mode: i32,
    /// CULL_NONE, CULL_BACK (default) or CULL_FRONT.
    pub cull_face: i32,
    /// Whether back faces are lit with a flipped normal (default false).
    pub back_face_normal_flip: bool,
    /// Polygon offset (bias), default 0.
    pub polygon_offset: f32,
    /// Polygon offset factor, default 0.
    pub polygon_offset_factor: f32,
}

impl Default for PolygonValues {
    fn default() -> Self {
        Self {
            polygon_mode: PolygonAttributes::POLYGON_FILL,
            cull_face: PolygonAttributes::CULL_BACK,
            back_face_normal_flip: false,
            polygon_offset: 0.0,
            polygon_offset_factor: 0.0,
        }
    }
}

/// `javax.media.j3d.PolygonAttributes`: culling and fill mode.
#[derive(Clone)]
pub struct PolygonAttributes(pub(crate) Component<PolygonValues>);
component_capabilities!(PolygonAttributes);

impl Default for PolygonAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl PolygonAttributes {
    /// `POLYGON_POINT`: vertices only.
    pub const POLYGON_POINT: i32 = 0;
    /// `POLYGON_LINE`: wire frame.
    pub const POLYGON_LINE: i32 = 1;
    /// `POLYGON_FILL` (the default).
    pub const POLYGON_FILL: i32 = 2;
    /// `CULL_NONE`.
    pub const CULL_NONE: i32 = 0;
    /// `CULL_BACK` (the default).
    pub const CULL_BACK: i32 = 1;
    /// `CULL_FRONT`.
    pub const CULL_FRONT: i32 = 2;
    /// `ALLOW_CULL_FACE_READ`.
    pub const ALLOW_CULL_FACE_READ: u32 = 0;
    /// `ALLOW_CULL_FACE_WRITE`.
    pub const ALLOW_CULL_FACE_WRITE: u32 = 1;
    /// `ALLOW_MODE_READ`.
    pub const ALLOW_MODE_READ: u32 = 2;
    /// `ALLOW_MODE_WRITE`.
    pub const ALLOW_MODE_WRITE: u32 = 3;

    /// `new PolygonAttributes()`: POLYGON_FILL, CULL_BACK.
    pub fn new() -> Self {
        Self::wrap(PolygonValues::default())
    }

    fn wrap(v: PolygonValues) -> Self {
        Self(Component::new("PolygonAttributes", v, bits(&[0, 2, 4, 6])))
    }

    fn check(mode: i32, cull: i32) -> Result<()> {
        if !(0..=2).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "polygon mode {mode} is not POINT, LINE or FILL"
            )));
        }
        if !(0..=2).contains(&cull) {
            return Err(J3dError::IllegalArgument(format!(
                "cull face {cull} is not CULL_NONE, CULL_BACK or CULL_FRONT"
            )));
        }
        Ok(())
    }

    /// `new PolygonAttributes(int polygonMode, int cullFace, float polygonOffset)`.
    pub fn with_modes(polygon_mode: i32, cull_face: i32, polygon_offset: f32) -> Result<Self> {
        Self::check(polygon_mode, cull_face)?;
        Ok(Self::wrap(PolygonValues {
            polygon_mode,
            cull_face,
            polygon_offset,
            ..Default::default()
        }))
    }

    /// `new PolygonAttributes(polygonMode, cullFace, polygonOffset, backFaceNormalFlip)`.
    pub fn with_normal_flip(
        polygon_mode: i32,
        cull_face: i32,
        polygon_offset: f32,
        flip: bool,
    ) -> Result<Self> {
        Self::check(polygon_mode, cull_face)?;
        Ok(Self::wrap(PolygonValues {
            polygon_mode,
            cull_face,
            polygon_offset,
            back_face_normal_flip: flip,
            ..Default::default()
        }))
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> PolygonValues {
        *self.0.read()
    }

    /// `setPolygonMode(int)`.
    pub fn set_polygon_mode(&self, mode: i32) -> Result<()> {
        Self::check(mode, Self::CULL_NONE)?;
        self.0
            .write_checked(Self::ALLOW_MODE_WRITE, "setPolygonMode")?
            .polygon_mode = mode;
        Ok(())
    }

    /// `setCullFace(int)`.
    pub fn set_cull_face(&self, cull: i32) -> Result<()> {
        Self::check(Self::POLYGON_FILL, cull)?;
        self.0
            .write_checked(Self::ALLOW_CULL_FACE_WRITE, "setCullFace")?
            .cull_face = cull;
        Ok(())
    }

    /// `setBackFaceNormalFlip(boolean)`.
    pub fn set_back_face_normal_flip(&self, flip: bool) -> Result<()> {
        self.0
            .write_checked(7, "setBackFaceNormalFlip")?
            .back_face_normal_flip = flip;
        Ok(())
    }
}
