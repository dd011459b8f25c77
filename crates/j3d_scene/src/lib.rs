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
//! [`load`] reads a file and builds the universe, in two steps: [`format::read`] parses the
//! text into plain descriptions that know their place in the file, and [`build()`] makes the
//! scene graph from them through the API's own constructors and setters, so the API's checks
//! apply. A mistake, in the syntax or in a value, is a [`SceneError`] with its file, line
//! and column and a typed [`SceneErrorKind`]. docs/scene-files.md is the reference of the
//! format.

pub mod build;
pub mod error;
pub mod format;

pub use build::{BuildContext, build};
pub use error::{SceneError, SceneErrorKind};

use j3d_utils::universe::SimpleUniverse;
use std::path::Path;

/// A scene read from a file: its universe, title and window size.
pub struct Scene {
    /// The universe, with every branch graph live.
    pub universe: SimpleUniverse,
    /// The title.
    pub title: String,
    /// The canvas size `j3d render` uses by default.
    pub window: (u32, u32),
}

/// The largest scene file [`load`] reads, in bytes (32 MiB, room for about a million
/// vertices written out): a longer file, or one that never ends (`/dev/zero`), is refused
/// once this much has been read.
pub const MAX_FILE_BYTES: u64 = 32 << 20;

/// Reads and builds the scene file at `path` (image files in it are relative to its
/// directory). The file must be UTF-8 text of at most [`MAX_FILE_BYTES`].
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    use std::io::Read;
    let error = |line, column, kind| SceneError {
        file: path.to_path_buf(),
        line,
        column,
        kind,
    };
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| {
            let kind = SceneErrorKind::Io {
                kind: e.kind(),
                message: e.to_string(),
            };
            error(0, 0, kind)
        })?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        let kind = SceneErrorKind::TooLarge {
            limit: MAX_FILE_BYTES,
        };
        return Err(error(0, 0, kind));
    }
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let valid = std::str::from_utf8(&bytes[..e.valid_up_to()]).unwrap_or_default();
        let at = format::Position::after(valid.strip_prefix('\u{FEFF}').unwrap_or(valid));
        let byte = bytes[e.valid_up_to()];
        error(at.line, at.column, SceneErrorKind::NotUtf8 { byte })
    })?;
    parse(text, path, path.parent().unwrap_or(Path::new(".")))
}

/// Builds the scene written in `text`; `file` names it in errors and `dir` is where
/// relative image files are.
pub fn parse(text: &str, file: &Path, dir: &Path) -> Result<Scene, SceneError> {
    build(
        &format::read(text, file)?,
        &BuildContext {
            file,
            base_dir: dir,
        },
    )
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_shared;
