//! Shadows in the interface (docs/shadows.md): each light's shadow switch, bias, filter and
//! map size in the scene graph inspector (through the light's and its ShadowAttributes'
//! setters), the depth test behind `S_j` in the pixel probe, and the shadow map of the
//! picked light as an inset over the picture, with the light's frustum drawn over the scene
//! (tiny-skia, as the probe's vectors).

use crate::inspector::Edits;
use eframe::egui;
use glam::{Vec2, Vec3, Vec4};
use j3d_core::{Light, LightKind, ShadowAttributes, ShadowFilter};
use j3d_render::{Camera, PixelProbe, ShadowMap, Snapshot};

/// Where the picked light lives in egui's memory: the inspector sets it, the canvas asks for
/// its map with the next picture.
fn picked_id() -> egui::Id {
    egui::Id::unique("j3d shadow map of light")
}

/// The object id of the light whose shadow map the canvas shows, if one is picked.
pub fn picked_light(ctx: &egui::Context) -> Option<usize> {
    ctx.data(|d| d.get_temp::<usize>(picked_id()))
}

/// Picks the light whose shadow map the canvas shows (`None`: none).
pub fn pick_light(ctx: &egui::Context, light: Option<usize>) {
    ctx.data_mut(|d| match light {
        Some(id) => {
            d.insert_temp(picked_id(), id);
        }
        None => d.remove::<usize>(picked_id()),
    });
}

/// Picks the first light of `universe` (in graph order) that has ShadowAttributes.
pub fn pick_first_caster(ctx: &egui::Context, universe: &j3d_utils::universe::SimpleUniverse) {
    let first = crate::inspector::lights(universe)
        .into_iter()
        .find(|l| l.values().shadow.is_some());
    pick_light(ctx, first.map(|l| l.object_id()));
}

/// The filters the inspector offers, by name.
const FILTERS: [(ShadowFilter, &str); 6] = [
    (ShadowFilter::Hard, "hard (one tap)"),
    (ShadowFilter::Pcf(3), "PCF 3×3"),
    (ShadowFilter::Pcf(5), "PCF 5×5"),
    (ShadowFilter::Pcf(7), "PCF 7×7"),
    (ShadowFilter::Pcf(9), "PCF 9×9"),
    (ShadowFilter::Poisson(2.0), "Poisson disk"),
];

/// The name of a filter in the inspector.
fn filter_name(f: ShadowFilter) -> String {
    match f {
        ShadowFilter::Poisson(r) => format!("Poisson disk, {r:.1} texels"),
        ShadowFilter::Pcf(k) => format!("PCF {k}×{k}"),
        ShadowFilter::Hard => "hard (one tap)".into(),
    }
}

/// A fresh ShadowAttributes whose fields stay writable once it is live (the viewer lifts
/// the capability rule for the graph it shows, as for the rest of the graph).
fn writable_attributes() -> j3d_core::Result<ShadowAttributes> {
    let a = ShadowAttributes::new();
    for bit in [
        ShadowAttributes::ALLOW_MAP_SIZE_WRITE,
        ShadowAttributes::ALLOW_BIAS_WRITE,
        ShadowAttributes::ALLOW_FILTER_WRITE,
    ] {
        a.set_capability(bit)?;
    }
    Ok(a)
}

