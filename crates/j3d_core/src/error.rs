//! Java 3D's exceptions as one error enum.
//!
//! Where Java 3D throws, the Rust mirror returns `Err(J3dError::…)`. The variant names are
//! the Java exception names, so a student reading a Java stack trace recognises them.

use thiserror::Error;

/// Everything a Java 3D call can throw, as an error value.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum J3dError {
    /// `javax.media.j3d.CapabilityNotSetException`: a get or set on a live or compiled object
    /// whose capability bit was not set before it went live.
    #[error("CapabilityNotSetException: {0}")]
    CapabilityNotSet(String),
    /// `javax.media.j3d.RestrictedAccessException`: the operation is not allowed on a live or
    /// compiled object.
    #[error("RestrictedAccessException: {0}")]
    RestrictedAccess(String),
    /// `javax.media.j3d.MultipleParentException`: a node may have only one parent.
    #[error("MultipleParentException: {0}")]
    MultipleParent(String),
    /// `javax.media.j3d.SceneGraphCycleException`: the graph would contain a cycle.
    #[error("SceneGraphCycleException: {0}")]
    SceneGraphCycle(String),
    /// `java.lang.IllegalArgumentException`: a value outside what the method accepts.
    #[error("IllegalArgumentException: {0}")]
    IllegalArgument(String),
    /// `javax.media.j3d.BadTransformException`: a transform that is not affine, or not finite.
    #[error("BadTransformException: {0}")]
    BadTransform(String),
    /// `javax.vecmath.SingularMatrixException`: the matrix has no inverse.
    #[error("SingularMatrixException: {0}")]
    SingularMatrix(String),
    /// `java.lang.IllegalStateException`.
    #[error("IllegalStateException: {0}")]
    IllegalState(String),
    /// `java.lang.ArrayIndexOutOfBoundsException`: an index past the end of a list or array.
    #[error("ArrayIndexOutOfBoundsException: {0}")]
    IndexOutOfBounds(String),
    /// A file that could not be read or decoded (TextureLoader, loaders); the message names
    /// the file.
    #[error("cannot load {0}")]
    FileLoad(String),
    /// A request larger than the resource [`crate::Budget`] allows (a j3d extension: Java 3D
    /// has no such limit); the message names what is too big and the limit.
    #[error("resource limit: {0}")]
    ResourceLimit(String),
}

/// The result type of every fallible Java 3D call.
pub type Result<T> = std::result::Result<T, J3dError>;
