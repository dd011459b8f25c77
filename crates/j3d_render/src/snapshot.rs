//! The snapshot: one walk over the live scene graph per frame that turns it into plain data
//! (world-space shapes with resolved appearances and the lights that reach each of them).
//! Nothing after this stage touches the scene graph, so the rest of the frame runs in
//! parallel without locks.

use crate::background_image::BackgroundImage;
use crate::camera::Camera;
use crate::image_cache::ImageCache;
use crate::lighting::{EyeLight, EyeLightKind, SpotCone, SurfaceMaterial};
use glam::{DMat4, Mat3, Mat4, Vec3, Vec4};
use j3d_core::lights::{LightKind, LightValues};
use j3d_core::{
    Appearance, BoundingBox, BoundingSphere, Bounds, Locale, Material, Node, NodeRef,
    PolygonAttributes, ShadeModel, Shape3D, Transform3D, TransparencyAttributes, TriangleMesh,
    View, ViewPlatform,
};
use std::f32::consts::PI;
use std::sync::Arc;

/// Which faces are discarded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cull {
    /// Draw both sides.
    None,
    /// Discard faces whose vertices run clockwise on screen (the default).
    Back,
    /// Discard faces whose vertices run counter-clockwise on screen.
    Front,
}

/// How a shape's fragments combine with the frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Transparency {
    /// Opaque.
    Opaque,
    /// Alpha blending (`src·α + dst·(1−α)`), drawn after the opaque shapes.
    Blended,
    /// A screen-door stipple that keeps `level` of every 16 pixels.
    ScreenDoor {
        /// 0..=16.
        level: u8,
    },
}

/// A Shape3D's Appearance resolved into the state the pipeline needs (Java 3D's defaults
/// filled in for every missing component).
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedAppearance {
    /// Lighting on (a Material with lighting enabled, and the geometry has normals).
    pub lit: bool,
    /// The material (valid when lit).
    pub material: SurfaceMaterial,
    /// Which material colour per-vertex colours replace.
    pub color_target: i32,
    /// Use the per-vertex colours of the geometry.
    pub vertex_colors: bool,
    /// Unlit colour: ColoringAttributes colour or white.
    pub unlit_color: Vec3,
    /// 1 − transparency.
    pub alpha: f32,
    /// Flat, Gouraud or Phong.
    pub shade: ShadeModel,
    /// Face culling.
    pub cull: Cull,
    /// Two-sided lighting (lit shapes only: back faces lit with the flipped normal).
    pub two_sided: bool,
    /// Opaque, blended or screen door.
    pub transparency: Transparency,
    /// Blend factors (source, destination) of a blended shape.
    pub blend_factors: crate::blend::BlendFactors,
    /// Depth test on.
    pub depth_test: bool,
    /// Depth writes on (already off for blended shapes when the View freezes depth).
    pub depth_write: bool,
    /// POLYGON_FILL, POLYGON_LINE or POLYGON_POINT.
    pub polygon_mode: i32,
    /// The texture stage, if the appearance has an enabled texture with an image.
    pub texturing: Option<crate::texturing::Texturing>,
    /// Texture coordinates computed from positions, if any.
    pub tex_coord_generation: Option<j3d_core::TexCoordGenerationValues>,
    /// Bump or normal mapping (lit shapes only; makes the shape Phong shaded).
    pub bump: Option<Arc<crate::bump::Bump>>,
    /// Line width in whole pixels (LineAttributes, rounded as OpenGL does, at least 1).
    pub line_width: u32,
    /// Point size in whole pixels (PointAttributes, rounded, at least 1).
    pub point_size: u32,
}

/// A width in pixels as OpenGL rasterizes it without antialiasing: rounded, at least 1.
fn whole_pixels(w: f32) -> u32 {
    (w.round() as u32).max(1)
}

impl ResolvedAppearance {
    /// The shade model the shape is drawn with: the renderer's override (lit shapes only) or
    /// its own; a bump map needs per-pixel (Phong) shading, and an unlit shape has no
    /// lighting to evaluate per pixel, so Phong falls back to Gouraud there.
    pub fn effective_shade(&self, shade_override: Option<ShadeModel>) -> ShadeModel {
        if !self.lit {
            return match self.shade {
                ShadeModel::Phong => ShadeModel::Gouraud,
                own => own,
            };
        }
        if self.bump.is_some() {
            return ShadeModel::Phong;
        }
        shade_override.unwrap_or(self.shade)
    }
}

