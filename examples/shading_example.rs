//! ShadingExample: "Sphere rendered with constant shading in different tesselations", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example shading_example [-- --time MS]` renders it to `shading_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("shading_example")
}
