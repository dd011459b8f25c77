//! `com.sun.j3d.utils.geometry.Cylinder`.

use super::primitive::{Primitive, primitive_handle};
use super::quadrics::{Band, Style, band, disk};
use j3d_core::{Appearance, Result};

/// A capped cylinder centred at the origin with its axis along Y, y ∈ [−h/2, h/2]
/// (Java 3D's `Cylinder`).
///
/// * `BODY`: one `TriangleStripArray` climbing all y-divisions; radial normals; s = 0 at
///   −Z, 0.25 at −X, 0.5 at +Z, 0.75 at +X and 1 back at −Z (the seam vertices are
///   duplicated); t = 0 at the bottom, 1 at the top.
/// * `TOP`, `BOTTOM`: `TriangleFanArray` disks at ±h/2 with normals ±Y and texture
///   coordinates `s = 0.5 + x/2r`, `t = 0.5 ∓ z/2r`.
#[derive(Clone, Debug)]
pub struct Cylinder {
    primitive: Primitive,
    radius: f32,
    height: f32,
    xdivisions: i32,
    ydivisions: i32,
}

primitive_handle!(Cylinder);

impl Cylinder {
    /// Part id of the side.
    pub const BODY: usize = 0;
    /// Part id of the cap at y = +h/2.
    pub const TOP: usize = 1;
    /// Part id of the cap at y = −h/2.
    pub const BOTTOM: usize = 2;
    /// The default divisions around the axis.
    pub const DEFAULT_XDIVISIONS: i32 = 15;
    /// The default divisions along the axis.
    pub const DEFAULT_YDIVISIONS: i32 = 1;

    /// `new Cylinder()`: radius 1, height 2, normals, 15 × 1 divisions.
    pub fn new() -> Result<Self> {
        Self::with_size(1.0, 2.0)
    }

    /// `new Cylinder(float radius, float height)`.
    pub fn with_size(radius: f32, height: f32) -> Result<Self> {
        Self::with_appearance(radius, height, None)
    }

    /// `new Cylinder(float radius, float height, Appearance ap)`.
    pub fn with_appearance(
        radius: f32,
        height: f32,
        appearance: Option<Appearance>,
    ) -> Result<Self> {
        Self::with_flags(radius, height, Primitive::GENERATE_NORMALS, appearance)
    }

    /// `new Cylinder(float radius, float height, int primflags, Appearance ap)`.
    pub fn with_flags(
        radius: f32,
        height: f32,
        flags: i32,
        appearance: Option<Appearance>,
    ) -> Result<Self> {
        Self::with_divisions(
            radius,
            height,
            flags,
            Self::DEFAULT_XDIVISIONS,
            Self::DEFAULT_YDIVISIONS,
            appearance,
        )
    }

    /// `new Cylinder(float radius, float height, int primflags, int xdivision, int ydivision,
    /// Appearance ap)`. IllegalArgument for a negative or non-finite radius or height, or
    /// divisions below 1.
    pub fn with_divisions(
        radius: f32,
        height: f32,
        flags: i32,
        xdivisions: i32,
        ydivisions: i32,
        appearance: Option<Appearance>,
    ) -> Result<Self> {
        let style = Style::checked("Cylinder", radius, height, flags, xdivisions, ydivisions)?;
        let (r, half) = (f64::from(radius), f64::from(height) / 2.0);
        let body = band(
            style,
            Band {
                bottom: -half,
                top: half,
                bottom_radius: r,
                top_radius: r,
                rows: ydivisions,
                dv: 1.0 / f64::from(ydivisions),
                normal_y: 0.0,
            },
        )?;
        let top = disk(style, r, half, style.outside)?;
        let bottom = disk(style, r, -half, !style.outside)?;
        let primitive = Primitive::assemble(
            "Cylinder",
            flags,
            vec![vec![body], vec![top], vec![bottom]],
            appearance,
        )?;
        Ok(Self {
            primitive,
            radius,
            height,
            xdivisions,
            ydivisions,
        })
    }

    /// `getRadius()`.
    pub fn get_radius(&self) -> f32 {
        self.radius
    }

    /// `getHeight()`.
    pub fn get_height(&self) -> f32 {
        self.height
    }

    /// `getXdivisions()`.
    pub fn get_xdivisions(&self) -> i32 {
        self.xdivisions
    }

    /// `getYdivisions()`.
    pub fn get_ydivisions(&self) -> i32 {
        self.ydivisions
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use j3d_core::{GeometryKind, J3dError};

    #[test]
    fn default_layout() -> Result<()> {
        let c = Cylinder::new()?;
        let kinds: Vec<GeometryKind> = (0..3)
            .filter_map(|p| c.get_shape(p))
            .map(|s| s.geometries_unchecked()[0].kind())
            .collect();
        assert_eq!(
            kinds,
            vec![
                GeometryKind::TriangleStrips(vec![32]),
                GeometryKind::TriangleFans(vec![17]),
                GeometryKind::TriangleFans(vec![17])
            ]
        );
        assert_eq!((c.get_num_vertices(), c.get_num_triangles()), (66, 60));
        assert_eq!(
            (
                c.get_xdivisions(),
                c.get_ydivisions(),
                c.get_radius(),
                c.get_height()
            ),
            (15, 1, 1.0, 2.0)
        );
        Ok(())
    }

    #[test]
    fn several_rows_make_one_strip() -> Result<()> {
        let c = Cylinder::with_divisions(1.0, 2.0, Primitive::GENERATE_NORMALS, 4, 3, None)?;
        let Some(body) = c.get_shape(Cylinder::BODY) else {
            panic!("no body")
        };
        assert_eq!(
            body.geometries_unchecked()[0].kind(),
            GeometryKind::TriangleStrips(vec![30])
        );
        Ok(())
    }

    #[test]
    fn bad_parameters() {
        assert!(matches!(
            Cylinder::with_size(-1.0, 1.0),
            Err(J3dError::IllegalArgument(_))
        ));
        assert!(matches!(
            Cylinder::with_size(1.0, f32::INFINITY),
            Err(J3dError::IllegalArgument(_))
        ));
        assert!(matches!(
            Cylinder::with_divisions(1.0, 1.0, Primitive::GENERATE_NORMALS, 0, 1, None),
            Err(J3dError::IllegalArgument(_))
        ));
        assert!(matches!(
            Cylinder::with_divisions(
                1.0,
                1.0,
                Primitive::GENERATE_NORMALS,
                i32::MAX,
                i32::MAX,
                None
            ),
            Err(J3dError::ResourceLimit(_))
        ));
    }
}
