//! The pixel probe in the interface: the vectors of the lighting equation drawn over the
//! picture (tiny-skia) and the equation's terms listed beside it.

use eframe::egui;
use glam::{Vec2, Vec3};
use j3d_render::{
    Camera, Equation, Illumination, LightReach, PixelProbe, ProbedVertex, Shading, SpecularModel,
};

/// A probe with the arrows to draw for it.
#[derive(Clone, Debug)]
pub struct ProbeResult {
    /// The breakdown.
    pub probe: PixelProbe,
    /// The vectors at the probed point, in canvas pixels.
    pub arrows: Vec<Arrow>,
    /// The specular model the probed half of the canvas was drawn with.
    pub specular: SpecularModel,
    /// The probed Shape3D's object id (see [`crate::inspector::path_to`]).
    pub shape_id: Option<usize>,
}

impl ProbeResult {
    /// The probe of a picture drawn `dx` columns right of the canvas's left edge (a half of
    /// a split canvas, which shows the middle of a picture of the whole canvas), in canvas
    /// coordinates.
    pub fn shifted(mut self, dx: i32) -> ProbeResult {
        self.probe.x = self.probe.x.saturating_add_signed(dx);
        let d = Vec2::new(dx as f32, 0.0);
        for a in &mut self.arrows {
            a.from += d;
            a.to += d;
        }
        self
    }
}

/// One vector of the equation drawn on the canvas.
#[derive(Clone, Debug, PartialEq)]
pub struct Arrow {
    /// Its name: `n`, `v`, `l0`, `h0`, `r0`, …
    pub label: String,
    /// The probed point, in canvas pixels.
    pub from: Vec2,
    /// The tip, in canvas pixels.
    pub to: Vec2,
    /// Its colour.
    pub color: [u8; 3],
}

/// The colour of the normal.
const NORMAL: [u8; 3] = [255, 255, 255];
/// The colour of the vector to the viewer.
const VIEW: [u8; 3] = [80, 220, 80];
/// The colour of a vector to a light.
const LIGHT: [u8; 3] = [255, 210, 40];
/// The colour of a halfway or reflection vector.
const SPECULAR: [u8; 3] = [230, 80, 230];

/// The arrows for `probe` (from the equation at the pixel): n, v, and for every light that
/// reaches the point, l and h (or r). Each is drawn a fifth of the distance to the eye long.
pub fn arrows(probe: &PixelProbe, camera: &Camera, specular: SpecularModel) -> Vec<Arrow> {
    let Some(e) = &probe.at_pixel else {
        return Vec::new();
    };
    let p = e.position;
    let length = 0.2 * p.length().max(1e-3);
    let Some(from) = camera.eye_to_window(p) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut push = |label: String, dir: Vec3, color| {
        if dir == Vec3::ZERO {
            return;
        }
        if let Some(to) = camera.eye_to_window(p + dir.normalize() * length) {
            out.push(Arrow {
                label,
                from,
                to,
                color,
            });
        }
    };
    push("n".into(), e.normal, NORMAL);
    push("v".into(), e.view, VIEW);
    for share in &e.lights {
        if let Some(t) = &share.term {
            push(format!("l{}", share.light), t.l, LIGHT);
            let name = match specular {
                SpecularModel::HalfVector => "h",
                SpecularModel::Reflection => "r",
            };
            push(
                format!("{name}{}", share.light),
                t.specular_vector,
                SPECULAR,
            );
        }
    }
    out
}

/// The arrows drawn on a transparent `width × height` picture (premultiplied RGBA, which
/// egui's texture upload expects), each with a dark outline so that it shows on any colour.
pub fn overlay(arrows: &[Arrow], width: u32, height: u32) -> Option<egui::ColorImage> {
    let mut pixmap = tiny_skia::Pixmap::new(width, height)?;
    // A ring around the probed pixel.
    if let Some(ring) = arrows
        .first()
        .and_then(|a| tiny_skia::PathBuilder::from_circle(a.from.x, a.from.y, 5.0))
    {
        let paint = tiny_skia::Paint {
            anti_alias: true,
            ..Default::default()
        };
        let stroke = tiny_skia::Stroke {
            width: 2.0,
            ..Default::default()
        };
        pixmap.stroke_path(
            &ring,
            &paint,
            &stroke,
            tiny_skia::Transform::identity(),
            None,
        );
    }
    for a in arrows {
        if let Some(path) = arrow_path(a.from, a.to) {
            stroke_outlined(&mut pixmap, &path, a.color, 2.0, false);
        }
    }
    Some(egui::ColorImage::from_rgba_premultiplied(
        [width as usize, height as usize],
        pixmap.data(),
    ))
}

