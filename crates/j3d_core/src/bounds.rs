//! `javax.media.j3d.Bounds` and its three shapes: spheres, axis-aligned boxes and polytopes.
//!
//! Bounds decide which lights reach which shape (influencing bounds), which background is
//! active (application bounds) and which behaviours run (scheduling bounds). A region is
//! given in the local coordinates of the node that owns it and is moved to virtual-world
//! coordinates with [`Bounds::transform`] before any test. Empty bounds (negative radius,
//! lower > upper, NaN) intersect nothing.

use crate::transform3d::Transform3D;
use crate::vecmath::{Point3d, Vector4d};
use glam::{DVec3, DVec4};

/// `javax.media.j3d.BoundingSphere`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingSphere {
    /// Centre.
    pub center: Point3d,
    /// Radius; negative means empty, infinite means everything.
    pub radius: f64,
}

impl Default for BoundingSphere {
    /// `new BoundingSphere()`: centre (0,0,0), radius 1.
    fn default() -> Self {
        Self::new(Point3d::ZERO, 1.0)
    }
}

impl BoundingSphere {
    /// `new BoundingSphere(Point3d center, double radius)`.
    pub fn new(center: Point3d, radius: f64) -> Self {
        Self { center, radius }
    }

    /// The sphere of radius `f64::MAX` about the origin that the lecture examples use as
    /// "bounds MAX": it reaches everything.
    pub fn max() -> Self {
        Self::new(Point3d::ZERO, f64::MAX)
    }

    /// True when the sphere contains no point.
    pub fn is_empty(&self) -> bool {
        self.radius.is_nan() || self.radius < 0.0 || !self.center.is_finite()
    }
}

/// `javax.media.j3d.BoundingBox`: an axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingBox {
    /// The corner with the smallest coordinates.
    pub lower: Point3d,
    /// The corner with the largest coordinates.
    pub upper: Point3d,
}

impl Default for BoundingBox {
    /// `new BoundingBox()`: lower (−1,−1,−1), upper (1,1,1).
    fn default() -> Self {
        Self::new(Point3d::splat(-1.0), Point3d::splat(1.0))
    }
}

impl BoundingBox {
    /// `new BoundingBox(Point3d lower, Point3d upper)`.
    pub fn new(lower: Point3d, upper: Point3d) -> Self {
        Self { lower, upper }
    }

    /// An empty box (lower = +∞, upper = −∞), the neutral element of [`BoundingBox::combine_point`].
    pub fn empty() -> Self {
        Self::new(
            Point3d::splat(f64::INFINITY),
            Point3d::splat(f64::NEG_INFINITY),
        )
    }

    /// True when the box contains no point.
    pub fn is_empty(&self) -> bool {
        !(self.lower.x <= self.upper.x
            && self.lower.y <= self.upper.y
            && self.lower.z <= self.upper.z)
    }

    /// Grows the box to contain `p`.
    pub fn combine_point(&mut self, p: Point3d) {
        self.lower = self.lower.min(p);
        self.upper = self.upper.max(p);
    }

    /// Grows the box to contain `other`.
    pub fn combine(&mut self, other: &BoundingBox) {
        if !other.is_empty() {
            self.combine_point(other.lower);
            self.combine_point(other.upper);
        }
    }

    /// The centre of the box.
    pub fn center(&self) -> Point3d {
        (self.lower + self.upper) * 0.5
    }

    fn corners(&self) -> [DVec3; 8] {
        let (l, u) = (self.lower, self.upper);
        [
            DVec3::new(l.x, l.y, l.z),
            DVec3::new(u.x, l.y, l.z),
            DVec3::new(l.x, u.y, l.z),
            DVec3::new(u.x, u.y, l.z),
            DVec3::new(l.x, l.y, u.z),
            DVec3::new(u.x, l.y, u.z),
            DVec3::new(l.x, u.y, u.z),
            DVec3::new(u.x, u.y, u.z),
        ]
    }
}

/// `javax.media.j3d.BoundingPolytope`: the intersection of half-spaces `a·x + b·y + c·z + d ≤ 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundingPolytope {
    planes: Vec<Vector4d>,
}

impl Default for BoundingPolytope {
    /// `new BoundingPolytope()`: the cube −1 ≤ x, y, z ≤ 1.
    fn default() -> Self {
        Self {
            planes: vec![
                DVec4::new(1.0, 0.0, 0.0, -1.0),
                DVec4::new(-1.0, 0.0, 0.0, -1.0),
                DVec4::new(0.0, 1.0, 0.0, -1.0),
                DVec4::new(0.0, -1.0, 0.0, -1.0),
                DVec4::new(0.0, 0.0, 1.0, -1.0),
                DVec4::new(0.0, 0.0, -1.0, -1.0),
            ],
        }
    }
}

impl BoundingPolytope {
    /// `new BoundingPolytope(Vector4d[] planes)`: at least 4 planes with non-zero normals;
    /// the normals are normalised.
    pub fn new(planes: &[Vector4d]) -> crate::Result<Self> {
        if planes.len() < 4 {
            return Err(crate::J3dError::IllegalArgument(format!(
                "BoundingPolytope needs at least 4 planes, got {}",
                planes.len()
            )));
        }
        let mut out = Vec::with_capacity(planes.len());
        for p in planes {
            let len = p.truncate().length();
            if !p.is_finite() || len <= 0.0 {
                return Err(crate::J3dError::IllegalArgument(format!(
                    "BoundingPolytope plane {p:?} has no finite non-zero normal"
                )));
            }
            out.push(*p / len);
        }
        Ok(Self { planes: out })
    }

    /// The planes, each with a unit normal.
    pub fn planes(&self) -> &[Vector4d] {
        &self.planes
    }

