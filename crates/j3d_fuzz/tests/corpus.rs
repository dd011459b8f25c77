//! Replays every input kept for the fuzz targets: the seeds and the minimised corpus
//! (`fuzz/corpus/<target>/`) and every input that once made a target fail
//! (`fuzz/regressions/<target>/`). Each must run to its end without a panic.

use std::path::{Path, PathBuf};

/// The files of `fuzz/<kind>/<target>/`, sorted (none when the folder does not exist).
fn inputs(kind: &str, target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz")
        .join(kind)
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|entries| entries.map(|e| e.unwrap().path()).collect())
        .unwrap_or_default();
    files.sort();
    files
}

fn replay(target: &str, run: fn(&[u8])) {
    let corpus = inputs("corpus", target);
    assert!(
        !corpus.is_empty(),
        "fuzz/corpus/{target}/ holds no inputs: the seeds are missing"
    );
    for file in corpus.iter().chain(&inputs("regressions", target)) {
        let bytes = std::fs::read(file).unwrap();
        let outcome = std::panic::catch_unwind(|| run(&bytes));
        assert!(outcome.is_ok(), "{} panicked", file.display());
    }
}

#[test]
fn scene_file_inputs_run_to_their_end() {
    replay("scene_file", j3d_fuzz::scene_file);
}

#[test]
fn obj_file_inputs_run_to_their_end() {
    replay("obj_file", j3d_fuzz::obj_file);
}

#[test]
fn texture_file_inputs_run_to_their_end() {
    replay("texture_file", j3d_fuzz::texture_file);
}