/// Strokes `path` `width` wide in `color` over a dark outline, so that it shows on any
/// colour; `dashed` for a dashed line.
pub(crate) fn stroke_outlined(
    pixmap: &mut tiny_skia::Pixmap,
    path: &tiny_skia::Path,
    color: [u8; 3],
    width: f32,
    dashed: bool,
) {
    let mut paint = tiny_skia::Paint {
        anti_alias: true,
        ..Default::default()
    };
    let dash = || {
        dashed
            .then(|| tiny_skia::StrokeDash::new(vec![6.0, 4.0], 0.0))
            .flatten()
    };
    for (width, [r, g, b]) in [(width + 3.0, [0, 0, 0]), (width, color)] {
        paint.set_color(tiny_skia::Color::from_rgba8(r, g, b, 255));
        let stroke = tiny_skia::Stroke {
            width,
            line_cap: tiny_skia::LineCap::Round,
            line_join: tiny_skia::LineJoin::Round,
            dash: dash(),
            ..Default::default()
        };
        pixmap.stroke_path(
            path,
            &paint,
            &stroke,
            tiny_skia::Transform::identity(),
            None,
        );
    }
}

/// A shaft with a two-stroke head at `to`.
fn arrow_path(from: Vec2, to: Vec2) -> Option<tiny_skia::Path> {
    let d = to - from;
    if d.length() < 1.0 || !d.is_finite() {
        return None;
    }
    let back = -d.normalize() * d.length().min(12.0);
    let side = back.perp() * 0.5;
    let mut pb = tiny_skia::PathBuilder::new();
    pb.move_to(from.x, from.y);
    pb.line_to(to.x, to.y);
    for head in [to + back + side, to + back - side] {
        pb.move_to(to.x, to.y);
        pb.line_to(head.x, head.y);
    }
    pb.finish()
}

/// A colour as the probe shows it.
pub(crate) fn rgb(c: Vec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", c.x, c.y, c.z)
}

