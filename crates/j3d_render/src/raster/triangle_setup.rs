//! Triangle setup: a triangle's snapped vertices turned into its three edge functions, the
//! pixels of the tile it can cover, and the planes of depth, 1/w and fog; and the walk of
//! its edges row by row that gives each row's covered span with integers only.

use super::assembly::{ShapeBuffers, Tri};
use super::coverage::{Edge, SUBPIXEL, edge_functions, pixel_centres_within};
use super::fragment::TileTarget;
use crate::framebuffer::TILE;

/// A triangle's fragment at pixel (x, y), when the triangle covers the pixel's centre (with
/// the same snapped coordinates and top-left rule as the rasterizer): its window depth and
/// the perspective-correct weights of its three vertices.
pub fn fragment_at(buf: &ShapeBuffers, tri: &Tri, x: i64, y: i64) -> Option<(f32, [f32; 3])> {
    let s = tri.v.map(|i| buf.screen[i as usize]);
    let (fx, fy) = (s.map(|v| v.fx as i64), s.map(|v| v.fy as i64));
    let (edges, area) = edge_functions(fx, fy)?;
    let (px, py) = (x * SUBPIXEL + SUBPIXEL / 2, y * SUBPIXEL + SUBPIXEL / 2);
    let e = edges.map(|edge| edge.at(px, py));
    if e.iter().any(|&v| v < 0) {
        return None;
    }
    let inv_area = 1.0 / area as f32;
    let (l1, l2) = (e[1] as f32 * inv_area, e[2] as f32 * inv_area);
    let l0 = 1.0 - l1 - l2;
    let z = s[0].z + (s[1].z - s[0].z) * l1 + (s[2].z - s[0].z) * l2;
    let w = s.map(|v| v.inv_w);
    let q = 1.0 / (l0 * w[0] + l1 * w[1] + l2 * w[2]);
    let (p1, p2) = (l1 * w[1] * q, l2 * w[2] * q);
    Some((z, [1.0 - p1 - p2, p1, p2]))
}

/// The smallest integer k with `e + step·k ≥ 0` for `step > 0`, that is ⌈−e/step⌉ (negative
/// when e ≥ step): a float estimate, corrected to the exact integer answer (an i64 division
/// costs several times more).
#[inline]
fn first_inside(e: i64, step: i64) -> i64 {
    // Truncation is within one of the ceiling, and the division within one more.
    let mut k = ((-e) as f64 / step as f64) as i64;
    while e + step * k < 0 {
        k += 1;
    }
    while e + step * (k - 1) >= 0 {
        k -= 1;
    }
    k
}

/// One edge's bound on the covered span, walked row by row with integers only: at each
/// row `x0 + k` is the first column inside a left edge (or the first outside a right
/// edge), with remainder `r = value(x0 + k) ∈ [0, step)`. Moving down a row adds `B·256` to
/// the edge value, which moves k by the precomputed whole part `dk` and r by the rest `dr`.
#[derive(Clone, Copy)]
pub enum EdgeWalk {
    /// The edge limits the span on the left (x ≥ x0 + k).
    Left {
        k: i64,
        r: i64,
        step: i64,
        dk: i64,
        dr: i64,
    },
    /// The edge limits the span on the right (x < x0 + k).
    Right {
        k: i64,
        r: i64,
        step: i64,
        dk: i64,
        dr: i64,
    },
    /// A horizontal edge: every row is inside or outside as a whole (value at the row start).
    Flat { value: i64, dy: i64 },
}