/// A light's shadow controls in the inspector: the switch (`setShadow`), and when it casts,
/// the map size, the bias (constant, slope) and the filter of its ShadowAttributes, and
/// whether the canvas shows its map. Every change goes through the setters, so their checks
/// apply and a refusal shows in the status line.
pub fn light_controls(ui: &mut egui::Ui, l: &Light, edits: &mut Edits) {
    let v = l.values();
    if matches!(v.kind, LightKind::Ambient) {
        return;
    }
    let id = l.object_id();
    let mut on = v.shadow.is_some();
    if ui
        .checkbox(&mut on, "casts shadows")
        .on_hover_text(
            "setShadow: a shadow map for this light (two-pass z-buffer; not in Java 3D). \
             The renderer menu's shadows switch gives every light the defaults",
        )
        .changed()
    {
        if on {
            match writable_attributes() {
                Ok(a) => edits.apply(l.set_shadow(Some(&a))),
                Err(e) => edits.apply(Err(e)),
            }
        } else {
            edits.apply(l.set_shadow(None));
            if picked_light(ui.ctx()) == Some(id) {
                pick_light(ui.ctx(), None);
            }
        }
    }
    let Some(a) = v.shadow else {
        return;
    };
    let s = a.values();
    ui.indent(("shadow", id), |ui| {
        let mut shown = picked_light(ui.ctx()) == Some(id);
        if ui
            .checkbox(&mut shown, "show its shadow map")
            .on_hover_text(
                "the light's depth map as an inset over the picture (near dark, far light), \
                 and its frustum drawn over the scene",
            )
            .changed()
        {
            pick_light(ui.ctx(), shown.then_some(id));
        }
        let mut size = s.map_size;
        egui::ComboBox::from_id_salt(("map size", id))
            .selected_text(format!("{size}²"))
            .show_ui(ui, |ui| {
                for k in 6..=13 {
                    ui.selectable_value(&mut size, 1 << k, format!("{}²", 1 << k));
                }
            })
            .response
            .on_hover_text("setMapSize: the map's texels along each side");
        if size != s.map_size {
            edits.apply(a.set_map_size(size));
        }
        let (mut constant, mut slope) = (s.constant_bias, s.slope_bias);
        let mut moved = false;
        ui.horizontal(|ui| {
            ui.label("bias");
            moved |= ui
                .add(
                    egui::DragValue::new(&mut constant)
                        .range(0.0..=100.0)
                        .speed(0.05)
                        .prefix("constant "),
                )
                .on_hover_text(
                    "setBias: the constant part, in texels (0 shows acne, a lot peter-panning)",
                )
                .changed();
            moved |= ui
                .add(
                    egui::DragValue::new(&mut slope)
                        .range(0.0..=100.0)
                        .speed(0.05)
                        .prefix("slope "),
                )
                .on_hover_text(
                    "setBias: texels per unit of tan θ, θ between the normal and the light",
                )
                .changed();
        });
        if moved {
            edits.apply(a.set_bias(constant, slope));
        }
        let mut filter = s.filter;
        egui::ComboBox::from_id_salt(("filter", id))
            .selected_text(filter_name(filter))
            .show_ui(ui, |ui| {
                for (f, name) in FILTERS {
                    let same = std::mem::discriminant(&f) == std::mem::discriminant(&filter)
                        && (matches!(f, ShadowFilter::Poisson(_)) || f == filter);
                    if ui.selectable_label(same, name).clicked() && !same {
                        filter = f;
                    }
                }
            })
            .response
            .on_hover_text(
                "setFilter: one tap, k×k percentage-closer taps, or 16 Poisson-disk taps",
            );
        if let ShadowFilter::Poisson(mut r) = filter
            && ui
                .add(egui::Slider::new(&mut r, 0.5..=16.0).text("radius (texels)"))
                .on_hover_text("how far the Poisson disk's taps reach")
                .changed()
        {
            filter = ShadowFilter::Poisson(r);
        }
        if filter != s.filter {
            edits.apply(a.set_filter(filter));
        }
    });
}

/// The depth test behind each light's `S_j` at the probed pixel: where the point falls in
/// the light's map, the distance stored there against the point's own (both from the
/// light), the bias, and the verdict.
pub fn probe_depths(ui: &mut egui::Ui, p: &PixelProbe) {
    let Some(e) = &p.at_pixel else {
        return;
    };
    let tests: Vec<_> = e
        .lights
        .iter()
        .filter_map(|l| Some((l, l.shadow_test?)))
        .collect();
    if tests.is_empty() {
        return;
    }
    ui.separator();
    ui.strong("Shadow maps: the depth test behind S_j")
        .on_hover_text(
            "the point taken to the light's space (T_L·T_V⁻¹): it is in shadow where the map \
             stores something nearer the light than the point, less the bias",
        );
    // One wrapped line per light: the panel stays narrow.
    for (l, t) in tests {
        let face = t
            .face
            .and_then(|f| FACES.get(f))
            .map_or(String::new(), |f| format!("face {f}, "));
        let stored = t
            .stored
            .map_or("nothing (far plane)".into(), |d| format!("{d:.4}"));
        let verdict = if t.factor == 0.0 {
            "in shadow"
        } else if t.factor == 1.0 {
            "lit"
        } else {
            "partly lit (filter taps disagree)"
        };
        ui.label(format!(
            "{} {}: {face}texel ({}, {}): stored {stored} vs fragment {:.4} − bias {:.4}, so \
             S_j = {:.3}, {verdict}",
            l.kind, l.light, t.texel[0], t.texel[1], t.fragment, t.bias, t.factor
        ));
    }
}

/// The faces of a map by index: one for a directional or spot light, six for a cube map.
const FACES: [&str; 6] = ["+x", "−x", "+y", "−y", "+z", "−z"];

