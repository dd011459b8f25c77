//! What a fragment of a triangle gets, given its perspective-correct barycentric weights:
//! the interpolated colour (Gouraud, flat), the texture stage on it, or the illumination
//! equation evaluated per pixel with the interpolated normal (Phong, bump mapping).

use super::assembly::{ShapeBuffers, Tri};
use super::vertex::Vertex;
use crate::shading::bump::{Bump, SurfaceDerivatives};
use crate::shading::lighting::{LightingOptions, SurfacePoint, illuminate_shadowed};
use crate::shading::lighting_lanes::LaneLighting;
use crate::shading::shadow::ReceiverShadows;
use crate::shading::texture_stage::Texturing;
use crate::snapshot::ShapeSnapshot;
use glam::{Vec3, Vec4, Vec4Swizzles};

/// What a fragment gets: its perspective-correct barycentric weights of vertices 1 and 2.
pub trait Shader {
    fn shade(&self, p1: f32, p2: f32) -> Vec4;
    /// The colour planes when the colour is linear in the barycentrics (then the SIMD span
    /// loop can draw it).
    fn color_planes(&self) -> Option<[Vec4; 3]> {
        None
    }
    /// What deferred shading keeps of the fragment instead of shading it: the shape's index
    /// and its surface (`None`: the fragment is shaded at once, as forward).
    fn deferred(&self, _p1: f32, _p2: f32) -> Option<(u32, Surface)> {
        None
    }
    /// Per-pixel shading in batches, eight fragments at a time (`None`: one fragment at a
    /// time through [`Shader::shade`]).
    fn batched(&self) -> Option<Batched<'_>> {
        None
    }
}

/// Interpolated (Gouraud) or constant (flat) colour. The primary and the specular colour
/// were clamped separately at the vertices (OpenGL's separate specular colour); since
/// interpolation is linear, interpolating their sum equals adding them per fragment.
pub struct ColorShader {
    c0: Vec4,
    d1: Vec4,
    d2: Vec4,
}

