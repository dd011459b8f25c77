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
    /// The file is larger than [`crate::MAX_FILE_BYTES`] (it is not read further).
    #[error("the file is larger than {limit} bytes, the most a scene file may hold")]
    TooLarge {
        /// The cap, in bytes.
        limit: u64,
    },
    /// The file is not UTF-8 text: the place is that of the first byte that is not.
    #[error("the file is not UTF-8 text: byte 0x{byte:02X} here is not a character")]
    NotUtf8 {
        /// The first byte that is not UTF-8.
        byte: u8,
    },
    /// Nodes nested deeper than [`crate::format::MAX_NESTING`] levels (a node inside the
    /// `children` of another is one level down), or brackets nested deeper than
    /// [`crate::format::MAX_BRACKETS`]; the place is the first value too deep.
    #[error(
        "{what} nest deeper than {limit} levels here, the most a scene file allows (docs/scene-files.md)"
    )]
    TooDeep {
        /// `nodes` or `brackets`.
        what: &'static str,
        /// The limit.
        limit: usize,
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
