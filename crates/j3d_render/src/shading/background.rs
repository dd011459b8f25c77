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
        let sx = self.source(x, w, self.width, (w, h))?;
        let sy = self.source(y, h, self.height, (w, h))?;
        Some(self.pixels[(sy * self.width + sx) as usize])
    }

    /// Which image column (or row) canvas column (or row) `k` shows, on an axis where the
    /// canvas has `canvas` pixels and the image `image`, for a `w × h` canvas; `None` where
    /// the image does not reach. Every scale mode maps the two axes separately (the FIT
    /// modes share one scale).
    fn source(&self, k: u32, canvas: u32, image: u32, (w, h): (u32, u32)) -> Option<u32> {
        let (k, c, i) = (k as i64, canvas as i64, image as i64);
        let scaled = |s: f64| ((k as f64 + 0.5) / s).floor() as i64;
        let (iw, ih) = (self.width as f64, self.height as f64);
        let src = match self.mode {
            Background::SCALE_REPEAT => k.rem_euclid(i),
            Background::SCALE_NONE_CENTER => k - (c - i) / 2,
            Background::SCALE_FIT_ALL => (k * 2 + 1) * i / (2 * c),
            Background::SCALE_FIT_MIN => scaled((w as f64 / iw).min(h as f64 / ih)),
            Background::SCALE_FIT_MAX => scaled((w as f64 / iw).max(h as f64 / ih)),
            // SCALE_NONE: actual size from the top-left corner.
            _ => k,
        };
        (0..i).contains(&src).then_some(src as u32)
    }

    /// The image column of every canvas column and the image row of every canvas row of a
    /// `w × h` canvas: with them, filling a tile is a lookup per pixel.
    pub fn layout(&self, w: u32, h: u32) -> BackgroundLayout {
        BackgroundLayout {
            columns: (0..w)
                .map(|x| self.source(x, w, self.width, (w, h)))
                .collect(),
            rows: (0..h)
                .map(|y| {
                    self.source(y, h, self.height, (w, h))
                        .map(|r| r * self.width)
                })
                .collect(),
        }
    }

    /// Fills the colours of the tile whose top-left pixel is `origin`: the image where it
    /// covers, `clear` elsewhere (and outside the canvas).
    pub fn fill_tile(
        &self,
        layout: &BackgroundLayout,
        color: &mut [u32],
        origin: (u32, u32),
        clear: u32,
    ) {
        for (row, line) in color.chunks_exact_mut(TILE).enumerate() {
            let y = origin.1 as usize + row;
            let start = layout.rows.get(y).copied().flatten();
            for (col, c) in line.iter_mut().enumerate() {
                let x = origin.0 as usize + col;
                *c = match (start, layout.columns.get(x).copied().flatten()) {
                    (Some(r), Some(sx)) => self.pixels[(r + sx) as usize],
                    _ => clear,
                };
            }
        }
    }
}

/// Where a background image lands on a canvas, per column and per row
/// ([`BackgroundImage::layout`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BackgroundLayout {
    /// The image column each canvas column shows.
    columns: Vec<Option<u32>>,
    /// The start, in the image's pixels, of the image row each canvas row shows.
    rows: Vec<Option<u32>>,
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

    #[test]
    fn a_filled_tile_shows_what_at_says_in_every_mode() {
        let (w, h) = (70, 90);
        for mode in [
            Background::SCALE_NONE,
            Background::SCALE_REPEAT,
            Background::SCALE_NONE_CENTER,
            Background::SCALE_FIT_ALL,
            Background::SCALE_FIT_MIN,
            Background::SCALE_FIT_MAX,
        ] {
            let img = image(mode);
            let layout = img.layout(w, h);
            let mut tile = vec![0; TILE * TILE];
            // The tile at (64, 64) reaches past the canvas on both sides.
            img.fill_tile(&layout, &mut tile, (64, 64), 99);
            for (k, c) in tile.iter().enumerate() {
                let (x, y) = (64 + (k % TILE) as u32, 64 + (k / TILE) as u32);
                let want = if x < w && y < h {
                    img.at(x, y, w, h).unwrap_or(99)
                } else {
                    99
                };
                assert_eq!(*c, want, "mode {mode} at ({x}, {y})");
            }
        }
    }
}
