//! The renderer switches the toolbar sets: the shading switch (which also offers the ray
//! tracer), the specular model and the renderer menu (the lecture's attenuation clamp,
//! shadow maps, the ray tracer's depth and samples), for the whole canvas or for each half
//! of a split canvas.

use crate::gbuffer_view::FrameView;
use eframe::egui;
use j3d_core::ShadeModel;
use j3d_raytrace::RayTraceOptions;
use j3d_render::RenderOptions;
use j3d_render::SpecularModel;

/// The shading switch: the scene's own ColoringAttributes, or one model for every shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
    /// What the example sets (Java 3D's picture).
    AsInScene,
    /// One model for every lit shape.
    Override(ShadeModel),
    /// Recursive (Whitted) ray tracing of the same scene (j3d_raytrace, with shadow rays,
    /// at the depth and samples of [`Settings`]).
    RayTraced,
}

impl std::str::FromStr for Shading {
    type Err = String;
    fn from_str(s: &str) -> Result<Shading, String> {
        match s {
            "scene" => Ok(Shading::AsInScene),
            "flat" => Ok(Shading::Override(ShadeModel::Flat)),
            "gouraud" => Ok(Shading::Override(ShadeModel::Gouraud)),
            "phong" => Ok(Shading::Override(ShadeModel::Phong)),
            "raytraced" => Ok(Shading::RayTraced),
            _ => Err(format!(
                "no shading '{s}': scene, flat, gouraud, phong or raytraced"
            )),
        }
    }
}

impl Shading {
    /// What the choice does, for its tooltip.
    fn tooltip(self) -> &'static str {
        match self {
            Shading::AsInScene => "each shape as its ColoringAttributes say (Java 3D's picture)",
            Shading::Override(ShadeModel::Flat) => "one colour per triangle",
            Shading::Override(ShadeModel::Gouraud) => {
                "lit at the vertices, colours interpolated across the triangle"
            }
            Shading::Override(ShadeModel::Phong) => {
                "normals interpolated, lit at every pixel (not in Java 3D)"
            }
            Shading::RayTraced => {
                "recursive ray tracing (depth and samples in the renderer menu): shadow rays, and \
                 reflection and refraction by the shapes' OpticalAttributes (not in Java 3D; \
                 docs/ray-tracing.md)"
            }
        }
    }

    fn label(self) -> &'static str {
        match self {
            Shading::AsInScene => "as in the scene",
            Shading::Override(ShadeModel::Flat) => "flat",
            Shading::Override(ShadeModel::Gouraud) => "Gouraud",
            Shading::Override(ShadeModel::Phong) => "Phong (per pixel)",
            Shading::RayTraced => "ray traced",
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
    /// Shadow maps in the rasterizer ([`RenderOptions::shadows`]).
    pub shadows: bool,
    /// Deferred shading ([`RenderOptions::deferred`]).
    pub deferred: bool,
    /// What the canvas shows: the picture, a G-buffer channel or the shade counts.
    pub view: FrameView,
    /// The ray tracer's depth, [`DEPTHS`] ([`RayTraceOptions::depth`]).
    pub depth: u32,
    /// The ray tracer's `n × n` samples per pixel, [`SAMPLES`] ([`RayTraceOptions::samples`]).
    pub samples: u32,
    /// Draw the radiosity solution instead (the Radiosity tab drives the solver).
    pub radiosity: bool,
}

/// The ray tracer's depths the renderer menu offers.
pub const DEPTHS: std::ops::RangeInclusive<u32> = 1..=64;
/// The ray tracer's samples per pixel (`n` of `n × n`) the renderer menu offers.
pub const SAMPLES: std::ops::RangeInclusive<u32> = 1..=8;

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            shading: Shading::AsInScene,
            specular: SpecularModel::HalfVector,
            clamp_attenuation: false,
            shadows: false,
            deferred: false,
            view: FrameView::Picture,
            depth: RayTraceOptions::default().depth,
            samples: RayTraceOptions::default().samples,
            radiosity: false,
        }
    }
}

