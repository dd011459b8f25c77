//! What the canvas shows in place of the picture (docs/deferred.md): deferred shading's
//! G-buffer channels (normals, albedo), the depth buffer, and a heat map of how many
//! fragments each pixel shaded, forward or deferred (split the canvas to see both).

use eframe::egui;
use j3d_render::{Renderer, Snapshot};

/// What the canvas (or one half of it) shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FrameView {
    /// The picture.
    #[default]
    Picture,
    /// The G-buffer's eye-space normals, `(n + 1) / 2` as RGB (deferred shading only).
    Normals,
    /// The depth buffer: near dark, far light, nothing white.
    Depth,
    /// The G-buffer's albedo, Kd times the texel (deferred shading only).
    Albedo,
    /// How many fragments each pixel shaded (a heat map, see [`heat`]).
    ShadeCount,
}

/// The views, in the order the menu lists them.
const VIEWS: [FrameView; 5] = [
    FrameView::Picture,
    FrameView::Normals,
    FrameView::Depth,
    FrameView::Albedo,
    FrameView::ShadeCount,
];

/// The grey of a pixel the G-buffer holds nothing for although something was drawn there
/// (an unlit, flat or Gouraud shape, a line or a point: shaded at once).
const SHADED_AT_ONCE: [u8; 3] = [60, 60, 60];

/// The most shading counts the heat map tells apart: this many and more are red.
pub const HEAT_MAX: u32 = 64;

impl std::str::FromStr for FrameView {
    type Err = String;
    fn from_str(s: &str) -> Result<FrameView, String> {
        match s {
            "picture" => Ok(FrameView::Picture),
            "normals" => Ok(FrameView::Normals),
            "depth" => Ok(FrameView::Depth),
            "albedo" => Ok(FrameView::Albedo),
            "shade-count" => Ok(FrameView::ShadeCount),
            _ => Err(format!(
                "no view '{s}': picture, normals, depth, albedo or shade-count"
            )),
        }
    }
}

impl FrameView {
    /// The name in the menu and over the picture.
    pub fn label(self) -> &'static str {
        match self {
            FrameView::Picture => "picture",
            FrameView::Normals => "G-buffer normals",
            FrameView::Depth => "depth buffer",
            FrameView::Albedo => "G-buffer albedo",
            FrameView::ShadeCount => "shade count",
        }
    }

    fn tooltip(self) -> &'static str {
        match self {
            FrameView::Picture => "the rendered picture",
            FrameView::Normals => {
                "the eye-space normal deferred shading stored at each pixel, (n + 1)/2 as RGB \
                 (grey: shaded at once, not deferred)"
            }
            FrameView::Depth => "the z-buffer: near dark, far light, nothing white",
            FrameView::Albedo => {
                "the diffuse colour Kd (times the texel) deferred shading stored at each pixel \
                 (grey: shaded at once, not deferred)"
            }
            FrameView::ShadeCount => {
                "how many times each pixel was shaded: black 0, blue 1, then green, yellow \
                 and red at 64 or more (log scale); forward shades every fragment that passes \
                 the depth test, deferred each visible pixel once"
            }
        }
    }

    /// Whether the view reads the G-buffer (it needs deferred shading).
    pub fn needs_gbuffer(self) -> bool {
        matches!(self, FrameView::Normals | FrameView::Albedo)
    }

    /// The view's choices, in the renderer menu; the G-buffer's are disabled unless
    /// `deferred`.
    pub fn menu(&mut self, ui: &mut egui::Ui, deferred: bool) {
        ui.label("show");
        for v in VIEWS {
            ui.add_enabled_ui(deferred || !v.needs_gbuffer(), |ui| {
                ui.radio_value(self, v, v.label())
                    .on_hover_text(v.tooltip())
                    .on_disabled_hover_text("tick \"deferred\" to fill the G-buffer");
            });
        }
        if self.needs_gbuffer() && !deferred {
            *self = FrameView::Picture;
        }
    }
}

