//! The ray-tree probe in the interface: a click on a ray-traced picture shows the pixel's
//! ray tree ([`j3d_raytrace::RayTracer::probe`]) drawn over the picture in 2D projection
//! (tiny-skia), rays as lines from hit to hit and the shadow rays of every hit, and a table
//! of each node's contribution, which adds up to the pixel's colour.

use crate::probe_view::{rgb, stroke_outlined};
use eframe::egui;
use glam::{Vec2, Vec3};
use j3d_raytrace::{Branch, RayNode, RayTree, TraceScene};
use j3d_render::{Camera, EyeLightKind};

/// What a line of the drawing is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A reflected ray.
    Reflected,
    /// A refracted ray.
    Refracted,
    /// A ray straight through a transparent surface.
    Through,
    /// A shadow ray that reaches its light (`S_j = 1`).
    Lit,
    /// A shadow ray stopped by a surface (`S_j = 0`), drawn up to that surface.
    Blocked,
}

impl Kind {
    /// Its colour in the drawing.
    pub fn color(self) -> [u8; 3] {
        match self {
            Kind::Reflected => [90, 200, 255],
            Kind::Refracted => [255, 150, 40],
            Kind::Through => [210, 210, 210],
            Kind::Lit => [255, 230, 60],
            Kind::Blocked => [255, 60, 60],
        }
    }

    fn of(branch: Branch) -> Kind {
        match branch {
            Branch::Refracted => Kind::Refracted,
            Branch::Through => Kind::Through,
            Branch::Primary | Branch::Reflected => Kind::Reflected,
        }
    }
}

/// One line of the drawing, in canvas pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// The node it belongs to.
    pub node: usize,
    /// What it is.
    pub kind: Kind,
    /// Where it starts.
    pub from: Vec2,
    /// Where it ends.
    pub to: Vec2,
}

/// A ray tree with what the interface shows of it.
#[derive(Clone, Debug)]
pub struct RayTreeResult {
    /// The tree (pixel coordinates of the ray-traced half's own canvas).
    pub tree: RayTree,
    /// The probed pixel on the canvas.
    pub pixel: [u32; 2],
    /// The pixel as drawn.
    pub drawn: [u8; 3],
    /// The canvas columns the ray-traced picture covers (a half of a split canvas), to
    /// which the drawing is clipped.
    pub columns: [u32; 2],
    /// The lines of the drawing, in canvas pixels.
    pub segments: Vec<Segment>,
    /// Each node's hit point on the canvas (for its number), where it projects.
    pub labels: Vec<(usize, Vec2)>,
    /// The name of each node's shape ("background" for a ray that leaves).
    pub shapes: Vec<String>,
    /// For each node, its shadow rays as the table lists them.
    pub shadows: Vec<Vec<String>>,
}

