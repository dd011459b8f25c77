//! GeomArrayExample: "A tetrahedron", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example geom_array_example [-- --time MS]` renders it to `geom_array_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("geom_array_example")
}
