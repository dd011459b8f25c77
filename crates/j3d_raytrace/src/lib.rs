//! # j3d_raytrace: recursive (Whitted) ray tracing of a j3d scene
//!
//! Java 3D has no ray tracer; this is our extension, for the lecture's last chapter. It
//! reads the renderer's [`j3d_render::Snapshot`], the same plain data the rasterizer draws
//! (world-space shapes, resolved appearances, the lights that reach each shape, background,
//! fog, camera), so scopes, influencing bounds, Switches, Links, transforms and animation
//! time mean exactly what they mean for the rasterizer, and it evaluates the rasterizer's
//! own illumination equation at every hit ([`j3d_render::illuminate_shadowed`]).
//!
//! Each lecture concept has its module:
//!
//! * [`ray`]: a ray and a hit;
//! * [`triangle`]: the ray–triangle test (Möller–Trumbore);
//! * [`bvh`]: the bounding volume hierarchy, built with the surface area heuristic;
//! * [`scene`]: the snapshot's triangles in eye coordinates, ready for rays;
//! * [`two_level`]: a BVH per shape, kept across frames while its geometry is the same, and
//!   one over the shapes;
//! * [`camera_rays`]: primary rays and stratified samples per pixel;
//! * [`optics`]: reflection, refraction (Snell), total internal reflection, Schlick's Fresnel;
//! * [`whitted`]: the recursion `I = I_local + k_r·I_r + k_t·I_t` with shadow rays;
//! * [`ray_tree`]: the ray tree of one pixel, recorded by that same recursion (the probe);
//! * [`tracer`]: options, tiles in parallel, progress and cancelling.
//!
//! Materials come from [`j3d_core::OpticalAttributes`] on an Appearance (reflectivity,
//! transmissivity, index of refraction); without one a surface shows its local colour.
//!
//! ```no_run
//! # fn scene() -> (j3d_core::Locale, j3d_core::View) { unimplemented!() }
//! use j3d_raytrace::{Progress, RayTraceOptions, RayTracer};
//! let (locale, view) = scene();
//! let tracer = RayTracer::new(RayTraceOptions { depth: 6, samples: 2, ..Default::default() })?;
//! let frame = tracer.render(&locale, &view, (400, 400), 0.0, &Progress::default())?;
//! frame.image.save("rt.png").unwrap();
//! # Ok::<(), j3d_raytrace::RayTraceError>(())
//! ```

pub mod bvh;
pub mod camera_rays;
pub mod optics;
pub mod ray;
pub mod ray_tree;
pub mod scene;
pub mod tracer;
pub mod triangle;
pub mod two_level;
pub mod whitted;

pub use bvh::Bvh;
pub use ray::{Hit, Ray};
pub use ray_tree::{Branch, RayNode, RayTree, ShadowRay};
pub use scene::{SurfaceHit, TraceScene};
pub use tracer::{
    MAX_DEPTH, MAX_SAMPLES, Progress, RayTraceError, RayTraceOptions, RayTracer, Tile, TraceStats,
    TracedFrame,
};
pub use two_level::BvhCache;
