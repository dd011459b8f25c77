//! `Quadrics`: the surfaces of revolution Cylinder and Cone are made of (source: utils
//! geometry/Quadrics.java).
//!
//! All of them sample the circle at the angles `k·2π/xdiv − π/2`, so vertex `k = 0` lies at
//! −Z (the back) and the angle grows toward −X, +Z and +X. Outward-facing surfaces walk `k`
//! downward from `xdiv` to 0, inward-facing ones upward, which keeps the winding
//! counter-clockwise seen from the side the normals point to.

use super::geom_buffer::{BuiltGeometry, GeomBuffer, Topology, check_vertex_budget, tex_t};
use super::primitive::{Primitive, check_divisions, check_size};
use glam::{DVec2, DVec3};
use j3d_core::Result;
use std::f64::consts::{FRAC_PI_2, TAU};

/// What every quadric surface needs to know besides its shape.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Style {
    /// Segments around the axis (at least 1).
    pub(crate) xdiv: i32,
    /// The normals point away from the axis (false for `GENERATE_NORMALS_INWARD`).
    pub(crate) outside: bool,
    /// `GENERATE_TEXTURE_COORDS_Y_UP`.
    pub(crate) y_up: bool,
    /// The primitive flags (which attributes the geometry gets).
    pub(crate) flags: i32,
}

impl Style {
    /// Checks the parameters Cylinder and Cone share (IllegalArgument for a negative or
    /// non-finite radius or height, or fewer than 1 division) and derives the style.
    pub(crate) fn checked(
        class: &str,
        radius: f32,
        height: f32,
        flags: i32,
        xdiv: i32,
        ydiv: i32,
    ) -> Result<Self> {
        check_size(class, "radius", radius)?;
        check_size(class, "height", height)?;
        check_divisions(class, "xdivision", xdiv)?;
        check_divisions(class, "ydivision", ydiv)?;
        Ok(Self {
            xdiv,
            outside: flags & Primitive::GENERATE_NORMALS_INWARD == 0,
            y_up: flags & Primitive::GENERATE_TEXTURE_COORDS_Y_UP != 0,
            flags,
        })
    }

    /// +1 for outward normals, −1 for inward ones.
    pub(crate) fn sign(self) -> f64 {
        if self.outside { 1.0 } else { -1.0 }
    }

    /// The cosines and sines of the ring angles in walking order (`xdiv + 1` of them, the
    /// first and last at the same place).
    fn ring(self, outside: bool) -> impl Iterator<Item = (f64, f64)> {
        let dtheta = TAU / f64::from(self.xdiv);
        let n = self.xdiv;
        (0..=n).map(move |i| {
            let k = if outside { n - i } else { i };
            let a = f64::from(k) * dtheta - FRAC_PI_2;
            (a.cos(), a.sin())
        })
    }

    fn ring_len(self) -> u64 {
        u64::try_from(self.xdiv).unwrap_or(0) + 1
    }
}

/// `Quadrics.disk`: a fan at height `y`, normal ±Y, texture coordinates from the unit circle
/// centred at (0.5, 0.5). `outside` = the normal is +Y (a top cap); false gives −Y.
pub(crate) fn disk(style: Style, radius: f64, y: f64, outside: bool) -> Result<BuiltGeometry> {
    check_vertex_budget(
        &format!("a cap of {} divisions", style.xdiv),
        style.ring_len() + 1,
    )?;
    let sign = if outside { 1.0 } else { -1.0 };
    let normal = DVec3::new(0.0, sign, 0.0);
    let mut gb = GeomBuffer::new(Topology::Fans, style.ring_len() as usize + 1);
    gb.begin();
    gb.vertex(DVec3::new(0.0, y, 0.0), normal, DVec2::new(0.5, 0.5));
    for (c, s) in style.ring(outside) {
        let t = if outside {
            0.5 - s * 0.5
        } else {
            0.5 + s * 0.5
        };
        gb.vertex(
            DVec3::new(radius * c, y, radius * s),
            normal,
            DVec2::new(0.5 + c * 0.5, tex_t(t, style.y_up)),
        );
    }
    gb.end();
    gb.into_geometry(style.flags)
}

/// The shape of a [`band`]: a cylinder or truncated cone between two heights.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Band {
    /// The lower height.
    pub(crate) bottom: f64,
    /// The upper height.
    pub(crate) top: f64,
    /// The radius at `bottom`.
    pub(crate) bottom_radius: f64,
    /// The radius at `top`.
    pub(crate) top_radius: f64,
    /// Rows of quads between the two heights.
    pub(crate) rows: i32,
    /// The t step per row.
    pub(crate) dv: f64,
    /// The y component of every normal (0 for a cylinder; Java 3D passes it already signed).
    pub(crate) normal_y: f64,
}

