//! The `GeometryArray` family: TriangleArray, QuadArray, TriangleStripArray,
//! TriangleFanArray, the indexed arrays, LineArray and PointArray.
//!
//! All of them are one handle type, [`GeometryArray`], made by the constructor of the Java
//! class (`TriangleArray::new(vertex_count, format)`). [`GeometryArray::to_mesh`] turns any of
//! them into the flat list of triangles, in the vertex order OpenGL receives with the
//! provoking vertex last, that the renderer consumes:
//! * strips: triangle i is (i, i+1, i+2), with the first two swapped for odd i;
//! * fans: (0, i+1, i+2);
//! * quads: split as Mesa llvmpipe splits them, (v0, v1, v3) and (v1, v2, v3).

use crate::bounds::BoundingBox;
use crate::component::{Component, bits, component_capabilities};
use crate::error::{J3dError, Result};
use crate::texture::MAX_TEXTURE_COORDINATE;
use crate::vecmath::{Color3f, Color4f, Point3f, TexCoord2f, Vector3f};
use std::sync::Arc;

/// What kind of primitive list a geometry array holds.
#[derive(Clone, Debug, PartialEq)]
pub enum GeometryKind {
    /// `PointArray`.
    Points,
    /// `LineArray`: pairs of vertices.
    Lines,
    /// `LineStripArray` with its strip vertex counts.
    LineStrips(Vec<usize>),
    /// `TriangleArray`.
    Triangles,
    /// `QuadArray`.
    Quads,
    /// `TriangleStripArray` with its strip vertex counts.
    TriangleStrips(Vec<usize>),
    /// `TriangleFanArray` with its strip vertex counts.
    TriangleFans(Vec<usize>),
    /// `IndexedTriangleArray`.
    IndexedTriangles,
    /// `IndexedQuadArray`.
    IndexedQuads,
    /// `IndexedTriangleStripArray` with its strip index counts.
    IndexedTriangleStrips(Vec<usize>),
    /// `IndexedLineArray`.
    IndexedLines,
}

impl GeometryKind {
    fn is_indexed(&self) -> bool {
        matches!(
            self,
            GeometryKind::IndexedTriangles
                | GeometryKind::IndexedQuads
                | GeometryKind::IndexedTriangleStrips(_)
                | GeometryKind::IndexedLines
        )
    }
}

/// The vertex data of a geometry array.
#[derive(Clone, Debug, Default)]
pub struct GeometryData {
    pub(crate) kind: Option<GeometryKind>,
    pub(crate) format: i32,
    pub(crate) coords: Vec<Point3f>,
    pub(crate) normals: Vec<Vector3f>,
    pub(crate) colors: Vec<Color4f>,
    pub(crate) texcoords: Vec<TexCoord2f>,
    pub(crate) coord_indices: Vec<u32>,
    pub(crate) normal_indices: Vec<u32>,
    pub(crate) color_indices: Vec<u32>,
    pub(crate) texcoord_indices: Vec<u32>,
    pub(crate) mesh: Option<Arc<TriangleMesh>>,
    /// The vertices (and index entries) it holds, reserved against
    /// [`crate::Budget::live_vertices`] and given back with the last copy of the data.
    pub(crate) reservation: Arc<crate::limits::VertexReservation>,
}

/// Which primitive a [`TriangleMesh`] draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshPrimitive {
    /// Filled triangles.
    Triangles,
    /// Line segments.
    Lines,
    /// Points.
    Points,
}

/// Geometry flattened for rendering: one entry per vertex, primitives as index lists in GL
/// order (for triangles the last index is the flat-shading provoking vertex).
#[derive(Clone, Debug, Default)]
pub struct TriangleMesh {
    /// Vertex positions in local coordinates.
    pub positions: Vec<Point3f>,
    /// Vertex normals (empty when the geometry has none: then it is never lit).
    pub normals: Vec<Vector3f>,
    /// Vertex colours (empty when the geometry has none).
    pub colors: Vec<Color4f>,
    /// Texture coordinates, set 0 (empty when the geometry has none).
    pub texcoords: Vec<TexCoord2f>,
    /// Triangles, as indices into the vertex lists.
    pub triangles: Vec<[u32; 3]>,
    /// Line segments, as indices into the vertex lists.
    pub lines: Vec<[u32; 2]>,
    /// Points, as indices into the vertex lists.
    pub points: Vec<u32>,
}

