//! # j3d_scene: scene files
//!
//! A scene file writes a Java 3D scene graph in [RON](https://github.com/ron-rs/ron), node
//! for node and field for field, so that a scene can be tried without compiling a program:
//!
//! ```ron
//! Scene(
//!     title: "A red sphere",
//!     branch_graphs: [
//!         BranchGroup(children: [
//!             Sphere(radius: 0.5, divisions: 32, appearance: (
//!                 material: (diffuse_color: (0.8, 0.1, 0.1), shininess: 32.0),
//!             )),
//!             DirectionalLight(direction: (-1.0, -1.0, -1.0), influencing_bounds: Everywhere),
//!         ]),
//!     ],
//! )
//! ```
//!
//! [`load`] reads a file and builds the universe; every node goes through the API's own
//! constructors and setters as it is read, so the API's checks apply, and a mistake, in the
//! syntax or in a value, is a [`SceneError`] with its line and column. docs/scene-files.md
//! is the reference of the format.

pub mod build;
pub mod format;

use format::{ProjectionPolicy, SceneDesc};
use j3d_core::View;
use j3d_utils::universe::SimpleUniverse;
use std::path::{Path, PathBuf};

/// A scene file that could not be read or built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}:{line}:{column}: {message}", file.display())]
pub struct SceneError {
    /// The file.
    pub file: PathBuf,
    /// Line (from 1).
    pub line: usize,
    /// Column (from 1).
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

/// A scene read from a file: its universe, title and window size.
pub struct Scene {
    /// The universe, with every branch graph live.
    pub universe: SimpleUniverse,
    /// The title.
    pub title: String,
    /// The canvas size `j3d render` uses by default.
    pub window: (u32, u32),
}

/// Reads and builds the scene file at `path` (image files in it are relative to its
/// directory).
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    let text = std::fs::read_to_string(path).map_err(|e| SceneError {
        file: path.to_path_buf(),
        line: 0,
        column: 0,
        message: format!("cannot read the file: {e}"),
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    parse(&text, path, dir)
}

/// Builds the scene written in `text`; `file` names it in errors and `dir` is where
/// relative image files are.
pub fn parse(text: &str, file: &Path, dir: &Path) -> Result<Scene, SceneError> {
    let at = |line: usize, column: usize, message: String| SceneError {
        file: file.to_path_buf(),
        line,
        column,
        message,
    };
    // `Sphere(radius: 0.5)` instead of `Sphere((radius: 0.5))`, `material: (…)` instead of
    // `material: Some((…))`.
    let options = ron::Options::default().with_default_extension(
        ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES
            | ron::extensions::Extensions::IMPLICIT_SOME,
    );
    let desc: SceneDesc = build::with_base(dir, || options.from_str(text)).map_err(
        |e: ron::error::SpannedError| at(e.span.start.line, e.span.start.col, e.code.to_string()),
    )?;
    let whole = |message: String| at(1, 1, message);
    let universe = SimpleUniverse::new().map_err(|e| whole(e.to_string()))?;
    configure_view(universe.get_viewer().get_view(), &desc)
        .map_err(|e| whole(format!("view: {e}")))?;
    let vp = universe.get_viewing_platform();
    match &desc.view.view_platform_transform {
        Some(steps) => {
            let t = build::transform(steps).map_err(|e| whole(format!("view: {e}")))?;
            vp.get_view_platform_transform()
                .set_transform(&t)
                .map_err(|e| whole(e.to_string()))?;
        }
        None if desc.view.nominal_viewing_transform => vp
            .set_nominal_viewing_transform()
            .map_err(|e| whole(e.to_string()))?,
        None => {}
    }
    for bg in &desc.branch_graphs {
        universe
            .add_branch_graph(&bg.0)
            .map_err(|e| whole(e.to_string()))?;
    }
    Ok(Scene {
        universe,
        title: desc.title,
        window: desc.window,
    })
}

fn configure_view(view: &View, desc: &SceneDesc) -> j3d_core::Result<()> {
    let v = &desc.view;
    view.set_field_of_view(v.field_of_view)?;
    view.set_front_clip_distance(v.front_clip_distance)?;
    view.set_back_clip_distance(v.back_clip_distance)?;
    view.set_projection_policy(match v.projection_policy {
        ProjectionPolicy::PERSPECTIVE_PROJECTION => View::PERSPECTIVE_PROJECTION,
        ProjectionPolicy::PARALLEL_PROJECTION => View::PARALLEL_PROJECTION,
    })?;
    view.set_local_eye_lighting_enable(v.local_eye_lighting);
    Ok(())
}
