//! The probe's equation worked out: for every light the lecture's formula with the numbers
//! put in, the sums, the clamp where it clamps, and the 8-bit value, computed here from the
//! factors the renderer's probe reports (the material, the light colour, n·l, the
//! attenuation, the spot factor and the specular vector), so that a student can rebuild the
//! pixel from them.

use crate::probe_view::rgb;
use eframe::egui;
use glam::Vec3;
use j3d_render::{Equation, Illumination, LightReach, PixelProbe, Shading, SpecularModel};

/// One light's diffuse and specular share, from its factors.
#[derive(Clone, Debug, PartialEq)]
pub struct WorkedLight {
    /// The light's index in the scene (as the probe and the arrows name it).
    pub light: usize,
    /// Its Java class.
    pub kind: &'static str,
    /// Its colour I_L.
    pub color: Vec3,
    /// n·l.
    pub n_dot_l: f32,
    /// n·h (halfway vector) or r·v (reflection vector).
    pub cos: f32,
    /// The shininess exponent n.
    pub exponent: f32,
    /// The attenuation factor.
    pub attenuation: f32,
    /// The spot factor.
    pub spot: f32,
    /// The shadow factor S_j, where the light's shadow map covers the point.
    pub shadow: Option<f32>,
    /// Kd · I_L · max(n·l, 0) · att · spot (· S_j).
    pub diffuse: Vec3,
    /// Ks · I_L · max(n·h, 0)^n · att · spot (0 where n·l <= 0).
    pub specular: Vec3,
}

/// The equation at one point, worked out.
#[derive(Clone, Debug, PartialEq)]
pub struct Worked {
    /// The specular model: which vector the highlight uses.
    pub model: SpecularModel,
    /// Kd.
    pub kd: Vec3,
    /// Ks.
    pub ks: Vec3,
    /// Ke + Ka · min(1, ΣIa).
    pub base: Vec3,
    /// Every light that reaches the point (ambient lights are in `base`).
    pub lights: Vec<WorkedLight>,
    /// Ke + Ka·ΣIa + Σ diffuse, not clamped.
    pub primary: Vec3,
    /// Σ specular, not clamped.
    pub specular: Vec3,
}

impl Worked {
    /// Works out `e` for the specular `model` the picture was drawn with.
    pub fn of(e: &Equation, model: SpecularModel) -> Worked {
        let m = &e.material;
        let base = e.emissive + e.ambient;
        let lights: Vec<WorkedLight> = e
            .lights
            .iter()
            .filter(|s| s.reach == LightReach::Reaches)
            .filter_map(|s| {
                let t = s.term.as_ref()?;
                let cos = match model {
                    SpecularModel::HalfVector => e.normal.dot(t.specular_vector),
                    SpecularModel::Reflection => t.specular_vector.dot(e.view),
                };
                let shadow = s.shadow_test.map(|_| s.shadow);
                let scale = t.attenuation * t.spot * shadow.unwrap_or(1.0);
                let lit = t.n_dot_l > 0.0 && t.attenuation * t.spot > 0.0;
                let (diffuse, specular) = if !t.attenuation.is_finite() {
                    // OpenGL multiplies by +∞: the point shows white (see the renderer).
                    (Vec3::ONE, Vec3::ZERO)
                } else if lit {
                    let shine = if m.shininess == 0.0 {
                        1.0
                    } else {
                        cos.max(0.0).powf(m.shininess)
                    };
                    (
                        m.diffuse * s.color * t.n_dot_l * scale,
                        m.specular * s.color * shine * scale,
                    )
                } else {
                    (Vec3::ZERO, Vec3::ZERO)
                };
                Some(WorkedLight {
                    light: s.light,
                    kind: s.kind,
                    color: s.color,
                    n_dot_l: t.n_dot_l,
                    cos,
                    exponent: m.shininess,
                    attenuation: t.attenuation,
                    spot: t.spot,
                    shadow,
                    diffuse,
                    specular,
                })
            })
            .collect();
        let primary = base + lights.iter().map(|l| l.diffuse).sum::<Vec3>();
        let specular = lights.iter().map(|l| l.specular).sum::<Vec3>();
        Worked {
            model,
            kd: m.diffuse,
            ks: m.specular,
            base,
            lights,
            primary,
            specular,
        }
    }

    /// Both sums clamped to [0, 1], as OpenGL clamps them.
    pub fn clamped(&self) -> Illumination {
        Illumination {
            primary: self.primary,
            specular: self.specular,
        }
        .clamped()
    }
}

/// A colour in [0, 1] as 8 bits a channel: `round(255 · c)`, ties to even, as OpenGL
/// stores it.
pub fn rgb8(c: Vec3) -> [u8; 3] {
    let b = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8;
    [b(c.x), b(c.y), b(c.z)]
}

