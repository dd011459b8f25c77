//! StaticSceneExample: "Static scene composed of elementary objects", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example static_scene_example [-- --time MS]` renders it to `static_scene_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("static_scene_example")
}
