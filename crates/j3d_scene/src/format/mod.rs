//! The scene file format: one Rust type per Java 3D class, with the Java field names in
//! snake_case and Java's defaults (docs/scene-files.md is the reference). Java constants are
//! spelled as in Java (`SHADE_FLAT`, `BLENDED`, `POLYGON_LINE`).
//!
//! Reading a file ([`read`]) only describes it: the text becomes these plain values, and the
//! nodes, geometries, appearances and textures among them are [`Located`] at their place in
//! the file. [`crate::build()`] then makes the scene graph from them through the API, and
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

pub(crate) use outline::grow;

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

/// The deepest a scene file may nest its nodes: a node in the `children` of a node is one
/// level below it, and a branch graph's BranchGroup is level 1. Every node of a file within
/// the limit is drawn (the graph walk reaches [`j3d_core::traverse::MAX_DEPTH`] levels).
pub const MAX_NESTING: usize = 4096;

/// The deepest brackets (`(`, `[`, `{`) may nest: two for each level of nodes
/// (`Group(children: [`), and room for what a node holds.
pub const MAX_BRACKETS: usize = 2 * MAX_NESTING + 64;

// A file within the nesting limit is drawn whole.
const _: () = assert!(MAX_NESTING <= j3d_core::traverse::MAX_DEPTH + 1);

/// Reads the descriptions of a scene file from its text; `file` names it in errors. Only
/// the format is checked here (the syntax, the names of nodes and fields, the types of
/// values, the nesting limits [`MAX_NESTING`] and [`MAX_BRACKETS`]); [`crate::build()`]
/// checks the values. A byte order mark at the start is skipped. Any depth within the
/// limits is read without overflowing the stack, on any thread.
pub fn read(text: &str, file: &Path) -> Result<Located<SceneDesc>, SceneError> {
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let error = |at: Position, kind| SceneError {
        file: file.to_path_buf(),
        line: at.line,
        column: at.column,
        kind,
    };
    let syntax = |e: ron::error::SpannedError| {
        let at = Position {
            line: e.span.start.line,
            column: e.span.start.col,
        };
        error(at, SceneErrorKind::Syntax(e.code))
    };
    outline::check_nesting(text).map_err(|(at, kind)| error(at, kind))?;
    // `Sphere(radius: 0.5)` instead of `Sphere((radius: 0.5))`, `material: (…)` instead of
    // `material: Some((…))`. The nesting is bounded above, and serde_stacker moves the
    // parse to a bigger stack when it runs low, so ron's own recursion limit is not needed.
    let options = ron::Options::default()
        .with_default_extension(
            ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES
                | ron::extensions::Extensions::IMPLICIT_SOME,
        )
        .without_recursion_limit();
    let mut de = ron::Deserializer::from_str_with_options(text, &options).map_err(syntax)?;
    let mut scene = Located::<SceneDesc>::deserialize(serde_stacker::Deserializer::new(&mut de))
        .and_then(|scene| de.end().map(|()| scene))
        .map_err(|e| syntax(de.span_error(e)))?;
    outline::locate(text, &mut scene);
    Ok(scene)
}

impl<T> Located<T> {
    /// A value not placed yet (a default: [`read`] places it at the value that holds it).
    pub fn unplaced(value: T) -> Located<T> {
        Located {
            at: Position::default(),
            value,
        }
    }
}

impl Position {
    /// The place just after `text` (a prefix of the file).
    pub fn after(text: &str) -> Position {
        let line_start = text.rfind('\n').map_or(0, |i| i + 1);
        Position {
            line: text.matches('\n').count() + 1,
            column: text[line_start..].chars().count() + 1,
        }
    }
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
    pub window: Located<(u32, u32)>,
    /// The View and the view platform.
    #[serde(default)]
    pub view: Located<ViewDesc>,
    /// The SharedGroups the branch graphs' Links (and the shared groups' own) refer to by
    /// name.
    #[serde(default)]
    pub shared_groups: Vec<Located<SharedGroupDesc>>,
    /// The branch graphs, added to the Locale in this order.
    pub branch_graphs: Vec<Located<NodeDesc>>,
}

fn default_window() -> Located<(u32, u32)> {
    Located::unplaced((700, 700))
}

/// One, the default of many sizes and scales.
fn one() -> f32 {
    1.0
}

/// One, as a double.
fn one_f64() -> f64 {
    1.0
}