/// The colour the lit part of the probe gives the pixel, from the worked equations (for
/// Gouraud, the vertices' clamped colours mixed by the weights), before any texture or fog.
pub fn lit_color(p: &PixelProbe, model: SpecularModel) -> Option<Vec3> {
    let of = |e: &Equation| Worked::of(e, model).clamped();
    let c = match &p.shading {
        Shading::PerPixel => of(p.at_pixel.as_ref()?),
        Shading::Flat(v) => of(v.equation.as_ref()?),
        Shading::Gouraud(v) => {
            let mut c = Illumination::default();
            for (k, v) in v.iter().enumerate() {
                // A vertex made by the clipper has its colour but no equation.
                let vc = v.equation.as_ref().map_or(v.color, of);
                c.primary += vc.primary * p.weights[k];
                c.specular += vc.specular * p.weights[k];
            }
            c
        }
        Shading::Unlit => return None,
    };
    Some(c.total())
}

/// The channels of `c` above 1, named, for the clamp's sentence.
fn over_one(c: Vec3) -> Option<String> {
    let over: Vec<String> = [("red", c.x), ("green", c.y), ("blue", c.z)]
        .iter()
        .filter(|(_, v)| *v > 1.0)
        .map(|(n, v)| format!("{n} {v:.3}"))
        .collect();
    (!over.is_empty()).then(|| over.join(", "))
}

/// The worked equation `w` at the place `at` (the pixel, a vertex), line by line.
fn show_one(ui: &mut egui::Ui, at: &str, w: &Worked) {
    let (vector, dot) = match w.model {
        SpecularModel::HalfVector => ("h", "n·h"),
        SpecularModel::Reflection => ("r", "r·v"),
    };
    ui.strong(format!("At {at}:"));
    ui.label(format!("Ke + Ka·ΣIa = {}", rgb(w.base)));
    for l in &w.lights {
        ui.label(format!(
            "{} {} (l{}, {vector}{}):",
            l.kind, l.light, l.light, l.light
        ));
        // S_j appears where the light's shadow map covers the point.
        let (s_name, s_value) = l.shadow.map_or((String::new(), String::new()), |s| {
            (" · S_j".into(), format!(" · {s:.3}"))
        });
        ui.monospace(format!(
            "  Kd · I_L · (n·l) · att · spot{s_name} = {} · {} · {:.3} · {:.3} · {:.3}{s_value} = {}",
            rgb(w.kd),
            rgb(l.color),
            l.n_dot_l.max(0.0),
            l.attenuation,
            l.spot,
            rgb(l.diffuse)
        ));
        ui.monospace(format!(
            "  Ks · I_L · ({dot})^n · att · spot{s_name} = {} · {} · {:.3}^{} · {:.3} · {:.3}{s_value} = {}",
            rgb(w.ks),
            rgb(l.color),
            l.cos.max(0.0),
            l.exponent,
            l.attenuation,
            l.spot,
            rgb(l.specular)
        ));
        if l.n_dot_l <= 0.0 {
            ui.label("  n·l <= 0: the light is behind the surface, no diffuse and no highlight");
        }
    }
    ui.label(format!(
        "sum: primary (Ke + Ka·ΣIa + Σ diffuse) {}, specular {}",
        rgb(w.primary),
        rgb(w.specular)
    ));
    for (part, c) in [("primary", w.primary), ("specular", w.specular)] {
        if let Some(over) = over_one(c) {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("the {part} colour clamps to 1 ({over} > 1), as OpenGL clamps"),
            );
        }
    }
}

/// The probe's equations worked out, and the 8-bit value they give.
pub fn show(ui: &mut egui::Ui, p: &PixelProbe, model: SpecularModel) {
    let of = |e: &Equation| Worked::of(e, model);
    match &p.shading {
        Shading::PerPixel => {
            if let Some(e) = &p.at_pixel {
                show_one(ui, "the pixel", &of(e));
            }
        }
        Shading::Flat(v) => {
            if let Some(e) = &v.equation {
                show_one(ui, "the provoking vertex", &of(e));
            }
        }
        Shading::Gouraud(v) => {
            for (k, v) in v.iter().enumerate() {
                if let Some(e) = &v.equation {
                    show_one(ui, &format!("vertex {k}"), &of(e));
                }
            }
            let w = p.weights;
            ui.label(format!(
                "the pixel mixes the clamped vertex colours: {:.4}·C0 + {:.4}·C1 + {:.4}·C2",
                w[0], w[1], w[2]
            ));
        }
        Shading::Unlit => return,
    }
    let Some(c) = lit_color(p, model) else {
        return;
    };
    if p.texture.is_some() || p.fog.is_some() || p.blended {
        ui.label(format!(
            "lit colour {}: the texture, fog and blending stages below follow",
            rgb(c)
        ));
    } else {
        let [r, g, b] = rgb8(c);
        ui.strong(format!(
            "primary + specular, clamped: {}, in 8 bits round(255 · c) = ({r}, {g}, {b})",
            rgb(c)
        ));
    }
}