impl ColorShader {
    /// The shader that mixes the colours of `a`, `b` and `c`.
    pub fn new(a: &Vertex, b: &Vertex, c: &Vertex) -> ColorShader {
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
pub struct PhongShader<'a> {
    /// The shape (its material, lights and ambient sum).
    pub shape: &'a ShapeSnapshot,
    /// Its index among the frame's shapes.
    pub shape_index: u32,
    /// The triangle's vertices (normal, eye position, base colour, texture coordinates).
    pub v: [Vertex; 3],
    /// The lighting switches.
    pub lighting: LightingOptions,
    /// The texture stage, if the shape is textured.
    pub texturing: Option<&'a Texturing>,
    /// The triangle's texture level of detail.
    pub lod: f32,
    /// A bump map with the triangle's surface derivatives in eye coordinates.
    pub bump: Option<(&'a Bump, SurfaceDerivatives)>,
    /// The shadow maps that fall on the shape (S_j per pixel), if any.
    pub shadows: Option<ReceiverShadows<'a>>,
}

/// Gouraud or flat colours with a texture: the texture stage applies to the interpolated
/// primary colour, then the specular colour is added (OpenGL's separate specular colour).
pub struct TextureShader<'a> {
    /// The vertices whose colours are interpolated (three times the provoking vertex when
    /// flat shaded).
    pub colors: [Vertex; 3],
    /// Texture coordinates at the three vertices.
    pub tex_coord: [Vec4; 3],
    /// The texture stage.
    pub texturing: &'a Texturing,
    /// The triangle's texture level of detail.
    pub lod: f32,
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

/// A triangle's texture level of detail ([`Texturing::level_of_detail`]) from its texture
/// coordinates and its screen positions.
#[inline]
pub fn level_of_detail(buf: &ShapeBuffers, tri: &Tri, t: &Texturing) -> f32 {
    t.level_of_detail(
        tri.v.map(|i| buf.verts[i as usize].tex_coord),
        tri.v.map(|i| {
            let s = buf.screen[i as usize];
            glam::Vec2::new(s.x, s.y)
        }),
    )
}

/// What per-pixel shading needs at one visible point, once the raster stages have
/// interpolated it: the eye-space position and normal (bump map applied), the interpolated
/// base colour (vertex colours and alpha) and the texel (the texture lookup done). Forward
/// shading evaluates it at once; deferred shading keeps it in the G-buffer for pass 2.
#[derive(Clone, Copy, Debug, Default)]
pub struct Surface {
    /// Eye-space position.
    pub eye: Vec3,
    /// Eye-space unit normal (zero when it degenerates).
    pub normal: Vec3,
    /// Interpolated base colour (the material's colour target when vertex colours are on;
    /// its alpha is the fragment's).
    pub base: Vec4,
    /// The texel the texture stage applies, when the shape is textured.
    pub texel: Option<Vec4>,
}

/// The illumination equation per pixel: `shape`'s material (with the vertex colour) lit at
/// `s` by every light reaching the shape, `S_j` from `shadows`, then the texture stage.
/// The one per-pixel shading function of forward and deferred shading.
#[inline]
pub fn shade_surface(
    shape: &ShapeSnapshot,
    lighting: &LightingOptions,
    shadows: Option<ReceiverShadows>,
    s: &Surface,
) -> Vec4 {
    let app = &shape.appearance;
    let m = app
        .material
        .with_vertex_color(app.color_target, app.vertex_colors.then_some(s.base));
    let (eye, n) = (s.eye, s.normal);
    let c = illuminate_shadowed(
        &m,
        shape.ambient,
        &shape.lights,
        &SurfacePoint::seen(eye, n, lighting),
        lighting,
        |i, l, _| shadows.map_or(1.0, |sh| sh.factor(i, eye, n, l)),
        |_, _| {},
    );
    match (&app.texturing, s.texel) {
        (Some(t), Some(texel)) => t.apply(c.primary.extend(s.base.w), c.specular, texel),
        _ => c.total().extend(s.base.w),
    }
}

/// How a shader's fragments are shaded in batches.
pub struct Batched<'a> {
    /// The lane-wise illumination equation.
    pub lanes: LaneLighting<'a>,
    /// The triangle's vertices, when the batch interpolates the surfaces itself
    /// ([`crate::raster::shade_batch::ShadeBatch::interpolate`]; no bump map); otherwise
    /// each fragment's surface comes from [`Shader::deferred`].
    pub vertices: Option<&'a [Vertex; 3]>,
}

/// [`shade_surface`] for eight surfaces of `shape` at once, when the lane-wise equation
/// computes the same colours: the shape receives no shadow, has no texture and no vertex
/// colours, and the options are Java 3D's (halfway vector, infinite viewer).
pub fn lane_lighting<'a>(
    shape: &'a ShapeSnapshot,
    lighting: &LightingOptions,
    shadows: Option<ReceiverShadows>,
) -> Option<LaneLighting<'a>> {
    let app = &shape.appearance;
    if shadows.is_some() || app.texturing.is_some() || app.vertex_colors {
        return None;
    }
    LaneLighting::new(app.material, shape.ambient, &shape.lights, lighting)
}

impl PhongShader<'_> {
    /// The interpolated surface at the fragment with weights `p1`, `p2`.
    #[inline(always)]
    pub fn surface_at(&self, p1: f32, p2: f32) -> Surface {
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
        let texel = self.texturing.map(|t| {
            let tc = a.tex_coord * p0 + b.tex_coord * p1 + c.tex_coord * p2;
            t.sample(tc, self.lod)
        });
        Surface {
            eye: a.eye * p0 + b.eye * p1 + c.eye * p2,
            normal: n,
            base: a.color * p0 + b.color * p1 + c.color * p2,
            texel,
        }
    }
}

impl Shader for PhongShader<'_> {
    #[inline(always)]
    fn shade(&self, p1: f32, p2: f32) -> Vec4 {
        shade_surface(
            self.shape,
            &self.lighting,
            self.shadows,
            &self.surface_at(p1, p2),
        )
    }

    fn deferred(&self, p1: f32, p2: f32) -> Option<(u32, Surface)> {
        Some((self.shape_index, self.surface_at(p1, p2)))
    }

    fn batched(&self) -> Option<Batched<'_>> {
        let lanes = lane_lighting(self.shape, &self.lighting, self.shadows)?;
        Some(Batched {
            lanes,
            vertices: self.bump.is_none().then_some(&self.v),
        })
    }
}
