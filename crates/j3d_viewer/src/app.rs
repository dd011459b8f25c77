//! The viewer's window: a toolbar on one line (the panels' switches, the shading switches,
//! Reset view, Save PNG), the examples by topic on the left, the picture in the middle with
//! the timeline under it, the teaching tools on the right (pixel probe, scene graph
//! inspector, plots) and a status bar at the bottom (messages, errors, render time). Every
//! control keeps its place whatever the example: what does not apply is disabled, not
//! hidden. The side panels fold away and resize, and never leave the canvas less than
//! [`CANVAS_SHARE`] of the window's width.
//!
//! On the picture: a click probes the pixel; left, right and middle drags and the wheel
//! navigate as the examples' OrbitBehavior does. Space plays and pauses, the arrow keys
//! step, F1 or ? shows the shortcuts.
//!
//! [`ViewerApp`] lays the window out and passes what happens between its parts, whose state
//! lives in their own modules: [`crate::playback`] (the clock), [`crate::settings`] (the
//! renderer switches), [`crate::canvas`] (the picture), [`crate::scene`] (the live universe),
//! [`crate::navigation`] (input on the canvas), [`crate::tools`] (the right-hand panel),
//! [`crate::watch`] (scene files read again) and [`crate::automation`] (the command-line
//! screenshot and frame-rate runs).

use crate::automation::Automation;
use crate::canvas::{Canvas, Shown};
use crate::gbuffer_view::FrameView;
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

/// The width of the tools panel, in points, when the window has room for it.
const TOOLS_WIDTH: f32 = 440.0;
/// The width of the examples panel, in points, when the window has room for it.
const EXAMPLES_WIDTH: f32 = 190.0;
/// The least share of the window's width the canvas keeps: the side panels together take
/// at most the rest, less the central panel's margins.
pub const CANVAS_SHARE: f32 = 0.6;

/// The shortcuts, as the sheet (F1 or ?) lists them.
const SHORTCUTS: &[(&str, &str)] = &[
    (
        "click",
        "probe the pixel: its illumination equation, term by term",
    ),
    ("drag", "orbit the view (OrbitBehavior)"),
    (
        "right-drag",
        "pan the view, or move the picked object in examples that pick",
    ),
    ("middle-drag or wheel", "zoom"),
    ("Space", "play or pause the animation"),
    (
        "Left / Right arrow",
        "step the animation back or on (unless the example flies with the arrow keys)",
    ),
    ("F1 or ?", "show or hide this sheet"),
];

/// How much a status message matters: errors and warnings are highlighted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// What happened (a file saved, an object picked).
    Info,
    /// The picture is drawn, but something in the scene is not as written.
    Warning,
    /// Something failed: the scene file, an edit, the renderer.
    Error,
}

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
    /// The G-buffer view, deferred shading and shadow map the canvas starts with.
    pub start: crate::settings::StartViews,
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
    /// The status line and how much it matters.
    status: (String, Level),
    /// The warnings of the last picture, said again only when they change (an animation
    /// would otherwise repeat them over every other message).
    frame_warnings: Vec<String>,
    /// Whether the examples panel is open.
    examples_open: bool,
    /// Whether the tools panel is open.
    tools_open: bool,
    /// Whether the shortcut sheet is open.
    shortcuts_open: bool,
    /// Where the toolbar was last drawn (points).
    toolbar_rect: Option<egui::Rect>,
    /// The scene file the viewer was opened on, listed first so that it stays one click
    /// away when a lecture example is shown.
    opened_file: Option<Source>,
    /// The radiosity solver and its tab.
    radiosity: crate::radiosity_panel::RadiosityPanel,
    /// The picked light's shadow map over the picture.
    shadow: Option<crate::shadow_view::ShadowOverlay>,
    /// Pick the first light that casts shadows once the scene arrives (`--shadow-map`).
    pick_first_shadow: bool,
}

