//! TransparencyExample: "Interpolated and screen door transparency", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example transparency_example [-- --time MS]` renders it to `transparency_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("transparency_example")
}
