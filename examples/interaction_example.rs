//! InteractionExample: "Click the objects with the left mouse button.", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example interaction_example [-- --time MS]` renders it to `interaction_example.png`; its mouse and
//! keyboard behaviours work in the viewer: `cargo run --release -- view InteractionExample`.

fn main() -> std::process::ExitCode {
    j3d::run_example("interaction_example")
}
