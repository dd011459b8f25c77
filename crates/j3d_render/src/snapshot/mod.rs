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
//! * [`image_cache`]: converted textures and background images kept between frames;
//! * [`vertex_attributes`]: a shape's per-vertex colours and texture coordinates, for every
//!   renderer;
//! * [`unlit`]: shapes and cameras built by hand (item buffers, precomputed vertex colours).

pub mod appearance;
pub mod camera;
pub mod image_cache;
pub mod light_reach;
pub mod regions;
pub mod unlit;
pub mod vertex_attributes;

use crate::shading::{BackgroundImage, EyeFog, EyeLight};
use appearance::{ResolvedAppearance, Transparency, resolve_appearance, shininess_warnings};
use camera::Camera;
use glam::{DMat4, Mat3, Mat4, Vec3};
use image_cache::ImageCache;
use j3d_core::traverse::{Children, walk_roots};
use j3d_core::{
    Background, BoundingBox, Bounds, Budget, FogValues, Locale, NodeRef, Shape3D, Transform3D,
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
    /// Whether each light of [`Snapshot::lights`] reaches it, and why not. For an unlit
    /// shape this decides only which lights it casts shadows for.
    pub reach: Vec<LightReach>,
    /// The clamped sum of the ambient lights that reach it.
    pub ambient: Vec3,
    /// Its bounds in virtual-world coordinates.
    pub vworld_bounds: BoundingBox,
    /// The fog that reaches it, if any.
    pub fog: Option<EyeFog>,
}

impl ShapeSnapshot {
    /// The eye-space normal of mesh vertex `i` (zero when the mesh has none): transformed by
    /// the normal matrix, and renormalized when the model-view scale is not uniform
    /// (GL_NORMALIZE), as OpenGL does.
    pub fn eye_normal(&self, i: usize) -> Vec3 {
        let n = self.normal_matrix * self.mesh.normals.get(i).copied().unwrap_or(Vec3::ZERO);
        if self.renormalize {
            n.normalize_or_zero()
        } else {
            n
        }
    }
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
    /// cycle, the frame budget) and what it draws otherwise than written (a Material
    /// shininess outside [1, 128]).
    pub warnings: Vec<String>,
    /// Set when the frame would have drawn more than its [`Budget`] allows: the walk
    /// stopped there and the shapes after that point are left out. The message says which
    /// limit and how far the walk got (it is among [`Snapshot::warnings`] too).
    pub over_budget: Option<String>,
}

/// A Shape3D as the walk found it.
struct ShapeVisit {
    node: Shape3D,
    local_to_vworld: Transform3D,
    /// The object ids of the nodes from its branch graph's root down to its parent (the
    /// groups a scope names), shared by the shapes of one group: a thousand shapes at the
    /// bottom of a deep chain keep one copy of it.
    ancestors: Arc<[usize]>,
}

/// What the walk collects: the leaves a frame needs, in graph order.
#[derive(Default)]
struct Collected {
    shapes: Vec<ShapeVisit>,
    lights: Vec<LightSnapshot>,
    fogs: Vec<(FogValues, Transform3D, Option<Bounds>)>,
    backgrounds: Vec<(Background, Transform3D)>,
}

/// What one frame has instantiated so far, against its budget.
struct FrameCount {
    budget: Budget,
    /// Node instances visited (a node under a SharedGroup once per path to it), a Shape3D
    /// once per geometry (each becomes a [`ShapeSnapshot`]).
    instances: u64,
    /// The vertices of the shapes' geometries.
    vertices: u64,
    /// Set once a limit is passed: the message, and the walk enters nothing more.
    over: Option<String>,
}

