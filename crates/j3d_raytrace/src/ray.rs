//! A ray `o + t·d` and the closest hit found along it.

use glam::Vec3;

/// A ray `o + t·d` with `t` in `[t_min, t_max]`. `d` need not be unit length: a primary ray
/// of a perspective camera has `d.z = −1`, so `t` is the eye-space depth and the near and
/// far clip distances are its bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Origin, in eye coordinates.
    pub origin: Vec3,
    /// Direction.
    pub dir: Vec3,
    /// Nearest parameter accepted.
    pub t_min: f32,
    /// Farthest parameter accepted.
    pub t_max: f32,
}

impl Ray {
    /// A ray from `origin` along `dir` over `(t_min, t_max)`.
    pub fn new(origin: Vec3, dir: Vec3, t_min: f32, t_max: f32) -> Ray {
        Ray {
            origin,
            dir,
            t_min,
            t_max,
        }
    }

    /// The point at parameter `t`.
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + self.dir * t
    }
}

/// Where a ray meets a triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// The ray parameter.
    pub t: f32,
    /// Barycentric weight of the triangle's second vertex.
    pub u: f32,
    /// Barycentric weight of the triangle's third vertex.
    pub v: f32,
    /// Which triangle of the [`crate::TraceScene`].
    pub triangle: u32,
}
