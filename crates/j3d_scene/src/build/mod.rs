//! Building the scene graph from the file's descriptions, through the API: the same
//! constructors and setters a Java program calls, so the API's own checks apply. A value
//! they refuse is reported at the place of the [`Located`] description it belongs to (the
//! innermost one: a texture's file at the texture, a radius at its node).

mod appearance;
mod geometry;
mod nodes;
mod shared;
mod texture;
mod transform;

use crate::Scene;
use crate::error::{SceneError, SceneErrorKind};
use crate::format::{
    ClipPolicy, Located, NodeDesc, Position, ProjectionPolicy, SceneDesc,
    TransparencySortingPolicy, Triple, ViewDesc,
};
use glam::{Vec3, Vec4};
use j3d_core::{J3dError, Screen3D, View};
use j3d_utils::universe::SimpleUniverse;
use shared::SharedGroups;
use std::path::{Path, PathBuf};

/// What a build needs besides the descriptions. It is passed to every step, so builds of
/// different files may run at the same time on different threads.
#[derive(Clone, Copy, Debug)]
pub struct BuildContext<'a> {
    /// The scene file, as errors name it.
    pub file: &'a Path,
    /// The directory relative image files are read from (the scene file's).
    pub base_dir: &'a Path,
}

/// Builds the universe a file describes: its View, its view platform and its branch
/// graphs, every one live.
pub fn build(scene: &Located<SceneDesc>, ctx: &BuildContext<'_>) -> Result<Scene, SceneError> {
    let builder = Builder {
        ctx: *ctx,
        shared: SharedGroups::new(&scene.value.shared_groups),
    };
    scene.build(|d| builder.scene(d)).map_err(|f| {
        // `scene.build` has placed every failure.
        let at = f.at.unwrap_or(scene.at);
        SceneError {
            file: ctx.file.to_path_buf(),
            line: at.line,
            column: at.column,
            kind: f.kind,
        }
    })
}

/// One build of one file: its context and the SharedGroups built so far.
struct Builder<'a> {
    ctx: BuildContext<'a>,
    shared: SharedGroups<'a>,
}

/// A build error on its way up to the description it is about: the innermost
/// [`Located`] it comes out of places it.
struct Failure {
    at: Option<Position>,
    kind: SceneErrorKind,
}

impl From<J3dError> for Failure {
    fn from(e: J3dError) -> Failure {
        Failure {
            at: None,
            kind: SceneErrorKind::Api(e),
        }
    }
}

/// A value of `what` (a field or entry) that the format refuses.
fn invalid(what: &'static str, reason: impl Into<String>) -> Failure {
    Failure {
        at: None,
        kind: SceneErrorKind::Value {
            what,
            reason: reason.into(),
        },
    }
}

/// A failure with the image file `file`, as the scene file names it.
fn image_failure(file: &str) -> impl Fn(J3dError) -> Failure + '_ {
    move |error| Failure {
        at: None,
        kind: SceneErrorKind::Image {
            file: file.to_owned(),
            error,
        },
    }
}

type Built<T> = Result<T, Failure>;

fn v3(t: Triple) -> Vec3 {
    Vec3::new(t.0, t.1, t.2)
}

fn v4(t: (f32, f32, f32, f32)) -> Vec4 {
    Vec4::new(t.0, t.1, t.2, t.3)
}

impl<T> Located<T> {
    /// `f` of the value; a failure not yet placed is placed here.
    fn build<U>(&self, f: impl FnOnce(&T) -> Built<U>) -> Built<U> {
        f(&self.value).map_err(|e| Failure {
            at: e.at.or(Some(self.at)),
            kind: e.kind,
        })
    }
}

