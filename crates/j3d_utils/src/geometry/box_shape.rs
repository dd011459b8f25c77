//! `com.sun.j3d.utils.geometry.Box`.
//!
//! The type is called `Box`, as in Java; it shadows `std::boxed::Box` where it is imported
//! by name, so [`BoxShape`] is provided as an alias.

use super::geom_buffer::{GeomBuffer, Topology, tex_t};
use super::primitive::{Primitive, check_size, primitive_handle};
use glam::{DVec2, DVec3};
use j3d_core::{Appearance, Result};

/// The corners of the unit cube face by face (FRONT, BACK, RIGHT, LEFT, TOP, BOTTOM), four
/// per face, counter-clockwise seen from outside. Box and ColorCube share this layout.
pub(crate) const FACE_CORNERS: [[f32; 3]; 24] = [
    // front (z = +1)
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
    [-1.0, -1.0, 1.0],
    // back (z = -1)
    [-1.0, -1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [1.0, 1.0, -1.0],
    [1.0, -1.0, -1.0],
    // right (x = +1)
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, 1.0],
    // left (x = -1)
    [-1.0, -1.0, 1.0],
    [-1.0, 1.0, 1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, -1.0],
    // top (y = +1)
    [1.0, 1.0, 1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, 1.0, 1.0],
    // bottom (y = -1)
    [-1.0, -1.0, 1.0],
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, -1.0, 1.0],
];

/// The texture coordinates of [`FACE_CORNERS`]; the bottom face's are rotated.
const FACE_TEXCOORDS: [[f64; 2]; 24] = [
    [1.0, 0.0],
    [1.0, 1.0],
    [0.0, 1.0],
    [0.0, 0.0],
    [1.0, 0.0],
    [1.0, 1.0],
    [0.0, 1.0],
    [0.0, 0.0],
    [1.0, 0.0],
    [1.0, 1.0],
    [0.0, 1.0],
    [0.0, 0.0],
    [1.0, 0.0],
    [1.0, 1.0],
    [0.0, 1.0],
    [0.0, 0.0],
    [1.0, 0.0],
    [1.0, 1.0],
    [0.0, 1.0],
    [0.0, 0.0],
    [0.0, 1.0],
    [0.0, 0.0],
    [1.0, 0.0],
    [1.0, 1.0],
];

/// The outward normal of each face.
const FACE_NORMALS: [[f64; 3]; 6] = [
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
];

/// An axis-aligned box centred at the origin (Java 3D's `Box`).
///
/// **The dimensions are half-extents**: the box spans [−xdim, xdim] × [−ydim, ydim] ×
/// [−zdim, zdim], so the default box is a 2×2×2 cube. Each face is its own Shape3D part
/// holding a 4-vertex `TriangleStripArray` (corners 0, 1, 3, 2 of the face) with a flat
/// face normal and, with `GENERATE_TEXTURE_COORDS`, texture coordinates covering the face.
#[derive(Clone, Debug)]
pub struct Box {
    primitive: Primitive,
    dims: [f32; 3],
}

/// An alias of [`Box`] for code that also uses `std::boxed::Box`.
pub type BoxShape = Box;

primitive_handle!(Box);

impl Box {
    /// Part id of the face at z = +zdim.
    pub const FRONT: usize = 0;
    /// Part id of the face at z = −zdim.
    pub const BACK: usize = 1;
    /// Part id of the face at x = +xdim.
    pub const RIGHT: usize = 2;
    /// Part id of the face at x = −xdim.
    pub const LEFT: usize = 3;
    /// Part id of the face at y = +ydim.
    pub const TOP: usize = 4;
    /// Part id of the face at y = −ydim.
    pub const BOTTOM: usize = 5;

    /// `new Box()`: half-extents 1, normals, default appearance.
    pub fn new() -> Result<Self> {
        Self::with_size(1.0, 1.0, 1.0, None)
    }

    /// `new Box(float xdim, float ydim, float zdim, Appearance ap)`: normals only.
    pub fn with_size(
        xdim: f32,
        ydim: f32,
        zdim: f32,
        appearance: Option<Appearance>,
    ) -> Result<Self> {
        Self::with_flags(xdim, ydim, zdim, Primitive::GENERATE_NORMALS, appearance)
    }

