//! The bounding volume hierarchy: a binary tree of axis-aligned boxes over the scene's
//! triangles, built top-down with the surface area heuristic (SAH). A split of a node with
//! box `B` into children `L`, `R` is judged by its expected cost,
//!
//! ```text
//! C = C_trav + (A(L)/A(B))·N_L·C_tri + (A(R)/A(B))·N_R·C_tri,
//! ```
//!
//! since a random ray that meets `B` meets a convex child with probability area(child) /
//! area(B). The candidates are 16 equal bins of the triangle centroids along each axis
//! ("binned SAH", Wald 2007); a node whose best split costs more than testing its
//! triangles directly stays a leaf. Traversal visits the nearer child first and skips
//! boxes farther than the closest hit so far; shadow rays stop at the first hit.

use crate::ray::{Hit, Ray};
use crate::triangle::TriangleEdges;
use arrayvec::ArrayVec;
use glam::Vec3;

/// Bins per axis for the SAH candidates.
const BINS: usize = 16;
/// Cost of visiting a node, in units of one triangle test.
const TRAVERSAL_COST: f32 = 1.0;
/// The most triangles a leaf keeps even when splitting looks worse.
const MAX_LEAF: usize = 8;
/// Depth limit of the tree (traversal stack size); a node this deep becomes a leaf.
const MAX_DEPTH: usize = 60;

/// An axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Aabb {
    min: Vec3,
    max: Vec3,
}

impl Aabb {
    const EMPTY: Aabb = Aabb {
        min: Vec3::INFINITY,
        max: Vec3::NEG_INFINITY,
    };

    fn grow(&mut self, p: Vec3) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }

    fn merge(&mut self, b: &Aabb) {
        self.min = self.min.min(b.min);
        self.max = self.max.max(b.max);
    }

    /// Half the surface area (the factor 2 cancels in every ratio).
    fn half_area(&self) -> f32 {
        let d = (self.max - self.min).max(Vec3::ZERO);
        d.x * d.y + d.y * d.z + d.z * d.x
    }
}

/// A node: a box and either two children (at `first`, `first + 1`) or `count` triangles
/// from `first` on.
#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    first: u32,
    count: u32,
}

/// The tree of boxes over numbered items: its nodes, and the items' numbers in leaf order.
#[derive(Clone, Debug, Default)]
pub(crate) struct Tree {
    nodes: Vec<Node>,
    /// For each place in leaf order, the number of the item there.
    ids: Vec<u32>,
}

/// An item while building: its box and centroid.
#[derive(Clone, Copy)]
pub(crate) struct BuildRef {
    bounds: Aabb,
    centroid: Vec3,
    id: u32,
}

impl BuildRef {
    /// Item `id` with box `(min, max)`.
    pub(crate) fn new(id: u32, min: Vec3, max: Vec3) -> BuildRef {
        BuildRef {
            bounds: Aabb { min, max },
            centroid: (min + max) * 0.5,
            id,
        }
    }
}

impl Tree {
    /// The tree over `refs`, built top-down with the binned SAH.
    pub(crate) fn build(mut refs: Vec<BuildRef>) -> Tree {
        let mut tree = Tree::default();
        if refs.is_empty() {
            return tree;
        }
        tree.nodes.push(Node {
            bounds: Aabb::EMPTY,
            first: 0,
            count: 0,
        });
        tree.split(0, &mut refs, 0, 0);
        tree.ids = refs.iter().map(|r| r.id).collect();
        tree
    }

    /// The items' numbers in leaf order.
    pub(crate) fn ids(&self) -> &[u32] {
        &self.ids
    }

    /// The box around everything, if the tree is not empty.
    pub(crate) fn bounds(&self) -> Option<(Vec3, Vec3)> {
        self.nodes.first().map(|n| (n.bounds.min, n.bounds.max))
    }

    /// The boxes recomputed bottom-up for items that moved: `bounds(i)` is the new box of
    /// the item at place `i` in leaf order (children always follow their parent in
    /// `nodes`, so one backward pass sees every child before its parent).
    fn refit(&mut self, bounds: impl Fn(usize) -> Aabb) {
        for k in (0..self.nodes.len()).rev() {
            let n = self.nodes[k];
            let mut b = Aabb::EMPTY;
            if n.count > 0 {
                for i in n.first..n.first + n.count {
                    b.merge(&bounds(i as usize));
                }
            } else {
                b = self.nodes[n.first as usize].bounds;
                b.merge(&self.nodes[n.first as usize + 1].bounds);
            }
            self.nodes[k].bounds = b;
        }
    }

