//! `com.sun.j3d.utils.image.TextureLoader`: images from PNG and JPEG files (through the
//! `image` crate) as ImageComponent2D and Texture2D.
//!
//! A missing or undecodable file is `Err(J3dError::FileLoad)` with the file's name, never a
//! panic.

use image::{ImageReader, Limits};
use j3d_core::{Budget, ImageComponent2D, J3dError, Result, Texture2D};
use std::path::Path;

/// `com.sun.j3d.utils.image.TextureLoader`.
pub struct TextureLoader {
    width: u32,
    height: u32,
    /// RGBA, top row first.
    pixels: Vec<[u8; 4]>,
    has_alpha: bool,
    flags: i32,
    /// The (image, texture) formats a format string asked for (else they follow the image).
    formats: Option<(i32, i32)>,
}

impl TextureLoader {
    /// `GENERATE_MIPMAP`: `get_texture` makes a MULTI_LEVEL_MIPMAP texture with every level
    /// down to 1×1, each the one above scaled to half by nearest neighbour (as Java 3D).
    pub const GENERATE_MIPMAP: i32 = 0x01;
    /// `BY_REFERENCE` (accepted and ignored: images are always copied).
    pub const BY_REFERENCE: i32 = 0x02;
    /// `Y_UP`: the image's row 0 is its bottom row.
    pub const Y_UP: i32 = 0x04;
    /// `ALLOW_NON_POWER_OF_TWO`: `get_texture` keeps the image's size. Without it, each side
    /// is resampled to the nearest power of two (a tie rounds up: 96 → 128), as Java 3D's
    /// TextureLoader does.
    pub const ALLOW_NON_POWER_OF_TWO: i32 = 0x08;

    /// `new TextureLoader(String fname, Component observer)` with `flags`.
    ///
    /// The image's size is read from the file's header first: an image of more texels than
    /// [`Budget::texture_texels`] is refused (`ResourceLimit`, naming the file, its size and
    /// the limit) before any of it is decoded.
    pub fn from_file(path: impl AsRef<Path>, flags: i32) -> Result<Self> {
        let path = path.as_ref();
        let name = path.display().to_string();
        Self::decode(&name, flags, || {
            ImageReader::open(path).map_err(|e| J3dError::FileLoad(format!("{name}: {e}")))
        })
    }

    /// A loader for the bytes of an image file (PNG or JPEG, told by its first bytes);
    /// `name` names it in errors. The same checks as [`TextureLoader::from_file`].
    pub fn from_bytes(bytes: &[u8], name: &str, flags: i32) -> Result<Self> {
        Self::decode(name, flags, || {
            Ok(ImageReader::new(std::io::Cursor::new(bytes)))
        })
    }

    /// Decodes the image `reader` opens (twice: once for the header, once to decode), its
    /// size checked against the budget between the two.
    fn decode<R: std::io::BufRead + std::io::Seek>(
        name: &str,
        flags: i32,
        reader: impl Fn() -> Result<ImageReader<R>>,
    ) -> Result<Self> {
        let load_error = |e: &dyn std::fmt::Display| J3dError::FileLoad(format!("{name}: {e}"));
        let guessed = || reader()?.with_guessed_format().map_err(|e| load_error(&e));
        let (width, height) = guessed()?.into_dimensions().map_err(|e| load_error(&e))?;
        let budget = Budget::global();
        budget.check_texels(name, width.into(), height.into())?;
        let mut decoder = guessed()?;
        // The header is checked; the limits also bound what the decoder itself allocates.
        let mut limits = Limits::default();
        limits.max_image_width = Some(width);
        limits.max_image_height = Some(height);
        limits.max_alloc = Some(budget.texture_texels.saturating_mul(16));
        decoder.limits(limits);
        let img = decoder.decode().map_err(|e| load_error(&e))?;
        Ok(Self::from_dynamic(&img, flags))
    }

    /// A loader for an image already in memory.
    pub fn from_image(img: &image::DynamicImage, flags: i32) -> Self {
        Self::from_dynamic(img, flags)
    }

    /// `new TextureLoader(String fname, String format, int flags, Component observer)`: the
    /// format string picks the image's and the texture's format ([`TextureLoader::formats`]).
    /// For "ALPHA" the image's one channel is the picture's alpha, for "LUMINANCE" its red.
    /// Java 3D ignores a string it does not know; this refuses it, naming the ones there are.
    pub fn from_file_with_format(path: impl AsRef<Path>, format: &str, flags: i32) -> Result<Self> {
        let formats = Self::formats(format)?;
        let mut loader = Self::from_file(path, flags)?;
        if format == "ALPHA" {
            // The one channel of CHANNEL8 is read from the red.
            loader.pixels.iter_mut().for_each(|p| p[0] = p[3]);
        }
        loader.formats = Some(formats);
        Ok(loader)
    }

