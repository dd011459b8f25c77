//! Deferred shading (docs/deferred.md): the same picture as forward per-pixel Phong, byte for
//! byte, on every opaque lecture example and scene file, with and without shadows; and the
//! count of what it saves on W3's 64 full-screen layers.

use crate::common::every_scene;
use j3d::core::ShadeModel;
use j3d::render::{FrameStats, RenderOptions, Renderer, Transparency};
use j3d::utils::universe::SimpleUniverse;

/// Draws `u` at `time_ms` with `options`: the picture, the counts and whether the frame
/// has a BLENDED shape.
fn draw(
    u: &SimpleUniverse,
    size: (u32, u32),
    time_ms: f64,
    options: RenderOptions,
) -> (image::RgbaImage, FrameStats, bool) {
    let mut r = Renderer::new(options);
    let (locale, view) = (u.get_locale(), u.get_viewer().get_view());
    let frame = r.render(locale, view, size.0, size.1, time_ms).unwrap();
    let (image, stats) = (frame.image.clone(), frame.stats);
    let snap = r.snapshot(locale, view, size.0, size.1);
    let blended = snap
        .shapes
        .iter()
        .any(|s| s.appearance.transparency == Transparency::Blended);
    (image, stats, blended)
}

#[test]
fn deferred_equals_forward_per_pixel_phong_on_every_opaque_scene() {
    let size = (200, 150);
    let mut compared = Vec::new();
    for (name, u, t) in &every_scene() {
        for shadows in [false, true] {
            let forward = RenderOptions {
                shade_override: Some(ShadeModel::Phong),
                shadows,
                ..RenderOptions::default()
            };
            let deferred = RenderOptions {
                deferred: true,
                shadows,
                ..RenderOptions::default()
            };
            let (f, fs, blended) = draw(u, size, *t, forward);
            let (d, ds, _) = draw(u, size, *t, deferred);
            // The same fragments pass the depth test either way.
            assert_eq!(fs.fragments, ds.fragments, "{name} (shadows {shadows})");
            assert_eq!(
                fs.shadow_faces, ds.shadow_faces,
                "{name} (shadows {shadows})"
            );
            assert!(ds.fragments_shaded <= fs.fragments_shaded, "{name}");
            if blended {
                continue;
            }
            let differ = f.pixels().zip(d.pixels()).filter(|(a, b)| a != b).count();
            assert_eq!(differ, 0, "{name} (shadows {shadows}): pixels differ");
            compared.push((name.clone(), shadows));
        }
    }
    println!("compared byte for byte: {compared:?}");
    for must in ["shadow_example", "shadows.ron", "shading_example"] {
        assert!(
            compared.iter().any(|(n, s)| n == must && !*s),
            "{must} was not compared"
        );
    }
}

#[test]
fn deferred_shades_each_pixel_of_w3_once() {
    let u = j3d::bench::workload_universe("W3", None).unwrap().universe;
    // W3's 64 full-screen layers, drawn back to front, on a smaller canvas.
    let size = (240, 135);
    let pixels = (size.0 * size.1) as u64;
    let forward = RenderOptions {
        shade_override: Some(ShadeModel::Phong),
        ..RenderOptions::default()
    };
    let deferred = RenderOptions {
        deferred: true,
        ..RenderOptions::default()
    };
    let (f, fs, _) = draw(&u, size, 0.0, forward);
    let (d, ds, _) = draw(&u, size, 0.0, deferred);
    assert_eq!(fs.fragments, 64 * pixels);
    assert_eq!(fs.fragments_shaded, fs.fragments);
    assert_eq!(ds.fragments, fs.fragments);
    assert_eq!(ds.fragments_shaded, pixels);
    assert!(f.pixels().eq(d.pixels()));
}
