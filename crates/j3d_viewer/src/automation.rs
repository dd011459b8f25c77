//! The command-line runs that drive the window by themselves and then close it:
//! `--screenshot` (save the window once the first picture shows) and `--measure-fps` (play
//! for a while, then print the frames per second and the median render time). The other
//! start-up options (`--probe`, `--tool`, `--split`) only set the first state of the window.
//!
//! A run that cannot finish (the scene does not load or render, the screenshot cannot be
//! written, the window closes first) closes the window at once and leaves its error in the
//! [`Outcome`], which [`crate::run`] returns after the window is gone.

use crate::canvas::Canvas;
use crate::playback::Playback;
use eframe::egui;
use j3d_output::PictureFile;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Frames counted by a `--measure-fps` run.
struct FpsMeasure {
    seconds: f64,
    start: Option<Instant>,
    render_ms: Vec<f64>,
    frames: usize,
}

/// A `--screenshot` run: where to save it, and how far it got.
struct Screenshot {
    file: PictureFile,
    /// Whether the window was asked for its picture.
    requested: bool,
    /// The result of saving it, written by the screenshot callback.
    done: Arc<Mutex<Option<Result<(), String>>>>,
}

/// How the command-line runs ended, still readable once the window (and the viewer with
/// it) is gone: `Ok` when every run asked for finished (or none was asked for), otherwise
/// why one did not.
#[derive(Clone, Debug)]
pub struct Outcome(Arc<Mutex<Result<(), String>>>);

impl Outcome {
    /// `Ok`, or why a run did not finish.
    pub fn result(&self) -> Result<(), String> {
        self.0.lock().expect("not poisoned").clone()
    }

    fn set(&self, result: Result<(), String>) {
        *self.0.lock().expect("not poisoned") = result;
    }
}

/// The runs asked for on the command line (none in an ordinary session).
pub struct Automation {
    screenshot: Option<Screenshot>,
    measure: Option<FpsMeasure>,
    outcome: Outcome,
}

impl Automation {
    /// Saves a screenshot to `screenshot`, or measures the frame rate for `measure_fps`
    /// seconds, if asked.
    pub fn new(screenshot: Option<PictureFile>, measure_fps: Option<f64>) -> Automation {
        let mut automation = Automation {
            screenshot: screenshot.map(|file| Screenshot {
                file,
                requested: false,
                done: Arc::default(),
            }),
            measure: measure_fps.map(|seconds| FpsMeasure {
                seconds,
                start: None,
                render_ms: Vec::new(),
                frames: 0,
            }),
            outcome: Outcome(Arc::new(Mutex::new(Ok(())))),
        };
        automation.pending();
        automation
    }

    /// How the runs ended (so far: a run still going says the window closed before it
    /// finished).
    pub fn outcome(&self) -> Outcome {
        self.outcome.clone()
    }

    /// Puts what is still to do in the outcome; once nothing is, `Ok` and the window
    /// closes. Returns whether a run is still going.
    fn pending(&mut self) -> bool {
        let waiting = match (&self.screenshot, &self.measure) {
            (None, None) => {
                self.outcome.set(Ok(()));
                return false;
            }
            (Some(s), _) => format!(
                "the window closed before the screenshot {} was saved",
                s.file.path().display()
            ),
            (None, Some(_)) => "the window closed before the frame rate was measured".into(),
        };
        self.outcome.set(Err(waiting));
        true
    }

    /// Ends every run with `error` (the scene did not load or render, the screenshot could
    /// not be written) and closes the window; nothing happens in an ordinary session.
    pub fn fail(&mut self, ctx: &egui::Context, error: &str) {
        if self.screenshot.is_none() && self.measure.is_none() {
            return;
        }
        self.screenshot = None;
        self.measure = None;
        self.outcome.set(Err(error.to_string()));
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
    }