    /// Makes node `n` over `refs` (which start at `offset` in the final order).
    fn split(&mut self, n: usize, refs: &mut [BuildRef], offset: usize, depth: usize) {
        let mut bounds = Aabb::EMPTY;
        let mut centroids = Aabb::EMPTY;
        for r in refs.iter() {
            bounds.merge(&r.bounds);
            centroids.grow(r.centroid);
        }
        self.nodes[n] = Node {
            bounds,
            first: offset as u32,
            count: refs.len() as u32,
        };
        if refs.len() <= 1 || depth >= MAX_DEPTH {
            return;
        }
        let Some((axis, cut, cost)) = best_split(refs, &centroids) else {
            return;
        };
        let leaf_cost = refs.len() as f32;
        if cost >= leaf_cost && refs.len() <= MAX_LEAF {
            return;
        }
        let (lo, extent) = (
            centroids.min[axis],
            centroids.max[axis] - centroids.min[axis],
        );
        let bin = |c: Vec3| (((c[axis] - lo) / extent * BINS as f32) as usize).min(BINS - 1);
        let mid = partition(refs, |r| bin(r.centroid) < cut);
        if mid == 0 || mid == refs.len() {
            return;
        }
        let left = self.nodes.len();
        let placeholder = Node {
            bounds: Aabb::EMPTY,
            first: 0,
            count: 0,
        };
        self.nodes.extend([placeholder, placeholder]);
        self.nodes[n].first = left as u32;
        self.nodes[n].count = 0;
        let (l, r) = refs.split_at_mut(mid);
        self.split(left, l, offset, depth + 1);
        self.split(left + 1, r, offset + mid, depth + 1);
    }

    /// Visits the leaves `ray` may meet, nearer child first, calling `leaf(first, count,
    /// t_max)` for the places `first..first + count` of each; `leaf` may shrink `t_max` and
    /// returns true to stop.
    pub(crate) fn walk(
        &self,
        ray: &Ray,
        mut leaf: impl FnMut(usize, usize, &mut f32) -> bool,
        t_max: &mut f32,
    ) {
        if self.nodes.is_empty() {
            return;
        }
        let inv = ray.dir.recip();
        // The nodes still to visit with the parameter where the ray enters their box: one
        // farther than the closest hit found meanwhile is skipped when it comes off the stack.
        // At most one per level of the tree (an ArrayVec: no heap, and not zeroed per ray).
        let mut stack = ArrayVec::<(u32, f32), { MAX_DEPTH + 2 }>::new();
        let mut node = 0usize;
        loop {
            let n = self.nodes[node];
            if n.count > 0 {
                if leaf(n.first as usize, n.count as usize, t_max) {
                    return;
                }
            } else {
                let (a, b) = (n.first as usize, n.first as usize + 1);
                let ta = slab(&self.nodes[a].bounds, ray, inv, *t_max);
                let tb = slab(&self.nodes[b].bounds, ray, inv, *t_max);
                match (ta, tb) {
                    (Some(ta), Some(tb)) => {
                        let ((near, _), (far, t_far)) = if ta <= tb {
                            ((a, ta), (b, tb))
                        } else {
                            ((b, tb), (a, ta))
                        };
                        stack.push((far as u32, t_far));
                        node = near;
                        continue;
                    }
                    (Some(_), None) => {
                        node = a;
                        continue;
                    }
                    (None, Some(_)) => {
                        node = b;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            loop {
                let Some((next, t_enter)) = stack.pop() else {
                    return;
                };
                if t_enter <= *t_max {
                    node = next as usize;
                    break;
                }
            }
        }
    }
}

/// The box of a triangle.
fn triangle_bounds(t: &TriangleEdges) -> Aabb {
    let mut b = Aabb::EMPTY;
    for p in [t.v0, t.v0 + t.e1, t.v0 + t.e2] {
        b.grow(p);
    }
    b
}

/// The hierarchy over a list of triangles (which it keeps, in leaf order).
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    tree: Tree,
    /// The triangles in leaf order.
    triangles: Vec<TriangleEdges>,
}

impl Bvh {
    /// Builds the hierarchy over `triangles`. Triangles with a corner that is not finite, or
    /// without area, are left out: no ray could hit them anyway (see [`crate::triangle`]).
    pub fn build(triangles: &[TriangleEdges]) -> Bvh {
        let refs: Vec<BuildRef> = triangles
            .iter()
            .enumerate()
            .filter(|(_, t)| {
                let finite = t.v0.is_finite() && t.e1.is_finite() && t.e2.is_finite();
                finite && t.e1.cross(t.e2) != Vec3::ZERO
            })
            .map(|(i, t)| {
                let b = triangle_bounds(t);
                BuildRef::new(i as u32, b.min, b.max)
            })
            .collect();
        let tree = Tree::build(refs);
        let triangles = tree.ids.iter().map(|&i| triangles[i as usize]).collect();
        Bvh { tree, triangles }
    }

    /// The same hierarchy over the same triangles after they moved: `triangles` are their
    /// new places (in the order [`Bvh::build`] was given them), the boxes are recomputed
    /// bottom-up and the tree keeps its shape (a refit, linear in the triangles, instead of
    /// a new build). A triangle left out of the build stays out.
    pub fn refit(&self, triangles: &[TriangleEdges]) -> Bvh {
        let moved: Vec<TriangleEdges> = self
            .tree
            .ids
            .iter()
            .map(|&i| triangles[i as usize])
            .collect();
        let mut tree = self.tree.clone();
        tree.refit(|i| triangle_bounds(&moved[i]));
        Bvh {
            tree,
            triangles: moved,
        }
    }

    /// The box around every triangle, if there is one.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        self.tree.bounds()
    }

    /// Number of triangles in the hierarchy.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.tree.nodes.len()
    }

