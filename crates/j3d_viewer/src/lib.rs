//! # j3d_viewer: the lecture examples live in an egui window
//!
//! A side panel lists every example by topic; the picture is the CPU renderer's, drawn on a
//! background thread ([`worker`]) at the size of the window, so the interface never waits
//! for it. The toolbar plays, pauses, steps and scrubs the animation (time is an input of
//! the renderer, so any moment can be shown exactly), switches the shading model and the
//! specular model, shows the frame time, and saves the picture as PNG.

pub mod app;
pub mod automation;
pub mod canvas;
pub mod gbuffer_view;
pub mod inspector;
pub mod navigation;
pub mod playback;
pub mod plots;
pub mod probe_view;
pub mod progressive;
pub mod radiosity_panel;
pub mod radiosity_solver;
pub mod radiosity_view;
pub mod ray_tree_view;
pub mod scene;
pub mod settings;
pub mod shadow_view;
pub mod source;
pub mod tools;
pub mod watch;
pub mod worked;
pub mod worker;

pub use app::{ViewerApp, ViewerOptions};

/// Opens the viewer window and runs it until it is closed; the error of a command-line run
/// that did not finish ([`automation::Outcome`]) once it is.
pub fn run(options: ViewerOptions) -> Result<(), String> {
    // A wrong name is reported before any window opens.
    if let Some(name) = &options.lecture {
        source::Source::find(name)?;
    }
    let native = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("j3d: Java 3D lecture examples")
            .with_inner_size(options.window.unwrap_or([1400.0, 820.0])),
        renderer: eframe::Renderer::Glow,
        ..Default::default()
    };
    let mut outcome = None;
    eframe::run_native(
        "j3d",
        native,
        Box::new(|cc| {
            let app = ViewerApp::new(&cc.egui_ctx, options)?;
            outcome = Some(app.outcome());
            Ok(Box::new(app))
        }),
    )
    .map_err(|e| format!("the viewer window could not open: {e}"))?;
    outcome.map_or(Ok(()), |o| o.result())
}
