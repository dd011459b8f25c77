//! The renderer: one frame from the live graph to a picture, through the stages in order
//! (behaviours, snapshot, vertex stage and assembly, binning, tiles in parallel, image).

use crate::frame_views::{GBufferView, ShadeCounts};
use crate::framebuffer::{Framebuffer, TILE, TILE_PIXELS};
use crate::passes::deferred::shade_tile;
use crate::passes::shadow_map::ShadowPass;
use crate::probe::{PixelProbe, probe};
use crate::raster::assembly::{ShapeBuffers, process_shape};
use crate::raster::binning::Bins;
use crate::raster::fragment::{GSample, RasterInput, TilePass, TileTarget};
use crate::raster::span_simd::{Row, SpanLoop};
use crate::raster::state::DrawState;
use crate::raster::tile::raster_tile;
use crate::raster::vertex::VertexContext;
use crate::shading::lighting::{LightingOptions, SpecularModel};
use crate::shading::quantize::pack_rgba;
use crate::snapshot::Snapshot;
use crate::snapshot::image_cache::ImageCache;
use image::RgbaImage;
use j3d_core::{Budget, Locale, ShadeModel, View, run_behaviors};
use rayon::prelude::*;

/// The largest canvas edge accepted.
pub const MAX_CANVAS_EDGE: u32 = 16_384;
/// The largest canvas area accepted (pixels).
pub const MAX_CANVAS_PIXELS: u64 = 1 << 26;

/// Why a frame could not be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RenderError {
    /// The canvas size is zero or too large.
    #[error(
        "canvas size {0}x{1} is not allowed: each side must be 1..={MAX_CANVAS_EDGE} and the area at most {MAX_CANVAS_PIXELS} pixels"
    )]
    InvalidSize(u32, u32),
    /// The frame would instantiate more than its [`Budget`] allows (the message says which
    /// limit, and how far the frame got).
    #[error("resource limit: {0}")]
    OverBudget(String),
}

/// Renderer switches that go beyond Java 3D (all off by default, which is Java 3D's picture).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RenderOptions {
    /// Use this shade model for every lit shape instead of its ColoringAttributes'.
    pub shade_override: Option<ShadeModel>,
    /// Halfway-vector (Java 3D) or reflection-vector (lecture) specular.
    pub specular: SpecularModel,
    /// The lecture's attenuation clamp `min(1/(c1 + c2·d + c3·d²), 1)`.
    pub clamp_attenuation: bool,
    /// Fog distances in physical metres, as Java 3D 1.3 applied them, instead of virtual
    /// units (Java 3D 1.5.2 and 1.6). A virtual unit is half the canvas width in metres at
    /// 90 dpi, so the older fog is much thinner (EXAMPLES-SPEC.md §1.7).
    pub fog_in_metres: bool,
    /// Which span loop draws the common case. Every choice gives the same bytes (the tests
    /// check it); `Scalar` and `Sse2` exist to show that and to compare their speed.
    pub span_loop: SpanLoop,
    /// The limits of what one frame instantiates ([`Budget::frame_instances`],
    /// [`Budget::frame_vertices`]); `None` takes [`Budget::global`].
    pub budget: Option<Budget>,
    /// Shadows on any scene (our extension): every directional, spot and point light
    /// without ShadowAttributes of its own casts shadows with the defaults
    /// (`j3d_core::ShadowValues::default`). Lights with ShadowAttributes cast either way.
    pub shadows: bool,
    /// Deferred shading (our extension, [docs/deferred.md]): the opaque shapes are
    /// rasterized into a G-buffer and every lit shape is shaded per pixel (Phong, whatever
    /// [`RenderOptions::shade_override`] says) once per visible pixel; BLENDED shapes are
    /// drawn forward afterwards. The picture equals forward per-pixel Phong's.
    pub deferred: bool,
    /// Count, per pixel, the fragments shaded ([`Renderer::shade_counts`], the viewer's
    /// heat map). The picture is the same; the frame goes pixel by pixel, not through the
    /// SIMD loop, so it is slower. Off, nothing is counted and nothing is spent.
    pub count_shading: bool,
    /// Keep a shadow map's depths from one frame to the next when its light views, size and
    /// casters (meshes, transforms, culling) are unchanged, as engines cache the maps of
    /// static lights; any change draws it anew. The pictures are the same either way.
    pub reuse_shadow_maps: bool,
}

