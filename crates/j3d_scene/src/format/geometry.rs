//! The geometry arrays of a `Shape3D`.

use super::Triple;
use serde::Deserialize;

/// The geometry arrays, with their per-vertex data (their format follows from which lists
/// are given).
#[derive(Debug, Deserialize)]
#[serde(rename = "geometry")]
pub enum GeometryDesc {
    /// `TriangleArray`.
    TriangleArray(VertexData),
    /// `QuadArray`.
    QuadArray(VertexData),
    /// `LineArray`.
    LineArray(VertexData),
    /// `PointArray`.
    PointArray(VertexData),
}

/// The vertex lists of a geometry array.
#[derive(Debug, Deserialize)]
#[serde(rename = "vertex lists", deny_unknown_fields)]
pub struct VertexData {
    /// Positions.
    pub coordinates: Vec<Triple>,
    /// Normals (makes the shape lightable).
    #[serde(default)]
    pub normals: Vec<Triple>,
    /// Colours (COLOR_3).
    #[serde(default)]
    pub colors: Vec<Triple>,
    /// Texture coordinates (TEXTURE_COORDINATE_2).
    #[serde(default)]
    pub texture_coordinates: Vec<(f32, f32)>,
}
