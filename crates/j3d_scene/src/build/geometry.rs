//! The geometry arrays.

use super::{Built, invalid, v3};
use crate::format::{GeometryDesc, VertexData};
use glam::{Vec2, Vec3};
use j3d_core::{GeometryArray, LineArray, PointArray, QuadArray, Result, TriangleArray};

/// `new TriangleArray(vertexCount, vertexFormat)` and its siblings.
type ArrayConstructor = fn(i32, i32) -> Result<GeometryArray>;

/// The array of a geometry entry, its format following from the lists it gives.
pub(super) fn geometry(d: &GeometryDesc) -> Built<GeometryArray> {
    let (data, make): (&VertexData, ArrayConstructor) = match d {
        GeometryDesc::TriangleArray(v) => (v, TriangleArray::new),
        GeometryDesc::QuadArray(v) => (v, QuadArray::new),
        GeometryDesc::LineArray(v) => (v, LineArray::new),
        GeometryDesc::PointArray(v) => (v, PointArray::new),
    };
    let n = data.coordinates.len();
    for (what, len) in [
        ("normals", data.normals.len()),
        ("colors", data.colors.len()),
        ("texture_coordinates", data.texture_coordinates.len()),
    ] {
        if len != 0 && len != n {
            return Err(invalid(
                what,
                format!("{n} coordinates but {len} {what}: give one per vertex or none"),
            ));
        }
    }
    let mut format = GeometryArray::COORDINATES;
    if !data.normals.is_empty() {
        format |= GeometryArray::NORMALS;
    }
    if !data.colors.is_empty() {
        format |= GeometryArray::COLOR_3;
    }
    if !data.texture_coordinates.is_empty() {
        format |= GeometryArray::TEXTURE_COORDINATE_2;
    }
    let count = i32::try_from(n)
        .map_err(|_| invalid("coordinates", format!("{n} vertices are too many")))?;
    let g = make(count, format)?;
    let pts: Vec<Vec3> = data.coordinates.iter().map(|&t| v3(t)).collect();
    g.set_coordinates(0, &pts)?;
    if !data.normals.is_empty() {
        let ns: Vec<Vec3> = data.normals.iter().map(|&t| v3(t)).collect();
        g.set_normals(0, &ns)?;
    }
    if !data.colors.is_empty() {
        let cs: Vec<Vec3> = data.colors.iter().map(|&t| v3(t)).collect();
        g.set_colors3(0, &cs)?;
    }
    if !data.texture_coordinates.is_empty() {
        let ts: Vec<Vec2> = data
            .texture_coordinates
            .iter()
            .map(|&(s, t)| Vec2::new(s, t))
            .collect();
        g.set_texture_coordinates(0, &ts)?;
    }
    Ok(g)
}
