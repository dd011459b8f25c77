//! Which pixels a primitive covers: the rules that the binner, the rasterizer and the probe
//! must agree on exactly.
//!
//! * Vertices are snapped to 1/256 pixel ([`snap`]) and tested with exact integer edge
//!   functions at pixel centres.
//! * The **top-left rule** decides pixels exactly on an edge, so an edge shared by two
//!   triangles is drawn exactly once.
//! * A point of size s covers an s × s square ([`point_span`]).

/// Sub-pixel precision: vertices are snapped to 1/256 of a pixel.
pub const SUBPIXEL: i64 = 256;

/// Snaps a window coordinate to the rasterizer's 1/256-pixel grid (the guard band keeps it
/// well inside i32; `as` saturates anything else). Same as `round()`, without a libm call.
#[inline]
pub fn snap(v: f32) -> i32 {
    let s = v * SUBPIXEL as f32;
    (s + 0.5f32.copysign(s)) as i32
}

/// Floor division (rounding towards −∞).
#[inline]
fn floor_div(a: i64, b: i64) -> i64 {
    a.div_euclid(b)
}

/// The first and last pixel (inclusive) whose centre k + ½ lies in `[min, max]`, given in
/// sub-pixel units: the binner and the rasterizer must agree on it exactly.
#[inline]
pub fn pixel_centres_within(min: i64, max: i64) -> (i64, i64) {
    let half = SUBPIXEL / 2;
    (
        floor_div(min - half + SUBPIXEL - 1, SUBPIXEL),
        floor_div(max - half, SUBPIXEL),
    )
}

/// The first and last pixel (inclusive) along one axis of a point of `size` pixels at
/// window coordinate `c`: centred on the pixel that holds `c` for odd sizes, on the pixel
/// corner nearest `c` for even sizes (OpenGL's non-antialiased points).
#[inline]
pub fn point_span(c: f32, size: u32) -> (i64, i64) {
    let s = size as i64;
    if s % 2 == 1 {
        let p = c.floor() as i64;
        (p - (s - 1) / 2, p + (s - 1) / 2)
    } else {
        let corner = (c + 0.5).floor() as i64;
        (corner - s / 2, corner + s / 2 - 1)
    }
}

/// One edge function `E(P) = A·Px + B·Py + C` (positive inside) in 1/256-pixel units.
#[derive(Clone, Copy)]
pub struct Edge {
    /// A: the step per sub-pixel unit along x.
    pub a: i64,
    /// B: the step per sub-pixel unit along y.
    pub b: i64,
    /// C, with the top-left rule's bias.
    pub c: i64,
}

impl Edge {
    /// The edge from (xa, ya) to (xb, yb), in sub-pixel units.
    #[inline]
    pub fn new(xa: i64, ya: i64, xb: i64, yb: i64) -> Edge {
        let a = ya - yb;
        let b = xb - xa;
        // Top-left rule: a pixel centre on the edge belongs to the triangle only for a left
        // edge (interior to the right, A > 0) or a top edge (horizontal, interior below).
        let top_left = a > 0 || (a == 0 && b > 0);
        let c = -b * ya - a * xa - if top_left { 0 } else { 1 };
        Edge { a, b, c }
    }

    /// The value at (px, py), in sub-pixel units.
    #[inline]
    pub fn at(&self, px: i64, py: i64) -> i64 {
        self.a * px + self.b * py + self.c
    }
}

/// The edge functions of a triangle wound with positive area, opposite vertices 0, 1 and 2
/// (so edge k's value over the area is vertex k's barycentric weight), and twice the area;
/// `None` for a triangle with no area.
#[inline]
pub fn edge_functions(fx: [i64; 3], fy: [i64; 3]) -> Option<([Edge; 3], i64)> {
    let area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
    (area > 0).then(|| {
        (
            [
                Edge::new(fx[1], fy[1], fx[2], fy[2]),
                Edge::new(fx[2], fy[2], fx[0], fy[0]),
                Edge::new(fx[0], fy[0], fx[1], fy[1]),
            ],
            area,
        )
    })
}
