//! Bump mapping and normal mapping, per pixel (our extension; Java 3D has no direct
//! equivalent). The lecture's method: with the surface's partial derivatives ∂P/∂s and
//! ∂P/∂t, the normal n = ∂P/∂s × ∂P/∂t and a height map B(s, t),
//!
//! ```text
//! n' = (n + d)/|n + d|,   d = (∂B/∂s · (n × ∂P/∂t) − ∂B/∂t · (n × ∂P/∂s)) / |n|
//! ```
//!
//! Here n keeps the direction of the interpolated (smooth) normal and the length of
//! ∂P/∂s × ∂P/∂t, so bumps on a curved surface follow its shading normal.

use super::texture_image::TextureImage;
use glam::{Vec2, Vec3};
use j3d_core::{BumpKind, BumpMap, Texture2D};
use std::sync::Arc;

/// A bump or normal map ready for lookups (bilinear, WRAP).
#[derive(Clone, Debug, PartialEq)]
pub struct Bump {
    /// The height (red channel) or normal image.
    pub image: Arc<TextureImage>,
    /// Height map or normal map.
    pub kind: BumpKind,
}

impl Bump {
    /// The map of an appearance's BumpMap.
    pub fn new(b: &BumpMap) -> Bump {
        let v = b.values();
        Bump {
            image: Arc::new(TextureImage::from_image(&v.image, Texture2D::WRAP, true)),
            kind: v.kind,
        }
    }

    /// The perturbed unit normal at texture coordinate `uv`, for the unit shading normal `n`
    /// and the triangle's surface derivatives `d` (eye coordinates).
    pub fn normal(&self, n: Vec3, d: &SurfaceDerivatives, uv: Vec2) -> Vec3 {
        let (ps, pt) = (d.ps, d.pt);
        match self.kind {
            BumpKind::Height { scale } => {
                let (w, h) = (self.image.width as f32, self.image.height as f32);
                let height =
                    |du: f32, dv: f32| self.image.sample(uv + Vec2::new(du, dv), 0.0).x * scale;
                // Central differences one texel apart, per unit of s and t.
                let b_s = (height(1.0 / w, 0.0) - height(-1.0 / w, 0.0)) * w / 2.0;
                let b_t = (height(0.0, 1.0 / h) - height(0.0, -1.0 / h)) * h / 2.0;
                perturbed_normal(n * d.area, ps, pt, b_s, b_t)
            }
            BumpKind::Normal => {
                let c = self.image.sample(uv, 0.0);
                let m = Vec3::new(c.x, c.y, c.z) * 2.0 - Vec3::ONE;
                // The frame (tangent, bitangent, normal), made orthonormal around n.
                let t = (ps - n * n.dot(ps)).normalize_or_zero();
                let b = n.cross(t);
                (t * m.x + b * m.y + n * m.z).normalize_or(n)
            }
        }
    }
}

/// The lecture's formula: n' = (n + d)/|n + d| with
/// d = (B_s·(n × P_t) − B_t·(n × P_s))/|n|, for a (not necessarily unit) normal n.
pub fn perturbed_normal(n: Vec3, ps: Vec3, pt: Vec3, b_s: f32, b_t: f32) -> Vec3 {
    let len = n.length();
    if len == 0.0 {
        return n;
    }
    let d = (n.cross(pt) * b_s - n.cross(ps) * b_t) / len;
    (n + d).normalize_or(n / len)
}

/// The partial derivatives of a triangle's surface, constant over the triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceDerivatives {
    /// ∂P/∂s.
    pub ps: Vec3,
    /// ∂P/∂t.
    pub pt: Vec3,
    /// |∂P/∂s × ∂P/∂t|: the length the lecture's n keeps.
    pub area: f32,
}

/// ∂P/∂s and ∂P/∂t of a triangle from its corner positions and texture coordinates
/// (`None` when the texture coordinates are degenerate).
pub fn surface_derivatives(p: [Vec3; 3], uv: [Vec2; 3]) -> Option<SurfaceDerivatives> {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
    let det = d1.x * d2.y - d2.x * d1.y;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let r = 1.0 / det;
    let (ps, pt) = ((e1 * d2.y - e2 * d1.y) * r, (e2 * d1.x - e1 * d2.x) * r);
    Some(SurfaceDerivatives {
        ps,
        pt,
        area: ps.cross(pt).length(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rising_height_tilts_the_normal_against_the_slope() {
        // Plane z = 0 with s = x, t = y: n = (0, 0, 1); B = s gives B_s = 1, B_t = 0, so
        // d = 1·(n × P_t) = (−1, 0, 0) and n' = (−1, 0, 1)/√2.
        let n = perturbed_normal(Vec3::Z, Vec3::X, Vec3::Y, 1.0, 0.0);
        assert!(
            (n - Vec3::new(-1.0, 0.0, 1.0).normalize()).length() < 1e-6,
            "{n:?}"
        );
        // B_t = 0.5: d = −0.5·(n × P_s) = −0.5·(0, 1, 0).
        let n = perturbed_normal(Vec3::Z, Vec3::X, Vec3::Y, 0.0, 0.5);
        assert!(
            (n - Vec3::new(0.0, -0.5, 1.0).normalize()).length() < 1e-6,
            "{n:?}"
        );
    }

    #[test]
    fn derivatives_of_a_mapped_triangle() {
        let p = [
            Vec3::ZERO,
            Vec3::new(2.0, 0.0, 0.0),
            Vec3::new(0.0, 3.0, 0.0),
        ];
        let uv = [Vec2::ZERO, Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0)];
        let d = surface_derivatives(p, uv).unwrap();
        assert_eq!(
            (d.ps, d.pt, d.area),
            (Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 3.0, 0.0), 6.0)
        );
        assert!(surface_derivatives(p, [Vec2::ZERO; 3]).is_none());
    }

    #[test]
    fn a_normal_map_colour_is_a_normal_in_the_surface_frame() {
        // (0, 128, 255) encodes m ≈ (−1, 0, 1): tilted 45° towards −∂P/∂s.
        let image = j3d_core::ImageComponent2D::new(
            j3d_core::ImageComponent2D::FORMAT_RGB,
            1,
            1,
            vec![[0, 128, 255, 255]],
        )
        .unwrap();
        let bump = Bump::new(&BumpMap::normal_map(&image));
        let d = SurfaceDerivatives {
            ps: Vec3::X * 3.0,
            pt: Vec3::Y,
            area: 3.0,
        };
        let n = bump.normal(Vec3::Z, &d, Vec2::splat(0.5));
        assert!(
            (n - Vec3::new(-1.0, 0.0, 1.0).normalize()).length() < 0.01,
            "{n:?}"
        );
    }
}
