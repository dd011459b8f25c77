//! `com.sun.j3d.utils.geometry.Sphere`.

use super::geom_buffer::{GeomBuffer, Topology, check_vertex_budget};
use super::primitive::{Primitive, check_size, primitive_handle};
use glam::{DVec2, DVec3};
use j3d_core::{Appearance, Result};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// A sphere centred at the origin, with Y as the polar axis (Java 3D's `Sphere`).
///
/// The mesh is made of 8 octant patches (upper and lower half of each quadrant of
/// longitude, starting at +X and turning toward +Z). Each patch has `n/4` rows of triangle
/// strips; row `i` (counted from the pole) has `i` segments, so strip lengths are
/// 3, 5, 7, … and the whole sphere is one `TriangleStripArray`. With the default 16
/// divisions that is 192 vertices and 128 triangles.
///
/// * Vertex: polar angle θ from +Y, azimuth δ from +X toward +Z, position
///   `r·(sinθ cosδ, cosθ, sinθ sinδ)`, normal the same direction (negated with
///   `GENERATE_NORMALS_INWARD`).
/// * Texture coordinates (with `GENERATE_TEXTURE_COORDS`): `s = 0.75 − δ/2π`,
///   `t = 1 − θ/π` (`θ/π` with INWARD; `GENERATE_TEXTURE_COORDS_Y_UP` flips t).
#[derive(Clone, Debug)]
pub struct Sphere {
    primitive: Primitive,
    radius: f32,
    divisions: i32,
}

primitive_handle!(Sphere);

impl Sphere {
    /// The part id of the only part.
    pub const BODY: usize = 0;
    /// The divisions of the constructors that take none (`MID_REZ_DIV`; the javadoc says 15).
    pub const DEFAULT_DIVISIONS: i32 = 16;

    /// `new Sphere()`: radius 1, normals, 16 divisions, default appearance.
    pub fn new() -> Result<Self> {
        Self::with_radius(1.0)
    }

    /// `new Sphere(float radius)`.
    pub fn with_radius(radius: f32) -> Result<Self> {
        Self::with_appearance(radius, None)
    }

    /// `new Sphere(float radius, Appearance ap)`; `None` gives the default appearance.
    pub fn with_appearance(radius: f32, appearance: Option<Appearance>) -> Result<Self> {
        Self::with_flags(radius, Primitive::GENERATE_NORMALS, appearance)
    }

    /// `new Sphere(float radius, int primflags, Appearance ap)`.
    pub fn with_flags(radius: f32, flags: i32, appearance: Option<Appearance>) -> Result<Self> {
        Self::with_divisions(radius, flags, Self::DEFAULT_DIVISIONS, appearance)
    }

    /// `new Sphere(float radius, int primflags, int divisions, Appearance ap)`.
    ///
    /// The divisions (segments around the equator) are rounded up to a multiple of 4; fewer
    /// than 4 become 4. IllegalArgument for a negative or non-finite radius; ResourceLimit
    /// for more vertices than [`j3d_core::Budget::geometry_vertices`] (checked before
    /// anything is allocated).
    pub fn with_divisions(
        radius: f32,
        flags: i32,
        divisions: i32,
        appearance: Option<Appearance>,
    ) -> Result<Self> {
        check_size("Sphere", "radius", radius)?;
        let n = effective_divisions(divisions);
        let nstep = n / 4;
        // 8 patches, each with rows of 2i + 1 vertices for i = 1..=nstep.
        let vertex_count = 8 * nstep * (nstep + 2);
        check_vertex_budget(&format!("Sphere with {divisions} divisions"), vertex_count)?;
        let mut gb = GeomBuffer::new(Topology::Strips, vertex_count as usize);
        let sign = if flags & Primitive::GENERATE_NORMALS_INWARD != 0 {
            -1.0
        } else {
            1.0
        };
        let patch = Patch {
            sign,
            nstep,
            radius: f64::from(radius),
        };
        for quadrant in 0..4 {
            let start = f64::from(quadrant) * PI / 2.0;
            let end = f64::from(quadrant + 1) * PI / 2.0;
            patch.build(&mut gb, start, end, true);
            patch.build(&mut gb, start, end, false);
        }
        if flags & Primitive::GENERATE_TEXTURE_COORDS_Y_UP != 0 {
            gb.flip_texture_t();
        }
        let body = gb.into_geometry(flags)?;
        let primitive = Primitive::assemble("Sphere", flags, vec![vec![body]], appearance)?;
        Ok(Self {
            primitive,
            radius,
            divisions,
        })
    }

    /// `getRadius()`.
    pub fn get_radius(&self) -> f32 {
        self.radius
    }

    /// `getDivisions()`: the value passed to the constructor (before rounding up).
    pub fn get_divisions(&self) -> i32 {
        self.divisions
    }
}

/// The divisions actually tessellated: `divisions` rounded up to a multiple of 4, at least 4.
fn effective_divisions(divisions: i32) -> u64 {
    let d = u64::try_from(divisions).unwrap_or(0).max(4);
    d.div_ceil(4) * 4
}

