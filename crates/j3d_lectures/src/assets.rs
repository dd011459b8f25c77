//! The images the lecture examples load, made by code from the formulas of the Java 3D
//! references (shared/java3d-oracle/out/assets/ASSETS.md), so that our pictures can be
//! compared with theirs. They stand in for the book's photos.

use image::{Rgb, RgbImage};

/// `lecture_texture.png` (100 × 150), in place of `myTexture.jpg`: a grey frame, a red
/// orientation marker at the top left, a dark ellipse and a vertical green-to-brown gradient.
pub fn lecture_texture() -> RgbImage {
    RgbImage::from_fn(100, 150, |x, y| {
        let (xi, yi) = (x as i64, y as i64);
        if !(6..94).contains(&x) || !(6..144).contains(&y) {
            Rgb([128, 128, 128])
        } else if (12..30).contains(&x) && (12..30).contains(&y) {
            Rgb([200, 40, 40])
        } else if (xi - 50).pow(2) * 144 + (yi - 120).pow(2) * 900 <= 129_600 {
            Rgb([40, 40, 40])
        } else {
            Rgb([
                (40 + (100 * y) / 149) as u8,
                (160 - (70 * y) / 149) as u8,
                40,
            ])
        }
    })
}

/// `lecture_clouds.png` (1024 × 768), in place of `darkclouds.jpg`: a dusk sky with diagonal
/// cloud bands over a hillside, ruler ticks every 100 pixels along the top and left edges,
/// and orange and magenta crop markers right of column 1000 and below row 700.
pub fn lecture_clouds() -> RgbImage {
    RgbImage::from_fn(1024, 768, |x, y| {
        if x >= 1000 {
            Rgb([255, 128, 0])
        } else if y >= 700 {
            Rgb([255, 0, 255])
        } else if (y < 16 && x % 100 == 0) || (x < 16 && y % 100 == 0) {
            Rgb([255, 255, 255])
        } else {
            let u = x % 250;
            let hill_top = 520 + if u < 125 { u } else { 250 - u } / 2;
            if y >= hill_top {
                Rgb([20, (40 + (40 * y) / 699) as u8, 25])
            } else {
                let band = (x + 2 * y) % 180;
                let tri = if band < 90 { band } else { 179 - band };
                let cloud = if tri > 45 { (tri - 45) * 2 } else { 0 };
                Rgb([
                    (30 + (70 * y) / 699 + cloud) as u8,
                    (35 + (60 * y) / 699 + cloud) as u8,
                    (90 + (40 * y) / 699 + cloud) as u8,
                ])
            }
        }
    })
}