    /// The closest hit of `ray` on a triangle that `accept(id, front)` lets through (a
    /// culled face is not hit), if any.
    pub fn closest(&self, ray: &Ray, accept: impl Fn(u32, bool) -> bool) -> Option<Hit> {
        self.closest_before(ray, ray.t_max, accept)
    }

    /// [`Bvh::closest`] among the hits nearer than `t_max`.
    pub fn closest_before(
        &self,
        ray: &Ray,
        mut t_max: f32,
        accept: impl Fn(u32, bool) -> bool,
    ) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let ids = &self.tree.ids;
        self.tree.walk(
            ray,
            |first, count, t_max_now| {
                let places = first..first + count;
                for (tri, &id) in self.triangles[places.clone()].iter().zip(&ids[places]) {
                    if let Some((t, u, v, front)) = tri.intersect(ray, *t_max_now)
                        && accept(id, front)
                    {
                        *t_max_now = t;
                        best = Some(Hit {
                            t,
                            u,
                            v,
                            triangle: id,
                        });
                    }
                }
                false
            },
            &mut t_max,
        );
        best
    }

    /// Whether anything lies on `ray` within its range (a shadow ray's question).
    pub fn occluded(&self, ray: &Ray) -> bool {
        let mut t_max = ray.t_max;
        let mut found = false;
        self.tree.walk(
            ray,
            |first, count, t_max_now| {
                found = (first..first + count)
                    .any(|i| self.triangles[i].intersect(ray, *t_max_now).is_some());
                found
            },
            &mut t_max,
        );
        found
    }
}

/// The entry parameter of `ray` into box `b` within `(t_min, t_max)`, if it meets it (the
/// slab test: the intersection of the three intervals between parallel planes).
#[inline]
fn slab(b: &Aabb, ray: &Ray, inv: Vec3, t_max: f32) -> Option<f32> {
    let t0 = (b.min - ray.origin) * inv;
    let t1 = (b.max - ray.origin) * inv;
    // min/max ignore a NaN (0·∞ where the ray runs inside a slab's plane).
    let near = t0.min(t1).max_element().max(ray.t_min);
    let far = t0.max(t1).min_element().min(t_max);
    (near <= far).then_some(near)
}

/// The best binned SAH split of `refs`: (axis, first bin of the right side, cost in units
/// of one triangle test), or `None` when all centroids coincide.
fn best_split(refs: &[BuildRef], centroids: &Aabb) -> Option<(usize, usize, f32)> {
    let mut best: Option<(usize, usize, f32)> = None;
    let parent_area = {
        let mut b = Aabb::EMPTY;
        for r in refs {
            b.merge(&r.bounds);
        }
        b.half_area()
    };
    for axis in 0..3 {
        let (lo, hi) = (centroids.min[axis], centroids.max[axis]);
        let extent = hi - lo;
        // Skips a flat axis (and a NaN extent, which never compares greater).
        if extent.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            continue;
        }
        let mut boxes = [Aabb::EMPTY; BINS];
        let mut counts = [0usize; BINS];
        for r in refs {
            let i = (((r.centroid[axis] - lo) / extent * BINS as f32) as usize).min(BINS - 1);
            boxes[i].merge(&r.bounds);
            counts[i] += 1;
        }
        // Sweep from the right: the area and count of bins cut.. on the right side.
        let mut right_area = [0.0f32; BINS];
        let mut right_count = [0usize; BINS];
        let (mut acc, mut n) = (Aabb::EMPTY, 0);
        for i in (1..BINS).rev() {
            acc.merge(&boxes[i]);
            n += counts[i];
            right_area[i] = acc.half_area();
            right_count[i] = n;
        }
        let (mut acc, mut n) = (Aabb::EMPTY, 0);
        for cut in 1..BINS {
            acc.merge(&boxes[cut - 1]);
            n += counts[cut - 1];
            if n == 0 || right_count[cut] == 0 {
                continue;
            }
            let cost = TRAVERSAL_COST
                + (acc.half_area() * n as f32 + right_area[cut] * right_count[cut] as f32)
                    / parent_area.max(f32::MIN_POSITIVE);
            if best.is_none_or(|b| cost < b.2) {
                best = Some((axis, cut, cost));
            }
        }
    }
    best
}

