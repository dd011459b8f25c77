//! NormalsForGeomArrays: "Statische Szene aus elementaren Objekten", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example normals_for_geom_arrays [-- --time MS]` renders it to `normals_for_geom_arrays.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("normals_for_geom_arrays")
}
