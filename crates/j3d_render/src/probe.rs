//! The pixel probe: which surface a pixel shows, and the lecture's illumination equation
//! evaluated for it term by term.
//!
//! After a frame is drawn, [`Renderer::probe`](crate::Renderer::probe) finds the triangle
//! that won the pixel's depth test and explains its colour:
//!
//! * per-pixel (Phong) shading: the equation at the pixel, with the interpolated normal;
//! * Gouraud shading: the equation at the three vertices (each clamped, as OpenGL clamps
//!   vertex colours) and the perspective-correct weights that mix them into the pixel;
//! * flat shading: the equation at the provoking vertex.
//!
//! Every equation lists emissive, ambient and, for every light of the scene, whether it
//! reaches the shape (enabled, influencing bounds, scopes) and its diffuse and specular
//! share with attenuation and spot factor. The texture and fog stages that follow lighting
//! are shown with their numbers, and [`PixelProbe::predicted`] adds it all up again: the
//! tests check that this sum is the pixel the renderer drew.

use crate::raster::assembly::ShapeBuffers;
use crate::raster::shaders::level_of_detail;
use crate::raster::state::DrawState;
use crate::raster::triangle_setup::fragment_at;
use crate::shading::bump::surface_derivatives;
use crate::shading::lighting::{
    Illumination, LightTerm, LightingOptions, SurfaceMaterial, SurfacePoint, illuminate_shadowed,
};
use crate::shading::quantize::pack_scaled;
use crate::shading::screen_door::keeps;
use crate::shading::shadow::{ReceiverShadows, ShadowMap, ShadowTest};
use crate::shading::{Texels, Texturing};
use crate::snapshot::light_reach::LightReach;
use crate::snapshot::{ShapeSnapshot, Snapshot};
use glam::{Vec2, Vec3, Vec4, Vec4Swizzles};
use j3d_core::ShadeModel;
use j3d_core::lights::LightKind;

/// One light of the scene as the probed surface sees it.
#[derive(Clone, Debug, PartialEq)]
pub struct LightShare {
    /// Index into [`Snapshot::lights`].
    pub light: usize,
    /// The Java class: `AmbientLight`, `DirectionalLight`, `PointLight` or `SpotLight`.
    pub kind: &'static str,
    /// The light colour `Lc`.
    pub color: Vec3,
    /// Whether it reaches the shape (the bounds verdict).
    pub reach: LightReach,
    /// Its diffuse and specular share, for a non-ambient light that reaches the shape.
    pub term: Option<LightTerm>,
    /// The shadow factor S_j at the point (1 without a shadow map, or where the light does
    /// not light the point anyway); the term is already multiplied by it.
    pub shadow: f32,
    /// The depth test that gave [`LightShare::shadow`]: the distance the light's map
    /// stores where the point falls against the point's own (`None` without a map, or
    /// where the map does not cover the point).
    pub shadow_test: Option<ShadowTest>,
}

/// The illumination equation evaluated at one point.
#[derive(Clone, Debug, PartialEq)]
pub struct Equation {
    /// The point, in eye coordinates.
    pub position: Vec3,
    /// The unit normal n used there (flipped for a back face lit two-sided).
    pub normal: Vec3,
    /// The unit vector v to the viewer ((0, 0, 1) for Java 3D's infinite viewer).
    pub view: Vec3,
    /// The reflection coefficients (with a vertex colour in place of its colour target).
    pub material: SurfaceMaterial,
    /// `min(1, ΣAmbient)`: the ambient lights that reach the shape.
    pub ambient_light: Vec3,
    /// `Ke`.
    pub emissive: Vec3,
    /// `Ka · min(1, ΣAmbient)`.
    pub ambient: Vec3,
    /// Every light of the scene, in the scene's order.
    pub lights: Vec<LightShare>,
    /// The sums, not clamped: emissive + ambient + Σ diffuse, and Σ specular.
    pub sum: Illumination,
}

/// A vertex of the probed triangle.
#[derive(Clone, Debug, PartialEq)]
pub struct ProbedVertex {
    /// The equation at the vertex; `None` for a vertex the clipper made (its colour is
    /// interpolated between two vertices of the mesh).
    pub equation: Option<Equation>,
    /// The colour the vertex carries: both parts clamped to [0, 1].
    pub color: Illumination,
    /// Its alpha.
    pub alpha: f32,
}

