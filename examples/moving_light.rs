//! MovingLight: "A moving light source", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example moving_light [-- --time MS]` renders it to `moving_light.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("moving_light")
}
