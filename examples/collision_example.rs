//! CollisionExample: "Move the cube with the right mouse button.", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example collision_example [-- --time MS]` renders it to `collision_example.png`; its mouse and
//! keyboard behaviours work in the viewer: `cargo run --release -- view CollisionExample`.

fn main() -> std::process::ExitCode {
    j3d::run_example("collision_example")
}
