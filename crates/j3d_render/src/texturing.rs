//! Texturing: the texel lookup (nearest or bilinear, WRAP or the clamp modes, mipmap levels
//! when minified) and the texture modes of OpenGL 1.x that Java 3D uses, applied to the
//! primary colour before the separate specular colour is added.
//!
//! Minification is measured by the level of detail λ = log2(texels per pixel), taken per
//! triangle from the ratio of its areas in texels and in pixels (OpenGL takes it per 2×2
//! pixels from the derivatives; the two agree where a triangle is not foreshortened). With
//! a mipmapped texture and a MULTI_LEVEL filter, λ picks the level: the nearest one
//! (MULTI_LEVEL_POINT, GL_NEAREST_MIPMAP_NEAREST) or the two around it, mixed
//! (MULTI_LEVEL_LINEAR, GL_LINEAR_MIPMAP_LINEAR).
//!
//! A cube map is looked up by a direction (s, t, r): the face it hits and the point on that
//! face come from OpenGL's table ([`TextureCubeMap::face_of`]), and the face is then
//! sampled like a 2D image. Its λ is measured on the face the triangle's centre direction
//! hits.

use glam::{Mat4, Vec2, Vec3, Vec4, Vec4Swizzles};
use j3d_core::{
    Combine, ImageComponent2D, Texture, TextureAttributes, TextureCubeMap, TextureKind,
    TextureValues,
};
use std::sync::Arc;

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
    fn from_face(v: &TextureValues, images: &[Option<ImageComponent2D>]) -> Option<TextureImage> {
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
    fn set_format(&mut self, format: i32) {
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

/// What a texture stage looks up: one image, or the six faces of a cube map.
#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    /// A Texture2D, looked up at (s/q, t/q).
    Image(TextureImage),
    /// A TextureCubeMap, looked up by the direction (s, t, r): faces in the order
    /// POSITIVE_X, NEGATIVE_X, POSITIVE_Y, NEGATIVE_Y, POSITIVE_Z, NEGATIVE_Z.
    CubeMap(Box<[TextureImage; 6]>),
}

impl Texels {
    /// The texels of an enabled texture. A Texture2D needs its base image, a cube map all
    /// six (OpenGL turns an incomplete cube map off).
    pub fn from_texture(t: &Texture) -> Option<Arc<Texels>> {
        let v = t.values();
        if !v.enable {
            return None;
        }
        let texels = match v.kind {
            TextureKind::Texture2D => Texels::Image(TextureImage::from_face(&v, &v.images[0])?),
            TextureKind::CubeMap => {
                let faces: Option<Vec<TextureImage>> = v
                    .images
                    .iter()
                    .map(|face| TextureImage::from_face(&v, face))
                    .collect();
                Texels::CubeMap(Box::new(faces?.try_into().ok()?))
            }
        };
        Some(Arc::new(texels))
    }

    /// The texture format (of every face).
    pub fn format(&self) -> i32 {
        self.base().format
    }

    /// The image, or the first face of a cube map (they all have the same size and format).
    pub fn base(&self) -> &TextureImage {
        match self {
            Texels::Image(image) => image,
            Texels::CubeMap(faces) => &faces[0],
        }
    }

    /// The filtered texel for texture coordinates (s, t, r, q) at level of detail `lod`.
    pub fn sample(&self, coord: Vec4, lod: f32) -> Vec4 {
        match self {
            Texels::Image(image) => image.sample(project(coord), lod),
            Texels::CubeMap(faces) => match TextureCubeMap::face_of(coord.xyz()) {
                Some(p) => faces[p.face].sample(Vec2::new(p.s, p.t), lod),
                // No direction (a zero normal): the centre of the first face.
                None => faces[0].sample(Vec2::splat(0.5), lod),
            },
        }
    }

    /// How many texels (of the base level) a triangle with texture coordinates `c` covers:
    /// its area in (s, t) times the texel count. A cube map measures it on the face its
    /// centre direction hits (0 when a corner points away from that face).
    pub fn texel_area(&self, c: [Vec4; 3]) -> f32 {
        let base = self.base();
        let per_unit = (base.width * base.height) as f32;
        let st = match self {
            Texels::Image(_) => c.map(project),
            Texels::CubeMap(_) => {
                let Some(centre) = TextureCubeMap::face_of(c[0].xyz() + c[1].xyz() + c[2].xyz())
                else {
                    return 0.0;
                };
                let on_face = |d: Vec4| {
                    TextureCubeMap::face_point(centre.face, d.xyz()).map(|p| Vec2::new(p.s, p.t))
                };
                match (on_face(c[0]), on_face(c[1]), on_face(c[2])) {
                    (Some(a), Some(b), Some(c)) => [a, b, c],
                    _ => return 0.0,
                }
            }
        };
        0.5 * ((st[1] - st[0]).perp_dot(st[2] - st[0])).abs() * per_unit
    }
}

/// (s/q, t/q): the point a 2D texture is looked up at (q is 1 unless generated).
fn project(c: Vec4) -> Vec2 {
    if c.w == 1.0 { c.xy() } else { c.xy() / c.w }
}

/// A shape's texturing state.
#[derive(Clone, Debug, PartialEq)]
pub struct Texturing {
    /// The image or the cube map.
    pub texels: Arc<Texels>,
    /// The texture transform (TextureAttributes), `None` when it is the identity.
    pub transform: Option<Mat4>,
    /// MODULATE, DECAL, BLEND or REPLACE.
    pub mode: i32,
    /// The colour BLEND mixes towards (COMBINE's constant colour).
    pub blend_color: Vec4,
    /// What COMBINE computes.
    pub combine: Combine,
}

impl Texturing {
    /// The filtered texel for interpolated texture coordinates (s, t, r, q) at level of
    /// detail `lod` (the texture transform is already applied per vertex).
    #[inline]
    pub fn sample(&self, coord: Vec4, lod: f32) -> Vec4 {
        self.texels.sample(coord, lod)
    }

    /// The fragment colour: the texture stage on the primary colour, then the separate
    /// specular colour added, clamped.
    pub fn apply(&self, primary: Vec4, specular: Vec3, texel: Vec4) -> Vec4 {
        let f = self.texels.format();
        // Which parts of the fragment the texel has (OpenGL's texture environment table).
        let colour = f != Texture::ALPHA;
        let alpha = f != Texture::RGB && f != Texture::LUMINANCE;
        let (c, a) = (primary.truncate(), primary.w);
        let (t, ta) = (texel.truncate(), texel.w);
        let (rgb, alpha) = match self.mode {
            TextureAttributes::MODULATE => (
                if colour { c * t } else { c },
                if alpha { a * ta } else { a },
            ),
            // DECAL is defined for RGB and RGBA only; other formats leave the colour.
            TextureAttributes::DECAL => match f {
                Texture::RGB => (t, a),
                Texture::RGBA => (c * (1.0 - ta) + t * ta, a),
                _ => (c, a),
            },
            TextureAttributes::BLEND => (
                if colour {
                    c * (Vec3::ONE - t) + self.blend_color.truncate() * t
                } else {
                    c
                },
                match f {
                    // INTENSITY blends alpha like the colour.
                    Texture::INTENSITY => a * (1.0 - ta) + self.blend_color.w * ta,
                    _ if alpha => a * ta,
                    _ => a,
                },
            ),
            TextureAttributes::COMBINE => self.combined(primary, texel),
            // REPLACE, the default.
            _ => (if colour { t } else { c }, if alpha { ta } else { a }),
        };
        (rgb + specular)
            .clamp(Vec3::ZERO, Vec3::ONE)
            .extend(alpha.clamp(0.0, 1.0))
    }

    /// COMBINE (OpenGL's GL_COMBINE with one texture unit): the colour and the alpha each
    /// from their operation on three arguments, scaled and clamped.
    fn combined(&self, fragment: Vec4, texel: Vec4) -> (Vec3, f32) {
        use TextureAttributes as T;
        let k = &self.combine;
        let source = |s: i32| match s {
            T::COMBINE_TEXTURE_COLOR => texel,
            T::COMBINE_CONSTANT_COLOR => self.blend_color,
            // The fragment itself, and with one unit the "previous" stage is the fragment.
            _ => fragment,
        };
        let rgb_arg = |i: usize| {
            let s = source(k.rgb_source[i]);
            match k.rgb_function[i] {
                T::COMBINE_ONE_MINUS_SRC_COLOR => Vec3::ONE - s.truncate(),
                T::COMBINE_SRC_ALPHA => Vec3::splat(s.w),
                T::COMBINE_ONE_MINUS_SRC_ALPHA => Vec3::splat(1.0 - s.w),
                _ => s.truncate(),
            }
        };
        let alpha_arg = |i: usize| {
            let s = source(k.alpha_source[i]);
            match k.alpha_function[i] {
                T::COMBINE_ONE_MINUS_SRC_ALPHA => 1.0 - s.w,
                _ => s.w,
            }
        };
        let dot3 = |a: Vec3, b: Vec3| 4.0 * (a - Vec3::splat(0.5)).dot(b - Vec3::splat(0.5));
        let rgb = match k.rgb_mode {
            T::COMBINE_REPLACE => rgb_arg(0),
            T::COMBINE_ADD => rgb_arg(0) + rgb_arg(1),
            T::COMBINE_ADD_SIGNED => rgb_arg(0) + rgb_arg(1) - Vec3::splat(0.5),
            T::COMBINE_SUBTRACT => rgb_arg(0) - rgb_arg(1),
            T::COMBINE_INTERPOLATE => {
                rgb_arg(0) * rgb_arg(2) + rgb_arg(1) * (Vec3::ONE - rgb_arg(2))
            }
            T::COMBINE_DOT3 => Vec3::splat(dot3(rgb_arg(0), rgb_arg(1))),
            _ => rgb_arg(0) * rgb_arg(1),
        };
        let alpha = match k.alpha_mode {
            T::COMBINE_REPLACE => alpha_arg(0),
            T::COMBINE_ADD => alpha_arg(0) + alpha_arg(1),
            T::COMBINE_ADD_SIGNED => alpha_arg(0) + alpha_arg(1) - 0.5,
            T::COMBINE_SUBTRACT => alpha_arg(0) - alpha_arg(1),
            T::COMBINE_INTERPOLATE => {
                alpha_arg(0) * alpha_arg(2) + alpha_arg(1) * (1.0 - alpha_arg(2))
            }
            // DOT3 of the alpha is DOT3_RGBA: the colour's dot product.
            T::COMBINE_DOT3 => dot3(rgb_arg(0), rgb_arg(1)),
            _ => alpha_arg(0) * alpha_arg(1),
        };
        (
            (rgb * k.rgb_scale as f32).clamp(Vec3::ZERO, Vec3::ONE),
            (alpha * k.alpha_scale as f32).clamp(0.0, 1.0),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(wrap: i32, linear: bool) -> TextureImage {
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

    /// The texture stage of a one-texel texture of `format` made from the RGBA texel
    /// (0.8, 0.4, 0.2, 0.5), on the fragment (0.5, 0.5, 0.5, 0.6).
    fn stage(format: i32, mode: i32) -> Vec4 {
        let mut img = TextureImage {
            width: 1,
            height: 1,
            texels: vec![Vec4::new(0.8, 0.4, 0.2, 0.5)],
            format: Texture::RGBA,
            ..image(Texture::WRAP, false)
        };
        img.set_format(format);
        let texel = img.sample(Vec2::splat(0.5), 0.0);
        let t = Texturing {
            texels: Arc::new(Texels::Image(img)),
            transform: None,
            mode,
            blend_color: Vec4::new(1.0, 1.0, 1.0, 1.0),
            combine: Combine::default(),
        };
        t.apply(Vec4::new(0.5, 0.5, 0.5, 0.6), Vec3::ZERO, texel)
    }

    fn close(a: Vec4, b: Vec4) -> bool {
        (a - b).abs().max_element() < 1e-6
    }

    #[test]
    fn each_texture_format_uses_its_own_channels() {
        use TextureAttributes as T;
        // LUMINANCE: L = red, no alpha: MODULATE scales the colour by L, keeps alpha.
        assert!(close(
            stage(Texture::LUMINANCE, T::MODULATE),
            Vec4::new(0.4, 0.4, 0.4, 0.6)
        ));
        assert!(close(
            stage(Texture::LUMINANCE, T::REPLACE),
            Vec4::new(0.8, 0.8, 0.8, 0.6)
        ));
        // LUMINANCE_ALPHA: L and the alpha.
        assert!(close(
            stage(Texture::LUMINANCE_ALPHA, T::MODULATE),
            Vec4::new(0.4, 0.4, 0.4, 0.3)
        ));
        // INTENSITY: I = red everywhere, alpha included.
        assert!(close(
            stage(Texture::INTENSITY, T::REPLACE),
            Vec4::splat(0.8)
        ));
        assert!(close(
            stage(Texture::INTENSITY, T::MODULATE),
            Vec4::new(0.4, 0.4, 0.4, 0.48)
        ));
        // BLEND towards white by I, alpha too: 0.5·0.2 + 0.8 = 0.9; 0.6·0.2 + 0.8 = 0.92.
        assert!(close(
            stage(Texture::INTENSITY, T::BLEND),
            Vec4::new(0.9, 0.9, 0.9, 0.92)
        ));
        // ALPHA: the colour stays, the alpha comes from the texel.
        assert!(close(
            stage(Texture::ALPHA, T::REPLACE),
            Vec4::new(0.5, 0.5, 0.5, 0.5)
        ));
        assert!(close(
            stage(Texture::ALPHA, T::MODULATE),
            Vec4::new(0.5, 0.5, 0.5, 0.3)
        ));
        // RGB drops the image's alpha; RGBA keeps it.
        assert!(close(
            stage(Texture::RGB, T::REPLACE),
            Vec4::new(0.8, 0.4, 0.2, 0.6)
        ));
        assert!(close(
            stage(Texture::RGBA, T::REPLACE),
            Vec4::new(0.8, 0.4, 0.2, 0.5)
        ));
        // DECAL is defined for RGB and RGBA only: the others leave the fragment alone.
        assert!(close(
            stage(Texture::LUMINANCE, T::DECAL),
            Vec4::new(0.5, 0.5, 0.5, 0.6)
        ));
        assert!(close(
            stage(Texture::RGBA, T::DECAL),
            Vec4::new(0.65, 0.45, 0.35, 0.6)
        ));
    }

    fn combine(setup: impl Fn(&mut Combine)) -> Vec4 {
        let mut combine = Combine::default();
        setup(&mut combine);
        let t = Texturing {
            texels: Arc::new(Texels::Image(TextureImage {
                format: Texture::RGBA,
                ..image(Texture::WRAP, false)
            })),
            transform: None,
            mode: TextureAttributes::COMBINE,
            blend_color: Vec4::new(0.0, 0.0, 1.0, 0.25),
            combine,
        };
        // Fragment (0.5, 0.5, 0.5, 0.8), texel (1, 0.5, 0, 0.5), constant (0, 0, 1, 0.25).
        t.apply(
            Vec4::new(0.5, 0.5, 0.5, 0.8),
            Vec3::ZERO,
            Vec4::new(1.0, 0.5, 0.0, 0.5),
        )
    }

    #[test]
    fn combine_computes_each_operation_on_its_arguments() {
        use TextureAttributes as T;
        // The default: texel × previous (the fragment), for colour and alpha.
        assert!(close(combine(|_| {}), Vec4::new(0.5, 0.25, 0.0, 0.4)));
        // ADD, clamped: texel + fragment.
        assert!(close(
            combine(|c| c.rgb_mode = T::COMBINE_ADD),
            Vec4::new(1.0, 1.0, 0.5, 0.4)
        ));
        // SUBTRACT with a scale of 2: 2·(texel − fragment), clamped.
        assert!(close(
            combine(|c| {
                c.rgb_mode = T::COMBINE_SUBTRACT;
                c.rgb_scale = 2;
            }),
            Vec4::new(1.0, 0.0, 0.0, 0.4)
        ));
        // INTERPOLATE texel and fragment by the constant's alpha (0.25).
        assert!(close(
            combine(|c| {
                c.rgb_mode = T::COMBINE_INTERPOLATE;
                c.rgb_function[2] = T::COMBINE_SRC_ALPHA;
            }),
            Vec4::new(0.625, 0.5, 0.375, 0.4)
        ));
        // ONE_MINUS_SRC_COLOR of the texel, REPLACE: 1 − texel; alpha from the constant.
        assert!(close(
            combine(|c| {
                c.rgb_mode = T::COMBINE_REPLACE;
                c.rgb_function[0] = T::COMBINE_ONE_MINUS_SRC_COLOR;
                c.alpha_mode = T::COMBINE_REPLACE;
                c.alpha_source[0] = T::COMBINE_CONSTANT_COLOR;
            }),
            Vec4::new(0.0, 0.5, 1.0, 0.25)
        ));
        // DOT3 of the texel and the constant as encoded vectors: 4·(0.5·(−0.5) + 0·0 +
        // (−0.5)·0.5) = −2, clamped to 0; with the fragment: 4·(0 + 0 + 0) = 0; with
        // itself: 4·(0.25 + 0 + 0.25) = 2 → 1.
        let dot = |second| {
            combine(move |c| {
                c.rgb_mode = T::COMBINE_DOT3;
                c.rgb_source[1] = second;
            })
        };
        assert_eq!(dot(T::COMBINE_CONSTANT_COLOR).x, 0.0);
        assert_eq!(dot(T::COMBINE_OBJECT_COLOR).x, 0.0);
        assert_eq!(dot(T::COMBINE_TEXTURE_COLOR), Vec4::new(1.0, 1.0, 1.0, 0.4));
    }

    #[test]
    fn modulate_and_replace() {
        let t = Texturing {
            texels: Arc::new(Texels::Image(image(Texture::WRAP, false))),
            transform: None,
            mode: TextureAttributes::MODULATE,
            blend_color: Vec4::ZERO,
            combine: Combine::default(),
        };
        let c = t.apply(
            Vec4::new(0.5, 0.5, 0.5, 1.0),
            Vec3::ZERO,
            Vec4::new(1.0, 0.5, 0.0, 1.0),
        );
        assert_eq!(c, Vec4::new(0.5, 0.25, 0.0, 1.0));
        let r = Texturing {
            mode: TextureAttributes::REPLACE,
            ..t
        };
        // REPLACE shows the texel, and the separate specular colour is added on top.
        assert_eq!(
            r.apply(
                Vec4::new(0.5, 0.5, 0.5, 0.7),
                Vec3::splat(0.25),
                Vec4::new(0.5, 0.5, 0.0, 1.0)
            ),
            Vec4::new(0.75, 0.75, 0.25, 0.7)
        );
    }

    #[test]
    fn a_cube_map_is_looked_up_by_direction() {
        // Face f is one colour, f/5 in red, so the face a lookup lands on shows.
        let face = |f: usize| TextureImage {
            texels: vec![Vec4::new(f as f32 / 5.0, 0.0, 0.0, 1.0); 4],
            ..image(Texture::WRAP, false)
        };
        let cube = Texels::CubeMap(Box::new(std::array::from_fn(face)));
        let red = |d: Vec3| cube.sample(d.extend(1.0), 0.0).x * 5.0;
        assert_eq!(red(Vec3::new(2.0, 0.5, -1.0)), 0.0, "+X");
        assert_eq!(red(Vec3::new(-2.0, 0.5, -1.0)), 1.0, "-X");
        assert_eq!(red(Vec3::new(0.1, 0.9, 0.3)), 2.0, "+Y");
        assert_eq!(red(Vec3::new(0.1, -0.9, 0.3)), 3.0, "-Y");
        assert_eq!(red(Vec3::new(0.1, 0.2, 0.3)), 4.0, "+Z");
        assert_eq!(red(Vec3::new(0.1, 0.2, -0.3)), 5.0, "-Z");
        // A triangle of directions around +Z that spans half the face's width and height.
        let c = [
            Vec3::new(-0.5, -0.5, 1.0),
            Vec3::new(0.5, -0.5, 1.0),
            Vec3::new(0.0, 0.5, 1.0),
        ];
        // On the face: s and t each span 0.5, so the area is 0.125 of 2×2 texels: half a texel.
        assert_eq!(cube.texel_area(c.map(|d| d.extend(1.0))), 0.5);
    }

    #[test]
    fn a_2d_texture_divides_by_q() {
        let img = Texels::Image(image(Texture::WRAP, false));
        // (1.5, 0.5, 0, 2) is looked up at (0.75, 0.25): the green texel.
        assert_eq!(
            img.sample(Vec4::new(1.5, 0.5, 0.0, 2.0), 0.0),
            Vec4::new(0.0, 1.0, 0.0, 1.0)
        );
    }

    #[test]
    fn one_channel_and_luminance_alpha_images_feed_their_texture_formats() {
        let texel = |image_format: i32, texture_format: i32, pixel: [u8; 4]| {
            let image = ImageComponent2D::new(image_format, 1, 1, vec![pixel]).unwrap();
            let t = j3d_core::Texture2D::new(Texture::BASE_LEVEL, texture_format, 1, 1).unwrap();
            t.set_image(0, &image).unwrap();
            Texels::from_texture(&t)
                .unwrap()
                .sample(Vec4::new(0.5, 0.5, 0.0, 1.0), 0.0)
                * 255.0
        };
        use ImageComponent2D as I;
        let cases = [
            // CHANNEL8: the one channel (given as the red) is the ALPHA texture's alpha.
            (
                I::FORMAT_CHANNEL8,
                Texture::ALPHA,
                [51, 0, 0, 255],
                [0.0, 0.0, 0.0, 51.0],
            ),
            // LUM8_ALPHA8: L from the red, and the alpha.
            (
                I::FORMAT_LUM8_ALPHA8,
                Texture::LUMINANCE_ALPHA,
                [102, 7, 9, 204],
                [102.0, 102.0, 102.0, 204.0],
            ),
            // RGB4 has no alpha: an RGBA texture of it is opaque.
            (
                I::FORMAT_RGB4,
                Texture::RGBA,
                [10, 20, 30, 0],
                [10.0, 20.0, 30.0, 255.0],
            ),
        ];
        for (image, texture, pixel, want) in cases {
            assert_eq!(
                texel(image, texture, pixel),
                Vec4::from_array(want),
                "{image}"
            );
        }
    }

    #[test]
    fn a_mipmapped_cube_map_minifies_through_its_levels() {
        let cube = TextureCubeMap::new(Texture::MULTI_LEVEL_MIPMAP, Texture::RGB, 2).unwrap();
        cube.set_min_filter(Texture::MULTI_LEVEL_POINT).unwrap();
        let solid = |n: u32, p: [u8; 4]| {
            ImageComponent2D::new(
                ImageComponent2D::FORMAT_RGB,
                n,
                n,
                vec![p; (n * n) as usize],
            )
            .unwrap()
        };
        for face in 0..6 {
            cube.set_image(0, face, &solid(2, [255, 0, 0, 255]))
                .unwrap();
            cube.set_image(1, face, &solid(1, [0, 255, 0, 255]))
                .unwrap();
        }
        let t = Texels::from_texture(&cube).unwrap();
        let d = Vec4::new(0.3, -0.2, 1.0, 1.0);
        assert_eq!(
            t.sample(d, 0.0),
            Vec4::new(1.0, 0.0, 0.0, 1.0),
            "magnified: level 0"
        );
        assert_eq!(
            t.sample(d, 1.0),
            Vec4::new(0.0, 1.0, 0.0, 1.0),
            "λ = 1: level 1"
        );
        // A face without its base image makes the cube map incomplete: no texturing.
        let partial = TextureCubeMap::new(Texture::BASE_LEVEL, Texture::RGB, 2).unwrap();
        partial.set_image(0, 0, &solid(2, [0; 4])).unwrap();
        assert!(Texels::from_texture(&partial).is_none());
    }
}