/// How the pixel's colour comes from the lighting.
#[derive(Clone, Debug, PartialEq)]
pub enum Shading {
    /// Per-pixel lighting: the equation at the pixel ([`PixelProbe::at_pixel`]).
    PerPixel,
    /// Gouraud: the vertex colours, mixed with [`PixelProbe::weights`].
    Gouraud(Box<[ProbedVertex; 3]>),
    /// Flat: the provoking vertex's colour.
    Flat(Box<ProbedVertex>),
    /// Not lit: the interpolated colour of the vertices (ColoringAttributes or per-vertex).
    Unlit,
}

/// The texture stage at the pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct TexelShare {
    /// The texture stage (mode, blend colour, image).
    pub stage: Texturing,
    /// The texture coordinates (s, t, r, q).
    pub tex_coord: Vec4,
    /// For a cube map: the face the direction (s, t, r) hits and the point on it.
    pub cube_face: Option<j3d_core::CubeFacePoint>,
    /// The triangle's level of detail λ = log2(texels per pixel): above 0 the texture is
    /// minified, and a mipmapped texture reads its levels around λ.
    pub lod: f32,
    /// The filtered texel.
    pub texel: Vec4,
}

/// The fog stage at the pixel: `f·C + (1 − f)·Cfog`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogShare {
    /// The fog factor f (1: no fog).
    pub factor: f32,
    /// The fog colour.
    pub color: Vec3,
}

/// What the probe found at a pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelProbe {
    /// Pixel column.
    pub x: u32,
    /// Pixel row, from the top.
    pub y: u32,
    /// Index of the shape into [`Snapshot::shapes`].
    pub shape: usize,
    /// The shape's name (`Shape3D.setName`), if it has one.
    pub shape_name: Option<String>,
    /// The window depth of the fragment.
    pub depth: f32,
    /// The shade model the triangle was drawn with.
    pub shade: ShadeModel,
    /// The triangle faces away from the viewer.
    pub back_facing: bool,
    /// Perspective-correct weights of the triangle's three vertices at the pixel centre.
    pub weights: [f32; 3],
    /// The equation at the pixel, with the interpolated normal and position (for per-pixel
    /// shading this is the pixel's colour; for Gouraud and flat shading it shows what
    /// per-pixel lighting would give there). `None` for an unlit shape.
    pub at_pixel: Option<Equation>,
    /// How the colour comes from the lighting.
    pub shading: Shading,
    /// The colour an unlit shape shows before texture and fog (interpolated, or the
    /// provoking vertex's when flat shaded); its alpha is the fragment's alpha.
    pub base: Vec4,
    /// A line or a point of some shape passes through this pixel: it may be drawn over the
    /// surface explained here (the probe explains triangles only).
    pub line_or_point: bool,
    /// The texture stage, if the shape is textured.
    pub texture: Option<TexelShare>,
    /// The fog stage, if a fog reaches the shape.
    pub fog: Option<FogShare>,
    /// The shape is blended over what lies below (then the pixel mixes both).
    pub blended: bool,
    /// The pixel as drawn (RGBA).
    pub rendered: [u8; 4],
}

impl Equation {
    /// The equation for `shape` at eye-space point `p` with unit normal `n`.
    fn evaluate(
        snap: &Snapshot,
        shape: &ShapeSnapshot,
        material: SurfaceMaterial,
        (n, p): (Vec3, Vec3),
        opts: &LightingOptions,
        shadows: Option<ReceiverShadows>,
    ) -> Equation {
        let mut terms: Vec<Option<LightTerm>> = vec![None; snap.lights.len()];
        let mut s_j = vec![1.0; snap.lights.len()];
        let mut tests = vec![None; snap.lights.len()];
        let sum = illuminate_shadowed(
            &material,
            shape.ambient,
            &shape.lights,
            &SurfacePoint::seen(p, n, opts),
            opts,
            |i, l, _| {
                let test = shadows.and_then(|r| r.test(i, p, n, l));
                let s = test.map_or(1.0, |t| t.factor);
                s_j[shape.light_ids[i]] = s;
                tests[shape.light_ids[i]] = test;
                s
            },
            |i, t| {
                terms[shape.light_ids[i]] = Some(*t);
            },
        );
        let lights = snap
            .lights
            .iter()
            .enumerate()
            .map(|(i, l)| LightShare {
                light: i,
                kind: match l.values.kind {
                    LightKind::Ambient => "AmbientLight",
                    LightKind::Directional { .. } => "DirectionalLight",
                    LightKind::Point { .. } => "PointLight",
                    LightKind::Spot { .. } => "SpotLight",
                },
                color: l.values.color,
                reach: shape.reach.get(i).copied().unwrap_or(LightReach::Disabled),
                term: terms[i],
                shadow: s_j[i],
                shadow_test: tests[i],
            })
            .collect();
        let ambient_light = shape.ambient.min(Vec3::ONE);
        Equation {
            position: p,
            normal: n,
            view: if opts.local_viewer {
                (-p).normalize_or_zero()
            } else {
                Vec3::Z
            },
            material,
            ambient_light,
            emissive: material.emissive,
            ambient: material.ambient * ambient_light,
            lights,
            sum,
        }
    }
}

