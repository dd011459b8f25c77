//! `com.sun.j3d.utils.geometry.GeometryInfo`: geometry in a form the utilities
//! ([`super::NormalGenerator`]) can process, turned into a `GeometryArray` at the end.
//!
//! The data lists (coordinates, colours, normals, texture coordinates of set 0) are given
//! without a vertex count; each may have its own index list. As in Java 3D, the indexed form
//! is the working form: [`GeometryInfo::indexify`] gives every list an index list in which
//! *equal* entries share one index, [`GeometryInfo::get_geometry_array`] expands the indices
//! again, so its vertices come in index order.

use glam::{Vec2, Vec3, Vec4};
use j3d_core::{
    Color3f, Color4f, GeometryArray, IndexedQuadArray, IndexedTriangleArray,
    IndexedTriangleStripArray, J3dError, Point3f, QuadArray, Result, TexCoord2f, TriangleArray,
    TriangleFanArray, TriangleStripArray, Vector3f,
};
use std::collections::HashMap;
use std::hash::Hash;

/// One data list with its optional index list.
#[derive(Clone, Debug, Default)]
pub(super) struct Channel<T> {
    pub(super) data: Option<Vec<T>>,
    pub(super) indices: Option<Vec<usize>>,
}

/// The key under which equal values are merged: the float bits, with −0 counted as +0
/// (javax.vecmath's hashing does the same).
pub(super) trait MergeKey {
    type Key: Hash + Eq;
    fn key(&self) -> Self::Key;
}

fn bits(x: f32) -> u32 {
    if x == 0.0 { 0 } else { x.to_bits() }
}

impl MergeKey for Vec2 {
    type Key = [u32; 2];
    fn key(&self) -> [u32; 2] {
        self.to_array().map(bits)
    }
}

impl MergeKey for Vec3 {
    type Key = [u32; 3];
    fn key(&self) -> [u32; 3] {
        self.to_array().map(bits)
    }
}

impl MergeKey for Vec4 {
    type Key = [u32; 4];
    fn key(&self) -> [u32; 4] {
        self.to_array().map(bits)
    }
}

impl<T: Copy> Channel<T> {
    /// The list's length when it has data.
    fn data_len(&self) -> Option<usize> {
        self.data.as_ref().map(Vec::len)
    }

    /// Replaces the data by the entries its indices pick, and drops the indices.
    fn unindexify(&mut self) {
        if let (Some(data), Some(indices)) = (&self.data, self.indices.take()) {
            self.data = Some(indices.iter().map(|&i| data[i]).collect());
        }
    }

    /// Drops the entries no index refers to, keeping the order of the rest.
    fn compact(&mut self) {
        let (Some(data), Some(indices)) = (&self.data, &mut self.indices) else {
            return;
        };
        let mut new_index = vec![usize::MAX; data.len()];
        for &i in indices.iter() {
            new_index[i] = 0;
        }
        let mut kept = Vec::new();
        for (i, slot) in new_index.iter_mut().enumerate() {
            if *slot == 0 {
                *slot = kept.len();
                kept.push(data[i]);
            }
        }
        for i in indices.iter_mut() {
            *i = new_index[*i];
        }
        self.data = Some(kept);
    }
}

impl<T: Copy + MergeKey> Channel<T> {
    /// Gives the data an index list in which equal entries share the index of the first.
    fn indexify(&mut self) {
        let Some(data) = &self.data else { return };
        let mut first: HashMap<T::Key, usize> = HashMap::with_capacity(data.len());
        self.indices = Some(
            data.iter()
                .enumerate()
                .map(|(i, v)| *first.entry(v.key()).or_insert(i))
                .collect(),
        );
    }
}

/// A channel's name, data length and index list, for the consistency checks.
type ChannelInfo<'a> = (&'static str, Option<usize>, Option<&'a [usize]>);

