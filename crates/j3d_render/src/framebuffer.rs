//! The framebuffer: RGBA8 colour and f32 depth, stored tile by tile so that every tile task
//! owns a contiguous, cache-friendly block of memory.

use image::RgbaImage;
use rayon::prelude::*;

/// Tile edge in pixels.
pub const TILE: usize = 64;
/// Pixels per tile.
pub const TILE_PIXELS: usize = TILE * TILE;

/// Colour and depth of a whole canvas, tile-major.
#[derive(Default)]
pub struct Framebuffer {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Tiles per row.
    pub tiles_x: usize,
    /// Tile rows.
    pub tiles_y: usize,
    /// Colours, `TILE_PIXELS` per tile.
    pub color: Vec<u32>,
    /// Depths, `TILE_PIXELS` per tile.
    pub depth: Vec<f32>,
    /// Per tile: whether anything was drawn into it this frame (if not, its buffers are
    /// stale and the tile is the clear colour).
    pub drawn: Vec<bool>,
    /// The clear colour of this frame (packed RGBA8).
    pub clear_color: u32,
}

impl Framebuffer {
    /// Makes the buffer fit `width × height`, keeping its memory when the size is unchanged.
    pub fn resize(&mut self, width: u32, height: u32) {
        self.width = width;
        self.height = height;
        self.tiles_x = (width as usize).div_ceil(TILE);
        self.tiles_y = (height as usize).div_ceil(TILE);
        let n = self.tiles_x * self.tiles_y * TILE_PIXELS;
        self.color.resize(n, 0);
        self.depth.resize(n, 1.0);
        self.drawn.resize(self.tiles_x * self.tiles_y, false);
    }

    /// Number of tiles.
    pub fn tile_count(&self) -> usize {
        self.tiles_x * self.tiles_y
    }

    /// Copies the canvas into an image (row 0 at the top), rows in parallel.
    pub fn write_image(&self, img: &mut RgbaImage) {
        if img.width() != self.width || img.height() != self.height {
            *img = RgbaImage::new(self.width, self.height);
        }
        let w = self.width as usize;
        let buf: &mut [u8] = img.as_mut();
        buf.par_chunks_exact_mut(w * 4)
            .enumerate()
            .for_each(|(row, out)| {
                let (ty, ry) = (row / TILE, row % TILE);
                for tx in 0..self.tiles_x {
                    let x0 = tx * TILE;
                    let n = TILE.min(w - x0);
                    let dst = &mut out[x0 * 4..(x0 + n) * 4];
                    let t = ty * self.tiles_x + tx;
                    if !self.drawn[t] {
                        for px in dst.chunks_exact_mut(4) {
                            px.copy_from_slice(&self.clear_color.to_le_bytes());
                        }
                        continue;
                    }
                    let src = &self.color[t * TILE_PIXELS + ry * TILE..][..n];
                    if cfg!(target_endian = "little") {
                        // Colours are little-endian RGBA words: in memory, bytes R, G, B, A.
                        dst.copy_from_slice(bytemuck::cast_slice(src));
                    } else {
                        for (px, c) in dst.chunks_exact_mut(4).zip(src) {
                            px.copy_from_slice(&c.to_le_bytes());
                        }
                    }
                }
            });
    }
}
