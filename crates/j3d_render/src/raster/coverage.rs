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

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether the pixel centre (x + ½, y + ½) is inside the triangle with these snapped
    /// corners (wound with positive area), by its edge functions.
    fn covers(fx: [i64; 3], fy: [i64; 3], x: i64, y: i64) -> bool {
        let (edges, _) = edge_functions(fx, fy).expect("has area");
        let (px, py) = (x * SUBPIXEL + SUBPIXEL / 2, y * SUBPIXEL + SUBPIXEL / 2);
        edges.iter().all(|e| e.at(px, py) >= 0)
    }

    #[test]
    fn snapping_rounds_half_away_from_zero_to_the_sub_pixel_grid() {
        assert_eq!(snap(1.0), 256);
        assert_eq!(snap(0.5 / 256.0), 1);
        assert_eq!(snap(-0.5 / 256.0), -1);
        assert_eq!(snap(0.49 / 256.0), 0);
        assert_eq!(snap(-2.75), -704);
    }

    #[test]
    fn pixel_centres_within_a_range() {
        // [0.5, 2.5] pixels holds the centres of pixels 0, 1 and 2 (both ends included).
        assert_eq!(pixel_centres_within(128, 640), (0, 2));
        // [0.6, 1.4] holds no centre: the first is after the last.
        let (a, b) = pixel_centres_within(154, 358);
        assert!(a > b);
        // Negative coordinates round towards −∞: [−1.5, −0.5] holds pixels −2 and −1.
        assert_eq!(pixel_centres_within(-384, -128), (-2, -1));
    }

    #[test]
    fn a_shared_edge_is_drawn_exactly_once() {
        // The square (0, 0)–(4, 4) pixels cut along its diagonal, whose centres (k + ½, k + ½)
        // lie exactly on the shared edge: the top-left rule gives each to one triangle.
        let s = SUBPIXEL;
        let (a, b, c, d) = ((0, 0), (4 * s, 0), (4 * s, 4 * s), (0, 4 * s));
        // Wound with positive area in y-down coordinates.
        let upper = ([a.0, b.0, c.0], [a.1, b.1, c.1]);
        let lower = ([a.0, c.0, d.0], [a.1, c.1, d.1]);
        for y in 0..4 {
            for x in 0..4 {
                let n = [upper, lower]
                    .iter()
                    .filter(|(fx, fy)| covers(*fx, *fy, x, y))
                    .count();
                assert_eq!(n, 1, "pixel ({x}, {y})");
            }
        }
    }

    #[test]
    fn a_triangle_without_area_has_no_edge_functions() {
        assert!(edge_functions([0, 256, 512], [0, 256, 512]).is_none());
        // The other winding has negative area: the caller winds triangles first.
        assert!(edge_functions([0, 0, 256], [0, 256, 0]).is_none());
    }

    #[test]
    fn points_cover_a_square_of_their_size() {
        // Odd sizes centre on the pixel holding the point, even ones on the nearest corner.
        assert_eq!(point_span(10.3, 1), (10, 10));
        assert_eq!(point_span(10.3, 3), (9, 11));
        assert_eq!(point_span(10.3, 2), (9, 10));
        assert_eq!(point_span(10.7, 2), (10, 11));
    }
}
