//! The scene file format: one Rust type per Java 3D class, with the Java field names in
//! snake_case and Java's defaults (docs/scene-files.md is the reference). Java constants are
//! spelled as in Java (`SHADE_FLAT`, `BLENDED`, `POLYGON_LINE`).
//!
//! Reading a file ([`read`]) only describes it: the text becomes these plain values, and the
//! nodes, geometries, appearances and textures among them are [`Located`] at their place in
//! the file. [`crate::build`] then makes the scene graph from them through the API, and
//! reports what the API refuses at the place of the value it is about.

mod appearance;
mod behavior;
mod bounds;
mod environment;
mod geometry;
mod lights;
mod nodes;
mod outline;
mod texture;
mod transform;
mod view;

pub use appearance::*;
pub use behavior::*;
pub use bounds::*;
pub use environment::*;
pub use geometry::*;
pub use lights::*;
pub use nodes::*;
pub use texture::*;
pub use transform::*;
pub use view::*;

use crate::error::{SceneError, SceneErrorKind};
use serde::Deserialize;
use std::path::Path;

/// A place in the scene file, as ron counts it: line and column from 1 (columns in
/// characters).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct Position {
    /// Line (from 1).
    pub line: usize,
    /// Column (from 1).
    pub column: usize,
}

/// A description and where it starts in the file: the first character of its class name
/// (`Sphere(…)`), or its opening parenthesis when it has none (`appearance: (…)`). A value
/// the file leaves out (a default) is placed at the value that holds it.
///
/// It reads exactly as the value itself (the place is filled in after parsing, see
/// [`read`]).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(transparent)]
pub struct Located<T> {
    /// Where it is.
    #[serde(skip)]
    pub at: Position,
    /// What it says.
    pub value: T,
}

/// Reads the descriptions of a scene file from its text; `file` names it in errors. Only
/// the format is checked here (the syntax, the names of nodes and fields, the types of
/// values); [`crate::build`] checks the values.
pub fn read(text: &str, file: &Path) -> Result<Located<SceneDesc>, SceneError> {
    // `Sphere(radius: 0.5)` instead of `Sphere((radius: 0.5))`, `material: (…)` instead of
    // `material: Some((…))`.
    let options = ron::Options::default().with_default_extension(
        ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES
            | ron::extensions::Extensions::IMPLICIT_SOME,
    );
    let mut scene: Located<SceneDesc> =
        options
            .from_str(text)
            .map_err(|e: ron::error::SpannedError| SceneError {
                file: file.to_path_buf(),
                line: e.span.start.line,
                column: e.span.start.col,
                kind: SceneErrorKind::Syntax(e.code),
            })?;
    outline::locate(text, &mut scene);
    Ok(scene)
}

/// `(x, y, z)`: a point, vector or colour.
pub type Triple = (f32, f32, f32);

/// The whole file: `Scene(…)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "Scene", deny_unknown_fields)]
pub struct SceneDesc {
    /// The window title.
    #[serde(default)]
    pub title: String,
    /// The canvas size `j3d render` uses by default.
    #[serde(default = "default_window")]
    pub window: (u32, u32),
    /// The View and the view platform.
    #[serde(default)]
    pub view: Located<ViewDesc>,
    /// The branch graphs, added to the Locale in this order.
    pub branch_graphs: Vec<Located<NodeDesc>>,
}

fn default_window() -> (u32, u32) {
    (700, 700)
}

/// One, the default of many sizes and scales.
fn one() -> f32 {
    1.0
}

/// One, as a double.
fn one_f64() -> f64 {
    1.0
}
