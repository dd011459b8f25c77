//! `TextureCubeMap`: six square images on the faces of a cube around the origin, looked up
//! by a direction (s, t, r) instead of a point (s, t). With TexCoordGeneration
//! REFLECTION_MAP the direction is the reflected view vector, so a shape shows what a
//! mirror in its place would show (environment mapping); with NORMAL_MAP it is the normal.
//!
//! Which face a direction hits, and where, is OpenGL's table (GL 1.3, §3.8.6; Java 3D hands
//! the faces to OpenGL in this order): the largest component picks the face, the other two,
//! divided by it, give the point on that face. [`TextureCubeMap::face_point`] is that table,
//! [`TextureCubeMap::face_of`] picks the face, and [`TextureCubeMap::face_direction`] is the
//! inverse.

use crate::error::{J3dError, Result};
use crate::texture::{ImageComponent2D, Texture, TextureKind, texture_constants, texture_subclass};
use crate::vecmath::Vector3f;

/// `javax.media.j3d.TextureCubeMap`. The methods every texture has are [`Texture`]'s.
#[derive(Clone)]
pub struct TextureCubeMap(Texture);

texture_subclass!(TextureCubeMap);

/// A face of the cube and the point on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubeFacePoint {
    /// POSITIVE_X … NEGATIVE_Z.
    pub face: usize,
    /// s on the face, in [0, 1].
    pub s: f32,
    /// t on the face, in [0, 1].
    pub t: f32,
}

impl TextureCubeMap {
    texture_constants!();
    /// `POSITIVE_X`: the face the direction (1, 0, 0) hits.
    pub const POSITIVE_X: usize = 0;
    /// `NEGATIVE_X`.
    pub const NEGATIVE_X: usize = 1;
    /// `POSITIVE_Y`.
    pub const POSITIVE_Y: usize = 2;
    /// `NEGATIVE_Y`.
    pub const NEGATIVE_Y: usize = 3;
    /// `POSITIVE_Z`.
    pub const POSITIVE_Z: usize = 4;
    /// `NEGATIVE_Z`.
    pub const NEGATIVE_Z: usize = 5;

    /// `new TextureCubeMap(int mipMapMode, int format, int width)`: six `width × width`
    /// faces.
    pub fn new(mipmap_mode: i32, format: i32, width: i32) -> Result<Self> {
        Texture::with_kind(
            TextureKind::CubeMap,
            "TextureCubeMap",
            mipmap_mode,
            format,
            (width, width),
        )
        .map(Self)
    }

    /// `setImage(int level, int face, ImageComponent2D image)`: the image must be
    /// `(width >> level)` texels square.
    pub fn set_image(&self, level: usize, face: usize, image: &ImageComponent2D) -> Result<()> {
        if face > Self::NEGATIVE_Z {
            return Err(J3dError::IllegalArgument(format!(
                "TextureCubeMap.setImage: face {face} is not POSITIVE_X (0) … NEGATIVE_Z (5)"
            )));
        }
        self.0.set_face_image(level, face, image)
    }

    /// The face a direction (s, t, r) hits and the point (s, t) on it. The largest
    /// component picks the face (a tie goes to x, then y, as Mesa does), and
    /// [`face_point`](Self::face_point) gives the point. `None` for the zero vector or a
    /// direction that is not finite.
    pub fn face_of(d: Vector3f) -> Option<CubeFacePoint> {
        let a = d.abs();
        let face = if a.x >= a.y && a.x >= a.z {
            if d.x >= 0.0 {
                Self::POSITIVE_X
            } else {
                Self::NEGATIVE_X
            }
        } else if a.y >= a.z {
            if d.y >= 0.0 {
                Self::POSITIVE_Y
            } else {
                Self::NEGATIVE_Y
            }
        } else if d.z >= 0.0 {
            Self::POSITIVE_Z
        } else {
            Self::NEGATIVE_Z
        };
        Self::face_point(face, d)
    }

    /// Where the ray along `d` meets the plane of `face`, by OpenGL's table (sc and tc are
    /// the face's axes, ma the component along the face's own axis):
    ///
    /// | face | sc | tc | ma |
    /// |---|---|---|---|
    /// | POSITIVE_X | −z | −y | x |
    /// | NEGATIVE_X | +z | −y | x |
    /// | POSITIVE_Y | +x | +z | y |
    /// | NEGATIVE_Y | +x | −z | y |
    /// | POSITIVE_Z | +x | −y | z |
    /// | NEGATIVE_Z | −x | −y | z |
    ///
    /// s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2; the point lies on the face itself when
    /// both are in [0, 1]. `None` when `d` points away from the face (or is not finite).
    pub fn face_point(face: usize, d: Vector3f) -> Option<CubeFacePoint> {
        let (sc, tc, ma) = match face {
            Self::POSITIVE_X => (-d.z, -d.y, d.x),
            Self::NEGATIVE_X => (d.z, -d.y, -d.x),
            Self::POSITIVE_Y => (d.x, d.z, d.y),
            Self::NEGATIVE_Y => (d.x, -d.z, -d.y),
            Self::POSITIVE_Z => (d.x, -d.y, d.z),
            _ => (-d.x, -d.y, -d.z),
        };
        (ma > 0.0 && ma.is_finite() && sc.is_finite() && tc.is_finite()).then(|| CubeFacePoint {
            face,
            s: 0.5 * (sc / ma + 1.0),
            t: 0.5 * (tc / ma + 1.0),
        })
    }

