//! The viewer's window: the examples by topic on the left, the picture in the middle, and a
//! toolbar with the animation controls, the shading switches, the frame time and Save PNG.

use crate::worker::{Job, RenderWorker, Rendered};
use eframe::egui;
use j3d_core::ShadeModel;
use j3d_lectures::{LECTURES, Lecture, Topic};
use j3d_render::RenderOptions;
use j3d_render::lighting::SpecularModel;
use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The topics in the order the side panel lists them, with their headings.
pub const TOPICS: &[(Topic, &str)] = &[
    (Topic::Lighting, "Lighting"),
    (Topic::Shading, "Shading"),
    (Topic::Scene, "Scenes and views"),
    (Topic::Geometry, "Geometry"),
    (Topic::Transparency, "Transparency"),
    (Topic::Fog, "Fog"),
    (Topic::Textures, "Textures"),
    (Topic::Models, "Models"),
    (Topic::Animation, "Animation"),
    (Topic::Additions, "Our additions"),
];

/// How long one press of "Step" advances the animation, in milliseconds.
pub const STEP_MS: f64 = 100.0;
/// The end of the time slider, in milliseconds.
pub const MAX_TIME_MS: f64 = 20_000.0;
/// The largest canvas edge the viewer asks for.
const MAX_EDGE: u32 = 4096;

/// The shading switch: the scene's own ColoringAttributes, or one model for every shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
    /// What the example sets (Java 3D's picture).
    AsInScene,
    /// One model for every lit shape.
    Override(ShadeModel),
}

impl Shading {
    fn label(self) -> &'static str {
        match self {
            Shading::AsInScene => "as in the scene",
            Shading::Override(ShadeModel::Flat) => "flat",
            Shading::Override(ShadeModel::Gouraud) => "Gouraud",
            Shading::Override(ShadeModel::Phong) => "Phong (per pixel)",
        }
    }
}

/// What the viewer opens with.
#[derive(Clone, Debug, Default)]
pub struct ViewerOptions {
    /// The example to show first (id or Java name); the first example when `None`.
    pub lecture: Option<String>,
    /// Save a screenshot of the window here once the first picture shows (at t = 0, paused),
    /// then close.
    pub screenshot: Option<PathBuf>,
}

/// The example with this id or Java name, or an error that says how to list them.
pub fn find_lecture(name: &str) -> Result<&'static Lecture, String> {
    j3d_lectures::find(name)
        .ok_or_else(|| format!("no lecture example named '{name}' (try `j3d list`)"))
}

/// What the picture on screen shows.
#[derive(Clone, Copy, Debug)]
pub struct Shown {
    /// The job the picture answers.
    pub job: Job,
    /// The renderer's time for it, in milliseconds.
    pub render_ms: f64,
}

/// The viewer application.
pub struct ViewerApp {
    lecture: &'static Lecture,
    time_ms: f64,
    playing: bool,
    last_tick: Option<Instant>,
    shading: Shading,
    specular: SpecularModel,
    worker: RenderWorker,
    texture: Option<egui::TextureHandle>,
    last_picture: Option<image::RgbaImage>,
    shown: Option<Shown>,
    requested: Option<Job>,
    presented: VecDeque<Instant>,
    status: String,
    screenshot: Option<PathBuf>,
    screenshot_done: Arc<Mutex<Option<Result<(), String>>>>,
    screenshot_requested: bool,
    canvas_rect: Option<egui::Rect>,
}

impl ViewerApp {
    /// A viewer drawing into `ctx`; an unknown example name is an error.
    pub fn new(ctx: &egui::Context, options: ViewerOptions) -> Result<ViewerApp, String> {
        let lecture = match &options.lecture {
            None => &LECTURES[0],
            Some(name) => find_lecture(name)?,
        };
        let wake = ctx.clone();
        Ok(ViewerApp {
            lecture,
            time_ms: 0.0,
            // A screenshot shows the example at t = 0, paused, so that it is reproducible.
            playing: lecture.animated && options.screenshot.is_none(),
            last_tick: None,
            shading: Shading::AsInScene,
            specular: SpecularModel::HalfVector,
            worker: RenderWorker::spawn(move || wake.request_repaint()),
            texture: None,
            last_picture: None,
            shown: None,
            requested: None,
            presented: VecDeque::new(),
            status: String::new(),
            screenshot: options.screenshot,
            screenshot_done: Arc::default(),
            screenshot_requested: false,
            canvas_rect: None,
        })
    }