impl FrameCount {
    /// Counts one more node instance (`shape` for a Shape3D); false, with the message
    /// kept, when it would pass a limit, before anything of it is made.
    fn admit(&mut self, shape: Option<&Shape3D>) -> bool {
        let (mut instances, mut vertices) = (self.instances + 1, self.vertices);
        if let Some(shape) = shape {
            let geometries = shape.geometries_unchecked();
            instances += (geometries.len() as u64).saturating_sub(1);
            vertices += geometries
                .iter()
                .map(|g| g.drawn_vertex_count() as u64)
                .sum::<u64>();
        }
        let b = &self.budget;
        let over = if instances > b.frame_instances {
            format!(
                "{} node instances (Budget::frame_instances)",
                b.frame_instances
            )
        } else if vertices > b.frame_vertices {
            format!("{} vertices (Budget::frame_vertices)", b.frame_vertices)
        } else {
            (self.instances, self.vertices) = (instances, vertices);
            return true;
        };
        self.over = Some(format!(
            "the frame would make more than {over}: it stops after {} instances of {} vertices, the rest of the scene is left out (a shared subgraph counts once per Link that reaches it)",
            self.instances, self.vertices
        ));
        false
    }
}

impl Collected {
    /// Walks the graphs as they are drawn (a Switch's chosen children, Links followed),
    /// counting every node instance and the shapes' vertices against `budget`.
    fn walk(roots: &[j3d_core::Node], budget: Budget) -> (Collected, Vec<String>, Option<String>) {
        let mut out = Collected::default();
        let mut count = FrameCount {
            budget,
            instances: 0,
            vertices: 0,
            over: None,
        };
        let mut ancestors: Arc<[usize]> = Arc::new([]);
        let report = walk_roots(roots, Children::Shown, &mut |v| {
            if count.over.is_some() {
                return false;
            }
            let m = v.local_to_vworld;
            let kind = v.node().as_ref_kind();
            let shape = match &kind {
                NodeRef::Shape3D(s) => Some(s),
                _ => None,
            };
            if !count.admit(shape) {
                return false;
            }
            match kind {
                NodeRef::Shape3D(s) => {
                    let above = &v.path[..v.path.len() - 1];
                    let same = ancestors.len() == above.len()
                        && ancestors
                            .iter()
                            .zip(above)
                            .all(|(&a, n)| a == n.object_id());
                    if !same {
                        ancestors = above.iter().map(|n| n.object_id()).collect();
                    }
                    out.shapes.push(ShapeVisit {
                        node: s,
                        local_to_vworld: *m,
                        ancestors: ancestors.clone(),
                    })
                }
                NodeRef::Light(l) => {
                    let node_id = v.node().object_id();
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
                        node_id,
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
        let mut warnings = report.warnings();
        warnings.extend(count.over.clone());
        (out, warnings, count.over)
    }
}

impl Snapshot {
    /// Walks `locale`'s live graphs as seen through `view` on a `width × height` canvas.
    /// It only reads the graph: run the behaviours first ([`j3d_core::run_behaviors`]) for
    /// an animation frame. The frame is counted against [`Budget::global`]. (Textures and background images are converted afresh; a renderer
    /// keeps them between frames with [`Snapshot::take_with`], as
    /// [`crate::Renderer::snapshot`] does.)
    pub fn take(locale: &Locale, view: &View, width: u32, height: u32) -> Snapshot {
        Self::take_with(
            locale,
            view,
            (width, height),
            &mut ImageCache::default(),
            Budget::global(),
        )
    }

    /// [`Snapshot::take`] with the converted textures and background images kept in
    /// `images`, and what the frame instantiates counted against `budget` (a graph that
    /// would make more is cut where it passes the limit: [`Snapshot::over_budget`]).
    pub fn take_with(
        locale: &Locale,
        view: &View,
        (width, height): (u32, u32),
        images: &mut ImageCache,
        budget: Budget,
    ) -> Snapshot {
        let (c, mut warnings, over_budget) = Collected::walk(&locale.roots(), budget);
        warnings.extend(shininess_warnings(c.shapes.iter().filter_map(|s| {
            let material = s.node.appearance_unchecked()?.values().material?;
            Some(material.values().shininess)
        })));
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
            over_budget,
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
    // Every shape, lit or not, has a reach: an unlit one still casts shadows for the
    // lights that reach it (opaque geometry blocks light whether or not it is lit).
    let reach: Vec<LightReach> = lights
        .iter()
        .map(|l| LightReach::of(l, &shape_box, &s.ancestors))
        .collect();
    if appearance.lit {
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