/// Where each face of a cube map goes in the unfolded cross (column, row of a 4 × 3 grid),
/// by face index (+x, −x, +y, −y, +z, −z): the middle row goes round the light as the faces
/// turn (+x, +z, −x, −z, each up = +y), +y sits above −z and −y under +z, so that every
/// edge of the cross joins the faces that meet there.
const CROSS: [(u32, u32); 6] = [(0, 1), (2, 1), (3, 0), (1, 2), (1, 1), (3, 1)];

/// The edge of one face in the inset, in pixels.
const FACE_PIXELS: u32 = 192;

/// The shadow map of one light and its frustum, for the canvas.
#[derive(Clone, Debug)]
pub struct ShadowInset {
    /// The map's depths as grey (near dark, far light, nothing drawn white); a cube map's
    /// six faces unfolded as a cross, the rest transparent.
    pub image: image::RgbaImage,
    /// The edges of the light's frustum (each face's), in canvas pixels.
    pub edges: Vec<[Vec2; 2]>,
    /// What the inset shows, said under it.
    pub caption: String,
}

impl ShadowInset {
    /// The inset of a picture drawn `dx` columns right of the canvas's left edge.
    pub fn shifted(mut self, dx: f32) -> ShadowInset {
        for e in &mut self.edges {
            for p in e {
                p.x += dx;
            }
        }
        self
    }
}

/// The inset of the light with object id `light` in the frame just drawn from `snap`
/// (`maps`: the renderer's shadow maps of that frame); `None` when it cast no shadow.
pub fn inset(maps: &[Option<ShadowMap>], snap: &Snapshot, light: usize) -> Option<ShadowInset> {
    let j = snap.lights.iter().position(|l| l.node_id == light)?;
    let map = maps.get(j)?.as_ref()?;
    let cube = map.faces.len() == 6;
    let (cols, rows) = if cube { (4, 3) } else { (1, 1) };
    let mut image = image::RgbaImage::new(cols * FACE_PIXELS, rows * FACE_PIXELS);
    let step = map.size as f32 / FACE_PIXELS as f32;
    let texel = |f: usize, x: u32, y: u32| {
        let at = |v: u32| ((v as f32 + 0.5) * step) as u32;
        map.stored_depth(f, at(x), at(y))
    };
    // Grey over the depths drawn, so that the casters' relief shows.
    let near = (0..map.faces.len())
        .flat_map(|f| (0..FACE_PIXELS).flat_map(move |y| (0..FACE_PIXELS).map(move |x| (f, x, y))))
        .map(|(f, x, y)| texel(f, x, y))
        .fold(1.0f32, f32::min);
    let span = (1.0 - near).max(1e-6);
    for (f, _) in map.faces.iter().enumerate() {
        let (c, r) = if cube { CROSS[f] } else { (0, 0) };
        for y in 0..FACE_PIXELS {
            for x in 0..FACE_PIXELS {
                let g = (255.0 * ((texel(f, x, y) - near) / span).clamp(0.0, 1.0)) as u8;
                image.put_pixel(
                    c * FACE_PIXELS + x,
                    r * FACE_PIXELS + y,
                    image::Rgba([g, g, g, 255]),
                );
            }
        }
    }
    let kind = match snap.lights[j].values.kind {
        LightKind::Directional { .. } => "DirectionalLight: orthographic",
        LightKind::Spot { .. } if !cube => "SpotLight: perspective over the cone",
        _ => "cube map, six faces (+y above −z, −y under +z)",
    };
    Some(ShadowInset {
        image,
        edges: frustum_edges(map, &snap.camera),
        caption: format!("light {j}, {kind}, {}²", map.size),
    })
}

/// The twelve edges of each face's frustum (the light's clip-space cube taken back to the
/// viewer's eye space, `(T_L·T_V⁻¹)⁻¹`), projected with the current view; an edge with an
/// end behind the viewer is left out.
fn frustum_edges(map: &ShadowMap, camera: &Camera) -> Vec<[Vec2; 2]> {
    let mut out = Vec::new();
    for face in &map.faces {
        let to_eye = face.eye_to_light.inverse();
        let corner = |i: usize| {
            let ndc = Vec4::new(
                if i & 1 == 0 { -1.0 } else { 1.0 },
                if i & 2 == 0 { -1.0 } else { 1.0 },
                if i & 4 == 0 { -1.0 } else { 1.0 },
                1.0,
            );
            let q = to_eye * ndc;
            (q.w.abs() > 1e-9).then(|| q.truncate() / q.w)
        };
        let corners: Vec<Option<Vec3>> = (0..8).map(corner).collect();
        for a in 0..8usize {
            for bit in [1, 2, 4] {
                let b = a | bit;
                if b == a {
                    continue;
                }
                let ends = corners[a]
                    .zip(corners[b])
                    .filter(|(p, q)| p.z < 0.0 && q.z < 0.0)
                    .and_then(|(p, q)| camera.eye_to_window(p).zip(camera.eye_to_window(q)));
                if let Some((p, q)) = ends {
                    out.push([p, q]);
                }
            }
        }
    }
    out
}