/// What NormalGenerator converted from, so that the output can be converted back.
#[derive(Clone, Debug)]
pub(super) struct OldPrimitive {
    pub(super) primitive: i32,
    pub(super) strip_counts: Option<Vec<usize>>,
}

/// `com.sun.j3d.utils.geometry.GeometryInfo`.
///
/// Differences from Java 3D: one texture-coordinate set of 2D coordinates only; no
/// USE_COORD_INDEX_ONLY format; `POLYGON_ARRAY` polygons (with holes, by contour counts)
/// are triangulated by the `earcut` crate, which cuts them differently from Java 3D's
/// `Triangulator` (the same area, other diagonals); `reverse` turns polygons ring by ring
/// (Java reverses the whole lists); and
/// [`GeometryInfo::get_indexed_geometry_array`] turns fans into indexed triangles.
#[derive(Clone, Debug)]
pub struct GeometryInfo {
    pub(super) primitive: i32,
    pub(super) coords: Channel<Point3f>,
    pub(super) colors: Channel<Color4f>,
    pub(super) colors_have_alpha: bool,
    pub(super) normals: Channel<Vector3f>,
    pub(super) texcoords: Channel<TexCoord2f>,
    pub(super) strip_counts: Option<Vec<usize>>,
    /// How many contours (strips) each polygon has: its outline, then its holes.
    pub(super) contour_counts: Option<Vec<usize>>,
    pub(super) old: Option<OldPrimitive>,
}

fn illegal<T>(msg: String) -> Result<T> {
    Err(J3dError::IllegalArgument(msg))
}

fn to_usize_list(what: &str, values: &[i32]) -> Result<Vec<usize>> {
    values
        .iter()
        .map(|&v| {
            usize::try_from(v).map_err(|_| {
                J3dError::IllegalArgument(format!("GeometryInfo: negative {what} {v}"))
            })
        })
        .collect()
}

fn to_i32_list(values: &[usize]) -> Result<Vec<i32>> {
    values
        .iter()
        .map(|&v| {
            i32::try_from(v).map_err(|_| {
                J3dError::IllegalArgument(format!("GeometryInfo: {v} does not fit an int"))
            })
        })
        .collect()
}

fn to_i32(v: usize) -> Result<i32> {
    i32::try_from(v)
        .map_err(|_| J3dError::IllegalArgument(format!("GeometryInfo: {v} does not fit an int")))
}

/// Quads (0,1,2,3) → triangles (0,1,2), (0,2,3).
fn expand_quads(indices: &[usize]) -> Vec<usize> {
    indices
        .chunks_exact(4)
        .flat_map(|q| [q[0], q[1], q[2], q[0], q[2], q[3]])
        .collect()
}

/// Polygons → triangles (see [`super::triangulate`]): the positions in the index lists of
/// each triangle's corners. `strips` gives each contour's length and `contours` how many
/// contours make each polygon (one each when `None`): the first is the outline, the others
/// are holes.
fn polygon_corners(
    strips: &[usize],
    contours: Option<&[usize]>,
    coords: &Channel<Point3f>,
) -> Vec<usize> {
    let (Some(data), Some(indices)) = (&coords.data, &coords.indices) else {
        return Vec::new();
    };
    let ones = vec![1; strips.len()];
    let mut out = Vec::new();
    let (mut strip, mut base) = (0, 0);
    for &k in contours.unwrap_or(&ones) {
        let rings: Vec<Vec<Point3f>> = strips[strip..strip + k]
            .iter()
            .scan(base, |start, &n| {
                let ring = indices[*start..*start + n]
                    .iter()
                    .map(|&i| data[i])
                    .collect();
                *start += n;
                Some(ring)
            })
            .collect();
        let ring_refs: Vec<&[Point3f]> = rings.iter().map(Vec::as_slice).collect();
        for t in super::triangulate::triangulate(&ring_refs) {
            out.extend(t.map(|c| base + c));
        }
        base += rings.iter().map(Vec::len).sum::<usize>();
        strip += k;
    }
    out
}

