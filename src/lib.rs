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
//! | the ray tracer (no Java equivalent) | [`raytrace`] (`j3d_raytrace`) |
//! | the lecture examples | [`lectures`] (`j3d_lectures`) |

pub mod bench;
pub mod ray_tracing;
pub mod raycast;
pub mod render_radiosity;

pub use j3d_core as core;
pub use j3d_lectures as lectures;
pub use j3d_radiosity as radiosity;
pub use j3d_raytrace as raytrace;
pub use j3d_render as render;
pub use j3d_scene as scene;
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

/// The body of every `cargo run --example <id>` program: renders the lecture example `id`
/// on its original 700×700 window to `<id>.png` (an optional `--time MS` argument picks the
/// animation time) and reports where the picture went.
pub fn run_example(id: &str) -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let time = args
        .iter()
        .position(|a| a == "--time")
        .and_then(|i| args.get(i + 1))
        .and_then(|t| t.parse::<f64>().ok())
        .unwrap_or(0.0);
    let result = (|| -> Result<std::path::PathBuf, String> {
        let lecture = lectures::find(id).ok_or_else(|| format!("no lecture example '{id}'"))?;
        let universe = (lecture.build)().map_err(|e| e.to_string())?;
        let mut renderer = render::Renderer::default();
        let (w, h) = lecture.window;
        let img =
            render_universe(&mut renderer, &universe, w, h, time).map_err(|e| e.to_string())?;
        let path = std::path::PathBuf::from(format!("{id}.png"));
        image::DynamicImage::ImageRgba8(img)
            .to_rgb8()
            .save(&path)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        Ok(path)
    })();
    match result {
        Ok(p) => {
            println!("{id}: wrote {}", p.display());
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{id}: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
