//! Rendering off the interface thread. The viewer sends the worker a [`Job`] (which example,
//! at what size and time, with which renderer switches) and keeps drawing its interface; the
//! worker builds the example's universe once, renders, and sends the picture back (with the
//! universe itself the first time, so that the interface can navigate and edit it through
//! the API). While it is busy, newer jobs replace older waiting ones, so the picture follows
//! the slider instead of lagging behind it. A ray-traced picture comes tile by tile
//! ([`crate::progressive`]), and a newer job cancels the trace in flight.

use crate::gbuffer_view::FrameView;
use crate::probe_view::{ProbeResult, arrows};
use crate::progressive::{TileUpdate, Tracing};
use crate::ray_tree_view::RayTreeResult;
use crate::shadow_view::ShadowInset;
use crate::source::Source;
use j3d_raytrace::{BvhCache, Progress, RayTraceError, RayTraceOptions, RayTracer, TraceScene};
use j3d_render::{RenderOptions, Renderer};
use j3d_utils::universe::SimpleUniverse;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::time::Instant;

/// One picture to render.
#[derive(Clone, Debug)]
pub struct Job {
    /// The example or scene file.
    pub source: Source,
    /// Canvas width in pixels.
    pub width: u32,
    /// Canvas height in pixels.
    pub height: u32,
    /// Screen pixels per picture pixel along each axis: 1, or more where the canvas is
    /// larger than the largest texture the display takes (the picture is drawn enlarged).
    pub scale: u32,
    /// Animation time in milliseconds.
    pub time_ms: f64,
    /// Renderer switches (shading override, specular model, …).
    pub options: RenderOptions,
    /// Split the canvas: the right half is drawn with these switches.
    pub split: Option<RenderOptions>,
    /// Ray trace the picture (or its left half) with these options instead of rasterizing.
    pub ray_trace: Option<RayTraceOptions>,
    /// Ray trace the right half of a split canvas with these options.
    pub split_ray_trace: Option<RayTraceOptions>,
    /// Counts the interface's changes to the scene (navigation, edits): a new revision
    /// asks for a new picture of the same example.
    pub revision: u64,
    /// The pixel to explain, if any.
    pub probe: Option<[u32; 2]>,
    /// Draw the radiosity solution in the halves it names.
    pub radiosity: Option<crate::radiosity_view::RadiosityView>,
    /// What the canvas (or its left half) and the right half show instead of the picture.
    pub views: [FrameView; 2],
    /// The light (object id) whose shadow map to send with the picture.
    pub shadow_light: Option<usize>,
}

impl PartialEq for Job {
    fn eq(&self, other: &Job) -> bool {
        self.source == other.source
            && (self.width, self.height, self.scale) == (other.width, other.height, other.scale)
            && self.time_ms == other.time_ms
            && self.options == other.options
            && self.split == other.split
            && self.ray_trace == other.ray_trace
            && self.split_ray_trace == other.split_ray_trace
            && self.revision == other.revision
            && self.probe == other.probe
            && self.radiosity == other.radiosity
            && self.views == other.views
            && self.shadow_light == other.shadow_light
    }
}

/// A finished picture.
pub struct Rendered {
    /// The job it answers.
    pub job: Job,
    /// The picture, RGBA, top row first.
    pub image: image::RgbaImage,
    /// How long the renderer took, in milliseconds.
    pub render_ms: f64,
    /// The title of the example or scene, sent with its first picture.
    pub title: Option<String>,
    /// The example's universe, sent with its first picture. Its capabilities are unlocked
    /// ([`j3d_core::inspect`]) so that the interface can edit it while it is shown.
    pub universe: Option<SimpleUniverse>,
    /// The explanation of the probed pixel.
    pub probe: Option<ProbeResult>,
    /// The ray tree of the probed pixel, when it lies in a ray-traced picture.
    pub ray_tree: Option<RayTreeResult>,
    /// The shadow map of [`Job::shadow_light`] (from the rasterized half that shows it).
    pub shadow: Option<ShadowInset>,
    /// What went wrong without stopping the frame: behaviours that could not write their
    /// target, a graph cut short at the depth limit or a Link cycle.
    pub warnings: Vec<String>,
}