impl TriangleMesh {
    /// The axis-aligned box around the positions (empty for no vertices).
    pub fn bounds(&self) -> BoundingBox {
        let mut b = BoundingBox::empty();
        for p in &self.positions {
            b.combine_point(p.as_dvec3());
        }
        b
    }
}

/// `javax.media.j3d.GeometryArray` and all its subclasses.
#[derive(Clone)]
pub struct GeometryArray(pub(crate) Component<GeometryData>);
component_capabilities!(GeometryArray);

/// `PointArray`.
pub struct PointArray;
/// `LineArray`.
pub struct LineArray;
/// `LineStripArray`.
pub struct LineStripArray;
/// `TriangleArray`.
pub struct TriangleArray;
/// `QuadArray`.
pub struct QuadArray;
/// `TriangleStripArray`.
pub struct TriangleStripArray;
/// `TriangleFanArray`.
pub struct TriangleFanArray;
/// `IndexedTriangleArray`.
pub struct IndexedTriangleArray;
/// `IndexedQuadArray`.
pub struct IndexedQuadArray;
/// `IndexedTriangleStripArray`.
pub struct IndexedTriangleStripArray;
/// `IndexedLineArray`.
pub struct IndexedLineArray;

fn illegal<T>(msg: String) -> Result<T> {
    Err(J3dError::IllegalArgument(msg))
}

