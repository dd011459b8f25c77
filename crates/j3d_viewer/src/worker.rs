//! Rendering off the interface thread. The viewer sends the worker a [`Job`] (which example,
//! at what size and time, with which renderer switches) and keeps drawing its interface; the
//! worker builds the example's universe once, renders, and sends the picture back (with the
//! universe itself the first time, so that the interface can navigate and edit it through
//! the API). While it is busy, newer jobs replace older waiting ones, so the picture follows
//! the slider instead of lagging behind it.

use crate::probe_view::{ProbeResult, arrows};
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
    /// Draw the radiosity solution in the halves it names.
    pub radiosity: Option<crate::radiosity_view::RadiosityView>,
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
        None => vec![(job.options, job.ray_trace, 0, job.width, 0)],
        Some(right) => {
            let left = (job.width / 2).max(1);
            vec![
                (job.options, job.ray_trace, 0, left, 0),
                (
                    right,
                    job.split_ray_trace,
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
    let snap = renderer.snapshot(
        universe.get_locale(),
        universe.get_viewer().get_view(),
        job.width,
        job.height,
    );
    warnings.extend(snap.warnings.iter().cloned());
    for (options, ray_trace, x0, width, half) in halves {
        renderer.options = options;
        // The columns of the whole picture this half shows.
        let from = (job.width - width) / 2;
        let traced;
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
                let frame = tracer
                    .trace(&snap, &Progress::default())
                    .map_err(|e| e.to_string())?;
                warnings.extend(frame.warnings.into_iter().skip(snap.warnings.len()));
                traced = frame.image;
                &traced
            }
            (None, None) => renderer.render_snapshot(&snap).image,
        };
        let part = image::imageops::crop_imm(whole, from, 0, width, job.height);
        image::imageops::replace(&mut image, &*part, x0 as i64, 0);
        // The probe explains the rasterizer's pixels (a ray tree probe is not there yet).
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
        warnings,
    })
}
