//! Read-only views of what the last frame left in the renderer's buffers, for teaching
//! tools (the viewer's G-buffer views and shading heat map): the window depth of every
//! pixel, deferred shading's G-buffer, and how many fragments each pixel shaded. They borrow
//! the buffers as they are (tile-major, `TILE × TILE` per tile), so asking costs nothing
//! when nobody asks.

use crate::framebuffer::{Framebuffer, TILE, TILE_PIXELS};
use crate::raster::fragment::GSample;
use crate::snapshot::Snapshot;
use glam::Vec3;

/// The index of pixel (x, y), counted from the top left, in tile-major buffers with
/// `tiles_x` tiles per row: its tile and its place in the tile.
fn tile_index(tiles_x: usize, x: u32, y: u32) -> (usize, usize) {
    let (x, y) = (x as usize, y as usize);
    (
        (y / TILE) * tiles_x + x / TILE,
        (y % TILE) * TILE + x % TILE,
    )
}

/// How many fragments each pixel of the last frame shaded
/// ([`crate::RenderOptions::count_shading`]): with forward shading every fragment that
/// passed the depth test, with deferred shading one per visible per-pixel lit pixel plus the
/// fragments shaded at once. They add up to [`crate::FrameStats::fragments_shaded`].
pub struct ShadeCounts<'a> {
    pub(crate) tiles: &'a [Vec<u32>],
    pub(crate) tiles_x: usize,
    pub(crate) width: u32,
    pub(crate) height: u32,
}

impl ShadeCounts<'_> {
    /// The canvas size.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// The count at pixel (x, y) from the top left (0 off the canvas).
    pub fn get(&self, x: u32, y: u32) -> u32 {
        if x >= self.width || y >= self.height {
            return 0;
        }
        let (t, k) = tile_index(self.tiles_x, x, y);
        self.tiles[t][k]
    }

    /// The sum over the canvas.
    pub fn total(&self) -> u64 {
        let mut sum = 0;
        for y in 0..self.height {
            for x in 0..self.width {
                sum += u64::from(self.get(x, y));
            }
        }
        sum
    }
}

/// What deferred shading's G-buffer holds at one pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GBufferTexel {
    /// The shape's index into [`Snapshot::shapes`].
    pub shape: usize,
    /// The eye-space unit normal (bump map applied, flipped for a back face lit two-sided).
    pub normal: Vec3,
    /// The eye-space position.
    pub position: Vec3,
    /// The albedo: the diffuse coefficient Kd (a vertex colour in its place when the shape
    /// has them), times the texel's colour where the shape is textured.
    pub albedo: Vec3,
}

/// The last frame's depth buffer and, when it was drawn deferred, its G-buffer.
pub struct GBufferView<'a> {
    pub(crate) framebuffer: &'a Framebuffer,
    /// Empty unless the last frame was drawn deferred.
    pub(crate) samples: &'a [Vec<GSample>],
    pub(crate) snap: &'a Snapshot,
}

impl GBufferView<'_> {
    /// The canvas size.
    pub fn size(&self) -> (u32, u32) {
        (self.framebuffer.width, self.framebuffer.height)
    }

    /// Whether the frame was drawn deferred, so that there is a G-buffer to read.
    pub fn holds_gbuffer(&self) -> bool {
        !self.samples.is_empty()
    }

    /// The window depth at pixel (x, y) from the top left: 1 where nothing was drawn.
    pub fn depth(&self, x: u32, y: u32) -> f32 {
        let fb = self.framebuffer;
        if x >= fb.width || y >= fb.height {
            return 1.0;
        }
        let (t, k) = tile_index(fb.tiles_x, x, y);
        if !fb.drawn[t] {
            return 1.0;
        }
        fb.depth[t * TILE_PIXELS + k]
    }

    /// What the G-buffer holds at pixel (x, y): `None` where no per-pixel lit surface was
    /// left to shade (the background, an unlit, flat or Gouraud shape, a line or point), or
    /// when the last frame was not drawn deferred.
    pub fn texel(&self, x: u32, y: u32) -> Option<GBufferTexel> {
        let fb = self.framebuffer;
        if x >= fb.width || y >= fb.height {
            return None;
        }
        let (t, k) = tile_index(fb.tiles_x, x, y);
        if !fb.drawn[t] {
            return None;
        }
        let g = self.samples.get(t)?.get(k)?;
        let shape = self.snap.shapes.get(g.shape as usize)?;
        let app = &shape.appearance;
        let s = &g.surface;
        let material = app
            .material
            .with_vertex_color(app.color_target, app.vertex_colors.then_some(s.base));
        Some(GBufferTexel {
            shape: g.shape as usize,
            normal: s.normal,
            position: s.eye,
            albedo: material.diffuse * s.texel.map_or(Vec3::ONE, |t| t.truncate()),
        })
    }
}
