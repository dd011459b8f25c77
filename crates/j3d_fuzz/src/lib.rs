//! The inputs fuzzing throws at the toolkit: one function per fuzz target, each taking the
//! raw bytes a fuzzer makes up and feeding them to the toolkit the way a user's file would
//! reach it. None may panic, hang or abort on any input; every error must be a `Result`.
//!
//! The cargo-fuzz targets in `fuzz/fuzz_targets/` call these functions, and so does the
//! replay test of this crate (`tests/corpus.rs`), which runs every input of `fuzz/corpus/`
//! and `fuzz/regressions/` on every `cargo test`: an input that once failed stays a test.
//! docs/testing.md says how to fuzz.

use j3d_core::Budget;
use j3d_render::Renderer;
use j3d_utils::image::TextureLoader;
use j3d_utils::loaders::objectfile::ObjectFile;
use std::path::Path;
use std::sync::Once;

/// The budget every target runs under: far below the defaults, so that the fuzzer spends
/// its time on the many small inputs that find mistakes, not on building a few huge
/// spheres that the budget would refuse a little later anyway.
pub const FUZZ_BUDGET: Budget = Budget {
    geometry_vertices: 1 << 16,
    texture_texels: 1 << 20,
    live_vertices: 1 << 20,
    frame_vertices: 1 << 18,
    frame_instances: 1 << 14,
};

/// The side of the canvas the scene target renders.
const CANVAS: u32 = 24;

fn set_budget() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| Budget::set_global(FUZZ_BUDGET));
}

/// The folder whose images and models a fuzzed scene file may name: the examples', so that
/// `checker.png` or `../../assets/models/ship.obj` load as in the real files.
fn scene_dir() -> &'static Path {
    Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/scenes"
    ))
}

/// A scene file: read, built through the API, and one frame drawn at 500 ms on a small
/// canvas (behaviours, snapshot and rasterizer).
pub fn scene_file(bytes: &[u8]) {
    set_budget();
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    let Ok(scene) = j3d_scene::parse(text, Path::new("fuzz.ron"), scene_dir()) else {
        return;
    };
    let universe = &scene.universe;
    let view = universe.get_viewer().get_view();
    let _ = Renderer::default().render(universe.get_locale(), view, CANVAS, CANVAS, 500.0);
}

/// A Wavefront OBJ model: the first byte picks the ObjectFile flags (RESIZE, REVERSE,
/// TRIANGULATE, STRIPIFY), the text up to the first NUL byte is the OBJ file and the rest the
/// MTL file its `mtllib` names.
pub fn obj_file(bytes: &[u8]) {
    set_budget();
    let Some((&first, rest)) = bytes.split_first() else {
        return;
    };
    let flags = [
        ObjectFile::RESIZE,
        ObjectFile::REVERSE,
        ObjectFile::TRIANGULATE,
        ObjectFile::STRIPIFY,
    ]
    .iter()
    .enumerate()
    .filter(|(i, _)| first & (1 << i) != 0)
    .fold(0, |a, (_, f)| a | f);
    let (obj, mtl) = match rest.iter().position(|&b| b == 0) {
        Some(i) => (&rest[..i], &rest[i + 1..]),
        None => (rest, &[][..]),
    };
    let obj = String::from_utf8_lossy(obj);
    let mtl = String::from_utf8_lossy(mtl);
    let _ = ObjectFile::new(flags).load_str(&obj, &mtl, "fuzz.obj");
}

/// An image file used as a texture: decoded (PNG or JPEG, by its first bytes) and made a
/// Texture2D, resampled to powers of two and mipmapped as Java 3D's TextureLoader does.
pub fn texture_file(bytes: &[u8]) {
    set_budget();
    if let Ok(loader) = TextureLoader::from_bytes(bytes, "fuzz.png", TextureLoader::GENERATE_MIPMAP)
    {
        let _ = loader.get_texture();
    }
}