/// Fans → triangles (first, i+1, i+2).
fn expand_fans(counts: &[usize], indices: &[usize]) -> Vec<usize> {
    let mut out = Vec::new();
    let mut base = 0;
    for &n in counts {
        for t in 0..n.saturating_sub(2) {
            out.extend([indices[base], indices[base + t + 1], indices[base + t + 2]]);
        }
        base += n;
    }
    out
}

/// Strips → triangles, every other triangle reversed to keep the winding.
fn expand_strips(counts: &[usize], indices: &[usize]) -> Vec<usize> {
    let mut out = Vec::new();
    let mut base = 0;
    for &n in counts {
        for t in 0..n.saturating_sub(2) {
            let b = base + t;
            if t % 2 == 0 {
                out.extend([indices[b], indices[b + 1], indices[b + 2]]);
            } else {
                out.extend([indices[b], indices[b + 2], indices[b + 1]]);
            }
        }
        base += n;
    }
    out
}

impl GeometryInfo {
    /// Independent triangles, three vertices each.
    pub const TRIANGLE_ARRAY: i32 = 1;
    /// Independent quads, four vertices each.
    pub const QUAD_ARRAY: i32 = 2;
    /// Triangle fans; the strip counts give each fan's length.
    pub const TRIANGLE_FAN_ARRAY: i32 = 3;
    /// Triangle strips; the strip counts give each strip's length.
    pub const TRIANGLE_STRIP_ARRAY: i32 = 4;
    /// Polygons; the strip counts give each polygon's vertex count.
    pub const POLYGON_ARRAY: i32 = 5;

    /// `new GeometryInfo(int primitive)`: IllegalArgument unless the primitive is one of the
    /// five constants.
    pub fn new(primitive: i32) -> Result<Self> {
        if !(Self::TRIANGLE_ARRAY..=Self::POLYGON_ARRAY).contains(&primitive) {
            return illegal(format!("GeometryInfo: unknown primitive {primitive}"));
        }
        Ok(Self {
            primitive,
            coords: Channel::default(),
            colors: Channel::default(),
            colors_have_alpha: false,
            normals: Channel::default(),
            texcoords: Channel::default(),
            strip_counts: None,
            contour_counts: None,
            old: None,
        })
    }

    /// `getPrimitive()`: the current primitive (the utilities may change it, e.g. to
    /// TRIANGLE_ARRAY).
    pub fn get_primitive(&self) -> i32 {
        self.primitive
    }

    /// `setCoordinates(Point3f[])`.
    pub fn set_coordinates(&mut self, coordinates: &[Point3f]) {
        self.coords.data = Some(coordinates.to_vec());
    }

    /// `getCoordinates()`.
    pub fn get_coordinates(&self) -> Option<&[Point3f]> {
        self.coords.data.as_deref()
    }

    /// `setColors(Color3f[])`: RGB colours (the output format gets COLOR_3).
    pub fn set_colors3(&mut self, colors: &[Color3f]) {
        self.colors.data = Some(colors.iter().map(|c| c.extend(1.0)).collect());
        self.colors_have_alpha = false;
    }

    /// `setColors(Color4f[])`: RGBA colours (the output format gets COLOR_4).
    pub fn set_colors(&mut self, colors: &[Color4f]) {
        self.colors.data = Some(colors.to_vec());
        self.colors_have_alpha = true;
    }

    /// `getColors()`, as RGBA (alpha 1 for colours given as RGB).
    pub fn get_colors(&self) -> Option<&[Color4f]> {
        self.colors.data.as_deref()
    }

    /// `setNormals(Vector3f[])`.
    pub fn set_normals(&mut self, normals: &[Vector3f]) {
        self.normals.data = Some(normals.to_vec());
    }

    /// `getNormals()`.
    pub fn get_normals(&self) -> Option<&[Vector3f]> {
        self.normals.data.as_deref()
    }

