//! The frame driver of the ray tracer: options (checked), the behaviours and the snapshot
//! as for the rasterizer, then the picture in 16×16 tiles in parallel (rayon), each pixel
//! computed by exactly one task, so the picture is the same for any number of threads.
//! Long frames report their progress and can be cancelled between tiles.

use crate::camera_rays::{primary_ray, sample_point};
use crate::ray_tree::{Branch, NoRecord, RayTree, Recorder, TreeRecorder};
use crate::scene::TraceScene;
use crate::two_level::BvhCache;
use crate::whitted::{Level, Whitted};
use glam::{Vec2, Vec3};
use image::RgbaImage;
use j3d_core::{Budget, Locale, View, run_behaviors};
use j3d_render::{LightingOptions, RenderError, Snapshot, SpecularModel, check_size, unorm8};
use rayon::prelude::*;
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::time::Instant;

/// The edge of a tile, in pixels.
const TILE: u32 = 16;
/// The largest depth and the largest samples per axis accepted.
pub const MAX_DEPTH: u32 = 64;
/// The largest number of samples per pixel axis accepted (`n × n` samples per pixel).
pub const MAX_SAMPLES: u32 = 64;

/// Why a frame could not be ray traced.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RayTraceError {
    /// The depth is outside 1..=64.
    #[error("ray depth {0} is not allowed: it must be 1..={MAX_DEPTH} (1 = primary rays only)")]
    Depth(u32),
    /// The samples per axis are outside 1..=64.
    #[error(
        "samples {0} is not allowed: it must be 1..={MAX_SAMPLES} (n gives n×n samples per pixel)"
    )]
    Samples(u32),
    /// The minimum contribution is not a number in [0, 1].
    #[error("minimum contribution {0} is not allowed: it must lie in [0, 1]")]
    MinContribution(f32),
    /// The canvas size, or the frame budget (as for the rasterizer).
    #[error(transparent)]
    Render(#[from] RenderError),
    /// [`Progress::cancel`] was called.
    #[error("ray tracing cancelled")]
    Cancelled,
}

/// The ray tracer's switches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayTraceOptions {
    /// The deepest level of the ray tree, 1..=64 (1: primary rays only, the local
    /// illumination of what the eye sees).
    pub depth: u32,
    /// `n`, 1..=64: `n × n` stratified samples per pixel (1: the pixel centre).
    pub samples: u32,
    /// Cast shadow rays (the lecture's `S_j`).
    pub shadows: bool,
    /// Rays weighing less than this (the product of the `k`s from the eye) are not cast;
    /// the default, 1/512, is below half a level of an 8-bit channel.
    pub min_contribution: f32,
    /// Halfway-vector (Java 3D) or reflection-vector (lecture) specular.
    pub specular: SpecularModel,
    /// The lecture's attenuation clamp.
    pub clamp_attenuation: bool,
    /// The frame budget; `None` takes [`Budget::global`].
    pub budget: Option<Budget>,
}

impl Default for RayTraceOptions {
    fn default() -> Self {
        RayTraceOptions {
            depth: 5,
            samples: 1,
            shadows: true,
            min_contribution: 1.0 / 512.0,
            specular: SpecularModel::HalfVector,
            clamp_attenuation: false,
            budget: None,
        }
    }
}

impl RayTraceOptions {
    /// Checks every value against its range.
    pub fn check(&self) -> Result<(), RayTraceError> {
        if !(1..=MAX_DEPTH).contains(&self.depth) {
            return Err(RayTraceError::Depth(self.depth));
        }
        if !(1..=MAX_SAMPLES).contains(&self.samples) {
            return Err(RayTraceError::Samples(self.samples));
        }
        if !(0.0..=1.0).contains(&self.min_contribution) {
            return Err(RayTraceError::MinContribution(self.min_contribution));
        }
        Ok(())
    }
}

/// How far a frame has got, shared with whoever watches it; `cancel` stops it between tiles.
#[derive(Debug, Default)]
pub struct Progress {
    done: AtomicUsize,
    total: AtomicUsize,
    rays: AtomicU64,
    cancelled: AtomicBool,
}

impl Progress {
    /// Tiles finished and tiles in the frame.
    pub fn tiles(&self) -> (usize, usize) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }

    /// Rays cast by the tiles finished so far.
    pub fn rays(&self) -> u64 {
        self.rays.load(Ordering::Relaxed)
    }

    /// Whether [`Progress::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    /// Asks the frame to stop: it returns [`RayTraceError::Cancelled`] soon after.
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }
}

/// Rays cast for one frame and how long its parts took.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TraceStats {
    /// Rays from the eye.
    pub primary_rays: u64,
    /// Reflected, refracted and straight-through rays.
    pub secondary_rays: u64,
    /// Shadow rays.
    pub shadow_rays: u64,
    /// Triangles in the BVH.
    pub triangles: u64,
    /// Shapes whose BVH was built for this frame (new geometry); the others' came from the
    /// [`crate::BvhCache`] and were refitted.
    pub shapes_built: u64,
    /// Shapes with triangles in the frame.
    pub shapes_traced: u64,
    /// Time to build the BVH, in seconds.
    pub build_seconds: f64,
    /// Time to trace the rays, in seconds.
    pub trace_seconds: f64,
}