impl PixelProbe {
    /// The colour the breakdown adds up to, in [0, 1] before quantisation: the lighting
    /// (per pixel, or the vertex colours mixed by the weights), the texture stage, the fog.
    pub fn predicted(&self) -> Vec4 {
        let w = self.weights;
        let (primary, specular) = match &self.shading {
            Shading::PerPixel => {
                let sum = self.at_pixel.as_ref().map(|e| e.sum).unwrap_or_default();
                if self.texture.is_some() {
                    (sum.primary, sum.specular)
                } else {
                    (sum.primary + sum.specular, Vec3::ZERO)
                }
            }
            Shading::Gouraud(v) => (
                v[0].color.primary * w[0] + v[1].color.primary * w[1] + v[2].color.primary * w[2],
                v[0].color.specular * w[0]
                    + v[1].color.specular * w[1]
                    + v[2].color.specular * w[2],
            ),
            Shading::Flat(v) => (v.color.primary, v.color.specular),
            Shading::Unlit => (self.base.truncate(), Vec3::ZERO),
        };
        let mut c = match &self.texture {
            None => (primary + specular)
                .clamp(Vec3::ZERO, Vec3::ONE)
                .extend(self.base.w),
            Some(_) => primary.extend(self.base.w),
        };
        if let Some(t) = &self.texture {
            c = t.stage.apply(c, specular, t.texel);
        }
        if let Some(f) = &self.fog {
            c = (c.truncate() * f.factor + f.color * (1.0 - f.factor)).extend(c.w);
        }
        c
    }

    /// The predicted colour as the renderer would store it (RGBA8).
    pub fn predicted_rgba8(&self) -> [u8; 4] {
        pack_scaled(self.predicted() * 255.0).to_le_bytes()
    }
}