/// What the worker thread sends back.
enum Message {
    /// A finished picture, or why there is none.
    Done(Box<Result<Rendered, String>>),
    /// The job was cancelled: no picture.
    Cancelled,
    /// A tile of a ray-traced picture in progress.
    Tile(TileUpdate),
}

/// Why a job ended without a picture.
enum Stop {
    /// A newer job cancelled it.
    Cancelled,
    /// It failed.
    Failed(String),
}

impl From<String> for Stop {
    fn from(e: String) -> Stop {
        Stop::Failed(e)
    }
}

/// The background renderer.
pub struct RenderWorker {
    jobs: Sender<(Job, u64, Arc<Progress>)>,
    frames: Receiver<Message>,
    busy: bool,
    waiting: Option<Job>,
    /// The job being rendered: its number and its trace's counters.
    current: Option<(u64, Tracing)>,
    /// The number of the last job sent.
    serial: u64,
    /// Tiles of the current job that arrived since they were last taken.
    tiles: Vec<TileUpdate>,
}

impl RenderWorker {
    /// Starts the worker thread; `wake` is called after every picture and every tile (the
    /// viewer passes `request_repaint`, so a finished picture shows at once).
    pub fn spawn(wake: impl Fn() + Send + Sync + 'static) -> RenderWorker {
        let (jobs, job_rx) = channel::<(Job, u64, Arc<Progress>)>();
        let (frame_tx, frames) = channel();
        std::thread::Builder::new()
            .name("j3d-render".into())
            .spawn(move || {
                let mut scene: Option<(Source, SimpleUniverse)> = None;
                // The last source that could not be built, and why: a broken scene file is
                // read once per version, not once per frame.
                let mut failed: Option<(Source, String)> = None;
                let mut renderer = Renderer::default();
                // The ray tracer's per-shape BVHs, kept while the shapes' geometry is the same.
                let mut bvhs = BvhCache::default();
                while let Ok((job, serial, progress)) = job_rx.recv() {
                    let tile = |t: TileUpdate| {
                        if frame_tx.send(Message::Tile(t)).is_ok() {
                            wake();
                        }
                    };
                    let result = match &failed {
                        Some((source, e)) if *source == job.source => Err(Stop::Failed(e.clone())),
                        _ => render(
                            &mut scene,
                            (&mut renderer, &mut bvhs),
                            job.clone(),
                            serial,
                            &progress,
                            &tile,
                        ),
                    };
                    if let Err(Stop::Failed(e)) = &result
                        && scene.as_ref().is_none_or(|(s, _)| *s != job.source)
                    {
                        failed = Some((job.source.clone(), e.clone()));
                    }
                    let message = match result {
                        Ok(r) => Message::Done(Box::new(Ok(r))),
                        Err(Stop::Failed(e)) => Message::Done(Box::new(Err(e))),
                        Err(Stop::Cancelled) => Message::Cancelled,
                    };
                    if frame_tx.send(message).is_err() {
                        break;
                    }
                    wake();
                }
            })
            .expect("the render thread starts");
        RenderWorker {
            jobs,
            frames,
            busy: false,
            waiting: None,
            current: None,
            serial: 0,
            tiles: Vec::new(),
        }
    }

    /// Asks for a picture. If the worker is busy the job waits, replacing any job that was
    /// already waiting, and the trace in flight is cancelled.
    pub fn submit(&mut self, job: Job) {
        if self.busy {
            self.waiting = Some(job);
            if let Some((_, t)) = &self.current {
                t.progress.cancel();
            }
        } else {
            self.serial += 1;
            let progress = Arc::new(Progress::default());
            self.busy = self.jobs.send((job, self.serial, progress.clone())).is_ok();
            let tracing = Tracing {
                progress,
                started: Instant::now(),
            };
            self.current = self.busy.then_some((self.serial, tracing));
            self.tiles.clear();
        }
    }

    /// Whether a job is being rendered or waiting.
    pub fn is_busy(&self) -> bool {
        self.busy || self.waiting.is_some()
    }

