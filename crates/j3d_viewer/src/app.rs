//! The viewer's window: the examples by topic on the left, the picture in the middle, a
//! toolbar with the animation controls, the shading switches, the frame time and Save PNG,
//! and on the right the teaching tools (pixel probe, scene graph inspector, plots).
//!
//! On the picture: a click probes the pixel; left, right and middle drags and the wheel
//! navigate as the examples' OrbitBehavior does.

use crate::probe_view::{self, ProbeResult};
use crate::source::Source;
use crate::worker::{Job, RenderWorker, Rendered};
use eframe::egui;
use j3d_core::{ShadeModel, Transform3D};
use j3d_lectures::interaction::{Drag, Interaction};
use j3d_lectures::{LECTURES, Topic};
use j3d_render::RenderOptions;
use j3d_render::SpecularModel;
use j3d_utils::behaviors::keyboard::{NavigationKey, NavigationModifiers};
use j3d_utils::behaviors::vp::{MouseButton, MouseEvent, OrbitBehavior};
use j3d_utils::universe::SimpleUniverse;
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
    (Topic::Interaction, "Interaction"),
    (Topic::Additions, "Our additions"),
];

/// How long one press of "Step" advances the animation, in milliseconds.
pub const STEP_MS: f64 = 100.0;
/// The end of the time slider when the example has no alpha to measure it by, in ms.
pub const MAX_TIME_MS: f64 = 20_000.0;
/// How often a scene file is looked at for changes.
const FILE_POLL: Duration = Duration::from_millis(500);
/// The width of the tools panel, in points.
const TOOLS_WIDTH: f32 = 440.0;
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

impl std::str::FromStr for Shading {
    type Err = String;
    fn from_str(s: &str) -> Result<Shading, String> {
        match s {
            "scene" => Ok(Shading::AsInScene),
            "flat" => Ok(Shading::Override(ShadeModel::Flat)),
            "gouraud" => Ok(Shading::Override(ShadeModel::Gouraud)),
            "phong" => Ok(Shading::Override(ShadeModel::Phong)),
            _ => Err(format!("no shading '{s}': scene, flat, gouraud or phong")),
        }
    }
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

/// The renderer switches of one picture (or of one half of a split canvas).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The shading switch.
    pub shading: Shading,
    /// Halfway or reflection vector.
    pub specular: SpecularModel,
    /// The lecture's attenuation clamp `min(att, 1)`.
    pub clamp_attenuation: bool,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            shading: Shading::AsInScene,
            specular: SpecularModel::HalfVector,
            clamp_attenuation: false,
        }
    }
}

impl Settings {
    /// The renderer's options for these settings.
    pub fn options(&self) -> RenderOptions {
        RenderOptions {
            shade_override: match self.shading {
                Shading::AsInScene => None,
                Shading::Override(m) => Some(m),
            },
            specular: self.specular,
            clamp_attenuation: self.clamp_attenuation,
            ..RenderOptions::default()
        }
    }

    /// A short description, shown over the picture.
    pub fn label(&self) -> String {
        format!(
            "{} · {}{}",
            self.shading.label(),
            specular_label(self.specular),
            if self.clamp_attenuation {
                " · min(att, 1)"
            } else {
                ""
            }
        )
    }

    /// The switches, in the toolbar (`id` tells two sets apart).
    fn ui(&mut self, ui: &mut egui::Ui, id: &str) {
        egui::ComboBox::new(("shading", id), "shading")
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
        egui::ComboBox::new(("specular", id), "specular")
            .selected_text(specular_label(self.specular))
            .show_ui(ui, |ui| {
                for m in [SpecularModel::HalfVector, SpecularModel::Reflection] {
                    ui.selectable_value(&mut self.specular, m, specular_label(m));
                }
            });
        ui.checkbox(&mut self.clamp_attenuation, "min(att, 1)")
            .on_hover_text("the lecture's attenuation clamp (Java 3D does not clamp)");
    }
}

/// The name of a specular model in the interface.
fn specular_label(m: SpecularModel) -> &'static str {
    match m {
        SpecularModel::HalfVector => "halfway vector",
        SpecularModel::Reflection => "reflection vector",
    }
}

