//! The picture in the middle of the window: the job asked of the render worker, the picture
//! it sent back (as an egui texture, with what it shows), how often pictures arrive, and what
//! is drawn over it (the halves of a split canvas, the probe's vectors).

use crate::probe_view::ProbeResult;
use crate::settings::CanvasSettings;
use crate::worker::{Job, RenderWorker};
use eframe::egui;
use std::collections::VecDeque;
use std::time::{Duration, Instant};

/// The largest canvas edge the viewer asks for.
const MAX_EDGE: u32 = 4096;

/// What the picture on screen shows.
#[derive(Clone, Debug)]
pub struct Shown {
    /// The job the picture answers.
    pub job: Job,
    /// The renderer's time for it, in milliseconds.
    pub render_ms: f64,
}

impl Shown {
    /// Where a pixel of the canvas lies on the canvas the example sees: each half of a
    /// split canvas shows the middle of a picture of the whole canvas. Returns the pixel in
    /// that canvas and its size.
    pub fn canvas_of(&self, [x, y]: [u32; 2]) -> ([u32; 2], [u32; 2]) {
        (
            [self.shift_of(x).apply(x), y],
            [self.job.width, self.job.height],
        )
    }

    /// The columns between the screen and the canvas the example sees, for the half of the
    /// canvas column `x` lies in.
    pub fn shift_of(&self, x: u32) -> Shift {
        let w = self.job.width;
        let (x0, width) = match self.job.split {
            Some(_) if x >= w / 2 => (w / 2, w - w / 2),
            Some(_) => (0, w / 2),
            None => (0, w),
        };
        Shift((w - width) as i64 / 2 - x0 as i64)
    }

    /// The canvas pixel under a screen position, if it is on the picture drawn in `rect`.
    pub fn pixel_at(&self, ui: &egui::Ui, rect: egui::Rect, pos: egui::Pos2) -> Option<[u32; 2]> {
        let d = (pos - rect.min) / self.points_per_pixel(ui.ctx().pixels_per_point());
        let (x, y) = (d.x.floor(), d.y.floor());
        (x >= 0.0 && y >= 0.0 && (x as u32) < self.job.width && (y as u32) < self.job.height)
            .then_some([x as u32, y as u32])
    }
}

impl Shown {
    /// How many points of the screen one pixel of the picture covers along each axis, at
    /// `ppp` pixels per point.
    pub fn points_per_pixel(&self, ppp: f32) -> f32 {
        self.job.scale as f32 / ppp
    }
}

/// Columns added to a screen column to give the column of the canvas the example sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shift(pub i64);

impl Shift {
    /// Column `x` of the screen in the example's canvas (0 at the left edge at the least).
    pub fn apply(self, x: u32) -> u32 {
        (x as i64 + self.0).max(0) as u32
    }
}

/// The canvas: the render worker and the pictures it sends.
pub struct Canvas {
    worker: RenderWorker,
    /// The newest job sent to the worker.
    requested: Option<Job>,
    shown: Option<Shown>,
    texture: Option<egui::TextureHandle>,
    picture: Option<image::RgbaImage>,
    /// When the pictures of the last second arrived.
    presented: VecDeque<Instant>,
    /// Where the picture was last drawn, in window pixels.
    rect: Option<egui::Rect>,
    /// Counts the interface's changes to the scene (see [`Job::revision`]).
    revision: u64,
}

impl Canvas {
    /// A canvas with its render worker, which repaints `ctx` when a picture is ready.
    pub fn new(ctx: &egui::Context) -> Canvas {
        let wake = ctx.clone();
        Canvas {
            worker: RenderWorker::spawn(move || wake.request_repaint()),
            requested: None,
            shown: None,
            texture: None,
            picture: None,
            presented: VecDeque::new(),
            rect: None,
            revision: 0,
        }
    }

    /// The worker's finished picture, if one arrived.
    pub fn poll(&mut self) -> Option<Result<crate::worker::Rendered, String>> {
        self.worker.poll()
    }

