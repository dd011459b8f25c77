//! Extract3DExample: "A part of an object loaded from a file", ported from the lecture's Java 3D program (on our own ship model).
//!
//! `cargo run --release --example extract3d_example [-- --time MS]` renders it to `extract3d_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("extract3d_example")
}