/// The parameters shared by the 8 octant patches.
struct Patch {
    /// +1, or −1 for inward normals.
    sign: f64,
    /// Rows per patch (n / 4).
    nstep: u64,
    radius: f64,
}

impl Patch {
    /// `Sphere.buildQuadrant`: the rows of the octant between azimuths `start` and `end`, on
    /// the upper or the lower hemisphere, each row one triangle strip.
    fn build(&self, gb: &mut GeomBuffer, start: f64, end: f64, upper: bool) {
        let (sign, radius) = (self.sign, self.radius);
        let rows = self.nstep as f64;
        let (dt, mut theta, pole_y, left_to_right) = if upper {
            let dt = PI / (2.0 * rows);
            (dt, dt, 1.0, sign > 0.0)
        } else {
            let dt = -PI / (2.0 * rows);
            (dt, PI + dt, -1.0, sign < 0.0)
        };
        let tex_t = |theta: f64| {
            if sign > 0.0 {
                1.0 - theta / PI
            } else {
                theta / PI
            }
        };
        for i in 1..=self.nstep {
            let (h, r) = (theta.cos(), theta.sin());
            let t = tex_t(theta);
            let row_len = 2 * i as usize;
            let ds = (end - start) / i as f64;
            let ring = |gb: &mut GeomBuffer, delta: f64| {
                let (vx, vz) = (r * delta.cos(), r * delta.sin());
                gb.vertex(
                    DVec3::new(vx * radius, h * radius, vz * radius),
                    DVec3::new(vx * sign, h * sign, vz * sign),
                    DVec2::new(0.75 - delta / TAU, t),
                );
            };
            // After each new vertex of this row comes its partner from the previous row, or
            // the pole for the first row.
            let partner = |gb: &mut GeomBuffer| {
                if i > 1 {
                    gb.repeat_vertex(gb.len() - row_len);
                } else {
                    gb.vertex(
                        DVec3::new(0.0, pole_y * radius, 0.0),
                        DVec3::new(0.0, sign * pole_y, 0.0),
                        DVec2::new(0.75 - (start + end) / (4.0 * PI), tex_t(theta - dt)),
                    );
                }
            };
            gb.begin();
            if left_to_right {
                let mut delta = start;
                for _ in 0..i {
                    ring(gb, delta);
                    partner(gb);
                    delta += ds;
                }
                // The last vertex uses the exact end azimuth, not the accumulated one.
                ring(gb, end);
            } else {
                let mut delta = end;
                for _ in 0..i {
                    ring(gb, delta);
                    partner(gb);
                    delta -= ds;
                }
                ring(gb, start);
            }
            gb.end();
            theta = if i < self.nstep {
                theta + dt
            } else {
                FRAC_PI_2
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use j3d_core::{GeometryKind, J3dError};

    #[test]
    fn divisions_round_up_to_multiples_of_four() {
        let cases = [
            (i32::MIN, 4),
            (-3, 4),
            (0, 4),
            (3, 4),
            (4, 4),
            (5, 8),
            (10, 12),
            (15, 16),
            (16, 16),
            (31, 32),
        ];
        for (given, expected) in cases {
            assert_eq!(effective_divisions(given), expected, "divisions {given}");
        }
    }

    #[test]
    fn default_sphere_layout() -> Result<()> {
        let s = Sphere::new()?;
        assert_eq!(s.get_divisions(), 16);
        assert_eq!((s.get_num_vertices(), s.get_num_triangles()), (192, 128));
        let g = s
            .get_shape(Sphere::BODY)
            .and_then(|b| b.geometries_unchecked().into_iter().next());
        let Some(g) = g else {
            panic!("the body has no geometry")
        };
        let strips: Vec<usize> = [3, 5, 7, 9].repeat(8);
        assert_eq!(g.kind(), GeometryKind::TriangleStrips(strips));
        assert!(s.get_shape(1).is_none());
        Ok(())
    }

    #[test]
    fn bad_radius_is_rejected() {
        for r in [-1.0, f32::NAN, f32::INFINITY] {
            assert!(
                matches!(Sphere::with_radius(r), Err(J3dError::IllegalArgument(_))),
                "radius {r}"
            );
        }
        assert!(matches!(
            Sphere::with_divisions(1.0, Primitive::GENERATE_NORMALS, i32::MAX, None),
            Err(J3dError::ResourceLimit(_))
        ));
    }

    #[test]
    fn a_sphere_over_the_vertex_budget_is_refused_before_it_is_built() {
        // 5780 divisions: 16.7 million vertices, 3.6 GB while built; refused at once.
        let e = Sphere::with_divisions(0.5, Primitive::GENERATE_NORMALS, 5780, None).unwrap_err();
        assert_eq!(
            e.to_string(),
            "resource limit: Sphere with 5780 divisions needs 16727320 vertices, more than the \
             4194304 one geometry may have (Budget::geometry_vertices)"
        );
        assert!(Sphere::with_divisions(0.5, Primitive::GENERATE_NORMALS, 64, None).is_ok());
    }
}
