//! The viewer's window: the examples by topic on the left, the picture in the middle, a
//! toolbar with the animation controls, the shading switches, the frame time and Save PNG,
//! and on the right the teaching tools (pixel probe, scene graph inspector, plots).
//!
//! On the picture: a click probes the pixel; left, right and middle drags and the wheel
//! navigate as the examples' OrbitBehavior does.
//!
//! [`ViewerApp`] lays the window out and passes what happens between its parts, whose state
//! lives in their own modules: [`crate::playback`] (the clock), [`crate::settings`] (the
//! renderer switches), [`crate::canvas`] (the picture), [`crate::scene`] (the live universe),
//! [`crate::navigation`] (input on the canvas), [`crate::tools`] (the right-hand panel),
//! [`crate::watch`] (scene files read again) and [`crate::automation`] (the command-line
//! screenshot and frame-rate runs).

use crate::automation::Automation;
use crate::canvas::{Canvas, Shown};
use crate::navigation::{self, Navigation};
use crate::playback::Playback;
use crate::probe_view::ProbeResult;
use crate::scene::Scene;
use crate::settings::CanvasSettings;
use crate::source::Source;
use crate::tools::Tools;
use crate::watch::FileWatch;
use crate::worker::{Job, Rendered};
use eframe::egui;
use j3d_lectures::interaction::{Interaction, Reaction};
use j3d_lectures::{LECTURES, Topic};
use std::path::PathBuf;

// The types of `ViewerOptions` and the step of the Step button, where they always were.
pub use crate::playback::STEP_MS;
pub use crate::settings::Shading;
pub use crate::tools::Tool;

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

/// The width of the tools panel, in points.
const TOOLS_WIDTH: f32 = 440.0;

