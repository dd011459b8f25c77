//! Texture sampling: the texel lookup of one image (nearest or bilinear, WRAP or the clamp
//! modes, mipmap levels when minified), as OpenGL 1.x filters it.
//!
//! Minification is measured by the level of detail λ = log2(texels per pixel), taken per
//! triangle from the ratio of its areas in texels and in pixels (OpenGL takes it per 2×2
//! pixels from the derivatives; the two agree where a triangle is not foreshortened). With
//! a mipmapped texture and a MULTI_LEVEL filter, λ picks the level: the nearest one
//! (MULTI_LEVEL_POINT, GL_NEAREST_MIPMAP_NEAREST) or the two around it, mixed
//! (MULTI_LEVEL_LINEAR, GL_LINEAR_MIPMAP_LINEAR).

use glam::{Vec2, Vec4};
use j3d_core::{ImageComponent2D, Texture, TextureValues};

/// A texture's base level, ready for lookups.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureImage {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Texels as RGBA in [0, 1], row 0 at t = 0 (the **bottom** of a top-down picture).
    pub texels: Vec<Vec4>,
    /// The texture format (RGB, RGBA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, ALPHA):
    /// which channels the texel has, and so what each texture mode does with it.
    pub format: i32,
    /// Boundary mode along s.
    pub wrap_s: i32,
    /// Boundary mode along t.
    pub wrap_t: i32,
    /// Bilinear filtering when magnified.
    pub linear_mag: bool,
    /// Bilinear filtering when minified.
    pub linear_min: bool,
    /// The colour outside the image for CLAMP_TO_BOUNDARY.
    pub boundary: Vec4,
    /// The smaller mipmap levels (1, 2, …) of a mipmapped texture with a MULTI_LEVEL
    /// minification filter; empty otherwise.
    pub levels: Vec<MipLevel>,
    /// Mix the two nearest levels (MULTI_LEVEL_LINEAR) instead of taking the nearest one.
    pub linear_levels: bool,
}

/// The mipmap levels a texel lookup reads ([`TextureImage::level_choice`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LevelChoice {
    /// λ ≤ 0: the base level with the magnification filter.
    Magnified,
    /// λ > 0 without mipmap levels: the base level with the minification filter.
    Minified,
    /// MULTI_LEVEL_POINT: the nearest texel of this level.
    Nearest(usize),
    /// MULTI_LEVEL_LINEAR: bilinear in this level and the next, the next weighted by the
    /// fraction.
    Mixed(usize, f32),
}

/// One smaller level of a mipmapped texture.
#[derive(Clone, Debug, PartialEq)]
pub struct MipLevel {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Texels, row 0 at t = 0.
    pub texels: Vec<Vec4>,
}

impl TextureImage {
    /// One face of a texture (the image of a Texture2D) with its mipmap levels, flipped so
    /// that row 0 is t = 0; `None` when the face has no base image.
    pub(crate) fn from_face(
        v: &TextureValues,
        images: &[Option<ImageComponent2D>],
    ) -> Option<TextureImage> {
        let image = images.first()?.as_ref()?;
        let linear = |f: i32| {
            matches!(
                f,
                Texture::BASE_LEVEL_LINEAR | Texture::NICEST | Texture::MULTI_LEVEL_LINEAR
            )
        };
        let mut img = Self::from_image(image, v.boundary_mode_s, linear(v.mag_filter));
        img.wrap_t = v.boundary_mode_t;
        img.linear_min = linear(v.min_filter);
        img.boundary = v.boundary_color;
        img.set_format(v.format);
        // NICEST minifies as MULTI_LEVEL_LINEAR (linear-mipmap-linear) when there are
        // levels, as Java 3D's pipeline sets it.
        let multi = matches!(
            v.min_filter,
            Texture::MULTI_LEVEL_POINT | Texture::MULTI_LEVEL_LINEAR | Texture::NICEST
        );
        if v.mipmap_mode == Texture::MULTI_LEVEL_MIPMAP && multi {
            // The levels given, in order, up to the first one missing.
            img.levels = images[1..]
                .iter()
                .map_while(|l| l.as_ref())
                .map(|l| {
                    let mut t = Self::from_image(l, v.boundary_mode_s, false);
                    t.set_format(v.format);
                    MipLevel {
                        width: t.width,
                        height: t.height,
                        texels: t.texels,
                    }
                })
                .collect();
            img.linear_levels = v.min_filter != Texture::MULTI_LEVEL_POINT;
        }
        Some(img)
    }

