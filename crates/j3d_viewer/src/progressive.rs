//! Progressive display of a ray-traced picture: the worker sends every tile as the tracer
//! finishes it ([`j3d_raytrace::RayTracer::trace_scene`]), the canvas paints the tiles over
//! the picture it shows, and a progress bar with the rays per second runs along the bottom
//! of the canvas until the picture is complete. Any change (camera, time, settings) cancels
//! the trace in flight ([`j3d_raytrace::Progress::cancel`]); its late tiles are dropped.

use eframe::egui;
use j3d_raytrace::Progress;
use std::sync::Arc;
use std::time::Instant;

/// A finished tile of a ray-traced picture, in canvas pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct TileUpdate {
    /// The job it belongs to ([`crate::worker::RenderWorker`] numbers them).
    pub serial: u64,
    /// The size of the canvas it is part of.
    pub canvas: [u32; 2],
    /// Its left column on the canvas.
    pub x: u32,
    /// Its top row.
    pub y: u32,
    /// Its width.
    pub width: u32,
    /// Its pixels, RGBA8, row by row.
    pub pixels: Vec<[u8; 4]>,
}

/// A trace in flight, as the interface watches it.
#[derive(Clone, Debug)]
pub struct Tracing {
    /// The tracer's counters (shared with the worker), and its cancel switch.
    pub progress: Arc<Progress>,
    /// When the job was sent.
    pub started: Instant,
}

impl Tracing {
    /// Tiles finished, tiles in the frame, and rays per second so far.
    pub fn status(&self) -> (usize, usize, f64) {
        let (done, total) = self.progress.tiles();
        let seconds = self.started.elapsed().as_secs_f64().max(1e-6);
        (done, total, self.progress.rays() as f64 / seconds)
    }
}

/// The picture being painted tile by tile.
#[derive(Default)]
pub struct Progressive {
    image: Option<image::RgbaImage>,
}

impl Progressive {
    /// Paints `tiles` over the picture in progress, which starts as `shown` (the last
    /// complete picture) when it has the tiles' size, else black. Returns the picture when
    /// a tile was painted.
    pub fn paint(
        &mut self,
        shown: Option<&image::RgbaImage>,
        tiles: Vec<TileUpdate>,
    ) -> Option<&image::RgbaImage> {
        let mut painted = false;
        for t in tiles {
            let [w, h] = t.canvas;
            let image = match &mut self.image {
                Some(i) if i.dimensions() == (w, h) => i,
                slot => slot.insert(match shown {
                    Some(s) if s.dimensions() == (w, h) => s.clone(),
                    _ => image::RgbaImage::from_pixel(w, h, image::Rgba([0, 0, 0, 255])),
                }),
            };
            for (k, p) in t.pixels.iter().enumerate() {
                let (x, y) = (t.x + k as u32 % t.width, t.y + k as u32 / t.width);
                if x < w && y < h {
                    image.put_pixel(x, y, image::Rgba(*p));
                }
            }
            painted = true;
        }
        if painted { self.image.as_ref() } else { None }
    }

    /// Forgets the picture in progress (a complete picture arrived).
    pub fn clear(&mut self) {
        self.image = None;
    }
}

/// The progress bar along the bottom of the canvas in `rect`: tiles done and rays per
/// second.
pub fn progress_bar(ui: &mut egui::Ui, rect: egui::Rect, tracing: &Tracing) {
    let (done, total, rays_per_second) = tracing.status();
    let fraction = if total == 0 {
        0.0
    } else {
        done as f32 / total as f32
    };
    let area = egui::Rect::from_min_max(
        egui::pos2(rect.min.x + 6.0, rect.max.y - 52.0),
        egui::pos2(rect.max.x - 6.0, rect.max.y - 30.0),
    );
    ui.scope_builder(egui::UiBuilder::new().max_rect(area), |ui| {
        ui.add(
            egui::ProgressBar::new(fraction)
                .text(format!(
                    "ray tracing: {done} of {total} tiles · {:.2} Mrays/s",
                    rays_per_second / 1e6
                ))
                .desired_width(area.width()),
        );
    });
}
