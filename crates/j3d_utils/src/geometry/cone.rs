//! `com.sun.j3d.utils.geometry.Cone`.

use super::primitive::{Primitive, primitive_handle};
use super::quadrics::{Band, Style, band, cone_top, disk, side_normal_y};
use j3d_core::{Appearance, Result};

/// A capped cone centred at the origin (the centre of its bounding box) with its axis along
/// Y: apex at y = +h/2, base at y = −h/2 (Java 3D's `Cone`).
///
/// * `BODY`: a `TriangleFanArray` from the apex (tex (0.5, 1)) to the ring one y-division
///   below it (t = 1 − 1/ydiv); with more than one y-division a second geometry, one
///   `TriangleStripArray` of the remaining rows, is added to the same Shape3D. Around the
///   ring s follows the Cylinder's layout.
/// * `CAP`: the base disk, built like the Cylinder's bottom.
///
/// The side normals are (cos, r/h, sin) **normalised** by Java 3D's GeomBuffer (the OBJ
/// dumps of Java 3D 1.5.2 show unit normals, e.g. (0.8·cos, 0.6, 0.8·sin) for r/h = 0.75),
/// and the apex normal is (0, 1, 0).
#[derive(Clone, Debug)]
pub struct Cone {
    primitive: Primitive,
    radius: f32,
    height: f32,
    xdivisions: i32,
    ydivisions: i32,
}

primitive_handle!(Cone);

impl Cone {
    /// Part id of the side.
    pub const BODY: usize = 0;
    /// Part id of the base disk.
    pub const CAP: usize = 1;
    /// The default divisions around the axis.
    pub const DEFAULT_XDIVISIONS: i32 = 15;
    /// The default divisions along the axis.
    pub const DEFAULT_YDIVISIONS: i32 = 1;

    /// `new Cone()`: radius 1, height 2, normals, 15 × 1 divisions.
    pub fn new() -> Result<Self> {
        Self::with_size(1.0, 2.0)
    }

    /// `new Cone(float radius, float height)`.
    pub fn with_size(radius: f32, height: f32) -> Result<Self> {
        Self::with_appearance(radius, height, None)
    }

    /// `new Cone(float radius, float height, Appearance ap)`.
    pub fn with_appearance(
        radius: f32,
        height: f32,
        appearance: Option<Appearance>,
    ) -> Result<Self> {
        Self::with_flags(radius, height, Primitive::GENERATE_NORMALS, appearance)
    }

    /// `new Cone(float radius, float height, int primflags, Appearance ap)`.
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

    /// `new Cone(float radius, float height, int primflags, int xdivision, int ydivision,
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
        let style = Style::checked("Cone", radius, height, flags, xdivisions, ydivisions)?;
        // Java 3D mixes float and double here: height/ydiv and radius/ydiv are float divisions.
        let half = f64::from(height) / 2.0;
        let step_h = f64::from(height / ydivisions as f32);
        let tip_r = f64::from(radius / ydivisions as f32);
        let ring_y = half - step_h;
        let mut body = vec![cone_top(
            style,
            ring_y,
            tip_r,
            step_h,
            1.0 - 1.0 / f64::from(ydivisions),
        )?];
        if ydivisions > 1 {
            let (bottom, bottom_r) = (-half, f64::from(radius));
            body.push(band(
                style,
                Band {
                    bottom,
                    top: ring_y,
                    bottom_radius: bottom_r,
                    top_radius: tip_r,
                    rows: ydivisions - 1,
                    dv: 1.0 / f64::from(ydivisions),
                    normal_y: side_normal_y(bottom_r - tip_r, ring_y - bottom) * style.sign(),
                },
            )?);
        }
        let cap = disk(style, f64::from(radius), -half, !style.outside)?;
        let primitive = Primitive::assemble("Cone", flags, vec![body, vec![cap]], appearance)?;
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
        let c = Cone::new()?;
        let Some(body) = c.get_shape(Cone::BODY) else {
            panic!("no body")
        };
        assert_eq!(body.geometries_unchecked().len(), 1);
        let raw = body.geometries_unchecked()[0].raw();
        assert_eq!(raw.kind, GeometryKind::TriangleFans(vec![17]));
        assert_eq!(raw.coords[0], glam::Vec3::new(0.0, 1.0, 0.0));
        assert_eq!(raw.normals[0], glam::Vec3::Y);
        assert!(raw.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-6));
        assert_eq!((c.get_num_vertices(), c.get_num_triangles()), (34, 30));
        Ok(())
    }

    #[test]
    fn more_rows_add_a_strip_to_the_body() -> Result<()> {
        let c = Cone::with_divisions(
            1.0,
            2.0,
            Primitive::GENERATE_NORMALS | Primitive::GENERATE_TEXTURE_COORDS,
            8,
            3,
            None,
        )?;
        let Some(body) = c.get_shape(Cone::BODY) else {
            panic!("no body")
        };
        let geoms = body.geometries_unchecked();
        assert_eq!(geoms.len(), 2);
        let strip = geoms[1].raw();
        assert_eq!(strip.kind, GeometryKind::TriangleStrips(vec![36]));
        // The strip's last row (from vertex 18) ends at the fan's ring, in position and t.
        let fan = geoms[0].raw();
        assert!((strip.coords[18] - fan.coords[1]).length() < 1e-6);
        assert!((strip.coords[18].y - 1.0 / 3.0).abs() < 1e-6);
        assert!((strip.texcoords[18].y - fan.texcoords[1].y).abs() < 1e-6);
        assert!((strip.texcoords[0].y - 1.0 / 3.0).abs() < 1e-6);
        Ok(())
    }

    #[test]
    fn bad_parameters() {
        assert!(matches!(
            Cone::with_size(f32::NAN, 1.0),
            Err(J3dError::IllegalArgument(_))
        ));
        assert!(matches!(
            Cone::with_size(1.0, -2.0),
            Err(J3dError::IllegalArgument(_))
        ));
        assert!(matches!(
            Cone::with_divisions(1.0, 1.0, 0, 15, 0, None),
            Err(J3dError::IllegalArgument(_))
        ));
    }
}