    fn signed(&self, plane: &DVec4, p: DVec3) -> f64 {
        plane.truncate().dot(p) + plane.w
    }
}

/// Any of the three bounds shapes (`javax.media.j3d.Bounds`).
#[derive(Clone, Debug, PartialEq)]
pub enum Bounds {
    /// A sphere.
    Sphere(BoundingSphere),
    /// An axis-aligned box.
    Box(BoundingBox),
    /// A convex polytope.
    Polytope(BoundingPolytope),
}

impl From<BoundingSphere> for Bounds {
    fn from(s: BoundingSphere) -> Self {
        Bounds::Sphere(s)
    }
}
impl From<BoundingBox> for Bounds {
    fn from(b: BoundingBox) -> Self {
        Bounds::Box(b)
    }
}
impl From<BoundingPolytope> for Bounds {
    fn from(p: BoundingPolytope) -> Self {
        Bounds::Polytope(p)
    }
}

impl Bounds {
    /// `isEmpty()`.
    pub fn is_empty(&self) -> bool {
        match self {
            Bounds::Sphere(s) => s.is_empty(),
            Bounds::Box(b) => b.is_empty(),
            Bounds::Polytope(p) => p.planes.is_empty(),
        }
    }

    /// `transform(Transform3D)`: the bounds moved by `t`. A sphere's radius grows by the
    /// largest axis scale; a box becomes the axis-aligned box of its 8 moved corners.
    pub fn transform(&self, t: &Transform3D) -> Bounds {
        match self {
            Bounds::Sphere(s) => {
                if s.is_empty() {
                    return Bounds::Sphere(*s);
                }
                let c = t.transform_point(s.center);
                let r = s.radius * t.get_scale();
                Bounds::Sphere(BoundingSphere::new(
                    c,
                    if r.is_nan() { f64::INFINITY } else { r },
                ))
            }
            Bounds::Box(b) => {
                if b.is_empty() {
                    return Bounds::Box(*b);
                }
                let mut out = BoundingBox::empty();
                for c in b.corners() {
                    out.combine_point(t.transform_point(c));
                }
                Bounds::Box(out)
            }
            Bounds::Polytope(p) => {
                // A plane (n, d) moves with the inverse transpose of the full 4×4.
                let inv_t = match t.inverse() {
                    Ok(inv) => inv.matrix().transpose(),
                    Err(_) => return Bounds::Polytope(p.clone()),
                };
                let planes = p
                    .planes
                    .iter()
                    .map(|pl| {
                        let q = inv_t * *pl;
                        let len = q.truncate().length();
                        if len > 0.0 { q / len } else { q }
                    })
                    .collect();
                Bounds::Polytope(BoundingPolytope { planes })
            }
        }
    }

    /// `intersect(Point3d)`: true when the point lies inside the bounds.
    pub fn contains_point(&self, p: Point3d) -> bool {
        match self {
            Bounds::Sphere(s) => !s.is_empty() && (p - s.center).length() <= s.radius,
            Bounds::Box(b) => !b.is_empty() && p.cmpge(b.lower).all() && p.cmple(b.upper).all(),
            Bounds::Polytope(poly) => poly.planes.iter().all(|pl| poly.signed(pl, p) <= 0.0),
        }
    }

    /// `intersect(Bounds)`: true when the two regions share a point. `None` (Java's null)
    /// intersects nothing. Tests with a polytope are conservative (they may report an
    /// intersection when a corner region of the polytope just misses), as Java 3D's are.
    pub fn intersect(&self, other: &Bounds) -> bool {
        if self.is_empty() || other.is_empty() {
            return false;
        }
        use Bounds::*;
        match (self, other) {
            (Sphere(a), Sphere(b)) => {
                let d = (a.center - b.center).length();
                // "bounds MAX" (radius f64::MAX) reaches everything; adding two such radii
                // would overflow, so it is tested first.
                is_unbounded(a.radius) || is_unbounded(b.radius) || d <= a.radius + b.radius
            }
            (Sphere(s), Box(b)) | (Box(b), Sphere(s)) => sphere_box(s, b),
            (Box(a), Box(b)) => a.lower.cmple(b.upper).all() && b.lower.cmple(a.upper).all(),
            (Polytope(p), Sphere(s)) | (Sphere(s), Polytope(p)) => {
                p.planes.iter().all(|pl| p.signed(pl, s.center) <= s.radius)
            }
            (Polytope(p), Box(b)) | (Box(b), Polytope(p)) => p
                .planes
                .iter()
                .all(|pl| b.corners().iter().any(|&c| p.signed(pl, c) <= 0.0)),
            // Two polytopes: conservatively report an intersection, as Java 3D's own test may.
            (Polytope(_), Polytope(_)) => true,
        }
    }

    /// The region as an axis-aligned box (infinite for a polytope whose box is unknown).
    pub fn bounding_box(&self) -> BoundingBox {
        match self {
            Bounds::Sphere(s) => {
                if s.is_empty() {
                    BoundingBox::empty()
                } else {
                    BoundingBox::new(
                        s.center - DVec3::splat(s.radius),
                        s.center + DVec3::splat(s.radius),
                    )
                }
            }
            Bounds::Box(b) => *b,
            Bounds::Polytope(_) => BoundingBox::new(
                Point3d::splat(f64::NEG_INFINITY),
                Point3d::splat(f64::INFINITY),
            ),
        }
    }
}

fn is_unbounded(radius: f64) -> bool {
    radius >= f64::MAX / 2.0
}

fn sphere_box(s: &BoundingSphere, b: &BoundingBox) -> bool {
    if is_unbounded(s.radius) {
        return true;
    }
    let closest = s.center.clamp(b.lower, b.upper);
    (closest - s.center).length_squared() <= s.radius * s.radius
}