/// `Quadrics.cylinder` and `Quadrics.coneBody`: one quad strip that climbs row by row (all
/// rows in a single strip, as Java 3D builds it), each row going once around the axis with
/// the upper vertex of each pair first. The normals are radial plus `normal_y` and are
/// normalised by the buffer. s runs from 0 at the first pair in steps of 1/xdiv; t rises by
/// `dv` per row from 0.
pub(crate) fn band(style: Style, b: Band) -> Result<BuiltGeometry> {
    let rows = u64::try_from(b.rows).unwrap_or(0);
    check_vertex_budget(
        &format!("a body of {}x{} divisions", style.xdiv, b.rows),
        rows.saturating_mul(2 * style.ring_len()),
    )?;
    let sign = style.sign();
    let dr = (b.top_radius - b.bottom_radius) / f64::from(b.rows);
    let dy = (b.top - b.bottom) / f64::from(b.rows);
    let du = 1.0 / f64::from(style.xdiv);
    let mut gb = GeomBuffer::new(Topology::Strips, (rows * 2 * style.ring_len()) as usize);
    let (mut t, mut py, mut r) = (0.0, b.bottom, b.bottom_radius);
    gb.begin();
    for _ in 0..b.rows {
        let qy = py + dy;
        let mut s = 0.0;
        for (pair, (px, pz)) in style.ring(style.outside).enumerate() {
            // Java 3D writes the first two pairs by hand (the second at s + du) and then
            // steps s from 2·du; this reproduces its rounding.
            let s_here = if pair == 1 { s + du } else { s };
            let normal = DVec3::new(px * sign, b.normal_y, pz * sign);
            gb.vertex(
                DVec3::new(px * (r + dr), qy, pz * (r + dr)),
                normal,
                DVec2::new(s_here, tex_t(t + b.dv, style.y_up)),
            );
            gb.vertex(
                DVec3::new(px * r, py, pz * r),
                normal,
                DVec2::new(s_here, tex_t(t, style.y_up)),
            );
            match pair {
                0 => {}
                1 => s += du * 2.0,
                _ => s += du,
            }
        }
        t += b.dv;
        py += dy;
        r += dr;
    }
    gb.end();
    gb.into_geometry(style.flags)
}

/// `Quadrics.coneTop`: a fan from the apex at `bottom + height` (tex (0.5, 1)) to a ring of
/// `radius` at `bottom` (tex t = `t`), with normals (cos, r/h, sin) that the buffer
/// normalises (the apex normal becomes (0, ±1, 0)).
pub(crate) fn cone_top(
    style: Style,
    bottom: f64,
    radius: f64,
    height: f64,
    t: f64,
) -> Result<BuiltGeometry> {
    check_vertex_budget(
        &format!("a cap of {} divisions", style.xdiv),
        style.ring_len() + 1,
    )?;
    let sign = style.sign();
    let normal_y = side_normal_y(radius, height) * sign;
    let du = 1.0 / f64::from(style.xdiv);
    let mut gb = GeomBuffer::new(Topology::Fans, style.ring_len() as usize + 1);
    gb.begin();
    let apex_t = if style.y_up { 0.0 } else { 1.0 };
    gb.vertex(
        DVec3::new(0.0, bottom + height, 0.0),
        DVec3::new(0.0, normal_y, 0.0),
        DVec2::new(0.5, apex_t),
    );
    let mut s = 0.0;
    for (px, pz) in style.ring(style.outside) {
        let normal = DVec3::new(px * sign, normal_y, pz * sign);
        gb.vertex(
            DVec3::new(px * radius, bottom, pz * radius),
            normal,
            DVec2::new(s, tex_t(t, style.y_up)),
        );
        s += du;
    }
    gb.end();
    gb.into_geometry(style.flags)
}

/// The y part of a cone side's normal before normalisation: radius over height. A cone of
/// zero height is a flat disc, whose normal is the limit (0, 1, 0): a very large finite
/// value gives exactly that after normalisation, where Java 3D would produce NaN normals.
pub(crate) fn side_normal_y(dr: f64, dh: f64) -> f64 {
    let n = dr / dh;
    if n.is_finite() { n } else { 1e30 }
}