/// Moves the elements for which `left` holds to the front; returns how many there are.
fn partition<T>(v: &mut [T], left: impl Fn(&T) -> bool) -> usize {
    let mut mid = 0;
    for i in 0..v.len() {
        if left(&v[i]) {
            v.swap(i, mid);
            mid += 1;
        }
    }
    mid
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 500 rays down onto the square [x0, x0 + 4] × [0, 4]: the tree's closest hit and
    /// occlusion equal those of testing every triangle.
    fn assert_agrees_with_brute_force(bvh: &Bvh, tris: &[TriangleEdges], x0: f32) {
        assert_eq!(bvh.triangle_count(), tris.len());
        for k in 0..500 {
            let x = (k as f32 * 0.618_034).fract() * 4.0 + x0;
            let y = (k as f32 * 0.414_213_5).fract() * 4.0;
            let ray = Ray::new(
                Vec3::new(x, y, 1.0),
                Vec3::new(0.01, -0.02, -1.0),
                0.0,
                10.0,
            );
            let brute = tris
                .iter()
                .enumerate()
                .filter_map(|(i, t)| t.intersect(&ray, ray.t_max).map(|h| (h.0, i as u32)))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let got = bvh.closest(&ray, |_, _| true).map(|h| (h.t, h.triangle));
            assert_eq!(got, brute, "ray {k}");
            assert_eq!(bvh.occluded(&ray), brute.is_some());
        }
    }

    /// A grid of small triangles in the plane z = 0, with a brute-force check of every ray.
    #[test]
    fn closest_hit_equals_brute_force() {
        let mut tris = Vec::new();
        for i in 0..40 {
            for j in 0..40 {
                let p = Vec3::new(
                    i as f32 * 0.1,
                    j as f32 * 0.1,
                    ((i * 7 + j * 3) % 5) as f32 * 0.01,
                );
                tris.push(TriangleEdges::new(
                    p,
                    p + Vec3::X * 0.09,
                    p + Vec3::Y * 0.09,
                ));
            }
        }
        let bvh = Bvh::build(&tris);
        assert_agrees_with_brute_force(&bvh, &tris, 0.0);
    }

    /// A tree built over the grid and refitted after the grid turned and moved finds what
    /// brute force finds on the moved grid.
    #[test]
    fn a_refitted_tree_finds_what_brute_force_finds() {
        let mut tris = Vec::new();
        for i in 0..30 {
            for j in 0..30 {
                let p = Vec3::new(i as f32 * 0.1, j as f32 * 0.1, ((i + j) % 3) as f32 * 0.02);
                tris.push(TriangleEdges::new(
                    p,
                    p + Vec3::X * 0.09,
                    p + Vec3::Y * 0.09,
                ));
            }
        }
        let turn = glam::Mat4::from_rotation_z(0.7) * glam::Mat4::from_translation(Vec3::ONE);
        let moved: Vec<TriangleEdges> = tris
            .iter()
            .map(|t| {
                let [a, b, c] = [t.v0, t.v0 + t.e1, t.v0 + t.e2].map(|p| turn.transform_point3(p));
                TriangleEdges::new(a, b, c)
            })
            .collect();
        let bvh = Bvh::build(&tris).refit(&moved);
        assert_agrees_with_brute_force(&bvh, &moved, -1.0);
    }

    #[test]
    fn degenerate_and_non_finite_triangles_are_left_out() {
        let tris = [
            TriangleEdges::new(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO),
            TriangleEdges::new(Vec3::ZERO, Vec3::X, Vec3::X * 2.0),
            TriangleEdges::new(Vec3::NAN, Vec3::X, Vec3::Y),
            TriangleEdges::new(Vec3::ZERO, Vec3::X, Vec3::Y),
        ];
        let bvh = Bvh::build(&tris);
        assert_eq!(bvh.triangle_count(), 1);
        let ray = Ray::new(Vec3::new(0.2, 0.2, 1.0), -Vec3::Z, 0.0, 10.0);
        assert_eq!(bvh.closest(&ray, |_, _| true).map(|h| h.triangle), Some(3));
    }
}