/// Counts from the last frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameStats {
    /// Triangles submitted (before clipping and culling).
    pub triangles_submitted: u64,
    /// Triangles that reached the rasterizer.
    pub triangles_drawn: u64,
    /// Fragments that passed the depth test.
    pub fragments: u64,
    /// Shadow-map faces in use (one per directional or spot light, six per point light).
    pub shadow_faces: u32,
    /// Of [`FrameStats::shadow_faces`], those that kept the last frame's depths
    /// ([`RenderOptions::reuse_shadow_maps`]) instead of being drawn.
    pub shadow_faces_reused: u32,
    /// Fragments whose colour was computed (shaded): with forward shading every fragment
    /// that passed the depth test; with deferred shading the G-buffer's visible pixels plus
    /// the fragments shaded at once (unlit, flat or Gouraud, lines, points, BLENDED shapes).
    pub fragments_shaded: u64,
}

/// A finished frame.
pub struct Frame<'a> {
    /// The picture.
    pub image: &'a RgbaImage,
    /// Problems found while taking the snapshot.
    pub warnings: Vec<String>,
    /// Counts.
    pub stats: FrameStats,
}

/// The renderer. It keeps its buffers between frames, so drawing the same scene again
/// allocates (almost) nothing.
#[derive(Default)]
pub struct Renderer {
    /// The switches.
    pub options: RenderOptions,
    buffers: Vec<ShapeBuffers>,
    states: Vec<DrawState>,
    bins: Bins,
    rows: Vec<Vec<Row>>,
    framebuffer: Framebuffer,
    image: RgbaImage,
    images: ImageCache,
    shadow_pass: ShadowPass,
    gbuffers: Vec<Vec<GSample>>,
    /// Per tile, the fragments each pixel shaded (sized only when counted).
    shade_counts: Vec<Vec<u32>>,
    /// Whether the last frame was drawn deferred, and whether it counted its shading.
    last_frame: (bool, bool),
}

/// Checks a canvas size.
pub fn check_size(width: u32, height: u32) -> Result<(), RenderError> {
    if width == 0
        || height == 0
        || width > MAX_CANVAS_EDGE
        || height > MAX_CANVAS_EDGE
        || width as u64 * height as u64 > MAX_CANVAS_PIXELS
    {
        Err(RenderError::InvalidSize(width, height))
    } else {
        Ok(())
    }
}

impl Renderer {
    /// A renderer with the given switches.
    pub fn new(options: RenderOptions) -> Self {
        Renderer {
            options,
            ..Default::default()
        }
    }

