//! Texturing: the texel lookup (nearest or bilinear, WRAP or the clamp modes) and the
//! texture modes of OpenGL 1.x that Java 3D uses, applied to the primary colour before the
//! separate specular colour is added.

use glam::{Vec2, Vec3, Vec4};
use j3d_core::{Texture2D, TextureAttributes};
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
    /// The image has an alpha channel (RGBA format).
    pub has_alpha: bool,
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
}

impl TextureImage {
    /// The base level of an enabled texture that has one, flipped so that row 0 is t = 0.
    pub fn from_texture(t: &Texture2D) -> Option<Arc<TextureImage>> {
        let v = t.values();
        if !v.enable {
            return None;
        }
        let image = v.images.first()?.as_ref()?;
        let linear = |f: i32| f == Texture2D::BASE_LEVEL_LINEAR || f == Texture2D::NICEST || f == 5;
        let mut img = Self::from_image(image, v.boundary_mode_s, linear(v.mag_filter));
        img.wrap_t = v.boundary_mode_t;
        img.linear_min = linear(v.min_filter);
        img.boundary = v.boundary_color;
        img.has_alpha &= v.format == Texture2D::RGBA;
        Some(Arc::new(img))
    }

    /// An image as a texture with boundary mode `wrap` on both axes and one filter.
    pub fn from_image(image: &j3d_core::ImageComponent2D, wrap: i32, linear: bool) -> TextureImage {
        let img = image.data();
        let (w, h) = (img.width, img.height);
        let mut texels = Vec::with_capacity((w * h) as usize);
        for row in 0..h {
            // yUp = false: the picture's top row is t = 1, so texel row 0 is its last row.
            let src = if img.y_up { row } else { h - 1 - row };
            for x in 0..w {
                let p = img.pixels[(src * w + x) as usize];
                texels.push(Vec4::new(p[0] as f32, p[1] as f32, p[2] as f32, p[3] as f32) / 255.0);
            }
        }
        TextureImage {
            width: w,
            height: h,
            texels,
            has_alpha: img.format == j3d_core::ImageComponent2D::FORMAT_RGBA,
            wrap_s: wrap,
            wrap_t: wrap,
            linear_mag: linear,
            linear_min: linear,
            boundary: Vec4::ZERO,
        }
    }

    /// The texel at integer coordinates, after the boundary mode. Outside the image,
    /// CLAMP_TO_BOUNDARY, and CLAMP under linear filtering (OpenGL's GL_CLAMP, whose filter
    /// reaches half a texel into the border), give the boundary colour.
    fn texel(&self, i: i64, j: i64, linear: bool) -> Vec4 {
        let fix = |k: i64, n: u32, mode: i32| -> Option<u32> {
            let n = n as i64;
            let border =
                mode == Texture2D::CLAMP_TO_BOUNDARY || (mode == Texture2D::CLAMP && linear);
            if mode == Texture2D::WRAP {
                Some(k.rem_euclid(n) as u32)
            } else if border && !(0..n).contains(&k) {
                None
            } else {
                Some(k.clamp(0, n - 1) as u32)
            }
        };
        match (
            fix(i, self.width, self.wrap_s),
            fix(j, self.height, self.wrap_t),
        ) {
            (Some(x), Some(y)) => self.texels[(y * self.width + x) as usize],
            _ => self.boundary,
        }
    }

    /// The filtered texel at (s, t); `minified` picks the minification filter.
    pub fn sample(&self, uv: Vec2, minified: bool) -> Vec4 {
        let (w, h) = (self.width as f32, self.height as f32);
        let clampable = |c: f32, mode: i32| {
            if mode == Texture2D::CLAMP || mode == Texture2D::CLAMP_TO_EDGE {
                c.clamp(0.0, 1.0)
            } else {
                c
            }
        };
        let (s, t) = (clampable(uv.x, self.wrap_s), clampable(uv.y, self.wrap_t));
        let linear = if minified {
            self.linear_min
        } else {
            self.linear_mag
        };
        if !linear {
            return self.texel((s * w).floor() as i64, (t * h).floor() as i64, false);
        }
        let (u, v) = (s * w - 0.5, t * h - 0.5);
        let (i0, j0) = (u.floor(), v.floor());
        let (a, b) = (u - i0, v - j0);
        let (i0, j0) = (i0 as i64, j0 as i64);
        let texel = |i, j| self.texel(i, j, true);
        let row0 = texel(i0, j0) * (1.0 - a) + texel(i0 + 1, j0) * a;
        let row1 = texel(i0, j0 + 1) * (1.0 - a) + texel(i0 + 1, j0 + 1) * a;
        row0 * (1.0 - b) + row1 * b
    }
}

