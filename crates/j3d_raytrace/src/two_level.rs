//! The two-level hierarchy of a scene, so that an animation does not rebuild what did not
//! change: one [`Bvh`] per shape (the bottom level) and one tree over the shapes' boxes (the
//! top level, rebuilt every frame: it has one item per shape).
//!
//! A shape's tree is **built** once per geometry, from its triangles in object coordinates,
//! and kept in a [`BvhCache`] from frame to frame while the geometry is the same (Java 3D
//! geometry keeps its triangle mesh until it is changed, so the mesh's identity says so).
//! Every frame the tree is **refitted** to the shape's triangles in eye coordinates: the
//! same tree, its boxes recomputed bottom-up, linear in the triangles. A frame where a
//! TransformGroup turns a shape, or the camera moves, rebuilds nothing; a frame where a
//! geometry changes builds that shape's tree only. A fresh scene builds every tree the same
//! way (from object coordinates, then refitted), so the picture does not depend on the
//! cache.

use crate::bvh::{BuildRef, Bvh, Tree};
use crate::ray::{Hit, Ray};
use crate::triangle::TriangleEdges;
use glam::Vec3;
use j3d_core::TriangleMesh;
use std::sync::Arc;

/// The shapes' trees (object coordinates) from one frame to the next, by geometry.
#[derive(Default)]
pub struct BvhCache {
    entries: Vec<(Arc<TriangleMesh>, Arc<Bvh>)>,
}

impl BvhCache {
    /// The object-space tree of `mesh`: the cached one, or a new one (`true`: built now).
    pub(crate) fn tree_of(
        &self,
        mesh: &Arc<TriangleMesh>,
        object: impl FnOnce() -> Vec<TriangleEdges>,
    ) -> (Arc<Bvh>, bool) {
        match self.entries.iter().find(|(m, _)| Arc::ptr_eq(m, mesh)) {
            Some((_, bvh)) => (bvh.clone(), false),
            None => (Arc::new(Bvh::build(&object())), true),
        }
    }

    /// Keeps exactly the trees of this frame's geometries.
    pub(crate) fn keep(&mut self, used: Vec<(Arc<TriangleMesh>, Arc<Bvh>)>) {
        self.entries = used;
        self.entries.dedup_by(|a, b| Arc::ptr_eq(&a.0, &b.0));
    }
}

/// One shape's tree in eye coordinates, and the number of its first triangle in the scene.
pub(crate) struct Instance {
    /// The tree refitted to the shape's triangles in eye coordinates.
    pub bvh: Bvh,
    /// Added to the tree's triangle numbers to give the scene's.
    pub first: u32,
}

/// The top level over the instances.
#[derive(Default)]
pub(crate) struct TwoLevel {
    top: Tree,
    instances: Vec<Instance>,
}

impl TwoLevel {
    /// The top level over `instances` (those with no triangle are left out).
    pub fn new(instances: Vec<Instance>) -> TwoLevel {
        let refs = instances
            .iter()
            .enumerate()
            .filter_map(|(k, i)| {
                let (min, max) = i.bvh.bounds()?;
                Some(BuildRef::new(k as u32, min, max))
            })
            .collect();
        TwoLevel {
            top: Tree::build(refs),
            instances,
        }
    }

    /// Triangles in the bottom-level trees.
    pub fn triangle_count(&self) -> usize {
        self.instances.iter().map(|i| i.bvh.triangle_count()).sum()
    }

    /// The closest hit of `ray` that `accept(triangle, front)` lets through.
    pub fn closest(&self, ray: &Ray, accept: impl Fn(u32, bool) -> bool) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let ids = self.top.ids();
        self.top.walk(
            ray,
            |first, count, t_max| {
                for &k in &ids[first..first + count] {
                    let i = &self.instances[k as usize];
                    if let Some(mut hit) = i
                        .bvh
                        .closest_before(ray, *t_max, |id, front| accept(i.first + id, front))
                    {
                        hit.triangle += i.first;
                        *t_max = hit.t;
                        best = Some(hit);
                    }
                }
                false
            },
            &mut ray.t_max.clone(),
        );
        best
    }

    /// Whether anything lies on `ray` within its range.
    pub fn occluded(&self, ray: &Ray) -> bool {
        let mut found = false;
        let ids = self.top.ids();
        self.top.walk(
            ray,
            |first, count, _| {
                found = ids[first..first + count]
                    .iter()
                    .any(|&k| self.instances[k as usize].bvh.occluded(ray));
                found
            },
            &mut ray.t_max.clone(),
        );
        found
    }
}

/// The triangles with corners `positions[i]` for the corner indices of `triangles` (a
/// corner out of range is NaN: never hit).
pub(crate) fn triangles_of(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<TriangleEdges> {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| positions.get(i as usize).copied().unwrap_or(Vec3::NAN));
            TriangleEdges::new(a, b, c)
        })
        .collect()
}
