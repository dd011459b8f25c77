//! TesselationBWExample: "Objects as wire frame models", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example tesselation_bw_example [-- --time MS]` renders it to `tesselation_bw_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("tesselation_bw_example")
}