impl ViewerApp {
    /// A viewer drawing into `ctx`; an unknown example name is an error.
    pub fn new(ctx: &egui::Context, options: ViewerOptions) -> Result<ViewerApp, String> {
        let source = match &options.lecture {
            None => Source::Lecture(&LECTURES[0]),
            Some(name) => Source::find(name)?,
        };
        let automation = Automation::new(options.screenshot, options.measure_fps);
        let opened_file = matches!(source, Source::File { .. }).then(|| source.clone());
        let mut settings = CanvasSettings::new(options.split).starting_with(&options.start);
        let radiosity = crate::radiosity_panel::RadiosityPanel::new(ctx);
        // The Radiosity tab first: the radiosity picture, solving from the start.
        if options.tool == Tool::Radiosity {
            settings.left.radiosity = true;
            radiosity
                .solver()
                .send(crate::radiosity_solver::Command::Play(radiosity.until));
        }
        Ok(ViewerApp {
            // A screenshot shows the example at t = 0, paused, so that it is reproducible.
            playback: Playback::new(
                source.animated() && !automation.takes_screenshot() && source.lecture().is_some(),
                wraps(&source),
            ),
            title: source
                .lecture()
                .map_or_else(String::new, |l| l.title.to_string()),
            watch: FileWatch::default(),
            source,
            settings,
            pick_first_shadow: options.start.shadow_map,
            canvas: Canvas::new(ctx),
            scene: None,
            tools: Tools::new(options.tool, options.probe),
            navigation: Navigation::default(),
            automation,
            status: (String::new(), Level::Info),
            frame_warnings: Vec::new(),
            examples_open: true,
            tools_open: true,
            shortcuts_open: false,
            toolbar_rect: None,
            opened_file,
            radiosity,
            shadow: None,
        })
    }

    /// What is being shown.
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The status line (errors, warnings, saved files).
    pub fn status(&self) -> &str {
        &self.status.0
    }

    /// How much the status line matters.
    pub fn status_level(&self) -> Level {
        self.status.1
    }

    /// Where the toolbar was last drawn, in points.
    pub fn toolbar_rect(&self) -> Option<egui::Rect> {
        self.toolbar_rect
    }

    /// Whether a light's shadow map is shown over the picture.
    pub fn shadow_inset_shown(&self) -> bool {
        self.shadow.is_some()
    }

    /// Whether the shortcut sheet is open.
    pub fn shortcuts_open(&self) -> bool {
        self.shortcuts_open
    }

    /// Whether the animation clock runs.
    pub fn is_playing(&self) -> bool {
        self.playback.is_playing()
    }

    fn say(&mut self, text: impl Into<String>, level: Level) {
        self.status = (text.into(), level);
    }

    /// How the command-line runs (`--screenshot`, `--measure-fps`) ended.
    pub fn outcome(&self) -> crate::automation::Outcome {
        self.automation.outcome()
    }

    /// Shows another example or scene file from its start.
    pub fn select(&mut self, source: Source) {
        if source != self.source {
            self.playback =
                Playback::new(source.lecture().is_some_and(|l| l.animated), wraps(&source));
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
    /// first loop, or its end when it stops), at least one second; for an interactive
    /// example, whose clock does not loop, at least the time itself.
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

    /// The radiosity solver and its tab.
    pub fn radiosity(&self) -> &crate::radiosity_panel::RadiosityPanel {
        &self.radiosity
    }

    /// Whether the picture shows what radiosity will show: no half shows it, or the solver
    /// has stopped (converged, paused, or failed) and the picture is of its last state.
    fn radiosity_settled(&self) -> bool {
        if !self.radiosity_halves().contains(&true) {
            return true;
        }
        use crate::radiosity_solver::Status;
        let state = self.radiosity.state();
        let stopped = matches!(
            state.status,
            Status::Converged | Status::Paused | Status::Failed(_)
        );
        let shown = self.canvas.shown().and_then(|s| s.job.radiosity.as_ref());
        stopped && shown.is_some_and(|r| r.version == state.version)
    }

    /// Where a scene file's radiosity solution is kept: beside it, `.radiosity` for `.ron`.
    fn side_file(&self) -> Option<PathBuf> {
        match &self.source {
            Source::File { path, .. } => Some(path.with_extension("radiosity")),
            Source::Lecture(_) => None,
        }
    }

    /// Which halves of the canvas (left or whole, right) show radiosity.
    fn radiosity_halves(&self) -> [bool; 2] {
        let right = self.settings.split.is_some_and(|s| s.radiosity);
        [self.settings.left.radiosity, right]
    }

    /// What input or an edit did: a new picture when the scene changed, and the status line
    /// (a message at `level`).
    fn react(&mut self, reaction: Reaction, level: Level) {
        if let Some(message) = reaction.message {
            self.say(message, level);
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
                self.say(e, Level::Error);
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
                    if std::mem::take(&mut self.pick_first_shadow) {
                        crate::shadow_view::pick_first_caster(ctx, &scene.universe);
                    }
                    self.scene = Some(scene);
                    // A new scene's warnings are said even when they match the last one's.
                    self.frame_warnings.clear();
                }
                Err(e) => self.say(e, Level::Error),
            }
        }
        if r.warnings != self.frame_warnings {
            // A behaviour that could not write, a graph cut short, a shininess drawn
            // otherwise than written: said, not silently lost.
            if !r.warnings.is_empty() {
                self.say(r.warnings.join("; "), Level::Warning);
            }
            self.frame_warnings = r.warnings.clone();
        }
        let size = [r.image.width(), r.image.height()];
        self.tools.receive(ctx, r.probe, r.ray_tree, size);
        self.shadow = r
            .shadow
            .as_ref()
            .map(|s| crate::shadow_view::ShadowOverlay::new(ctx, s, size));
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
        let name = PathBuf::from(format!(
            "{}_t{}.png",
            self.source.id(),
            self.playback.time_ms().round()
        ));
        // The full path, so that the file can be found.
        let path = std::path::absolute(&name).unwrap_or(name);
        // Written beside the target and renamed over it once complete (j3d_output): a
        // failure leaves an earlier file of the same name as it was.
        let written = j3d_output::PictureFile::new(&path)
            .and_then(|file| file.write(&image::DynamicImage::ImageRgba8(img.clone())));
        match written {
            Ok(()) => self.say(format!("saved {}", path.display()), Level::Info),
            Err(e) => self.say(
                format!("cannot write {}: {e}", path.display()),
                Level::Error,
            ),
        }
    }