/// Where a pixel of the canvas lies on the canvas the example sees: on a split canvas each
/// half is a canvas of its own. Returns the pixel in that canvas and its size.
fn canvas_of(shown: &Shown, [x, y]: [u32; 2]) -> ([u32; 2], [u32; 2]) {
    let (w, h) = (shown.job.width, shown.job.height);
    match shown.job.split {
        Some(_) if x >= w / 2 => ([x - w / 2, y], [w - w / 2, h]),
        Some(_) => ([x, y], [w / 2, h]),
        None => ([x, y], [w, h]),
    }
}

/// The KeyNavigatorBehavior key of an egui key.
fn navigation_key(key: egui::Key) -> Option<NavigationKey> {
    Some(match key {
        egui::Key::ArrowUp => NavigationKey::Up,
        egui::Key::ArrowDown => NavigationKey::Down,
        egui::Key::ArrowLeft => NavigationKey::Left,
        egui::Key::ArrowRight => NavigationKey::Right,
        egui::Key::PageUp => NavigationKey::PageUp,
        egui::Key::PageDown => NavigationKey::PageDown,
        egui::Key::Equals => NavigationKey::Home,
        egui::Key::Plus => NavigationKey::Plus,
        egui::Key::Minus => NavigationKey::Minus,
        _ => return None,
    })
}

/// What the viewer opens with.
#[derive(Clone, Debug, Default)]
pub struct ViewerOptions {
    /// The example to show first (id or Java name) or a scene file (`.ron`); the first
    /// example when `None`.
    pub lecture: Option<String>,
    /// Save a screenshot of the window here once the first picture shows (at t = 0, paused),
    /// then close.
    pub screenshot: Option<PathBuf>,
    /// Probe this canvas pixel (x, y from the top left) from the start.
    pub probe: Option<[u32; 2]>,
    /// The tool the right-hand panel shows first.
    pub tool: Tool,
    /// Play the example for this many seconds, print the frames per second the window
    /// showed and the median render time, then close (a measurement of the real window).
    pub measure_fps: Option<f64>,
    /// The window's inner size in points (1400 × 820 when `None`).
    pub window: Option<[f32; 2]>,
    /// Split the canvas from the start, the right half with this shading.
    pub split: Option<Shading>,
}

/// Frames counted by a `--measure-fps` run.
struct FpsMeasure {
    seconds: f64,
    start: Option<Instant>,
    render_ms: Vec<f64>,
    frames: usize,
}

/// What the picture on screen shows.
#[derive(Clone, Debug)]
pub struct Shown {
    /// The job the picture answers.
    pub job: Job,
    /// The renderer's time for it, in milliseconds.
    pub render_ms: f64,
}

/// The example's live universe, as the interface navigates and edits it.
pub struct Scene {
    /// The example or file it belongs to.
    pub source: Source,
    /// The universe (shared with the render thread).
    pub universe: SimpleUniverse,
    /// The example's OrbitBehavior on the viewing platform (`None` for CollisionExample,
    /// which has none).
    pub orbit: Option<OrbitBehavior>,
    /// The platform's transform as the example set it ("Reset view" goes back to it).
    pub home: Transform3D,
    /// The example's Alpha timeline in milliseconds (see [`ViewerApp::timeline_ms`]).
    pub timeline_ms: f64,
}

impl Scene {
    fn new(source: Source, universe: SimpleUniverse) -> Result<Scene, String> {
        let vp = universe.get_viewing_platform();
        let home = vp
            .get_view_platform_transform()
            .get_transform()
            .map_err(|e| e.to_string())?;
        let orbit = if source.lecture().is_none_or(|l| l.orbit) {
            let mut orbit = OrbitBehavior::new(0);
            vp.set_view_platform_behavior(&mut orbit)
                .map_err(|e| e.to_string())?;
            Some(orbit)
        } else {
            None
        };
        let timeline_ms = crate::inspector::nodes(&universe)
            .iter()
            .filter_map(|n| match n.as_ref_kind() {
                j3d_core::NodeRef::Behavior(b) => b.get_alpha().timeline_ms(),
                _ => None,
            })
            .fold(None, |a: Option<f64>, t| Some(a.map_or(t, |a| a.max(t))))
            .map_or(MAX_TIME_MS, |t| t.clamp(1000.0, 600_000.0));
        Ok(Scene {
            source,
            universe,
            orbit,
            home,
            timeline_ms,
        })
    }