    fn from_dynamic(img: &image::DynamicImage, flags: i32) -> Self {
        let has_alpha = img.color().has_alpha();
        let rgba = img.to_rgba8();
        Self {
            width: rgba.width(),
            height: rgba.height(),
            pixels: rgba.pixels().map(|p| p.0).collect(),
            has_alpha,
            flags,
            formats: None,
        }
    }

    fn format(&self) -> i32 {
        if let Some((image, _)) = self.formats {
            image
        } else if self.has_alpha {
            ImageComponent2D::FORMAT_RGBA
        } else {
            ImageComponent2D::FORMAT_RGB
        }
    }

    fn component(&self, width: u32, height: u32, pixels: Vec<[u8; 4]>) -> Result<ImageComponent2D> {
        let ic = ImageComponent2D::new(self.format(), width, height, pixels)?;
        ic.set_y_up(self.flags & Self::Y_UP != 0);
        Ok(ic)
    }

    /// `getImage()`: the image as it is.
    pub fn get_image(&self) -> Result<ImageComponent2D> {
        self.component(self.width, self.height, self.pixels.clone())
    }

    /// `getScaledImage(int width, int height)`: scaled as Java 3D's TextureLoader does it,
    /// with Java2D's nearest-neighbour sampling: destination pixel (i, j) takes the source pixel
    /// whose area holds its centre, `((2i + 1)·W) / (2w)` (integer division).
    pub fn get_scaled_image(&self, width: u32, height: u32) -> Result<ImageComponent2D> {
        if width == 0
            || height == 0
            || width > ImageComponent2D::MAX_EDGE
            || height > ImageComponent2D::MAX_EDGE
        {
            return Err(J3dError::IllegalArgument(format!(
                "getScaledImage: size {width}x{height} is not allowed"
            )));
        }
        Budget::global().check_texels("getScaledImage", width.into(), height.into())?;
        let out = scale_nearest(self.width, self.height, &self.pixels, width, height);
        self.component(width, height, out)
    }

    /// `getTexture()`: a Texture2D of the image, resampled to powers of two unless
    /// ALLOW_NON_POWER_OF_TWO, mipmapped with GENERATE_MIPMAP, and with both filters
    /// BASE_LEVEL_LINEAR as Java 3D sets them (the extra mipmap levels stay unused until
    /// the min filter is changed).
    pub fn get_texture(&self) -> Result<Texture2D> {
        let format = match self.formats {
            Some((_, texture)) => texture,
            None if self.has_alpha => Texture2D::RGBA,
            None => Texture2D::RGB,
        };
        let mipmap = self.flags & Self::GENERATE_MIPMAP != 0;
        let (w, h) = if self.flags & Self::ALLOW_NON_POWER_OF_TWO != 0 {
            (self.width, self.height)
        } else {
            (
                nearest_power_of_two(self.width),
                nearest_power_of_two(self.height),
            )
        };
        Budget::global().check_texels("getTexture's image", w.into(), h.into())?;
        let t = Texture2D::new(
            if mipmap {
                Texture2D::MULTI_LEVEL_MIPMAP
            } else {
                Texture2D::BASE_LEVEL
            },
            format,
            w as i32,
            h as i32,
        )?;
        let base = if (w, h) == (self.width, self.height) {
            self.get_image()?
        } else {
            self.get_scaled_image(w, h)?
        };
        let base_pixels = base.data().pixels;
        t.set_image(0, &base)?;
        t.set_min_filter(Texture2D::BASE_LEVEL_LINEAR)?;
        t.set_mag_filter(Texture2D::BASE_LEVEL_LINEAR)?;
        if mipmap {
            // Each level is the one before scaled to half its size, the way Java 3D's
            // TextureLoader scales (nearest texel, as getScaledImage), not averaged: a
            // checkerboard of single texels stays one colour (TexturedMipmap reference).
            let (mut w, mut h, mut px) = (w, h, base_pixels);
            let mut level = 0;
            while w > 1 || h > 1 {
                let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
                px = scale_nearest(w, h, &px, nw, nh);
                (w, h) = (nw, nh);
                level += 1;
                t.set_image(level, &self.component(w, h, px.clone())?)?;
            }
        }
        Ok(t)
    }

