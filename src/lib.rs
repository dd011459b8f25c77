//! # j3d: Java 3D for Rust, a teaching toolkit for illumination and shading
//!
//! The facade of the workspace. `use j3d::prelude::*;` brings in what a Java 3D program
//! imports from `javax.media.j3d`, `javax.vecmath` and `com.sun.j3d.utils`.
//!
//! | Java package | Rust crate |
//! |---|---|
//! | `javax.media.j3d`, `javax.vecmath` | [`core`] (`j3d_core`) |
//! | `com.sun.j3d.utils.*` | [`utils`] (`j3d_utils`) |
//! | the renderer (no Java equivalent) | [`render`] (`j3d_render`) |
//! | the lecture examples | [`lectures`] (`j3d_lectures`) |

pub mod bench;

pub use j3d_core as core;
pub use j3d_lectures as lectures;
pub use j3d_render as render;
pub use j3d_utils as utils;

/// Everything a ported Java 3D program needs in scope.
pub mod prelude {
    pub use j3d_core::*;
    pub use j3d_render::{RenderOptions, Renderer};
    pub use j3d_utils::geometry::*;
    pub use j3d_utils::universe::*;
}

/// Renders a universe to an RGBA image: the one-call path from a lecture to a picture.
pub fn render_universe(
    renderer: &mut j3d_render::Renderer,
    universe: &j3d_utils::universe::SimpleUniverse,
    width: u32,
    height: u32,
    time_ms: f64,
) -> Result<image::RgbaImage, j3d_render::RenderError> {
    let frame = renderer.render(
        universe.get_locale(),
        universe.get_viewer().get_view(),
        width,
        height,
        time_ms,
    )?;
    Ok(frame.image.clone())
}
