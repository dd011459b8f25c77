//! RayTracingExample: mirror and glass spheres over a checkered floor, our addition (not a
//! lecture program). Ray trace it with
//! `cargo run --release -- render ray_tracing_example --renderer raytrace -o rt.png`.
//!
//! `cargo run --release --example ray_tracing_example [-- --time MS]` renders it (with the
//! rasterizer) to `ray_tracing_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("ray_tracing_example")
}