/// The heat-map colour of a shading count: black for 0, then from blue (1) through cyan,
/// green and yellow to red ([`HEAT_MAX`] and more), on a log scale.
pub fn heat(count: u32) -> [u8; 3] {
    if count == 0 {
        return [0, 0, 0];
    }
    let t = ((count as f32).log2() / (HEAT_MAX as f32).log2()).clamp(0.0, 1.0);
    // Blue → cyan → green → yellow → red, four equal steps.
    const STOPS: [[f32; 3]; 5] = [
        [40.0, 60.0, 255.0],
        [0.0, 220.0, 255.0],
        [40.0, 230.0, 40.0],
        [255.0, 230.0, 0.0],
        [255.0, 30.0, 20.0],
    ];
    let x = t * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f32;
    std::array::from_fn(|c| (STOPS[i][c] + (STOPS[i + 1][c] - STOPS[i][c]) * f).round() as u8)
}

/// The heat map's key, painted in the bottom right corner of the picture in `rect`: the
/// colour of 1, 2, 4, … [`HEAT_MAX`] shadings.
pub fn paint_legend(ui: &egui::Ui, rect: egui::Rect) {
    let painter = ui.painter_at(rect);
    let font = egui::FontId::proportional(11.0);
    let counts: Vec<u32> = (0..=HEAT_MAX.ilog2()).map(|k| 1 << k).collect();
    let cell = egui::vec2(26.0, 14.0);
    let width = cell.x * counts.len() as f32;
    let origin = egui::pos2(rect.max.x - width - 10.0, rect.max.y - 2.0 * cell.y - 12.0);
    painter.rect_filled(
        egui::Rect::from_min_size(origin, egui::vec2(width, 2.0 * cell.y)).expand(4.0),
        3.0,
        egui::Color32::from_black_alpha(190),
    );
    for (i, &n) in counts.iter().enumerate() {
        let at = origin + egui::vec2(i as f32 * cell.x, 0.0);
        let [r, g, b] = heat(n);
        painter.rect_filled(
            egui::Rect::from_min_size(at, cell),
            0.0,
            egui::Color32::from_rgb(r, g, b),
        );
        let text = if n == HEAT_MAX {
            format!("{n}+")
        } else {
            n.to_string()
        };
        painter.text(
            at + egui::vec2(cell.x / 2.0, cell.y),
            egui::Align2::CENTER_TOP,
            text,
            font.clone(),
            egui::Color32::WHITE,
        );
    }
}

/// The picture of `view` for the frame `renderer` just drew from `snap`; `None` for
/// [`FrameView::Picture`] (the picture itself) or when the frame did not keep what the view
/// needs (no counts, no G-buffer: the picture is shown).
pub fn image(renderer: &Renderer, snap: &Snapshot, view: FrameView) -> Option<image::RgbaImage> {
    let g = renderer.gbuffer(snap);
    let (w, h) = g.size();
    let pixel = |rgb: [u8; 3]| image::Rgba([rgb[0], rgb[1], rgb[2], 255]);
    let unit = |v: f32| (255.0 * v.clamp(0.0, 1.0)).round() as u8;
    let stored = |x, y, f: &dyn Fn(j3d_render::GBufferTexel) -> [u8; 3]| match g.texel(x, y) {
        Some(t) => f(t),
        None if g.depth(x, y) < 1.0 => SHADED_AT_ONCE,
        None => [0, 0, 0],
    };
    match view {
        FrameView::Picture => None,
        FrameView::ShadeCount => {
            let counts = renderer.shade_counts()?;
            Some(image::RgbaImage::from_fn(w, h, |x, y| {
                pixel(heat(counts.get(x, y)))
            }))
        }
        FrameView::Depth => {
            let drawn = (0..h).flat_map(|y| (0..w).map(move |x| (x, y)));
            let (near, far) = drawn
                .map(|(x, y)| g.depth(x, y))
                .filter(|&d| d < 1.0)
                .fold((1.0f32, 0.0f32), |(lo, hi), d| (lo.min(d), hi.max(d)));
            let span = (far - near).max(1e-9);
            Some(image::RgbaImage::from_fn(w, h, |x, y| {
                let d = g.depth(x, y);
                let v = if d < 1.0 {
                    unit(0.1 + 0.8 * (d - near) / span)
                } else {
                    255
                };
                pixel([v; 3])
            }))
        }
        FrameView::Normals | FrameView::Albedo => {
            if !g.holds_gbuffer() {
                return None;
            }
            Some(image::RgbaImage::from_fn(w, h, |x, y| {
                pixel(stored(x, y, &|t| {
                    let c = if view == FrameView::Normals {
                        (t.normal + 1.0) * 0.5
                    } else {
                        t.albedo
                    };
                    [unit(c.x), unit(c.y), unit(c.z)]
                }))
            }))
        }
    }
}
