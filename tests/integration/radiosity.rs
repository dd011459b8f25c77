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
        ..RadiosityArgs::default()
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
    // The radiosity flags mean nothing to the rasterizer.
    let (code, stderr) = j3d(&["render", "radiosity_example", "--until", "0.1"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("need --renderer radiosity"), "{stderr}");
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

/// The hemicube at the centre of the Cornell box's back wall, unfolded (the top face in the
/// middle, the four half faces folded out around it), each cell in the colour of the
/// element it sees (its reflectance, white for the lamp, shaded by element so the mesh
/// shows). Its top face looks out of the open front (past the tall block); its side faces
/// see the lamp and both coloured walls. The picture goes to
/// target/test-output/hemicube.png (docs/images/hemicube.png).
#[test]
fn the_hemicube_on_the_back_wall() {
    use j3d::radiosity::{Hemicube, ItemBuffer, MeshOptions, PatchMesh, Placement};
    let lecture = j3d::lectures::find("radiosity_example").unwrap();
    let u = (lecture.build)().unwrap();
    let snap = j3d::render::Renderer::default().snapshot(
        u.get_locale(),
        u.get_viewer().get_view(),
        400,
        400,
    );
    let options = MeshOptions {
        patch_area: 0.04,
        element_subdivision: 2,
    };
    let mesh = PatchMesh::new(&snap, options).unwrap();
    let back = glam::Vec3::new(0.0, 0.0, -2.011);
    let patch = mesh
        .patches
        .iter()
        .filter(|p| p.normal.z > 0.99)
        .min_by(|a, b| {
            let d = |p: &j3d::radiosity::Patch| (p.center - back).length();
            d(a).total_cmp(&d(b))
        })
        .unwrap();
    let r = 128u32;
    let mut buffer = ItemBuffer::new(&mesh, std::sync::Arc::new(Hemicube::new(r).unwrap()));
    let at = Placement {
        center: patch.center,
        normal: patch.normal,
        area: patch.area,
    };
    let faces = buffer.faces(&at);
    let patch_of = |e: u32| &mesh.patches[mesh.elements[e as usize].patch as usize];
    // The open front: the top face sees out of the box around the tall block.
    assert!(faces[0].iter().any(Option::is_none));
    let sides: Vec<u32> = faces[1..].iter().flatten().flatten().copied().collect();
    let red = |e: &u32| patch_of(*e).reflectance.x > 0.5 && patch_of(*e).reflectance.y < 0.1;
    let green = |e: &u32| patch_of(*e).reflectance.y > 0.4 && patch_of(*e).reflectance.x < 0.2;
    let lamp = |e: &u32| patch_of(*e).emission.x > 0.0;
    assert!(sides.iter().any(red) && sides.iter().any(green) && sides.iter().any(lamp));

    // Unfolded: side(b) above (turned 180°), side(−b) below, side(t) left, side(−t) right.
    let n = 2 * r;
    let colour = |id: Option<u32>| {
        id.map_or([24, 24, 24], |e| {
            let p = patch_of(e);
            let base = if p.emission.x > 0.0 {
                glam::Vec3::ONE
            } else {
                p.reflectance
            };
            let shade = 0.6 + 0.4 * ((e.wrapping_mul(2_654_435_761) >> 24) as f32 / 255.0);
            (base * shade * 255.0).to_array().map(|c| c.round() as u8)
        })
    };
    let img = j3d::radiosity::hemicube::unfold(&faces, r, colour);
    let img = image::imageops::resize(&img, 2 * n, 2 * n, image::imageops::FilterType::Nearest);
    save_for_inspection("hemicube", &img);
}

/// `--save-solution` writes the solved state; `--load-solution` starts from it (no shot
/// needed for the same scene and settings: the same picture), solves again with a warning
/// for other settings, and refuses a damaged file with one clear line (exit code 1).
#[test]
fn the_command_saves_and_loads_solutions() {
    let dir = tempfile::tempdir().unwrap();
    let solution = dir.path().join("box.radiosity");
    let j3d = |out: &str, extra: &[&str]| {
        let r = Command::new(env!("CARGO_BIN_EXE_j3d"))
            .args(["render", "radiosity_example", "--renderer", "radiosity"])
            .args([
                "--size",
                "64x64",
                "--patch-area",
                "0.16",
                "--iterations",
                "30",
            ])
            .args(extra)
            .arg("-o")
            .arg(dir.path().join(out))
            .output()
            .unwrap();
        (
            r.status.code(),
            String::from_utf8_lossy(&r.stderr).into_owned(),
        )
    };
    let path = solution.to_str().unwrap();
    let (code, stderr) = j3d("a.png", &["--save-solution", path]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(solution.exists());
    let (code, stderr) = j3d("b.png", &["--load-solution", path]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains("started from") && stderr.contains("30 shots"),
        "{stderr}"
    );
    let read = |f: &str| image::open(dir.path().join(f)).unwrap().to_rgba8();
    assert!(
        read("a.png") == read("b.png"),
        "the loaded solution draws the same picture"
    );
    // Other settings: another scene key, solved again.
    let (code, stderr) = j3d("c.png", &["--load-solution", path, "--hemicube", "64"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains("another scene or other settings"),
        "{stderr}"
    );
    // A damaged file.
    let mut bytes = std::fs::read(&solution).unwrap();
    bytes.truncate(bytes.len() - 5);
    std::fs::write(&solution, bytes).unwrap();
    let (code, stderr) = j3d("d.png", &["--load-solution", path]);
    assert_eq!(code, Some(1), "{stderr}");
    let last = stderr.lines().last().unwrap();
    assert!(
        last.starts_with("j3d: cannot use the solution") && last.contains("damaged"),
        "{last}"
    );
    assert!(!dir.path().join("d.png").exists());
}
