//! LightingExample: "Various illumination effects", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example lighting_example [-- --time MS]` renders it to `lighting_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("lighting_example")
}
