//! SoundExample: "Background and point sound", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example sound_example [-- --time MS]` renders it to `sound_example.png`; its mouse and
//! keyboard behaviours work in the viewer: `cargo run --release -- view SoundExample`.

fn main() -> std::process::ExitCode {
    j3d::run_example("sound_example")
}
