//! `GeomBuffer`: the OpenGL-like vertex collector behind every primitive.
//!
//! Java 3D's primitives compute each vertex in double precision, hand it to `GeomBuffer`
//! (`normal3d`, `texCoord2d`, `vertex3d`), which stores it in single precision, and finally
//! turn the collected strips or fans into one `TriangleStripArray` or `TriangleFanArray`.
//! This module does the same, so the float values and the vertex order match Java 3D's.

use super::primitive::Primitive;
use glam::{DVec2, DVec3, Vec2, Vec3};
use j3d_core::{Budget, GeometryArray, J3dError, Result, TriangleFanArray, TriangleStripArray};

/// Err([`J3dError::ResourceLimit`]) unless `count` vertices fit into the global
/// [`Budget::geometry_vertices`]: checked before the vertices are computed, so an absurd
/// resolution is refused instead of exhausting memory.
pub(crate) fn check_vertex_budget(what: &str, count: u64) -> Result<()> {
    Budget::global().check_vertices(what, count)
}

/// How the collected primitives are connected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Topology {
    /// `QUAD_STRIP` / `TRIANGLE_STRIP`: becomes a `TriangleStripArray`.
    Strips,
    /// `TRIANGLE_FAN`: becomes a `TriangleFanArray`.
    Fans,
}

/// One finished geometry array with the vertex and triangle counts Java 3D reports for it.
pub(crate) struct BuiltGeometry {
    /// The geometry array.
    pub(crate) geometry: GeometryArray,
    /// Its vertex count (`GeomBuffer.getNumVerts()`).
    pub(crate) vertices: usize,
    /// Its triangle count (`GeomBuffer.getNumTris()`).
    pub(crate) triangles: usize,
}

/// Collects vertices (position, normal, texture coordinate) grouped into strips or fans.
pub(crate) struct GeomBuffer {
    topology: Topology,
    coords: Vec<Vec3>,
    normals: Vec<Vec3>,
    texcoords: Vec<Vec2>,
    counts: Vec<usize>,
    start: usize,
}

impl GeomBuffer {
    /// An empty buffer with room for `capacity` vertices.
    pub(crate) fn new(topology: Topology, capacity: usize) -> Self {
        Self {
            topology,
            coords: Vec::with_capacity(capacity),
            normals: Vec::with_capacity(capacity),
            texcoords: Vec::with_capacity(capacity),
            counts: Vec::new(),
            start: 0,
        }
    }

    /// `begin(prim)`: starts a new strip or fan.
    pub(crate) fn begin(&mut self) {
        self.start = self.coords.len();
    }

    /// `end()`: closes the current strip or fan.
    pub(crate) fn end(&mut self) {
        self.counts.push(self.coords.len() - self.start);
    }

    /// The number of vertices collected so far (`currVertCnt`).
    pub(crate) fn len(&self) -> usize {
        self.coords.len()
    }

    /// `normal3d(n); texCoord2d(t); vertex3d(p)`: the normal is renormalised when its squared
    /// length is off by more than 0.001 (a near-zero normal becomes (1,0,0)), and all three are
    /// stored as floats.
    pub(crate) fn vertex(&mut self, position: DVec3, normal: DVec3, tex: DVec2) {
        self.coords.push(position.as_vec3());
        self.normals.push(java_normal3d(normal).as_vec3());
        self.texcoords.push(tex.as_vec2());
    }

    /// Appends a copy of the already stored vertex `index` (its float values, unchanged).
    pub(crate) fn repeat_vertex(&mut self, index: usize) {
        let (p, n, t) = (
            self.coords[index],
            self.normals[index],
            self.texcoords[index],
        );
        self.coords.push(p);
        self.normals.push(n);
        self.texcoords.push(t);
    }

    /// Replaces every texture coordinate t by `1 − t` in single precision (Sphere's
    /// `GENERATE_TEXTURE_COORDS_Y_UP` fix-up).
    pub(crate) fn flip_texture_t(&mut self) {
        for t in &mut self.texcoords {
            t.y = 1.0 - t.y;
        }
    }

