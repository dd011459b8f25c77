//! The snapshot: one walk over the live scene graph per frame that turns it into plain data
//! (world-space shapes with resolved appearances and the lights that reach each of them).
//! Nothing after this stage touches the scene graph, so the rest of the frame, whichever
//! renderer draws it, runs in parallel without locks.
//!
//! Taking a snapshot only reads the graph. The behaviours that animate it (interpolators
//! writing TransformGroups) run before, as their own step: [`j3d_core::run_behaviors`].
//!
//! * [`appearance`]: an Appearance resolved into pipeline state, Java 3D's defaults filled in;
//! * [`light_reach`]: which lights reach a shape (bounds, scopes) and the lights in eye space;
//! * [`regions`]: the active Background and the Fog that reaches a shape;
//! * [`camera`]: the view and projection matrices;
//! * [`image_cache`]: converted textures and background images kept between frames.

pub mod appearance;
pub mod camera;
pub mod image_cache;
pub mod light_reach;
pub mod regions;

use crate::shading::{BackgroundImage, EyeFog, EyeLight};
use appearance::{ResolvedAppearance, Transparency, resolve_appearance};
use camera::Camera;
use glam::{DMat4, Mat3, Mat4, Vec3};
use image_cache::ImageCache;
use j3d_core::traverse::{Children, walk_roots};
use j3d_core::{
    Background, BoundingBox, Bounds, FogValues, Locale, NodeRef, Shape3D, Transform3D,
    TriangleMesh, View,
};
use light_reach::{LightReach, LightSnapshot, eye_light};
use regions::{active_background, shape_fog, vworld_region};
use std::sync::Arc;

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
    /// Problems met while taking the snapshot (a graph cut short at the depth limit, a Link
    /// cycle).
    pub warnings: Vec<String>,
}

/// A Shape3D as the walk found it.
struct ShapeVisit {
    node: Shape3D,
    local_to_vworld: Transform3D,
    /// The object ids of the nodes from its branch graph's root down to it.
    ancestors: Vec<usize>,
}

/// What the walk collects: the leaves a frame needs, in graph order.
#[derive(Default)]
struct Collected {
    shapes: Vec<ShapeVisit>,
    lights: Vec<LightSnapshot>,
    fogs: Vec<(FogValues, Transform3D, Option<Bounds>)>,
    backgrounds: Vec<(Background, Transform3D)>,
}

impl Collected {
    /// Walks the graphs as they are drawn (a Switch's chosen children, Links followed).
    fn walk(roots: &[j3d_core::Node]) -> (Collected, Vec<String>) {
        let mut out = Collected::default();
        let report = walk_roots(roots, Children::Shown, &mut |v| {
            let m = v.local_to_vworld;
            match v.node().as_ref_kind() {
                NodeRef::Shape3D(s) => out.shapes.push(ShapeVisit {
                    node: s,
                    local_to_vworld: *m,
                    ancestors: v.path.iter().map(|n| n.object_id()).collect(),
                }),
                NodeRef::Light(l) => {
                    let values = l.values();
                    let region = vworld_region(
                        values.influencing_bounds.as_ref(),
                        values.influencing_bounding_leaf.as_ref(),
                        m,
                    );
                    out.lights.push(LightSnapshot {
                        values,
                        local_to_vworld: *m,
                        vworld_region: region,
                    });
                }
                NodeRef::Background(b) => out.backgrounds.push((b, *m)),
                NodeRef::Fog(f) => {
                    let values = f.values();
                    let region = vworld_region(
                        values.influencing_bounds.as_ref(),
                        values.influencing_bounding_leaf.as_ref(),
                        m,
                    );
                    out.fogs.push((values, *m, region));
                }
                // Groups are entered; sounds are silent (there is no audio device).
                _ => {}
            }
            true
        });
        (out, report.warnings())
    }
}

impl Snapshot {
    /// Walks `locale`'s live graphs as seen through `view` on a `width × height` canvas.
    /// It only reads the graph: run the behaviours first ([`j3d_core::run_behaviors`]) for
    /// an animation frame. (Textures and background images are converted afresh; a renderer
    /// keeps them between frames with [`Snapshot::take_with`], as
    /// [`crate::Renderer::snapshot`] does.)
    pub fn take(locale: &Locale, view: &View, width: u32, height: u32) -> Snapshot {
        Self::take_with(locale, view, (width, height), &mut ImageCache::default())
    }

    /// [`Snapshot::take`] with the converted textures and background images kept in
    /// `images`.
    pub fn take_with(
        locale: &Locale,
        view: &View,
        (width, height): (u32, u32),
        images: &mut ImageCache,
    ) -> Snapshot {
        let (c, warnings) = Collected::walk(&locale.roots());
        let camera = Camera::new(view, width, height);
        let (clear_color, background_image) =
            active_background(&c.backgrounds, &view.activation_sphere(), images);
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
