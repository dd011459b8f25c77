//! What a tile task reads and writes, and the last stages every fragment goes through
//! (fog, quantisation to 8 bits, blending), whether it comes from a triangle, a line or a
//! point.

use super::assembly::ShapeBuffers;
use super::binning::{BinEntry, LINE, POINT};
use super::shaders::Surface;
use super::span_simd::{Row, SpanLoop};
use super::state::DrawState;
use crate::shading::blend::{DEFAULT_FACTORS, blend, blend_with};
use crate::shading::lighting::LightingOptions;
use crate::shading::quantize::pack_scaled;
use crate::shading::shadow::ShadowMap;
use crate::snapshot::ShapeSnapshot;
use glam::{Vec3, Vec4};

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
    /// Which shapes this pass draws, and where per-pixel shading goes.
    pub pass: TilePass<'a>,
}

/// What a pass over a tile draws.
pub enum TilePass<'a> {
    /// Every shape, each fragment shaded at once (forward shading).
    Forward,
    /// Forward shading that also counts, per pixel, the fragments it shades (the tile's
    /// counts, `TILE × TILE`, row-major: [`crate::RenderOptions::count_shading`]).
    ForwardCounting(&'a mut [u32]),
    /// Deferred shading's z pre-pass ("z pass first"): the opaque triangles' depth tests
    /// and writes only, so that the G-buffer pass after it keeps just the visible surfaces
    /// and the tile's depth bound rejects whole hidden triangles. Tiles with opaque lines
    /// or points skip it ([`TilePass::prepass_applies`]).
    DepthPrepass,
    /// Deferred shading's first pass: the opaque shapes only; a per-pixel lit fragment
    /// leaves its surface in the tile's G-buffer instead of a colour.
    GBuffer {
        /// The tile's G-buffer (`TILE × TILE`, row-major, like the colours).
        samples: &'a mut [GSample],
        /// How many fragments were stored (not shaded) in this pass.
        stored: u64,
        /// Per pixel, the fragments shaded at once, when counted.
        counts: Option<&'a mut [u32]>,
    },
    /// Deferred shading's last pass: the BLENDED shapes only, shaded at once (counted per
    /// pixel when there are counts).
    Blended(Option<&'a mut [u32]>),
}

impl TilePass<'_> {
    /// Whether this pass draws a shape drawn with `state`.
    #[inline]
    pub fn draws(&self, state: &DrawState) -> bool {
        match self {
            TilePass::Forward | TilePass::ForwardCounting(_) => true,
            TilePass::GBuffer { .. } | TilePass::DepthPrepass => !state.blend,
            TilePass::Blended(_) => state.blend,
        }
    }

    /// Whether this pass must go pixel by pixel (not the SIMD colour loop): it keeps
    /// surfaces, or it counts the fragments of each pixel.
    #[inline]
    pub fn per_pixel(&self) -> bool {
        !matches!(self, TilePass::Forward | TilePass::Blended(None))
    }

    /// Counts one fragment shaded at once at pixel `k`, when this pass counts.
    #[inline]
    pub fn count(&mut self, k: usize) {
        match self {
            TilePass::ForwardCounting(counts)
            | TilePass::GBuffer {
                counts: Some(counts),
                ..
            }
            | TilePass::Blended(Some(counts)) => counts[k] += 1,
            _ => {}
        }
    }

    /// Whether a tile whose bins are `bins` can take the z pre-pass: it has no opaque lines
    /// or points (the pre-pass draws triangles only).
    pub fn prepass_applies(input: &RasterInput, bins: &[&[BinEntry]]) -> bool {
        bins.iter()
            .flat_map(|b| b.iter())
            .all(|e| e.tri & (LINE | POINT) == 0 || input.states[e.shape as usize].blend)
    }

    /// Marks pixel `k` as shaded already (its colour written by this pass), so deferred
    /// shading's second pass leaves it alone.
    #[inline]
    pub fn shaded_at(&mut self, k: usize) {
        if let TilePass::GBuffer { samples, .. } = self {
            samples[k].shape = GSample::NONE;
        }
    }
}

/// One pixel of the G-buffer: the surface of the nearest per-pixel lit fragment, still to
/// be shaded, with its shape and fog depth.
#[derive(Clone, Copy, Debug)]
pub struct GSample {
    /// The shape's index in the frame, or [`GSample::NONE`] when the pixel holds a colour
    /// already (the clear colour, or an unlit, flat or Gouraud fragment).
    pub shape: u32,
    /// The fragment's fog depth.
    pub fog_depth: f32,
    /// What the illumination equation needs at the pixel.
    pub surface: Surface,
}

impl GSample {
    /// The shape index of a pixel with nothing to shade.
    pub const NONE: u32 = u32::MAX;

    /// Whether the pixel holds a surface still to be shaded (deferred shading's pass 2
    /// shades it).
    #[inline]
    pub fn holds_surface(&self) -> bool {
        self.shape != GSample::NONE
    }
    /// An empty sample.
    pub const EMPTY: GSample = GSample {
        shape: GSample::NONE,
        fog_depth: 0.0,
        surface: Surface {
            eye: Vec3::ZERO,
            normal: Vec3::ZERO,
            base: Vec4::ZERO,
            texel: None,
        },
    };
}
