//! Drawing a set-up triangle row by row: each row's covered span is solved from the edge
//! walk (so the loop over a span has no coverage tests), then the common case goes through
//! the SIMD loop (`span_simd`) and everything else pixel by pixel, depth test
//! LESS_OR_EQUAL, screen door, fog and blending included.

use super::coverage::SUBPIXEL;
use super::fragment::{GSample, RasterInput, TilePass, TileTarget, finish_fragment};
use super::shade_batch::ShadeBatch;
use super::shaders::{Batched, Shader};
use super::span_simd::{Row, SpanLoop, TriangleParams, span_rows};
use super::state::DrawState;
use super::triangle_setup::{EdgeWalk, Setup};
use crate::framebuffer::TILE;
use crate::shading::blend::DEFAULT_FACTORS;
use crate::shading::screen_door::keeps;
use glam::Vec4;

/// Draws the triangle's rows with shader `sh`, monomorphised for blending and perspective.
#[inline]
pub fn dispatch<S: Shader>(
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

/// Draws only the depth of the triangle's rows (a shadow map's first pass): the nearer
/// depth is kept, no colour is computed or written. Returns the number of texels covered.
pub fn depth_spans(input: &RasterInput, s: &Setup, tile: &mut TileTarget) -> u64 {
    let mut rows = std::mem::take(tile.rows);
    rows.clear();
    collect_rows(input, s, tile, None, &mut rows);
    let [e1, e2] = [s.edges[1], s.edges[2]];
    let [z0, z1, z2] = s.z;
    let dl1 = (e1.a * SUBPIXEL) as f32 * s.inv_area;
    let dl2 = (e2.a * SUBPIXEL) as f32 * s.inv_area;
    // Window depth is linear in screen space, with or without perspective.
    let dz = (z1 - z0) * dl1 + (z2 - z0) * dl2;
    let mut covered = 0;
    for r in &rows {
        let depth = &mut tile.depth[r.base..r.base + r.len];
        for (k, d) in depth.iter_mut().enumerate() {
            *d = d.min(r.z + dz * k as f32);
        }
        covered += r.len as u64;
    }
    *tile.rows = rows;
    covered
}

/// Deferred shading's z pre-pass over the triangle's rows: the depth test, screen door and
/// depth writes of the pixel loop of [`dispatch`], with its exact depth arithmetic (so the
/// G-buffer pass after it meets the very same depths), and no colour. Returns the number
/// of fragments that passed, as the forward pass counts them.
pub fn prepass_spans(
    input: &RasterInput,
    state: &DrawState,
    s: &Setup,
    tile: &mut TileTarget,
) -> u64 {
    let mut rows = std::mem::take(tile.rows);
    rows.clear();
    collect_rows(input, s, tile, None, &mut rows);
    let passed = if s.perspective {
        prepass_rows::<true>(state, s, &rows, tile.depth)
    } else {
        prepass_rows::<false>(state, s, &rows, tile.depth)
    };
    *tile.rows = rows;
    passed
}

fn prepass_rows<const PERSP: bool>(
    state: &DrawState,
    s: &Setup,
    rows: &[Row],
    depth: &mut [f32],
) -> u64 {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, what prepass_rows_avx2 is compiled for.
        return unsafe { prepass_rows_avx2::<PERSP>(state, s, rows, depth) };
    }
    prepass_rows_lanes::<PERSP>(state, s, rows, depth)
}

/// [`prepass_rows_lanes`] compiled for AVX2 (without FMA: the same roundings).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn prepass_rows_avx2<const PERSP: bool>(
    state: &DrawState,
    s: &Setup,
    rows: &[Row],
    depth: &mut [f32],
) -> u64 {
    prepass_rows_lanes::<PERSP>(state, s, rows, depth)
}