    /// The (ImageComponent, Texture) formats a TextureLoader format string stands for
    /// (JAVA3D-REFERENCE §4.10), or an error naming the strings Java 3D knows. The images
    /// keep 8 bits per channel whatever the string.
    pub fn formats(format: &str) -> Result<(i32, i32)> {
        use ImageComponent2D as I;
        Ok(match format {
            "RGBA" => (I::FORMAT_RGBA, Texture2D::RGBA),
            "RGBA4" => (I::FORMAT_RGBA4, Texture2D::RGBA),
            "RGB5_A1" => (I::FORMAT_RGB5_A1, Texture2D::RGBA),
            "RGB" => (I::FORMAT_RGB, Texture2D::RGB),
            "RGB4" => (I::FORMAT_RGB4, Texture2D::RGB),
            "RGB5" => (I::FORMAT_RGB5, Texture2D::RGB),
            "R3_G3_B2" => (I::FORMAT_R3_G3_B2, Texture2D::RGB),
            "LUM8_ALPHA8" => (I::FORMAT_LUM8_ALPHA8, Texture2D::LUMINANCE_ALPHA),
            "LUM4_ALPHA4" => (I::FORMAT_LUM4_ALPHA4, Texture2D::LUMINANCE_ALPHA),
            "LUMINANCE" => (I::FORMAT_CHANNEL8, Texture2D::LUMINANCE),
            "ALPHA" => (I::FORMAT_CHANNEL8, Texture2D::ALPHA),
            other => {
                return Err(J3dError::IllegalArgument(format!(
                    "TextureLoader: format \"{other}\" is not one of RGBA, RGBA4, RGB5_A1, RGB, RGB4, RGB5, R3_G3_B2, LUM8_ALPHA8, LUM4_ALPHA4, LUMINANCE, ALPHA"
                )));
            }
        })
    }

    /// The size of the loaded image.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }
}

/// The power of two nearest to `n` (≥ 1); halfway between two, the larger.
fn nearest_power_of_two(n: u32) -> u32 {
    let n = n.max(1);
    if n.is_power_of_two() {
        return n;
    }
    let upper = n.next_power_of_two();
    let lower = upper / 2;
    if n - lower < upper - n { lower } else { upper }
}

