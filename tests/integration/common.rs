//! Helpers shared by the integration tests: rendering a universe and comparing pictures.

#![allow(dead_code)]

use image::RgbImage;
use j3d::core::BranchGroup;
use j3d::utils::universe::SimpleUniverse;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Held while a test runs a program under `xvfb-run -a`: two servers started at the same
/// moment can pick the same display number.
pub fn xvfb() -> std::sync::MutexGuard<'static, ()> {
    static XVFB: std::sync::Mutex<()> = std::sync::Mutex::new(());
    XVFB.lock().unwrap_or_else(|e| e.into_inner())
}

/// Renders `u` on a `w × h` canvas at `time_ms` as RGB.
pub fn render(u: &SimpleUniverse, w: u32, h: u32, time_ms: f64) -> RgbImage {
    let mut r = j3d::render::Renderer::default();
    let img = j3d::render_universe(&mut r, u, w, h, time_ms).expect("render");
    image::DynamicImage::ImageRgba8(img).to_rgb8()
}

/// Loads a PNG as RGB.
pub fn load(path: &Path) -> RgbImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
        .to_rgb8()
}

/// How two pictures differ.
#[derive(Debug, Clone, Copy)]
pub struct Diff {
    /// Largest per-channel difference.
    pub max: u8,
    /// Pixels whose largest channel difference exceeds 1.
    pub over1: usize,
    /// Pixels whose largest channel difference exceeds 2.
    pub over2: usize,
    /// Pixels compared.
    pub pixels: usize,
    /// Where the largest difference is.
    pub worst_at: (u32, u32),
}

/// Compares two pictures of the same size.
pub fn diff(a: &RgbImage, b: &RgbImage) -> Diff {
    assert_eq!(a.dimensions(), b.dimensions(), "image sizes differ");
    let mut d = Diff {
        max: 0,
        over1: 0,
        over2: 0,
        pixels: (a.width() * a.height()) as usize,
        worst_at: (0, 0),
    };
    for (x, y, p) in a.enumerate_pixels() {
        let q = b.get_pixel(x, y);
        let m = (0..3).map(|k| p[k].abs_diff(q[k])).max().unwrap_or(0);
        if m > d.max {
            d.max = m;
            d.worst_at = (x, y);
        }
        d.over1 += (m > 1) as usize;
        d.over2 += (m > 2) as usize;
    }
    d
}

/// Writes `img` under target/test-output/ for a person to look at; returns the path.
pub fn save_for_inspection(name: &str, img: &RgbImage) -> PathBuf {
    let dir = root().join("target/test-output");
    std::fs::create_dir_all(&dir).ok();
    let p = dir.join(format!("{name}.png"));
    img.save(&p).ok();
    p
}

/// The fidelity bar: at most 0.2 % of the pixels may differ by more than 2 levels.
pub fn assert_matches_java3d(name: &str, ours: &RgbImage, reference: &RgbImage) {
    let d = diff(ours, reference);
    let out = save_for_inspection(name, ours);
    save_for_inspection(&format!("{name}_diff"), &diff_image(ours, reference));
    println!(
        "{name}: max |d| = {} at {:?}, {} of {} pixels over 1, {} over 2 ({:.3} %); ours: {}",
        d.max,
        d.worst_at,
        d.over1,
        d.pixels,
        d.over2,
        100.0 * d.over2 as f64 / d.pixels as f64,
        out.display()
    );
    assert!(
        d.over2 as f64 <= 0.002 * d.pixels as f64,
        "{name}: {} pixels ({:.3} %) differ from Java 3D by more than 2 levels (max {} at {:?})",
        d.over2,
        100.0 * d.over2 as f64 / d.pixels as f64,
        d.max,
        d.worst_at
    );
}

/// A picture of where two images differ: black where equal, grey for 1–2 levels, red above.
pub fn diff_image(a: &RgbImage, b: &RgbImage) -> RgbImage {
    RgbImage::from_fn(a.width(), a.height(), |x, y| {
        let (p, q) = (a.get_pixel(x, y), b.get_pixel(x, y));
        match (0..3).map(|k| p[k].abs_diff(q[k])).max().unwrap_or(0) {
            0 => image::Rgb([0, 0, 0]),
            1 | 2 => image::Rgb([90, 90, 90]),
            _ => image::Rgb([255, 0, 0]),
        }
    })
}

/// A universe with the nominal viewing transform and `root` as its one branch graph.
pub fn universe(root: &BranchGroup) -> SimpleUniverse {
    let u = SimpleUniverse::new().unwrap();
    u.get_viewing_platform()
        .set_nominal_viewing_transform()
        .unwrap();
    u.add_branch_graph(root).unwrap();
    u
}

/// Runs `f` on its own thread; fails if it panics or takes longer than `secs`.
pub fn within<T: Send + 'static>(
    secs: u64,
    what: &str,
    f: impl FnOnce() -> T + Send + 'static,
) -> T {
    let (tx, rx) = mpsc::channel();
    let handle = std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(Duration::from_secs(secs)) {
        Ok(v) => {
            handle.join().ok();
            v
        }
        Err(RecvTimeoutError::Timeout) => panic!("{what}: still running after {secs} s"),
        Err(RecvTimeoutError::Disconnected) => panic!("{what}: panicked"),
    }
}

/// Every lecture example (animated ones at 1234.5 ms) and every scene file.
pub fn every_scene() -> Vec<(String, SimpleUniverse, f64)> {
    let mut frames: Vec<(String, SimpleUniverse, f64)> = j3d::lectures::LECTURES
        .iter()
        .map(|l| {
            let t = if l.animated { 1234.5 } else { 0.0 };
            (l.id.to_string(), (l.build)().unwrap(), t)
        })
        .collect();
    for entry in std::fs::read_dir(root().join("examples/scenes")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "ron") {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            frames.push((name, j3d::scene::load(&path).unwrap().universe, 0.0));
        }
    }
    frames
}