impl Builder<'_> {
    /// Where a file the scene names in its field `what` is.
    fn resolve(&self, what: &'static str, file: &str) -> Built<PathBuf> {
        if file.is_empty() {
            return Err(invalid(what, "the file name is empty"));
        }
        Ok(self.ctx.base_dir.join(file))
    }

    fn scene(&self, desc: &SceneDesc) -> Built<Scene> {
        desc.window.build(|&(w, h)| {
            j3d_render::check_size(w, h).map_err(|e| invalid("window", e.to_string()))
        })?;
        self.check_shared_group_names()?;
        let universe = SimpleUniverse::new()?;
        desc.view.build(|v| view(&universe, v))?;
        // Every graph is built before the first goes live, as a program would do it.
        let graphs = desc
            .branch_graphs
            .iter()
            .map(|graph| {
                graph.build(|g| {
                    let NodeDesc::BranchGroup(g) = g else {
                        return Err(invalid(
                            "branch_graphs",
                            "a branch graph must be a BranchGroup",
                        ));
                    };
                    self.branch_group(g)
                })
            })
            .collect::<Built<Vec<_>>>()?;
        // A SharedGroup no Link names is built too, so that its mistakes are reported.
        self.build_unlinked_shared_groups()?;
        for (graph, bg) in desc.branch_graphs.iter().zip(&graphs) {
            graph.build(|_| Ok(universe.add_branch_graph(bg)?))?;
        }
        Ok(Scene {
            universe,
            title: desc.title.clone(),
            window: desc.window.value,
        })
    }
}

/// The View's settings and the view platform's transform.
fn view(universe: &SimpleUniverse, v: &ViewDesc) -> Built<()> {
    let view = universe.get_viewer().get_view();
    v.field_of_view.build(|&f| Ok(view.set_field_of_view(f)?))?;
    view.set_projection_policy(match v.projection_policy {
        ProjectionPolicy::PERSPECTIVE_PROJECTION => View::PERSPECTIVE_PROJECTION,
        ProjectionPolicy::PARALLEL_PROJECTION => View::PARALLEL_PROJECTION,
    })?;
    v.screen.build(|s| {
        Ok(view.set_screen(Screen3D {
            width_px: s.width_px,
            height_px: s.height_px,
            dpi: s.dpi,
        })?)
    })?;
    let clip_policy = |p: ClipPolicy| match p {
        ClipPolicy::PHYSICAL_EYE => View::PHYSICAL_EYE,
        ClipPolicy::VIRTUAL_EYE => View::VIRTUAL_EYE,
    };
    // The View keeps the front clip plane nearer than the back one at every call, so the
    // front plane first goes as near as it can: then any order the file asks for is
    // reached, and one it cannot be is refused at the front distance.
    view.set_front_clip_distance(f64::MIN_POSITIVE)?;
    view.set_back_clip_policy(clip_policy(v.back_clip_policy))?;
    v.back_clip_distance
        .build(|&d| Ok(view.set_back_clip_distance(d)?))?;
    view.set_front_clip_policy(clip_policy(v.front_clip_policy))?;
    v.front_clip_distance
        .build(|&d| Ok(view.set_front_clip_distance(d)?))?;
    view.set_local_eye_lighting_enable(v.local_eye_lighting);
    view.set_transparency_sorting_policy(match v.transparency_sorting_policy {
        TransparencySortingPolicy::TRANSPARENCY_SORT_NONE => View::TRANSPARENCY_SORT_NONE,
        TransparencySortingPolicy::TRANSPARENCY_SORT_GEOMETRY => View::TRANSPARENCY_SORT_GEOMETRY,
    })?;
    view.set_depth_buffer_freeze_transparent(v.depth_buffer_freeze_transparent);
    let vp = universe.get_viewing_platform();
    v.view_platform_transform.build(|steps| {
        match steps {
            Some(steps) => vp
                .get_view_platform_transform()
                .set_transform(&transform::transform(steps)?)?,
            None if v.nominal_viewing_transform => vp.set_nominal_viewing_transform()?,
            None => {}
        }
        Ok(())
    })
}