/// A `w × h` picture (rows top first) scaled to `nw × nh` by Java2D's nearest neighbour:
/// each new pixel takes the source pixel under its centre.
fn scale_nearest(w: u32, h: u32, px: &[[u8; 4]], nw: u32, nh: u32) -> Vec<[u8; 4]> {
    let (w, h) = (w as u64, h as u64);
    let mut out = Vec::with_capacity((nw * nh) as usize);
    for j in 0..nh as u64 {
        let sy = ((2 * j + 1) * h / (2 * nh as u64)).min(h - 1);
        for i in 0..nw as u64 {
            let sx = ((2 * i + 1) * w / (2 * nw as u64)).min(w - 1);
            out.push(px[(sy * w + sx) as usize]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_file_is_an_error_naming_it() {
        let err = TextureLoader::from_file("/no/such/texture.png", 0)
            .err()
            .unwrap();
        assert!(err.to_string().contains("/no/such/texture.png"), "{err}");
    }

    #[test]
    fn a_corrupt_file_is_an_error_naming_it() {
        let dir = std::env::temp_dir().join(format!("j3d-corrupt-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("broken.png");
        std::fs::write(&p, b"\\x89PNG not really").unwrap();
        let err = TextureLoader::from_file(&p, 0).err().unwrap();
        assert!(err.to_string().contains("broken.png"), "{err}");
    }

    /// A PNG that is only a header: `width × height` RGB, an empty IDAT, no image data.
    fn png_header(width: u32, height: u32) -> Vec<u8> {
        fn crc32(bytes: &[u8]) -> u32 {
            let mut crc = !0u32;
            for &b in bytes {
                crc ^= u32::from(b);
                for _ in 0..8 {
                    crc = if crc & 1 != 0 {
                        (crc >> 1) ^ 0xEDB8_8320
                    } else {
                        crc >> 1
                    };
                }
            }
            !crc
        }
        let mut ihdr = b"IHDR".to_vec();
        ihdr.extend(width.to_be_bytes());
        ihdr.extend(height.to_be_bytes());
        ihdr.extend([8, 2, 0, 0, 0]);
        let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
        png.extend(13u32.to_be_bytes());
        png.extend(&ihdr);
        png.extend(crc32(&ihdr).to_be_bytes());
        for chunk in [&b"IDAT"[..], b"IEND"] {
            png.extend([0, 0, 0, 0]);
            png.extend(chunk);
            png.extend(crc32(chunk).to_be_bytes());
        }
        png
    }

    #[test]
    fn an_image_over_the_texel_budget_is_refused_from_its_header() {
        let dir = std::env::temp_dir().join(format!("j3d-huge-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        // 13000 × 13000 would take 6.3 GB decoded, scaled and converted.
        let p = dir.join("huge.png");
        std::fs::write(&p, png_header(13_000, 13_000)).unwrap();
        let err = TextureLoader::from_file(&p, TextureLoader::GENERATE_MIPMAP)
            .err()
            .unwrap();
        assert!(matches!(err, J3dError::ResourceLimit(_)), "{err}");
        let msg = err.to_string();
        assert!(
            msg.contains("huge.png is 13000x13000 = 169000000 texels, more than the 67108864"),
            "{msg}"
        );
        // Within the budget the same header is read, and the missing data is the error.
        let p = dir.join("small.png");
        std::fs::write(&p, png_header(64, 64)).unwrap();
        let err = TextureLoader::from_file(&p, 0).err().unwrap();
        assert!(matches!(err, J3dError::FileLoad(_)), "{err}");
    }

    #[test]
    fn a_scaled_image_over_the_budget_is_refused_before_scaling() {
        // 16384 × 16384 (268 M texels, 1 GB) is checked before a pixel is made.
        let l = TextureLoader::from_image(
            &image::DynamicImage::ImageRgba8(image::RgbaImage::new(2, 2)),
            0,
        );
        let err = l.get_scaled_image(16_384, 16_384).err().unwrap();
        assert!(matches!(err, J3dError::ResourceLimit(_)), "{err}");
        assert!(
            err.to_string().contains("getScaledImage is 16384x16384"),
            "{err}"
        );
    }

    #[test]
    fn format_strings_pick_the_texture_format_and_get_texture_filters_linearly() {
        let dir = std::env::temp_dir().join(format!("j3d-format-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("grey.png");
        image::RgbImage::from_pixel(4, 4, image::Rgb([90, 90, 90]))
            .save(&p)
            .unwrap();
        let t = TextureLoader::from_file_with_format(&p, "LUMINANCE", 0)
            .unwrap()
            .get_texture()
            .unwrap();
        let v = t.values();
        assert_eq!(v.format, Texture2D::LUMINANCE);
        assert_eq!(
            (v.min_filter, v.mag_filter),
            (Texture2D::BASE_LEVEL_LINEAR, Texture2D::BASE_LEVEL_LINEAR),
            "getTexture sets both filters to BASE_LEVEL_LINEAR"
        );
        let plain = TextureLoader::from_file(&p, 0)
            .unwrap()
            .get_texture()
            .unwrap();
        assert_eq!(plain.values().format, Texture2D::RGB, "by the image");
        assert_eq!(
            TextureLoader::formats("LUM4_ALPHA4").unwrap(),
            (
                ImageComponent2D::FORMAT_LUM4_ALPHA4,
                Texture2D::LUMINANCE_ALPHA
            )
        );
        assert_eq!(
            TextureLoader::formats("RGB5_A1").unwrap(),
            (ImageComponent2D::FORMAT_RGB5_A1, Texture2D::RGBA)
        );
        // "ALPHA": a one-channel image holding the picture's alpha.
        let q = dir.join("half.png");
        image::RgbaImage::from_pixel(2, 2, image::Rgba([10, 20, 30, 128]))
            .save(&q)
            .unwrap();
        let a = TextureLoader::from_file_with_format(&q, "ALPHA", 0).unwrap();
        let image = a.get_image().unwrap();
        assert_eq!(image.get_format(), ImageComponent2D::FORMAT_CHANNEL8);
        assert_eq!(image.data().pixels[0], [128; 4]);
        assert_eq!(a.get_texture().unwrap().values().format, Texture2D::ALPHA);
        let e = TextureLoader::from_file_with_format(&p, "CMYK", 0)
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("\"CMYK\""), "{e}");
    }

    #[test]
    fn scaled_image_is_nearest_neighbour() {
        // 4×2 image scaled to 2×1: columns 1 and 3, row 1 ((2·0+1)·2/2 = 1).
        let img = image::RgbaImage::from_fn(4, 2, |x, y| image::Rgba([x as u8, y as u8, 0, 255]));
        let l = TextureLoader::from_image(&image::DynamicImage::ImageRgba8(img), 0);
        let s = l.get_scaled_image(2, 1).unwrap().data();
        assert_eq!(s.pixels, vec![[1, 1, 0, 255], [3, 1, 0, 255]]);
    }
}