/// A shape's texturing state.
#[derive(Clone, Debug, PartialEq)]
pub struct Texturing {
    /// The base level.
    pub image: Arc<TextureImage>,
    /// MODULATE, DECAL, BLEND or REPLACE.
    pub mode: i32,
    /// The colour BLEND mixes towards.
    pub blend_color: Vec4,
}

impl Texturing {
    /// The fragment colour: the texture stage on the primary colour, then the separate
    /// specular colour added, clamped.
    pub fn apply(&self, primary: Vec4, specular: Vec3, texel: Vec4) -> Vec4 {
        let alpha_tex = self.image.has_alpha;
        let (c, a) = (primary.truncate(), primary.w);
        let (t, ta) = (texel.truncate(), if alpha_tex { texel.w } else { 1.0 });
        let (rgb, alpha) = match self.mode {
            TextureAttributes::MODULATE => (c * t, a * ta),
            TextureAttributes::DECAL => (c * (1.0 - ta) + t * ta, a),
            TextureAttributes::BLEND => (
                c * (Vec3::ONE - t) + self.blend_color.truncate() * t,
                a * ta,
            ),
            // REPLACE, the default.
            _ => (t, if alpha_tex { ta } else { a }),
        };
        (rgb + specular)
            .clamp(Vec3::ZERO, Vec3::ONE)
            .extend(alpha.clamp(0.0, 1.0))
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
            has_alpha: false,
            wrap_s: wrap,
            wrap_t: wrap,
            linear_mag: linear,
            linear_min: linear,
            boundary: Vec4::new(0.5, 0.5, 0.5, 1.0),
        }
    }

    #[test]
    fn nearest_texels_under_each_boundary_mode() {
        let wrap = image(Texture2D::WRAP, false);
        assert_eq!(
            wrap.sample(Vec2::new(0.25, 0.25), false),
            Vec4::new(1.0, 0.0, 0.0, 1.0)
        );
        assert_eq!(
            wrap.sample(Vec2::new(0.75, 0.25), false),
            Vec4::new(0.0, 1.0, 0.0, 1.0)
        );
        assert_eq!(
            wrap.sample(Vec2::new(1.25, 1.75), false),
            Vec4::new(0.0, 0.0, 1.0, 1.0),
            "WRAP uses the fraction"
        );
        let clamp = image(Texture2D::CLAMP_TO_EDGE, false);
        assert_eq!(
            clamp.sample(Vec2::new(3.0, -2.0), false),
            Vec4::new(0.0, 1.0, 0.0, 1.0),
            "edge texel"
        );
        let boundary = image(Texture2D::CLAMP_TO_BOUNDARY, false);
        assert_eq!(
            boundary.sample(Vec2::new(1.5, 0.5), false),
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
        let clamp = image(Texture2D::CLAMP, true).sample(Vec2::ZERO, false);
        assert!(
            (clamp - (grey * 0.75 + red * 0.25)).abs().max_element() < 1e-6,
            "{clamp}"
        );
        let edge = image(Texture2D::CLAMP_TO_EDGE, true).sample(Vec2::ZERO, false);
        assert_eq!(edge, red);
        // Nearest filtering never reaches the border: CLAMP gives the edge texel.
        assert_eq!(
            image(Texture2D::CLAMP, false).sample(Vec2::new(-1.0, 0.2), false),
            red
        );
    }

    #[test]
    fn bilinear_at_the_centre_averages_four_texels() {
        let lin = image(Texture2D::CLAMP_TO_EDGE, true);
        let c = lin.sample(Vec2::splat(0.5), false);
        assert!((c - Vec4::new(0.5, 0.5, 0.5, 1.0)).abs().max_element() < 1e-6);
    }

    #[test]
    fn modulate_and_replace() {
        let t = Texturing {
            image: Arc::new(image(Texture2D::WRAP, false)),
            mode: TextureAttributes::MODULATE,
            blend_color: Vec4::ZERO,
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
}