    /// `setTextureCoordinates(0, TexCoord2f[])`: 2D texture coordinates of set 0.
    pub fn set_texture_coordinates(&mut self, texcoords: &[TexCoord2f]) {
        self.texcoords.data = Some(texcoords.to_vec());
    }

    /// `getTextureCoordinates(0)`.
    pub fn get_texture_coordinates(&self) -> Option<&[TexCoord2f]> {
        self.texcoords.data.as_deref()
    }

    /// `setCoordinateIndices(int[])`: IllegalArgument for a negative index.
    pub fn set_coordinate_indices(&mut self, indices: &[i32]) -> Result<()> {
        self.coords.indices = Some(to_usize_list("coordinate index", indices)?);
        Ok(())
    }

    /// `getCoordinateIndices()`.
    pub fn get_coordinate_indices(&self) -> Option<&[usize]> {
        self.coords.indices.as_deref()
    }

    /// `setColorIndices(int[])`: IllegalArgument for a negative index.
    pub fn set_color_indices(&mut self, indices: &[i32]) -> Result<()> {
        self.colors.indices = Some(to_usize_list("color index", indices)?);
        Ok(())
    }

    /// `getColorIndices()`.
    pub fn get_color_indices(&self) -> Option<&[usize]> {
        self.colors.indices.as_deref()
    }

    /// `setNormalIndices(int[])`: IllegalArgument for a negative index.
    pub fn set_normal_indices(&mut self, indices: &[i32]) -> Result<()> {
        self.normals.indices = Some(to_usize_list("normal index", indices)?);
        Ok(())
    }

    /// `getNormalIndices()`.
    pub fn get_normal_indices(&self) -> Option<&[usize]> {
        self.normals.indices.as_deref()
    }

    /// `setTextureCoordinateIndices(0, int[])`: IllegalArgument for a negative index.
    pub fn set_texture_coordinate_indices(&mut self, indices: &[i32]) -> Result<()> {
        self.texcoords.indices = Some(to_usize_list("texture coordinate index", indices)?);
        Ok(())
    }

    /// `getTextureCoordinateIndices(0)`.
    pub fn get_texture_coordinate_indices(&self) -> Option<&[usize]> {
        self.texcoords.indices.as_deref()
    }

    /// `setStripCounts(int[])`: the length of each strip, fan or polygon (in indices when
    /// the data is indexed, in vertices otherwise). IllegalArgument for a negative count.
    pub fn set_strip_counts(&mut self, counts: &[i32]) -> Result<()> {
        self.strip_counts = Some(to_usize_list("strip count", counts)?);
        Ok(())
    }

    /// `getStripCounts()`.
    pub fn get_strip_counts(&self) -> Option<&[usize]> {
        self.strip_counts.as_deref()
    }

    /// `setContourCounts(int[])`: for POLYGON_ARRAY, how many strips make each polygon: its
    /// outline first, then the holes cut out of it (by default every strip is a polygon of
    /// its own). The counts must add up to the number of strips (checked when the geometry
    /// is used). IllegalArgument for a count below 1.
    pub fn set_contour_counts(&mut self, counts: &[i32]) -> Result<()> {
        let counts = to_usize_list("contour count", counts)?;
        if counts.contains(&0) {
            return illegal(
                "GeometryInfo.setContourCounts: a polygon needs at least one contour (its outline)"
                    .into(),
            );
        }
        self.contour_counts = Some(counts);
        Ok(())
    }

    /// `getContourCounts()`.
    pub fn get_contour_counts(&self) -> Option<&[usize]> {
        self.contour_counts.as_deref()
    }

    /// Applies `f` to every index list that is set.
    pub(super) fn map_index_lists(&mut self, f: impl Fn(&[usize]) -> Vec<usize>) {
        let lists = [
            &mut self.coords.indices,
            &mut self.colors.indices,
            &mut self.normals.indices,
            &mut self.texcoords.indices,
        ];
        for l in lists.into_iter().flatten() {
            *l = f(l);
        }
    }

