//! The right-hand panel: which tool it shows (the pixel probe, the scene graph inspector or
//! the plots), and the probe's state: the pixel asked about, its explanation, and the
//! picture of its vectors drawn over the canvas.

use crate::probe_view::{self, ProbeResult};
use crate::ray_tree_view::{self, RayTreeResult};
use crate::scene::Scene;
use eframe::egui;
use j3d_lectures::interaction::Reaction;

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
    /// The radiosity solver's controls.
    Radiosity,
}

impl std::str::FromStr for Tool {
    type Err = String;
    fn from_str(s: &str) -> Result<Tool, String> {
        match s {
            "probe" => Ok(Tool::Probe),
            "scene" => Ok(Tool::Scene),
            "plots" => Ok(Tool::Plots),
            "radiosity" => Ok(Tool::Radiosity),
            _ => Err(format!("no tool '{s}': probe, scene, plots or radiosity")),
        }
    }
}

/// The panel's state.
pub struct Tools {
    tool: Tool,
    /// The canvas pixel to probe.
    probe_at: Option<[u32; 2]>,
    /// The explanation of the probed pixel on screen.
    probe: Option<ProbeResult>,
    /// The probe's vectors, drawn over the canvas.
    overlay: Option<egui::TextureHandle>,
    /// The ray tree of the probed pixel of a ray-traced picture, and its drawing.
    ray_tree: Option<(egui::TextureHandle, RayTreeResult)>,
    /// The nodes the inspector opens next time it shows (the probed shape and the groups
    /// above it), by object id.
    reveal: Vec<usize>,
}

impl Tools {
    /// The panel showing `tool`, probing `probe_at` from the start.
    pub fn new(tool: Tool, probe_at: Option<[u32; 2]>) -> Tools {
        Tools {
            tool,
            probe_at,
            probe: None,
            overlay: None,
            ray_tree: None,
            reveal: Vec::new(),
        }
    }

    /// The pixel the next picture is to explain.
    pub fn probe_at(&self) -> Option<[u32; 2]> {
        self.probe_at
    }

    /// The explanation of the probed pixel on screen.
    pub fn probe(&self) -> Option<&ProbeResult> {
        self.probe.as_ref()
    }

    /// The probe's vectors over the canvas, with the probe they belong to.
    pub fn overlay(&self) -> Option<(&egui::TextureHandle, &ProbeResult)> {
        self.overlay.as_ref().zip(self.probe.as_ref())
    }

    /// The drawing of the probed pixel's ray tree over the canvas, with the tree.
    pub fn ray_tree_overlay(&self) -> Option<(&egui::TextureHandle, &RayTreeResult)> {
        self.ray_tree.as_ref().map(|(t, r)| (t, r))
    }

    /// A click on the canvas: probe that pixel (`None`: off the picture) and show the probe.
    pub fn probe_pixel(&mut self, at: Option<[u32; 2]>) {
        self.probe_at = at;
        self.tool = Tool::Probe;
    }

    /// Forgets the probe (another example is shown).
    pub fn clear_probe(&mut self) {
        self.probe_at = None;
        self.probe = None;
        self.overlay = None;
        self.ray_tree = None;
    }

    /// Takes in the probe (the rasterizer's, or a ray tree) that came with a picture of the
    /// given size.
    pub fn receive(
        &mut self,
        ctx: &egui::Context,
        probe: Option<ProbeResult>,
        ray_tree: Option<RayTreeResult>,
        [w, h]: [u32; 2],
    ) {
        self.ray_tree = ray_tree.and_then(|r| {
            let img = ray_tree_view::overlay(&r, w, h)?;
            let texture = ctx.load_texture("ray tree", img, egui::TextureOptions::LINEAR);
            Some((texture, r))
        });
        self.overlay = probe.as_ref().and_then(|p| {
            let img = probe_view::overlay(&p.arrows, w, h)?;
            Some(ctx.load_texture("probe vectors", img, egui::TextureOptions::LINEAR))
        });
        self.probe = probe;
    }

    /// The panel, for the example's live `scene` (`None` until it arrived); the plots draw
    /// the attenuation with the lecture's clamp when `clamp_attenuation`. Returns what the
    /// inspector's edits did.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        scene: Option<&Scene>,
        clamp_attenuation: bool,
        (radiosity, radiosity_shown): (&mut crate::radiosity_panel::RadiosityPanel, bool),
    ) -> Reaction {
        let mut reaction = Reaction::default();
        // Wrapped: a narrow panel must not push the tabs out of sight.
        ui.horizontal_wrapped(|ui| {
            ui.selectable_value(&mut self.tool, Tool::Probe, "Probe")
                .on_hover_text("the illumination equation at the clicked pixel, term by term");
            ui.selectable_value(&mut self.tool, Tool::Scene, "Scene graph")
                .on_hover_text("the example's graph; light, material and texture fields are live");
            ui.selectable_value(&mut self.tool, Tool::Plots, "Plots")
                .on_hover_text("attenuation, spot falloff and highlight lobes of the scene's lights and materials");
            ui.selectable_value(&mut self.tool, Tool::Radiosity, "Radiosity")
                .on_hover_text("step, play and reset the radiosity solver; its unshot power and hemicube");
        });
        ui.separator();
        // Wide tables scroll sideways instead of widening the panel (and shrinking the canvas).
        egui::ScrollArea::both().show(ui, |ui| match self.tool {
            Tool::Probe if radiosity_shown && radiosity.state().gathered.is_some() => {
                radiosity.probe_ui(ui);
            }
            Tool::Probe if self.ray_tree.is_some() => {
                if let Some((_, r)) = &self.ray_tree {
                    ray_tree_view::panel(ui, r);
                }
                if ui
                    .button("Clear probe")
                    .on_hover_text("forget the probed pixel")
                    .clicked()
                {
                    self.probe_at = None;
                }
            }
            Tool::Probe => match &self.probe {
                Some(p) => {
                    let path = scene
                        .zip(p.shape_id)
                        .and_then(|(s, id)| crate::inspector::path_to(&s.universe, id))
                        .unwrap_or_default();
                    let names: Vec<String> = path.iter().map(|(n, _)| n.clone()).collect();
                    let shown = (!names.is_empty()).then_some(names.as_slice());
                    if probe_view::panel(ui, p, shown) {
                        self.reveal = path.iter().map(|&(_, id)| id).collect();
                        self.tool = Tool::Scene;
                    }
                    if ui
                        .button("Clear probe")
                        .on_hover_text("forget the probed pixel")
                        .clicked()
                    {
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
            Tool::Scene => match scene {
                Some(scene) => {
                    // The probed shape's path is opened once, then the tree is the user's.
                    let reveal = std::mem::take(&mut self.reveal);
                    let edits = crate::inspector::show(ui, &scene.universe, &reveal);
                    reaction = Reaction {
                        changed: edits.changed,
                        message: edits.error,
                    };
                }
                None => {
                    ui.spinner();
                }
            },
            Tool::Radiosity => radiosity.ui(ui, radiosity_shown),
            Tool::Plots => match scene {
                Some(scene) => crate::plots::show(ui, &scene.universe, clamp_attenuation),
                None => {
                    ui.spinner();
                }
            },
        });
        reaction
    }
}
