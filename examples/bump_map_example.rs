//! BumpMapExample: bump mapping by the lecture's formula, our addition (not a lecture program).
//!
//! `cargo run --release --example bump_map_example [-- --time MS]` renders it to `bump_map_example.png`.

fn main() -> std::process::ExitCode {
    j3d::run_example("bump_map_example")
}