/// The frustum's edges on a transparent `width × height` picture (premultiplied RGBA), in
/// orange with a dark outline.
pub fn frustum_overlay(edges: &[[Vec2; 2]], width: u32, height: u32) -> Option<egui::ColorImage> {
    let mut pixmap = tiny_skia::Pixmap::new(width, height)?;
    let mut pb = tiny_skia::PathBuilder::new();
    for [a, b] in edges {
        if a.is_finite() && b.is_finite() {
            pb.move_to(a.x, a.y);
            pb.line_to(b.x, b.y);
        }
    }
    let path = pb.finish()?;
    let mut paint = tiny_skia::Paint {
        anti_alias: true,
        ..Default::default()
    };
    for (w, [r, g, b]) in [(4.0, [0, 0, 0]), (1.5, [255, 150, 30])] {
        paint.set_color(tiny_skia::Color::from_rgba8(r, g, b, 255));
        let stroke = tiny_skia::Stroke {
            width: w,
            ..Default::default()
        };
        pixmap.stroke_path(
            &path,
            &paint,
            &stroke,
            tiny_skia::Transform::identity(),
            None,
        );
    }
    Some(egui::ColorImage::from_rgba_premultiplied(
        [width as usize, height as usize],
        pixmap.data(),
    ))
}

/// The inset on screen: the map's texture, the frustum's, and the caption.
pub struct ShadowOverlay {
    map: egui::TextureHandle,
    frustum: Option<egui::TextureHandle>,
    caption: String,
}

impl ShadowOverlay {
    /// Uploads the inset that came with a picture of the given size.
    pub fn new(ctx: &egui::Context, inset: &ShadowInset, [w, h]: [u32; 2]) -> ShadowOverlay {
        let size = [inset.image.width() as usize, inset.image.height() as usize];
        let pixels = egui::ColorImage::from_rgba_unmultiplied(size, inset.image.as_raw());
        ShadowOverlay {
            map: ctx.load_texture("shadow map", pixels, egui::TextureOptions::NEAREST),
            frustum: frustum_overlay(&inset.edges, w, h)
                .map(|img| ctx.load_texture("light frustum", img, egui::TextureOptions::LINEAR)),
            caption: inset.caption.clone(),
        }
    }

    /// Paints the frustum over the picture in `rect` and the map in its top right corner
    /// (at most a third of the picture's width), with its caption. Painted, not a widget:
    /// the picture keeps its clicks and drags.
    pub fn paint(&self, ui: &egui::Ui, rect: egui::Rect) {
        let painter = ui.painter_at(rect);
        let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
        if let Some(f) = &self.frustum {
            painter.image(f.id(), rect, uv, egui::Color32::WHITE);
        }
        let size = self.map.size_vec2();
        let scale = (rect.width() / 3.0 / size.x)
            .min(rect.height() / 2.0 / size.y)
            .min(1.0);
        let font = egui::FontId::proportional(12.0);
        let galley = painter.layout(
            self.caption.clone(),
            font,
            egui::Color32::WHITE,
            size.x * scale,
        );
        let at = egui::pos2(rect.max.x - size.x * scale - 8.0, rect.min.y + 30.0);
        let inset = egui::Rect::from_min_size(at, size * scale);
        painter.rect_filled(
            inset.expand(3.0).union(egui::Rect::from_min_size(
                inset.left_bottom(),
                galley.size() + egui::vec2(0.0, 4.0),
            )),
            3.0,
            egui::Color32::from_black_alpha(180),
        );
        painter.image(self.map.id(), inset, uv, egui::Color32::WHITE);
        painter.rect_stroke(
            inset,
            0.0,
            egui::Stroke::new(1.0, egui::Color32::from_rgb(255, 150, 30)),
            egui::StrokeKind::Outside,
        );
        painter.galley(
            inset.left_bottom() + egui::vec2(0.0, 2.0),
            galley,
            egui::Color32::WHITE,
        );
    }
}