    /// The toolbar, on one line: the panels' switches, the renderer switches, Reset view,
    /// Save PNG and the shortcut sheet, each always in its place.
    fn toolbar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.spacing_mut().item_spacing.x = 5.0;
            ui.toggle_value(&mut self.examples_open, "Examples")
                .on_hover_text("show or hide the list of examples");
            ui.separator();
            self.settings.ui(ui);
            ui.separator();
            if ui
                .add_enabled(self.scene.is_some(), egui::Button::new("Reset view"))
                .on_hover_text("back to the example's own view (drags and the wheel move it)")
                .clicked()
                && let Some(scene) = &mut self.scene
            {
                if let Err(e) = scene.reset_view() {
                    self.say(e, Level::Error);
                }
                self.canvas.scene_changed();
            }
            if ui
                .add_enabled(
                    self.canvas.picture().is_some(),
                    egui::Button::new("Save PNG"),
                )
                .on_hover_text("save the picture as it is drawn, in the current folder")
                .clicked()
            {
                self.save_png();
            }
            ui.toggle_value(&mut self.shortcuts_open, "?")
                .on_hover_text("the mouse and keyboard shortcuts (F1)");
            ui.toggle_value(&mut self.tools_open, "Tools")
                .on_hover_text("show or hide the probe, the scene graph inspector and the plots");
        });
    }

    /// The status bar: the message (errors and warnings highlighted) on the left, the
    /// picture's size and timings on the right.
    fn status_bar(&mut self, ui: &mut egui::Ui) {
        let timings = self.canvas.shown().map(|s| {
            format!(
                "{}×{} · render {:.1} ms · {:.0} fps",
                s.job.width,
                s.job.height,
                s.render_ms,
                self.frames_per_second()
            )
        });
        let (text, level) = &self.status;
        egui::Sides::new().shrink_left().truncate().show(
            ui,
            |ui| {
                let visuals = ui.visuals();
                let message = match level {
                    Level::Info => egui::RichText::new(text),
                    Level::Warning => egui::RichText::new(text)
                        .color(visuals.warn_fg_color)
                        .background_color(visuals.warn_fg_color.gamma_multiply(0.12)),
                    Level::Error => egui::RichText::new(text)
                        .strong()
                        .color(visuals.error_fg_color)
                        .background_color(visuals.error_fg_color.gamma_multiply(0.12)),
                };
                ui.label(message).on_hover_text(text.as_str());
            },
            |ui| {
                if let Some(t) = timings {
                    ui.label(t)
                        .on_hover_text("the canvas in pixels, the renderer's time for the picture, pictures shown per second");
                }
            },
        );
    }

    /// The shortcut sheet (F1 or ?).
    fn shortcut_sheet(&mut self, ctx: &egui::Context) {
        egui::Window::new("Shortcuts")
            .open(&mut self.shortcuts_open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
            .show(ctx, |ui| {
                egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                    for (key, what) in SHORTCUTS {
                        ui.strong(*key);
                        ui.label(*what);
                        ui.end_row();
                    }
                });
            });
    }

    /// Space, the arrow keys, F1 and ? (not while a text field has the keyboard); the
    /// arrow keys stay the example's when it flies with them.
    fn shortcuts(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let animated = self.source.animated();
        let arrows_free = self.interaction().is_none_or(|i| i.key.is_none());
        let timeline = self.scene_timeline();
        let events = ctx.input(|i| i.events.clone());
        for e in events {
            match e {
                egui::Event::Key {
                    key, pressed: true, ..
                } => match key {
                    egui::Key::Space if animated => self.playback.toggle(),
                    egui::Key::ArrowRight if animated && arrows_free => {
                        self.playback.step(1.0, timeline)
                    }
                    egui::Key::ArrowLeft if animated && arrows_free => {
                        self.playback.step(-1.0, timeline)
                    }
                    egui::Key::F1 => self.shortcuts_open = !self.shortcuts_open,
                    egui::Key::Escape => self.shortcuts_open = false,
                    _ => {}
                },
                egui::Event::Text(t) if t == "?" => self.shortcuts_open = !self.shortcuts_open,
                _ => {}
            }
        }
    }

    fn example_list(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            if let Some(file) = self.opened_file.clone() {
                ui.strong("Scene file");
                let selected = matches!(&self.source, Source::File { .. });
                if ui
                    .selectable_label(selected, file.name())
                    .on_hover_text(
                        "the scene file the viewer was opened on (read again when it changes)",
                    )
                    .clicked()
                    && !selected
                {
                    self.select(file);
                }
                ui.separator();
            }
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

    /// The central panel: what is shown, the picture, and the timeline under it.
    fn centre(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.strong(self.source.name());
            ui.add(egui::Label::new(&self.title).truncate());
        });
        egui::Panel::bottom("timeline")
            .show_separator_line(false)
            .show(ui, |ui| {
                let timeline = self.scene_timeline();
                let animated = self.source.animated();
                self.playback.ui(ui, timeline, animated);
            });
        self.canvas(ui);
    }

    fn canvas(&mut self, ui: &mut egui::Ui) {
        let ([width, height], scale) = Canvas::size_for(ui);
        let job = Job {
            source: self.source.clone(),
            width,
            height,
            scale,
            time_ms: self.playback.time_ms(),
            options: self.settings.left.options(),
            split: self.settings.split.map(|s| s.options()),
            ray_trace: self.settings.left.ray_trace_options(),
            split_ray_trace: self.settings.split.and_then(|s| s.ray_trace_options()),
            revision: self.canvas.revision(),
            probe: self.tools.probe_at(),
            radiosity: self
                .radiosity
                .view(self.radiosity_halves(), self.side_file()),
            views: [
                self.settings.left.view,
                self.settings
                    .split
                    .map_or(self.settings.left.view, |s| s.view),
            ],
            shadow_light: crate::shadow_view::picked_light(ui.ctx()),
        };
        self.canvas.request(job);
        if let Some(response) = self.canvas.image(ui) {
            self.mouse(ui, &response);
            // While the pointer is over the picture (so that a screenshot shows the
            // picture alone).
            let hint = response.hovered().then(|| {
                let right_drag = if self.interaction().is_some_and(|i| i.right_drag.is_some()) {
                    "right-drag moves the object"
                } else {
                    "right-drag pans"
                };
                format!("drag orbits · {right_drag} · wheel zooms · click probes · F1 shortcuts")
            });
            self.canvas.decorate(
                ui,
                response.rect,
                &self.settings,
                self.tools.overlay(),
                hint.as_deref(),
            );
            if self.radiosity_halves().contains(&true) {
                self.radiosity.inset(ui, response.rect);
                let ppp = ui.ctx().pixels_per_point();
                let per_pixel = self
                    .canvas
                    .shown()
                    .map_or(1.0 / ppp, |s| s.points_per_pixel(ppp));
                let at = self.tools.probe_at();
                self.radiosity
                    .probe_marker(ui, response.rect, at, per_pixel);
            }
            if let (Some(tree), Some(shown)) = (self.tools.ray_tree_overlay(), self.canvas.shown())
            {
                let per_pixel = shown.points_per_pixel(ui.ctx().pixels_per_point());
                crate::ray_tree_view::decorate(ui, response.rect, per_pixel, tree);
            }
            if let Some(s) = &self.shadow {
                s.paint(ui, response.rect);
            }
            let views = [Some(self.settings.left), self.settings.split];
            if views
                .iter()
                .flatten()
                .any(|s| s.view == FrameView::ShadeCount)
            {
                crate::gbuffer_view::paint_legend(ui, response.rect);
            }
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
            self.react(reaction, Level::Info);
            return;
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let at = shown.and_then(|s| s.pixel_at(ui, response.rect, pos));
            self.tools.probe_pixel(at);
            // The probe shows in the tools panel.
            self.tools_open = true;
            if let Some(at) = at {
                let click = interaction.and_then(|i| i.click);
                let time_ms = self.playback.time_ms();
                self.react(
                    navigation::pick(click, self.scene.as_ref(), shown, at, time_ms),
                    Level::Info,
                );
            }
        }
        let orbit = self.scene.as_mut().and_then(|s| s.orbit.as_mut());
        let reaction = self
            .navigation
            .orbit(ui, response, self.canvas.shown(), orbit);
        self.react(reaction, Level::Info);
    }

    /// The example's own behaviours (see [`Interaction`]).
    fn interaction(&self) -> Option<Interaction> {
        self.source.lecture().and_then(|l| l.interaction)
    }
}