    /// The ray trace in flight, if the current job traces and has not been cancelled.
    pub fn tracing(&self) -> Option<&Tracing> {
        self.current
            .as_ref()
            .map(|(_, t)| t)
            .filter(|t| !t.progress.is_cancelled() && t.progress.tiles().1 > 0)
    }

    /// The tiles of the current job's ray-traced picture that arrived since the last call
    /// (call [`RenderWorker::poll`] first; the last tiles of a job may come with its
    /// picture).
    pub fn take_tiles(&mut self) -> Vec<TileUpdate> {
        std::mem::take(&mut self.tiles)
    }

    /// The newest finished picture, if one arrived, and starts the waiting job. A cancelled
    /// job sends no picture, and its tiles are dropped.
    pub fn poll(&mut self) -> Option<Result<Rendered, String>> {
        let mut newest = None;
        while let Ok(message) = self.frames.try_recv() {
            match message {
                Message::Tile(t) => {
                    let live = self
                        .current
                        .as_ref()
                        .is_some_and(|(n, p)| *n == t.serial && !p.progress.is_cancelled());
                    if live {
                        self.tiles.push(t);
                    }
                }
                Message::Cancelled => {
                    self.busy = false;
                    self.current = None;
                }
                Message::Done(frame) => {
                    self.busy = false;
                    self.current = None;
                    newest = Some(*frame);
                }
            }
        }
        if !self.busy
            && let Some(job) = self.waiting.take()
        {
            self.submit(job);
        }
        newest
    }
}