    /// The example being shown.
    pub fn lecture(&self) -> &'static Lecture {
        self.lecture
    }

    /// Shows another example from its start.
    pub fn select(&mut self, lecture: &'static Lecture) {
        if lecture.id != self.lecture.id {
            self.lecture = lecture;
            self.time_ms = 0.0;
            self.playing = lecture.animated;
            self.last_tick = None;
        }
    }

    /// The animation time in milliseconds.
    pub fn time_ms(&self) -> f64 {
        self.time_ms
    }

    /// What the picture on screen shows, once one arrived.
    pub fn shown(&self) -> Option<Shown> {
        self.shown
    }

    /// The picture on screen (RGBA, top row first).
    pub fn picture(&self) -> Option<&image::RgbaImage> {
        self.last_picture.as_ref()
    }

    /// Whether the picture on screen answers the newest request (nothing left to render).
    pub fn is_current(&self) -> bool {
        !self.worker.is_busy() && self.shown.map(|s| s.job) == self.requested
    }

    /// Pictures shown per second over the last second.
    pub fn frames_per_second(&self) -> f64 {
        self.presented.len().saturating_sub(1) as f64
    }

    fn options(&self) -> RenderOptions {
        RenderOptions {
            shade_override: match self.shading {
                Shading::AsInScene => None,
                Shading::Override(m) => Some(m),
            },
            specular: self.specular,
            ..RenderOptions::default()
        }
    }

    /// Takes in a finished picture.
    fn receive(&mut self, ctx: &egui::Context, frame: Result<Rendered, String>) {
        match frame {
            Ok(r) => {
                let size = [r.image.width() as usize, r.image.height() as usize];
                let pixels = egui::ColorImage::from_rgba_unmultiplied(size, r.image.as_raw());
                match &mut self.texture {
                    Some(t) => t.set(pixels, egui::TextureOptions::NEAREST),
                    None => {
                        self.texture =
                            Some(ctx.load_texture("canvas", pixels, egui::TextureOptions::NEAREST))
                    }
                }
                let now = Instant::now();
                self.presented.push_back(now);
                while self
                    .presented
                    .front()
                    .is_some_and(|t| now.duration_since(*t) > Duration::from_secs(1))
                {
                    self.presented.pop_front();
                }
                self.shown = Some(Shown {
                    job: r.job,
                    render_ms: r.render_ms,
                });
                self.last_picture = Some(r.image);
            }
            Err(e) => self.status = e,
        }
    }

    /// Advances the animation clock while playing.
    fn tick(&mut self) {
        let now = Instant::now();
        if self.playing {
            if let Some(last) = self.last_tick {
                self.time_ms += now.duration_since(last).as_secs_f64() * 1e3;
                if self.time_ms > MAX_TIME_MS {
                    self.time_ms = 0.0;
                }
            }
            self.last_tick = Some(now);
        } else {
            self.last_tick = None;
        }
    }

    fn save_png(&mut self) {
        let Some(img) = &self.last_picture else {
            return;
        };
        let path = PathBuf::from(format!("{}_t{}.png", self.lecture.id, self.time_ms.round()));
        self.status = match img.save(&path) {
            Ok(()) => format!("saved {}", path.display()),
            Err(e) => format!("cannot write {}: {e}", path.display()),
        };
    }

    fn toolbar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.strong(self.lecture.java_name);
            ui.label(self.lecture.title);
            ui.separator();
            if self.lecture.animated {
                let label = if self.playing { "Pause" } else { "Play" };
                if ui.button(label).clicked() {
                    self.playing = !self.playing;
                }
                if ui.button("Step").clicked() {
                    self.playing = false;
                    self.time_ms = (self.time_ms + STEP_MS).min(MAX_TIME_MS);
                }
                let mut t = self.time_ms;
                let slider = egui::Slider::new(&mut t, 0.0..=MAX_TIME_MS)
                    .text("time (ms)")
                    // Shown in whole milliseconds, but never rounded: the slider must not
                    // change the time by itself.
                    .custom_formatter(|v, _| format!("{v:.0}"));
                if ui.add(slider).changed() {
                    self.playing = false;
                    self.time_ms = t;
                }
                ui.separator();
            }
            egui::ComboBox::from_label("shading")
                .selected_text(self.shading.label())
                .show_ui(ui, |ui| {
                    for s in [
                        Shading::AsInScene,
                        Shading::Override(ShadeModel::Flat),
                        Shading::Override(ShadeModel::Gouraud),
                        Shading::Override(ShadeModel::Phong),
                    ] {
                        ui.selectable_value(&mut self.shading, s, s.label());
                    }
                });
            egui::ComboBox::from_label("specular")
                .selected_text(match self.specular {
                    SpecularModel::HalfVector => "halfway vector",
                    SpecularModel::Reflection => "reflection vector",
                })
                .show_ui(ui, |ui| {
                    ui.selectable_value(
                        &mut self.specular,
                        SpecularModel::HalfVector,
                        "halfway vector",
                    );
                    ui.selectable_value(
                        &mut self.specular,
                        SpecularModel::Reflection,
                        "reflection vector",
                    );
                });
            ui.separator();
            if ui.button("Save PNG").clicked() {
                self.save_png();
            }
            if let Some(s) = self.shown {
                ui.label(format!(
                    "{}×{} · render {:.1} ms · {:.0} fps",
                    s.job.width,
                    s.job.height,
                    s.render_ms,
                    self.frames_per_second()
                ));
            }
            if !self.status.is_empty() {
                ui.label(&self.status);
            }
        });
    }

    fn example_list(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            for &(topic, heading) in TOPICS {
                let mut in_topic = LECTURES.iter().filter(|l| l.topic == topic).peekable();
                if in_topic.peek().is_none() {
                    continue;
                }
                egui::CollapsingHeader::new(heading)
                    .default_open(true)
                    .show(ui, |ui| {
                        for l in in_topic {
                            let selected = l.id == self.lecture.id;
                            if ui
                                .selectable_label(selected, l.java_name)
                                .on_hover_text(l.title)
                                .clicked()
                            {
                                self.select(l);
                            }
                            ui.weak(l.title);
                        }
                    });
            }
        });
    }

    fn canvas(&mut self, ui: &mut egui::Ui) {
        let points = ui.available_size();
        let ppp = ui.ctx().pixels_per_point();
        let px = |v: f32| ((v * ppp).round() as u32).clamp(16, MAX_EDGE);
        let job = Job {
            lecture: self.lecture,
            width: px(points.x),
            height: px(points.y),
            time_ms: self.time_ms,
            options: self.options(),
        };
        if self.requested != Some(job) {
            self.worker.submit(job);
            self.requested = Some(job);
        }
        if let Some(t) = &self.texture {
            let size = t.size_vec2() / ppp;
            let rect = ui.add(egui::Image::new(t).fit_to_exact_size(size)).rect;
            self.canvas_rect = Some(rect * ppp);
        } else {
            ui.centered_and_justified(|ui| ui.spinner());
        }
    }

    /// The `--screenshot` run: once the current picture shows, capture the window, save it
    /// and close.
    fn screenshot_step(&mut self, ctx: &egui::Context) {
        let Some(path) = self.screenshot.clone() else {
            return;
        };
        if let Some(result) = self.screenshot_done.lock().expect("not poisoned").take() {
            match (result, self.canvas_rect, self.shown) {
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
        if !self.screenshot_requested && self.is_current() && self.texture.is_some() {
            self.screenshot_requested = true;
            let done = self.screenshot_done.clone();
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

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if let Some(frame) = self.worker.poll() {
            self.receive(&ctx, frame);
        }
        self.tick();
        egui::Panel::top("toolbar").show(ui, |ui| self.toolbar(ui));
        egui::Panel::left("examples")
            .resizable(true)
            .show(ui, |ui| self.example_list(ui));
        egui::CentralPanel::default().show(ui, |ui| self.canvas(ui));
        if self.playing {
            ctx.request_repaint();
        }
        self.screenshot_step(&ctx);
    }
}