    /// Closes the window once the last run finished.
    fn finished(&mut self, ctx: &egui::Context) {
        if !self.pending() {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }

    /// Whether a screenshot is to be taken (it shows the example at t = 0, paused).
    pub fn takes_screenshot(&self) -> bool {
        self.screenshot.is_some()
    }

    /// Counts a picture that arrived, rendered in `render_ms`.
    pub fn count(&mut self, render_ms: f64) {
        if let Some(m) = &mut self.measure
            && m.start.is_some()
        {
            m.frames += 1;
            m.render_ms.push(render_ms);
        }
    }

    /// One frame of the runs: the screenshot (once `ready`: not while a radiosity solve
    /// that the picture is to show is still shooting), then the measurement; `id` names the
    /// example in what they print.
    pub fn step(
        &mut self,
        ctx: &egui::Context,
        canvas: &Canvas,
        playback: &mut Playback,
        (id, ready): (&str, bool),
    ) {
        if ready {
            self.screenshot_step(ctx, canvas);
        } else if self.screenshot.is_some() {
            ctx.request_repaint_after(Duration::from_millis(50));
        }
        self.measure_step(ctx, canvas, playback, id);
    }

    /// The `--measure-fps` run: counts the pictures shown while playing, then reports and
    /// closes.
    fn measure_step(
        &mut self,
        ctx: &egui::Context,
        canvas: &Canvas,
        playback: &mut Playback,
        id: &str,
    ) {
        let Some(m) = &mut self.measure else {
            return;
        };
        let Some(start) = m.start else {
            // Start counting once the first picture is on screen.
            if canvas.has_texture() {
                m.start = Some(Instant::now());
                playback.play();
            }
            return;
        };
        let elapsed = start.elapsed().as_secs_f64();
        if elapsed < m.seconds {
            return;
        }
        m.render_ms.sort_by(f64::total_cmp);
        let median = m
            .render_ms
            .get(m.render_ms.len() / 2)
            .copied()
            .unwrap_or(0.0);
        let (w, h) = canvas
            .shown()
            .map_or((0, 0), |s| (s.job.width, s.job.height));
        println!(
            "measure {id}: {} pictures in {elapsed:.2} s = {:.1} fps at {w}×{h}, render median {median:.1} ms",
            m.frames,
            m.frames as f64 / elapsed
        );
        self.measure = None;
        self.finished(ctx);
    }

    /// The `--screenshot` run: once the current picture shows, capture the window, save it
    /// and close.
    fn screenshot_step(&mut self, ctx: &egui::Context, canvas: &Canvas) {
        let Some(shot) = &mut self.screenshot else {
            return;
        };
        let done = shot.done.lock().expect("not poisoned").take();
        if let Some(result) = done {
            let path = shot.file.path().display();
            match (result, canvas.rect(), canvas.shown()) {
                (Ok(()), Some(r), Some(s)) => println!(
                    "screenshot {path}: canvas at {} {} size {} {} time {} (rendered in {:.1} ms)",
                    r.min.x.round(),
                    r.min.y.round(),
                    s.job.width,
                    s.job.height,
                    s.job.time_ms,
                    s.render_ms
                ),
                (Ok(()), _, _) => println!("screenshot {path}"),
                (Err(e), _, _) => {
                    self.fail(ctx, &e);
                    return;
                }
            }
            self.screenshot = None;
            self.finished(ctx);
            return;
        }
        if !shot.requested && canvas.is_current() && canvas.has_texture() {
            shot.requested = true;
            let done = shot.done.clone();
            let wake = ctx.clone();
            let file = shot.file.clone();
            ctx.request_screenshot(move |image| {
                let [w, h] = image.size;
                let result =
                    image::RgbaImage::from_raw(w as u32, h as u32, image.as_raw().to_vec())
                        .ok_or_else(|| "the screenshot has the wrong size".to_string())
                        .and_then(|img| {
                            file.write(&image::DynamicImage::ImageRgba8(img))
                                .map_err(|e| e.to_string())
                        });
                *done.lock().expect("not poisoned") = Some(result);
                wake.request_repaint();
            });
        }
        ctx.request_repaint_after(Duration::from_millis(50));
    }
}