    fn reset_view(&mut self) -> Result<(), String> {
        self.universe
            .get_viewing_platform()
            .get_view_platform_transform()
            .set_transform(&self.home)
            .and_then(|()| self.orbit.as_mut().map_or(Ok(()), |o| o.reset_view()))
            .map_err(|e| e.to_string())
    }
}

/// The tools of the right-hand panel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Tool {
    /// The pixel probe.
    #[default]
    Probe,
    /// The scene graph inspector.
    Scene,
    /// Attenuation, spot and highlight plots.
    Plots,
}

impl std::str::FromStr for Tool {
    type Err = String;
    fn from_str(s: &str) -> Result<Tool, String> {
        match s {
            "probe" => Ok(Tool::Probe),
            "scene" => Ok(Tool::Scene),
            "plots" => Ok(Tool::Plots),
            _ => Err(format!("no tool '{s}': probe, scene or plots")),
        }
    }
}

/// The viewer application.
pub struct ViewerApp {
    source: Source,
    title: String,
    /// When the scene file was last seen to change, and when it was last looked at.
    file_seen: Option<(Option<std::time::SystemTime>, Instant)>,
    time_ms: f64,
    playing: bool,
    last_tick: Option<Instant>,
    settings: Settings,
    /// The settings of the right half when the canvas is split.
    split: Option<Settings>,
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
    measure: Option<FpsMeasure>,
    canvas_rect: Option<egui::Rect>,
    scene: Option<Scene>,
    revision: u64,
    probe_at: Option<[u32; 2]>,
    probe: Option<ProbeResult>,
    overlay: Option<egui::TextureHandle>,
    tool: Tool,
    wheel: f32,
    /// When the example's per-frame behaviours last ran.
    last_frame: Option<Instant>,
    /// Where the current right-button drag started (canvas pixels).
    drag_start: Option<[u32; 2]>,
}

impl ViewerApp {
    /// A viewer drawing into `ctx`; an unknown example name is an error.
    pub fn new(ctx: &egui::Context, options: ViewerOptions) -> Result<ViewerApp, String> {
        let source = match &options.lecture {
            None => Source::Lecture(&LECTURES[0]),
            Some(name) => Source::find(name)?,
        };
        let wake = ctx.clone();
        Ok(ViewerApp {
            // A screenshot shows the example at t = 0, paused, so that it is reproducible.
            playing: source.animated()
                && options.screenshot.is_none()
                && source.lecture().is_some(),
            title: source
                .lecture()
                .map_or_else(String::new, |l| l.title.to_string()),
            file_seen: None,
            source,
            time_ms: 0.0,
            last_tick: None,
            settings: Settings::default(),
            split: options.split.map(|shading| Settings {
                shading,
                ..Settings::default()
            }),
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
            measure: options.measure_fps.map(|seconds| FpsMeasure {
                seconds,
                start: None,
                render_ms: Vec::new(),
                frames: 0,
            }),
            canvas_rect: None,
            scene: None,
            revision: 0,
            probe_at: options.probe,
            probe: None,
            overlay: None,
            tool: options.tool,
            wheel: 0.0,
            last_frame: None,
            drag_start: None,
        })
    }

    /// What is being shown.
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The status line (errors, saved files).
    pub fn status(&self) -> &str {
        &self.status
    }

