//! The solution drawn: radiosity per vertex, interpolated by the rasterizer as Gouraud
//! colours with lighting off, so the solved scene is an ordinary snapshot seen from any view.
//!
//! A vertex's radiosity is the area-weighted mean of the elements of the same shape that
//! meet at it and face the same way (normals within 30°): a crease (the corner of a box)
//! keeps a value for each side.

use crate::patches::PatchMesh;
use glam::Vec3;
use j3d_core::{PolygonAttributes, ShadeModel, TriangleMesh};
use j3d_render::{ShapeSnapshot, Snapshot};
use std::collections::HashMap;
use std::sync::Arc;

/// Normals closer than this (cos 30°) are one side of a surface.
const SAME_SIDE: f32 = 0.866;

/// The radiosity at each element's three corners, from the element values `b`.
pub fn vertex_radiosity(mesh: &PatchMesh, b: &[Vec3]) -> Vec<[Vec3; 3]> {
    let mut out = vec![[Vec3::ZERO; 3]; mesh.elements.len()];
    for surface in &mesh.surfaces {
        let range = surface.elements.start as usize..surface.elements.end as usize;
        let mut at: HashMap<[u32; 3], Vec<usize>> = HashMap::new();
        for j in range.clone() {
            for v in mesh.elements[j].vertices {
                at.entry(v.to_array().map(f32::to_bits))
                    .or_default()
                    .push(j);
            }
        }
        for j in range {
            let e = &mesh.elements[j];
            for (k, v) in e.vertices.iter().enumerate() {
                let (mut sum, mut area) = (Vec3::ZERO, 0.0);
                for &o in &at[&v.to_array().map(f32::to_bits)] {
                    let other = &mesh.elements[o];
                    if other.normal.dot(e.normal) >= SAME_SIDE {
                        sum += b[o] * other.area;
                        area += other.area;
                    }
                }
                out[j][k] = if area > 0.0 { sum / area } else { b[j] };
            }
        }
    }
    out
}

/// Each lit shape's elements as a world-space mesh in the vertex radiosities of `b` (times
/// `exposure`, clamped to [0, 1]): for each lit surface of `mesh`, its snapshot shape index
/// and the mesh, one triangle per element in element order.
pub fn radiosity_meshes(
    mesh: &PatchMesh,
    b: &[Vec3],
    exposure: f32,
) -> Vec<(usize, Arc<TriangleMesh>)> {
    let corners = vertex_radiosity(mesh, b);
    mesh.surfaces
        .iter()
        .filter(|s| s.lit)
        .map(|surface| {
            let mut m = TriangleMesh::default();
            let range = surface.elements.start as usize..surface.elements.end as usize;
            for (e, c) in mesh.elements[range.clone()].iter().zip(&corners[range]) {
                let base_index = m.positions.len() as u32;
                m.positions.extend(e.vertices);
                m.colors
                    .extend(c.map(|c| (c * exposure).clamp(Vec3::ZERO, Vec3::ONE).extend(1.0)));
                m.triangles
                    .push([base_index, base_index + 1, base_index + 2]);
            }
            (surface.shape, Arc::new(m))
        })
        .collect()
}

/// `base` with the shapes named in `meshes` ([`radiosity_meshes`]) replaced by their
/// meshes, drawn unlit with Gouraud interpolation and the shape's own face culling.
pub fn with_radiosity_meshes(
    mut base: Snapshot,
    meshes: &[(usize, Arc<TriangleMesh>)],
) -> Snapshot {
    for (index, m) in meshes {
        let Some(old) = base.shapes.get(*index) else {
            continue;
        };
        let mut shape = ShapeSnapshot::unlit(
            old.node.clone(),
            m.clone(),
            &base.camera,
            ShadeModel::Gouraud,
            PolygonAttributes::CULL_BACK,
        );
        shape.appearance.cull = old.appearance.cull;
        shape.appearance.transparency = old.appearance.transparency;
        shape.appearance.alpha = old.appearance.alpha;
        base.shapes[*index] = shape;
    }
    base
}

/// `base` with every lit shape that was meshed into `mesh` replaced by its elements, drawn
/// unlit in the vertex radiosities of `b` (times `exposure`, clamped to [0, 1]) with Gouraud
/// interpolation and the shape's own face culling. Shapes without lighting stay as they were.
pub fn radiosity_snapshot(base: Snapshot, mesh: &PatchMesh, b: &[Vec3], exposure: f32) -> Snapshot {
    with_radiosity_meshes(base, &radiosity_meshes(mesh, b, exposure))
}