/// One geometry of one Shape3D, ready to draw.
#[derive(Clone)]
pub struct ShapeSnapshot {
    /// The Shape3D node it came from.
    pub node: Shape3D,
    /// Its geometry as triangles.
    pub mesh: Arc<TriangleMesh>,
    /// Local to virtual world.
    pub local_to_vworld: DMat4,
    /// Local to eye coordinates.
    pub model_view: Mat4,
    /// Normals from local to eye coordinates (inverse transpose, rescaled like GL_RESCALE_NORMAL).
    pub normal_matrix: Mat3,
    /// Renormalise eye normals (non-uniform scale: GL_NORMALIZE).
    pub renormalize: bool,
    /// Its appearance.
    pub appearance: ResolvedAppearance,
    /// The lights that reach it, in eye coordinates.
    pub lights: Vec<EyeLight>,
    /// Index into [`Snapshot::lights`] for each of `lights`.
    pub light_ids: Vec<usize>,
    /// For a lit shape, whether each light of [`Snapshot::lights`] reaches it, and why not
    /// (empty for an unlit shape).
    pub reach: Vec<LightReach>,
    /// The clamped sum of the ambient lights that reach it.
    pub ambient: Vec3,
    /// Its bounds in virtual-world coordinates.
    pub vworld_bounds: BoundingBox,
    /// The fog that reaches it, if any.
    pub fog: Option<EyeFog>,
}

/// A fog as the pipeline applies it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EyeFog {
    /// Fog colour.
    pub color: Vec3,
    /// The law and its parameters, in the fog node's units.
    pub kind: j3d_core::FogKind,
    /// Fog units per eye-space unit (the inverse of the fog node's scale to the eye).
    pub per_eye_unit: f32,
}

/// Whether a light reaches a shape, and if not, why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightReach {
    /// It lights the shape.
    Reaches,
    /// The light is switched off (`setEnable(false)`).
    Disabled,
    /// Its influencing region does not meet the shape's bounds (or it has none).
    OutsideBounds,
    /// It has scopes and the shape is under none of them.
    OutOfScope,
}

impl LightReach {
    /// Whether a light that is on, with its region and scopes, reaches a shape with bounds
    /// `shape_bounds` below the groups `ancestors` (object ids).
    pub fn of(light: &LightSnapshot, shape_bounds: &Bounds, ancestors: &[usize]) -> LightReach {
        let v = &light.values;
        if !v.enable {
            LightReach::Disabled
        } else if !light
            .vworld_region
            .as_ref()
            .is_some_and(|r| r.intersect(shape_bounds))
        {
            LightReach::OutsideBounds
        } else if !in_scope(&v.scopes, ancestors) {
            LightReach::OutOfScope
        } else {
            LightReach::Reaches
        }
    }
}

/// Whether a shape below the groups `ancestors` (object ids) is in the scope of a light or
/// fog with these scoped groups (no scopes: every shape is).
pub fn in_scope(scopes: &[Node], ancestors: &[usize]) -> bool {
    scopes.is_empty() || scopes.iter().any(|g| ancestors.contains(&g.object_id()))
}

/// A light as the snapshot found it.
#[derive(Clone, Debug)]
pub struct LightSnapshot {
    /// The light's values.
    pub values: LightValues,
    /// Its local-to-vworld transform.
    pub local_to_vworld: Transform3D,
    /// Its influencing region in virtual-world coordinates (`None` reaches nothing).
    pub vworld_region: Option<Bounds>,
}

/// Everything one frame draws.
pub struct Snapshot {
    /// The camera.
    pub camera: Camera,
    /// The clear colour (the active Background's, black without one).
    pub clear_color: Vec3,
    /// The active background's image, drawn over the clear colour.
    pub background_image: Option<Arc<BackgroundImage>>,
    /// Shapes, opaque ones first, then blended ones in draw order.
    pub shapes: Vec<ShapeSnapshot>,
    /// Every light in the graph.
    pub lights: Vec<LightSnapshot>,
    /// Problems met while taking the snapshot (for example a behaviour that could not write).
    pub warnings: Vec<String>,
}

struct ShapeVisit {
    node: Shape3D,
    local_to_vworld: Transform3D,
    ancestors: Vec<usize>,
}

#[derive(Default)]
struct Collected {
    shapes: Vec<ShapeVisit>,
    lights: Vec<LightSnapshot>,
    fogs: Vec<(j3d_core::FogValues, Transform3D, Option<Bounds>)>,
    backgrounds: Vec<(j3d_core::Background, Transform3D)>,
    warnings: Vec<String>,
}