    /// Shows another example or scene file from its start.
    pub fn select(&mut self, source: Source) {
        if source != self.source {
            self.playing = source.lecture().is_some_and(|l| l.animated);
            self.title = source
                .lecture()
                .map_or_else(String::new, |l| l.title.to_string());
            self.source = source;
            self.file_seen = None;
            self.time_ms = 0.0;
            self.last_tick = None;
            self.last_frame = None;
            self.wheel = 0.0;
            self.drag_start = None;
            self.scene = None;
            self.probe_at = None;
            self.probe = None;
            self.overlay = None;
        }
    }

    /// The end of the time slider: the example's own Alpha timeline (the longest alpha's
    /// first loop, or its end when it stops), at least one second.
    pub fn timeline_ms(&self) -> f64 {
        let timeline = self
            .scene
            .as_ref()
            .map(|s| s.timeline_ms)
            .unwrap_or(MAX_TIME_MS);
        // An interactive example's clock runs on past it (see `tick`).
        timeline.max(self.time_ms)
    }

    /// The example's live universe, once its first picture arrived.
    pub fn scene(&self) -> Option<&Scene> {
        self.scene.as_ref()
    }

    /// The explanation of the probed pixel on screen.
    pub fn probe(&self) -> Option<&ProbeResult> {
        self.probe.as_ref()
    }

    /// Asks for a new picture after a change to the scene (navigation, an edit).
    pub fn scene_changed(&mut self) {
        self.revision += 1;
    }

    /// The animation time in milliseconds.
    pub fn time_ms(&self) -> f64 {
        self.time_ms
    }

    /// What the picture on screen shows, once one arrived.
    pub fn shown(&self) -> Option<&Shown> {
        self.shown.as_ref()
    }

    /// The picture on screen (RGBA, top row first).
    pub fn picture(&self) -> Option<&image::RgbaImage> {
        self.last_picture.as_ref()
    }

    /// Whether the picture on screen answers the newest request (nothing left to render).
    pub fn is_current(&self) -> bool {
        !self.worker.is_busy() && self.shown.as_ref().map(|s| &s.job) == self.requested.as_ref()
    }

