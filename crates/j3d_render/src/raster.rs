//! Tile rasterization: every tile of the canvas is drawn by one task, triangle after
//! triangle in submission order, so a pixel never depends on the number of threads.
//!
//! * Coverage: vertices are snapped to 1/256 pixel and tested with exact integer edge
//!   functions at pixel centres. The **top-left rule** decides pixels exactly on an edge, so
//!   an edge shared by two triangles is drawn exactly once.
//! * Each row's covered span is solved from the edge equations, so the inner loop over the
//!   span has no coverage tests and the compiler can vectorise it.
//! * Attributes are interpolated perspective-correctly: screen-space barycentrics λ are
//!   weighted by 1/w (skipped when all three w are equal, where it changes nothing).
//! * Depth test LESS_OR_EQUAL, then the colour: replaced, or blended in 8-bit fixed point as
//!   Mesa llvmpipe does, optionally through Java 3D's screen-door stipple.
//! * A tile skips a large triangle that lies behind everything the tile already holds.

use crate::blend::{BlendFactors, DEFAULT_FACTORS, blend, blend_with};
use crate::framebuffer::TILE;
use crate::lighting::{LightingOptions, illuminate};
use crate::quantize::pack_scaled;
use crate::screen_door::keeps;
use crate::snapshot::{EyeFog, ShapeSnapshot, Transparency, vertex_material};
use crate::span_simd::{Row, TriangleParams, span_rows};
use crate::texturing::Texturing;
use crate::vertex::{ShapeBuffers, Tri, Vertex};
use glam::{Vec4, Vec4Swizzles};
use j3d_core::ShadeModel;

/// Sub-pixel precision: vertices are snapped to 1/256 of a pixel.
pub const SUBPIXEL: i64 = 256;

/// Marks a bin entry as a line segment (the index is then into the shape's lines).
pub const LINE: u32 = 1 << 31;
/// Marks a bin entry as a point (the index is then into the shape's points).
pub const POINT: u32 = 1 << 30;

/// The last stages of every fragment: fog on the colour (scaled to 0..255) at fog depth
/// `fog_depth`, `f·C + (1 − f)·fog`, then quantisation and blending over `dst`.
#[inline]
pub(crate) fn finish_fragment(state: &DrawState, mut c: Vec4, fog_depth: f32, dst: u32) -> u32 {
    if let Some(fog) = &state.fog {
        let f = fog.kind.factor(fog_depth);
        c = (c.truncate() * f + fog.color * (255.0 * (1.0 - f))).extend(c.w);
    }
    let rgba = pack_scaled(c);
    match state.blend_factors {
        _ if !state.blend => rgba,
        DEFAULT_FACTORS => blend(rgba, dst),
        factors => blend_with(rgba, dst, factors),
    }
}

/// A reference from a tile's bin to a triangle (or, with [`LINE`], a line segment).
#[derive(Clone, Copy, Debug)]
pub struct BinEntry {
    /// Index of the shape.
    pub shape: u32,
    /// Index of the triangle in that shape's buffers.
    pub tri: u32,
}

/// How a shape's triangles are drawn, derived once per frame.
#[derive(Clone, Copy, Debug)]
pub struct DrawState {
    /// Flat, Gouraud or Phong (lit shapes only are Phong).
    pub shade: ShadeModel,
    /// Blend into the frame instead of replacing.
    pub blend: bool,
    /// The blend factors (source, destination).
    pub blend_factors: BlendFactors,
    /// Screen-door level (16 = everything kept).
    pub screen_door: u8,
    /// Depth test on.
    pub depth_test: bool,
    /// Depth writes on.
    pub depth_write: bool,
    /// The fog applied to every fragment, if any.
    pub fog: Option<EyeFog>,
    /// Back faces are lit with the flipped normal (two-sided lighting).
    pub two_sided: bool,
    /// Line width in pixels.
    pub line_width: u32,
    /// Point size in pixels.
    pub point_size: u32,
}

