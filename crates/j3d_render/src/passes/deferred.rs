//! Deferred shading (lecture: "z pass first, shade visible fragments only"). Pass 1 is the
//! rasterizer's own tile pass over the opaque shapes ([`crate::raster::fragment::TilePass::GBuffer`]): the depth test
//! runs as always, and a per-pixel lit fragment that passes leaves its [`crate::raster::shaders::Surface`] (eye-space
//! position and normal, base colour, texel) in the G-buffer instead of being shaded. Pass 2,
//! here, evaluates the illumination equation ([`shade_surface`], the same function forward
//! per-pixel shading calls, shadows included) once for each pixel whose nearest fragment is
//! still to be shaded. BLENDED shapes are drawn forward afterwards ([`crate::raster::fragment::TilePass::Blended`]).

use crate::raster::fragment::{GSample, RasterInput, finish_fragment};
use crate::raster::shade_batch::ShadeBatch;
use crate::raster::shaders::{lane_lighting, shade_surface};
use crate::raster::state::DrawState;
use crate::shading::lighting_lanes::LaneLighting;
use crate::shading::shadow::ReceiverShadows;

/// Pass 2 over one tile: every pixel of `samples` holding a surface gets its colour in
/// `color` (same index), shaded, fogged and quantised as the forward pass would; the
/// pixels of one shape eight at a time where the lane-wise equation applies
/// ([`lane_lighting`]). Returns the number of pixels shaded.
pub fn shade_tile(input: &RasterInput, samples: &[GSample], color: &mut [u32]) -> u64 {
    let mut shaded = 0;
    let mut batch = ShadeBatch::default();
    // The shape of the last pixel: its index, state, shadows and lane-wise equation.
    let mut current: Option<(
        u32,
        &DrawState,
        Option<ReceiverShadows>,
        Option<LaneLighting>,
    )> = None;
    for (k, g) in samples.iter().enumerate() {
        let i = g.shape as usize;
        let (Some(shape), Some(state)) = (input.shapes.get(i), input.states.get(i)) else {
            continue;
        };
        shaded += 1;
        let (_, state, shadows, lanes) = match current {
            Some(c) if c.0 == g.shape => c,
            _ => {
                if let Some((_, state, _, Some(lanes))) = &current {
                    batch.flush(lanes, state, color);
                }
                let shadows = ReceiverShadows::new(
                    input.shadows,
                    &shape.light_ids,
                    shape.appearance.receives_shadows,
                );
                let c = (
                    g.shape,
                    state,
                    shadows,
                    lane_lighting(shape, &input.lighting, shadows),
                );
                *current.insert(c)
            }
        };
        if let Some(lanes) = &lanes {
            if batch.push(k, &g.surface, g.fog_depth) {
                batch.flush(lanes, state, color);
            }
            continue;
        }
        let c = shade_surface(shape, &input.lighting, shadows, &g.surface) * 255.0;
        color[k] = finish_fragment(state, c, g.fog_depth, color[k]);
    }
    if let Some((_, state, _, Some(lanes))) = &current {
        batch.flush(lanes, state, color);
    }
    shaded
}
