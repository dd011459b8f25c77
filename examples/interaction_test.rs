//! InteractionTest: "Which object is selected?", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example interaction_test [-- --time MS]` renders it to `interaction_test.png`; its mouse and
//! keyboard behaviours work in the viewer: `cargo run --release -- view InteractionTest`.

fn main() -> std::process::ExitCode {
    j3d::run_example("interaction_test")
}
