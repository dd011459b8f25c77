//! BackgroundExample: "An image as a background", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example background_example [-- --time MS]` renders it to `background_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("background_example")
}
