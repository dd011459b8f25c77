//! The Radiosity tab of the tools panel: step (one shot), play and pause, reset; the
//! ambient term and the wire overlay switched on and off; the mesh and solver settings; the
//! unshot power plotted against the shots (egui_plot); the shooter's hemicube unfolded,
//! which also shows as an inset in the canvas's corner; and, for the probe, where the
//! probed element's radiosity came from.

use crate::radiosity_solver::{Command, DEFAULT_UNTIL, RadiositySolver, SolverState, Status};
use crate::radiosity_view::{Cache, RadiosityView};
use eframe::egui;
use egui_plot::{Line, Plot, PlotPoints};
use j3d_radiosity::{HemicubeFaces, MeshOptions, PatchMesh, SolveSettings, unfold};
use std::sync::{Arc, Mutex};

/// How many contributors the probe lists.
const CONTRIBUTORS: usize = 8;
/// The inset's edge on the canvas, in points.
const INSET: f32 = 180.0;

/// The panel's state and the solver it drives.
pub struct RadiosityPanel {
    solver: RadiositySolver,
    cache: Arc<Mutex<Cache>>,
    /// How the scene is meshed and solved.
    pub settings: SolveSettings,
    /// Show the ambient term of the unshot light.
    pub ambient: bool,
    /// Draw the patch mesh over the picture.
    pub wire: bool,
    /// The exposure of the picture.
    pub exposure: f32,
    /// Play stops at this residual.
    pub until: f64,
    /// The last state read, once per frame.
    state: SolverState,
    /// The unfolded hemicube on screen, and the faces it was made from.
    hemicube: Option<(Arc<HemicubeFaces>, egui::TextureHandle)>,
}

impl RadiosityPanel {
    /// The panel with its solver thread, which repaints `ctx` when it publishes.
    pub fn new(ctx: &egui::Context) -> RadiosityPanel {
        let wake = ctx.clone();
        RadiosityPanel {
            solver: RadiositySolver::spawn(move || wake.request_repaint()),
            cache: Arc::default(),
            settings: SolveSettings {
                mesh: MeshOptions {
                    patch_area: 0.04,
                    element_subdivision: 2,
                },
                hemicube: 128,
                direct_light: false,
            },
            ambient: true,
            wire: false,
            exposure: 1.0,
            until: DEFAULT_UNTIL,
            state: SolverState::default(),
            hemicube: None,
        }
    }

    /// The solver.
    pub fn solver(&self) -> &RadiositySolver {
        &self.solver
    }

    /// The solver's state as last read.
    pub fn state(&self) -> &SolverState {
        &self.state
    }

    /// What the next picture asks of radiosity, when a half of the canvas (`halves`: the
    /// left or whole canvas, the right half) shows it; the solution is kept in `side_file`.
    pub fn view(
        &mut self,
        halves: [bool; 2],
        side_file: Option<std::path::PathBuf>,
    ) -> Option<RadiosityView> {
        self.state = self.solver.state();
        (halves[0] || halves[1]).then(|| RadiosityView {
            solver: self.solver.clone(),
            halves,
            settings: self.settings,
            ambient: self.ambient,
            wire: self.wire,
            exposure: self.exposure,
            version: self.state.version,
            side_file,
            cache: self.cache.clone(),
        })
    }

    /// The shooter's hemicube, unfolded, as a texture (made again when it changed).
    fn hemicube_texture(&mut self, ctx: &egui::Context) -> Option<&egui::TextureHandle> {
        let (faces, mesh) = (self.state.hemicube.clone()?, self.state.mesh.clone()?);
        if self
            .hemicube
            .as_ref()
            .is_none_or(|(f, _)| !Arc::ptr_eq(f, &faces))
        {
            let img = unfold(&faces, self.state.resolution, |id| patch_colour(&mesh, id));
            let size = [img.width() as usize, img.height() as usize];
            let pixels = egui::ColorImage::from_rgb(size, img.as_raw());
            let texture = ctx.load_texture("hemicube", pixels, egui::TextureOptions::NEAREST);
            self.hemicube = Some((faces, texture));
        }
        self.hemicube.as_ref().map(|(_, t)| t)
    }