impl DrawState {
    /// The state for `shape` with an optional override of the shade model for lit shapes.
    pub fn for_shape(shape: &ShapeSnapshot, shade_override: Option<ShadeModel>) -> DrawState {
        let a = &shape.appearance;
        let shade = a.effective_shade(shade_override);
        DrawState {
            shade,
            blend: a.transparency == Transparency::Blended,
            blend_factors: a.blend_factors,
            screen_door: match a.transparency {
                Transparency::ScreenDoor { level } => level,
                _ => 16,
            },
            depth_test: a.depth_test,
            // As in OpenGL, no depth is written while the depth test is off.
            depth_write: a.depth_write && a.depth_test,
            fog: shape.fog,
            two_sided: a.two_sided,
            line_width: a.line_width,
            point_size: a.point_size,
        }
    }
}

/// Everything a tile task reads.
pub struct RasterInput<'a> {
    /// The shapes of the frame.
    pub shapes: &'a [ShapeSnapshot],
    /// Their vertex-stage output.
    pub buffers: &'a [ShapeBuffers],
    /// Their draw states.
    pub states: &'a [DrawState],
    /// Canvas size.
    pub width: u32,
    /// Canvas size.
    pub height: u32,
    /// Lighting switches (per-pixel lighting uses them).
    pub lighting: LightingOptions,
    /// Which span loop draws the common case.
    pub span_loop: crate::SpanLoop,
}

/// One tile's colour and depth (`TILE × TILE`, row-major) and where it sits.
pub struct TileTarget<'a> {
    /// Left pixel column.
    pub x0: u32,
    /// Top pixel row.
    pub y0: u32,
    /// Packed RGBA8 colours.
    pub color: &'a mut [u32],
    /// Window depths.
    pub depth: &'a mut [f32],
    /// Scratch for the rows of the triangle being drawn (kept between frames).
    pub rows: &'a mut Vec<Row>,
}

/// Floor division (rounding towards −∞).
#[inline]
fn floor_div(a: i64, b: i64) -> i64 {
    a.div_euclid(b)
}

/// The first and last pixel (inclusive) whose centre k + ½ lies in `[min, max]`, given in
/// sub-pixel units: the binner and the rasterizer must agree on it exactly.
pub(crate) fn pixel_centres_within(min: i64, max: i64) -> (i64, i64) {
    let half = SUBPIXEL / 2;
    (
        floor_div(min - half + SUBPIXEL - 1, SUBPIXEL),
        floor_div(max - half, SUBPIXEL),
    )
}

/// One edge function `E(P) = A·Px + B·Py + C` (positive inside) in 1/256-pixel units.
#[derive(Clone, Copy)]
struct Edge {
    a: i64,
    b: i64,
    c: i64,
}

impl Edge {
    fn new(xa: i64, ya: i64, xb: i64, yb: i64) -> Edge {
        let a = ya - yb;
        let b = xb - xa;
        // Top-left rule: a pixel centre on the edge belongs to the triangle only for a left
        // edge (interior to the right, A > 0) or a top edge (horizontal, interior below).
        let top_left = a > 0 || (a == 0 && b > 0);
        let c = -b * ya - a * xa - if top_left { 0 } else { 1 };
        Edge { a, b, c }
    }

    #[inline]
    fn at(&self, px: i64, py: i64) -> i64 {
        self.a * px + self.b * py + self.c
    }
}