impl TraceStats {
    /// Every ray cast.
    pub fn rays(&self) -> u64 {
        self.primary_rays + self.secondary_rays + self.shadow_rays
    }
}

/// A finished tile of a frame being traced.
#[derive(Clone, Copy, Debug)]
pub struct Tile<'p> {
    /// Its left column.
    pub x: u32,
    /// Its top row.
    pub y: u32,
    /// Its width in pixels.
    pub width: u32,
    /// Its height in pixels.
    pub height: u32,
    /// Its pixels, RGBA8 (opaque), row by row.
    pub pixels: &'p [[u8; 4]],
}

/// A ray-traced frame.
pub struct TracedFrame {
    /// The picture (opaque RGBA8).
    pub image: RgbaImage,
    /// The snapshot's warnings and what the ray tracer leaves out (lines, points).
    pub warnings: Vec<String>,
    /// Counts and times.
    pub stats: TraceStats,
}

/// The ray tracer: takes the same snapshot as the rasterizer and traces it.
#[derive(Clone, Debug, Default)]
pub struct RayTracer {
    /// The switches.
    pub options: RayTraceOptions,
}

impl RayTracer {
    /// A ray tracer with checked options.
    pub fn new(options: RayTraceOptions) -> Result<RayTracer, RayTraceError> {
        options.check()?;
        Ok(RayTracer { options })
    }

    /// Traces `locale`'s live graphs through `view` on a `width × height` canvas at
    /// animation time `time_ms`, as [`j3d_render::Renderer::render`] draws them: the
    /// behaviours run at that time, the snapshot reads the graph, then the rays are cast.
    pub fn render(
        &self,
        locale: &Locale,
        view: &View,
        size: (u32, u32),
        time_ms: f64,
        progress: &Progress,
    ) -> Result<TracedFrame, RayTraceError> {
        let mut fresh = BvhCache::default();
        self.render_cached(locale, view, size, time_ms, progress, &mut fresh)
    }

    /// [`RayTracer::render`] for one frame of many: the BVHs of the shapes whose geometry
    /// `cache` holds from the last frame are refitted, not built again
    /// ([`TraceScene::with_cache`]), and `cache` keeps this frame's for the next.
    pub fn render_cached(
        &self,
        locale: &Locale,
        view: &View,
        (width, height): (u32, u32),
        time_ms: f64,
        progress: &Progress,
        cache: &mut BvhCache,
    ) -> Result<TracedFrame, RayTraceError> {
        self.options.check()?;
        check_size(width, height)?;
        let behavior_errors = run_behaviors(locale, view, time_ms);
        let budget = self.options.budget.unwrap_or_else(Budget::global);
        let snap = Snapshot::take_with(
            locale,
            view,
            (width, height),
            &mut Default::default(),
            budget,
        );
        if let Some(over) = snap.over_budget {
            return Err(RenderError::OverBudget(over).into());
        }
        let mut frame =
            self.trace_scene(&TraceScene::with_cache(&snap, cache), progress, |_| {})?;
        frame
            .warnings
            .splice(0..0, behavior_errors.iter().map(|e| e.to_string()));
        Ok(frame)
    }

    /// The lighting switches of the options and the snapshot's camera.
    pub fn lighting_options(&self, snap: &Snapshot) -> LightingOptions {
        LightingOptions {
            specular: self.options.specular,
            clamp_attenuation: self.options.clamp_attenuation,
            local_viewer: snap.camera.local_viewer,
        }
    }

    /// Traces a snapshot.
    pub fn trace(
        &self,
        snap: &Snapshot,
        progress: &Progress,
    ) -> Result<TracedFrame, RayTraceError> {
        self.options.check()?;
        check_size(snap.camera.width, snap.camera.height)?;
        self.trace_scene(&TraceScene::new(snap), progress, |_| {})
    }