    /// Puts a finished picture on screen.
    pub fn present(&mut self, ctx: &egui::Context, shown: Shown, image: image::RgbaImage) {
        let size = [image.width() as usize, image.height() as usize];
        let pixels = egui::ColorImage::from_rgba_unmultiplied(size, image.as_raw());
        match &mut self.texture {
            Some(t) => t.set(pixels, egui::TextureOptions::NEAREST),
            None => {
                self.texture =
                    Some(ctx.load_texture("canvas", pixels, egui::TextureOptions::NEAREST))
            }
        }
        let now = Instant::now();
        self.presented.push_back(now);
        while self
            .presented
            .front()
            .is_some_and(|t| now.duration_since(*t) > Duration::from_secs(1))
        {
            self.presented.pop_front();
        }
        self.shown = Some(shown);
        self.picture = Some(image);
    }

    /// Asks for a new picture after a change to the scene (navigation, an edit).
    pub fn scene_changed(&mut self) {
        self.revision += 1;
    }

    /// The revision of the scene the next job asks for.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// Sends `job` to the worker unless it is the one asked for last.
    pub fn request(&mut self, job: Job) {
        if self.requested.as_ref() != Some(&job) {
            self.requested = Some(job.clone());
            self.worker.submit(job);
        }
    }

    /// What the picture on screen shows, once one arrived.
    pub fn shown(&self) -> Option<&Shown> {
        self.shown.as_ref()
    }

    /// The picture on screen (RGBA, top row first).
    pub fn picture(&self) -> Option<&image::RgbaImage> {
        self.picture.as_ref()
    }

    /// Whether a picture is on screen.
    pub fn has_texture(&self) -> bool {
        self.texture.is_some()
    }

    /// Where the picture was last drawn, in window pixels.
    pub fn rect(&self) -> Option<egui::Rect> {
        self.rect
    }

    /// Whether the picture on screen answers the newest request (nothing left to render).
    pub fn is_current(&self) -> bool {
        !self.worker.is_busy() && self.shown.as_ref().map(|s| &s.job) == self.requested.as_ref()
    }

    /// Pictures shown per second over the last second.
    pub fn frames_per_second(&self) -> f64 {
        self.presented.len().saturating_sub(1) as f64
    }

    /// The size in pixels of the picture that fills the space `ui` has left, and how many
    /// screen pixels each of its pixels covers along each axis ([`Job::scale`]): 1, unless
    /// the space is wider or taller than the largest texture the display takes (or
    /// 4096 pixels), when the picture is rendered that many times smaller and drawn
    /// enlarged.
    pub fn size_for(ui: &egui::Ui) -> ([u32; 2], u32) {
        let points = ui.available_size();
        let ppp = ui.ctx().pixels_per_point();
        let largest = (ui.ctx().input(|i| i.max_texture_side) as u32).clamp(16, MAX_EDGE);
        let screen = |v: f32| ((v * ppp).round() as u32).max(16);
        let [w, h] = [screen(points.x), screen(points.y)];
        let scale = w.max(h).div_ceil(largest).max(1);
        let px = |v: u32| (v / scale).clamp(16, largest);
        ([px(w), px(h)], scale)
    }

    /// Draws the picture, which senses clicks and drags (a spinner while there is none).
    pub fn image(&mut self, ui: &mut egui::Ui) -> Option<egui::Response> {
        let Some(t) = &self.texture else {
            ui.centered_and_justified(|ui| ui.spinner());
            return None;
        };
        let ppp = ui.ctx().pixels_per_point();
        let per_pixel = self
            .shown
            .as_ref()
            .map_or(1.0 / ppp, |s| s.points_per_pixel(ppp));
        let size = t.size_vec2() * per_pixel;
        let response = ui.add(
            egui::Image::new(t)
                .fit_to_exact_size(size)
                .alt_text("canvas")
                .sense(egui::Sense::click_and_drag()),
        );
        self.rect = Some(response.rect * ppp);
        Some(response)
    }

