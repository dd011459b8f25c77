//! The integration tests of the facade crate, as one test binary: the toolkit's pictures
//! against real Java 3D (fidelity), golden images, analytic checks, the API's behaviour, bad
//! input, the `j3d` command, scene files and the viewer's window. One binary links the
//! workspace once instead of once per file (a clean `cargo test --workspace` spends most of
//! its time building).
//! `cargo test --test integration fidelity` runs the tests of one module. The allocation
//! count (tests/allocation.rs) stays a binary of its own: it replaces the global allocator.

mod api;
mod bad_input;
mod cli;
mod common;
mod deferred;
mod environment;
mod fidelity;
mod golden;
mod interaction;
mod limits;
mod probe;
mod properties;
mod radiosity;
mod raytrace;
mod scene_files;
mod shadows;
mod viewer_window;
mod workloads;
