//! The rasterizer: the snapshot's shapes drawn into the framebuffer, tile by tile. Its stages,
//! each a module, in the order a frame passes through them (and each imports only from the
//! ones before it):
//!
//! 1. [`coverage`]: the pixel-coverage rules every stage agrees on (snapping, top-left rule);
//! 2. [`state`]: how each shape is drawn this frame, decided once;
//! 3. [`vertex`]: the vertex stage (per-vertex lighting, texture coordinates, fog depth);
//! 4. [`clip`] and [`assembly`]: clipping, the viewport, culling, primitives;
//! 5. [`binning`]: which primitives touch which 64×64 tile;
//! 6. [`span_simd`], [`fragment`], [`triangle_setup`], [`shaders`], [`spans`],
//!    [`triangles`], [`lines`]: one primitive in one tile, pixel by pixel or 4–8 at a time;
//! 7. [`tile`]: every primitive of a tile, in submission order (one task per tile).
//!
//! What the pixels get:
//!
//! * Coverage: vertices are snapped to 1/256 pixel and tested with exact integer edge
//!   functions at pixel centres. The **top-left rule** decides pixels exactly on an edge, so
//!   an edge shared by two triangles is drawn exactly once.
//! * Each row's covered span is solved from the edge equations, so the inner loop over the
//!   span has no coverage tests and the compiler can vectorise it.
//! * Attributes are interpolated perspective-correctly: screen-space barycentrics λ are
//!   weighted by 1/w (skipped when all three w are equal, where it changes nothing).
//! * Depth test LESS_OR_EQUAL, then the colour: replaced, or blended in 8-bit fixed point as
//!   Mesa llvmpipe does, optionally through Java 3D's screen-door stipple.
//! * A tile skips a large triangle that lies behind everything the tile already holds.

pub mod assembly;
pub mod binning;
pub mod clip;
pub mod coverage;
pub mod fragment;
pub mod lines;
pub mod shade_batch;
pub mod shaders;
pub mod span_simd;
pub mod spans;
pub mod state;
pub mod tile;
pub mod triangle_setup;
pub mod triangles;
pub mod vertex;
