//! # j3d_render: the CPU renderer of j3d
//!
//! It draws a live Java 3D scene graph the way Java 3D 1.5.2 on Mesa draws it (per-vertex
//! lighting, Gouraud interpolation, Java 3D's rounding), and goes further on request
//! (per-pixel Phong shading, the lecture's reflection-vector specular and attenuation clamp).
//!
//! One frame flows through these steps:
//!
//! 1. the behaviours run at the frame's time ([`j3d_core::run_behaviors`]);
//! 2. the [`Snapshot`] reads the graph once into plain data (world-space shapes, resolved
//!    appearances, the lights that reach each shape, background, fog, camera);
//! 3. the rasterizer draws it: vertex stage, clipping, binning into 64×64 tiles, tiles in
//!    parallel, one task per tile;
//! 4. the framebuffer becomes an image.
//!
//! The crate's modules are private and only point forward, in this order: `framebuffer`
//! (the target), `shading` (the lecture's formulas: the illumination equation, texturing,
//! bump, fog, blending, screen door), `snapshot` (the graph as plain data, built from the
//! shading types), `raster` (the stages of the rasterizer), `probe` (a pixel explained),
//! `renderer` (the frame driver). What other crates use is re-exported here by name: a
//! renderer of its own (a ray tracer, a radiosity solver) needs the snapshot and the shading
//! functions, never the rasterizer's internals. docs/rendering.md shows the whole layout.
//!
//! ```no_run
//! # fn scene() -> (j3d_core::Locale, j3d_core::View) { unimplemented!() }
//! let (locale, view) = scene();
//! let mut renderer = j3d_render::Renderer::default();
//! let frame = renderer.render(&locale, &view, 400, 400, 0.0).unwrap();
//! frame.image.save("out.png").unwrap();
//! ```

#![deny(clippy::undocumented_unsafe_blocks)]

mod frame_views;
mod framebuffer;
mod passes;
mod probe;
mod raster;
mod renderer;
mod shading;
mod snapshot;

pub use frame_views::{GBufferTexel, GBufferView, ShadeCounts};
pub use probe::{Equation, FogShare, LightShare, PixelProbe, ProbedVertex, Shading, TexelShare};
pub use raster::span_simd::SpanLoop;
pub use renderer::{
    Frame, FrameStats, MAX_CANVAS_EDGE, MAX_CANVAS_PIXELS, RenderError, RenderOptions, Renderer,
    check_size,
};
pub use shading::bump::surface_derivatives;
pub use shading::quantize::unorm8;
pub use shading::screen_door::keeps as screen_door_keeps;
pub use shading::{
    BackgroundImage, BackgroundLayout, BlendFactors, Bump, DEFAULT_FACTORS, EyeFog, EyeLight,
    EyeLightKind, Illumination, LevelChoice, LightTerm, LightingOptions, MipLevel, SpecularModel,
    SpotCone, SurfaceDerivatives, SurfaceMaterial, SurfacePoint, Texels, TextureImage, Texturing,
    illuminate, illuminate_shadowed,
};
pub use shading::{
    ReceiverShadows, ShadowFace, ShadowMap, ShadowProjection, ShadowTest, shadow_factor,
    shadow_test,
};
pub use snapshot::appearance::{Cull, ResolvedAppearance, Transparency, gl_shininess};
pub use snapshot::camera::{Camera, projection_matrix, viewport};
pub use snapshot::image_cache::ImageCache;
pub use snapshot::light_reach::{LightReach, LightSnapshot, eye_light, in_scope};
pub use snapshot::{ShapeSnapshot, Snapshot};
