//! Lines and points: LineArrays and PointArrays, and the edges or vertices of polygons drawn
//! with POLYGON_LINE (wire frames) or POLYGON_POINT, as OpenGL draws them without
//! antialiasing. A line `w` pixels wide (LineAttributes) is widened across its minor axis:
//! at each step along the major axis it covers the `w` pixels whose centres lie within half
//! the width of it (WideLinesPoints reference of real Java 3D: exact). A point of size `s`
//! (PointAttributes) is an `s × s` square around the pixel that holds it (odd sizes) or
//! around the pixel corner nearest to it (even sizes).
//!
//! A line steps along its major axis one pixel centre at a time, over the half-open range
//! from its first end point to its last (so lines that meet at a vertex do not draw it
//! twice), and at each centre takes the pixel the line passes through on the minor axis:
//! the "diamond exit" rule of OpenGL in its usual form. Depth and colour are interpolated
//! along the line (the colour and the texture coordinates perspective-correctly), then the
//! texture stage (a textured line or point is looked up at the base level, λ = 0), depth
//! test, screen door, fog and blending as for triangles.

use super::assembly::ShapeBuffers;
use super::coverage::point_span;
use super::fragment::{RasterInput, TileTarget, finish_fragment};
use super::vertex::Vertex;
use crate::framebuffer::TILE;
use crate::shading::screen_door::keeps;
use glam::Vec4;
use j3d_core::ShadeModel;

/// The colour (0…255) of a line or point fragment a fraction `p` of the way from vertex
/// `a` to vertex `b` (perspective-correct): the colours mixed from `colors` (both the last
/// vertex when flat shaded), then the shape's texture stage, if it has one, with texture
/// coordinates mixed from `a` and `b`.
fn fragment_color(
    input: &RasterInput,
    shape: usize,
    colors: [&Vertex; 2],
    [a, b]: [&Vertex; 2],
    p: f32,
) -> Vec4 {
    let [ca, cb] = colors;
    match &input.shapes[shape].appearance.texturing {
        Some(t) => {
            let primary = ca.color.lerp(cb.color, p);
            let specular = ca.specular.lerp(cb.specular, p);
            let texel = t.sample(a.tex_coord.lerp(b.tex_coord, p), 0.0);
            t.apply(primary, specular, texel) * 255.0
        }
        None => {
            let (ca, cb) = (
                ca.color + ca.specular.extend(0.0),
                cb.color + cb.specular.extend(0.0),
            );
            (ca + (cb - ca) * p) * 255.0
        }
    }
}

