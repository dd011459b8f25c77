//! The vertex stage: every mesh vertex to clip space, with what the later stages interpolate.
//! Per-vertex lighting (Gouraud and flat shading) evaluates the illumination equation at the
//! vertex and clamps it, as OpenGL does; per-pixel lighting (Phong) keeps the eye-space
//! normal and position instead. Texture coordinates (given or generated, through the
//! texture transform) and the fog depth are computed here too.

use super::state::DrawState;
use crate::shading::lighting::{LightingOptions, SurfacePoint, illuminate_shadowed};
use crate::shading::shadow::{ReceiverShadows, ShadowMap};
use crate::snapshot::ShapeSnapshot;
use glam::{Mat4, Vec3, Vec4};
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

/// What the vertex stage needs besides the shape.
#[derive(Clone, Copy, Debug)]
pub struct VertexContext<'a> {
    /// Eye to clip space.
    pub projection: Mat4,
    /// Canvas width in pixels.
    pub width: u32,
    /// Canvas height in pixels.
    pub height: u32,
    /// Lighting switches.
    pub lighting: LightingOptions,
    /// Fog distance units per virtual-world unit (1, or metres for the older Java 3D fog).
    pub fog_unit: f32,
    /// The shadow map of each light of the snapshot (`None`: no shadow), for per-vertex
    /// lighting: S_j is evaluated at the vertices, the coarse result the lecture warns of.
    pub shadows: &'a [Option<ShadowMap>],
}

/// Runs the vertex stage over every vertex of `shape`'s mesh, into `verts` (cleared first).
pub fn shade_vertices(
    shape: &ShapeSnapshot,
    state: &DrawState,
    ctx: &VertexContext,
    verts: &mut Vec<Vertex>,
) {
    let app = &shape.appearance;
    let mesh = &*shape.mesh;
    let opts = &ctx.lighting;
    let clip_of = ctx.projection * shape.model_view;
    let lit = app.lit;
    let per_pixel = state.shade == ShadeModel::Phong;
    let shadows = ReceiverShadows::new(ctx.shadows, &shape.light_ids, app.receives_shadows);
    // The equation at eye-space point `eye` with normal `n`, each light's S_j from the maps.
    let lit_at = |m: &crate::shading::SurfaceMaterial, n, eye| {
        illuminate_shadowed(
            m,
            shape.ambient,
            &shape.lights,
            &SurfacePoint::seen(eye, n, opts),
            opts,
            |i, l, _| shadows.map_or(1.0, |s| s.factor(i, eye, n, l)),
            |_, _| {},
        )
        .clamped()
    };
    verts.clear();
    verts.reserve(mesh.positions.len());
    for (i, &p) in mesh.positions.iter().enumerate() {
        let clip = clip_of * p.extend(1.0);
        let vc = shape.vertex_color(i);
        let mut v = Vertex {
            clip,
            ..Vertex::default()
        };
        if let Some(fog) = &shape.fog {
            v.fog = -shape.model_view.transform_point3(p).z * fog.per_eye_unit * ctx.fog_unit;
        }
        if app.texturing.is_some() || app.bump.is_some() {
            v.tex_coord = shape.texture_coordinate(i, p);
        }
        if lit {
            let n = shape.eye_normal(i);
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
                let m = app.material.with_vertex_color(app.color_target, vc);
                let c = lit_at(&m, n, eye);
                v.color = c.primary.extend(alpha.clamp(0.0, 1.0));
                if app.two_sided {
                    let b = lit_at(&m, -n, eye);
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
        verts.push(v);
    }
}
