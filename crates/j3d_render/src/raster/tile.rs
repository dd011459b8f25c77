//! One tile of the canvas, drawn by one task: its bins' triangles, lines and points in
//! submission order, so a pixel never depends on the number of threads.

use super::binning::{BinEntry, LINE, POINT};
use super::fragment::{RasterInput, TileTarget};
use super::lines::{draw_line, draw_point};
use super::triangles::draw_triangle;

/// Rasterises every triangle of `bins` into `tile`; returns the number of fragments that
/// passed the depth test (what an OpenGL occlusion query counts).
pub fn raster_tile(
    input: &RasterInput,
    bins: &[&[BinEntry]],
    tile: &mut TileTarget,
    tile_max_depth: &mut f32,
) -> u64 {
    let mut fragments = 0;
    for bin in bins {
        for e in bin.iter() {
            let shape = e.shape as usize;
            if !tile.pass.draws(&input.states[shape]) {
                continue;
            }
            let buf = &input.buffers[shape];
            if e.tri & POINT != 0 {
                let p = buf.points[(e.tri & !POINT) as usize];
                fragments += draw_point(input, shape, buf, p, tile);
                continue;
            }
            if e.tri & LINE != 0 {
                let seg = buf.lines[(e.tri & !LINE) as usize];
                fragments += draw_line(input, shape, buf, seg, tile);
                // Depths only decrease, so the tile's depth bound stays valid.
                continue;
            }
            let tri = buf.tris[e.tri as usize];
            fragments += draw_triangle(input, shape, buf, tri, tile, tile_max_depth);
        }
    }
    fragments
}