    /// `new Box(float xdim, float ydim, float zdim, int primflags, Appearance ap)`.
    /// IllegalArgument for a negative or non-finite half-extent.
    pub fn with_flags(
        xdim: f32,
        ydim: f32,
        zdim: f32,
        flags: i32,
        appearance: Option<Appearance>,
    ) -> Result<Self> {
        for (what, v) in [("xdim", xdim), ("ydim", ydim), ("zdim", zdim)] {
            check_size("Box", what, v)?;
        }
        let sign = if flags & Primitive::GENERATE_NORMALS_INWARD != 0 {
            -1.0
        } else {
            1.0
        };
        let y_up = flags & Primitive::GENERATE_TEXTURE_COORDS_Y_UP != 0;
        let scale = DVec3::new(f64::from(xdim), f64::from(ydim), f64::from(zdim));
        let mut parts = Vec::with_capacity(6);
        for (face, normal) in FACE_NORMALS.iter().enumerate() {
            let normal = DVec3::from_array(*normal) * sign;
            let mut gb = GeomBuffer::new(Topology::Strips, 4);
            gb.begin();
            for corner in [0, 1, 3, 2] {
                let k = face * 4 + corner;
                let [s, t] = FACE_TEXCOORDS[k];
                gb.vertex(
                    DVec3::from_array(FACE_CORNERS[k].map(f64::from)) * scale,
                    normal,
                    DVec2::new(s, tex_t(t, y_up)),
                );
            }
            gb.end();
            parts.push(vec![gb.into_geometry(flags)?]);
        }
        let primitive = Primitive::assemble("Box", flags, parts, appearance)?;
        Ok(Self {
            primitive,
            dims: [xdim, ydim, zdim],
        })
    }

    /// `getXdimension()`: the half-extent along X.
    pub fn get_xdimension(&self) -> f32 {
        self.dims[0]
    }

    /// `getYdimension()`: the half-extent along Y.
    pub fn get_ydimension(&self) -> f32 {
        self.dims[1]
    }

    /// `getZdimension()`: the half-extent along Z.
    pub fn get_zdimension(&self) -> f32 {
        self.dims[2]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;
    use j3d_core::{GroupNode, J3dError};

    #[test]
    fn six_faces_with_flat_normals() -> Result<()> {
        let b = Box::new()?;
        assert_eq!(b.num_children()?, 6);
        assert_eq!((b.get_num_vertices(), b.get_num_triangles()), (24, 12));
        for (face, n) in FACE_NORMALS.iter().enumerate() {
            let Some(shape) = b.get_shape(face) else {
                panic!("face {face} missing")
            };
            let raw = shape.geometries_unchecked()[0].raw();
            assert_eq!(raw.coords.len(), 4);
            let n = Vec3::from_array(n.map(|c| c as f32));
            assert!(raw.normals.iter().all(|&m| m == n));
            // Every corner lies on the face's plane.
            assert!(raw.coords.iter().all(|p| p.dot(n) == 1.0));
        }
        Ok(())
    }

    #[test]
    fn inward_normals_and_bad_sizes() -> Result<()> {
        let b = Box::with_flags(
            0.5,
            1.0,
            2.0,
            Primitive::GENERATE_NORMALS | Primitive::GENERATE_NORMALS_INWARD,
            None,
        )?;
        let Some(top) = b.get_shape(Box::TOP) else {
            panic!("no top")
        };
        assert!(
            top.geometries_unchecked()[0]
                .raw()
                .normals
                .iter()
                .all(|&n| n == Vec3::NEG_Y)
        );
        assert_eq!(
            (b.get_xdimension(), b.get_ydimension(), b.get_zdimension()),
            (0.5, 1.0, 2.0)
        );
        assert!(matches!(
            Box::with_size(-1.0, 1.0, 1.0, None),
            Err(J3dError::IllegalArgument(_))
        ));
        assert!(matches!(
            Box::with_size(1.0, f32::NAN, 1.0, None),
            Err(J3dError::IllegalArgument(_))
        ));
        Ok(())
    }
}
