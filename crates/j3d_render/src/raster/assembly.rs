//! Primitive assembly: the shaded vertices of a shape into triangles, line segments and
//! points in window coordinates. Triangles are clipped where they leave the clip volume
//! (`clip`), divided by w, put through the viewport transform, and culled by their winding.

use super::clip::{ClipScratch, PolyVertex, clip_segment, clip_triangle, outcode};
use super::coverage::snap;
use super::state::DrawState;
use super::vertex::{Vertex, VertexContext, shade_vertices};
use crate::snapshot::ShapeSnapshot;
use crate::snapshot::appearance::Cull;
use crate::snapshot::camera::viewport;
use glam::Vec2;
use j3d_core::PolygonAttributes;

/// A vertex in window coordinates: pixels with y down (row 0 at the top), depth in [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ScreenVertex {
    /// Column coordinate in pixels.
    pub x: f32,
    /// Row coordinate in pixels, from the top.
    pub y: f32,
    /// Window depth, 0 at the near plane, 1 at the far plane.
    pub z: f32,
    /// 1/w, for perspective-correct interpolation.
    pub inv_w: f32,
    /// `x` snapped to 1/256 pixel (rounded half away from zero), for the exact edge tests.
    pub fx: i32,
    /// `y` snapped to 1/256 pixel.
    pub fy: i32,
}

/// A triangle ready for rasterization: three vertex indices (already wound so that the
/// triangle has positive area on screen) and the vertex whose colour flat shading uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tri {
    /// Vertex indices into the shape's buffers.
    pub v: [u32; 3],
    /// The provoking vertex (the last vertex in OpenGL order).
    pub provoking: u32,
    /// True when the triangle faces away from the viewer (for two-sided lighting).
    pub back_facing: bool,
}

/// The per-shape output of the vertex stage, kept between frames so their memory is reused.
#[derive(Default)]
pub struct ShapeBuffers {
    /// Vertices (the mesh's, then the ones the clipper made).
    pub verts: Vec<Vertex>,
    /// The same vertices in window coordinates.
    pub screen: Vec<ScreenVertex>,
    /// Triangles that survived clipping and culling.
    pub tris: Vec<Tri>,
    /// Line segments (LineArrays, and the edges of polygons drawn as POLYGON_LINE).
    pub lines: Vec<[u32; 2]>,
    /// Points (PointArrays, and the vertices of polygons drawn as POLYGON_POINT).
    pub points: Vec<u32>,
    /// The clip planes each mesh vertex lies outside of (see `clip::outcode`).
    codes: Vec<u8>,
    clip: ClipScratch,
}

/// Runs the vertex stage and primitive assembly for one shape into `out`.
pub fn process_shape(
    shape: &ShapeSnapshot,
    state: &DrawState,
    ctx: &VertexContext,
    out: &mut ShapeBuffers,
) {
    out.verts.clear();
    out.screen.clear();
    out.tris.clear();
    out.lines.clear();
    out.points.clear();
    let mesh = &*shape.mesh;
    if mesh.triangles.is_empty() && mesh.lines.is_empty() && mesh.points.is_empty() {
        return;
    }
    shade_vertices(shape, state, ctx, &mut out.verts);
    let size = (ctx.width, ctx.height);
    out.screen
        .extend(out.verts.iter().map(|v| to_screen(v, size)));
    out.codes.clear();
    out.codes.extend(out.verts.iter().map(|v| outcode(v.clip)));
    let ShapeBuffers {
        verts,
        screen,
        tris,
        lines,
        points,
        codes,
        clip,
    } = out;
    let mut p = Primitives {
        verts,
        screen,
        tris,
        lines,
        points,
        size,
    };
    for &i in &mesh.points {
        if codes.get(i as usize) == Some(&0) {
            p.points.push(i);
        }
    }
    for l in &mesh.lines {
        let (Some(&ca), Some(&cb)) = (codes.get(l[0] as usize), codes.get(l[1] as usize)) else {
            continue;
        };
        if ca & cb == 0 {
            p.line(l[0], l[1], ca | cb);
        }
    }
    let mode = shape.appearance.polygon_mode;
    let cull = shape.appearance.cull;
    for t in &mesh.triangles {
        let (Some(&c0), Some(&c1), Some(&c2)) = (
            codes.get(t[0] as usize),
            codes.get(t[1] as usize),
            codes.get(t[2] as usize),
        ) else {
            continue;
        };
        p.face(*t, [c0, c1, c2], mode, cull, clip);
    }
}

/// The vertex in window coordinates: the perspective divide and the viewport transform of
/// a `size` canvas, snapped for the edge tests.
fn to_screen(v: &Vertex, (width, height): (u32, u32)) -> ScreenVertex {
    let inv_w = 1.0 / v.clip.w;
    let Vec2 { x, y } = viewport(v.clip.x * inv_w, v.clip.y * inv_w, width, height);
    ScreenVertex {
        x,
        y,
        z: (v.clip.z * inv_w + 1.0) * 0.5,
        inv_w,
        fx: snap(x),
        fy: snap(y),
    }
}