/// Lists the probe's breakdown; `shape_path` names the shape as the inspector does.
/// Returns whether "show in the scene graph" was clicked.
pub fn panel(ui: &mut egui::Ui, r: &ProbeResult, shape_path: Option<&[String]>) -> bool {
    let p = &r.probe;
    let [cr, cg, cb, _] = p.rendered;
    let [pr, pg, pb, _] = p.predicted_rgba8();
    ui.strong(format!("Pixel ({}, {})", p.x, p.y));
    ui.label(format!("drawn: ({cr}, {cg}, {cb})"));
    ui.label(format!("the terms below add up to: ({pr}, {pg}, {pb})"));
    // The shape as the scene graph inspector names it; a click shows it there.
    let name = match shape_path {
        Some(path) => path.join(" / "),
        None => p.shape_name.clone().map_or_else(
            || format!("Shape3D #{}", p.shape),
            |n| format!("Shape3D {n}"),
        ),
    };
    ui.label(format!(
        "{name}, {:?} shading{}",
        p.shade,
        if p.back_facing { ", back face" } else { "" }
    ))
    .on_hover_text("the shape's place in the scene graph, as the Scene graph tab lists it");
    let show_in_inspector = shape_path.is_some()
        && ui
            .link("show in the scene graph")
            .on_hover_text("open the shape and its Material in the Scene graph tab")
            .clicked();
    if p.blended {
        ui.label("blended over what lies behind it: the pixel mixes both");
    }
    if p.line_or_point {
        ui.label("a line or point passes here and may be drawn over this surface");
    }
    ui.separator();
    match &p.shading {
        Shading::PerPixel => {
            ui.strong("Per-pixel (Phong) shading: the equation at the pixel");
            if let Some(e) = &p.at_pixel {
                equation_table(ui, &[Column::pixel(e, "pixel")]);
            }
        }
        Shading::Gouraud(v) => {
            ui.strong("Gouraud: the equation at the three vertices, mixed by the weights");
            let mut columns: Vec<Column> = v
                .iter()
                .enumerate()
                .map(|(k, v)| Column::vertex(v, format!("vertex {k}"), p.weights[k]))
                .collect();
            columns.extend(p.at_pixel.as_ref().map(|e| Column::pixel(e, "per pixel")));
            equation_table(ui, &columns);
        }
        Shading::Flat(v) => {
            ui.strong("Flat: the equation at the provoking vertex, for the whole triangle");
            let mut columns = vec![Column::vertex(v, "provoking".into(), 1.0)];
            columns.extend(p.at_pixel.as_ref().map(|e| Column::pixel(e, "per pixel")));
            equation_table(ui, &columns);
        }
        Shading::Unlit => {
            ui.label(format!(
                "not lit: the colour {} comes from the vertices ({})",
                rgb(p.base.truncate()),
                if p.shade == j3d_core::ShadeModel::Flat {
                    "the provoking vertex's, flat"
                } else {
                    "interpolated"
                }
            ));
        }
    }
    crate::shadow_view::probe_depths(ui, p);
    ui.separator();
    crate::worked::show(ui, p, r.specular);
    if let Some(t) = &p.texture {
        ui.separator();
        let at = match &t.cube_face {
            Some(f) => format!(
                "cube map: the direction ({:.3}, {:.3}, {:.3})\nhits face {} at ({:.3}, {:.3})",
                t.tex_coord.x, t.tex_coord.y, t.tex_coord.z, CUBE_FACES[f.face], f.s, f.t
            ),
            None => format!("texture at ({:.3}, {:.3})", t.tex_coord.x, t.tex_coord.y),
        };
        ui.label(format!(
            "{at}: texel {}, mode {}",
            rgb(t.texel.truncate()),
            texture_mode(t.stage.mode)
        ));
        use j3d_render::LevelChoice;
        let levels = match t.stage.texels.base().level_choice(t.lod) {
            LevelChoice::Magnified => "magnified: the base level, mag filter".to_string(),
            LevelChoice::Minified => "minified: the base level, min filter (no mipmaps)".into(),
            LevelChoice::Nearest(k) => format!("minified: mipmap level {k}, nearest texel"),
            LevelChoice::Mixed(k, f) => format!(
                "minified: mipmap levels {k} and {} mixed {:.2} : {f:.2}",
                k + 1,
                1.0 - f
            ),
        };
        ui.label(format!(
            "λ = {:.2} (log2 texels per pixel): {levels}",
            t.lod
        ));
    }
    if let Some(f) = &p.fog {
        ui.label(format!(
            "fog: f = {:.3}, colour {}: f·C + (1 − f)·Cfog",
            f.factor,
            rgb(f.color)
        ));
    }
    show_in_inspector
}

/// The Java names of the cube faces, in TextureCubeMap's order.
const CUBE_FACES: [&str; 6] = [
    "POSITIVE_X",
    "NEGATIVE_X",
    "POSITIVE_Y",
    "NEGATIVE_Y",
    "POSITIVE_Z",
    "NEGATIVE_Z",
];

fn texture_mode(mode: i32) -> &'static str {
    crate::inspector::TEXTURE_MODES
        .iter()
        .find(|(m, _)| *m == mode)
        .map_or("?", |(_, name)| name)
}

/// One column of the equation table: an evaluation of the equation and what it gives.
struct Column<'a> {
    header: String,
    equation: Option<&'a Equation>,
    /// The colour the column contributes (both parts clamped).
    color: Illumination,
    /// Its weight in the pixel (vertices only).
    weight: Option<f32>,
}