const MAX_DEPTH: usize = 4096;

fn walk(node: &Node, m: &Transform3D, ancestors: &mut Vec<usize>, out: &mut Collected) {
    if ancestors.len() > MAX_DEPTH {
        out.warnings.push(
            "scene graph deeper than 4096 levels (a cycle through a Link?): the rest is not drawn"
                .into(),
        );
        return;
    }
    ancestors.push(node.object_id());
    match node.as_ref_kind() {
        NodeRef::Group(g) => {
            for c in g.children_unchecked() {
                walk(&c, m, ancestors, out);
            }
        }
        NodeRef::TransformGroup(tg) => {
            let m2 = *m * tg.transform_unchecked();
            for c in tg.children_unchecked() {
                walk(&c, &m2, ancestors, out);
            }
        }
        NodeRef::Switch(sw) => {
            let which = sw.get_which_child();
            for (i, c) in sw.children_unchecked().iter().enumerate() {
                if which == j3d_core::Switch::CHILD_ALL || which == i as i32 {
                    walk(c, m, ancestors, out);
                }
            }
        }
        NodeRef::Link(link) => {
            if let Some(sg) = link.get_shared_group() {
                if ancestors.contains(&sg.object_id()) {
                    out.warnings.push("a Link points at one of its own ancestors (SceneGraphCycleException): skipped".into());
                } else {
                    walk(&sg, m, ancestors, out);
                }
            }
        }
        NodeRef::Shape3D(s) => out.shapes.push(ShapeVisit {
            node: s,
            local_to_vworld: *m,
            ancestors: ancestors.clone(),
        }),
        NodeRef::Light(l) => {
            let values = l.values();
            let region = match &values.influencing_bounding_leaf {
                Some(leaf) => leaf.vworld_region(),
                None => values.influencing_bounds.as_ref().map(|b| b.transform(m)),
            };
            out.lights.push(LightSnapshot {
                values,
                local_to_vworld: *m,
                vworld_region: region,
            });
        }
        NodeRef::Background(b) => out.backgrounds.push((b, *m)),
        NodeRef::Fog(f) => {
            let values = f.values();
            let region = match &values.influencing_bounding_leaf {
                Some(leaf) => leaf.vworld_region(),
                None => values.influencing_bounds.as_ref().map(|b| b.transform(m)),
            };
            out.fogs.push((values, *m, region));
        }
        // Sounds are silent: there is no audio device.
        NodeRef::BoundingLeaf(_)
        | NodeRef::Behavior(_)
        | NodeRef::ViewPlatform(_)
        | NodeRef::Sound(_) => {}
    }
    ancestors.pop();
}

/// The view platform's local-to-vworld transform (the eye frame), identity without one.
pub fn view_platform_transform(view: &View) -> Transform3D {
    view.get_view_platform()
        .and_then(|vp: ViewPlatform| vp.get_local_to_vworld().ok())
        .unwrap_or_default()
}

/// The view platform's activation sphere in virtual-world coordinates.
pub fn activation_sphere(view: &View) -> Bounds {
    let vp = view_platform_transform(view);
    Bounds::from(BoundingSphere::new(
        j3d_core::Point3d::ZERO,
        ViewPlatform::ACTIVATION_RADIUS,
    ))
    .transform(&vp)
}

impl Snapshot {
    /// Runs the behaviours at `time_ms`, then walks `locale`'s live graphs as seen through
    /// `view` on a `width × height` canvas. (Textures and background images are converted
    /// afresh; a renderer keeps them between frames with [`Snapshot::take_with`], as
    /// [`crate::Renderer::snapshot`] does.)
    pub fn take(locale: &Locale, view: &View, width: u32, height: u32, time_ms: f64) -> Snapshot {
        Self::take_with(
            locale,
            view,
            (width, height),
            time_ms,
            &mut ImageCache::default(),
        )
    }