/// What the viewer opens with.
#[derive(Clone, Debug, Default)]
pub struct ViewerOptions {
    /// The example to show first (id or Java name) or a scene file (`.ron`); the first
    /// example when `None`.
    pub lecture: Option<String>,
    /// Save a screenshot of the window here once the first picture shows (at t = 0, paused),
    /// then close.
    pub screenshot: Option<j3d_output::PictureFile>,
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

/// The viewer application.
pub struct ViewerApp {
    /// What is shown.
    source: Source,
    /// Its title.
    title: String,
    /// The scene file watched for changes.
    watch: FileWatch,
    playback: Playback,
    settings: CanvasSettings,
    canvas: Canvas,
    /// The example's live universe, once its first picture arrived.
    scene: Option<Scene>,
    tools: Tools,
    navigation: Navigation,
    automation: Automation,
    /// The status line.
    status: String,
}

impl ViewerApp {
    /// A viewer drawing into `ctx`; an unknown example name is an error.
    pub fn new(ctx: &egui::Context, options: ViewerOptions) -> Result<ViewerApp, String> {
        let source = match &options.lecture {
            None => Source::Lecture(&LECTURES[0]),
            Some(name) => Source::find(name)?,
        };
        let automation = Automation::new(options.screenshot, options.measure_fps);
        Ok(ViewerApp {
            // A screenshot shows the example at t = 0, paused, so that it is reproducible.
            playback: Playback::new(
                source.animated() && !automation.takes_screenshot() && source.lecture().is_some(),
            ),
            title: source
                .lecture()
                .map_or_else(String::new, |l| l.title.to_string()),
            watch: FileWatch::default(),
            source,
            settings: CanvasSettings::new(options.split),
            canvas: Canvas::new(ctx),
            scene: None,
            tools: Tools::new(options.tool, options.probe),
            navigation: Navigation::default(),
            automation,
            status: String::new(),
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

    /// How the command-line runs (`--screenshot`, `--measure-fps`) ended.
    pub fn outcome(&self) -> crate::automation::Outcome {
        self.automation.outcome()
    }

    /// Shows another example or scene file from its start.
    pub fn select(&mut self, source: Source) {
        if source != self.source {
            self.playback = Playback::new(source.lecture().is_some_and(|l| l.animated));
            self.title = source
                .lecture()
                .map_or_else(String::new, |l| l.title.to_string());
            self.source = source;
            self.watch = FileWatch::default();
            self.navigation = Navigation::default();
            self.scene = None;
            self.tools.clear_probe();
        }
    }

    /// The example's Alpha timeline, once the example arrived.
    fn scene_timeline(&self) -> Option<f64> {
        self.scene.as_ref().map(|s| s.timeline_ms)
    }

    /// The end of the time slider: the example's own Alpha timeline (the longest alpha's
    /// first loop, or its end when it stops), at least one second.
    pub fn timeline_ms(&self) -> f64 {
        self.playback.timeline_ms(self.scene_timeline())
    }

    /// The example's live universe, once its first picture arrived.
    pub fn scene(&self) -> Option<&Scene> {
        self.scene.as_ref()
    }

    /// The explanation of the probed pixel on screen.
    pub fn probe(&self) -> Option<&ProbeResult> {
        self.tools.probe()
    }

    /// Asks for a new picture after a change to the scene (navigation, an edit).
    pub fn scene_changed(&mut self) {
        self.canvas.scene_changed();
    }

    /// The animation time in milliseconds.
    pub fn time_ms(&self) -> f64 {
        self.playback.time_ms()
    }

    /// What the picture on screen shows, once one arrived.
    pub fn shown(&self) -> Option<&Shown> {
        self.canvas.shown()
    }

    /// The picture on screen (RGBA, top row first).
    pub fn picture(&self) -> Option<&image::RgbaImage> {
        self.canvas.picture()
    }

    /// Whether the picture on screen answers the newest request (nothing left to render).
    pub fn is_current(&self) -> bool {
        self.canvas.is_current()
    }

    /// Pictures shown per second over the last second.
    pub fn frames_per_second(&self) -> f64 {
        self.canvas.frames_per_second()
    }

    /// What input or an edit did: a new picture when the scene changed, and the status line.
    fn react(&mut self, reaction: Reaction) {
        if let Some(message) = reaction.message {
            self.status = message;
        }
        if reaction.changed {
            self.canvas.scene_changed();
        }
    }

    /// Takes in a finished picture.
    fn receive(&mut self, ctx: &egui::Context, frame: Result<Rendered, String>) {
        let r = match frame {
            Ok(r) => r,
            Err(e) => {
                self.automation.fail(ctx, &e);
                self.status = e;
                return;
            }
        };
        if let Some(title) = r.title {
            self.title = title;
        }
        if let Some(universe) = r.universe {
            match Scene::replacing(self.scene.as_ref(), r.job.source.clone(), universe) {
                Ok((scene, kept_view)) => {
                    if kept_view {
                        self.canvas.scene_changed();
                    }
                    self.scene = Some(scene);
                    self.status.clear();
                }
                Err(e) => self.status = e,
            }
        }
        if !r.warnings.is_empty() {
            // A behaviour that could not write, a graph cut short: said, not silently lost.
            self.status = r.warnings.join("; ");
        }
        let size = [r.image.width(), r.image.height()];
        self.tools.receive(ctx, r.probe, size);
        self.automation.count(r.render_ms);
        let shown = Shown {
            job: r.job,
            render_ms: r.render_ms,
        };
        self.canvas.present(ctx, shown, r.image);
    }

    fn save_png(&mut self) {
        let Some(img) = self.canvas.picture() else {
            return;
        };
        let path = PathBuf::from(format!(
            "{}_t{}.png",
            self.source.id(),
            self.playback.time_ms().round()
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
                let timeline = self.scene_timeline();
                self.playback.ui(ui, timeline);
                ui.separator();
            }
            self.settings.ui(ui);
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
                self.canvas.scene_changed();
            }
            if ui.button("Save PNG").clicked() {
                self.save_png();
            }
            if let Some(s) = self.canvas.shown() {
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
        let [width, height] = Canvas::size_for(ui);
        let job = Job {
            source: self.source.clone(),
            width,
            height,
            time_ms: self.playback.time_ms(),
            options: self.settings.left.options(),
            split: self.settings.split.map(|s| s.options()),
            revision: self.canvas.revision(),
            probe: self.tools.probe_at(),
        };
        self.canvas.request(job);
        if let Some(response) = self.canvas.image(ui) {
            self.mouse(ui, &response);
            self.canvas
                .decorate(ui, response.rect, &self.settings, self.tools.overlay());
        }
    }

    /// A click probes; drags and the wheel go to the OrbitBehavior, right-button drags to
    /// the example's PickTranslateBehavior if it has one.
    fn mouse(&mut self, ui: &egui::Ui, response: &egui::Response) {
        let interaction = self.interaction();
        let shown = self.canvas.shown();
        if let Some(reaction) = self.navigation.right_drag(
            ui,
            response,
            interaction.and_then(|i| i.right_drag),
            self.scene.as_ref(),
            shown,
        ) {
            self.react(reaction);
            return;
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let at = shown.and_then(|s| s.pixel_at(ui, response.rect, pos));
            self.tools.probe_pixel(at);
            if let Some(at) = at {
                let click = interaction.and_then(|i| i.click);
                let time_ms = self.playback.time_ms();
                self.react(navigation::pick(
                    click,
                    self.scene.as_ref(),
                    shown,
                    at,
                    time_ms,
                ));
            }
        }
        let orbit = self.scene.as_mut().and_then(|s| s.orbit.as_mut());
        let reaction = self
            .navigation
            .orbit(ui, response, self.canvas.shown(), orbit);
        self.react(reaction);
    }

    /// The example's own behaviours (see [`Interaction`]).
    fn interaction(&self) -> Option<Interaction> {
        self.source.lecture().and_then(|l| l.interaction)
    }
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if let Some(frame) = self.canvas.poll() {
            self.receive(&ctx, frame);
        }
        let interaction = self.interaction();
        self.playback
            .tick(self.scene_timeline(), interaction.is_none());
        self.watch.poll(&ctx, &mut self.source);
        let keys = navigation::keys(&ctx, interaction.and_then(|i| i.key), self.scene.as_ref());
        self.react(keys);
        let frame = self.navigation.frame_behaviours(
            &ctx,
            interaction.and_then(|i| i.frame),
            self.scene.as_ref(),
            self.playback.time_ms(),
        );
        self.react(frame);
        egui::Panel::top("toolbar").show(ui, |ui| self.toolbar(ui));
        egui::Panel::left("examples")
            .resizable(true)
            .show(ui, |ui| self.example_list(ui));
        egui::Panel::right("tools")
            .resizable(true)
            .default_size(TOOLS_WIDTH)
            .max_size(2.0 * TOOLS_WIDTH)
            .show(ui, |ui| {
                let clamp = self.settings.left.clamp_attenuation;
                let edits = self.tools.ui(ui, self.scene.as_ref(), clamp);
                self.react(edits);
            });
        egui::CentralPanel::default().show(ui, |ui| self.canvas(ui));
        if self.playback.is_playing() {
            ctx.request_repaint();
        }
        self.automation
            .step(&ctx, &self.canvas, &mut self.playback, &self.source.id());
    }
}