impl RayTreeResult {
    /// The tree of a pixel of a canvas whose ray-traced picture covers `columns` and was
    /// drawn `dx` columns right of the canvas's left edge; `drawn` is the pixel as drawn.
    pub fn new(
        tree: RayTree,
        scene: &TraceScene,
        dx: i32,
        columns: [u32; 2],
        drawn: [u8; 3],
    ) -> RayTreeResult {
        let snap = scene.snapshot;
        let cam = &snap.camera;
        let shift = Vec2::new(dx as f32, 0.0);
        let mut segments = Vec::new();
        let mut labels = Vec::new();
        for (k, n) in tree.nodes.iter().enumerate() {
            let end = n.hit.map_or_else(|| leaving(n, &tree), |h| h.p);
            if n.branch != Branch::Primary
                && let Some((a, b)) = project(cam, n.ray.origin, end)
            {
                segments.push(Segment {
                    node: k,
                    kind: Kind::of(n.branch),
                    from: a + shift,
                    to: b + shift,
                });
            }
            let Some(hit) = n.hit else { continue };
            if let Some(at) = cam.eye_to_window(hit.p) {
                labels.push((k, at + shift));
            }
            for s in &n.shadow_rays {
                let length = if s.ray.t_max.is_finite() {
                    s.ray.t_max
                } else {
                    0.3 * hit.p.length().max(1e-3)
                };
                let (kind, t) = if s.blocked {
                    // Where the shadow ray stops, for the drawing only.
                    let t = scene.closest(&s.ray, false).map_or(length, |h| h.t);
                    (Kind::Blocked, t)
                } else {
                    (Kind::Lit, length)
                };
                if let Some((a, b)) = project(cam, s.ray.origin, s.ray.at(t)) {
                    segments.push(Segment {
                        node: k,
                        kind,
                        from: a + shift,
                        to: b + shift,
                    });
                }
            }
        }
        let shapes = tree
            .nodes
            .iter()
            .map(|n| match n.hit {
                None => "background".to_string(),
                Some(h) => snap.shapes[h.shape]
                    .node
                    .get_name()
                    .unwrap_or_else(|| format!("shape #{}", h.shape)),
            })
            .collect();
        let shadows = tree
            .nodes
            .iter()
            .map(|n| {
                let Some(hit) = n.hit else {
                    return Vec::new();
                };
                let shape = &snap.shapes[hit.shape];
                n.shadow_rays
                    .iter()
                    .map(|s| {
                        let kind = match shape.lights[s.light].kind {
                            EyeLightKind::Directional { .. } => "DirectionalLight",
                            EyeLightKind::Positional { spot: None, .. } => "PointLight",
                            EyeLightKind::Positional { .. } => "SpotLight",
                        };
                        format!(
                            "{kind} {}: {}",
                            shape.light_ids[s.light],
                            if s.blocked {
                                "blocked, S_j = 0"
                            } else {
                                "reaches it, S_j = 1"
                            }
                        )
                    })
                    .collect()
            })
            .collect();
        let (x, y) = tree.pixel;
        RayTreeResult {
            pixel: [x.saturating_add_signed(dx), y],
            drawn,
            columns,
            segments,
            labels,
            shapes,
            shadows,
            tree,
        }
    }
}

/// Where to end the line of a ray that leaves the scene: as far again as the ray has come
/// from the eye (at least a little), so that its direction shows.
fn leaving(n: &RayNode, tree: &RayTree) -> Vec3 {
    let travelled = n
        .parent
        .map_or(1.0, |p| tree.nodes[p].ray.origin.distance(n.ray.origin))
        .max(0.3 * n.ray.origin.length())
        .max(1e-3);
    n.ray.origin + n.ray.dir.normalize_or_zero() * travelled
}

/// The segment from `a` to `b` (eye coordinates) on the canvas, cut where it passes behind
/// the near clip plane.
fn project(cam: &Camera, a: Vec3, b: Vec3) -> Option<(Vec2, Vec2)> {
    let near = -(cam.frustum.near as f32) * 1.001;
    let (a, b) = match (a.z <= near, b.z <= near) {
        (true, true) => (a, b),
        (false, false) => return None,
        (true, false) => (a, a + (b - a) * ((near - a.z) / (b.z - a.z))),
        (false, true) => (b + (a - b) * ((near - b.z) / (a.z - b.z)), b),
    };
    Some((cam.eye_to_window(a)?, cam.eye_to_window(b)?))
}