    /// Pictures shown per second over the last second.
    pub fn frames_per_second(&self) -> f64 {
        self.presented.len().saturating_sub(1) as f64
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
                if let Some(title) = r.title {
                    self.title = title;
                }
                if let Some(universe) = r.universe {
                    // A scene file read again keeps the view the user navigated to.
                    let view = self
                        .scene
                        .as_ref()
                        .filter(|old| {
                            matches!(
                                (&old.source, &r.job.source),
                                (Source::File { path: a, .. }, Source::File { path: b, .. }) if a == b
                            )
                        })
                        .and_then(|old| {
                            old.universe
                                .get_viewing_platform()
                                .get_view_platform_transform()
                                .get_transform()
                                .ok()
                        });
                    match Scene::new(r.job.source.clone(), universe) {
                        Ok(mut scene) => {
                            if let Some(t) = view {
                                let kept = scene
                                    .universe
                                    .get_viewing_platform()
                                    .get_view_platform_transform()
                                    .set_transform(&t)
                                    .and_then(|()| {
                                        scene.orbit.as_mut().map_or(Ok(()), |o| o.reset_view())
                                    });
                                if kept.is_ok() {
                                    self.revision += 1;
                                }
                            }
                            self.scene = Some(scene);
                            self.status.clear();
                        }
                        Err(e) => self.status = e,
                    }
                }
                self.shown = Some(Shown {
                    job: r.job,
                    render_ms: r.render_ms,
                });
                self.overlay = r.probe.as_ref().and_then(|p| {
                    let img = probe_view::overlay(&p.arrows, r.image.width(), r.image.height())?;
                    Some(ctx.load_texture("probe vectors", img, egui::TextureOptions::LINEAR))
                });
                self.probe = r.probe;
                self.last_picture = Some(r.image);
                if let Some(m) = &mut self.measure
                    && m.start.is_some()
                {
                    m.frames += 1;
                    m.render_ms.push(r.render_ms);
                }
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
                // The animation loops over its timeline, except where the user's clicks and
                // collisions start alphas at "now": going back would undo them.
                if self.time_ms > self.timeline_ms() && self.interaction().is_none() {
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
        let path = PathBuf::from(format!(
            "{}_t{}.png",
            self.source.id(),
            self.time_ms.round()
        ));
        self.status = match img.save(&path) {
            Ok(()) => format!("saved {}", path.display()),
            Err(e) => format!("cannot write {}: {e}", path.display()),
        };
    }

    fn toolbar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.strong(self.source.name());
            ui.label(&self.title);
            ui.separator();
            if self.source.animated() {
                let label = if self.playing { "Pause" } else { "Play" };
                if ui.button(label).clicked() {
                    self.playing = !self.playing;
                }
                if ui.button("Step").clicked() {
                    self.playing = false;
                    self.time_ms = (self.time_ms + STEP_MS).min(self.timeline_ms());
                }
                let mut t = self.time_ms;
                let slider = egui::Slider::new(&mut t, 0.0..=self.timeline_ms())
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
            self.settings.ui(ui, "left");
            let mut split = self.split.is_some();
            if ui
                .checkbox(&mut split, "split")
                .on_hover_text("two settings of the same scene side by side")
                .changed()
            {
                self.split = split.then_some(Settings {
                    shading: Shading::Override(ShadeModel::Phong),
                    ..self.settings
                });
            }
            if let Some(right) = &mut self.split {
                ui.label("right:");
                right.ui(ui, "right");
            }
            ui.separator();
            if ui
                .add_enabled(self.scene.is_some(), egui::Button::new("Reset view"))
                .on_hover_text("back to the example's own view (drags and the wheel move it)")
                .clicked()
                && let Some(scene) = &mut self.scene
            {
                if let Err(e) = scene.reset_view() {
                    self.status = e;
                }
                self.revision += 1;
            }
            if ui.button("Save PNG").clicked() {
                self.save_png();
            }
            if let Some(s) = &self.shown {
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
                            let selected = self.source.lecture().is_some_and(|s| s.id == l.id);
                            if ui
                                .selectable_label(selected, l.java_name)
                                .on_hover_text(l.title)
                                .clicked()
                            {
                                self.select(Source::Lecture(l));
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
            source: self.source.clone(),
            width: px(points.x),
            height: px(points.y),
            time_ms: self.time_ms,
            options: self.settings.options(),
            split: self.split.map(|s| s.options()),
            revision: self.revision,
            probe: self.probe_at,
        };
        if self.requested.as_ref() != Some(&job) {
            self.requested = Some(job.clone());
            self.worker.submit(job);
        }
        if let Some(t) = &self.texture {
            let size = t.size_vec2() / ppp;
            let response = ui.add(
                egui::Image::new(t)
                    .fit_to_exact_size(size)
                    .alt_text("canvas")
                    .sense(egui::Sense::click_and_drag()),
            );
            let rect = response.rect;
            self.canvas_rect = Some(rect * ppp);
            self.mouse(ui, &response);
            if let (Some(right), Some(shown)) = (&self.split, &self.shown)
                && shown.job.split.is_some()
            {
                // Each half says what it shows; a line parts them.
                let painter = ui.painter_at(rect);
                let mid = rect.min.x + (shown.job.width / 2) as f32 / ppp;
                painter.vline(
                    mid,
                    rect.y_range(),
                    egui::Stroke::new(2.0, egui::Color32::DARK_GRAY),
                );
                for (x, text) in [(rect.min.x, self.settings.label()), (mid, right.label())] {
                    let area = egui::Rect::from_min_size(
                        egui::pos2(x + 6.0, rect.min.y + 4.0),
                        egui::vec2(mid - rect.min.x - 12.0, 24.0),
                    );
                    ui.scope_builder(egui::UiBuilder::new().max_rect(area), |ui| {
                        ui.label(
                            egui::RichText::new(text)
                                .color(egui::Color32::WHITE)
                                .background_color(egui::Color32::from_black_alpha(160)),
                        );
                    });
                }
            }
            if let (Some(o), Some(p)) = (&self.overlay, &self.probe) {
                let painter = ui.painter_at(rect);
                let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
                painter.image(o.id(), rect, uv, egui::Color32::WHITE);
                // Labels at the tips (an arrow seen end on, like v, gets none).
                for a in p.arrows.iter().filter(|a| (a.to - a.from).length() > 4.0) {
                    let at = rect.min + egui::vec2(a.to.x, a.to.y) / ppp;
                    let [r, g, b] = a.color;
                    painter.text(
                        at + egui::vec2(4.0, -4.0),
                        egui::Align2::LEFT_BOTTOM,
                        &a.label,
                        egui::FontId::proportional(14.0),
                        egui::Color32::from_rgb(r, g, b),
                    );
                }
            }
        } else {
            ui.centered_and_justified(|ui| ui.spinner());
        }
    }

    /// The canvas pixel under a screen position, if it is on the canvas.
    fn pixel_at(&self, ui: &egui::Ui, rect: egui::Rect, pos: egui::Pos2) -> Option<[u32; 2]> {
        let ppp = ui.ctx().pixels_per_point();
        let shown = self.shown.as_ref()?;
        let d = (pos - rect.min) * ppp;
        let (x, y) = (d.x.floor(), d.y.floor());
        (x >= 0.0 && y >= 0.0 && (x as u32) < shown.job.width && (y as u32) < shown.job.height)
            .then_some([x as u32, y as u32])
    }

    /// A click on an example with a pick behaviour (InteractionTest, …): the behaviour runs
    /// at the current time and its message shows in the status line.
    fn pick(&mut self, [x, y]: [u32; 2]) {
        let (Some(on_click), Some(scene), Some(shown)) = (
            self.interaction().and_then(|i| i.click),
            &self.scene,
            &self.shown,
        ) else {
            return;
        };
        let (at, size) = canvas_of(shown, [x, y]);
        self.status = match on_click(&scene.universe, at, size, self.time_ms) {
            Ok(message) => message,
            Err(e) => e.to_string(),
        };
        self.revision += 1;
    }

    /// A click probes; drags and the wheel go to the OrbitBehavior, right-button drags to
    /// the example's PickTranslateBehavior if it has one.
    fn mouse(&mut self, ui: &egui::Ui, response: &egui::Response) {
        if self.right_drag(ui, response) {
            return;
        }
        let rect = response.rect;
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            self.probe_at = self.pixel_at(ui, rect, pos);
            self.tool = Tool::Probe;
            if let Some(at) = self.probe_at {
                self.pick(at);
            }
        }
        let (press, modifiers) = ui.input(|i| (i.pointer.press_origin(), i.modifiers));
        let mut events = Vec::new();
        if response.drag_started()
            && let Some([x, y]) = press.and_then(|p| self.pixel_at(ui, rect, p))
        {
            events.push(MouseEvent::Pressed {
                x: x as i32,
                y: y as i32,
            });
        }
        if response.dragged()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let ppp = ui.ctx().pixels_per_point();
            let d = (pos - rect.min) * ppp;
            let button = if response.dragged_by(egui::PointerButton::Secondary) {
                MouseButton::Right
            } else if response.dragged_by(egui::PointerButton::Middle) {
                MouseButton::Middle
            } else {
                MouseButton::Left
            };
            events.push(MouseEvent::Dragged {
                x: d.x.floor() as i32,
                y: d.y.floor() as i32,
                button,
                alt: modifiers.alt,
                meta: modifiers.mac_cmd,
            });
        }
        if response.hovered() {
            // Wheel notches: one line is one notch; pixel-precise wheels count 50 points.
            let scroll: f32 = ui.input(|i| {
                i.events
                    .iter()
                    .map(|e| match e {
                        egui::Event::MouseWheel { unit, delta, .. } => match unit {
                            egui::MouseWheelUnit::Line => delta.y,
                            egui::MouseWheelUnit::Point => delta.y / 50.0,
                            egui::MouseWheelUnit::Page => delta.y * 3.0,
                        },
                        _ => 0.0,
                    })
                    .sum()
            });
            self.wheel += scroll;
            let notches = self.wheel.trunc();
            if notches != 0.0 {
                self.wheel -= notches;
                // egui counts up (away from the user) as positive, AWT the other way.
                events.push(MouseEvent::Wheel {
                    rotation: -notches as i32,
                });
            }
        }
        if events.is_empty() {
            return;
        }
        let Some(orbit) = self.scene.as_mut().and_then(|s| s.orbit.as_mut()) else {
            return;
        };
        for e in events {
            if let Err(e) = orbit.process_mouse_event(e) {
                self.status = e.to_string();
            }
        }
        self.revision += 1;
    }