    /// The direction that the point (s, t) of `face` stands for: the inverse of
    /// [`face_of`](Self::face_of), a point on the cube [−1, 1]³ (not normalised). Used to
    /// paint environments into the faces.
    pub fn face_direction(face: usize, s: f32, t: f32) -> Vector3f {
        let (sc, tc) = (2.0 * s - 1.0, 2.0 * t - 1.0);
        match face {
            Self::POSITIVE_X => Vector3f::new(1.0, -tc, -sc),
            Self::NEGATIVE_X => Vector3f::new(-1.0, -tc, sc),
            Self::POSITIVE_Y => Vector3f::new(sc, 1.0, tc),
            Self::NEGATIVE_Y => Vector3f::new(sc, -1.0, -tc),
            Self::POSITIVE_Z => Vector3f::new(sc, -tc, 1.0),
            _ => Vector3f::new(-sc, -tc, -1.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_axes_hit_the_centres_of_their_faces() {
        let axes = [
            Vector3f::X,
            -Vector3f::X,
            Vector3f::Y,
            -Vector3f::Y,
            Vector3f::Z,
            -Vector3f::Z,
        ];
        for (face, d) in axes.into_iter().enumerate() {
            let p = TextureCubeMap::face_of(d * 3.0).unwrap();
            assert_eq!((p.face, p.s, p.t), (face, 0.5, 0.5));
        }
        assert_eq!(TextureCubeMap::face_of(Vector3f::ZERO), None);
        assert_eq!(TextureCubeMap::face_of(Vector3f::splat(f32::NAN)), None);
        // Away from a face there is no point on it.
        assert_eq!(
            TextureCubeMap::face_point(TextureCubeMap::POSITIVE_Z, -Vector3f::Z),
            None
        );
    }

    #[test]
    fn the_table_by_hand() {
        // (1, 0.5, -0.5) hits +X at sc = 0.5, tc = -0.5: s = 0.75, t = 0.25.
        let p = TextureCubeMap::face_of(Vector3f::new(1.0, 0.5, -0.5)).unwrap();
        assert_eq!((p.face, p.s, p.t), (TextureCubeMap::POSITIVE_X, 0.75, 0.25));
        // (0.2, -1, 0.6) hits -Y at sc = 0.2, tc = -0.6: s = 0.6, t = 0.2.
        let p = TextureCubeMap::face_of(Vector3f::new(0.2, -1.0, 0.6)).unwrap();
        assert_eq!(p.face, TextureCubeMap::NEGATIVE_Y);
        assert!((p.s - 0.6).abs() < 1e-6 && (p.t - 0.2).abs() < 1e-6);
    }

    #[test]
    fn every_face_of_the_table_by_hand() {
        // (direction, face, s, t): each face's sc and tc axes from OpenGL's table, with
        // sc/|ma| = 0.5 and tc/|ma| = -0.5, so s = 0.75 and t = 0.25 everywhere.
        use TextureCubeMap as C;
        let cases = [
            (Vector3f::new(2.0, 1.0, -1.0), C::POSITIVE_X),
            (Vector3f::new(-2.0, 1.0, 1.0), C::NEGATIVE_X),
            (Vector3f::new(1.0, 2.0, -1.0), C::POSITIVE_Y),
            (Vector3f::new(1.0, -2.0, 1.0), C::NEGATIVE_Y),
            (Vector3f::new(1.0, 1.0, 2.0), C::POSITIVE_Z),
            (Vector3f::new(-1.0, 1.0, -2.0), C::NEGATIVE_Z),
        ];
        for (d, face) in cases {
            let p = C::face_of(d).unwrap();
            assert_eq!((p.face, p.s, p.t), (face, 0.75, 0.25), "{d}");
        }
    }

    #[test]
    fn face_direction_inverts_face_of() {
        for face in 0..6 {
            for (s, t) in [(0.1, 0.2), (0.5, 0.9), (0.75, 0.3)] {
                let d = TextureCubeMap::face_direction(face, s, t);
                let p = TextureCubeMap::face_of(d).unwrap();
                assert_eq!(p.face, face);
                assert!(
                    (p.s - s).abs() < 1e-6 && (p.t - t).abs() < 1e-6,
                    "{face} {s} {t}"
                );
            }
        }
    }

    #[test]
    fn faces_are_square_and_numbered() {
        let c = TextureCubeMap::new(TextureCubeMap::BASE_LEVEL, TextureCubeMap::RGB, 4).unwrap();
        assert_eq!((c.get_width(), c.get_height()), (4, 4));
        assert_eq!(c.kind(), TextureKind::CubeMap);
        let img =
            ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, 4, 4, vec![[0; 4]; 16]).unwrap();
        c.set_image(0, TextureCubeMap::NEGATIVE_Z, &img).unwrap();
        assert!(c.values().images[5][0].is_some());
        let e = c.set_image(0, 6, &img).unwrap_err().to_string();
        assert!(e.contains("face 6"), "{e}");
        let small =
            ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, 2, 2, vec![[0; 4]; 4]).unwrap();
        let before = c.change_count();
        let e = c.set_image(0, 0, &small).unwrap_err().to_string();
        assert!(
            e.contains("TextureCubeMap.setImage: level 0 needs a 4x4 image"),
            "{e}"
        );
        assert_eq!(c.change_count(), before, "a refused image changes nothing");
        let e = c.set_image(1, 0, &small).unwrap_err().to_string();
        assert!(e.contains("level 1 is not in 0..1"), "{e}");
        let mipmapped =
            TextureCubeMap::new(TextureCubeMap::MULTI_LEVEL_MIPMAP, TextureCubeMap::RGB, 4)
                .unwrap();
        mipmapped.set_image(1, 0, &small).unwrap();
        assert!(
            mipmapped.set_image(3, 0, &small).is_err(),
            "4, 2, 1: three levels"
        );
        assert!(mipmapped.set_image(usize::MAX, 0, &small).is_err());
    }
}
