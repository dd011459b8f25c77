//! What can go wrong with a scene file, and where.

use j3d_core::J3dError;
use std::path::PathBuf;

/// A scene file that could not be read or built, with the place of the mistake. Its
/// Display is `file:line:column: message`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}:{line}:{column}: {kind}", file.display())]
pub struct SceneError {
    /// The file.
    pub file: PathBuf,
    /// Line (from 1; 0 when the file could not be read at all).
    pub line: usize,
    /// Column (from 1; 0 when the file could not be read at all).
    pub column: usize,
    /// What is wrong.
    pub kind: SceneErrorKind,
}

/// The kinds of mistake. Each Display is the message shown after the place.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SceneErrorKind {
    /// The file could not be read.
    #[error("cannot read the file: {message}")]
    Io {
        /// The operating system's kind of error.
        kind: std::io::ErrorKind,
        /// Its message.
        message: String,
    },
    /// The text is not a scene file: bad RON syntax, a node or field the format does not
    /// have, a missing field, a value of the wrong type.
    #[error("{0}")]
    Syntax(ron::Error),
    /// A value the format itself refuses (lists of the wrong length, a texture without a
    /// file, a transform step that means nothing).
    #[error("{what}: {reason}")]
    Value {
        /// The field or entry, as the file spells it (`cube_faces`, `AxisAngle`).
        what: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// A value the API refused: the exception the Java call would throw.
    #[error("{0}")]
    Api(J3dError),
    /// An image file that could not be loaded, or not used where the file puts it.
    #[error("{file}: {error}")]
    Image {
        /// The file, as the scene file writes it.
        file: String,
        /// Why (the loader's error names the whole path).
        error: J3dError,
    },
}
