//! `javax.media.j3d.RenderingAttributes`: the depth test and depth writes, whether
//! per-vertex colours are ignored, and whether the geometry is drawn at all.

use crate::component::{Component, bits, component_capabilities};
use crate::error::Result;

/// The fields of a [`RenderingAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderingValues {
    /// Depth test on (default true).
    pub depth_buffer_enable: bool,
    /// Depth writes on (default true).
    pub depth_buffer_write_enable: bool,
    /// Whether per-vertex colours are ignored (default false).
    pub ignore_vertex_colors: bool,
    /// Whether the geometry is drawn at all (default true).
    pub visible: bool,
    /// Whether the shape casts shadows (our extension, default true).
    pub casts_shadows: bool,
    /// Whether shadows fall on the shape (our extension, default true).
    pub receives_shadows: bool,
}

impl Default for RenderingValues {
    fn default() -> Self {
        Self {
            depth_buffer_enable: true,
            depth_buffer_write_enable: true,
            ignore_vertex_colors: false,
            visible: true,
            casts_shadows: true,
            receives_shadows: true,
        }
    }
}

/// `javax.media.j3d.RenderingAttributes` (the parts that lighting and depth need).
#[derive(Clone)]
pub struct RenderingAttributes(pub(crate) Component<RenderingValues>);
component_capabilities!(RenderingAttributes);

impl Default for RenderingAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl RenderingAttributes {
    /// `ALLOW_IGNORE_VERTEX_COLORS_READ`.
    pub const ALLOW_IGNORE_VERTEX_COLORS_READ: u32 = 8;
    /// `ALLOW_IGNORE_VERTEX_COLORS_WRITE`.
    pub const ALLOW_IGNORE_VERTEX_COLORS_WRITE: u32 = 9;
    /// `ALLOW_VISIBLE_READ`.
    pub const ALLOW_VISIBLE_READ: u32 = 10;
    /// `ALLOW_VISIBLE_WRITE`.
    pub const ALLOW_VISIBLE_WRITE: u32 = 11;
    /// `ALLOW_DEPTH_ENABLE_READ`.
    pub const ALLOW_DEPTH_ENABLE_READ: u32 = 12;
    /// `ALLOW_DEPTH_ENABLE_WRITE`.
    pub const ALLOW_DEPTH_ENABLE_WRITE: u32 = 13;
    /// `ALLOW_SHADOW_READ` (our extension; set by default).
    pub const ALLOW_SHADOW_READ: u32 = 40;
    /// `ALLOW_SHADOW_WRITE` (our extension): needed to change casting or receiving on a
    /// live shape.
    pub const ALLOW_SHADOW_WRITE: u32 = 41;

    /// `new RenderingAttributes()`: depth test and writes on, vertex colours used.
    pub fn new() -> Self {
        Self(Component::new(
            "RenderingAttributes",
            RenderingValues::default(),
            bits(&[8, 10, 12, Self::ALLOW_SHADOW_READ]),
        ))
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> RenderingValues {
        *self.0.read()
    }

    /// `setIgnoreVertexColors(boolean)`.
    pub fn set_ignore_vertex_colors(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(
                Self::ALLOW_IGNORE_VERTEX_COLORS_WRITE,
                "setIgnoreVertexColors",
            )?
            .ignore_vertex_colors = on;
        Ok(())
    }

    /// `setVisible(boolean)`.
    pub fn set_visible(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_VISIBLE_WRITE, "setVisible")?
            .visible = on;
        Ok(())
    }

    /// `setDepthBufferEnable(boolean)`.
    pub fn set_depth_buffer_enable(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_DEPTH_ENABLE_WRITE, "setDepthBufferEnable")?
            .depth_buffer_enable = on;
        Ok(())
    }

    /// `setDepthBufferWriteEnable(boolean)`.
    pub fn set_depth_buffer_write_enable(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_DEPTH_ENABLE_WRITE, "setDepthBufferWriteEnable")?
            .depth_buffer_write_enable = on;
        Ok(())
    }

    /// `setCastsShadows(boolean)` (our extension): whether the shape blocks the light of
    /// shadowing lights (default true).
    pub fn set_casts_shadows(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_SHADOW_WRITE, "setCastsShadows")?
            .casts_shadows = on;
        Ok(())
    }

    /// `getCastsShadows()` (our extension).
    pub fn get_casts_shadows(&self) -> Result<bool> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_SHADOW_READ, "getCastsShadows")?
            .casts_shadows)
    }

    /// `setReceivesShadows(boolean)` (our extension): whether shadows fall on the shape
    /// (default true; false lights it as if nothing were in the way).
    pub fn set_receives_shadows(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_SHADOW_WRITE, "setReceivesShadows")?
            .receives_shadows = on;
        Ok(())
    }

    /// `getReceivesShadows()` (our extension).
    pub fn get_receives_shadows(&self) -> Result<bool> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_SHADOW_READ, "getReceivesShadows")?
            .receives_shadows)
    }
}
