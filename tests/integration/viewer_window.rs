//! The real viewer in a real window: under Xvfb with Mesa's OpenGL, `j3d view
//! lighting_example --screenshot` opens the window, waits for the picture, saves a screenshot
//! of the whole window and closes. The canvas in the screenshot must be the renderer's
//! picture of the example. Needs `xvfb-run` (package xvfb; `.ci/run` installs it).

use std::process::Command;

#[test]
fn the_viewer_window_shows_the_example() {
    let shot = std::env::temp_dir().join(format!("j3d_viewer_smoke_{}.png", std::process::id()));
    let display = crate::common::xvfb();
    let out = Command::new("timeout")
        .args([
            "180",
            "xvfb-run",
            "-a",
            "-s",
            "-screen 0 1280x900x24 +extension GLX",
        ])
        .arg(env!("CARGO_BIN_EXE_j3d"))
        .args(["view", "lighting_example", "--screenshot"])
        .arg(&shot)
        .env("LIBGL_ALWAYS_SOFTWARE", "1")
        .output()
        .expect("xvfb-run is needed for this test (apt-get install xvfb; see .ci/run)");
    drop(display);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the viewer failed: {:?}\nstdout: {stdout}\nstderr: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    // "screenshot PATH: canvas at X Y size W H time T (rendered in R ms)"
    let line = stdout
        .lines()
        .find(|l| l.starts_with("screenshot "))
        .unwrap_or_else(|| panic!("no screenshot line in {stdout:?}"));
    let numbers: Vec<f64> = line
        .split(": canvas at ")
        .nth(1)
        .unwrap_or_else(|| panic!("no canvas in {line:?}"))
        .split(" (")
        .next()
        .unwrap_or_default()
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    let [x, y, w, h, t] = numbers[..] else {
        panic!("cannot read {line:?}")
    };
    let window = crate::common::load(&shot);
    std::fs::remove_file(&shot).ok();
    let (x, y, w, h) = (x as u32, y as u32, w as u32, h as u32);
    assert!(w >= 400 && h >= 400, "canvas {w}×{h} in {line:?}");
    assert!(x + w <= window.width() && y + h <= window.height());
    let canvas = image::imageops::crop_imm(&window, x, y, w, h).to_image();
    let lecture = j3d::lectures::find("lighting_example").unwrap();
    let want = crate::common::render(&(lecture.build)().unwrap(), w, h, t);
    let d = crate::common::diff(&canvas, &want);
    // The canvas is the renderer's picture, put on screen by OpenGL as an sRGB texture.
    assert!(
        d.max <= 1,
        "the window's canvas differs from the renderer's picture: {d:?}"
    );
}
