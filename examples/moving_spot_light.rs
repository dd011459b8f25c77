//! MovingSpotLight: "A moving light spotlight", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example moving_spot_light [-- --time MS]` renders it to `moving_spot_light.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("moving_spot_light")
}
