//! ViewParallelProjection: "Parallel projection", ported from the lecture's Java 3D program.
//!
//! `cargo run --release --example view_parallel_projection [-- --time MS]` renders it to `view_parallel_projection.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("view_parallel_projection")
}
