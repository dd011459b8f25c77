//! `com.sun.j3d.utils.geometry.ColorCube`.

use super::box_shape::FACE_CORNERS;
use j3d_core::{Color3f, GeometryArray, J3dError, Node, Point3f, QuadArray, Result, Shape3D};

/// The colour of each face, in Box's face order.
const FACE_COLORS: [Color3f; 6] = [
    Color3f::new(1.0, 0.0, 0.0), // front: red
    Color3f::new(0.0, 1.0, 0.0), // back: green
    Color3f::new(0.0, 0.0, 1.0), // right: blue
    Color3f::new(1.0, 1.0, 0.0), // left: yellow
    Color3f::new(1.0, 0.0, 1.0), // top: magenta
    Color3f::new(0.0, 1.0, 1.0), // bottom: cyan
];

/// A cube with one colour per face (Java 3D's `ColorCube`, which is a Shape3D, not a
/// Primitive).
///
/// Its geometry is a 24-vertex `QuadArray` with COORDINATES | COLOR_3 and **no normals**,
/// so it is never lit, and it has no appearance. The corners are at ±scale; the faces are
/// front (z+) red, back (z−) green, right (x+) blue, left (x−) yellow, top (y+) magenta and
/// bottom (y−) cyan, with the same corner order per face as [`super::Box`].
#[derive(Clone, Debug)]
pub struct ColorCube {
    shape: Shape3D,
    scale: f64,
}

impl ColorCube {
    /// `new ColorCube()`: corners at ±1.
    pub fn new() -> Result<Self> {
        Self::with_scale(1.0)
    }

    /// `new ColorCube(double scale)`: corners at ±scale (the scale is applied in single
    /// precision, as Java does). IllegalArgument for a negative or non-finite scale.
    pub fn with_scale(scale: f64) -> Result<Self> {
        if !(scale.is_finite() && scale >= 0.0) {
            return Err(J3dError::IllegalArgument(format!(
                "ColorCube: the scale must be finite and not negative, got {scale}"
            )));
        }
        let s = scale as f32;
        let coords: Vec<Point3f> = FACE_CORNERS
            .iter()
            .map(|c| Point3f::from_array(*c) * s)
            .collect();
        let colors: Vec<Color3f> = FACE_COLORS.iter().flat_map(|&c| [c; 4]).collect();
        let cube = QuadArray::new(24, GeometryArray::COORDINATES | GeometryArray::COLOR_3)?;
        cube.set_coordinates(0, &coords)?;
        cube.set_colors3(0, &colors)?;
        Ok(Self {
            shape: Shape3D::with_geometry(cube),
            scale,
        })
    }

    /// `getScale()`.
    pub fn get_scale(&self) -> f64 {
        self.scale
    }

    /// `getShape()` (deprecated in Java: the cube is itself the shape).
    pub fn get_shape(&self) -> &Shape3D {
        &self.shape
    }
}

impl std::ops::Deref for ColorCube {
    type Target = Shape3D;
    fn deref(&self) -> &Shape3D {
        &self.shape
    }
}

impl AsRef<Node> for ColorCube {
    fn as_ref(&self) -> &Node {
        self.shape.as_ref()
    }
}

impl From<&ColorCube> for Node {
    fn from(c: &ColorCube) -> Node {
        c.shape.as_ref().clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use j3d_core::GeometryKind;

    #[test]
    fn layout_and_colours() -> Result<()> {
        let cube = ColorCube::with_scale(0.5)?;
        let Some(g) = cube.get_geometry()? else {
            panic!("no geometry")
        };
        assert_eq!(
            g.vertex_format(),
            GeometryArray::COORDINATES | GeometryArray::COLOR_3
        );
        let raw = g.raw();
        assert_eq!(raw.kind, GeometryKind::Quads);
        assert!(raw.normals.is_empty());
        assert_eq!(raw.coords[0], Point3f::new(0.5, -0.5, 0.5));
        assert_eq!(raw.colors[4], glam::Vec4::new(0.0, 1.0, 0.0, 1.0));
        assert!(cube.appearance_unchecked().is_none());
        assert_eq!(cube.get_scale(), 0.5);
        assert!(matches!(
            ColorCube::with_scale(f64::NAN),
            Err(J3dError::IllegalArgument(_))
        ));
        assert_eq!(
            ColorCube::new()?.get_shape().geometries_unchecked()[0]
                .raw()
                .coords[23],
            Point3f::new(1.0, -1.0, 1.0)
        );
        Ok(())
    }
}