    /// [`Snapshot::take`] with the converted textures and background images kept in
    /// `images`.
    pub fn take_with(
        locale: &Locale,
        view: &View,
        (width, height): (u32, u32),
        time_ms: f64,
        images: &mut ImageCache,
    ) -> Snapshot {
        let roots = locale.roots();
        let activation = activation_sphere(view);
        let mut warnings: Vec<String> = j3d_core::update_behaviors(&roots, time_ms, &activation)
            .into_iter()
            .map(|e| e.to_string())
            .collect();

        let mut c = Collected::default();
        for r in &roots {
            walk(r, &Transform3D::new(), &mut Vec::new(), &mut c);
        }
        warnings.append(&mut c.warnings);

        let camera = Camera::new(view, width, height);
        let (clear_color, background_image) =
            active_background(&c.backgrounds, &activation, images);
        let view_values = view.values();

        let mut opaque = Vec::new();
        let mut blended = Vec::new();
        for s in &c.shapes {
            for mesh in s.node.geometries_unchecked().iter().map(|g| g.to_mesh()) {
                let mut snap = shape_snapshot(
                    s,
                    mesh,
                    &c.lights,
                    &camera,
                    (view_values.depth_buffer_freeze_transparent, images),
                );
                snap.fog = shape_fog(&snap.vworld_bounds, &s.ancestors, &c.fogs, &camera);
                if snap.appearance.transparency == Transparency::Blended {
                    blended.push(snap);
                } else {
                    opaque.push(snap);
                }
            }
        }
        if view_values.transparency_sorting_policy == View::TRANSPARENCY_SORT_GEOMETRY {
            // Back to front by the squared distance from the eye to the centre of the bounds.
            let eye = camera.eye_vworld;
            let dist = |s: &ShapeSnapshot| (s.vworld_bounds.center() - eye).length_squared();
            blended.sort_by(|a, b| dist(b).total_cmp(&dist(a)));
        }
        opaque.append(&mut blended);
        images.sweep();
        Snapshot {
            camera,
            clear_color,
            background_image,
            shapes: opaque,
            lights: c.lights,
            warnings,
        }
    }
}

fn active_background(
    bgs: &[(j3d_core::Background, Transform3D)],
    activation: &Bounds,
    images: &mut ImageCache,
) -> (Vec3, Option<Arc<BackgroundImage>>) {
    let centre = match activation {
        Bounds::Sphere(s) => s.center,
        _ => j3d_core::Point3d::ZERO,
    };
    let mut best: Option<(f64, &j3d_core::Background)> = None;
    for (bg, m) in bgs {
        let v = bg.values();
        let region = match &v.application_bounding_leaf {
            Some(leaf) => leaf.vworld_region(),
            None => v.application_bounds.as_ref().map(|b| b.transform(m)),
        };
        let Some(region) = region else { continue };
        if !region.intersect(activation) {
            continue;
        }
        let d = (region.bounding_box().center() - centre).length();
        let d = if d.is_finite() { d } else { 0.0 };
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, bg));
        }
    }
    match best {
        None => (Vec3::ZERO, None),
        Some((_, bg)) => {
            let v = bg.values();
            (
                v.color,
                v.image
                    .as_ref()
                    .map(|i| images.background(i, v.image_scale_mode)),
            )
        }
    }
}

/// OpenGL accepts shininess in [0, 128] and ignores other values, keeping the previous one:
/// 0 in a fresh context. Java 3D 1.5.2's five-argument Material constructor passes any value
/// through, so a Material built with shininess 150 shows full-strength specular on every
/// lit vertex (StaticSceneExample). `set_shininess` clamps and never gets here.
pub fn gl_shininess(s: f32) -> f32 {
    if (0.0..=128.0).contains(&s) { s } else { 0.0 }
}

