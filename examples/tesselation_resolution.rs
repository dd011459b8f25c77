//! TesselationResolution: "Sphere with different tesselations", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example tesselation_resolution [-- --time MS]` renders it to `tesselation_resolution.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("tesselation_resolution")
}