    /// The example's own behaviours (see [`Interaction`]).
    fn interaction(&self) -> Option<Interaction> {
        self.source.lecture().and_then(|l| l.interaction)
    }

    /// A right-button drag for an example with a PickTranslateBehavior.
    fn right_drag(&mut self, ui: &egui::Ui, response: &egui::Response) -> bool {
        let (Some(f), Some(scene), Some(shown)) = (
            self.interaction().and_then(|i| i.right_drag),
            &self.scene,
            &self.shown,
        ) else {
            return false;
        };
        let rect = response.rect;
        let secondary = egui::PointerButton::Secondary;
        let press = ui.input(|i| i.pointer.press_origin());
        let drag = if response.drag_started_by(secondary) {
            press
                .and_then(|p| self.pixel_at(ui, rect, p))
                .map(Drag::Pressed)
        } else if response.dragged_by(secondary) {
            response
                .interact_pointer_pos()
                .and_then(|p| self.pixel_at(ui, rect, p))
                .map(Drag::Moved)
        } else if response.drag_stopped_by(secondary) {
            Some(Drag::Released)
        } else {
            None
        };
        let Some(drag) = drag else {
            return false;
        };
        // The half of a split canvas the drag started in is the canvas.
        let start = match drag {
            Drag::Pressed(p) => p,
            _ => self.drag_start.unwrap_or([0, 0]),
        };
        let (in_canvas, size) = canvas_of(shown, start);
        let x0 = start[0] - in_canvas[0];
        let drag = match drag {
            Drag::Pressed(p) => Drag::Pressed([p[0] - x0, p[1]]),
            Drag::Moved(p) => Drag::Moved([p[0].saturating_sub(x0), p[1]]),
            Drag::Released => Drag::Released,
        };
        if let Drag::Pressed(_) = drag {
            self.drag_start = Some(start);
        }
        if let Err(e) = f(&scene.universe, drag, size) {
            self.status = e.to_string();
        }
        self.revision += 1;
        true
    }