    /// The shooter's hemicube in the top right corner of the canvas drawn in `rect`.
    pub fn inset(&mut self, ui: &egui::Ui, rect: egui::Rect) {
        let Some(t) = self.hemicube_texture(ui.ctx()) else {
            return;
        };
        let edge = INSET.min(rect.width() / 3.0).min(rect.height() / 2.0);
        let at = egui::Rect::from_min_size(
            egui::pos2(rect.max.x - edge - 8.0, rect.min.y + 8.0),
            egui::vec2(edge, edge),
        );
        let painter = ui.painter_at(rect);
        painter.rect_filled(at.expand(2.0), 2.0, egui::Color32::from_black_alpha(200));
        let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
        painter.image(t.id(), at, uv, egui::Color32::WHITE);
        painter.text(
            at.left_bottom() + egui::vec2(2.0, -2.0),
            egui::Align2::LEFT_BOTTOM,
            format!("hemicube of patch {}", self.state.shooter.unwrap_or(0)),
            egui::FontId::proportional(11.0),
            egui::Color32::WHITE,
        );
    }

    /// A ring around the probed pixel `at` of the picture drawn in `rect` (`per_pixel`
    /// points a pixel), while the probe explains a radiosity element.
    pub fn probe_marker(
        &self,
        ui: &egui::Ui,
        rect: egui::Rect,
        at: Option<[u32; 2]>,
        per_pixel: f32,
    ) {
        let (Some([x, y]), Some(_)) = (at, &self.state.gathered) else {
            return;
        };
        let centre = rect.min + egui::vec2(x as f32 + 0.5, y as f32 + 0.5) * per_pixel;
        let painter = ui.painter_at(rect);
        painter.circle_stroke(centre, 7.0, egui::Stroke::new(3.0, egui::Color32::BLACK));
        painter.circle_stroke(centre, 7.0, egui::Stroke::new(1.5, egui::Color32::YELLOW));
    }

