//! A Background's image drawn behind everything, with Java 3D's six scale modes. Pixels
//! the image does not cover keep the background colour.

use crate::framebuffer::TILE;
use j3d_core::{Background, ImageComponent2D};
use std::sync::Arc;

/// The active background image, ready to copy.
#[derive(Clone, Debug, PartialEq)]
pub struct BackgroundImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Packed RGBA8, row 0 at the top.
    pub pixels: Vec<u32>,
    /// SCALE_NONE … SCALE_NONE_CENTER.
    pub mode: i32,
}

impl BackgroundImage {
    /// The image of a background node, if it has one.
    pub fn new(image: &ImageComponent2D, mode: i32) -> Arc<BackgroundImage> {
        let d = image.data();
        let rows: Vec<u32> = (0..d.height)
            .flat_map(|r| {
                let src = if d.y_up { d.height - 1 - r } else { r };
                let row = &d.pixels[(src * d.width) as usize..((src + 1) * d.width) as usize];
                row.iter()
                    .map(|p| u32::from_le_bytes([p[0], p[1], p[2], 255]))
                    .collect::<Vec<_>>()
            })
            .collect();
        Arc::new(BackgroundImage {
            width: d.width,
            height: d.height,
            pixels: rows,
            mode,
        })
    }

    /// The image pixel shown at canvas pixel (x, y) of a `w × h` canvas, if any.
    pub fn at(&self, x: u32, y: u32, w: u32, h: u32) -> Option<u32> {
        let (iw, ih) = (self.width as i64, self.height as i64);
        let (x, y) = (x as i64, y as i64);
        let scaled = |s: f64| -> (i64, i64) {
            (
                ((x as f64 + 0.5) / s).floor() as i64,
                ((y as f64 + 0.5) / s).floor() as i64,
            )
        };
        let (sx, sy) = match self.mode {
            Background::SCALE_REPEAT => (x.rem_euclid(iw), y.rem_euclid(ih)),
            Background::SCALE_NONE_CENTER => (x - (w as i64 - iw) / 2, y - (h as i64 - ih) / 2),
            Background::SCALE_FIT_ALL => (
                (x * 2 + 1) * iw / (2 * w as i64),
                (y * 2 + 1) * ih / (2 * h as i64),
            ),
            Background::SCALE_FIT_MIN => scaled((w as f64 / iw as f64).min(h as f64 / ih as f64)),
            Background::SCALE_FIT_MAX => scaled((w as f64 / iw as f64).max(h as f64 / ih as f64)),
            // SCALE_NONE: actual size from the top-left corner.
            _ => (x, y),
        };
        ((0..iw).contains(&sx) && (0..ih).contains(&sy))
            .then(|| self.pixels[(sy * iw + sx) as usize])
    }

    /// Fills the colours of the tile whose top-left pixel is `origin` on a `canvas` of
    /// (width, height): the image where it covers, `clear` elsewhere.
    pub fn fill_tile(&self, color: &mut [u32], origin: (u32, u32), canvas: (u32, u32), clear: u32) {
        let (w, h) = canvas;
        for (k, c) in color.iter_mut().enumerate() {
            let (x, y) = (origin.0 + (k % TILE) as u32, origin.1 + (k / TILE) as u32);
            *c = if x < w && y < h {
                self.at(x, y, w, h).unwrap_or(clear)
            } else {
                clear
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(mode: i32) -> BackgroundImage {
        // 4×2, pixel value = 10·row + column.
        BackgroundImage {
            width: 4,
            height: 2,
            pixels: (0..8).map(|k| 10 * (k / 4) + k % 4).collect(),
            mode,
        }
    }

    #[test]
    fn every_scale_mode_maps_pixels_as_java3d() {
        let none = image(Background::SCALE_NONE);
        assert_eq!(none.at(3, 1, 8, 8), Some(13));
        assert_eq!(
            none.at(4, 0, 8, 8),
            None,
            "outside the image: background colour"
        );
        let rep = image(Background::SCALE_REPEAT);
        assert_eq!(rep.at(5, 3, 8, 8), Some(11));
        let centre = image(Background::SCALE_NONE_CENTER);
        assert_eq!(
            centre.at(2, 3, 8, 8),
            Some(0),
            "an 8×8 canvas puts the 4×2 image at (2, 3)"
        );
        let all = image(Background::SCALE_FIT_ALL);
        assert_eq!(all.at(7, 7, 8, 8), Some(13));
        assert_eq!(all.at(0, 3, 8, 8), Some(0));
        let min = image(Background::SCALE_FIT_MIN);
        assert_eq!(min.at(7, 3, 8, 8), Some(13), "scaled by 2 to 8×4");
        assert_eq!(min.at(0, 4, 8, 8), None);
        let max = image(Background::SCALE_FIT_MAX);
        assert_eq!(max.at(7, 7, 8, 8), Some(11), "scaled by 4 to 16×8, cropped");
    }
}
