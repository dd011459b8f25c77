//! ExpFogExample: "Exponential fog", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example exp_fog_example [-- --time MS]` renders it to `exp_fog_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("exp_fog_example")
}