/// The drawing on a transparent `width × height` picture (premultiplied RGBA): a ring at
/// the probed pixel (the primary ray, seen end on), the rays of the tree as lines from hit
/// to hit, shadow rays dashed when they reach their light and solid up to a cross where
/// they are blocked.
pub fn overlay(r: &RayTreeResult, width: u32, height: u32) -> Option<egui::ColorImage> {
    let mut pixmap = tiny_skia::Pixmap::new(width, height)?;
    let [x, y] = r.pixel.map(|v| v as f32 + 0.5);
    if let Some(ring) = tiny_skia::PathBuilder::from_circle(x, y, 6.0) {
        stroke_outlined(&mut pixmap, &ring, [255, 255, 255], 2.0, false);
    }
    // Shadow rays first, so that the tree's own rays stay on top.
    let mut order: Vec<&Segment> = r.segments.iter().collect();
    order.sort_by_key(|s| !matches!(s.kind, Kind::Lit | Kind::Blocked));
    for s in order {
        let mut pb = tiny_skia::PathBuilder::new();
        pb.move_to(s.from.x, s.from.y);
        pb.line_to(s.to.x, s.to.y);
        if s.kind == Kind::Blocked {
            for d in [Vec2::new(5.0, 5.0), Vec2::new(5.0, -5.0)] {
                pb.move_to(s.to.x - d.x, s.to.y - d.y);
                pb.line_to(s.to.x + d.x, s.to.y + d.y);
            }
        }
        let Some(path) = pb.finish() else { continue };
        let width = if matches!(s.kind, Kind::Lit | Kind::Blocked) {
            1.5
        } else {
            2.5
        };
        stroke_outlined(
            &mut pixmap,
            &path,
            s.kind.color(),
            width,
            s.kind == Kind::Lit,
        );
    }
    Some(egui::ColorImage::from_rgba_premultiplied(
        [width as usize, height as usize],
        pixmap.data(),
    ))
}

/// Draws the overlay texture over the picture in `rect` and numbers the hits as the table
/// does; `per_pixel` is points per picture pixel.
pub fn decorate(
    ui: &egui::Ui,
    rect: egui::Rect,
    per_pixel: f32,
    (texture, r): (&egui::TextureHandle, &RayTreeResult),
) {
    let [from, to] = r.columns.map(|c| rect.min.x + c as f32 * per_pixel);
    let half = egui::Rect::from_x_y_ranges(from..=to, rect.y_range());
    let painter = ui.painter_at(half.intersect(rect));
    let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
    painter.image(texture.id(), rect, uv, egui::Color32::WHITE);
    let font = egui::FontId::proportional(13.0);
    for &(k, at) in &r.labels {
        let at = rect.min + egui::vec2(at.x, at.y) * per_pixel + egui::vec2(5.0, 3.0);
        let text = format!("{k}");
        for d in [(-1.0, 0.0), (1.0, 0.0), (0.0, -1.0), (0.0, 1.0)] {
            painter.text(
                at + egui::vec2(d.0, d.1),
                egui::Align2::LEFT_TOP,
                &text,
                font.clone(),
                egui::Color32::BLACK,
            );
        }
        painter.text(
            at,
            egui::Align2::LEFT_TOP,
            &text,
            font.clone(),
            egui::Color32::WHITE,
        );
    }
}

/// The name of a ray in the table.
fn branch_name(b: Branch) -> &'static str {
    match b {
        Branch::Primary => "primary",
        Branch::Reflected => "reflected",
        Branch::Refracted => "refracted",
        Branch::Through => "through",
    }
}

/// The weight of node `n` relative to its parent: `k_r`, `k_t` or `1 − α`.
fn factor(tree: &RayTree, n: &RayNode) -> String {
    match n.parent.map(|p| &tree.nodes[p]) {
        None => "1".into(),
        Some(p) if p.weight > 0.0 => {
            let k = n.weight / p.weight;
            match n.branch {
                Branch::Reflected => format!("k_r {k:.2}"),
                Branch::Refracted => format!("k_t {k:.2}"),
                _ => format!("1−α {k:.2}"),
            }
        }
        Some(_) => "0".into(),
    }
}

