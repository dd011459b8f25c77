//! EnvironmentMapExample: SPHERE_MAP environment mapping, a reconstruction (EXAMPLES-SPEC.md §4.1; the lecture has no such program).
//!
//! `cargo run --release --example environment_map_example [-- --time MS]` renders it to `environment_map_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("environment_map_example")
}
