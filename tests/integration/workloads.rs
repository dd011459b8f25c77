//! The per-pixel workloads of `j3d bench` (shared/perf/RESULTS.md, "Per-pixel lighting")
//! against llvmpipe's pictures of them (tests/fixtures/perf/): W1p, W1's lecture scene lit
//! per pixel, and W5, W3's 64 full-screen layers under 16 point lights.

use crate::common::{diff, load, root, save_for_inspection};
use image::RgbImage;
use j3d::bench::workload_universe;
use j3d::render::{FrameStats, Renderer};

/// Draws workload `name` as `j3d bench` does (`deferred` as `--deferred`), at `size` (or
/// the workload's own size): the picture and the frame's counts.
fn draw(name: &str, deferred: bool, size: Option<(u32, u32)>) -> (RgbImage, FrameStats) {
    let scene = workload_universe(name, None).unwrap();
    assert!(scene.per_pixel, "{name} is a per-pixel workload");
    let (w, h) = size.unwrap_or(scene.size);
    let mut r = Renderer::new(scene.options(false, deferred));
    let u = &scene.universe;
    let frame = r
        .render(u.get_locale(), u.get_viewer().get_view(), w, h, 0.0)
        .unwrap();
    let img = image::DynamicImage::ImageRgba8(frame.image.clone()).to_rgb8();
    (img, frame.stats)
}

fn reference(name: &str) -> RgbImage {
    load(&root().join(format!("tests/fixtures/perf/{name}.png")))
}

#[test]
fn w1p_matches_llvmpipe_forward_and_deferred() {
    let (forward, fs) = draw("W1p", false, None);
    let (deferred, ds) = draw("W1p", true, None);
    save_for_inspection("W1p", &forward);
    // RESULTS.md's occlusion-query count, and forward = deferred byte for byte.
    assert_eq!(fs.fragments, 257_737);
    assert_eq!(ds.fragments, fs.fragments);
    assert_eq!(fs.fragments_shaded, 257_737);
    assert!(
        forward.pixels().eq(deferred.pixels()),
        "deferred differs from forward"
    );
    let d = diff(&forward, &reference("W1p"));
    println!("W1p against llvmpipe: {d:?}");
    // One silhouette pixel of the blue sphere differs (measured: 1 pixel over 1 level, by
    // 36); every other pixel is within one level.
    assert!(d.over1 <= 2, "{d:?}");
}

#[test]
fn w5_deferred_matches_llvmpipe_and_the_analytic_pixels() {
    let (img, stats) = draw("W5", true, None);
    save_for_inspection("W5_deferred", &img);
    assert_eq!(stats.fragments, 132_710_400);
    assert_eq!(stats.fragments_shaded, 1920 * 1080);
    // RESULTS.md's pixels, worked out by hand from the lighting equation.
    for ((x, y), rgb) in [
        ((1230, 405), [224, 91, 91]),
        ((960, 540), [201, 70, 70]),
        ((10, 10), [123, 44, 44]),
    ] {
        assert_eq!(img.get_pixel(x, y).0, rgb, "pixel ({x}, {y})");
    }
    // Every pixel against llvmpipe's picture.
    let d = diff(&img, &reference("W5"));
    println!("W5 against llvmpipe: {d:?}");
    assert!(d.max <= 1, "{d:?}");
}

#[test]
fn w5_forward_equals_deferred_on_a_small_canvas() {
    // Forward per-pixel W5 shades all 64 layers × 16 lights: too slow at full size here.
    let size = (192, 108);
    let (f, fs) = draw("W5", false, Some(size));
    let (d, ds) = draw("W5", true, Some(size));
    let pixels = (size.0 * size.1) as u64;
    assert_eq!(fs.fragments, 64 * pixels);
    assert_eq!(fs.fragments_shaded, 64 * pixels);
    assert_eq!(ds.fragments, fs.fragments);
    assert_eq!(ds.fragments_shaded, pixels);
    assert!(f.pixels().eq(d.pixels()), "deferred differs from forward");
}
