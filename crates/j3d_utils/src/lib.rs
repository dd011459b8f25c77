//! # j3d_utils: `com.sun.j3d.utils` in Rust
//!
//! * [`behaviors`]: OrbitBehavior, the mouse navigation of the examples.
//! * [`geometry`]: Box, Sphere, Cylinder, Cone, ColorCube, GeometryInfo and NormalGenerator,
//!   tessellated exactly as Java 3D's utility classes do.
//! * [`image`] has the TextureLoader.
//! * [`loaders`] has the Wavefront OBJ loader ObjectFile.
//! * [`picking`]: PickCanvas and PickResult (bounds picking).
//! * [`universe`]: SimpleUniverse, ViewingPlatform and Viewer.

pub mod behaviors;
pub mod geometry;
pub mod image;
pub mod loaders;
pub mod picking;
pub mod universe;
