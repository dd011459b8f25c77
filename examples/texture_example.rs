//! TextureExample: "Use of texture", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example texture_example [-- --time MS]` renders it to `texture_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("texture_example")
}