    /// `getGeom(flags)`: one strip or fan array with COORDINATES, plus NORMALS and
    /// TEXTURE_COORDINATE_2 as the primitive flags ask.
    pub(crate) fn into_geometry(self, flags: i32) -> Result<BuiltGeometry> {
        let to_i32 = |n: usize| {
            i32::try_from(n).map_err(|_| {
                J3dError::IllegalArgument(format!("GeomBuffer: {n} vertices do not fit an int"))
            })
        };
        let total = self.coords.len();
        let counts = self
            .counts
            .iter()
            .map(|&c| to_i32(c))
            .collect::<Result<Vec<i32>>>()?;
        let mut format = GeometryArray::COORDINATES;
        if flags & Primitive::GENERATE_NORMALS != 0 {
            format |= GeometryArray::NORMALS;
        }
        if flags & Primitive::GENERATE_TEXTURE_COORDS != 0 {
            format |= GeometryArray::TEXTURE_COORDINATE_2;
        }
        let geometry = match self.topology {
            Topology::Strips => TriangleStripArray::new(to_i32(total)?, format, &counts)?,
            Topology::Fans => TriangleFanArray::new(to_i32(total)?, format, &counts)?,
        };
        geometry.set_coordinates(0, &self.coords)?;
        if format & GeometryArray::NORMALS != 0 {
            geometry.set_normals(0, &self.normals)?;
        }
        if format & GeometryArray::TEXTURE_COORDINATE_2 != 0 {
            geometry.set_texture_coordinates(0, &self.texcoords)?;
        }
        let triangles = total.saturating_sub(2 * self.counts.len());
        Ok(BuiltGeometry {
            geometry,
            vertices: total,
            triangles,
        })
    }
}

/// `GeomBuffer.normal3d`'s normalisation rule, in double precision.
fn java_normal3d(n: DVec3) -> DVec3 {
    let sum = n.x * n.x + n.y * n.y + n.z * n.z;
    if (sum - 1.0).abs() <= 0.001 {
        return n;
    }
    let root = sum.sqrt();
    if root > 0.000001 { n / root } else { DVec3::X }
}

/// `t`, or `1 − t` for `GENERATE_TEXTURE_COORDS_Y_UP` (computed in double, as Box, Cylinder
/// and Cone do).
pub(crate) fn tex_t(t: f64, y_up: bool) -> f64 {
    if y_up { 1.0 - t } else { t }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal3d_keeps_unit_normals_and_fixes_others() {
        assert_eq!(java_normal3d(DVec3::new(0.0, 1.0, 0.0)), DVec3::Y);
        assert_eq!(java_normal3d(DVec3::new(0.0, 2.0, 0.0)), DVec3::Y);
        assert_eq!(java_normal3d(DVec3::ZERO), DVec3::X);
        // Within the 0.001 tolerance nothing changes.
        let n = DVec3::new(0.0, 1.0004, 0.0);
        assert_eq!(java_normal3d(n), n);
    }

    #[test]
    fn fans_and_strips_count_triangles() -> Result<()> {
        let mut gb = GeomBuffer::new(Topology::Fans, 4);
        gb.begin();
        for i in 0..4 {
            gb.vertex(DVec3::new(f64::from(i), 0.0, 0.0), DVec3::Y, DVec2::ZERO);
        }
        gb.end();
        let built = gb.into_geometry(Primitive::GENERATE_NORMALS)?;
        assert_eq!((built.vertices, built.triangles), (4, 2));
        assert_eq!(
            built.geometry.vertex_format(),
            GeometryArray::COORDINATES | GeometryArray::NORMALS
        );
        Ok(())
    }

    #[test]
    fn budget_rejects_huge_requests() {
        let max = Budget::global().geometry_vertices;
        assert!(check_vertex_budget("X", max).is_ok());
        assert!(matches!(
            check_vertex_budget("X", max + 1),
            Err(J3dError::ResourceLimit(_))
        ));
    }
}