/// The probe of pixel (x, y) of the frame `buffers` and `states` hold for `snap`; `None`
/// when no triangle covers it (the background shows).
pub fn probe(
    snap: &Snapshot,
    buffers: &[ShapeBuffers],
    states: &[DrawState],
    opts: &LightingOptions,
    (image, shadows): (&image::RgbaImage, &[Option<ShadowMap>]),
    (x, y): (u32, u32),
) -> Option<PixelProbe> {
    if x >= snap.camera.width || y >= snap.camera.height {
        return None;
    }
    // Replay the depth test at this pixel, in draw order.
    let mut depth = 1.0f32;
    let mut top = None;
    for (s, (buf, state)) in buffers.iter().zip(states).enumerate() {
        for (t, tri) in buf.tris.iter().enumerate() {
            let Some((z, w)) = fragment_at(buf, tri, x as i64, y as i64) else {
                continue;
            };
            let y_gl = snap.camera.height as i64 - 1 - y as i64;
            if (state.depth_test && z > depth)
                || (state.screen_door < 16 && !keeps(state.screen_door, x as i64, y_gl))
            {
                continue;
            }
            if state.depth_write {
                depth = z;
            }
            top = Some((s, t, z, w));
        }
    }
    let (s, t, z, weights) = top?;
    let shape = &snap.shapes[s];
    let buf = &buffers[s];
    let state = &states[s];
    let tri = buf.tris[t];
    let app = &shape.appearance;
    let verts = tri.v.map(|i| buf.verts[i as usize]);
    let receiver = ReceiverShadows::new(shadows, &shape.light_ids, app.receives_shadows);
    let mix4 =
        |f: &dyn Fn(usize) -> Vec4| f(0) * weights[0] + f(1) * weights[1] + f(2) * weights[2];
    // The colour the vertices carry into the pixel: flat shading takes the provoking
    // vertex's for the whole triangle (colour and alpha), the others interpolate.
    let base = if state.shade == ShadeModel::Flat {
        buf.verts[tri.provoking as usize].color
    } else {
        mix4(&|k| verts[k].color)
    };
    let flip = state.two_sided && tri.back_facing;
    let sign = if flip { -1.0 } else { 1.0 };
    // The mesh vertex behind a buffer vertex (the clipper appends new ones after the mesh's).
    let mesh_vertex = |i: u32| ((i as usize) < shape.mesh.positions.len()).then_some(i as usize);
    let vertex = |i: u32| -> ProbedVertex {
        let v = &buf.verts[i as usize];
        let (color, specular) = if flip {
            (v.back_color, v.back_specular)
        } else {
            (v.color, v.specular)
        };
        let equation = mesh_vertex(i).map(|m| {
            let material = app
                .material
                .with_vertex_color(app.color_target, shape.vertex_color(m));
            Equation::evaluate(
                snap,
                shape,
                material,
                (sign * v.normal, v.eye),
                opts,
                receiver,
            )
        });
        ProbedVertex {
            color: equation.as_ref().map_or(
                Illumination {
                    primary: color.truncate(),
                    specular,
                },
                |e| e.sum.clamped(),
            ),
            equation,
            alpha: color.w,
        }
    };
    let at_pixel = app.lit.then(|| {
        let mix3 =
            |f: &dyn Fn(usize) -> Vec3| f(0) * weights[0] + f(1) * weights[1] + f(2) * weights[2];
        let (n, p) = (mix3(&|k| verts[k].normal), mix3(&|k| verts[k].eye));
        let mut n = sign * n.normalize_or_zero();
        // Bump maps perturb the normal of per-pixel lighting only.
        if let (ShadeModel::Phong, Some(bump), Some(d)) = (
            state.shade,
            app.bump.as_deref(),
            surface_derivatives(verts.map(|v| v.eye), verts.map(|v| v.tex_coord.xy())),
        ) {
            n = bump.normal(n, &d, mix4(&|k| verts[k].tex_coord).xy());
        }
        // Per-vertex colours of the mesh (Gouraud and flat vertices carry lit colours, not
        // these; a vertex made by the clipper falls back to what it carries).
        let vc = app.vertex_colors.then(|| match state.shade {
            ShadeModel::Phong => mix4(&|k| verts[k].color),
            _ => mix4(&|k| {
                mesh_vertex(tri.v[k])
                    .and_then(|m| shape.vertex_color(m))
                    .unwrap_or(verts[k].color)
            }),
        });
        let material = app.material.with_vertex_color(app.color_target, vc);
        Equation::evaluate(snap, shape, material, (n, p), opts, receiver)
    });
    let shading = match (app.lit, state.shade) {
        (false, _) => Shading::Unlit,
        (true, ShadeModel::Phong) => Shading::PerPixel,
        (true, ShadeModel::Gouraud) => Shading::Gouraud(Box::new(tri.v.map(vertex))),
        (true, ShadeModel::Flat) => Shading::Flat(Box::new(vertex(tri.provoking))),
    };
    let texture = app.texturing.as_ref().map(|tex| {
        let tex_coord = mix4(&|k| verts[k].tex_coord);
        let lod = level_of_detail(buf, &tri, tex);
        TexelShare {
            stage: tex.clone(),
            tex_coord,
            cube_face: match &*tex.texels {
                Texels::CubeMap(_) => j3d_core::TextureCubeMap::face_of(tex_coord.xyz()),
                Texels::Image(_) => None,
            },
            lod,
            texel: tex.sample(tex_coord, lod),
        }
    });
    let fog = state.fog.map(|f| FogShare {
        factor: f.kind.factor(
            verts[0].fog * weights[0] + verts[1].fog * weights[1] + verts[2].fog * weights[2],
        ),
        color: f.color,
    });
    let px = image.get_pixel(x, y).0;
    Some(PixelProbe {
        x,
        y,
        shape: s,
        shape_name: shape.node.get_name(),
        depth: z,
        shade: state.shade,
        back_facing: tri.back_facing,
        weights,
        at_pixel,
        shading,
        base,
        texture,
        fog,
        blended: state.blend,
        line_or_point: line_or_point_at(buffers, states, x as f32 + 0.5, y as f32 + 0.5),
        rendered: px,
    })
}

/// Whether a line segment or a point of any shape comes within its half width (and a
/// pixel) of (x, y).
fn line_or_point_at(buffers: &[ShapeBuffers], states: &[DrawState], x: f32, y: f32) -> bool {
    let p = Vec2::new(x, y);
    buffers.iter().zip(states).any(|(buf, state)| {
        let reach = |w: u32| 1.0 + w as f32 / 2.0;
        let near = |q: Vec2, w: u32| (q - p).length() <= reach(w);
        let at = |i: u32| {
            let s = buf.screen[i as usize];
            Vec2::new(s.x, s.y)
        };
        buf.points.iter().any(|&i| near(at(i), state.point_size))
            || buf.lines.iter().any(|&[a, b]| {
                let (a, b) = (at(a), at(b));
                let d = b - a;
                let t = if d.length_squared() > 0.0 {
                    ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                near(a + d * t, state.line_width)
            })
    })
}