/// Draws segment `seg` of shape `shape` into the tile; returns the fragments that passed.
#[inline]
pub fn draw_line(
    input: &RasterInput,
    shape: usize,
    buf: &ShapeBuffers,
    seg: [u32; 2],
    tile: &mut TileTarget,
) -> u64 {
    let state = &input.states[shape];
    let [a, b] = seg.map(|i| buf.screen[i as usize]);
    let [va, vb] = seg.map(|i| buf.verts[i as usize]);
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if !(dx.is_finite() && dy.is_finite()) || (dx == 0.0 && dy == 0.0) {
        return 0;
    }
    let x_major = dx.abs() >= dy.abs();
    let (s0, s1, d, m0, dm) = if x_major {
        (a.x, b.x, dx, a.y, dy)
    } else {
        (a.y, b.y, dy, a.x, dx)
    };
    // Pixel centres i + ½ in [s0, s1) (or (s1, s0] when the line runs backwards).
    let (mut first, mut last) = if s0 <= s1 {
        ((s0 - 0.5).ceil() as i64, (s1 - 0.5).ceil() as i64 - 1)
    } else {
        ((s1 - 0.5).floor() as i64 + 1, (s0 - 0.5).floor() as i64)
    };
    // The diamond-exit rule at the ends: a line leaves the diamond |x−xc| + |y−yc| < ½ of the
    // pixel it starts in, so that pixel is drawn even when the start lies past its centre;
    // it never leaves the diamond of a pixel it ends in, so that one is not drawn.
    let in_diamond =
        |x: f32, y: f32| (x - x.floor() - 0.5).abs() + (y - y.floor() - 0.5).abs() < 0.5;
    let major_pixel = |v: f32| v.floor() as i64;
    let forward = s0 <= s1;
    if in_diamond(a.x, a.y) {
        let p = major_pixel(s0);
        if forward {
            first = first.min(p)
        } else {
            last = last.max(p)
        }
    }
    if in_diamond(b.x, b.y) {
        let p = major_pixel(s1);
        if forward {
            last = last.min(p - 1)
        } else {
            first = first.max(p + 1)
        }
    }
    let (tx0, ty0) = (tile.x0 as i64, tile.y0 as i64);
    let (tx1, ty1) = (
        (tx0 + TILE as i64).min(input.width as i64),
        (ty0 + TILE as i64).min(input.height as i64),
    );
    let (lo, hi) = if x_major { (tx0, tx1) } else { (ty0, ty1) };
    // Flat shading: the colours of the last (provoking) vertex along the whole line (the
    // texture coordinates still vary).
    let colors = if state.shade == ShadeModel::Flat {
        [&vb, &vb]
    } else {
        [&va, &vb]
    };
    let w = state.line_width as i64;
    let mut passed = 0;
    for i in first.max(lo)..=last.min(hi - 1) {
        let c = i as f32 + 0.5;
        let t = (c - s0) / d;
        // The pixel the line passes through on the minor axis. Exactly on a pixel border,
        // OpenGL (y up) takes the lower pixel: the left column, and in our y-down rows the
        // lower row on screen, which is the larger row index.
        let m = m0 + t * dm;
        let j = if x_major { m.floor() } else { m.ceil() - 1.0 } as i64;
        let z = a.z + t * (b.z - a.z);
        // Perspective-correct weight of the far end.
        let p = t * b.inv_w / ((1.0 - t) * a.inv_w + t * b.inv_w);
        let color = fragment_color(input, shape, colors, [&va, &vb], p);
        let fog = va.fog + (vb.fog - va.fog) * p;
        // The run across the minor axis: the pixels whose centres lie within half the
        // width of the line, [m − w/2, m + w/2) in OpenGL's y-up window coordinates (for
        // width 1, the pixel `j`). In y-down rows the half-open end flips.
        let half = w as f32 / 2.0;
        let (lo, hi) = if x_major {
            (
                (m - half - 0.5).floor() as i64 + 1,
                (m + half - 0.5).floor() as i64,
            )
        } else {
            (
                (m - half - 0.5).ceil() as i64,
                (m + half - 0.5).ceil() as i64 - 1,
            )
        };
        debug_assert!(w > 1 || (lo == j && hi == j));
        for jj in lo..=hi {
            let (x, y) = if x_major { (i, jj) } else { (jj, i) };
            if x < tx0 || x >= tx1 || y < ty0 || y >= ty1 {
                continue;
            }
            let k = ((y - ty0) as usize) * TILE + (x - tx0) as usize;
            if state.depth_test && z > tile.depth[k] {
                continue;
            }
            if state.screen_door < 16 && !keeps(state.screen_door, x, input.height as i64 - 1 - y) {
                continue;
            }
            passed += 1;
            tile.color[k] = finish_fragment(state, color, fog, tile.color[k]);
            tile.pass.shaded_at(k);
            tile.pass.count(k);
            if state.depth_write {
                tile.depth[k] = z;
            }
        }
    }
    passed
}

/// Draws vertex `p` of shape `shape` as a point of the shape's point size.
#[inline]
pub fn draw_point(
    input: &RasterInput,
    shape: usize,
    buf: &ShapeBuffers,
    p: u32,
    tile: &mut TileTarget,
) -> u64 {
    let state = &input.states[shape];
    let (s, v) = (buf.screen[p as usize], buf.verts[p as usize]);
    let (tx0, ty0) = (tile.x0 as i64, tile.y0 as i64);
    let (tx1, ty1) = (
        (tx0 + TILE as i64).min(input.width as i64),
        (ty0 + TILE as i64).min(input.height as i64),
    );
    let (x0, x1) = point_span(s.x, state.point_size);
    let (y0, y1) = point_span(s.y, state.point_size);
    let color = fragment_color(input, shape, [&v, &v], [&v, &v], 0.0);
    let mut passed = 0;
    for y in y0.max(ty0)..=y1.min(ty1 - 1) {
        for x in x0.max(tx0)..=x1.min(tx1 - 1) {
            let k = ((y - ty0) as usize) * TILE + (x - tx0) as usize;
            if state.depth_test && s.z > tile.depth[k] {
                continue;
            }
            if state.screen_door < 16 && !keeps(state.screen_door, x, input.height as i64 - 1 - y) {
                continue;
            }
            passed += 1;
            tile.color[k] = finish_fragment(state, color, v.fog, tile.color[k]);
            tile.pass.shaded_at(k);
            tile.pass.count(k);
            if state.depth_write {
                tile.depth[k] = s.z;
            }
        }
    }
    passed
}
