//! The ray–triangle intersection of Möller and Trumbore (1997): solve
//! `o + t·d = v0 + u·(v1 − v0) + v·(v2 − v0)` by Cramer's rule,
//!
//! ```text
//! p = d × e2,  det = e1·p,  u = (o − v0)·p / det,  q = (o − v0) × e1,
//! v = d·q / det,  t = e2·q / det,   a hit when u ≥ 0, v ≥ 0, u + v ≤ 1, t in range.
//! ```
//!
//! A degenerate triangle (zero area, a needle) has `det = 0` or a `det` so small that the
//! quotients are not finite: it is never hit (the comparisons with NaN fail), so it can
//! never bring a NaN into a picture.

use crate::ray::Ray;
use glam::Vec3;

/// A triangle stored for intersection: a corner and its two edges.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleEdges {
    /// `v0`.
    pub v0: Vec3,
    /// `v1 − v0`.
    pub e1: Vec3,
    /// `v2 − v0`.
    pub e2: Vec3,
}

impl TriangleEdges {
    /// The triangle with corners `a`, `b`, `c`.
    pub fn new(a: Vec3, b: Vec3, c: Vec3) -> TriangleEdges {
        TriangleEdges {
            v0: a,
            e1: b - a,
            e2: c - a,
        }
    }

    /// `(t, u, v, front)` where `ray` meets the triangle inside `(ray.t_min, t_max)`, if it
    /// does; `front` when it meets the side its corners run counter-clockwise on
    /// (`det > 0`, the side the geometric normal `e1 × e2` faces).
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<(f32, f32, f32, bool)> {
        let p = ray.dir.cross(self.e2);
        let det = self.e1.dot(p);
        if det == 0.0 {
            return None;
        }
        let inv = 1.0 / det;
        let s = ray.origin - self.v0;
        let u = s.dot(p) * inv;
        if !(0.0..=1.0).contains(&u) {
            return None;
        }
        let q = s.cross(self.e1);
        let v = ray.dir.dot(q) * inv;
        if !(v >= 0.0 && u + v <= 1.0) {
            return None;
        }
        let t = self.e2.dot(q) * inv;
        (t > ray.t_min && t < t_max).then_some((t, u, v, det > 0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hits_inside_and_misses_outside() {
        let tri = TriangleEdges::new(Vec3::ZERO, Vec3::X, Vec3::Y);
        let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z, 0.0, f32::INFINITY);
        let (t, u, v, _) = tri.intersect(&ray, ray.t_max).unwrap();
        assert_eq!((t, u, v), (1.0, 0.25, 0.25));
        assert!(
            tri.intersect(&ray, ray.t_max).unwrap().3,
            "seen from +z it is the front"
        );
        let miss = Ray::new(Vec3::new(0.75, 0.75, 1.0), -Vec3::Z, 0.0, f32::INFINITY);
        assert!(tri.intersect(&miss, miss.t_max).is_none());
    }

    #[test]
    fn degenerate_triangles_are_never_hit() {
        let ray = Ray::new(Vec3::new(0.5, 0.5, 1.0), -Vec3::Z, 0.0, f32::INFINITY);
        let point = TriangleEdges::new(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO);
        let line = TriangleEdges::new(Vec3::ZERO, Vec3::X, Vec3::X * 2.0);
        let needle = TriangleEdges::new(Vec3::ZERO, Vec3::new(1.0, 1e-30, 0.0), Vec3::X);
        for t in [point, line, needle] {
            assert!(t.intersect(&ray, ray.t_max).is_none());
        }
    }
}