fn resolve_appearance(
    app: Option<&Appearance>,
    mesh: &TriangleMesh,
    freeze_transparent: bool,
    images: &mut ImageCache,
) -> ResolvedAppearance {
    let v = app.map(|a| a.values()).unwrap_or_default();
    let mat = v.material.as_ref().map(Material::values);
    let lit = mat.is_some_and(|m| m.lighting_enable) && !mesh.normals.is_empty();
    let m = mat.unwrap_or_default();
    let coloring = v.coloring_attributes.as_ref().map(|c| c.values());
    let polygon = v
        .polygon_attributes
        .as_ref()
        .map(|p| p.values())
        .unwrap_or_default();
    let rendering = v
        .rendering_attributes
        .as_ref()
        .map(|r| r.values())
        .unwrap_or_default();
    let transp = v
        .transparency_attributes
        .as_ref()
        .map(TransparencyAttributes::values);
    let (transparency, alpha) = match transp {
        None => (Transparency::Opaque, 1.0),
        Some(t) if t.mode == TransparencyAttributes::NONE => (Transparency::Opaque, 1.0),
        Some(t) if t.mode == TransparencyAttributes::SCREEN_DOOR => {
            let level = ((1.0 - t.transparency) * 16.0).clamp(0.0, 16.0) as u8;
            (Transparency::ScreenDoor { level }, 1.0)
        }
        Some(t) => (
            Transparency::Blended,
            (1.0 - t.transparency).clamp(0.0, 1.0),
        ),
    };
    let cull = match polygon.cull_face {
        PolygonAttributes::CULL_NONE => Cull::None,
        PolygonAttributes::CULL_FRONT => Cull::Front,
        _ => Cull::Back,
    };
    ResolvedAppearance {
        lit,
        material: SurfaceMaterial {
            emissive: m.emissive,
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            shininess: gl_shininess(m.shininess),
        },
        color_target: m.color_target,
        vertex_colors: !mesh.colors.is_empty() && !rendering.ignore_vertex_colors,
        unlit_color: coloring.map_or(Vec3::ONE, |c| c.color),
        alpha,
        shade: coloring.map_or(ShadeModel::Gouraud, |c| c.effective_shade_model()),
        cull,
        two_sided: lit && polygon.back_face_normal_flip && cull != Cull::Back,
        transparency,
        blend_factors: transp.map_or(crate::blend::DEFAULT_FACTORS, |t| {
            (t.src_blend, t.dst_blend)
        }),
        depth_test: rendering.depth_buffer_enable,
        depth_write: rendering.depth_buffer_write_enable
            && !(transparency == Transparency::Blended && freeze_transparent),
        polygon_mode: polygon.polygon_mode,
        texturing: v
            .texture
            .as_ref()
            .and_then(|t| images.texels(t))
            .map(|texels| {
                let ta = v.texture_attributes.as_ref().map(|t| t.values());
                let transform = ta
                    .map(|t| t.transform.matrix().as_mat4())
                    .filter(|m| *m != glam::Mat4::IDENTITY);
                crate::texturing::Texturing {
                    texels,
                    transform,
                    mode: ta.map_or(j3d_core::TextureAttributes::REPLACE, |t| t.mode),
                    blend_color: ta.map_or(Vec4::ZERO, |t| t.blend_color),
                    combine: ta.map(|t| t.combine).unwrap_or_default(),
                }
            }),
        tex_coord_generation: v
            .tex_coord_generation
            .as_ref()
            .map(|t| t.values())
            .filter(|t| t.enable),
        bump: v
            .bump_map
            .as_ref()
            .filter(|_| lit)
            .map(|b| Arc::new(crate::bump::Bump::new(b))),
        line_width: whole_pixels(v.line_attributes.map_or(1.0, |l| l.values().line_width)),
        point_size: whole_pixels(v.point_attributes.map_or(1.0, |p| p.values().point_size)),
    }
}

fn shape_snapshot(
    s: &ShapeVisit,
    mesh: Arc<TriangleMesh>,
    lights: &[LightSnapshot],
    cam: &Camera,
    (freeze, images): (bool, &mut ImageCache),
) -> ShapeSnapshot {
    let appearance = resolve_appearance(
        s.node.appearance_unchecked().as_ref(),
        &mesh,
        freeze,
        images,
    );
    let l2w = s.local_to_vworld;
    let vworld_bounds = match Bounds::from(mesh.bounds()).transform(&l2w) {
        Bounds::Box(b) => b,
        other => other.bounding_box(),
    };
    let model_view_d = cam.view.matrix() * l2w.matrix();
    let mv = Transform3D::from_matrix(model_view_d);
    let uniform = mv.is_uniform_scale();
    let mut normal_matrix = mv.normal_matrix();
    if uniform {
        // GL_RESCALE_NORMAL: undo the uniform scale so unit normals stay unit (and the
        // non-unit normals some primitives have keep their length).
        normal_matrix *= mv.get_scale();
    }
    let shape_box = Bounds::from(vworld_bounds);
    let mut eye_lights = Vec::new();
    let mut light_ids = Vec::new();
    let mut ambient = Vec3::ZERO;
    let mut reach = Vec::new();
    if appearance.lit {
        reach.extend(
            lights
                .iter()
                .map(|l| LightReach::of(l, &shape_box, &s.ancestors)),
        );
        for (i, l) in lights.iter().enumerate() {
            if reach[i] != LightReach::Reaches {
                continue;
            }
            match eye_light(l, cam) {
                None => ambient += l.values.color,
                Some(e) => {
                    eye_lights.push(e);
                    light_ids.push(i);
                }
            }
        }
    }
    ShapeSnapshot {
        node: s.node.clone(),
        mesh,
        local_to_vworld: l2w.matrix(),
        model_view: model_view_d.as_mat4(),
        normal_matrix: normal_matrix.as_mat3(),
        renormalize: !uniform,
        appearance,
        lights: eye_lights,
        light_ids,
        reach,
        ambient: ambient.min(Vec3::ONE),
        vworld_bounds,
        fog: None,
    }
}