    /// Traces a scene already built (so that the probe can ask about the same one), calling
    /// `on_tile` with every tile as it is finished (from the thread that traced it, in no
    /// particular order): a viewer shows the picture grow tile by tile.
    pub fn trace_scene(
        &self,
        scene: &TraceScene,
        progress: &Progress,
        on_tile: impl Fn(Tile) + Sync,
    ) -> Result<TracedFrame, RayTraceError> {
        self.options.check()?;
        let snap = scene.snapshot;
        let (width, height) = (snap.camera.width, snap.camera.height);
        check_size(width, height)?;
        let tiles_x = width.div_ceil(TILE);
        let tiles = (tiles_x * height.div_ceil(TILE)) as usize;
        progress.total.store(tiles, Ordering::Relaxed);
        progress.done.store(0, Ordering::Relaxed);
        progress.rays.store(0, Ordering::Relaxed);
        let totals = [AtomicU64::new(0), AtomicU64::new(0), AtomicU64::new(0)];
        let start = Instant::now();
        let done: Result<Vec<Vec<[u8; 4]>>, RayTraceError> = (0..tiles)
            .into_par_iter()
            .map(|t| {
                if progress.is_cancelled() {
                    return Err(RayTraceError::Cancelled);
                }
                let whitted = self.whitted(scene);
                let (x0, y0) = ((t as u32 % tiles_x) * TILE, (t as u32 / tiles_x) * TILE);
                let (x1, y1) = ((x0 + TILE).min(width), (y0 + TILE).min(height));
                let mut pixels = Vec::with_capacity((TILE * TILE) as usize);
                for y in y0..y1 {
                    for x in x0..x1 {
                        let c = self.pixel(&whitted, x, y);
                        pixels.push([unorm8(c.x), unorm8(c.y), unorm8(c.z), 255]);
                    }
                }
                let counts = whitted.counts.get();
                for (total, n) in totals.iter().zip(counts) {
                    total.fetch_add(n, Ordering::Relaxed);
                }
                progress
                    .rays
                    .fetch_add(counts.iter().sum(), Ordering::Relaxed);
                on_tile(Tile {
                    x: x0,
                    y: y0,
                    width: x1 - x0,
                    height: y1 - y0,
                    pixels: &pixels,
                });
                progress.done.fetch_add(1, Ordering::Relaxed);
                Ok(pixels)
            })
            .collect();
        let done = done?;
        let trace_seconds = start.elapsed().as_secs_f64();
        let mut image = RgbaImage::new(width, height);
        for (t, pixels) in done.into_iter().enumerate() {
            let (x0, y0) = ((t as u32 % tiles_x) * TILE, (t as u32 / tiles_x) * TILE);
            let w = (x0 + TILE).min(width) - x0;
            for (k, p) in pixels.into_iter().enumerate() {
                image.put_pixel(x0 + k as u32 % w, y0 + k as u32 / w, image::Rgba(p));
            }
        }
        let mut warnings = snap.warnings.clone();
        warnings.extend(scene.notes.iter().cloned());
        let [primary_rays, secondary_rays, shadow_rays] = totals.map(|a| a.into_inner());
        Ok(TracedFrame {
            image,
            warnings,
            stats: TraceStats {
                primary_rays,
                secondary_rays,
                shadow_rays,
                triangles: scene.triangle_count() as u64,
                shapes_built: scene.shapes_built as u64,
                shapes_traced: scene.shapes_traced as u64,
                build_seconds: scene.build_seconds,
                trace_seconds,
            },
        })
    }

    /// The ray tree of pixel (x, y) of `scene`: every ray the pixel's centre sample casts,
    /// recorded by the same recursion that renders it ([`crate::ray_tree`]). With one sample
    /// per pixel its [`RayTree::rgb8`] is the rendered pixel; with `n × n` samples the
    /// pixel is the mean of `n²` such trees through points of the pixel, and this is the
    /// one through its centre. `None` for a pixel off the canvas.
    pub fn probe(&self, scene: &TraceScene, x: u32, y: u32) -> Option<RayTree> {
        let cam = &scene.snapshot.camera;
        if x >= cam.width || y >= cam.height {
            return None;
        }
        let whitted = self.whitted(scene);
        let mut rec = TreeRecorder::default();
        let at = sample_point(x, y, 0, 0, 1);
        let radiance = self.sample(&whitted, &mut rec, (x, y), at, scene.background_at(x, y));
        Some(rec.into_tree((x, y), radiance))
    }

    /// The recursion over `scene` with these options.
    fn whitted<'s, 'a>(&self, scene: &'s TraceScene<'a>) -> Whitted<'s, 'a> {
        Whitted {
            scene,
            lighting: self.lighting_options(scene.snapshot),
            max_depth: self.options.depth,
            min_contribution: self.options.min_contribution,
            shadows: self.options.shadows,
            counts: Cell::new([0; 3]),
        }
    }

    /// The colour of pixel (x, y): the mean of its `n × n` samples, each clamped to [0, 1].
    fn pixel(&self, whitted: &Whitted, x: u32, y: u32) -> Vec3 {
        let background = whitted.scene.background_at(x, y);
        let n = self.options.samples;
        let mut sum = Vec3::ZERO;
        for j in 0..n {
            for i in 0..n {
                let at = sample_point(x, y, i, j, n);
                let c = self.sample(whitted, &mut NoRecord, (x, y), at, background);
                sum += c.clamp(Vec3::ZERO, Vec3::ONE);
            }
        }
        sum / (n * n) as f32
    }

    /// The radiance of the primary ray of pixel `pixel` through canvas point `at`.
    fn sample<R: Recorder>(
        &self,
        whitted: &Whitted,
        rec: &mut R,
        pixel: (u32, u32),
        at: Vec2,
        background: Vec3,
    ) -> Vec3 {
        let ray = primary_ray(&whitted.scene.snapshot.camera, at);
        whitted.radiance_recorded(
            rec,
            Branch::Primary,
            &ray,
            Level::primary(pixel),
            background,
        )
    }
}
