//! `TexCoordGeneration`: texture coordinates computed per vertex instead of read from the
//! geometry (OpenGL's glTexGen).
//!
//! - OBJECT_LINEAR: each coordinate is a plane equation p · (x, y, z, 1) of the object
//!   position, so the texture sticks to the object.
//! - EYE_LINEAR: the same with planes fixed in the virtual world (how Java 3D loads them).
//! - SPHERE_MAP: (s, t) from the reflected view vector, for a sphere-map image.
//! - REFLECTION_MAP: (s, t, r) = the reflected view vector r = u − 2(n·u)n in eye
//!   coordinates, for a [`TextureCubeMap`](crate::TextureCubeMap): environment mapping.
//! - NORMAL_MAP: (s, t, r) = the eye-space normal, for a cube map.
//!
//! The format says how many coordinates are generated: 2 (s, t), 3 (s, t, r) or
//! 4 (s, t, r, q; the texel is then looked up at (s/q, t/q, r/q), projective texturing).

use crate::component::{Component, bits, component_capabilities};
use crate::error::{J3dError, Result};
use crate::vecmath::Vector4f;

/// The fields of a [`TexCoordGeneration`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexCoordGenerationValues {
    /// Whether generation is on (default true).
    pub enable: bool,
    /// OBJECT_LINEAR (default), EYE_LINEAR, SPHERE_MAP, NORMAL_MAP or REFLECTION_MAP.
    pub mode: i32,
    /// TEXTURE_COORDINATE_2 (default), _3 or _4.
    pub format: i32,
    /// The s plane (default (1, 0, 0, 0)).
    pub plane_s: Vector4f,
    /// The t plane (default (0, 1, 0, 0)).
    pub plane_t: Vector4f,
    /// The r plane (default 0), used with TEXTURE_COORDINATE_3 and _4.
    pub plane_r: Vector4f,
    /// The q plane (default 0), used with TEXTURE_COORDINATE_4.
    pub plane_q: Vector4f,
}

impl TexCoordGenerationValues {
    /// How many coordinates the format generates: 2, 3 or 4.
    pub fn components(&self) -> usize {
        match self.format {
            TexCoordGeneration::TEXTURE_COORDINATE_3 => 3,
            TexCoordGeneration::TEXTURE_COORDINATE_4 => 4,
            _ => 2,
        }
    }
}

/// `javax.media.j3d.TexCoordGeneration`: texture coordinates computed from positions or
/// normals.
#[derive(Clone)]
pub struct TexCoordGeneration(pub(crate) Component<TexCoordGenerationValues>);
component_capabilities!(TexCoordGeneration);

impl Default for TexCoordGeneration {
    fn default() -> Self {
        Self::new()
    }
}

impl TexCoordGeneration {
    /// `OBJECT_LINEAR`: s = plane_s · (x, y, z, 1) in object coordinates.
    pub const OBJECT_LINEAR: i32 = 0;
    /// `EYE_LINEAR`: the same with planes fixed in virtual-world coordinates (as Java 3D's
    /// pipeline loads them).
    pub const EYE_LINEAR: i32 = 1;
    /// `SPHERE_MAP`: environment mapping from the reflection vector, into a sphere map.
    pub const SPHERE_MAP: i32 = 2;
    /// `NORMAL_MAP`: (s, t, r) = the eye-space normal (for cube maps).
    pub const NORMAL_MAP: i32 = 3;
    /// `REFLECTION_MAP`: (s, t, r) = the eye-space reflection vector (for cube maps).
    pub const REFLECTION_MAP: i32 = 4;
    /// `TEXTURE_COORDINATE_2`: s and t.
    pub const TEXTURE_COORDINATE_2: i32 = 0;
    /// `TEXTURE_COORDINATE_3`: s, t and r.
    pub const TEXTURE_COORDINATE_3: i32 = 1;
    /// `TEXTURE_COORDINATE_4`: s, t, r and q.
    pub const TEXTURE_COORDINATE_4: i32 = 2;
    /// `ALLOW_ENABLE_READ`.
    pub const ALLOW_ENABLE_READ: u32 = 0;
    /// `ALLOW_ENABLE_WRITE`.
    pub const ALLOW_ENABLE_WRITE: u32 = 1;
    /// `ALLOW_FORMAT_READ`.
    pub const ALLOW_FORMAT_READ: u32 = 2;
    /// `ALLOW_MODE_READ`.
    pub const ALLOW_MODE_READ: u32 = 3;
    /// `ALLOW_PLANE_READ`.
    pub const ALLOW_PLANE_READ: u32 = 4;
    /// `ALLOW_PLANE_WRITE`.
    pub const ALLOW_PLANE_WRITE: u32 = 5;

    /// `new TexCoordGeneration()`: OBJECT_LINEAR, s = x, t = y.
    pub fn new() -> Self {
        Self::with_mode(Self::OBJECT_LINEAR, Self::TEXTURE_COORDINATE_2).expect("valid defaults")
    }