    /// Draws `locale`'s live graphs through `view` on a `width × height` canvas at animation
    /// time `time_ms` (milliseconds since the alphas started): runs the behaviours at that
    /// time ([`run_behaviors`]), takes the snapshot and draws it. Errors of behaviours (a
    /// target without ALLOW_TRANSFORM_WRITE) come first among the frame's warnings.
    /// [`RenderError::OverBudget`] when the graph instantiates more than the frame budget
    /// ([`RenderOptions::budget`]): counted while the snapshot walks, before the shapes are
    /// made.
    pub fn render(
        &mut self,
        locale: &Locale,
        view: &View,
        width: u32,
        height: u32,
        time_ms: f64,
    ) -> Result<Frame<'_>, RenderError> {
        check_size(width, height)?;
        // 1. The behaviours animate the graph at this time; 2. the snapshot reads it;
        // 3. the rasterizer draws the snapshot.
        let behavior_errors = run_behaviors(locale, view, time_ms);
        let snap = self.snapshot(locale, view, width, height);
        if let Some(over) = snap.over_budget {
            return Err(RenderError::OverBudget(over));
        }
        let mut frame = self.render_snapshot(&snap);
        frame
            .warnings
            .splice(0..0, behavior_errors.iter().map(|e| e.to_string()));
        Ok(frame)
    }

    /// [`Snapshot::take`], with the textures and background images converted for earlier
    /// frames kept and the frame counted against [`RenderOptions::budget`] (a graph over it
    /// is cut: [`Snapshot::over_budget`]). It only reads the graph: for an animation frame,
    /// run the behaviours first ([`run_behaviors`]).
    pub fn snapshot(&mut self, locale: &Locale, view: &View, width: u32, height: u32) -> Snapshot {
        let budget = self.options.budget.unwrap_or_else(Budget::global);
        Snapshot::take_with(locale, view, (width, height), &mut self.images, budget)
    }

    /// The lighting switches the options and the camera give.
    pub fn lighting_options(&self, snap: &Snapshot) -> LightingOptions {
        LightingOptions {
            specular: self.options.specular,
            clamp_attenuation: self.options.clamp_attenuation,
            local_viewer: snap.camera.local_viewer,
        }
    }

    /// Explains pixel (x, y), counted from the top left, of the frame last drawn from `snap`
    /// by [`Renderer::render_snapshot`] (see [`PixelProbe`]). `None` when no triangle covers the
    /// pixel, or when the last frame was not drawn from a snapshot of this size.
    pub fn probe(&self, snap: &Snapshot, x: u32, y: u32) -> Option<PixelProbe> {
        let n = snap.shapes.len();
        if self.buffers.len() < n
            || self.states.len() != n
            || self.image.dimensions() != (snap.camera.width, snap.camera.height)
        {
            return None;
        }
        probe(
            snap,
            &self.buffers[..n],
            &self.states,
            &self.lighting_options(snap),
            (&self.image, self.shadow_pass.maps()),
            (x, y),
        )
    }

    /// The shadow map of each light of the snapshot last drawn, by its index in
    /// [`Snapshot::lights`] (`None`: the light cast no shadow), to read with
    /// [`crate::shadow_factor`] or to show.
    pub fn shadow_maps(&self) -> &[Option<crate::ShadowMap>] {
        self.shadow_pass.maps()
    }

    /// The last frame's picture.
    pub fn image(&self) -> &RgbaImage {
        &self.image
    }

    /// How many fragments each pixel of the last frame shaded, when it was drawn with
    /// [`RenderOptions::count_shading`] (`None` otherwise).
    pub fn shade_counts(&self) -> Option<ShadeCounts<'_>> {
        let fb = &self.framebuffer;
        self.last_frame.1.then_some(ShadeCounts {
            tiles: &self.shade_counts[..fb.tile_count()],
            tiles_x: fb.tiles_x,
            width: fb.width,
            height: fb.height,
        })
    }

    /// The last frame's depth buffer and, when it was drawn deferred, its G-buffer, read
    /// with `snap`, the snapshot it was drawn from.
    pub fn gbuffer<'a>(&'a self, snap: &'a Snapshot) -> GBufferView<'a> {
        let tiles = self.framebuffer.tile_count();
        GBufferView {
            framebuffer: &self.framebuffer,
            samples: if self.last_frame.0 {
                &self.gbuffers[..tiles]
            } else {
                &[]
            },
            snap,
        }
    }

    /// Draws a snapshot.
    pub fn render_snapshot(&mut self, snap: &Snapshot) -> Frame<'_> {
        let (width, height) = (snap.camera.width, snap.camera.height);
        let lighting = self.lighting_options(snap);
        let deferred = self.options.deferred;
        let counting = self.options.count_shading;
        self.last_frame = (deferred, counting);
        let shade_override = if deferred {
            Some(ShadeModel::Phong)
        } else {
            self.options.shade_override
        };
        // Pass 1 of the two-pass z-buffer algorithm: each shadowing light's depth map.
        let shadow_faces = self.shadow_pass.draw(
            snap,
            self.options.shadows,
            self.options.span_loop,
            self.options.reuse_shadow_maps,
        );
        let shadows = self.shadow_pass.maps();
        if self.buffers.len() < snap.shapes.len() {
            self.buffers
                .resize_with(snap.shapes.len(), ShapeBuffers::default);
        }
        // How each shape is drawn is decided once, before any stage runs.
        self.states.clear();
        self.states.extend(
            snap.shapes
                .iter()
                .map(|s| DrawState::for_shape(s, shade_override)),
        );
        let ctx = VertexContext {
            projection: snap.camera.projection,
            width,
            height,
            lighting,
            // One virtual unit is half the canvas width, in metres at 90 dpi.
            fog_unit: if self.options.fog_in_metres {
                width as f32 * 0.0254 / 90.0 / 2.0
            } else {
                1.0
            },
            shadows,
        };
        self.buffers[..snap.shapes.len()]
            .par_iter_mut()
            .zip(snap.shapes.par_iter().zip(self.states.par_iter()))
            .for_each(|(buf, (shape, state))| {
                process_shape(shape, state, &ctx, buf);
            });

        self.framebuffer.resize(width, height);
        let fb = &mut self.framebuffer;
        let tiles_x = fb.tiles_x;
        let buffers = &self.buffers[..snap.shapes.len()];
        let mut stats = FrameStats {
            shadow_faces: shadow_faces.total,
            shadow_faces_reused: shadow_faces.reused,
            ..FrameStats::default()
        };
        for (shape, buf) in snap.shapes.iter().zip(buffers) {
            stats.triangles_submitted += shape.mesh.triangles.len() as u64;
            stats.triangles_drawn += buf.tris.len() as u64;
        }
        self.bins.fill(buffers, &self.states, width, height);
        self.rows
            .resize_with(fb.tile_count(), || Vec::with_capacity(TILE));
        // One G-buffer a tile, sized only when deferred shading uses it: the forward path
        // passes over empty ones, and a warm frame allocates nothing either way.
        if self.gbuffers.len() < fb.tile_count() {
            self.gbuffers.resize_with(fb.tile_count(), Vec::new);
        }
        if deferred {
            for g in &mut self.gbuffers[..fb.tile_count()] {
                g.resize(TILE_PIXELS, GSample::EMPTY);
            }
        }
        // Likewise the shade counts, sized only when counted.
        if self.shade_counts.len() < fb.tile_count() {
            self.shade_counts.resize_with(fb.tile_count(), Vec::new);
        }
        if counting {
            for c in &mut self.shade_counts[..fb.tile_count()] {
                c.resize(TILE_PIXELS, 0);
            }
        }
        let clear = pack_rgba(
            snap.clear_color.x,
            snap.clear_color.y,
            snap.clear_color.z,
            1.0,
        );
        let input = RasterInput {
            shapes: &snap.shapes,
            buffers,
            states: &self.states,
            width,
            height,
            lighting,
            span_loop: self.options.span_loop,
            shadows,
        };
        let bins = &self.bins;
        let background = snap
            .background_image
            .as_deref()
            .map(|img| (img, img.layout(width, height)));
        fb.clear_color = clear;
        let tiles = fb.tile_count();
        let counts: (u64, u64) = fb
            .color
            .par_chunks_mut(TILE_PIXELS)
            .zip(fb.depth.par_chunks_mut(TILE_PIXELS))
            .zip(fb.drawn.par_iter_mut())
            .zip(self.rows.par_iter_mut())
            .zip(self.gbuffers[..tiles].par_iter_mut())
            .zip(self.shade_counts[..tiles].par_iter_mut())
            .enumerate()
            .map(
                |(t, (((((color, depth), drawn), rows), gbuffer), counts))| {
                    let mut counts = counting.then(move || {
                        counts.fill(0);
                        &mut counts[..]
                    });
                    let lists = bins.tile(t);
                    // A tile no triangle touches is only ever the clear colour: it is written
                    // straight into the image, without clearing its buffers.
                    *drawn = background.is_some() || lists.iter().any(|l| !l.is_empty());
                    if !*drawn {
                        return (0, 0);
                    }
                    let (x0, y0) = (((t % tiles_x) * TILE) as u32, ((t / tiles_x) * TILE) as u32);
                    match &background {
                        Some((img, layout)) => img.fill_tile(layout, color, (x0, y0), clear),
                        None => color.fill(clear),
                    }
                    depth.fill(1.0);
                    let mut max_depth = 1.0;
                    if !deferred {
                        let mut tile = TileTarget {
                            x0,
                            y0,
                            color,
                            depth,
                            rows,
                            pass: match counts {
                                Some(c) => TilePass::ForwardCounting(c),
                                None => TilePass::Forward,
                            },
                        };
                        let n = raster_tile(&input, &lists, &mut tile, &mut max_depth);
                        return (n, n);
                    }
                    let samples = gbuffer;
                    // Only the shape says whether a sample holds a surface of this frame.
                    samples.iter_mut().for_each(|g| g.shape = GSample::NONE);
                    // Deferred: the z pre-pass (where it applies) settles every pixel's depth,
                    // pass 1 fills the G-buffer with the visible surfaces, pass 2 shades it,
                    // then the BLENDED shapes are drawn forward over the result.
                    let prepass = TilePass::prepass_applies(&input, &lists).then(|| {
                        let mut tile = TileTarget {
                            x0,
                            y0,
                            color: &mut *color,
                            depth: &mut *depth,
                            rows: &mut *rows,
                            pass: TilePass::DepthPrepass,
                        };
                        raster_tile(&input, &lists, &mut tile, &mut max_depth)
                    });
                    let mut opaque = TileTarget {
                        x0,
                        y0,
                        color: &mut *color,
                        depth: &mut *depth,
                        rows: &mut *rows,
                        pass: TilePass::GBuffer {
                            samples: &mut samples[..],
                            stored: 0,
                            counts: counts.as_deref_mut(),
                        },
                    };
                    let drawn_gbuffer = raster_tile(&input, &lists, &mut opaque, &mut max_depth);
                    // The pre-pass counted the fragments passing the depth test as forward does;
                    // after it, the G-buffer pass meets only the nearest ones.
                    let drawn_opaque = prepass.unwrap_or(drawn_gbuffer);
                    let stored = match opaque.pass {
                        TilePass::GBuffer { stored, .. } => stored,
                        _ => 0,
                    };
                    let resolved = shade_tile(&input, samples, color);
                    if let Some(c) = counts.as_deref_mut() {
                        // Pass 2 shaded each pixel that still holds a surface once.
                        for (c, g) in c.iter_mut().zip(samples.iter()) {
                            *c += u32::from(g.holds_surface());
                        }
                    }
                    let mut blended = TileTarget {
                        x0,
                        y0,
                        color,
                        depth,
                        rows,
                        pass: TilePass::Blended(counts),
                    };
                    let drawn_blended = raster_tile(&input, &lists, &mut blended, &mut max_depth);
                    (
                        drawn_opaque + drawn_blended,
                        drawn_gbuffer - stored + resolved + drawn_blended,
                    )
                },
            )
            .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
        (stats.fragments, stats.fragments_shaded) = counts;
        fb.write_image(&mut self.image);
        let mut warnings = snap.warnings.clone();
        warnings.extend_from_slice(self.shadow_pass.warnings());
        Frame {
            image: &self.image,
            warnings,
            stats,
        }
    }
}