impl EdgeWalk {
    /// The walk of edge `e` over columns from `x0`, starting on the row whose value at
    /// column x0 is `e_row`; `more_rows` is false when there is only this row (then the
    /// per-row steps are not needed).
    #[inline]
    pub fn new(e: &Edge, e_row: i64, more_rows: bool) -> EdgeWalk {
        let dy = e.b * SUBPIXEL;
        let step = e.a * SUBPIXEL;
        let start = |value: i64, step: i64, dy: i64| {
            let k = first_inside(value, step);
            // ⌊dy/step⌋ = −⌈−dy/step⌉, the same exact division first_inside makes.
            let dk = if more_rows {
                -first_inside(dy, step)
            } else {
                0
            };
            (k, value + step * k, dk, dy - dk * step)
        };
        if step > 0 {
            let (k, r, dk, dr) = start(e_row, step, dy);
            EdgeWalk::Left {
                k,
                r,
                step,
                dk: -dk,
                dr,
            }
        } else if step < 0 {
            // x is inside while value + step·(x − x0) ≥ 0, i.e. −value − 1 + (−step)·(x − x0) < 0.
            let (k, r, dk, dr) = start(-e_row - 1, -step, -dy);
            EdgeWalk::Right {
                k,
                r,
                step: -step,
                dk: -dk,
                dr,
            }
        } else {
            EdgeWalk::Flat { value: e_row, dy }
        }
    }

    /// Narrows [lo, hi) on the current row.
    #[inline]
    pub fn clip(&self, x0: i64, lo: &mut i64, hi: &mut i64) {
        match *self {
            EdgeWalk::Left { k, .. } => *lo = (*lo).max(x0 + k),
            EdgeWalk::Right { k, .. } => *hi = (*hi).min(x0 + k),
            EdgeWalk::Flat { value, .. } => {
                if value < 0 {
                    *hi = *lo;
                }
            }
        }
    }

    /// Moves to the next row.
    #[inline]
    pub fn next_row(&mut self) {
        match self {
            EdgeWalk::Left { k, r, step, dk, dr } | EdgeWalk::Right { k, r, step, dk, dr } => {
                *k += *dk;
                *r += *dr;
                if *r >= *step {
                    *r -= *step;
                    *k -= 1;
                }
            }
            EdgeWalk::Flat { value, dy } => *value += *dy,
        }
    }
}

/// A triangle set up for one tile.
pub struct Setup {
    /// The three edge functions, opposite vertices 0, 1 and 2.
    pub edges: [Edge; 3],
    /// 1 / (twice the area), in sub-pixel units.
    pub inv_area: f32,
    /// First column (inclusive) of the pixels to visit.
    pub x_lo: i64,
    /// Last column (exclusive).
    pub x_hi: i64,
    /// First row (inclusive).
    pub y_lo: i64,
    /// Last row (exclusive).
    pub y_hi: i64,
    /// Window depth at the three vertices.
    pub z: [f32; 3],
    /// 1/w at the three vertices.
    pub inv_w: [f32; 3],
    /// The three w differ, so attributes need the perspective correction.
    pub perspective: bool,
    /// Every pixel of the rectangle [x_lo, x_hi) × [y_lo, y_hi) is inside the triangle.
    pub covers_rect: bool,
    /// Fog depth at the three vertices.
    pub fog: [f32; 3],
}