/// A shape's primitives while they are assembled, with the vertices clipping adds.
struct Primitives<'a> {
    verts: &'a mut Vec<Vertex>,
    screen: &'a mut Vec<ScreenVertex>,
    tris: &'a mut Vec<Tri>,
    lines: &'a mut Vec<[u32; 2]>,
    points: &'a mut Vec<u32>,
    /// The canvas size.
    size: (u32, u32),
}

impl Primitives<'_> {
    /// The index of a vertex of a clipped primitive: one of the shape's own, or a new one
    /// on a clip plane, appended.
    fn vertex(&mut self, v: &PolyVertex) -> u32 {
        match v {
            PolyVertex::Original(i) => *i as u32,
            PolyVertex::New(v) => {
                self.verts.push(*v);
                self.screen.push(to_screen(v, self.size));
                (self.verts.len() - 1) as u32
            }
        }
    }

    /// Segment a–b whose end points lie outside the clip planes `codes`, clipped where it
    /// leaves the clip volume.
    fn line(&mut self, a: u32, b: u32, codes: u8) {
        if codes == 0 {
            self.lines.push([a, b]);
            return;
        }
        if let Some((p, q)) = clip_segment(self.verts, a as usize, b as usize, codes) {
            let (p, q) = (self.vertex(&p), self.vertex(&q));
            self.lines.push([p, q]);
        }
    }

    /// Face `t` with the outcodes of its vertices, as the polygon mode draws it: its
    /// vertices (POLYGON_POINT), its edges (POLYGON_LINE) or the triangle, clipped and fanned
    /// where it crosses the clip volume, then culled.
    fn face(&mut self, t: [u32; 3], codes: [u8; 3], mode: i32, cull: Cull, clip: &mut ClipScratch) {
        if codes[0] & codes[1] & codes[2] != 0 {
            return;
        }
        let inside = codes[0] | codes[1] | codes[2] == 0;
        let provoking = t[2];
        if mode == PolygonAttributes::POLYGON_POINT {
            // A face that survives culling draws its vertices inside the view.
            if inside && facing(self.screen, t, cull).is_none() {
                return;
            }
            for k in 0..3 {
                if codes[k] == 0 {
                    self.points.push(t[k]);
                }
            }
            return;
        }
        if mode == PolygonAttributes::POLYGON_LINE {
            // A face that survives culling draws its three edges.
            if inside && facing(self.screen, t, cull).is_none() {
                return;
            }
            for (a, b) in [(0, 1), (1, 2), (2, 0)] {
                if codes[a] & codes[b] == 0 {
                    self.line(t[a], t[b], codes[a] | codes[b]);
                }
            }
            return;
        }
        if inside {
            push_tri(self.tris, self.screen, t, provoking, cull);
            return;
        }
        // Clip against the planes the triangle crosses, then fan the polygon.
        let idx = t.map(|i| i as usize);
        let poly = clip_triangle(clip, self.verts, idx, codes[0] | codes[1] | codes[2]);
        let mut ids = [0u32; 16];
        let count = poly.len().min(ids.len());
        for (k, v) in poly.iter().take(count).enumerate() {
            ids[k] = self.vertex(v);
        }
        for k in 1..count.saturating_sub(1) {
            push_tri(
                self.tris,
                self.screen,
                [ids[0], ids[k], ids[k + 1]],
                provoking,
                cull,
            );
        }
    }
}

/// Culls by the winding in window space (counter-clockwise in OpenGL's y-up window
/// coordinates is the front) and stores the triangle wound for the rasterizer.
fn push_tri(tris: &mut Vec<Tri>, screen: &[ScreenVertex], v: [u32; 3], provoking: u32, cull: Cull) {
    if let Some((v, back_facing)) = facing(screen, v, cull) {
        tris.push(Tri {
            v,
            provoking,
            back_facing,
        });
    }
}

/// The triangle wound with positive area on screen and whether it faces away, or `None`
/// when it is culled or has no area.
fn facing(screen: &[ScreenVertex], v: [u32; 3], cull: Cull) -> Option<([u32; 3], bool)> {
    let [a, b, c] = v.map(|i| screen[i as usize]);
    // Signed area in y-down pixel coordinates: negative means counter-clockwise in GL.
    let area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if !area.is_finite() || area == 0.0 {
        return None;
    }
    let back_facing = area > 0.0;
    let culled = match cull {
        Cull::None => false,
        Cull::Back => back_facing,
        Cull::Front => !back_facing,
    };
    if culled {
        return None;
    }
    Some((
        if back_facing { v } else { [v[0], v[2], v[1]] },
        back_facing,
    ))
}