#[inline(always)]
fn prepass_rows_lanes<const PERSP: bool>(
    state: &DrawState,
    s: &Setup,
    rows: &[Row],
    depth: &mut [f32],
) -> u64 {
    let [e1, e2] = [s.edges[1], s.edges[2]];
    let [z0, z1, z2] = s.z;
    let (dz1, dz2) = (z1 - z0, z2 - z0);
    let dl1 = (e1.a * SUBPIXEL) as f32 * s.inv_area;
    let dl2 = (e2.a * SUBPIXEL) as f32 * s.inv_area;
    let dzk = dz1 * dl1 + dz2 * dl2;
    let (test, write) = (state.depth_test, state.depth_write);
    let mut passed = 0;
    for r in rows {
        let depth = &mut depth[r.base..r.base + r.len];
        // `k as f32` through i32 (a row is at most a tile wide): the same value, and a
        // conversion the vector units have.
        let z_at = |k: usize| {
            let kf = k as i32 as f32;
            if PERSP {
                z0 + dz1 * (r.l1 + dl1 * kf) + dz2 * (r.l2 + dl2 * kf)
            } else {
                r.z + dzk * kf
            }
        };
        if state.screen_door == 16 {
            // The common case, branch free (it vectorises).
            let mut row_passed = 0u32;
            for (k, d) in depth.iter_mut().enumerate() {
                let z = z_at(k);
                let pass = !(test && z > *d);
                row_passed += pass as u32;
                *d = if pass && write { z } else { *d };
            }
            passed += row_passed as u64;
        } else {
            for (k, d) in depth.iter_mut().enumerate() {
                let z = z_at(k);
                if (test && z > *d) || !keeps(state.screen_door, r.x + k as i64, r.y_gl) {
                    continue;
                }
                passed += 1;
                if write {
                    *d = z;
                }
            }
        }
    }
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
    span_loop: SpanLoop,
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
        // Deferred shading's first pass and a counting pass go pixel by pixel (they keep
        // surfaces, or count fragments, not just colours).
        span_loop == SpanLoop::Scalar || tile.pass.per_pixel(),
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
            span_loop == SpanLoop::Sse2,
            &params,
            BLEND,
            state.depth_write,
            rows,
            tile.depth,
            tile.color,
        );
    }
    // 3. Everything else, pixel by pixel; per-pixel lighting in batches of eight (the
    // triangle's fragments are distinct pixels, so their colours may wait for the batch).
    let batched = sh.batched();
    let mut batch = ShadeBatch::default();
    for r in rows.iter() {
        for k in r.done..r.len {
            let at = r.base + k;
            let kf = k as f32;
            let l1 = r.l1 + dl1 * kf;
            let l2 = r.l2 + dl2 * kf;
            let z = if PERSP {
                z0 + dz1 * l1 + dz2 * l2
            } else {
                r.z + dzk * kf
            };
            if state.depth_test && z > tile.depth[at] {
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
            let [f0, f1, f2] = s.fog;
            let fog_depth = f0 + (f1 - f0) * p1 + (f2 - f0) * p2;
            if state.depth_write {
                tile.depth[at] = z;
            }
            if let TilePass::GBuffer {
                samples, stored, ..
            } = &mut tile.pass
            {
                let g = &mut samples[at];
                if let Some((shape, surface)) = sh.deferred(p1, p2) {
                    *g = GSample {
                        shape,
                        fog_depth,
                        surface,
                    };
                    *stored += 1;
                    continue;
                }
                g.shape = GSample::NONE;
            }
            tile.pass.count(at);
            match &batched {
                Some(
                    b @ Batched {
                        vertices: Some(v), ..
                    },
                ) => {
                    if batch.push_weights(at, p1, p2, fog_depth) {
                        batch.interpolate(v);
                        batch.flush(&b.lanes, state, tile.color);
                    }
                    continue;
                }
                Some(b) => {
                    if let Some((_, surface)) = sh.deferred(p1, p2) {
                        if batch.push(at, &surface, fog_depth) {
                            batch.flush(&b.lanes, state, tile.color);
                        }
                        continue;
                    }
                }
                None => {}
            }
            // The colour scaled to 0..255, with the same arithmetic as the SIMD loop.
            let c = if let (false, Some(_)) = (PERSP, planes) {
                r.color + dcolor * kf
            } else {
                sh.shade(p1, p2) * 255.0
            };
            tile.color[at] = finish_fragment(state, c, fog_depth, tile.color[at]);
        }
    }
    if let Some(b) = &batched {
        if let Some(v) = b.vertices {
            batch.interpolate(v);
        }
        batch.flush(&b.lanes, state, tile.color);
    }
    passed
}
