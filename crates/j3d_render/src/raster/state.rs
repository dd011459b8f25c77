//! How a shape is drawn this frame, decided once per shape before the vertex stage: every
//! later stage (vertex shading, binning, the tile rasterizer, the probe) reads the same
//! [`DrawState`], so the shade model, for one, is chosen in exactly one place
//! ([`crate::ResolvedAppearance::effective_shade`]).

use crate::shading::{BlendFactors, EyeFog};
use crate::snapshot::ShapeSnapshot;
use crate::snapshot::appearance::Transparency;
use j3d_core::ShadeModel;

/// How a shape's triangles are drawn, derived once per frame.
#[derive(Clone, Copy, Debug)]
pub struct DrawState {
    /// Flat, Gouraud or Phong (lit shapes only are Phong).
    pub shade: ShadeModel,
    /// Blend into the frame instead of replacing.
    pub blend: bool,
    /// The blend factors (source, destination).
    pub blend_factors: BlendFactors,
    /// Screen-door level (16 = everything kept).
    pub screen_door: u8,
    /// Depth test on.
    pub depth_test: bool,
    /// Depth writes on.
    pub depth_write: bool,
    /// The fog applied to every fragment, if any.
    pub fog: Option<EyeFog>,
    /// Back faces are lit with the flipped normal (two-sided lighting).
    pub two_sided: bool,
    /// Line width in pixels.
    pub line_width: u32,
    /// Point size in pixels.
    pub point_size: u32,
    /// Only the depth is drawn (a shadow map's first pass): no shading, no colour.
    pub depth_only: bool,
}

impl DrawState {
    /// The state for `shape` with an optional override of the shade model for lit shapes.
    pub fn for_shape(shape: &ShapeSnapshot, shade_override: Option<ShadeModel>) -> DrawState {
        let a = &shape.appearance;
        let shade = a.effective_shade(shade_override);
        DrawState {
            shade,
            blend: a.transparency == Transparency::Blended,
            blend_factors: a.blend_factors,
            screen_door: match a.transparency {
                Transparency::ScreenDoor { level } => level,
                _ => 16,
            },
            depth_test: a.depth_test,
            // As in OpenGL, no depth is written while the depth test is off.
            depth_write: a.depth_write && a.depth_test,
            fog: shape.fog,
            two_sided: a.two_sided,
            line_width: a.line_width,
            point_size: a.point_size,
            depth_only: false,
        }
    }
}
