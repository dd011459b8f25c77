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
    let (width, height) = (ctx.width, ctx.height);
    out.verts.clear();
    out.screen.clear();
    out.tris.clear();
    out.lines.clear();
    out.points.clear();
    let app = &shape.appearance;
    let mesh = &*shape.mesh;
    let wire = app.polygon_mode == PolygonAttributes::POLYGON_LINE;
    let dots = app.polygon_mode == PolygonAttributes::POLYGON_POINT;
    if mesh.triangles.is_empty() && mesh.lines.is_empty() && mesh.points.is_empty() {
        return;
    }
    shade_vertices(shape, state, ctx, &mut out.verts);
    let to_screen = |v: &Vertex| {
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
    };
    out.screen.extend(out.verts.iter().map(to_screen));
    out.codes.clear();
    out.codes.extend(out.verts.iter().map(|v| outcode(v.clip)));
    let ShapeBuffers {
        verts,
        screen,
        tris,
        lines,
        points,
        codes: vertex_codes,
        clip,
        ..
    } = out;
    // A segment, clipped where it leaves the clip volume.
    let mut push_line =
        |verts: &mut Vec<Vertex>, screen: &mut Vec<ScreenVertex>, a: u32, b: u32, codes: u8| {
            if codes == 0 {
                lines.push([a, b]);
                return;
            }
            if let Some((p, q)) = clip_segment(verts, a as usize, b as usize, codes) {
                let mut id = |v: PolyVertex| match v {
                    PolyVertex::Original(i) => i as u32,
                    PolyVertex::New(v) => {
                        verts.push(v);
                        screen.push(to_screen(&v));
                        (verts.len() - 1) as u32
                    }
                };
                let (p, q) = (id(p), id(q));
                lines.push([p, q]);
            }
        };
    for &i in &mesh.points {
        if vertex_codes.get(i as usize) == Some(&0) {
            points.push(i);
        }
    }
    for l in &mesh.lines {
        let (Some(&ca), Some(&cb)) = (
            vertex_codes.get(l[0] as usize),
            vertex_codes.get(l[1] as usize),
        ) else {
            continue;
        };
        if ca & cb == 0 {
            push_line(verts, screen, l[0], l[1], ca | cb);
        }
    }
    for t in &mesh.triangles {
        let idx = [t[0] as usize, t[1] as usize, t[2] as usize];
        let (Some(&c0), Some(&c1), Some(&c2)) = (
            vertex_codes.get(idx[0]),
            vertex_codes.get(idx[1]),
            vertex_codes.get(idx[2]),
        ) else {
            continue;
        };
        let codes = [c0, c1, c2];
        if codes[0] & codes[1] & codes[2] != 0 {
            continue;
        }
        let provoking = t[2];
        if dots {
            // POLYGON_POINT: a face that survives culling draws its vertices inside the view.
            if codes[0] | codes[1] | codes[2] == 0
                && facing(screen, [t[0], t[1], t[2]], app.cull).is_none()
            {
                continue;
            }
            for k in 0..3 {
                if codes[k] == 0 {
                    points.push(t[k]);
                }
            }
            continue;
        }
        if wire {
            // POLYGON_LINE: a face that survives culling draws its three edges.
            if codes[0] | codes[1] | codes[2] == 0
                && facing(screen, [t[0], t[1], t[2]], app.cull).is_none()
            {
                continue;
            }
            for (a, b) in [(0, 1), (1, 2), (2, 0)] {
                if codes[a] & codes[b] == 0 {
                    push_line(verts, screen, t[a], t[b], codes[a] | codes[b]);
                }
            }
            continue;
        }
        if codes[0] | codes[1] | codes[2] == 0 {
            push_tri(tris, screen, [t[0], t[1], t[2]], provoking, app.cull);
            continue;
        }
        // Clip against the planes the triangle crosses, then fan the polygon.
        let poly = clip_triangle(clip, verts, idx, codes[0] | codes[1] | codes[2]);
        let mut ids = [0u32; 16];
        let count = poly.len().min(ids.len());
        for (k, v) in poly.iter().take(count).enumerate() {
            ids[k] = match v {
                PolyVertex::Original(i) => *i as u32,
                PolyVertex::New(v) => {
                    verts.push(*v);
                    screen.push(to_screen(v));
                    (verts.len() - 1) as u32
                }
            };
        }
        for k in 1..count.saturating_sub(1) {
            push_tri(
                tris,
                screen,
                [ids[0], ids[k], ids[k + 1]],
                provoking,
                app.cull,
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
