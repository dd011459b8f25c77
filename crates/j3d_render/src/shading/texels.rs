//! What a texture stage looks up: a 2D image at (s/q, t/q), or a cube map by the direction
//! (s, t, r) (environment mapping).
//!
//! A cube map is looked up by a direction (s, t, r): the face it hits and the point on that
//! face come from OpenGL's table ([`TextureCubeMap::face_of`]), and the face is then
//! sampled like a 2D image. Its λ is measured on the face the triangle's centre direction
//! hits.

use super::texture_image::TextureImage;
use glam::{Vec2, Vec4, Vec4Swizzles};
use j3d_core::{Texture, TextureCubeMap, TextureKind};
use std::sync::Arc;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::texture_image::tests::image;
    use glam::Vec3;
    use j3d_core::ImageComponent2D;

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