    /// Draws over the picture in `rect`: what each half of a split canvas shows, the
    /// probe's vectors with their labels, and a one-line `hint` along the bottom, if any.
    pub fn decorate(
        &self,
        ui: &mut egui::Ui,
        rect: egui::Rect,
        settings: &CanvasSettings,
        probe: Option<(&egui::TextureHandle, &ProbeResult)>,
        hint: Option<&str>,
    ) {
        let ppp = ui.ctx().pixels_per_point();
        // Painted, not a widget: it must not take the clicks and drags meant for the picture.
        if let Some(hint) = hint {
            let painter = ui.painter_at(rect);
            let galley = painter.layout_no_wrap(
                hint.to_owned(),
                egui::FontId::proportional(12.0),
                egui::Color32::WHITE,
            );
            let at = egui::pos2(rect.min.x + 6.0, rect.max.y - 6.0 - galley.size().y);
            painter.rect_filled(
                egui::Rect::from_min_size(at, galley.size()).expand(3.0),
                3.0,
                egui::Color32::from_black_alpha(150),
            );
            painter.galley(at, galley, egui::Color32::WHITE);
        }
        if let (Some(right), Some(shown)) = (&settings.split, &self.shown)
            && shown.job.split.is_some()
        {
            // Each half says what it shows; a line parts them.
            let painter = ui.painter_at(rect);
            let mid = rect.min.x + (shown.job.width / 2) as f32 * shown.points_per_pixel(ppp);
            painter.vline(
                mid,
                rect.y_range(),
                egui::Stroke::new(2.0, egui::Color32::DARK_GRAY),
            );
            for (x, text) in [(rect.min.x, settings.left.label()), (mid, right.label())] {
                let area = egui::Rect::from_min_size(
                    egui::pos2(x + 6.0, rect.min.y + 4.0),
                    egui::vec2(mid - rect.min.x - 12.0, 24.0),
                );
                ui.scope_builder(egui::UiBuilder::new().max_rect(area), |ui| {
                    ui.label(
                        egui::RichText::new(text)
                            .color(egui::Color32::WHITE)
                            .background_color(egui::Color32::from_black_alpha(160)),
                    );
                });
            }
        }
        if let Some((o, p)) = probe {
            let painter = ui.painter_at(rect);
            let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
            painter.image(o.id(), rect, uv, egui::Color32::WHITE);
            // Labels at the tips (an arrow seen end on, like v, gets none), outlined in
            // black so that they show on any colour, and moved down where one would cover
            // another.
            let font = egui::FontId::proportional(14.0);
            let mut placed: Vec<egui::Rect> = Vec::new();
            for a in p.arrows.iter().filter(|a| (a.to - a.from).length() > 4.0) {
                let per_pixel = self
                    .shown
                    .as_ref()
                    .map_or(1.0 / ppp, |s| s.points_per_pixel(ppp));
                let tip = rect.min + egui::vec2(a.to.x, a.to.y) * per_pixel;
                let [r, g, b] = a.color;
                let galley =
                    painter.layout_no_wrap(a.label.clone(), font.clone(), egui::Color32::WHITE);
                let mut at = tip + egui::vec2(4.0, -4.0 - galley.size().y);
                let mut area = egui::Rect::from_min_size(at, galley.size());
                while placed.iter().any(|p| p.intersects(area)) {
                    at.y += galley.size().y;
                    area = egui::Rect::from_min_size(at, galley.size());
                }
                placed.push(area);
                for d in [(-1.0, 0.0), (1.0, 0.0), (0.0, -1.0), (0.0, 1.0)] {
                    painter.galley_with_override_text_color(
                        at + egui::vec2(d.0, d.1),
                        galley.clone(),
                        egui::Color32::BLACK,
                    );
                }
                painter.galley_with_override_text_color(
                    at,
                    galley,
                    egui::Color32::from_rgb(r, g, b),
                );
            }
        }
    }
}
