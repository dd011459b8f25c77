//! The texture stage: the texture modes of OpenGL 1.x that Java 3D uses (MODULATE, DECAL,
//! BLEND, REPLACE and COMBINE), applied to the primary colour before the separate specular
//! colour is added.

use super::texels::Texels;
use glam::{Mat4, Vec3, Vec4};
use j3d_core::{Combine, Texture, TextureAttributes};
use std::sync::Arc;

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
    /// A triangle's texture level of detail λ = ½·log2(texel area / pixel area), from its
    /// texture coordinates `tex` at the corners and the corners' canvas positions `screen`
    /// (pixels): above 0 the texture is minified. 0 for a triangle without area.
    pub fn level_of_detail(&self, tex: [Vec4; 3], screen: [glam::Vec2; 3]) -> f32 {
        let texels = self.texels.texel_area(tex);
        let [p, q, r] = screen;
        let pixels = 0.5 * ((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y)).abs();
        if pixels > 0.0 && texels > 0.0 {
            0.5 * (texels / pixels).log2()
        } else {
            0.0
        }
    }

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
    use crate::shading::texture_image::{TextureImage, tests::image};
    use glam::Vec2;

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
}