    /// Key presses and releases for an example with a KeyNavigatorBehavior (not while a
    /// text field or a value being typed has the keyboard).
    fn keys(&mut self, ctx: &egui::Context) {
        let (Some(f), Some(scene)) = (self.interaction().and_then(|i| i.key), &self.scene) else {
            return;
        };
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let events = ctx.input(|i| i.events.clone());
        for e in events {
            if let egui::Event::Key {
                key,
                pressed,
                repeat: false,
                modifiers,
                ..
            } = e
                && let Some(k) = navigation_key(key)
            {
                let m = NavigationModifiers {
                    shift: modifiers.shift,
                    alt: modifiers.alt,
                    meta: modifiers.mac_cmd,
                };
                f(&scene.universe, k, pressed, m);
                self.revision += 1;
            }
        }
    }

    /// The example's per-frame behaviours (collisions, keyboard motion), before drawing.
    fn frame_behaviours(&mut self, ctx: &egui::Context) {
        let (Some(f), Some(scene)) = (self.interaction().and_then(|i| i.frame), &self.scene) else {
            return;
        };
        let now = Instant::now();
        let dt = self
            .last_frame
            .map_or(0.0, |t| now.duration_since(t).as_secs_f64());
        self.last_frame = Some(now);
        match f(&scene.universe, self.time_ms, dt) {
            Ok(reaction) => {
                if let Some(message) = reaction.message {
                    self.status = message;
                }
                if reaction.changed {
                    self.revision += 1;
                }
            }
            Err(e) => self.status = e.to_string(),
        }
        // Keep the behaviours running (keys held, collisions) even when nothing plays.
        ctx.request_repaint_after(Duration::from_millis(16));
    }

