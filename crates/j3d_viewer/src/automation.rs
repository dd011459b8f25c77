//! The command-line runs that drive the window by themselves and then close it:
//! `--screenshot` (save the window once the first picture shows) and `--measure-fps` (play
//! for a while, then print the frames per second and the median render time). The other
//! start-up options (`--probe`, `--tool`, `--split`) only set the first state of the window.

use crate::canvas::Canvas;
use crate::playback::Playback;
use eframe::egui;
use std::path::PathBuf;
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
    path: PathBuf,
    /// Whether the window was asked for its picture.
    requested: bool,
    /// The result of saving it, written by the screenshot callback.
    done: Arc<Mutex<Option<Result<(), String>>>>,
}

/// The runs asked for on the command line (none in an ordinary session).
pub struct Automation {
    screenshot: Option<Screenshot>,
    measure: Option<FpsMeasure>,
}

impl Automation {
    /// Saves a screenshot to `screenshot`, or measures the frame rate for `measure_fps`
    /// seconds, if asked.
    pub fn new(screenshot: Option<PathBuf>, measure_fps: Option<f64>) -> Automation {
        Automation {
            screenshot: screenshot.map(|path| Screenshot {
                path,
                requested: false,
                done: Arc::default(),
            }),
            measure: measure_fps.map(|seconds| FpsMeasure {
                seconds,
                start: None,
                render_ms: Vec::new(),
                frames: 0,
            }),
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

    /// One frame of the runs: the screenshot, then the measurement; `id` names the example
    /// in what they print.
    pub fn step(
        &mut self,
        ctx: &egui::Context,
        canvas: &Canvas,
        playback: &mut Playback,
        id: &str,
    ) {
        self.screenshot_step(ctx, canvas);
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
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
    }

    /// The `--screenshot` run: once the current picture shows, capture the window, save it
    /// and close.
    fn screenshot_step(&mut self, ctx: &egui::Context, canvas: &Canvas) {
        let Some(shot) = &mut self.screenshot else {
            return;
        };
        let path = shot.path.clone();
        if let Some(result) = shot.done.lock().expect("not poisoned").take() {
            match (result, canvas.rect(), canvas.shown()) {
                (Ok(()), Some(r), Some(s)) => println!(
                    "screenshot {}: canvas at {} {} size {} {} time {} (rendered in {:.1} ms)",
                    path.display(),
                    r.min.x.round(),
                    r.min.y.round(),
                    s.job.width,
                    s.job.height,
                    s.job.time_ms,
                    s.render_ms
                ),
                (Ok(()), _, _) => println!("screenshot {}", path.display()),
                (Err(e), _, _) => eprintln!("j3d view: {e}"),
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            return;
        }
        if !shot.requested && canvas.is_current() && canvas.has_texture() {
            shot.requested = true;
            let done = shot.done.clone();
            let wake = ctx.clone();
            ctx.request_screenshot(move |image| {
                let [w, h] = image.size;
                let result =
                    image::RgbaImage::from_raw(w as u32, h as u32, image.as_raw().to_vec())
                        .ok_or_else(|| "the screenshot has the wrong size".to_string())
                        .and_then(|img| {
                            img.save(&path)
                                .map_err(|e| format!("cannot write {}: {e}", path.display()))
                        });
                *done.lock().expect("not poisoned") = Some(result);
                wake.request_repaint();
            });
        }
        ctx.request_repaint_after(Duration::from_millis(50));
    }
}