    /// The lengths of the data lists and index lists, channel by channel, with a name.
    fn channels(&self) -> [ChannelInfo<'_>; 4] {
        [
            (
                "coordinates",
                self.coords.data_len(),
                self.coords.indices.as_deref(),
            ),
            (
                "colors",
                self.colors.data_len(),
                self.colors.indices.as_deref(),
            ),
            (
                "normals",
                self.normals.data_len(),
                self.normals.indices.as_deref(),
            ),
            (
                "texture coordinates",
                self.texcoords.data_len(),
                self.texcoords.indices.as_deref(),
            ),
        ]
    }

    /// `checkForBadData()`: the consistency rules of Java 3D, plus index ranges and strip or
    /// fan lengths of at least 3 (which Java 3D only finds later, with an exception).
    fn check(&self) -> Result<()> {
        let Some(coord_len) = self.coords.data_len() else {
            return illegal("GeometryInfo: no coordinates".into());
        };
        let channels = self.channels();
        let indexed = self.coords.indices.is_some();
        for (name, data, indices) in channels {
            match (data, indices) {
                (None, Some(_)) => {
                    return illegal(format!("GeometryInfo: {name} indices without {name}"));
                }
                (Some(_), None) if channels.iter().any(|c| c.2.is_some()) => {
                    return illegal(format!(
                        "GeometryInfo: {name} need indices like the other lists"
                    ));
                }
                (Some(n), Some(ind)) => {
                    if !indexed {
                        return illegal(
                            "GeometryInfo: index lists but no coordinate indices".into(),
                        );
                    }
                    if let Some(bad) = ind.iter().find(|&&i| i >= n) {
                        return Err(J3dError::IndexOutOfBounds(format!(
                            "GeometryInfo: {name} index {bad} >= {n}"
                        )));
                    }
                }
                (Some(n), None) if n != coord_len => {
                    return illegal(format!(
                        "GeometryInfo: {n} {name} for {coord_len} coordinates"
                    ));
                }
                _ => {}
            }
        }
        let count = match &self.coords.indices {
            Some(ci) => {
                if channels
                    .iter()
                    .any(|c| c.2.is_some_and(|l| l.len() != ci.len()))
                {
                    return illegal("GeometryInfo: the index lists differ in length".into());
                }
                ci.len()
            }
            None => coord_len,
        };
        let stripped = matches!(
            self.primitive,
            Self::TRIANGLE_STRIP_ARRAY | Self::TRIANGLE_FAN_ARRAY | Self::POLYGON_ARRAY
        );
        match (&self.strip_counts, stripped) {
            (None, true) => {
                return illegal("GeometryInfo: strips, fans and polygons need strip counts".into());
            }
            (Some(_), false) => {
                return illegal("GeometryInfo: strip counts given for triangles or quads".into());
            }
            _ if self.contour_counts.is_some() && self.primitive != Self::POLYGON_ARRAY => {
                return illegal("GeometryInfo: contour counts are for POLYGON_ARRAY only".into());
            }
            (Some(sc), true) => {
                if sc.iter().sum::<usize>() != count {
                    return illegal(format!(
                        "GeometryInfo: the strip counts do not add up to {count}"
                    ));
                }
                if let Some(cc) = &self.contour_counts
                    && cc.iter().sum::<usize>() != sc.len()
                {
                    return illegal(format!(
                        "GeometryInfo: the contour counts add up to {} but there are {} strips",
                        cc.iter().sum::<usize>(),
                        sc.len()
                    ));
                }
                if self.primitive != Self::POLYGON_ARRAY && sc.iter().any(|&c| c < 3) {
                    return illegal(
                        "GeometryInfo: a strip or fan needs at least 3 vertices".into(),
                    );
                }
            }
            (None, false) => {
                let per = if self.primitive == Self::QUAD_ARRAY {
                    4
                } else {
                    3
                };
                if count % per != 0 {
                    return illegal(format!(
                        "GeometryInfo: {count} vertices is not a multiple of {per}"
                    ));
                }
            }
        }
        Ok(())
    }