    fn tools(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.tool, Tool::Probe, "Probe");
            ui.selectable_value(&mut self.tool, Tool::Scene, "Scene graph");
            ui.selectable_value(&mut self.tool, Tool::Plots, "Plots");
        });
        ui.separator();
        // Wide tables scroll sideways instead of widening the panel (and shrinking the canvas).
        egui::ScrollArea::both().show(ui, |ui| match self.tool {
            Tool::Probe => match &self.probe {
                Some(p) => {
                    probe_view::panel(ui, p);
                    if ui.button("Clear probe").clicked() {
                        self.probe_at = None;
                    }
                }
                None => {
                    ui.label(match self.probe_at {
                        Some([x, y]) => format!("Pixel ({x}, {y}) shows the background."),
                        None => "Click the picture to see the illumination equation at a pixel, term by term.".into(),
                    });
                }
            },
            Tool::Scene => match &self.scene {
                Some(scene) => {
                    let edits = crate::inspector::show(ui, &scene.universe);
                    if edits.changed {
                        self.revision += 1;
                    }
                    if let Some(e) = edits.error {
                        self.status = e;
                    }
                }
                None => {
                    ui.spinner();
                }
            },
            Tool::Plots => match &self.scene {
                Some(scene) => {
                    crate::plots::show(ui, &scene.universe, self.settings.clamp_attenuation)
                }
                None => {
                    ui.spinner();
                }
            },
        });
    }

    /// Looks at the scene file twice a second and reads it again when it changed.
    fn watch_file(&mut self, ctx: &egui::Context) {
        if self.source.lecture().is_some() {
            return;
        }
        ctx.request_repaint_after(FILE_POLL);
        let now = Instant::now();
        if self
            .file_seen
            .is_some_and(|(_, last)| now.duration_since(last) < FILE_POLL)
        {
            return;
        }
        let modified = self.source.modified();
        if let Some((before, _)) = self.file_seen
            && before != modified
            && let Source::File { version, .. } = &mut self.source
        {
            *version += 1;
        }
        self.file_seen = Some((modified, now));
    }

    /// The `--measure-fps` run: counts the pictures shown while playing, then reports and
    /// closes.
    fn measure_step(&mut self, ctx: &egui::Context) {
        let Some(m) = &mut self.measure else {
            return;
        };
        let Some(start) = m.start else {
            // Start counting once the first picture is on screen.
            if self.texture.is_some() {
                m.start = Some(Instant::now());
                self.playing = true;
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
        let (w, h) = self
            .shown
            .as_ref()
            .map_or((0, 0), |s| (s.job.width, s.job.height));
        println!(
            "measure {}: {} pictures in {elapsed:.2} s = {:.1} fps at {w}×{h}, render median {median:.1} ms",
            self.source.id(),
            m.frames,
            m.frames as f64 / elapsed
        );
        self.measure = None;
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
    }

    /// The `--screenshot` run: once the current picture shows, capture the window, save it
    /// and close.
    fn screenshot_step(&mut self, ctx: &egui::Context) {
        let Some(path) = self.screenshot.clone() else {
            return;
        };
        if let Some(result) = self.screenshot_done.lock().expect("not poisoned").take() {
            match (result, self.canvas_rect, &self.shown) {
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
        self.watch_file(&ctx);
        self.keys(&ctx);
        self.frame_behaviours(&ctx);
        egui::Panel::top("toolbar").show(ui, |ui| self.toolbar(ui));
        egui::Panel::left("examples")
            .resizable(true)
            .show(ui, |ui| self.example_list(ui));
        egui::Panel::right("tools")
            .resizable(true)
            .default_size(TOOLS_WIDTH)
            .max_size(2.0 * TOOLS_WIDTH)
            .show(ui, |ui| self.tools(ui));
        egui::CentralPanel::default().show(ui, |ui| self.canvas(ui));
        if self.playing {
            ctx.request_repaint();
        }
        self.screenshot_step(&ctx);
        self.measure_step(&ctx);
    }
}