/// The fog that reaches a shape, in eye units: of the fogs whose regions meet its bounds
/// and whose scopes (if any) hold it,
/// the one whose region is closest (centre to centre; the first of equals, in graph order).
fn shape_fog(
    bounds: &BoundingBox,
    ancestors: &[usize],
    fogs: &[(j3d_core::FogValues, Transform3D, Option<Bounds>)],
    cam: &Camera,
) -> Option<EyeFog> {
    let shape = Bounds::from(*bounds);
    let centre = bounds.center();
    let distance = |r: &Bounds| {
        let d = (r.bounding_box().center() - centre).length();
        if d.is_finite() { d } else { 0.0 }
    };
    let (values, m, _) = fogs
        .iter()
        .filter_map(|f| {
            let r =
                f.2.as_ref()
                    .filter(|r| r.intersect(&shape) && in_scope(&f.0.scopes, ancestors))?;
            Some((distance(r), f))
        })
        .fold(None, |best: Option<(f64, _)>, (d, f)| match best {
            Some((bd, _)) if bd <= d => best,
            _ => Some((d, f)),
        })?
        .1;
    // Depths count in the fog node's own units: divide by its scale to the eye.
    let scale = Transform3D::from_matrix(cam.view.matrix() * m.matrix()).get_scale() as f32;
    Some(EyeFog {
        color: values.color,
        kind: values.kind,
        per_eye_unit: if scale > 0.0 { 1.0 / scale } else { 1.0 },
    })
}

/// A light in eye coordinates (`None` for an ambient light).
pub fn eye_light(l: &LightSnapshot, cam: &Camera) -> Option<EyeLight> {
    let to_eye = cam.view.matrix() * l.local_to_vworld.matrix();
    let point = |p: Vec3| to_eye.transform_point3(p.as_dvec3()).as_vec3();
    let dir = |d: Vec3| {
        to_eye
            .transform_vector3(d.as_dvec3())
            .as_vec3()
            .normalize_or_zero()
    };
    // Distances count in the light's own units: kl and kq are divided by its scale to the eye.
    let s = Transform3D::from_matrix(to_eye).get_scale() as f32;
    let atten = |a: Vec3| Vec3::new(a.x, a.y / s, a.z / (s * s));
    let kind = match l.values.kind {
        LightKind::Ambient => return None,
        LightKind::Directional { direction } => EyeLightKind::Directional {
            to_light: -dir(direction),
        },
        LightKind::Point {
            position,
            attenuation,
        } => EyeLightKind::Positional {
            position: point(position),
            attenuation: atten(attenuation),
            spot: None,
        },
        LightKind::Spot {
            position,
            attenuation,
            direction,
            spread_angle,
            concentration,
        } => EyeLightKind::Positional {
            position: point(position),
            attenuation: atten(attenuation),
            spot: (spread_angle < PI).then(|| SpotCone {
                direction: dir(direction),
                cos_cutoff: spread_angle.cos(),
                exponent: concentration,
            }),
        },
    };
    Some(EyeLight {
        color: l.values.color,
        kind,
    })
}

/// The colour a lit vertex starts from: the material, with the per-vertex colour in place of
/// the colour target (GL_COLOR_MATERIAL).
#[inline]
pub fn vertex_material(app: &ResolvedAppearance, vertex_color: Option<Vec4>) -> SurfaceMaterial {
    let mut m = app.material;
    if let Some(c) = vertex_color {
        let c = c.truncate();
        match app.color_target {
            j3d_core::Material::AMBIENT => m.ambient = c,
            j3d_core::Material::EMISSIVE => m.emissive = c,
            j3d_core::Material::SPECULAR => m.specular = c,
            j3d_core::Material::AMBIENT_AND_DIFFUSE => {
                m.ambient = c;
                m.diffuse = c;
            }
            _ => m.diffuse = c,
        }
    }
    m
}
