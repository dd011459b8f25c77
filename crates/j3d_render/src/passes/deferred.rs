//! Deferred shading (lecture: "z pass first, shade visible fragments only"). Pass 1 is the
//! rasterizer's own tile pass over the opaque shapes ([`crate::raster::fragment::TilePass::GBuffer`]): the depth test
//! runs as always, and a per-pixel lit fragment that passes leaves its [`crate::raster::shaders::Surface`] (eye-space
//! position and normal, base colour, texel) in the G-buffer instead of being shaded. Pass 2,
//! here, evaluates the illumination equation ([`shade_surface`], the same function forward
//! per-pixel shading calls, shadows included) once for each pixel whose nearest fragment is
//! still to be shaded. BLENDED shapes are drawn forward afterwards ([`crate::raster::fragment::TilePass::Blended`]).

use crate::raster::fragment::{GSample, RasterInput, finish_fragment};
use crate::raster::shaders::shade_surface;
use crate::shading::shadow::ReceiverShadows;

/// Pass 2 over one tile: every pixel of `samples` holding a surface gets its colour in
/// `color` (same index), shaded, fogged and quantised as the forward pass would. Returns
/// the number of pixels shaded.
pub fn shade_tile(input: &RasterInput, samples: &[GSample], color: &mut [u32]) -> u64 {
    let mut shaded = 0;
    for (g, dst) in samples.iter().zip(color.iter_mut()) {
        let i = g.shape as usize;
        let (Some(shape), Some(state)) = (input.shapes.get(i), input.states.get(i)) else {
            continue;
        };
        let shadows = ReceiverShadows::new(
            input.shadows,
            &shape.light_ids,
            shape.appearance.receives_shadows,
        );
        let c = shade_surface(shape, &input.lighting, shadows, &g.surface) * 255.0;
        *dst = finish_fragment(state, c, g.fog_depth, *dst);
        shaded += 1;
    }
    shaded
}
