//! SimpleAnimation3d: "A simple animation", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example simple_animation3d [-- --time MS]` renders it to `simple_animation3d.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("simple_animation3d")
}