fn strip_counts(vertex_count: usize, counts: &[i32], min: i32, class: &str) -> Result<Vec<usize>> {
    let mut sum = 0usize;
    let mut out = Vec::with_capacity(counts.len());
    for &c in counts {
        if c < min {
            return illegal(format!(
                "{class}: a strip needs at least {min} vertices, got {c}"
            ));
        }
        sum += c as usize;
        out.push(c as usize);
    }
    if sum > vertex_count {
        return illegal(format!(
            "{class}: strip counts add up to {sum}, more than the {vertex_count} vertices"
        ));
    }
    Ok(out)
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl PointArray {
    /// `new PointArray(vertexCount, vertexFormat)`: at least 1 vertex.
    pub fn new(vertex_count: i32, format: i32) -> Result<GeometryArray> {
        if vertex_count < 1 {
            return illegal(format!("PointArray: vertexCount {vertex_count} < 1"));
        }
        GeometryArray::create(GeometryKind::Points, vertex_count as usize, format)
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl LineArray {
    /// `new LineArray(vertexCount, vertexFormat)`: at least 2 and even.
    pub fn new(vertex_count: i32, format: i32) -> Result<GeometryArray> {
        if vertex_count < 2 || vertex_count % 2 != 0 {
            return illegal(format!(
                "LineArray: vertexCount {vertex_count} must be at least 2 and even"
            ));
        }
        GeometryArray::create(GeometryKind::Lines, vertex_count as usize, format)
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl LineStripArray {
    /// `new LineStripArray(vertexCount, vertexFormat, stripVertexCounts)`.
    pub fn new(vertex_count: i32, format: i32, strips: &[i32]) -> Result<GeometryArray> {
        if vertex_count < 2 {
            return illegal(format!("LineStripArray: vertexCount {vertex_count} < 2"));
        }
        let s = strip_counts(vertex_count as usize, strips, 2, "LineStripArray")?;
        GeometryArray::create(GeometryKind::LineStrips(s), vertex_count as usize, format)
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl TriangleArray {
    /// `new TriangleArray(vertexCount, vertexFormat)`: at least 3 and a multiple of 3.
    pub fn new(vertex_count: i32, format: i32) -> Result<GeometryArray> {
        if vertex_count < 3 || vertex_count % 3 != 0 {
            return illegal(format!(
                "TriangleArray: vertexCount {vertex_count} must be at least 3 and a multiple of 3"
            ));
        }
        GeometryArray::create(GeometryKind::Triangles, vertex_count as usize, format)
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl QuadArray {
    /// `new QuadArray(vertexCount, vertexFormat)`: at least 4 and a multiple of 4.
    pub fn new(vertex_count: i32, format: i32) -> Result<GeometryArray> {
        if vertex_count < 4 || vertex_count % 4 != 0 {
            return illegal(format!(
                "QuadArray: vertexCount {vertex_count} must be at least 4 and a multiple of 4"
            ));
        }
        GeometryArray::create(GeometryKind::Quads, vertex_count as usize, format)
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl TriangleStripArray {
    /// `new TriangleStripArray(vertexCount, vertexFormat, stripVertexCounts)`.
    pub fn new(vertex_count: i32, format: i32, strips: &[i32]) -> Result<GeometryArray> {
        if vertex_count < 3 {
            return illegal(format!(
                "TriangleStripArray: vertexCount {vertex_count} < 3"
            ));
        }
        let s = strip_counts(vertex_count as usize, strips, 3, "TriangleStripArray")?;
        GeometryArray::create(
            GeometryKind::TriangleStrips(s),
            vertex_count as usize,
            format,
        )
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl TriangleFanArray {
    /// `new TriangleFanArray(vertexCount, vertexFormat, stripVertexCounts)`.
    pub fn new(vertex_count: i32, format: i32, strips: &[i32]) -> Result<GeometryArray> {
        if vertex_count < 3 {
            return illegal(format!("TriangleFanArray: vertexCount {vertex_count} < 3"));
        }
        let s = strip_counts(vertex_count as usize, strips, 3, "TriangleFanArray")?;
        GeometryArray::create(GeometryKind::TriangleFans(s), vertex_count as usize, format)
    }
}

fn indexed(
    kind: GeometryKind,
    vertex_count: i32,
    format: i32,
    index_count: i32,
    class: &str,
    rule: (i32, i32),
) -> Result<GeometryArray> {
    if vertex_count < 1 {
        return illegal(format!("{class}: vertexCount {vertex_count} < 1"));
    }
    let (min, multiple) = rule;
    if index_count < min || index_count % multiple != 0 {
        return illegal(format!(
            "{class}: indexCount {index_count} must be at least {min} and a multiple of {multiple}"
        ));
    }
    // Each index is a vertex drawn: the four index lists are as big as a geometry.
    let indices = crate::limits::Budget::global().reserve_vertices(
        &format!("{class} of indexCount {index_count}"),
        index_count as u64,
    )?;
    let g = GeometryArray::create(kind, vertex_count as usize, format)?;
    {
        let mut d = g.0.write_unchecked();
        // The vertices' reservation is this new geometry's alone: it takes the indices'.
        let vertices = Arc::try_unwrap(std::mem::take(&mut d.reservation)).unwrap_or_default();
        d.reservation = Arc::new(vertices.join(indices));
        let n = index_count as usize;
        d.coord_indices = vec![0; n];
        d.normal_indices = vec![0; n];
        d.color_indices = vec![0; n];
        d.texcoord_indices = vec![0; n];
    }
    Ok(g)
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl IndexedTriangleArray {
    /// `new IndexedTriangleArray(vertexCount, vertexFormat, indexCount)`.
    pub fn new(vertex_count: i32, format: i32, index_count: i32) -> Result<GeometryArray> {
        indexed(
            GeometryKind::IndexedTriangles,
            vertex_count,
            format,
            index_count,
            "IndexedTriangleArray",
            (3, 3),
        )
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl IndexedQuadArray {
    /// `new IndexedQuadArray(vertexCount, vertexFormat, indexCount)`.
    pub fn new(vertex_count: i32, format: i32, index_count: i32) -> Result<GeometryArray> {
        indexed(
            GeometryKind::IndexedQuads,
            vertex_count,
            format,
            index_count,
            "IndexedQuadArray",
            (4, 4),
        )
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl IndexedLineArray {
    /// `new IndexedLineArray(vertexCount, vertexFormat, indexCount)`.
    pub fn new(vertex_count: i32, format: i32, index_count: i32) -> Result<GeometryArray> {
        indexed(
            GeometryKind::IndexedLines,
            vertex_count,
            format,
            index_count,
            "IndexedLineArray",
            (2, 2),
        )
    }
}

// Each Java subclass is one GeometryArray handle here, so its constructor returns that.
#[allow(clippy::new_ret_no_self)]
impl IndexedTriangleStripArray {
    /// `new IndexedTriangleStripArray(vertexCount, vertexFormat, indexCount, stripIndexCounts)`.
    pub fn new(
        vertex_count: i32,
        format: i32,
        index_count: i32,
        strips: &[i32],
    ) -> Result<GeometryArray> {
        if index_count < 3 {
            return illegal(format!(
                "IndexedTriangleStripArray: indexCount {index_count} < 3"
            ));
        }
        let s = strip_counts(index_count as usize, strips, 3, "IndexedTriangleStripArray")?;
        indexed(
            GeometryKind::IndexedTriangleStrips(s),
            vertex_count,
            format,
            index_count,
            "IndexedTriangleStripArray",
            (3, 1),
        )
    }
}

impl GeometryArray {
    /// Vertex format bit: coordinates (always required).
    pub const COORDINATES: i32 = 0x01;
    /// Vertex format bit: normals.
    pub const NORMALS: i32 = 0x02;
    /// Vertex format bit: RGB colours.
    pub const COLOR_3: i32 = 0x04;
    /// Vertex format bit: RGBA colours.
    pub const COLOR_4: i32 = 0x0C;
    /// Vertex format bit: 2D texture coordinates.
    pub const TEXTURE_COORDINATE_2: i32 = 0x20;
    /// Vertex format bit: indexed arrays use the coordinate indices for every attribute.
    pub const USE_COORD_INDEX_ONLY: i32 = 0x200;
    /// `ALLOW_COORDINATE_READ`.
    pub const ALLOW_COORDINATE_READ: u32 = 0;
    /// `ALLOW_COORDINATE_WRITE`.
    pub const ALLOW_COORDINATE_WRITE: u32 = 1;
    /// `ALLOW_COLOR_WRITE`.
    pub const ALLOW_COLOR_WRITE: u32 = 3;
    /// `ALLOW_NORMAL_WRITE`.
    pub const ALLOW_NORMAL_WRITE: u32 = 5;
    /// `ALLOW_TEXCOORD_WRITE`.
    pub const ALLOW_TEXCOORD_WRITE: u32 = 7;
    /// `ALLOW_COORDINATE_INDEX_WRITE`.
    pub const ALLOW_COORDINATE_INDEX_WRITE: u32 = 10;
    /// `ALLOW_COLOR_INDEX_WRITE`.
    pub const ALLOW_COLOR_INDEX_WRITE: u32 = 12;
    /// `ALLOW_NORMAL_INDEX_WRITE`.
    pub const ALLOW_NORMAL_INDEX_WRITE: u32 = 14;
    /// `ALLOW_TEXCOORD_INDEX_WRITE`.
    pub const ALLOW_TEXCOORD_INDEX_WRITE: u32 = 16;

    fn create(kind: GeometryKind, vertex_count: usize, format: i32) -> Result<Self> {
        if format & Self::COORDINATES == 0 {
            return illegal("GeometryArray: the vertex format must include COORDINATES".into());
        }
        let reservation = crate::limits::Budget::global()
            .reserve_vertices("a GeometryArray", vertex_count as u64)?;
        let mut d = GeometryData {
            format,
            reservation: Arc::new(reservation),
            coords: vec![Point3f::ZERO; vertex_count],
            ..Default::default()
        };
        if format & Self::NORMALS != 0 {
            d.normals = vec![Vector3f::ZERO; vertex_count];
        }
        if format & Self::COLOR_3 != 0 {
            d.colors = vec![Color4f::new(0.0, 0.0, 0.0, 1.0); vertex_count];
        }
        if format & Self::TEXTURE_COORDINATE_2 != 0 {
            d.texcoords = vec![TexCoord2f::ZERO; vertex_count];
        }
        d.kind = Some(kind);
        Ok(Self(Component::new(
            "GeometryArray",
            d,
            bits(&[0, 2, 4, 6, 8, 9, 11, 13, 15, 17, 18]),
        )))
    }

    /// `getVertexCount()`.
    pub fn vertex_count(&self) -> usize {
        self.0.read().coords.len()
    }

    /// The vertices it draws: its index count when it is indexed, else its vertex count
    /// (what a renderer's frame budget counts, [`crate::Budget::frame_vertices`]).
    pub fn drawn_vertex_count(&self) -> usize {
        let d = self.0.read();
        if d.coord_indices.is_empty() {
            d.coords.len()
        } else {
            d.coord_indices.len()
        }
    }

    /// `getVertexFormat()`.
    pub fn vertex_format(&self) -> i32 {
        self.0.read().format
    }

    /// The primitive kind (which Java class this is).
    pub fn kind(&self) -> GeometryKind {
        self.0
            .read()
            .kind
            .clone()
            .unwrap_or(GeometryKind::Triangles)
    }

    fn set_range<T: Copy>(
        &self,
        bit: u32,
        method: &str,
        start: usize,
        values: &[T],
        finite: impl Fn(&T) -> bool,
        field: impl Fn(&mut GeometryData) -> &mut Vec<T>,
    ) -> Result<()> {
        if let Some(bad) = values.iter().position(|v| !finite(v)) {
            return illegal(format!("GeometryArray.{method}: value {bad} is not finite"));
        }
        let mut d = self.0.write_checked(bit, method)?;
        let dst = field(&mut d);
        if dst.is_empty() {
            return illegal(format!(
                "GeometryArray.{method}: the vertex format does not include this attribute"
            ));
        }
        let end = start.checked_add(values.len()).filter(|&e| e <= dst.len());
        let Some(end) = end else {
            return Err(J3dError::IndexOutOfBounds(format!(
                "GeometryArray.{method}: {} values from index {start} do not fit {} vertices",
                values.len(),
                dst.len()
            )));
        };
        dst[start..end].copy_from_slice(values);
        d.mesh = None;
        Ok(())
    }

    /// `setCoordinates(int index, Point3f[] coordinates)`.
    pub fn set_coordinates(&self, start: usize, coords: &[Point3f]) -> Result<()> {
        self.set_range(
            Self::ALLOW_COORDINATE_WRITE,
            "setCoordinates",
            start,
            coords,
            |p| p.is_finite(),
            |d| &mut d.coords,
        )
    }

    /// `setCoordinate(int index, Point3f coordinate)`.
    pub fn set_coordinate(&self, index: usize, p: Point3f) -> Result<()> {
        self.set_coordinates(index, &[p])
    }

    /// `setNormals(int index, Vector3f[] normals)`.
    pub fn set_normals(&self, start: usize, normals: &[Vector3f]) -> Result<()> {
        self.set_range(
            Self::ALLOW_NORMAL_WRITE,
            "setNormals",
            start,
            normals,
            |n| n.is_finite(),
            |d| &mut d.normals,
        )
    }

    /// `setNormal(int index, Vector3f normal)`.
    pub fn set_normal(&self, index: usize, n: Vector3f) -> Result<()> {
        self.set_normals(index, &[n])
    }

    /// `setColors(int index, Color3f[] colors)`: alpha 1.
    pub fn set_colors3(&self, start: usize, colors: &[Color3f]) -> Result<()> {
        let c: Vec<Color4f> = colors.iter().map(|c| c.extend(1.0)).collect();
        self.set_colors(start, &c)
    }

    /// `setColors(int index, Color4f[] colors)`.
    pub fn set_colors(&self, start: usize, colors: &[Color4f]) -> Result<()> {
        self.set_range(
            Self::ALLOW_COLOR_WRITE,
            "setColors",
            start,
            colors,
            |c| c.is_finite(),
            |d| &mut d.colors,
        )
    }

    /// `setTextureCoordinates(int texCoordSet, int index, TexCoord2f[] texCoords)` for set 0:
    /// finite, within ±[`MAX_TEXTURE_COORDINATE`].
    pub fn set_texture_coordinates(&self, start: usize, tc: &[TexCoord2f]) -> Result<()> {
        let too_far = |t: &TexCoord2f| t.abs().max_element() > MAX_TEXTURE_COORDINATE;
        if let Some(bad) = tc.iter().position(|t| t.is_finite() && too_far(t)) {
            return illegal(format!(
                "GeometryArray.setTextureCoordinates: value {bad}, ({:?}, {:?}), is beyond ±{MAX_TEXTURE_COORDINATE} \
                 (2^24), where single precision has no fraction left to address a texel",
                tc[bad].x, tc[bad].y
            ));
        }
        self.set_range(
            Self::ALLOW_TEXCOORD_WRITE,
            "setTextureCoordinates",
            start,
            tc,
            |t| t.is_finite(),
            |d| &mut d.texcoords,
        )
    }

    fn set_indices(
        &self,
        capability: u32,
        method: &str,
        start: usize,
        indices: &[i32],
        field: impl Fn(&mut GeometryData) -> &mut Vec<u32>,
    ) -> Result<()> {
        let vc = self.vertex_count();
        if let Some(bad) = indices.iter().find(|&&i| i < 0 || i as usize >= vc) {
            return Err(J3dError::IndexOutOfBounds(format!(
                "GeometryArray.{method}: index {bad} is outside 0..{vc}"
            )));
        }
        let u: Vec<u32> = indices.iter().map(|&i| i as u32).collect();
        self.set_range(capability, method, start, &u, |_| true, field)
    }

    /// `setCoordinateIndices(int index, int[] coordinateIndices)` (indexed arrays).
    pub fn set_coordinate_indices(&self, start: usize, indices: &[i32]) -> Result<()> {
        self.set_indices(
            Self::ALLOW_COORDINATE_INDEX_WRITE,
            "setCoordinateIndices",
            start,
            indices,
            |d| &mut d.coord_indices,
        )
    }

    /// `setNormalIndices(int index, int[] normalIndices)` (indexed arrays).
    pub fn set_normal_indices(&self, start: usize, indices: &[i32]) -> Result<()> {
        self.set_indices(
            Self::ALLOW_NORMAL_INDEX_WRITE,
            "setNormalIndices",
            start,
            indices,
            |d| &mut d.normal_indices,
        )
    }

    /// `setColorIndices(int index, int[] colorIndices)` (indexed arrays).
    pub fn set_color_indices(&self, start: usize, indices: &[i32]) -> Result<()> {
        self.set_indices(
            Self::ALLOW_COLOR_INDEX_WRITE,
            "setColorIndices",
            start,
            indices,
            |d| &mut d.color_indices,
        )
    }

    /// `setTextureCoordinateIndices(0, int index, int[] indices)` (indexed arrays).
    pub fn set_texture_coordinate_indices(&self, start: usize, indices: &[i32]) -> Result<()> {
        self.set_indices(
            Self::ALLOW_TEXCOORD_INDEX_WRITE,
            "setTextureCoordinateIndices",
            start,
            indices,
            |d| &mut d.texcoord_indices,
        )
    }

    /// The local bounding box of the coordinates.
    pub fn bounds(&self) -> BoundingBox {
        self.to_mesh().bounds()
    }

    /// The geometry as a flat [`TriangleMesh`], cached until the next change.
    pub fn to_mesh(&self) -> Arc<TriangleMesh> {
        if let Some(m) = &self.0.read().mesh {
            return m.clone();
        }
        let mut d = self.0.write_unchecked();
        let m = Arc::new(build_mesh(&d));
        d.mesh = Some(m.clone());
        m
    }

    /// Copies of the raw attribute lists, for tools that rebuild geometry (GeometryInfo).
    pub fn raw(&self) -> RawGeometry {
        let d = self.0.read();
        RawGeometry {
            kind: d.kind.clone().unwrap_or(GeometryKind::Triangles),
            coords: d.coords.clone(),
            normals: d.normals.clone(),
            colors: d.colors.clone(),
            texcoords: d.texcoords.clone(),
            coord_indices: d.coord_indices.clone(),
        }
    }
}

/// A copy of a geometry array's lists, as [`GeometryArray::raw`] returns them.
#[derive(Clone, Debug)]
pub struct RawGeometry {
    /// The primitive kind.
    pub kind: GeometryKind,
    /// Coordinates.
    pub coords: Vec<Point3f>,
    /// Normals (empty if none).
    pub normals: Vec<Vector3f>,
    /// Colours (empty if none).
    pub colors: Vec<Color4f>,
    /// Texture coordinates (empty if none).
    pub texcoords: Vec<TexCoord2f>,
    /// Coordinate indices (indexed arrays only).
    pub coord_indices: Vec<u32>,
}

/// Pushes the triangles of a strip whose vertices are `v[0..n]` (GL order, provoking last).
fn push_strip(out: &mut Vec<[u32; 3]>, v: impl Fn(usize) -> u32, n: usize) {
    for i in 0..n.saturating_sub(2) {
        if i % 2 == 0 {
            out.push([v(i), v(i + 1), v(i + 2)]);
        } else {
            out.push([v(i + 1), v(i), v(i + 2)]);
        }
    }
}

fn push_fan(out: &mut Vec<[u32; 3]>, v: impl Fn(usize) -> u32, n: usize) {
    for i in 0..n.saturating_sub(2) {
        out.push([v(0), v(i + 1), v(i + 2)]);
    }
}

/// Mesa llvmpipe's quad split: (v0, v1, v3), (v1, v2, v3); v3 provokes both.
fn push_quad(out: &mut Vec<[u32; 3]>, q: [u32; 4]) {
    out.push([q[0], q[1], q[3]]);
    out.push([q[1], q[2], q[3]]);
}

fn build_mesh(d: &GeometryData) -> TriangleMesh {
    let kind = d.kind.clone().unwrap_or(GeometryKind::Triangles);
    let mut m = TriangleMesh::default();
    if kind.is_indexed() {
        // Each index position becomes its own vertex unless every attribute uses the same
        // index, in which case the arrays are shared as they are.
        let n = d.coord_indices.len();
        let coord_only = d.format & GeometryArray::USE_COORD_INDEX_ONLY != 0;
        let same = |other: &Vec<u32>| coord_only || other.is_empty() || *other == d.coord_indices;
        let shared = same(&d.normal_indices) || d.normals.is_empty();
        let shared = shared
            && (d.colors.is_empty() || same(&d.color_indices))
            && (d.texcoords.is_empty() || same(&d.texcoord_indices));
        let vertex_of: Vec<u32> = if shared {
            m.positions = d.coords.clone();
            m.normals = d.normals.clone();
            m.colors = d.colors.clone();
            m.texcoords = d.texcoords.clone();
            d.coord_indices.clone()
        } else {
            let pick = |idx: &Vec<u32>, k: usize| if coord_only { d.coord_indices[k] } else { idx[k] } as usize;
            for k in 0..n {
                m.positions.push(d.coords[d.coord_indices[k] as usize]);
                if !d.normals.is_empty() {
                    m.normals.push(d.normals[pick(&d.normal_indices, k)]);
                }
                if !d.colors.is_empty() {
                    m.colors.push(d.colors[pick(&d.color_indices, k)]);
                }
                if !d.texcoords.is_empty() {
                    m.texcoords.push(d.texcoords[pick(&d.texcoord_indices, k)]);
                }
            }
            (0..n as u32).collect()
        };
        let v = |k: usize| vertex_of[k];
        match &kind {
            GeometryKind::IndexedTriangles => {
                for t in 0..n / 3 {
                    m.triangles.push([v(3 * t), v(3 * t + 1), v(3 * t + 2)]);
                }
            }
            GeometryKind::IndexedQuads => {
                for q in 0..n / 4 {
                    push_quad(
                        &mut m.triangles,
                        [v(4 * q), v(4 * q + 1), v(4 * q + 2), v(4 * q + 3)],
                    );
                }
            }
            GeometryKind::IndexedTriangleStrips(strips) => {
                let mut base = 0;
                for &c in strips {
                    push_strip(&mut m.triangles, |i| v(base + i), c);
                    base += c;
                }
            }
            GeometryKind::IndexedLines => {
                for l in 0..n / 2 {
                    m.lines.push([v(2 * l), v(2 * l + 1)]);
                }
            }
            _ => {}
        }
        return m;
    }
    m.positions = d.coords.clone();
    m.normals = d.normals.clone();
    m.colors = d.colors.clone();
    m.texcoords = d.texcoords.clone();
    let n = d.coords.len();
    let id = |i: usize| i as u32;
    match &kind {
        GeometryKind::Points => m.points = (0..n as u32).collect(),
        GeometryKind::Lines => {
            for l in 0..n / 2 {
                m.lines.push([id(2 * l), id(2 * l + 1)]);
            }
        }
        GeometryKind::LineStrips(strips) => {
            let mut base = 0;
            for &c in strips {
                for i in 0..c.saturating_sub(1) {
                    m.lines.push([id(base + i), id(base + i + 1)]);
                }
                base += c;
            }
        }
        GeometryKind::Triangles => {
            for t in 0..n / 3 {
                m.triangles.push([id(3 * t), id(3 * t + 1), id(3 * t + 2)]);
            }
        }
        GeometryKind::Quads => {
            for q in 0..n / 4 {
                push_quad(
                    &mut m.triangles,
                    [id(4 * q), id(4 * q + 1), id(4 * q + 2), id(4 * q + 3)],
                );
            }
        }
        GeometryKind::TriangleStrips(strips) => {
            let mut base = 0;
            for &c in strips {
                push_strip(&mut m.triangles, |i| id(base + i), c);
                base += c;
            }
        }
        GeometryKind::TriangleFans(strips) => {
            let mut base = 0;
            for &c in strips {
                push_fan(&mut m.triangles, |i| id(base + i), c);
                base += c;
            }
        }
        _ => {}
    }
    m
}