    /// An image as a texture with boundary mode `wrap` on both axes and one filter.
    pub fn from_image(image: &ImageComponent2D, wrap: i32, linear: bool) -> TextureImage {
        let img = image.data();
        let (w, h) = (img.width, img.height);
        let has_alpha = ImageComponent2D::format_has_alpha(img.format);
        let mut texels = Vec::with_capacity((w * h) as usize);
        for row in 0..h {
            // yUp = false: the picture's top row is t = 1, so texel row 0 is its last row.
            let src = if img.y_up { row } else { h - 1 - row };
            for x in 0..w {
                let p = img.pixels[(src * w + x) as usize];
                // An image without alpha (FORMAT_RGB …) is opaque, whatever its bytes hold.
                let a = if has_alpha { p[3] } else { 255 };
                texels.push(Vec4::new(p[0] as f32, p[1] as f32, p[2] as f32, a as f32) / 255.0);
            }
        }
        TextureImage {
            width: w,
            height: h,
            texels,
            format: if has_alpha {
                Texture::RGBA
            } else {
                Texture::RGB
            },
            wrap_s: wrap,
            wrap_t: wrap,
            linear_mag: linear,
            linear_min: linear,
            boundary: Vec4::ZERO,
            levels: Vec::new(),
            linear_levels: false,
        }
    }

    /// Uses the texels as a texture of `format`: one channel (the red) for LUMINANCE and
    /// INTENSITY, the alpha for ALPHA, as OpenGL converts an RGBA image to those formats.
    pub(crate) fn set_format(&mut self, format: i32) {
        let convert = |t: Vec4| match format {
            Texture::LUMINANCE => Vec4::new(t.x, t.x, t.x, 1.0),
            Texture::INTENSITY => Vec4::splat(t.x),
            Texture::LUMINANCE_ALPHA => Vec4::new(t.x, t.x, t.x, t.w),
            Texture::ALPHA => Vec4::new(0.0, 0.0, 0.0, t.w),
            Texture::RGB => t.with_w(1.0),
            _ => t,
        };
        for t in self.texels.iter_mut() {
            *t = convert(*t);
        }
        self.format = format;
    }

    /// Level `k` (0: the base) as (width, height, texels).
    fn level(&self, k: usize) -> (u32, u32, &[Vec4]) {
        match k.checked_sub(1).and_then(|i| self.levels.get(i)) {
            Some(l) => (l.width, l.height, &l.texels),
            None => (self.width, self.height, &self.texels),
        }
    }

    /// The texel at integer coordinates, after the boundary mode (see [`boundary_index`]).
    #[inline(always)]
    fn texel(&self, level: (u32, u32, &[Vec4]), i: i64, j: i64, linear: bool) -> Vec4 {
        let (width, height, texels) = level;
        self.fetch(
            texels,
            width,
            boundary_index(i, width, self.wrap_s, linear),
            boundary_index(j, height, self.wrap_t, linear),
        )
    }

    /// The texel at column `x` and row `y`, or the boundary colour where either is `None`.
    #[inline(always)]
    fn fetch(&self, texels: &[Vec4], width: u32, x: Option<u32>, y: Option<u32>) -> Vec4 {
        match (x, y) {
            (Some(x), Some(y)) => texels[(y * width + x) as usize],
            _ => self.boundary,
        }
    }