/// Whether the example's clock loops over its timeline: not for an interactive one, whose
/// clicks and collisions start alphas at "now" (going back would undo them).
fn wraps(source: &Source) -> bool {
    source.lecture().is_none_or(|l| l.interaction.is_none())
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if let Some(frame) = self.canvas.poll(&ctx) {
            self.receive(&ctx, frame);
        }
        let interaction = self.interaction();
        self.playback.tick(self.scene_timeline());
        self.watch.poll(&ctx, &mut self.source);
        self.shortcuts(&ctx);
        let keys = navigation::keys(&ctx, interaction.and_then(|i| i.key), self.scene.as_ref());
        self.react(keys, Level::Info);
        let frame = self.navigation.frame_behaviours(
            &ctx,
            interaction.and_then(|i| i.frame),
            self.scene.as_ref(),
            self.playback.time_ms(),
        );
        self.react(frame, Level::Info);
        // The side panels share what the canvas leaves: 30 % for the examples, 70 % for
        // the tools.
        let window = ui.max_rect().width();
        let sides = ((1.0 - CANVAS_SHARE) * window - 24.0).max(0.0);
        let toolbar = egui::Panel::top("toolbar").show(ui, |ui| self.toolbar(ui));
        self.toolbar_rect = Some(toolbar.response.rect);
        egui::Panel::bottom("status").show(ui, |ui| self.status_bar(ui));
        let examples_max = (sides * 0.3).max(60.0);
        let mut examples_open = self.examples_open;
        egui::Panel::left("examples")
            .resizable(true)
            .default_size(EXAMPLES_WIDTH.min(examples_max))
            .size_range(60.0..=examples_max)
            .show_collapsible(ui, &mut examples_open, |ui| self.example_list(ui));
        self.examples_open = examples_open;
        let tools_max = (sides * 0.7).max(120.0);
        let mut tools_open = self.tools_open;
        egui::Panel::right("tools")
            .resizable(true)
            .default_size(TOOLS_WIDTH.min(tools_max))
            .size_range(120.0..=tools_max)
            .show_collapsible(ui, &mut tools_open, |ui| {
                let clamp = self.settings.left.clamp_attenuation;
                let shown = self.radiosity_halves().contains(&true);
                let edits =
                    self.tools
                        .ui(ui, self.scene.as_ref(), clamp, (&mut self.radiosity, shown));
                self.react(edits, Level::Error);
            });
        self.tools_open = tools_open;
        egui::CentralPanel::default().show(ui, |ui| self.centre(ui));
        self.shortcut_sheet(&ctx);
        if self.playback.is_playing() {
            ctx.request_repaint();
        }
        let ready = self.radiosity_settled();
        self.automation.step(
            &ctx,
            &self.canvas,
            &mut self.playback,
            (&self.source.id(), ready),
        );
    }
}