    /// `indexify()`: gives every data list an index list in which exactly equal entries share
    /// one index (that of the first). Does nothing when the data is already indexed.
    pub fn indexify(&mut self) -> Result<()> {
        self.check()?;
        if self.coords.indices.is_none() {
            self.coords.indexify();
            self.colors.indexify();
            self.normals.indexify();
            self.texcoords.indexify();
        }
        Ok(())
    }

    /// `unindexify()`: expands the index lists into plain data lists (vertex k gets entry
    /// `indices[k]` of each list). Does nothing for data without indices.
    pub fn unindexify(&mut self) -> Result<()> {
        self.check()?;
        self.coords.unindexify();
        self.colors.unindexify();
        self.normals.unindexify();
        self.texcoords.unindexify();
        Ok(())
    }

    /// `compact()`: removes data entries that no index refers to (indexed data only).
    pub fn compact(&mut self) -> Result<()> {
        self.check()?;
        if self.coords.indices.is_some() {
            self.coords.compact();
            self.colors.compact();
            self.normals.compact();
            self.texcoords.compact();
        }
        Ok(())
    }

    /// `reverse()`: reverses the index lists and strip counts, which flips the winding.
    /// POLYGON_ARRAY is reversed ring by ring instead (the strip counts and the order of
    /// the polygons stay), so that each polygon keeps its outline before its holes.
    pub fn reverse(&mut self) -> Result<()> {
        self.indexify()?;
        if self.primitive == Self::POLYGON_ARRAY {
            let strips = self.strip_counts.clone().unwrap_or_default();
            self.map_index_lists(|l| {
                let mut out = Vec::with_capacity(l.len());
                let mut base = 0;
                for &n in &strips {
                    out.extend(l[base..base + n].iter().rev());
                    base += n;
                }
                out
            });
            return Ok(());
        }
        self.map_index_lists(|l| l.iter().rev().copied().collect());
        if let Some(c) = &mut self.strip_counts {
            c.reverse();
        }
        if let Some(c) = self.old.as_mut().and_then(|o| o.strip_counts.as_mut()) {
            c.reverse();
        }
        Ok(())
    }

    /// `convertToIndexedTriangles()`: indexifies, then expands quads (0,1,2)+(0,2,3), fans,
    /// strips (every other triangle reversed) and polygons (with their holes, through
    /// earcut) into TRIANGLE_ARRAY.
    pub fn convert_to_indexed_triangles(&mut self) -> Result<()> {
        self.indexify()?;
        let counts = self.strip_counts.take().unwrap_or_default();
        let contours = self.contour_counts.take();
        match self.primitive {
            Self::QUAD_ARRAY => self.map_index_lists(expand_quads),
            Self::TRIANGLE_FAN_ARRAY => self.map_index_lists(|l| expand_fans(&counts, l)),
            Self::POLYGON_ARRAY => {
                let corners = polygon_corners(&counts, contours.as_deref(), &self.coords);
                self.map_index_lists(|l| corners.iter().map(|&c| l[c]).collect())
            }
            Self::TRIANGLE_STRIP_ARRAY => self.map_index_lists(|l| expand_strips(&counts, l)),
            _ => {}
        }
        self.primitive = Self::TRIANGLE_ARRAY;
        Ok(())
    }

    /// Polygons become triangles; anything NormalGenerator converted goes back to its
    /// original primitive.
    fn restore_primitive(&mut self) -> Result<()> {
        if self.primitive == Self::POLYGON_ARRAY {
            return self.convert_to_indexed_triangles();
        }
        let Some(old) = self.old.take() else {
            return Ok(());
        };
        self.convert_to_indexed_triangles()?;
        super::normal_generator::convert_back(self, &old)
    }