    /// Which levels a lookup at level of detail `lod` = log2(texels per pixel) reads:
    /// magnified (λ ≤ 0, or not a number for a degenerate triangle) or minified, through
    /// the mipmap levels when the texture has them.
    pub fn level_choice(&self, lod: f32) -> LevelChoice {
        if lod.is_nan() || lod <= 0.0 {
            return LevelChoice::Magnified;
        }
        if self.levels.is_empty() {
            return LevelChoice::Minified;
        }
        let last = self.levels.len() as f32;
        if self.linear_levels {
            // GL_LINEAR_MIPMAP_LINEAR: bilinear in levels ⌊λ⌋ and ⌊λ⌋ + 1, mixed by frac(λ).
            let lod = lod.min(last);
            let k = lod.floor();
            LevelChoice::Mixed(k as usize, lod - k)
        } else {
            // GL_NEAREST_MIPMAP_NEAREST: level ⌈λ + ½⌉ − 1 (0 up to λ = ½), nearest texel.
            LevelChoice::Nearest(((lod + 0.5).ceil() - 1.0).clamp(0.0, last) as usize)
        }
    }

    /// The filtered texel at (s, t) for level of detail `lod` (see
    /// [`TextureImage::level_choice`]).
    pub fn sample(&self, uv: Vec2, lod: f32) -> Vec4 {
        let clampable = |c: f32, mode: i32| {
            if mode == Texture::CLAMP || mode == Texture::CLAMP_TO_EDGE {
                c.clamp(0.0, 1.0)
            } else {
                c
            }
        };
        let st = Vec2::new(clampable(uv.x, self.wrap_s), clampable(uv.y, self.wrap_t));
        match self.level_choice(lod) {
            LevelChoice::Magnified => self.filtered(0, st, self.linear_mag),
            LevelChoice::Minified => self.filtered(0, st, self.linear_min),
            LevelChoice::Nearest(k) => self.filtered(k, st, false),
            LevelChoice::Mixed(k, f) => {
                let a = self.filtered(k, st, true);
                if f == 0.0 {
                    return a;
                }
                a * (1.0 - f) + self.filtered(k + 1, st, true) * f
            }
        }
    }

    /// Nearest or bilinear lookup at (s, t) in level `k`.
    fn filtered(&self, k: usize, st: Vec2, linear: bool) -> Vec4 {
        // The level is looked up once per sample, not once per tap.
        let level = self.level(k);
        let (w, h) = (level.0 as f32, level.1 as f32);
        if !linear {
            return self.texel(level, floor(st.x * w), floor(st.y * h), false);
        }
        let (u, v) = (st.x * w - 0.5, st.y * h - 0.5);
        let (i0, j0) = (floor(u), floor(v));
        let (a, b) = (u - i0 as f32, v - j0 as f32);
        // The four taps share two columns and two rows: each goes through the boundary
        // mode once.
        let (width, height, texels) = level;
        let x0 = boundary_index(i0, width, self.wrap_s, true);
        let x1 = boundary_index(i0.saturating_add(1), width, self.wrap_s, true);
        let y0 = boundary_index(j0, height, self.wrap_t, true);
        let y1 = boundary_index(j0.saturating_add(1), height, self.wrap_t, true);
        let tap = |x, y| self.fetch(texels, width, x, y);
        let row0 = tap(x0, y0) * (1.0 - a) + tap(x1, y0) * a;
        let row1 = tap(x0, y1) * (1.0 - a) + tap(x1, y1) * a;
        row0 * (1.0 - b) + row1 * b
    }
}

/// ⌊x⌋ as an integer, without a libm call (the same value as `x.floor() as i64`; not a
/// number gives 0).
#[inline(always)]
fn floor(x: f32) -> i64 {
    let i = x as i64;
    i.saturating_sub((x < i as f32) as i64)
}

