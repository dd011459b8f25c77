//! Passes that run the rasterizer's stages more than once a frame:
//!
//! * [`shadow_map`]: the first pass of the two-pass z-buffer algorithm, a depth-only render
//!   from each shadowing light into its shadow map;
//! * [`deferred`]: deferred shading's second pass, the illumination equation once per
//!   visible pixel from the G-buffer the raster stages filled.

pub mod deferred;
pub mod shadow_map;
