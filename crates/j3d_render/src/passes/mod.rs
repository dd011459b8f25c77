//! Passes that run the rasterizer's stages more than once a frame:
//!
//! * [`shadow_map`]: the first pass of the two-pass z-buffer algorithm, a depth-only render
//!   from each shadowing light into its shadow map.

pub mod shadow_map;
