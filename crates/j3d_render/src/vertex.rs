//! The vertex stage and primitive assembly: positions to clip space, per-vertex lighting
//! (Gouraud and flat shading) or the attributes per-pixel lighting needs (Phong), then
//! clipping, the perspective divide, the viewport transform and face culling.

use crate::clip::{ClipScratch, PolyVertex, clip_segment, clip_triangle, outcode};
use crate::lighting::{LightingOptions, illuminate};
use crate::snapshot::{Cull, ShapeSnapshot, vertex_material};
use glam::{Mat4, Vec2, Vec3, Vec4, Vec4Swizzles};
use j3d_core::ShadeModel;

/// A vertex after the vertex stage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vertex {
    /// Clip-space position.
    pub clip: Vec4,
    /// Gouraud/flat: the primary lit colour (clamped) and alpha. Phong: the base colour
    /// (vertex colour or white).
    pub color: Vec4,
    /// Gouraud/flat: the clamped specular colour, added per fragment (separate specular).
    pub specular: Vec3,
    /// Eye-space normal (lit shapes only).
    pub normal: Vec3,
    /// Eye-space position (lit shapes only).
    pub eye: Vec3,
    /// Depth for the fog: eye-space depth in the fog's units (shapes with fog only).
    pub fog: f32,
    /// Texture coordinates (s, t, r, q), after the texture transform (textured and
    /// bump-mapped shapes only). A 2D texture is looked up at (s/q, t/q), a cube map in the
    /// direction (s, t, r).
    pub tex_coord: Vec4,
    /// Two-sided Gouraud/flat lighting: the primary colour lit with the flipped normal,
    /// shown when the triangle faces away. Kept in the vertex so that the clipper
    /// interpolates it like the front colour.
    pub back_color: Vec4,
    /// Two-sided Gouraud/flat lighting: the specular colour lit with the flipped normal.
    pub back_specular: Vec3,
}

impl Vertex {
    /// Linear interpolation of every attribute (used by the clipper).
    pub fn lerp(&self, other: &Vertex, t: f32) -> Vertex {
        Vertex {
            clip: self.clip.lerp(other.clip, t),
            color: self.color.lerp(other.color, t),
            specular: self.specular.lerp(other.specular, t),
            normal: self.normal.lerp(other.normal, t),
            eye: self.eye.lerp(other.eye, t),
            fog: self.fog + (other.fog - self.fog) * t,
            tex_coord: self.tex_coord.lerp(other.tex_coord, t),
            back_color: self.back_color.lerp(other.back_color, t),
            back_specular: self.back_specular.lerp(other.back_specular, t),
        }
    }
}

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