    /// The tab: controls, settings, the plot, the hemicube.
    pub fn ui(&mut self, ui: &mut egui::Ui, shown: bool) {
        if !shown {
            ui.label(
                "Tick \"radiosity\" in the renderer menu to solve the scene by progressive \
                 refinement and draw the solution.",
            );
        }
        let state = self.state.clone();
        ui.label(status_text(&state));
        if let Some(note) = &state.note {
            ui.weak(note);
        }
        ui.add_enabled_ui(state.mesh.is_some(), |ui| {
            ui.horizontal(|ui| {
                if ui
                    .button("Step (1 shot)")
                    .on_hover_text("one shot: the patch with the most unshot power")
                    .clicked()
                {
                    self.solver.send(Command::Step);
                }
                if state.status == Status::Playing {
                    if ui.button("Pause").on_hover_text("stop shooting").clicked() {
                        self.solver.send(Command::Pause);
                    }
                } else if ui
                    .button("Play")
                    .on_hover_text("shoot until the residual is reached")
                    .clicked()
                {
                    self.solver.send(Command::Play(self.until));
                }
                if ui
                    .button("Reset")
                    .on_hover_text("back to B = E, nothing shot (the form factors are kept)")
                    .clicked()
                {
                    self.solver.send(Command::Reset);
                }
            });
        });
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.ambient, "ambient term")
                .on_hover_text(
                    "add ρ times the ambient term (the unshot power spread over the scene) to \
                 the picture of the unconverged solution",
                );
            ui.checkbox(&mut self.wire, "patch mesh")
                .on_hover_text("draw the patches' edges over the picture");
        });
        ui.checkbox(
            &mut self.settings.direct_light,
            "light nodes as direct light",
        )
        .on_hover_text(
            "the first bounce from the scene's directional, point and spot lights, with \
                 shadow rays, shot on as unshot light (a change solves again)",
        );
        egui::Grid::new("radiosity settings").show(ui, |ui| {
            ui.label("play until residual");
            ui.add(
                egui::DragValue::new(&mut self.until)
                    .range(1e-6..=0.5)
                    .speed(1e-4)
                    .max_decimals(6),
            );
            ui.end_row();
            ui.label("exposure");
            ui.add(
                egui::DragValue::new(&mut self.exposure)
                    .range(0.01..=100.0)
                    .speed(0.01),
            );
            ui.end_row();
            ui.label("patch area").on_hover_text(
                "the largest patch, in virtual-world units² (a change solves again)",
            );
            ui.add(
                egui::DragValue::new(&mut self.settings.mesh.patch_area)
                    .range(1e-4..=100.0)
                    .speed(0.001)
                    .max_decimals(4),
            );
            ui.end_row();
            ui.label("elements per patch edge");
            ui.add(egui::DragValue::new(&mut self.settings.mesh.element_subdivision).range(1..=4));
            ui.end_row();
            ui.label("hemicube resolution");
            if ui
                .add(egui::DragValue::new(&mut self.settings.hemicube).range(16..=512))
                .on_hover_text("cells along the top face's edge (even)")
                .changed()
            {
                self.settings.hemicube += self.settings.hemicube % 2;
            }
            ui.end_row();
        });
        if let Some(mesh) = &state.mesh {
            ui.label(format!(
                "{} patches, {} elements · {} shots · residual {:.2e}",
                mesh.patches.len(),
                mesh.elements.len(),
                state.iterations,
                state.residual
            ));
        }
        ui.strong("Unshot power / emitted power, against the shots");
        let points: PlotPoints = state
            .history
            .iter()
            .map(|&[i, r]| [i, r.max(1e-12).log10()])
            .collect();
        Plot::new("unshot")
            .height(150.0)
            .include_y(0.0)
            .include_x(0.0)
            .allow_scroll(false)
            .x_axis_label("shots")
            .y_axis_label("residual")
            .y_axis_formatter(|mark, _| format!("1e{}", mark.value))
            .label_formatter(|pos| {
                let p = match pos {
                    egui_plot::HoverPosition::NearDataPoint { position, .. }
                    | egui_plot::HoverPosition::Elsewhere { position } => position,
                };
                Some(format!("shot {:.0}\nresidual {:.2e}", p.x, 10f64.powf(p.y)))
            })
            .show(ui, |p| p.line(Line::new("residual (log scale)", points)));
        if let Some(t) = self.hemicube_texture(ui.ctx()) {
            ui.strong(format!(
                "Hemicube of the shooter, patch {} (unfolded; a colour per patch)",
                state.shooter.unwrap_or(0)
            ));
            ui.image((t.id(), egui::vec2(160.0, 160.0)));
        }
        ui.separator();
        if state.gathered.is_some() {
            self.probe_ui(ui);
        } else {
            ui.label("Click the picture: the probe shows where that element's light came from.");
        }
    }

    /// The probed element's radiosity and its largest contributors, if the probe is on a
    /// radiosity picture.
    pub fn probe_ui(&self, ui: &mut egui::Ui) {
        let Some(g) = &self.state.gathered else {
            return;
        };
        let rgb = |v: glam::Vec3| format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z);
        ui.strong(format!(
            "Radiosity: element {} of patch {}",
            g.element, g.patch
        ));
        egui::Grid::new("gathered").striped(true).show(ui, |ui| {
            for (name, value) in [
                ("B (radiosity)", g.radiosity),
                ("E (emission)", g.emission),
                ("direct (light nodes)", g.direct),
                ("ρ (reflectance)", g.reflectance),
                ("B − E − direct (gathered)", g.gathered()),
                ("Σ contributions", g.total()),
            ] {
                ui.label(name);
                ui.monospace(rgb(value));
                ui.end_row();
            }
        });
        ui.label(format!(
            "{} patches have sent it light; the largest, ρ_j · S_i · F_ji (S_i: what patch \
             i has shot so far, F_ji by reciprocity from the shooter's hemicube):",
            g.contributions.len()
        ));
        egui::Grid::new("contributors")
            .striped(true)
            .show(ui, |ui| {
                for h in ["patch", "F_ji", "S_i", "ρ_j S_i F_ji"] {
                    ui.strong(h);
                }
                ui.end_row();
                for c in g.contributions.iter().take(CONTRIBUTORS) {
                    ui.label(c.patch.to_string());
                    ui.monospace(format!("{:.5}", c.form_factor));
                    ui.monospace(rgb(c.shot));
                    ui.monospace(rgb(c.radiosity));
                    ui.end_row();
                }
            });
    }
}

/// What the solver is doing, in words.
fn status_text(state: &SolverState) -> String {
    match &state.status {
        Status::NoScene => "no scene yet".into(),
        Status::Meshing => "meshing the scene…".into(),
        Status::Paused => "paused".into(),
        Status::Playing => "shooting…".into(),
        Status::Converged => "converged".into(),
        Status::Failed(e) => format!("cannot solve: {e}"),
    }
}

/// A colour for the patch of element `id` (dark grey for nothing): its index hashed to a
/// hue, so that neighbouring patches differ.
fn patch_colour(mesh: &PatchMesh, id: Option<u32>) -> [u8; 3] {
    let Some(patch) = id
        .and_then(|e| mesh.elements.get(e as usize))
        .map(|e| e.patch)
    else {
        return [24, 24, 24];
    };
    let h = patch.wrapping_mul(2_654_435_761);
    let hue = (h >> 8) as f32 / 16_777_216.0;
    let c = egui::ecolor::Hsva::new(hue, 0.65, 0.95, 1.0).to_srgb();
    [c[0], c[1], c[2]]
}