/// The edge functions of a triangle wound with positive area, opposite vertices 0, 1 and 2
/// (so edge k's value over the area is vertex k's barycentric weight), and twice the area;
/// `None` for a triangle with no area.
fn edge_functions(fx: [i64; 3], fy: [i64; 3]) -> Option<([Edge; 3], i64)> {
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

/// A triangle's fragment at pixel (x, y), when the triangle covers the pixel's centre (with
/// the same snapped coordinates and top-left rule as the rasterizer): its window depth and
/// the perspective-correct weights of its three vertices.
pub(crate) fn fragment_at(
    buf: &ShapeBuffers,
    tri: &Tri,
    x: i64,
    y: i64,
) -> Option<(f32, [f32; 3])> {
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

/// The smallest k ≥ 0 with `e + step·k ≥ 0` for `step > 0`: a float estimate, corrected to
/// the exact integer answer (an i64 division costs several times more).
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
enum EdgeWalk {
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
    fn new(e: &Edge, e_row: i64, more_rows: bool) -> EdgeWalk {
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
    fn clip(&self, x0: i64, lo: &mut i64, hi: &mut i64) {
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
    fn next_row(&mut self) {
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
            let buf = &input.buffers[shape];
            if e.tri & POINT != 0 {
                let p = buf.points[(e.tri & !POINT) as usize];
                fragments += crate::lines::draw_point(input, shape, buf, p, tile);
                continue;
            }
            if e.tri & LINE != 0 {
                let seg = buf.lines[(e.tri & !LINE) as usize];
                fragments += crate::lines::draw_line(input, shape, buf, seg, tile);
                // Depths only decrease, so the tile's depth bound stays valid.
                continue;
            }
            let tri = buf.tris[e.tri as usize];
            fragments += draw_triangle(input, shape, buf, tri, tile, tile_max_depth);
        }
    }
    fragments
}

struct Setup {
    edges: [Edge; 3],
    inv_area: f32,
    x_lo: i64,
    x_hi: i64,
    y_lo: i64,
    y_hi: i64,
    z: [f32; 3],
    inv_w: [f32; 3],
    perspective: bool,
    /// Every pixel of the rectangle [x_lo, x_hi) × [y_lo, y_hi) is inside the triangle.
    covers_rect: bool,
    /// Fog depth at the three vertices.
    fog: [f32; 3],
}

fn setup(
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

/// What a fragment gets: its perspective-correct barycentric weights of vertices 1 and 2.
trait Shader {
    fn shade(&self, p1: f32, p2: f32) -> Vec4;
    /// The colour planes when the colour is linear in the barycentrics (then the SIMD span
    /// loop can draw it).
    fn color_planes(&self) -> Option<[Vec4; 3]> {
        None
    }
}

/// Interpolated (Gouraud) or constant (flat) colour. The primary and the specular colour
/// were clamped separately at the vertices (OpenGL's separate specular colour); since
/// interpolation is linear, interpolating their sum equals adding them per fragment.
struct ColorShader {
    c0: Vec4,
    d1: Vec4,
    d2: Vec4,
}

impl ColorShader {
    fn new(a: &Vertex, b: &Vertex, c: &Vertex) -> ColorShader {
        let total = |v: &Vertex| v.color + v.specular.extend(0.0);
        ColorShader {
            c0: total(a),
            d1: total(b) - total(a),
            d2: total(c) - total(a),
        }
    }
}

impl Shader for ColorShader {
    #[inline(always)]
    fn shade(&self, p1: f32, p2: f32) -> Vec4 {
        self.c0 + self.d1 * p1 + self.d2 * p2
    }

    fn color_planes(&self) -> Option<[Vec4; 3]> {
        Some([self.c0, self.d1, self.d2])
    }
}

/// Per-pixel lighting with the interpolated normal and eye position.
struct PhongShader<'a> {
    shape: &'a ShapeSnapshot,
    v: [Vertex; 3],
    lighting: LightingOptions,
    texturing: Option<&'a Texturing>,
    /// The triangle's texture level of detail.
    lod: f32,
    /// A bump map with the triangle's surface derivatives in eye coordinates.
    bump: Option<(&'a crate::bump::Bump, crate::bump::SurfaceDerivatives)>,
}

/// Gouraud or flat colours with a texture: the texture stage applies to the interpolated
/// primary colour, then the specular colour is added (OpenGL's separate specular colour).
struct TextureShader<'a> {
    /// The vertices whose colours are interpolated (three times the provoking vertex when
    /// flat shaded).
    colors: [Vertex; 3],
    /// Texture coordinates at the three vertices.
    tex_coord: [Vec4; 3],
    texturing: &'a Texturing,
    /// The triangle's texture level of detail.
    lod: f32,
}

impl Shader for TextureShader<'_> {
    #[inline(always)]
    fn shade(&self, p1: f32, p2: f32) -> Vec4 {
        let p0 = 1.0 - p1 - p2;
        let [a, b, c] = &self.colors;
        let primary = a.color * p0 + b.color * p1 + c.color * p2;
        let specular = a.specular * p0 + b.specular * p1 + c.specular * p2;
        let tc = self.tex_coord[0] * p0 + self.tex_coord[1] * p1 + self.tex_coord[2] * p2;
        let texel = self.texturing.sample(tc, self.lod);
        self.texturing.apply(primary, specular, texel)
    }
}

/// A triangle's texture level of detail λ = log2(texels per pixel), from the ratio of its
/// areas in texels (of the base level) and in pixels: above 0 the texture is minified.
pub(crate) fn level_of_detail(buf: &ShapeBuffers, tri: &Tri, t: &Texturing) -> f32 {
    let texels = t
        .texels
        .texel_area(tri.v.map(|i| buf.verts[i as usize].tex_coord));
    let [p, q, r] = tri.v.map(|i| buf.screen[i as usize]);
    let pixels = 0.5 * ((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y)).abs();
    if pixels > 0.0 && texels > 0.0 {
        0.5 * (texels / pixels).log2()
    } else {
        0.0
    }
}

impl Shader for PhongShader<'_> {
    #[inline(always)]
    fn shade(&self, p1: f32, p2: f32) -> Vec4 {
        let p0 = 1.0 - p1 - p2;
        let [a, b, c] = &self.v;
        let mut n = (a.normal * p0 + b.normal * p1 + c.normal * p2).normalize_or_zero();
        if let Some((bump, d)) = &self.bump {
            n = bump.normal(
                n,
                d,
                (a.tex_coord * p0 + b.tex_coord * p1 + c.tex_coord * p2).xy(),
            );
        }
        let eye = a.eye * p0 + b.eye * p1 + c.eye * p2;
        let base = a.color * p0 + b.color * p1 + c.color * p2;
        let app = &self.shape.appearance;
        let m = vertex_material(app, app.vertex_colors.then_some(base));
        let c = illuminate(
            &m,
            self.shape.ambient,
            &self.shape.lights,
            n,
            eye,
            &self.lighting,
            |_, _| {},
        );
        match self.texturing {
            Some(t) => {
                let tc = a.tex_coord * p0 + b.tex_coord * p1 + self.v[2].tex_coord * p2;
                let texel = t.sample(tc, self.lod);
                t.apply(c.primary.extend(base.w), c.specular, texel)
            }
            None => c.total().extend(base.w),
        }
    }
}

fn draw_triangle(
    input: &RasterInput,
    shape: usize,
    buf: &ShapeBuffers,
    tri: Tri,
    tile: &mut TileTarget,
    tile_max_depth: &mut f32,
) -> u64 {
    let Some(s) = setup(buf, &tri, tile, input.width, input.height) else {
        return 0;
    };
    let state = &input.states[shape];
    // Hierarchical depth: `tile_max_depth` bounds every depth the tile holds, so a triangle
    // whose nearest point is behind it cannot pass the depth test anywhere in the tile.
    let z_near = s.z[0].min(s.z[1]).min(s.z[2]);
    let z_far = s.z[0].max(s.z[1]).max(s.z[2]);
    if state.depth_test && z_near > *tile_max_depth {
        return 0;
    }
    let fragments = shade_triangle(input, shape, buf, tri, &s, tile);
    // Depths only ever decrease (LESS_OR_EQUAL), so the bound stays valid; a triangle that
    // covers the whole tile lowers it to the triangle's farthest depth.
    let tile_x1 = (tile.x0 as i64 + TILE as i64).min(input.width as i64);
    let tile_y1 = (tile.y0 as i64 + TILE as i64).min(input.height as i64);
    let whole_tile = s.x_lo == tile.x0 as i64
        && s.y_lo == tile.y0 as i64
        && s.x_hi == tile_x1
        && s.y_hi == tile_y1;
    if state.depth_write && s.covers_rect && whole_tile {
        *tile_max_depth = tile_max_depth.min(z_far);
    }
    fragments
}

fn shade_triangle(
    input: &RasterInput,
    shape: usize,
    buf: &ShapeBuffers,
    tri: Tri,
    s: &Setup,
    tile: &mut TileTarget,
) -> u64 {
    let state = &input.states[shape];
    let mut v = tri.v.map(|i| buf.verts[i as usize]);
    let mut provoking = buf.verts[tri.provoking as usize];
    if state.two_sided && tri.back_facing {
        // Two-sided lighting: a face seen from behind shows the colours lit with the flipped
        // normal (per-pixel lighting flips the interpolated normal itself).
        let per_pixel = state.shade == ShadeModel::Phong;
        for vert in v.iter_mut().chain(std::iter::once(&mut provoking)) {
            if per_pixel {
                vert.normal = -vert.normal;
            } else {
                vert.color = vert.back_color;
                vert.specular = vert.back_specular;
            }
        }
    }
    let texturing = input.shapes[shape].appearance.texturing.as_ref();
    let lod = texturing.map_or(0.0, |t| level_of_detail(buf, &tri, t));
    if let (Some(texturing), false) = (texturing, state.shade == ShadeModel::Phong) {
        let colors = if state.shade == ShadeModel::Flat {
            [provoking; 3]
        } else {
            v
        };
        let sh = TextureShader {
            colors,
            tex_coord: v.map(|x| x.tex_coord),
            texturing,
            lod,
        };
        return dispatch(input, state, s, &sh, tile);
    }
    match state.shade {
        ShadeModel::Phong => {
            let sh = PhongShader {
                shape: &input.shapes[shape],
                v,
                lighting: input.lighting,
                texturing,
                lod,
                bump: input.shapes[shape]
                    .appearance
                    .bump
                    .as_deref()
                    .and_then(|b| {
                        crate::bump::surface_derivatives(
                            v.map(|x| x.eye),
                            v.map(|x| x.tex_coord.xy()),
                        )
                        .map(|d| (b, d))
                    }),
            };
            dispatch(input, state, s, &sh, tile)
        }
        ShadeModel::Flat => dispatch(
            input,
            state,
            s,
            &ColorShader::new(&provoking, &provoking, &provoking),
            tile,
        ),
        ShadeModel::Gouraud => dispatch(
            input,
            state,
            s,
            &ColorShader::new(&v[0], &v[1], &v[2]),
            tile,
        ),
    }
}

fn dispatch<S: Shader>(
    input: &RasterInput,
    state: &DrawState,
    s: &Setup,
    sh: &S,
    tile: &mut TileTarget,
) -> u64 {
    match (state.blend, s.perspective) {
        (false, false) => spans::<S, false, false>(input, state, s, sh, tile),
        (false, true) => spans::<S, false, true>(input, state, s, sh, tile),
        (true, false) => spans::<S, true, false>(input, state, s, sh, tile),
        (true, true) => spans::<S, true, true>(input, state, s, sh, tile),
    }
}

fn spans<S: Shader, const BLEND: bool, const PERSP: bool>(
    input: &RasterInput,
    state: &DrawState,
    s: &Setup,
    sh: &S,
    tile: &mut TileTarget,
) -> u64 {
    let mut passed = 0u64;
    let planes = sh.color_planes();
    // Borrow the tile's row scratch while the tile's buffers are drawn into.
    let mut rows = std::mem::take(tile.rows);
    rows.clear();
    collect_rows(input, s, tile, planes, &mut rows);
    passed += draw_rows::<S, BLEND, PERSP>(input.span_loop, state, s, sh, planes, &mut rows, tile);
    *tile.rows = rows;
    passed
}

/// The covered span of every row of the triangle in the tile, with the values at its
/// first pixel.
fn collect_rows(
    input: &RasterInput,
    s: &Setup,
    tile: &TileTarget,
    planes: Option<[Vec4; 3]>,
    rows: &mut Vec<Row>,
) {
    let [e0, e1, e2] = s.edges;
    let half = SUBPIXEL / 2;
    let [z0, z1, z2] = s.z;
    let (dz1, dz2) = (z1 - z0, z2 - z0);
    let (px0, py0) = (s.x_lo * SUBPIXEL + half, s.y_lo * SUBPIXEL + half);
    // A bounding box of a few pixels is cheaper to test pixel by pixel than to walk.
    let tiny = (s.x_hi - s.x_lo) * (s.y_hi - s.y_lo) <= 4;
    let more_rows = s.y_hi - s.y_lo > 1;
    let mut walks = (!tiny && !s.covers_rect)
        .then(|| [e0, e1, e2].map(|e| EdgeWalk::new(&e, e.at(px0, py0), more_rows)));
    for y in s.y_lo..s.y_hi {
        let py = y * SUBPIXEL + half;
        let (mut lo, mut hi) = (s.x_lo, s.x_hi);
        if let Some(walks) = &mut walks {
            for w in walks.iter_mut() {
                w.clip(s.x_lo, &mut lo, &mut hi);
                w.next_row();
            }
        } else if tiny && !s.covers_rect {
            // The covered pixels of a row are contiguous (the triangle is convex).
            let inside = |x: i64| s.edges.iter().all(|e| e.at(x * SUBPIXEL + half, py) >= 0);
            while lo < hi && !inside(lo) {
                lo += 1;
            }
            while hi > lo && !inside(hi - 1) {
                hi -= 1;
            }
        }
        if lo >= hi {
            continue;
        }
        let pxs = lo * SUBPIXEL + half;
        let l1 = e1.at(pxs, py) as f32 * s.inv_area;
        let l2 = e2.at(pxs, py) as f32 * s.inv_area;
        rows.push(Row {
            base: ((y - tile.y0 as i64) as usize) * TILE + (lo - tile.x0 as i64) as usize,
            len: (hi - lo) as usize,
            done: 0,
            x: lo,
            y_gl: input.height as i64 - 1 - y,
            l1,
            l2,
            z: z0 + dz1 * l1 + dz2 * l2,
            color: planes.map_or(Vec4::ZERO, |[c0, d1, d2]| (c0 + d1 * l1 + d2 * l2) * 255.0),
        });
    }
}

/// Draws the rows: the common case through the SIMD loop (which computes the same values),
/// everything else pixel by pixel.
fn draw_rows<S: Shader, const BLEND: bool, const PERSP: bool>(
    span_loop: crate::SpanLoop,
    state: &DrawState,
    s: &Setup,
    sh: &S,
    planes: Option<[Vec4; 3]>,
    rows: &mut [Row],
    tile: &mut TileTarget,
) -> u64 {
    let mut passed = 0;
    let [e1, e2] = [s.edges[1], s.edges[2]];
    let [z0, z1, z2] = s.z;
    let (dz1, dz2) = (z1 - z0, z2 - z0);
    let [w0, w1, w2] = s.inv_w;
    let dl1 = (e1.a * SUBPIXEL) as f32 * s.inv_area;
    let dl2 = (e2.a * SUBPIXEL) as f32 * s.inv_area;
    let dzk = dz1 * dl1 + dz2 * dl2;
    let dcolor = planes.map_or(Vec4::ZERO, |[_, d1, d2]| (d1 * dl1 + d2 * dl2) * 255.0);
    // The common case: the SIMD loop (it computes the same values as the loop below).
    // The SIMD loop blends with the default factors only.
    let simd_blend = !state.blend || state.blend_factors == DEFAULT_FACTORS;
    if let (Some(color), true, 16, None, true, false) = (
        planes,
        state.depth_test,
        state.screen_door,
        state.fog,
        simd_blend,
        span_loop == crate::SpanLoop::Scalar,
    ) {
        let params = if PERSP {
            TriangleParams::Perspective {
                dl1,
                dl2,
                z: [z0, dz1, dz2],
                inv_w: s.inv_w,
                color,
            }
        } else {
            TriangleParams::Affine { dz: dzk, dcolor }
        };
        passed += span_rows(
            span_loop == crate::SpanLoop::Sse2,
            &params,
            BLEND,
            state.depth_write,
            rows,
            tile.depth,
            tile.color,
        );
    }
    // 3. Everything else, pixel by pixel.
    for r in rows.iter() {
        let (depth, color) = (
            &mut tile.depth[r.base..r.base + r.len],
            &mut tile.color[r.base..r.base + r.len],
        );
        for k in r.done..r.len {
            let kf = k as f32;
            let l1 = r.l1 + dl1 * kf;
            let l2 = r.l2 + dl2 * kf;
            let z = if PERSP {
                z0 + dz1 * l1 + dz2 * l2
            } else {
                r.z + dzk * kf
            };
            if state.depth_test && z > depth[k] {
                continue;
            }
            if state.screen_door < 16 && !keeps(state.screen_door, r.x + k as i64, r.y_gl) {
                continue;
            }
            passed += 1;
            let (p1, p2) = if PERSP {
                let l0 = 1.0 - l1 - l2;
                let q = 1.0 / (l0 * w0 + l1 * w1 + l2 * w2);
                (l1 * w1 * q, l2 * w2 * q)
            } else {
                (l1, l2)
            };
            // The colour scaled to 0..255, with the same arithmetic as the SIMD loop.
            let c = if let (false, Some(_)) = (PERSP, planes) {
                r.color + dcolor * kf
            } else {
                sh.shade(p1, p2) * 255.0
            };
            let [f0, f1, f2] = s.fog;
            color[k] = finish_fragment(state, c, f0 + (f1 - f0) * p1 + (f2 - f0) * p2, color[k]);
            if state.depth_write {
                depth[k] = z;
            }
        }
    }
    passed
}
