//! What a tile task reads and writes, and the last stages every fragment goes through
//! (fog, quantisation to 8 bits, blending), whether it comes from a triangle, a line or a
//! point.

use super::assembly::ShapeBuffers;
use super::span_simd::{Row, SpanLoop};
use super::state::DrawState;
use crate::shading::blend::{DEFAULT_FACTORS, blend, blend_with};
use crate::shading::lighting::LightingOptions;
use crate::shading::quantize::pack_scaled;
use crate::shading::shadow::ShadowMap;
use crate::snapshot::ShapeSnapshot;
use glam::Vec4;

/// The last stages of every fragment: fog on the colour (scaled to 0..255) at fog depth
/// `fog_depth`, `f·C + (1 − f)·fog`, then quantisation and blending over `dst`.
#[inline]
pub fn finish_fragment(state: &DrawState, mut c: Vec4, fog_depth: f32, dst: u32) -> u32 {
    if let Some(fog) = &state.fog {
        c = fog.apply(c, fog_depth);
    }
    let rgba = pack_scaled(c);
    match state.blend_factors {
        _ if !state.blend => rgba,
        DEFAULT_FACTORS => blend(rgba, dst),
        factors => blend_with(rgba, dst, factors),
    }
}

/// Everything a tile task reads.
pub struct RasterInput<'a> {
    /// The shapes of the frame.
    pub shapes: &'a [ShapeSnapshot],
    /// Their vertex-stage output.
    pub buffers: &'a [ShapeBuffers],
    /// Their draw states.
    pub states: &'a [DrawState],
    /// Canvas size.
    pub width: u32,
    /// Canvas size.
    pub height: u32,
    /// Lighting switches (per-pixel lighting uses them).
    pub lighting: LightingOptions,
    /// Which span loop draws the common case.
    pub span_loop: SpanLoop,
    /// The shadow map of each light of the snapshot (`None`: no shadow), for per-pixel
    /// lighting.
    pub shadows: &'a [Option<ShadowMap>],
}

/// One tile's colour and depth (`TILE × TILE`, row-major) and where it sits.
pub struct TileTarget<'a> {
    /// Left pixel column.
    pub x0: u32,
    /// Top pixel row.
    pub y0: u32,
    /// Packed RGBA8 colours.
    pub color: &'a mut [u32],
    /// Window depths.
    pub depth: &'a mut [f32],
    /// Scratch for the rows of the triangle being drawn (kept between frames).
    pub rows: &'a mut Vec<Row>,
}
