//! Radiosity through the facade: the Cornell box (RadiosityExample) solved by progressive
//! refinement and drawn by the rasterizer, to its golden image, with the colour bleeding
//! checked in it; and `j3d render --renderer radiosity` as a user runs it.
//!
//! Regenerate on purpose only, and look at the image: `J3D_UPDATE_GOLDEN=1 cargo test
//! --test integration radiosity`.

use crate::common::*;
use j3d::render_radiosity::{RadiosityArgs, render};
use std::process::Command;

/// The settings of the golden: patches of at most 0.04 (a wall of the 2 × 2 box in 200),
/// 2 × 2 elements a patch, hemicubes of 128, to residual 1 %.
fn args() -> RadiosityArgs {
    RadiosityArgs {
        until: Some(0.01),
        iterations: None,
        patch_area: 0.04,
        elements: 2,
        hemicube: 128,
        exposure: 1.0,
    }
}

fn cornell_box() -> image::RgbImage {
    let lecture = j3d::lectures::find("radiosity_example").unwrap();
    let u = (lecture.build)().unwrap();
    let solved = render(&u, (400, 400), 0.0, &args(), &mut |_| {}).unwrap();
    assert!(solved.progress.residual <= 0.01);
    // The example's PointLight and AmbientLight serve the rasterizer only.
    assert!(
        solved
            .warnings
            .iter()
            .any(|w| w.contains("2 light node(s) are ignored"))
    );
    image::DynamicImage::ImageRgba8(solved.image).to_rgb8()
}

#[test]
fn cornell_box_golden_with_colour_bleeding() {
    let ours = cornell_box();
    let path = root().join("tests/golden/radiosity_example_radiosity.png");
    if std::env::var_os("J3D_UPDATE_GOLDEN").is_some() {
        ours.save(&path).unwrap();
    }
    let golden = load(&path);
    let d = diff(&ours, &golden);
    if d.max != 0 {
        let p = save_for_inspection("radiosity_example_radiosity", &ours);
        panic!(
            "the Cornell box differs from its golden: max |d| = {}; ours is {}",
            d.max,
            p.display()
        );
    }
    // Colour bleeding. The ceiling is lit only by reflected light: against its middle, it
    // turns red by the red wall (left) and green by the green wall (right).
    let px = |x: u32, y: u32| ours.get_pixel(x, y).0.map(f32::from);
    let green_over_red = |p: [f32; 3]| p[1] / p[0];
    let (left, middle, right) = (px(110, 60), px(200, 40), px(290, 60));
    assert!(
        green_over_red(left) < green_over_red(middle) - 0.1,
        "{left:?} {middle:?}"
    );
    assert!(
        green_over_red(right) > green_over_red(middle) + 0.1,
        "{right:?} {middle:?}"
    );
    // The tall block's side that faces the red wall is red; the white back wall is redder
    // by the red wall than by the green one.
    let side = px(118, 250);
    assert!(side[0] > 4.0 * side[1], "{side:?}");
    let (back_left, back_right) = (px(100, 150), px(300, 150));
    assert!(back_left[0] > back_right[0] && back_right[1] > back_left[1]);
}

#[test]
fn the_command_solves_and_reports() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.png");
    let r = Command::new(env!("CARGO_BIN_EXE_j3d"))
        .args([
            "render",
            "radiosity_example",
            "--renderer",
            "radiosity",
            "--iterations",
            "20",
        ])
        .args([
            "--patch-area",
            "0.1",
            "--hemicube",
            "32",
            "--size",
            "64x64",
            "-o",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(0), "{stderr}");
    assert!(stderr.contains("20 shots"), "{stderr}");
    assert!(
        stderr.contains("warning: radiosity: the scene's 2 light node(s) are ignored"),
        "{stderr}"
    );
    assert_eq!(image::open(&out).unwrap().to_rgb8().dimensions(), (64, 64));
}

#[test]
fn the_command_refuses_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.png");
    let j3d = |args: &[&str]| {
        let r = Command::new(env!("CARGO_BIN_EXE_j3d"))
            .args(args)
            .arg("-o")
            .arg(&out)
            .output()
            .unwrap();
        (
            r.status.code(),
            String::from_utf8_lossy(&r.stderr).into_owned(),
        )
    };
    for (flag, value) in [
        ("--until", "2"),
        ("--until", "0"),
        ("--patch-area", "-1"),
        ("--hemicube", "33"),
        ("--elements", "0"),
    ] {
        let (code, stderr) = j3d(&[
            "render",
            "radiosity_example",
            "--renderer",
            "radiosity",
            flag,
            value,
        ]);
        assert_eq!(code, Some(2), "{flag} {value}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
    }
    // A lecture lit by light nodes only has nothing to shoot.
    let (code, stderr) = j3d(&[
        "render",
        "lighting_example",
        "--renderer",
        "radiosity",
        "--size",
        "32x32",
    ]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr
            .lines()
            .last()
            .unwrap()
            .starts_with("j3d: nothing to shoot"),
        "{stderr}"
    );
    // A patch area that would make millions of patches is refused before meshing.
    let (code, stderr) = j3d(&[
        "render",
        "radiosity_example",
        "--renderer",
        "radiosity",
        "--patch-area",
        "1e-9",
    ]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("choose a larger one"), "{stderr}");
    assert!(!out.exists());
}