impl<'a> Column<'a> {
    fn vertex(v: &'a ProbedVertex, header: String, weight: f32) -> Column<'a> {
        Column {
            header,
            equation: v.equation.as_ref(),
            color: v.color,
            weight: Some(weight),
        }
    }

    fn pixel(e: &'a Equation, header: &str) -> Column<'a> {
        Column {
            header: header.into(),
            equation: Some(e),
            color: e.sum.clamped(),
            weight: None,
        }
    }
}

/// The terms of the equation side by side, one row per place it is evaluated (the three
/// vertices and the pixel for Gouraud, the pixel for Phong): first the normal, the weight,
/// Ke + Ka·ΣIa and the clamped colours, then a small table per light with its factors and
/// shares. Short cells, so that the tools panel shows every place without scrolling sideways.
fn equation_table(ui: &mut egui::Ui, columns: &[Column]) {
    let lights = columns
        .iter()
        .find_map(|c| c.equation)
        .map(|e| e.lights.as_slice())
        .unwrap_or_default();
    let cell = |ui: &mut egui::Ui, text: String| {
        ui.label(egui::RichText::new(text).monospace().size(10.0));
    };
    let grid = |ui: &mut egui::Ui,
                id: (&str, usize),
                heads: &[&str],
                rows: &dyn Fn(&mut egui::Ui, &Column)| {
        egui::Grid::new(id)
            .striped(true)
            .spacing([5.0, 2.0])
            .show(ui, |ui| {
                for h in heads {
                    ui.label(egui::RichText::new(*h).small().strong());
                }
                ui.end_row();
                for c in columns {
                    ui.label(egui::RichText::new(&c.header).small());
                    rows(ui, c);
                    ui.end_row();
                }
            });
    };
    let weighted = columns.iter().any(|c| c.weight.is_some());
    grid(
        ui,
        ("places", 0),
        &[
            "",
            "normal n",
            "Ke + Ka·ΣIa",
            if weighted { "weight" } else { "" },
        ],
        &|ui, c| {
            match c.equation {
                Some(e) => {
                    cell(ui, short_vector(e.normal));
                    cell(ui, short_rgb(e.emissive + e.ambient));
                }
                None => {
                    cell(ui, "(made by the clipper)".into());
                    cell(ui, String::new());
                }
            }
            cell(ui, c.weight.map_or_else(String::new, |w| format!("{w:.4}")));
        },
    );
    grid(
        ui,
        ("places", 1),
        &["", "colour (clamped)", "specular (clamped)"],
        &|ui, c| {
            cell(ui, short_rgb(c.color.primary));
            cell(ui, short_rgb(c.color.specular));
        },
    );
    for l in lights {
        let title = format!("{} {}", l.kind, l.light);
        match (l.reach, l.kind) {
            (LightReach::Reaches, "AmbientLight") => {
                ui.label(format!("{title}: in the ambient sum ΣIa"));
            }
            (LightReach::Reaches, _) => {
                ui.label(
                    egui::RichText::new(format!("{title}, colour I_L {}", rgb(l.color))).strong(),
                );
                grid(
                    ui,
                    ("light", l.light),
                    &["", "n·l", "att", "spot", "S_j", "diffuse", "specular"],
                    &|ui, c| {
                        let share = c
                            .equation
                            .and_then(|e| e.lights.iter().find(|m| m.light == l.light))
                            .and_then(|m| Some((m.term?, m.shadow)));
                        match share {
                            Some((t, shadow)) => {
                                cell(ui, format!("{:.3}", t.n_dot_l));
                                cell(ui, format!("{:.3}", t.attenuation));
                                cell(ui, format!("{:.3}", t.spot));
                                cell(ui, format!("{shadow:.3}"));
                                cell(ui, short_rgb(t.diffuse));
                                cell(ui, short_rgb(t.specular));
                            }
                            None => cell(ui, String::new()),
                        }
                    },
                );
            }
            (reach, _) => {
                ui.label(format!("{title}: {}", verdict(reach)));
            }
        }
    }
}

/// A colour in a narrow cell.
fn short_rgb(c: Vec3) -> String {
    format!("{:.2} {:.2} {:.2}", c.x, c.y, c.z)
}

/// A unit vector in a narrow cell.
fn short_vector(v: Vec3) -> String {
    format!("{:+.2} {:+.2} {:+.2}", v.x, v.y, v.z)
}

fn verdict(r: LightReach) -> &'static str {
    match r {
        LightReach::Reaches => "reaches the shape",
        LightReach::Disabled => "switched off",
        LightReach::OutsideBounds => "its influencing bounds miss the shape",
        LightReach::OutOfScope => "the shape is outside its scopes",
    }
}