    fn vertex_format(&self) -> i32 {
        let mut format = GeometryArray::COORDINATES;
        if self.colors.data.is_some() {
            format |= if self.colors_have_alpha {
                GeometryArray::COLOR_4
            } else {
                GeometryArray::COLOR_3
            };
        }
        if self.normals.data.is_some() {
            format |= GeometryArray::NORMALS;
        }
        if self.texcoords.data.is_some() {
            format |= GeometryArray::TEXTURE_COORDINATE_2;
        }
        format
    }

    fn fill_data(&self, g: &GeometryArray) -> Result<()> {
        if let Some(c) = &self.coords.data {
            g.set_coordinates(0, c)?;
        }
        if let Some(c) = &self.colors.data {
            g.set_colors(0, c)?;
        }
        if let Some(n) = &self.normals.data {
            g.set_normals(0, n)?;
        }
        if let Some(t) = &self.texcoords.data {
            g.set_texture_coordinates(0, t)?;
        }
        Ok(())
    }

    /// `getGeometryArray()`: a non-indexed TriangleArray, QuadArray, TriangleStripArray or
    /// TriangleFanArray of the current primitive (polygons become triangles), vertex k
    /// holding entry `indices[k]` of every list. This unindexifies the GeometryInfo.
    pub fn get_geometry_array(&mut self) -> Result<GeometryArray> {
        self.check()?;
        self.restore_primitive()?;
        self.unindexify()?;
        let format = self.vertex_format();
        let count = to_i32(self.coords.data_len().unwrap_or(0))?;
        let strips = || to_i32_list(self.strip_counts.as_deref().unwrap_or_default());
        let g = match self.primitive {
            Self::QUAD_ARRAY => QuadArray::new(count, format)?,
            Self::TRIANGLE_STRIP_ARRAY => TriangleStripArray::new(count, format, &strips()?)?,
            Self::TRIANGLE_FAN_ARRAY => TriangleFanArray::new(count, format, &strips()?)?,
            _ => TriangleArray::new(count, format)?,
        };
        self.fill_data(&g)?;
        Ok(g)
    }

    /// `getIndexedGeometryArray()`: an IndexedTriangleArray, IndexedQuadArray or
    /// IndexedTriangleStripArray sharing the data lists through the index lists (fans
    /// become indexed triangles, as j3d_core has no IndexedTriangleFanArray). This
    /// indexifies the GeometryInfo.
    pub fn get_indexed_geometry_array(&mut self) -> Result<GeometryArray> {
        self.indexify()?;
        self.restore_primitive()?;
        if self.primitive == Self::TRIANGLE_FAN_ARRAY {
            self.convert_to_indexed_triangles()?;
        }
        let format = self.vertex_format();
        let vertex_count = self
            .channels()
            .iter()
            .filter_map(|c| c.1)
            .max()
            .unwrap_or(0);
        let vertex_count = to_i32(vertex_count)?;
        let index_count = to_i32(self.coords.indices.as_ref().map_or(0, Vec::len))?;
        let g = match self.primitive {
            Self::QUAD_ARRAY => IndexedQuadArray::new(vertex_count, format, index_count)?,
            Self::TRIANGLE_STRIP_ARRAY => {
                let strips = to_i32_list(self.strip_counts.as_deref().unwrap_or_default())?;
                IndexedTriangleStripArray::new(vertex_count, format, index_count, &strips)?
            }
            _ => IndexedTriangleArray::new(vertex_count, format, index_count)?,
        };
        self.fill_data(&g)?;
        if let Some(i) = &self.coords.indices {
            g.set_coordinate_indices(0, &to_i32_list(i)?)?;
        }
        if let Some(i) = &self.colors.indices {
            g.set_color_indices(0, &to_i32_list(i)?)?;
        }
        if let Some(i) = &self.normals.indices {
            g.set_normal_indices(0, &to_i32_list(i)?)?;
        }
        if let Some(i) = &self.texcoords.indices {
            g.set_texture_coordinate_indices(0, &to_i32_list(i)?)?;
        }
        Ok(g)
    }
}
