//! LinFogExample: "Linear fog", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example lin_fog_example [-- --time MS]` renders it to `lin_fog_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("lin_fog_example")
}
