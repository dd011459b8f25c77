//! Homogeneous clipping (Sutherland–Hodgman in clip space), before the perspective divide.
//!
//! Triangles are clipped against the near and far planes, which is required for
//! correctness (a vertex behind the eye has w < 0 and would wrap around), and against a
//! guard band 8 canvas-widths wide, which keeps window coordinates small enough for the
//! rasterizer's fixed-point arithmetic. Triangles inside the guard band but partly off the
//! canvas are not clipped: the rasterizer simply skips the pixels off the canvas.

use super::vertex::Vertex;
use glam::Vec4;

/// Half-width of the guard band in units of the canvas half-width.
pub const GUARD_BAND: f32 = 8.0;

const NEAR: u8 = 1;
const FAR: u8 = 2;
const LEFT: u8 = 4;
const RIGHT: u8 = 8;
const BOTTOM: u8 = 16;
const TOP: u8 = 32;

/// The planes a clip-space position lies outside of, one bit each. The tests are written
/// as "not inside" so that a NaN coordinate counts as outside every plane.
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn outcode(c: Vec4) -> u8 {
    let g = GUARD_BAND * c.w;
    let mut code = 0;
    if !(c.z >= -c.w) {
        code |= NEAR;
    }
    if !(c.z <= c.w) {
        code |= FAR;
    }
    if !(c.x >= -g) {
        code |= LEFT;
    }
    if !(c.x <= g) {
        code |= RIGHT;
    }
    if !(c.y >= -g) {
        code |= BOTTOM;
    }
    if !(c.y <= g) {
        code |= TOP;
    }
    code
}

/// Signed distance of `c` from plane `bit` (inside ≥ 0).
fn distance(c: Vec4, bit: u8) -> f32 {
    let g = GUARD_BAND * c.w;
    match bit {
        NEAR => c.z + c.w,
        FAR => c.w - c.z,
        LEFT => c.x + g,
        RIGHT => g - c.x,
        BOTTOM => c.y + g,
        _ => g - c.y,
    }
}

/// A vertex of a clipped polygon: one of the triangle's own, or a new one on a plane.
#[derive(Clone, Copy, Debug)]
pub enum PolyVertex {
    /// Index into the shape's vertices.
    Original(usize),
    /// A vertex made by the clipper.
    New(Vertex),
}

/// Reusable polygon buffers, so clipping allocates nothing after the first frames.
#[derive(Default)]
pub struct ClipScratch {
    a: Vec<PolyVertex>,
    b: Vec<PolyVertex>,
}

/// Clips triangle `idx` against every plane in `planes`; returns the polygon (possibly empty)
/// in the same winding.
pub fn clip_triangle<'a>(
    s: &'a mut ClipScratch,
    verts: &[Vertex],
    idx: [usize; 3],
    planes: u8,
) -> &'a [PolyVertex] {
    let get = |p: &PolyVertex| match p {
        PolyVertex::Original(i) => verts[*i],
        PolyVertex::New(v) => *v,
    };
    s.a.clear();
    s.a.extend(idx.iter().map(|&i| PolyVertex::Original(i)));
    for bit in [NEAR, FAR, LEFT, RIGHT, BOTTOM, TOP] {
        if planes & bit == 0 {
            continue;
        }
        s.b.clear();
        let n = s.a.len();
        for k in 0..n {
            let (p, q) = (s.a[k], s.a[(k + 1) % n]);
            let (vp, vq) = (get(&p), get(&q));
            let (dp, dq) = (distance(vp.clip, bit), distance(vq.clip, bit));
            if dp >= 0.0 {
                s.b.push(p);
            }
            if (dp >= 0.0) != (dq >= 0.0) {
                let t = dp / (dp - dq);
                s.b.push(PolyVertex::New(vp.lerp(&vq, t)));
            }
        }
        std::mem::swap(&mut s.a, &mut s.b);
        if s.a.len() < 3 {
            s.a.clear();
            break;
        }
    }
    &s.a
}

/// Clips the segment a–b against every plane in `planes` (Liang–Barsky in clip space):
/// `None` when nothing is left, otherwise the two end points (each an original vertex or a
/// new one on a plane).
pub fn clip_segment(
    verts: &[Vertex],
    a: usize,
    b: usize,
    planes: u8,
) -> Option<(PolyVertex, PolyVertex)> {
    let (va, vb) = (verts[a], verts[b]);
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for bit in [NEAR, FAR, LEFT, RIGHT, BOTTOM, TOP] {
        if planes & bit == 0 {
            continue;
        }
        let (da, db) = (distance(va.clip, bit), distance(vb.clip, bit));
        if da < 0.0 && db < 0.0 {
            return None;
        }
        if da < 0.0 {
            t0 = t0.max(da / (da - db));
        } else if db < 0.0 {
            t1 = t1.min(da / (da - db));
        }
        if t0 > t1 {
            return None;
        }
    }
    let end = |t: f32, i: usize| {
        if t == 0.0 && i == a || t == 1.0 && i == b {
            PolyVertex::Original(i)
        } else {
            PolyVertex::New(va.lerp(&vb, t))
        }
    };
    Some((end(t0, a), end(t1, b)))
}