/// Renders `job`, building the example's universe when it changes.
fn render(
    scene: &mut Option<(Source, SimpleUniverse)>,
    (renderer, bvhs): (&mut Renderer, &mut BvhCache),
    job: Job,
    serial: u64,
    progress: &Progress,
    tile: &(dyn Fn(TileUpdate) + Sync),
) -> Result<Rendered, Stop> {
    let mut built = None;
    if scene
        .as_ref()
        .is_none_or(|(source, _)| *source != job.source)
    {
        let (universe, title) = job.source.build()?;
        for root in universe.get_locale().roots() {
            j3d_core::inspect::unlock_capabilities(&root);
        }
        built = Some((universe.clone(), title));
        *scene = Some((job.source.clone(), universe));
    }
    let (_, universe) = scene.as_ref().expect("built above");
    j3d_render::check_size(job.width, job.height).map_err(|e| e.to_string())?;
    // One half per setting: (options, first column, width). Each half is the middle of a
    // picture of the whole canvas, so that it keeps the scale of the single view.
    let halves = match job.split {
        None => vec![(job.options, job.ray_trace, job.views[0], 0, job.width, 0)],
        Some(right) => {
            let left = (job.width / 2).max(1);
            vec![
                (job.options, job.ray_trace, job.views[0], 0, left, 0),
                (
                    right,
                    job.split_ray_trace,
                    job.views[1],
                    left,
                    (job.width - left).max(1),
                    1,
                ),
            ]
        }
    };
    let start = Instant::now();
    // The behaviours animate the graph once for this time; both halves draw that state.
    let behavior_errors = j3d_core::run_behaviors(
        universe.get_locale(),
        universe.get_viewer().get_view(),
        job.time_ms,
    );
    let mut warnings: Vec<String> = behavior_errors.iter().map(|e| e.to_string()).collect();
    let mut image = image::RgbaImage::new(job.width, job.height);
    let mut probe = None;
    let mut shadow = None;
    let snap = renderer.snapshot(
        universe.get_locale(),
        universe.get_viewer().get_view(),
        job.width,
        job.height,
    );
    warnings.extend(snap.warnings.iter().cloned());
    let mut ray_tree = None;
    // Built once for both halves, and only if one ray traces.
    let mut trace_scene = None;
    for (options, ray_trace, view, x0, width, half) in halves {
        renderer.options = options;
        // The columns of the whole picture this half shows.
        let from = (job.width - width) / 2;
        let dx = x0 as i32 - from as i32;
        let (traced, viewed);
        let radiosity = job
            .radiosity
            .as_ref()
            .filter(|r| r.halves[half])
            .and_then(|r| {
                let at = job
                    .probe
                    .filter(|[x, _]| (x0..x0 + width).contains(x))
                    .map(|[x, y]| [x - x0 + from, y]);
                r.draw(&snap, renderer, at)
            });
        let whole = match (ray_trace, radiosity) {
            (_, Some(drawn)) => {
                warnings.extend(drawn.warnings);
                traced = drawn.image;
                &traced
            }
            (Some(o), None) => {
                let tracer = RayTracer::new(o).map_err(|e| e.to_string())?;
                let scene: &TraceScene =
                    trace_scene.get_or_insert_with(|| TraceScene::with_cache(&snap, bvhs));
                let canvas = [job.width, job.height];
                // Each finished tile, cut to the columns of this half, in canvas pixels.
                let on_tile = |t: j3d_raytrace::Tile| {
                    let (a, b) = (t.x.max(from), (t.x + t.width).min(from + width));
                    if a >= b {
                        return;
                    }
                    let pixels = t
                        .pixels
                        .chunks(t.width as usize)
                        .flat_map(|row| &row[(a - t.x) as usize..(b - t.x) as usize])
                        .copied()
                        .collect();
                    tile(TileUpdate {
                        serial,
                        canvas,
                        x: a.saturating_add_signed(dx),
                        y: t.y,
                        width: b - a,
                        pixels,
                    });
                };
                let frame = tracer
                    .trace_scene(scene, progress, on_tile)
                    .map_err(|e| match e {
                        RayTraceError::Cancelled => Stop::Cancelled,
                        e => Stop::Failed(e.to_string()),
                    })?;
                warnings.extend(frame.warnings.into_iter().skip(snap.warnings.len()));
                if let Some([x, y]) = job.probe
                    && (x0..x0 + width).contains(&x)
                    && let Some(tree) = tracer.probe(scene, x - x0 + from, y)
                {
                    let [r, g, b, _] = frame.image.get_pixel(x - x0 + from, y).0;
                    ray_tree = Some(RayTreeResult::new(
                        tree,
                        scene,
                        dx,
                        [x0, x0 + width],
                        [r, g, b],
                    ));
                }
                traced = frame.image;
                &traced
            }
            (None, None) => {
                renderer.render_snapshot(&snap);
                match crate::gbuffer_view::image(renderer, &snap, view) {
                    Some(v) => {
                        viewed = v;
                        &viewed
                    }
                    None => renderer.image(),
                }
            }
        };
        let part = image::imageops::crop_imm(whole, from, 0, width, job.height);
        image::imageops::replace(&mut image, &*part, x0 as i64, 0);
        if shadow.is_none()
            && ray_trace.is_none()
            && let Some(light) = job.shadow_light
        {
            shadow = crate::shadow_view::inset(renderer.shadow_maps(), &snap, light)
                .map(|s| s.shifted(x0 as f32 - from as f32));
        }
        // The rasterizer's pixels are explained by its own probe.
        if let Some([x, y]) = job.probe
            && ray_trace.is_none()
            && job.radiosity.as_ref().is_none_or(|r| !r.halves[half])
            && (x0..x0 + width).contains(&x)
            && let Some(p) = renderer.probe(&snap, x - x0 + from, y)
        {
            let arrows = arrows(&p, &snap.camera, options.specular);
            let specular = options.specular;
            let shape_id = snap.shapes.get(p.shape).map(|s| s.node.object_id());
            let result = ProbeResult {
                probe: p,
                arrows,
                specular,
                shape_id,
            };
            probe = Some(result.shifted(dx));
        }
    }
    let render_ms = start.elapsed().as_secs_f64() * 1e3;
    Ok(Rendered {
        job,
        image,
        render_ms,
        title: built.as_ref().map(|b| b.1.clone()),
        universe: built.map(|b| b.0),
        probe,
        ray_tree,
        shadow,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::progressive::Progressive;
    use std::time::Duration;

    /// A job for RayTracingExample at `width × height`, ray traced with `samples`.
    fn traced(width: u32, height: u32, samples: u32, probe: Option<[u32; 2]>) -> Job {
        Job {
            source: Source::find("ray_tracing_example").unwrap(),
            width,
            height,
            scale: 1,
            time_ms: 0.0,
            options: RenderOptions::default(),
            split: None,
            ray_trace: Some(RayTraceOptions {
                samples,
                ..RayTraceOptions::default()
            }),
            split_ray_trace: None,
            revision: 0,
            probe,
            radiosity: None,
            views: [FrameView::Picture; 2],
            shadow_light: None,
        }
    }

    /// Polls until a picture arrives, keeping the tiles that came before it.
    fn wait(w: &mut RenderWorker) -> (Result<Rendered, String>, Vec<TileUpdate>) {
        let mut tiles = Vec::new();
        loop {
            let frame = w.poll();
            tiles.extend(w.take_tiles());
            if let Some(f) = frame {
                return (f, tiles);
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }

    /// The ray tracer's own picture of the job's scene.
    fn direct(job: &Job) -> image::RgbaImage {
        let (u, _) = job.source.build().unwrap();
        RayTracer::new(job.ray_trace.unwrap())
            .unwrap()
            .render(
                u.get_locale(),
                u.get_viewer().get_view(),
                (job.width, job.height),
                job.time_ms,
                &Progress::default(),
            )
            .unwrap()
            .image
    }

    /// A new job while a slow trace runs cancels it: the trace stops with tiles left
    /// undone, its picture never arrives, and the new job's picture does.
    #[test]
    fn a_newer_job_cancels_the_trace_in_flight() {
        let mut w = RenderWorker::spawn(|| {});
        w.submit(traced(640, 480, 6, None));
        let progress = w.current.as_ref().unwrap().1.progress.clone();
        while progress.tiles().0 < 2 {
            w.poll();
            std::thread::sleep(Duration::from_millis(1));
        }
        let quick = traced(48, 36, 1, None);
        w.submit(quick.clone());
        assert!(progress.is_cancelled());
        let (frame, _) = wait(&mut w);
        let r = frame.unwrap();
        assert_eq!(r.job, quick, "the cancelled job's picture arrived");
        let (done, total) = progress.tiles();
        assert!(
            done < total,
            "the cancelled trace finished all {total} tiles"
        );
        assert_eq!(r.image, direct(&quick));
        assert!(w.poll().is_none() && !w.is_busy());
    }

    /// The tiles sent while tracing paint exactly the finished picture, and the samples
    /// control reaches the tracer (2×2 samples give the tracer's 2×2 picture, not the
    /// 1-sample one).
    #[test]
    fn the_tiles_add_up_to_the_picture_and_samples_reach_the_tracer() {
        let mut w = RenderWorker::spawn(|| {});
        let job = traced(70, 50, 2, None);
        w.submit(job.clone());
        let (frame, tiles) = wait(&mut w);
        let r = frame.unwrap();
        assert_eq!(tiles.len(), 5 * 4);
        let mut painted = Progressive::default();
        assert_eq!(painted.paint(None, tiles), Some(&r.image));
        assert_eq!(r.image, direct(&job));
        assert_ne!(r.image, direct(&traced(70, 50, 1, None)));
    }

    /// A probe in a ray-traced picture comes back as the pixel's ray tree, which adds up
    /// to the drawn pixel, with the rays drawn from hit to hit.
    #[test]
    fn a_probe_of_a_ray_traced_picture_is_its_ray_tree() {
        let mut w = RenderWorker::spawn(|| {});
        // On the mirror sphere (left): reflected rays and shadow rays to draw.
        let job = traced(120, 90, 1, Some([38, 45]));
        w.submit(job);
        let r = wait(&mut w).0.unwrap();
        assert!(r.probe.is_none());
        let tree = r.ray_tree.expect("a ray tree");
        let [x, y] = tree.pixel;
        let [pr, pg, pb, _] = r.image.get_pixel(x, y).0;
        assert_eq!(tree.drawn, [pr, pg, pb]);
        assert_eq!(tree.tree.rgb8(), tree.drawn);
        assert!(tree.tree.nodes.len() > 1, "{:?}", tree.tree.nodes);
        assert!(!tree.segments.is_empty());
    }
}