/// The table of the tree: one row per ray, its weight, what it hit, its local colour and
/// its contribution, the sum and the pixel as drawn, then the shadow rays of every hit.
pub fn panel(ui: &mut egui::Ui, r: &RayTreeResult) {
    let t = &r.tree;
    let [x, y] = r.pixel;
    ui.strong(format!("Pixel ({x}, {y}): its ray tree"));
    let [dr, dg, db] = r.drawn;
    let [sr, sg, sb] = t.rgb8();
    ui.label(format!("drawn: ({dr}, {dg}, {db})"));
    ui.label(format!(
        "the contributions below add up to: ({sr}, {sg}, {sb})"
    ));
    ui.label(
        "I = I_local + k_r·I(reflected) + k_t·I(refracted): each ray adds w · share · I_local, \
         w the product of the k on its way from the eye",
    );
    ui.separator();
    let cell = |ui: &mut egui::Ui, text: String| {
        ui.label(egui::RichText::new(text).monospace().size(10.0));
    };
    egui::Grid::new("ray tree")
        .striped(true)
        .spacing([5.0, 2.0])
        .show(ui, |ui| {
            for h in ["#", "ray", "w·share·I", "k", "w", "hit", "I_local", "share"] {
                ui.label(egui::RichText::new(h).small().strong());
            }
            ui.end_row();
            for (k, n) in t.nodes.iter().enumerate() {
                let [cr, cg, cb] = match n.branch {
                    Branch::Primary => [255, 255, 255],
                    b => Kind::of(b).color(),
                };
                // Indented by depth: the tree's shape (a ray's parent is the nearest row
                // above it one step less indented).
                let name = format!(
                    "{}{}",
                    "· ".repeat(n.depth as usize - 1),
                    branch_name(n.branch)
                );
                cell(ui, format!("{k}"));
                ui.label(
                    egui::RichText::new(name)
                        .monospace()
                        .size(10.0)
                        .color(egui::Color32::from_rgb(cr, cg, cb)),
                );
                cell(ui, contribution_rgb(n.contribution()));
                cell(ui, factor(t, n));
                cell(ui, format!("{:.4}", n.weight));
                cell(ui, r.shapes[k].clone());
                match n.hit {
                    Some(_) => {
                        cell(ui, short_rgb(n.local));
                        cell(ui, format!("{:.2}", n.share));
                    }
                    None => {
                        cell(ui, short_rgb(n.background));
                        cell(ui, "1".into());
                    }
                }
                ui.end_row();
            }
            ui.label("");
            ui.label(egui::RichText::new("sum").small().strong());
            cell(ui, contribution_rgb(t.sum()));
            ui.end_row();
        });
    ui.label(format!(
        "sum {} clamped to [0, 1], × 255, rounded: ({sr}, {sg}, {sb})",
        rgb(t.sum())
    ));
    ui.separator();
    for (k, n) in t.nodes.iter().enumerate() {
        if let Some(o) = n.optics {
            let fresnel = o
                .fresnel
                .map_or_else(String::new, |f| format!(", Schlick F = {f:.3}"));
            let tir = if o.total_internal_reflection {
                ": total internal reflection, no refracted ray"
            } else {
                ""
            };
            ui.label(format!(
                "#{k}: k_r = {:.3}, k_t = {:.3}{fresnel}{tir}",
                o.k_r, o.k_t
            ));
        }
        for s in &r.shadows[k] {
            ui.label(format!("#{k} shadow ray to {s}"));
        }
    }
    ui.separator();
    ui.horizontal_wrapped(|ui| {
        ui.label("drawn:");
        for kind in [
            Kind::Reflected,
            Kind::Refracted,
            Kind::Through,
            Kind::Lit,
            Kind::Blocked,
        ] {
            let [cr, cg, cb] = kind.color();
            let label = match kind {
                Kind::Reflected => "reflected",
                Kind::Refracted => "refracted",
                Kind::Through => "through",
                Kind::Lit => "shadow ray, reaches the light (dashed)",
                Kind::Blocked => "shadow ray, blocked (×)",
            };
            ui.label(egui::RichText::new(label).color(egui::Color32::from_rgb(cr, cg, cb)));
        }
    });
}

/// A colour in a narrow cell.
fn short_rgb(c: Vec3) -> String {
    format!("{:.2} {:.2} {:.2}", c.x, c.y, c.z)
}

/// A contribution, to three places (small shares of deep rays show).
fn contribution_rgb(c: Vec3) -> String {
    format!("{:.3} {:.3} {:.3}", c.x, c.y, c.z)
}
