//! Rendering off the interface thread. The viewer sends the worker a [`Job`] (which example,
//! at what size and time, with which renderer switches) and keeps drawing its interface; the
//! worker builds the example's universe once, renders, and sends the picture back (with the
//! universe itself the first time, so that the interface can navigate and edit it through
//! the API). While it is busy, newer jobs replace older waiting ones, so the picture follows
//! the slider instead of lagging behind it.

use crate::gbuffer_view::FrameView;
use crate::probe_view::{ProbeResult, arrows};
use crate::shadow_view::ShadowInset;
use crate::source::Source;
use j3d_raytrace::{Progress, RayTraceOptions, RayTracer};
use j3d_render::{RenderOptions, Renderer};
use j3d_utils::universe::SimpleUniverse;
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
    /// The shadow map of [`Job::shadow_light`] (from the rasterized half that shows it).
    pub shadow: Option<ShadowInset>,
    /// What went wrong without stopping the frame: behaviours that could not write their
    /// target, a graph cut short at the depth limit or a Link cycle.
    pub warnings: Vec<String>,
}

/// The background renderer.
pub struct RenderWorker {
    jobs: Sender<Job>,
    frames: Receiver<Result<Rendered, String>>,
    busy: bool,
    waiting: Option<Job>,
}

impl RenderWorker {
    /// Starts the worker thread; `wake` is called after every picture (the viewer passes
    /// `request_repaint`, so a finished picture shows at once).
    pub fn spawn(wake: impl Fn() + Send + 'static) -> RenderWorker {
        let (jobs, job_rx) = channel::<Job>();
        let (frame_tx, frames) = channel();
        std::thread::Builder::new()
            .name("j3d-render".into())
            .spawn(move || {
                let mut scene: Option<(Source, SimpleUniverse)> = None;
                // The last source that could not be built, and why: a broken scene file is
                // read once per version, not once per frame.
                let mut failed: Option<(Source, String)> = None;
                let mut renderer = Renderer::default();
                while let Ok(job) = job_rx.recv() {
                    let result = match &failed {
                        Some((source, e)) if *source == job.source => Err(e.clone()),
                        _ => render(&mut scene, &mut renderer, job.clone()),
                    };
                    if let Err(e) = &result
                        && scene.as_ref().is_none_or(|(s, _)| *s != job.source)
                    {
                        failed = Some((job.source.clone(), e.clone()));
                    }
                    if frame_tx.send(result).is_err() {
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
        }
    }

    /// Asks for a picture. If the worker is busy the job waits, replacing any job that was
    /// already waiting.
    pub fn submit(&mut self, job: Job) {
        if self.busy {
            self.waiting = Some(job);
        } else {
            self.busy = self.jobs.send(job).is_ok();
        }
    }

    /// Whether a job is being rendered or waiting.
    pub fn is_busy(&self) -> bool {
        self.busy || self.waiting.is_some()
    }

    /// The newest finished picture, if one arrived, and starts the waiting job.
    pub fn poll(&mut self) -> Option<Result<Rendered, String>> {
        let mut newest = None;
        while let Ok(frame) = self.frames.try_recv() {
            self.busy = false;
            newest = Some(frame);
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
    renderer: &mut Renderer,
    job: Job,
) -> Result<Rendered, String> {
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
        None => vec![(job.options, job.ray_trace, job.views[0], 0, job.width)],
        Some(right) => {
            let left = (job.width / 2).max(1);
            vec![
                (job.options, job.ray_trace, job.views[0], 0, left),
                (
                    right,
                    job.split_ray_trace,
                    job.views[1],
                    left,
                    (job.width - left).max(1),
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
    for (options, ray_trace, view, x0, width) in halves {
        renderer.options = options;
        let (traced, viewed);
        let whole = match ray_trace {
            Some(o) => {
                let tracer = RayTracer::new(o).map_err(|e| e.to_string())?;
                let frame = tracer
                    .trace(&snap, &Progress::default())
                    .map_err(|e| e.to_string())?;
                warnings.extend(frame.warnings.into_iter().skip(snap.warnings.len()));
                traced = frame.image;
                &traced
            }
            None => {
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
        // The columns of the whole picture this half shows.
        let from = (job.width - width) / 2;
        let half = image::imageops::crop_imm(whole, from, 0, width, job.height);
        image::imageops::replace(&mut image, &*half, x0 as i64, 0);
        if shadow.is_none()
            && ray_trace.is_none()
            && let Some(light) = job.shadow_light
        {
            shadow = crate::shadow_view::inset(renderer.shadow_maps(), &snap, light)
                .map(|s| s.shifted(x0 as f32 - from as f32));
        }
        // The probe explains the rasterizer's pixels (a ray tree probe is not there yet).
        if let Some([x, y]) = job.probe
            && ray_trace.is_none()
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
            probe = Some(result.shifted(x0 as i32 - from as i32));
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
        shadow,
        warnings,
    })
}