/// Sets triangle `tri` up for `tile`; `None` when it covers no pixel centre of the tile
/// (or has no area).
#[inline]
pub fn setup(
    buf: &ShapeBuffers,
    tri: &Tri,
    tile: &TileTarget,
    width: u32,
    height: u32,
) -> Option<Setup> {
    let s = tri.v.map(|i| buf.screen[i as usize]);
    let fx = s.map(|v| v.fx as i64);
    let fy = s.map(|v| v.fy as i64);
    // Pixels whose centre (x + ½) lies within the bounding box, limited to tile and canvas
    // (most tiny triangles cover no pixel centre and stop here).
    let (min_x, max_x) = (fx[0].min(fx[1]).min(fx[2]), fx[0].max(fx[1]).max(fx[2]));
    let (min_y, max_y) = (fy[0].min(fy[1]).min(fy[2]), fy[0].max(fy[1]).max(fy[2]));
    let tx1 = (tile.x0 as i64 + TILE as i64).min(width as i64);
    let ty1 = (tile.y0 as i64 + TILE as i64).min(height as i64);
    let (px0, px1) = pixel_centres_within(min_x, max_x);
    let (py0, py1) = pixel_centres_within(min_y, max_y);
    let (x_lo, x_hi) = (px0.max(tile.x0 as i64), (px1 + 1).min(tx1));
    let (y_lo, y_hi) = (py0.max(tile.y0 as i64), (py1 + 1).min(ty1));
    if x_lo >= x_hi || y_lo >= y_hi {
        return None;
    }
    let (edges, area) = edge_functions(fx, fy)?;
    let inv_w = s.map(|v| v.inv_w);
    // When the four corner pixels are inside every edge, so is the whole rectangle (edge
    // functions are linear): then no row needs its span solved.
    let centre = |x: i64, y: i64| (x * SUBPIXEL + SUBPIXEL / 2, y * SUBPIXEL + SUBPIXEL / 2);
    let corners = [
        centre(x_lo, y_lo),
        centre(x_hi - 1, y_lo),
        centre(x_lo, y_hi - 1),
        centre(x_hi - 1, y_hi - 1),
    ];
    let covers_rect = corners
        .iter()
        .all(|&(px, py)| edges.iter().all(|e| e.at(px, py) >= 0));
    Some(Setup {
        edges,
        inv_area: 1.0 / area as f32,
        x_lo,
        x_hi,
        y_lo,
        y_hi,
        z: s.map(|v| v.z),
        perspective: !(inv_w[0] == inv_w[1] && inv_w[1] == inv_w[2]),
        inv_w,
        covers_rect,
        fog: tri.v.map(|i| buf.verts[i as usize].fog),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_inside_is_the_exact_ceiling() {
        for e in -2000..2000i64 {
            for step in [1i64, 3, 7, 256, 1000] {
                let k = first_inside(e, step);
                // ⌈−e/step⌉, by exact integer arithmetic.
                let want = (-e).div_euclid(step) + i64::from((-e).rem_euclid(step) != 0);
                assert_eq!(k, want, "e = {e}, step = {step}");
            }
        }
    }

    #[test]
    fn the_edge_walk_gives_every_row_the_span_a_brute_force_test_gives() {
        // Triangles with steep, shallow, left, right and horizontal edges, in sub-pixels.
        let triangles: [([i64; 3], [i64; 3]); 4] = [
            ([300, 5000, 1200], [200, 1900, 7000]),
            ([0, 9000, 4000], [0, 100, 300]),
            ([2000, 2000, 100], [100, 6000, 3000]),
            ([100, 7000, 100], [100, 100, 5000]),
        ];
        for (fx, fy) in triangles {
            let Some((edges, _)) = edge_functions(fx, fy) else {
                // Wound the other way: the same triangle, the other order.
                let (edges, _) = edge_functions([fx[0], fx[2], fx[1]], [fy[0], fy[2], fy[1]])
                    .expect("one winding has positive area");
                check(&edges);
                continue;
            };
            check(&edges);
        }

        fn check(edges: &[Edge; 3]) {
            let (x0, x1, y0, y1) = (0i64, 40i64, 0i64, 30i64);
            let half = SUBPIXEL / 2;
            let (px0, py0) = (x0 * SUBPIXEL + half, y0 * SUBPIXEL + half);
            let mut walks = edges.map(|e| EdgeWalk::new(&e, e.at(px0, py0), true));
            for y in y0..y1 {
                let (mut lo, mut hi) = (x0, x1);
                for w in walks.iter_mut() {
                    w.clip(x0, &mut lo, &mut hi);
                    w.next_row();
                }
                let py = y * SUBPIXEL + half;
                let inside: Vec<i64> = (x0..x1)
                    .filter(|x| edges.iter().all(|e| e.at(x * SUBPIXEL + half, py) >= 0))
                    .collect();
                let walked: Vec<i64> = (lo..hi).collect();
                assert_eq!(walked, inside, "row {y}");
            }
        }
    }
}
