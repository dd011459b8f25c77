//! TesselationExample: "Some objects as wire frame models", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example tesselation_example [-- --time MS]` renders it to `tesselation_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("tesselation_example")
}