impl Settings {
    /// The renderer's options for these settings.
    pub fn options(&self) -> RenderOptions {
        RenderOptions {
            shade_override: match self.shading {
                Shading::AsInScene | Shading::RayTraced => None,
                Shading::Override(m) => Some(m),
            },
            specular: self.specular,
            clamp_attenuation: self.clamp_attenuation,
            shadows: self.shadows,
            deferred: self.deferred,
            count_shading: self.view == FrameView::ShadeCount,
            ..RenderOptions::default()
        }
    }

    /// The ray tracer's options when these settings ray trace.
    pub fn ray_trace_options(&self) -> Option<RayTraceOptions> {
        (self.shading == Shading::RayTraced).then(|| RayTraceOptions {
            specular: self.specular,
            clamp_attenuation: self.clamp_attenuation,
            depth: self.depth.clamp(*DEPTHS.start(), *DEPTHS.end()),
            samples: self.samples.clamp(*SAMPLES.start(), *SAMPLES.end()),
            ..RayTraceOptions::default()
        })
    }

    /// A short description, shown over the picture.
    pub fn label(&self) -> String {
        if self.radiosity {
            return "radiosity (progressive refinement)".to_string();
        }
        let renderer = if self.shading == Shading::RayTraced {
            format!(" · depth {}, {n}×{n} samples", self.depth, n = self.samples)
        } else {
            format!(
                "{}{}{}",
                if self.shadows { " · shadows" } else { "" },
                if self.deferred { " · deferred" } else { "" },
                match self.view {
                    FrameView::Picture => String::new(),
                    v => format!(" · {}", v.label()),
                }
            )
        };
        format!(
            "{} · {}{}{renderer}",
            self.shading.label(),
            specular_label(self.specular),
            if self.clamp_attenuation {
                " · min(att, 1)"
            } else {
                ""
            }
        )
    }

    /// The switches, in the toolbar (`id` tells two sets apart). The boxes keep their width
    /// whatever they show, so that nothing after them moves.
    fn ui(&mut self, ui: &mut egui::Ui, id: &str) {
        egui::ComboBox::from_id_salt(("shading", id))
            .width(115.0)
            .selected_text(self.shading.label())
            .show_ui(ui, |ui| {
                for s in [
                    Shading::AsInScene,
                    Shading::Override(ShadeModel::Flat),
                    Shading::Override(ShadeModel::Gouraud),
                    Shading::Override(ShadeModel::Phong),
                    Shading::RayTraced,
                ] {
                    ui.selectable_value(&mut self.shading, s, s.label())
                        .on_hover_text(s.tooltip());
                }
            })
            .response
            .on_hover_text(
                "shading: the scene's own ColoringAttributes, one model for every lit shape, \
                 or the ray tracer",
            );
        egui::ComboBox::from_id_salt(("specular", id))
            .width(105.0)
            .selected_text(specular_label(self.specular))
            .show_ui(ui, |ui| {
                for m in [SpecularModel::HalfVector, SpecularModel::Reflection] {
                    ui.selectable_value(&mut self.specular, m, specular_label(m));
                }
            })
            .response
            .on_hover_text(
                "specular: Blinn's (n·h)^n with the halfway vector h (Java 3D), \
                 or Phong's (r·v)^n with the reflection vector r",
            );
        ui.menu_button("renderer", |ui| self.renderer_ui(ui))
            .response
            .on_hover_text(
                "the lecture's attenuation clamp, shadow maps, and the ray tracer's depth and \
                 samples",
            );
    }

