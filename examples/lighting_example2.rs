//! LightingExample2: "Unrealistic illumination effects", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example lighting_example2 [-- --time MS]` renders it to `lighting_example2.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("lighting_example2")
}
