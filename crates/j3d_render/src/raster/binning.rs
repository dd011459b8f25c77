//! Binning: which triangles touch which 64×64 tile. The shapes are split into a few
//! contiguous groups that are binned in parallel, each into its own lists; a tile then
//! reads the groups' lists in order, so it still sees its triangles in submission order
//! whatever the number of groups.

use super::assembly::ShapeBuffers;
use super::coverage::{pixel_centres_within, point_span};
use super::state::DrawState;
use crate::framebuffer::TILE;
use rayon::prelude::*;

/// Marks a bin entry as a line segment (the index is then into the shape's lines).
pub const LINE: u32 = 1 << 31;
/// Marks a bin entry as a point (the index is then into the shape's points).
pub const POINT: u32 = 1 << 30;

/// A reference from a tile's bin to a triangle (or, with [`LINE`], a line segment).
#[derive(Clone, Copy, Debug)]
pub struct BinEntry {
    /// Index of the shape.
    pub shape: u32,
    /// Index of the triangle in that shape's buffers.
    pub tri: u32,
}

/// The most groups binned in parallel.
pub const MAX_GROUPS: usize = 8;

/// Per group, per tile, the triangles in order. Kept between frames to reuse the memory.
#[derive(Default)]
pub struct Bins {
    groups: Vec<Vec<Vec<BinEntry>>>,
    used: usize,
}

impl Bins {
    /// Bins every triangle of `buffers` for a canvas of `width × height` pixels.
    pub fn fill(
        &mut self,
        buffers: &[ShapeBuffers],
        states: &[DrawState],
        width: u32,
        height: u32,
    ) {
        let tiles_x = (width as usize).div_ceil(TILE);
        let tiles = tiles_x * (height as usize).div_ceil(TILE);
        let groups = rayon::current_num_threads()
            .clamp(1, MAX_GROUPS)
            .min(buffers.len().max(1));
        // Contiguous ranges of shapes with about the same number of triangles each.
        let total: usize = buffers.iter().map(|b| b.tris.len()).sum();
        let mut ranges: [std::ops::Range<usize>; MAX_GROUPS] = Default::default();
        let (mut used, mut start, mut acc) = (0, 0, 0);
        for (i, b) in buffers.iter().enumerate() {
            acc += b.tris.len();
            if acc * groups >= total * (used + 1) && used + 1 < groups {
                ranges[used] = start..i + 1;
                used += 1;
                start = i + 1;
            }
        }
        ranges[used] = start..buffers.len();
        self.used = used + 1;
        if self.groups.len() < self.used {
            self.groups.resize_with(self.used, Vec::new);
        }
        self.groups[..self.used]
            .par_iter_mut()
            .zip(&ranges[..self.used])
            .for_each(|(lists, range)| {
                lists.resize_with(tiles, Vec::new);
                for l in lists.iter_mut() {
                    l.clear();
                }
                for si in range.clone() {
                    bin_shape(si, &buffers[si], &states[si], lists, tiles_x, width, height);
                }
            });
    }

    /// The lists of tile `t`, one per group, in submission order.
    pub fn tile(&self, t: usize) -> [&[BinEntry]; MAX_GROUPS] {
        std::array::from_fn(|g| {
            if g < self.used {
                self.groups[g][t].as_slice()
            } else {
                &[]
            }
        })
    }
}

fn bin_shape(
    si: usize,
    buf: &ShapeBuffers,
    state: &DrawState,
    lists: &mut [Vec<BinEntry>],
    tiles_x: usize,
    width: u32,
    height: u32,
) {
    for (ti, t) in buf.tris.iter().enumerate() {
        let s = t.v.map(|i| buf.screen[i as usize]);
        let (min_x, max_x) = (
            s[0].fx.min(s[1].fx).min(s[2].fx) as i64,
            s[0].fx.max(s[1].fx).max(s[2].fx) as i64,
        );
        let (min_y, max_y) = (
            s[0].fy.min(s[1].fy).min(s[2].fy) as i64,
            s[0].fy.max(s[1].fy).max(s[2].fy) as i64,
        );
        // The pixels whose centres lie in the bounding box; none means nothing to draw.
        let (x0, x1) = pixel_centres_within(min_x, max_x);
        let (y0, y1) = pixel_centres_within(min_y, max_y);
        let (x0, x1) = (x0.max(0), x1.min(width as i64 - 1));
        let (y0, y1) = (y0.max(0), y1.min(height as i64 - 1));
        if x0 > x1 || y0 > y1 {
            continue;
        }
        let entry = BinEntry {
            shape: si as u32,
            tri: ti as u32,
        };
        for ty in y0 as usize / TILE..=y1 as usize / TILE {
            for tx in x0 as usize / TILE..=x1 as usize / TILE {
                lists[ty * tiles_x + tx].push(entry);
            }
        }
    }
    for (pi, &p) in buf.points.iter().enumerate() {
        let v = buf.screen[p as usize];
        if !(v.x.is_finite() && v.y.is_finite()) {
            continue;
        }
        // The pixels of the point's square (see lines::point_span).
        let (x0, x1) = point_span(v.x, state.point_size);
        let (y0, y1) = point_span(v.y, state.point_size);
        let (x0, x1) = (x0.max(0), x1.min(width as i64 - 1));
        let (y0, y1) = (y0.max(0), y1.min(height as i64 - 1));
        if x0 > x1 || y0 > y1 {
            continue;
        }
        let entry = BinEntry {
            shape: si as u32,
            tri: POINT | pi as u32,
        };
        for ty in y0 as usize / TILE..=y1 as usize / TILE {
            for tx in x0 as usize / TILE..=x1 as usize / TILE {
                lists[ty * tiles_x + tx].push(entry);
            }
        }
    }
    for (li, l) in buf.lines.iter().enumerate() {
        let (a, b) = (buf.screen[l[0] as usize], buf.screen[l[1] as usize]);
        // Every pixel the segment passes through (generous by one pixel at each end, and by
        // half the width across).
        let grow = 1 + state.line_width as i64 / 2;
        let x0 = (a.x.min(b.x).floor() as i64 - grow).max(0);
        let x1 = (a.x.max(b.x).floor() as i64 + grow).min(width as i64 - 1);
        let y0 = (a.y.min(b.y).floor() as i64 - grow).max(0);
        let y1 = (a.y.max(b.y).floor() as i64 + grow).min(height as i64 - 1);
        if !(a.x.is_finite() && b.x.is_finite() && a.y.is_finite() && b.y.is_finite())
            || x0 > x1
            || y0 > y1
        {
            continue;
        }
        let entry = BinEntry {
            shape: si as u32,
            tri: LINE | li as u32,
        };
        for ty in y0 as usize / TILE..=y1 as usize / TILE {
            for tx in x0 as usize / TILE..=x1 as usize / TILE {
                lists[ty * tiles_x + tx].push(entry);
            }
        }
    }
}
