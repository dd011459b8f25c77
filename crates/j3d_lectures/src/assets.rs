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