/// Where texel index `k` on an axis of `n` texels lands under boundary `mode`: an index in
/// 0..n, or `None` for the boundary colour. WRAP repeats; outside the image,
/// CLAMP_TO_BOUNDARY, and CLAMP under linear filtering (OpenGL's GL_CLAMP, whose filter
/// reaches half a texel into the border), give the boundary colour; the other clamps take
/// the edge texel.
#[inline(always)]
fn boundary_index(k: i64, n: u32, mode: i32, linear: bool) -> Option<u32> {
    let n = n as i64;
    if (0..n).contains(&k) {
        Some(k as u32)
    } else if mode == Texture::WRAP {
        Some(k.rem_euclid(n) as u32)
    } else if mode == Texture::CLAMP_TO_BOUNDARY || (mode == Texture::CLAMP && linear) {
        None
    } else {
        Some(k.clamp(0, n - 1) as u32)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn image(wrap: i32, linear: bool) -> TextureImage {
        // 2×2: (0,0) red, (1,0) green, (0,1) blue, (1,1) white; row 0 is t = 0.
        TextureImage {
            width: 2,
            height: 2,
            texels: vec![
                Vec4::new(1.0, 0.0, 0.0, 1.0),
                Vec4::new(0.0, 1.0, 0.0, 1.0),
                Vec4::new(0.0, 0.0, 1.0, 1.0),
                Vec4::ONE,
            ],
            format: Texture::RGB,
            wrap_s: wrap,
            wrap_t: wrap,
            linear_mag: linear,
            linear_min: linear,
            boundary: Vec4::new(0.5, 0.5, 0.5, 1.0),
            levels: Vec::new(),
            linear_levels: false,
        }
    }

    #[test]
    fn nearest_texels_under_each_boundary_mode() {
        let wrap = image(Texture::WRAP, false);
        assert_eq!(
            wrap.sample(Vec2::new(0.25, 0.25), 0.0),
            Vec4::new(1.0, 0.0, 0.0, 1.0)
        );
        assert_eq!(
            wrap.sample(Vec2::new(0.75, 0.25), 0.0),
            Vec4::new(0.0, 1.0, 0.0, 1.0)
        );
        assert_eq!(
            wrap.sample(Vec2::new(1.25, 1.75), 0.0),
            Vec4::new(0.0, 0.0, 1.0, 1.0),
            "WRAP uses the fraction"
        );
        let clamp = image(Texture::CLAMP_TO_EDGE, false);
        assert_eq!(
            clamp.sample(Vec2::new(3.0, -2.0), 0.0),
            Vec4::new(0.0, 1.0, 0.0, 1.0),
            "edge texel"
        );
        let boundary = image(Texture::CLAMP_TO_BOUNDARY, false);
        assert_eq!(
            boundary.sample(Vec2::new(1.5, 0.5), 0.0),
            Vec4::new(0.5, 0.5, 0.5, 1.0)
        );
    }

    #[test]
    fn linear_clamp_blends_the_boundary_colour_at_the_edge_and_clamp_to_edge_does_not() {
        // At s = t = 0 the filter is centred on the image's corner: three of its four taps
        // lie outside. GL_CLAMP takes the boundary colour there, CLAMP_TO_EDGE the corner
        // texel (red).
        let grey = Vec4::new(0.5, 0.5, 0.5, 1.0);
        let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
        let clamp = image(Texture::CLAMP, true).sample(Vec2::ZERO, 0.0);
        assert!(
            (clamp - (grey * 0.75 + red * 0.25)).abs().max_element() < 1e-6,
            "{clamp}"
        );
        let edge = image(Texture::CLAMP_TO_EDGE, true).sample(Vec2::ZERO, 0.0);
        assert_eq!(edge, red);
        // Nearest filtering never reaches the border: CLAMP gives the edge texel.
        assert_eq!(
            image(Texture::CLAMP, false).sample(Vec2::new(-1.0, 0.2), 0.0),
            red
        );
    }

    #[test]
    fn bilinear_at_the_centre_averages_four_texels() {
        let lin = image(Texture::CLAMP_TO_EDGE, true);
        let c = lin.sample(Vec2::splat(0.5), 0.0);
        assert!((c - Vec4::new(0.5, 0.5, 0.5, 1.0)).abs().max_element() < 1e-6);
    }

    /// A 4×4 red base with a 2×2 green level 1 and a 1×1 blue level 2.
    fn mipmapped(linear_levels: bool) -> TextureImage {
        let solid = |n: u32, c: Vec4| vec![c; (n * n) as usize];
        let (red, green, blue) = (
            Vec4::new(1.0, 0.0, 0.0, 1.0),
            Vec4::new(0.0, 1.0, 0.0, 1.0),
            Vec4::new(0.0, 0.0, 1.0, 1.0),
        );
        TextureImage {
            width: 4,
            height: 4,
            texels: solid(4, red),
            levels: vec![
                MipLevel {
                    width: 2,
                    height: 2,
                    texels: solid(2, green),
                },
                MipLevel {
                    width: 1,
                    height: 1,
                    texels: solid(1, blue),
                },
            ],
            linear_levels,
            ..image(Texture::WRAP, false)
        }
    }

    #[test]
    fn the_level_choice_names_what_a_lookup_reads() {
        use LevelChoice::*;
        let (point, linear) = (mipmapped(false), mipmapped(true));
        assert_eq!(point.level_choice(-0.5), Magnified);
        assert_eq!(point.level_choice(f32::NAN), Magnified);
        assert_eq!(point.level_choice(0.6), Nearest(1));
        assert_eq!(point.level_choice(9.0), Nearest(2));
        assert_eq!(linear.level_choice(1.25), Mixed(1, 0.25));
        assert_eq!(
            linear.level_choice(9.0),
            Mixed(2, 0.0),
            "held at the last level"
        );
        assert_eq!(image(Texture::WRAP, true).level_choice(2.0), Minified);
    }

    #[test]
    fn multi_level_point_takes_the_nearest_level() {
        let t = mipmapped(false);
        let at = |lod| t.sample(Vec2::splat(0.3), lod);
        // Level ⌈λ + ½⌉ − 1: 0 up to λ = ½, 1 up to 1½, then 2 (the last, for any larger λ).
        assert_eq!(
            at(-1.0),
            Vec4::new(1.0, 0.0, 0.0, 1.0),
            "magnified: the base"
        );
        assert_eq!(at(0.5), Vec4::new(1.0, 0.0, 0.0, 1.0));
        assert_eq!(at(0.6), Vec4::new(0.0, 1.0, 0.0, 1.0));
        assert_eq!(at(1.5), Vec4::new(0.0, 1.0, 0.0, 1.0));
        assert_eq!(at(1.6), Vec4::new(0.0, 0.0, 1.0, 1.0));
        assert_eq!(at(9.0), Vec4::new(0.0, 0.0, 1.0, 1.0));
    }

    #[test]
    fn multi_level_linear_mixes_the_two_levels_around_lod() {
        let t = mipmapped(true);
        let at = |lod| t.sample(Vec2::splat(0.3), lod);
        assert!(
            (at(0.5) - Vec4::new(0.5, 0.5, 0.0, 1.0))
                .abs()
                .max_element()
                < 1e-6
        );
        assert!(
            (at(1.25) - Vec4::new(0.0, 0.75, 0.25, 1.0))
                .abs()
                .max_element()
                < 1e-6
        );
        assert_eq!(at(2.0), Vec4::new(0.0, 0.0, 1.0, 1.0));
        assert_eq!(
            at(7.0),
            Vec4::new(0.0, 0.0, 1.0, 1.0),
            "clamped to the last level"
        );
    }
}