/// Snaps a window coordinate to the rasterizer's 1/256-pixel grid (the guard band keeps it
/// well inside i32; `as` saturates anything else). Same as `round()`, without a libm call.
#[inline]
fn snap(v: f32) -> i32 {
    let s = v * crate::raster::SUBPIXEL as f32;
    (s + 0.5f32.copysign(s)) as i32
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

/// The texture coordinates (s, t, r, q) of mesh vertex `i` at local position `p`:
/// generated (TexCoordGeneration) or from the geometry ((s, t, 0, 1), zero when it has
/// none), then through the texture transform.
fn texture_coordinate(shape: &ShapeSnapshot, i: usize, p: Vec3) -> Vec4 {
    let from_geometry = || {
        shape
            .mesh
            .texcoords
            .get(i)
            .map_or(Vec4::new(0.0, 0.0, 0.0, 1.0), |t| t.extend(0.0).extend(1.0))
    };
    let c = match &shape.appearance.tex_coord_generation {
        Some(tcg) => generated_coordinate(shape, tcg, i, p, from_geometry()),
        None => from_geometry(),
    };
    match shape
        .appearance
        .texturing
        .as_ref()
        .and_then(|t| t.transform)
    {
        Some(m) => m * c,
        None => c,
    }
}

/// TexCoordGeneration for mesh vertex `i` at local position `p`: the coordinates the
/// format asks for (s, t; s, t, r; or all four), the others kept from `given`.
fn generated_coordinate(
    shape: &ShapeSnapshot,
    tcg: &j3d_core::TexCoordGenerationValues,
    i: usize,
    p: Vec3,
    given: Vec4,
) -> Vec4 {
    use j3d_core::TexCoordGeneration as G;
    let planes = |q: Vec4| {
        Vec4::new(
            tcg.plane_s.dot(q),
            tcg.plane_t.dot(q),
            tcg.plane_r.dot(q),
            tcg.plane_q.dot(q),
        )
    };
    // The unit eye-space normal and the unit vector from the eye to the vertex.
    let normal = || {
        (shape.normal_matrix * shape.mesh.normals.get(i).copied().unwrap_or(Vec3::Z))
            .normalize_or_zero()
    };
    let reflected = || {
        let n = normal();
        let u = shape.model_view.transform_point3(p).normalize_or_zero();
        u - 2.0 * n.dot(u) * n
    };
    let g = match tcg.mode {
        // The planes are fixed in virtual-world coordinates (how Java 3D loads them).
        G::EYE_LINEAR => planes(
            shape
                .local_to_vworld
                .as_mat4()
                .transform_point3(p)
                .extend(1.0),
        ),
        G::SPHERE_MAP => {
            let r = reflected();
            let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
            if m > 0.0 {
                Vec4::new(r.x / m + 0.5, r.y / m + 0.5, 0.0, 1.0)
            } else {
                Vec4::new(0.5, 0.5, 0.0, 1.0)
            }
        }
        G::NORMAL_MAP => normal().extend(1.0),
        G::REFLECTION_MAP => reflected().extend(1.0),
        _ => planes(p.extend(1.0)),
    };
    match tcg.components() {
        2 => Vec4::new(g.x, g.y, given.z, given.w),
        3 => g.xyz().extend(given.w),
        _ => g,
    }
}

/// The per-vertex colour of mesh vertex `i`, when the appearance uses vertex colours.
pub fn vertex_color(shape: &ShapeSnapshot, i: usize) -> Option<Vec4> {
    if shape.appearance.vertex_colors {
        shape.mesh.colors.get(i).copied()
    } else {
        None
    }
}

/// The eye-space normal of mesh vertex `i` (zero when the mesh has none): transformed by the
/// normal matrix, and renormalized when the model-view scale is not uniform
/// (GL_NORMALIZE), as OpenGL does.
pub fn eye_normal(shape: &ShapeSnapshot, i: usize) -> Vec3 {
    let n = shape.normal_matrix * shape.mesh.normals.get(i).copied().unwrap_or(Vec3::ZERO);
    if shape.renormalize {
        n.normalize_or_zero()
    } else {
        n
    }
}

/// What the vertex stage needs besides the shape.
#[derive(Clone, Copy, Debug)]
pub struct VertexContext {
    /// Eye to clip space.
    pub projection: Mat4,
    /// Canvas width in pixels.
    pub width: u32,
    /// Canvas height in pixels.
    pub height: u32,
    /// Lighting switches.
    pub lighting: LightingOptions,
    /// Shade model for every lit shape instead of its own.
    pub shade_override: Option<ShadeModel>,
    /// Fog distance units per virtual-world unit (1, or metres for the older Java 3D fog).
    pub fog_unit: f32,
}

/// Runs the vertex stage for one shape into `out`.
pub fn process_shape(shape: &ShapeSnapshot, ctx: &VertexContext, out: &mut ShapeBuffers) {
    let VertexContext {
        projection,
        width,
        height,
        lighting: opts,
        shade_override,
        fog_unit,
    } = ctx;
    let (width, height, shade_override) = (*width, *height, *shade_override);
    out.verts.clear();
    out.screen.clear();
    out.tris.clear();
    out.lines.clear();
    out.points.clear();
    let app = &shape.appearance;
    let mesh = &*shape.mesh;
    let wire = app.polygon_mode == j3d_core::PolygonAttributes::POLYGON_LINE;
    let dots = app.polygon_mode == j3d_core::PolygonAttributes::POLYGON_POINT;
    if mesh.triangles.is_empty() && mesh.lines.is_empty() && mesh.points.is_empty() {
        return;
    }
    let clip_of = *projection * shape.model_view;
    let lit = app.lit;
    let per_pixel = app.effective_shade(shade_override) == ShadeModel::Phong;
    out.verts.reserve(mesh.positions.len());
    for (i, &p) in mesh.positions.iter().enumerate() {
        let clip = clip_of * p.extend(1.0);
        let vc = vertex_color(shape, i);
        let mut v = Vertex {
            clip,
            ..Vertex::default()
        };
        if let Some(fog) = &shape.fog {
            v.fog = -shape.model_view.transform_point3(p).z * fog.per_eye_unit * fog_unit;
        }
        if app.texturing.is_some() || app.bump.is_some() {
            v.tex_coord = texture_coordinate(shape, i, p);
        }
        if lit {
            let n = eye_normal(shape, i);
            let eye = shape.model_view.transform_point3(p);
            let alpha = vc.map_or(1.0, |c| c.w) * app.alpha;
            // Kept for every lit vertex: per-pixel lighting interpolates them, and the pixel
            // probe shows them for the other shade models.
            v.normal = n;
            v.eye = eye;
            if per_pixel {
                v.color = vc
                    .map_or(Vec4::ONE, |c| c.truncate().extend(alpha))
                    .with_w(alpha);
            } else {
                let m = vertex_material(app, vc);
                let c =
                    illuminate(&m, shape.ambient, &shape.lights, n, eye, opts, |_, _| {}).clamped();
                v.color = c.primary.extend(alpha.clamp(0.0, 1.0));
                if app.two_sided {
                    let b = illuminate(&m, shape.ambient, &shape.lights, -n, eye, opts, |_, _| {})
                        .clamped();
                    v.back_color = b.primary.extend(alpha.clamp(0.0, 1.0));
                    v.back_specular = b.specular;
                }
                v.specular = c.specular;
            }
        } else {
            let base = vc.map_or(app.unlit_color.extend(1.0), |c| c);
            v.color = base
                .truncate()
                .clamp(Vec3::ZERO, Vec3::ONE)
                .extend((base.w * app.alpha).clamp(0.0, 1.0));
        }
        out.verts.push(v);
    }
    let to_screen = |v: &Vertex| {
        let inv_w = 1.0 / v.clip.w;
        let Vec2 { x, y } =
            crate::camera::viewport(v.clip.x * inv_w, v.clip.y * inv_w, width, height);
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
                crate::clip::PolyVertex::Original(i) => *i as u32,
                crate::clip::PolyVertex::New(v) => {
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
