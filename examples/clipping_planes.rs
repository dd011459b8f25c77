//! ClippingPlanes: "Static scene with elementary objects badly clipped", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example clipping_planes [-- --time MS]` renders it to `clipping_planes.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("clipping_planes")
}