    /// `new TexCoordGeneration(int genMode, int format)`.
    pub fn with_mode(mode: i32, format: i32) -> Result<Self> {
        if !(Self::OBJECT_LINEAR..=Self::REFLECTION_MAP).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "TexCoordGeneration mode {mode} is not OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, NORMAL_MAP or REFLECTION_MAP"
            )));
        }
        if !(Self::TEXTURE_COORDINATE_2..=Self::TEXTURE_COORDINATE_4).contains(&format) {
            return Err(J3dError::IllegalArgument(format!(
                "TexCoordGeneration format {format} is not TEXTURE_COORDINATE_2, _3 or _4"
            )));
        }
        Ok(Self(Component::new(
            "TexCoordGeneration",
            TexCoordGenerationValues {
                enable: true,
                mode,
                format,
                plane_s: Vector4f::new(1.0, 0.0, 0.0, 0.0),
                plane_t: Vector4f::new(0.0, 1.0, 0.0, 0.0),
                plane_r: Vector4f::ZERO,
                plane_q: Vector4f::ZERO,
            },
            bits(&[0, 2, 3, 4]),
        )))
    }

    /// `new TexCoordGeneration(int genMode, int format, Vector4f planeS, Vector4f planeT,
    /// Vector4f planeR, Vector4f planeQ)` (the shorter Java forms leave the rest at their
    /// defaults: pass those).
    pub fn with_planes(mode: i32, format: i32, planes: [Vector4f; 4]) -> Result<Self> {
        let g = Self::with_mode(mode, format)?;
        let [s, t, r, q] = planes;
        g.set_plane_s(s)?;
        g.set_plane_t(t)?;
        g.set_plane_r(r)?;
        g.set_plane_q(q)?;
        Ok(g)
    }

    /// Writes one plane after checking that it is finite.
    fn set_plane(
        &self,
        p: Vector4f,
        method: &str,
        field: fn(&mut TexCoordGenerationValues) -> &mut Vector4f,
    ) -> Result<()> {
        if !p.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "TexCoordGeneration.{method}: the plane must be finite, got {p:?}"
            )));
        }
        *field(&mut *self.0.write_checked(5, method)?) = p;
        Ok(())
    }

    /// `setPlaneS(Vector4f)`.
    pub fn set_plane_s(&self, p: Vector4f) -> Result<()> {
        self.set_plane(p, "setPlaneS", |v| &mut v.plane_s)
    }

    /// `setPlaneT(Vector4f)`.
    pub fn set_plane_t(&self, p: Vector4f) -> Result<()> {
        self.set_plane(p, "setPlaneT", |v| &mut v.plane_t)
    }

    /// `setPlaneR(Vector4f)`.
    pub fn set_plane_r(&self, p: Vector4f) -> Result<()> {
        self.set_plane(p, "setPlaneR", |v| &mut v.plane_r)
    }

    /// `setPlaneQ(Vector4f)`.
    pub fn set_plane_q(&self, p: Vector4f) -> Result<()> {
        self.set_plane(p, "setPlaneQ", |v| &mut v.plane_q)
    }

    /// `setEnable(boolean)`.
    pub fn set_enable(&self, on: bool) -> Result<()> {
        self.0.write_checked(1, "setEnable")?.enable = on;
        Ok(())
    }

    /// `getGenMode()`.
    pub fn get_gen_mode(&self) -> Result<i32> {
        Ok(self.0.read_checked(3, "getGenMode")?.mode)
    }

    /// `getFormat()`.
    pub fn get_format(&self) -> Result<i32> {
        Ok(self.0.read_checked(2, "getFormat")?.format)
    }

    /// The fields, without a capability check.
    pub fn values(&self) -> TexCoordGenerationValues {
        *self.0.read()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modes_and_formats_are_checked() {
        let g = TexCoordGeneration::with_mode(
            TexCoordGeneration::REFLECTION_MAP,
            TexCoordGeneration::TEXTURE_COORDINATE_3,
        )
        .unwrap();
        assert_eq!(g.values().components(), 3);
        assert_eq!(g.get_gen_mode().unwrap(), 4);
        let e = TexCoordGeneration::with_mode(5, 0)
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("mode 5"), "{e}");
        let e = TexCoordGeneration::with_mode(0, 3)
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("format 3"), "{e}");
        let e = g
            .set_plane_r(Vector4f::new(f32::NAN, 0.0, 0.0, 0.0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("setPlaneR"), "{e}");
    }

    #[test]
    fn with_planes_sets_all_four() {
        let planes = [Vector4f::X, Vector4f::Y, Vector4f::Z, Vector4f::W];
        let g =
            TexCoordGeneration::with_planes(0, TexCoordGeneration::TEXTURE_COORDINATE_4, planes)
                .unwrap();
        let v = g.values();
        assert_eq!([v.plane_s, v.plane_t, v.plane_r, v.plane_q], planes);
        assert_eq!(v.components(), 4);
    }
}