    /// The renderer menu: the attenuation clamp, the shadow maps switch and the ray
    /// tracer's depth and samples (disabled unless the shading switch says "ray traced").
    fn renderer_ui(&mut self, ui: &mut egui::Ui) {
        ui.checkbox(&mut self.clamp_attenuation, "min(att, 1)")
            .on_hover_text("the lecture's attenuation clamp (Java 3D does not clamp)");
        ui.checkbox(&mut self.shadows, "shadows").on_hover_text(
            "shadow maps: every directional, spot and point light casts (default \
             ShadowAttributes; not in Java 3D; the ray tracer always casts shadow rays)",
        );
        ui.checkbox(&mut self.radiosity, "radiosity").on_hover_text(
            "draw the scene's radiosity solution (progressive refinement, lighting off, \
             Gouraud vertex colours); the Radiosity tab steps, plays and resets the solver",
        );
        let ray_traced = self.shading == Shading::RayTraced;
        ui.add_enabled_ui(!ray_traced, |ui| {
            ui.checkbox(&mut self.deferred, "deferred").on_hover_text(
                "deferred shading: a G-buffer pass, then the illumination equation once per \
                 visible pixel, per-pixel Phong (not in Java 3D; docs/deferred.md)",
            );
            self.view.menu(ui, self.deferred);
        });
        ui.separator();
        ui.add_enabled_ui(ray_traced, |ui| {
            ui.horizontal(|ui| {
                let label = ui.label("depth");
                ui.add(egui::DragValue::new(&mut self.depth).range(DEPTHS))
                    .labelled_by(label.id)
                    .on_hover_text(
                        "the ray tracer's depth: the deepest level of the ray tree \
                         (1: primary rays only, no reflection or refraction)",
                    )
                    .on_disabled_hover_text("choose \"ray traced\" shading to set its depth");
            });
            ui.horizontal(|ui| {
                let label = ui.label("samples");
                ui.add(egui::DragValue::new(&mut self.samples).range(SAMPLES))
                    .labelled_by(label.id)
                    .on_hover_text(
                        "the ray tracer's n × n stratified samples per pixel (1: the pixel \
                         centre; more smooths the edges, n² times slower)",
                    )
                    .on_disabled_hover_text("choose \"ray traced\" shading to set its samples");
            });
        });
    }
}

/// The name of a specular model in the interface.
fn specular_label(m: SpecularModel) -> &'static str {
    match m {
        SpecularModel::HalfVector => "halfway vector",
        SpecularModel::Reflection => "reflection vector",
    }
}

/// How the canvas starts beyond the split (the command line's `--view`, `--deferred` and
/// `--shadow-map`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StartViews {
    /// What the canvas (both halves) shows.
    pub view: FrameView,
    /// Deferred shading: for the right half when the canvas is split (so that it compares
    /// with forward shading on the left), otherwise for the whole canvas.
    pub deferred: bool,
    /// Show the shadow map of the scene's first light that casts shadows.
    pub shadow_map: bool,
}

/// The switches of the canvas: one set, and a second for the right half when it is split.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanvasSettings {
    /// The settings of the whole canvas, or of its left half when it is split.
    pub left: Settings,
    /// The settings of the right half when the canvas is split.
    pub split: Option<Settings>,
}

impl CanvasSettings {
    /// The default settings, the canvas split from the start when `split` gives the right
    /// half's shading.
    pub fn new(split: Option<Shading>) -> CanvasSettings {
        CanvasSettings {
            left: Settings::default(),
            split: split.map(|shading| Settings {
                shading,
                ..Settings::default()
            }),
        }
    }

    /// These settings with the views the canvas starts with.
    pub fn starting_with(mut self, start: &StartViews) -> CanvasSettings {
        self.left.view = start.view;
        match &mut self.split {
            Some(right) => {
                right.view = start.view;
                right.deferred = start.deferred;
            }
            None => self.left.deferred = start.deferred,
        }
        self
    }

    /// The switches, the split check box and the right half's switches (a menu, disabled
    /// while the canvas is not split), in the toolbar.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        self.left.ui(ui, "left");
        let mut split = self.split.is_some();
        if ui
            .checkbox(&mut split, "split")
            .on_hover_text(
                "two settings of the same scene side by side, each at the scale of the whole canvas",
            )
            .changed()
        {
            self.split = split.then_some(Settings {
                shading: Shading::Override(ShadeModel::Phong),
                ..self.left
            });
        }
        let mut right = self.split.unwrap_or(self.left);
        ui.add_enabled_ui(self.split.is_some(), |ui| {
            ui.menu_button("right half", |ui| right.ui(ui, "right"))
                .response
                .on_hover_text("the switches of the right half")
                .on_disabled_hover_text("split the canvas to set its right half");
        });
        if let Some(r) = &mut self.split {
            *r = right;
        }
    }
}
