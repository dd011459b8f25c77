//! The `j3d` command as a user (or a grading script) meets it: a mistake on the command line
//! is one line on stderr and exit code 2, a failure after that one line and exit code 1; an
//! output file is never destroyed by an error; the viewer's `--screenshot` run ends within
//! seconds with the error; the renderer's warnings reach stderr. The viewer cases run under
//! Xvfb, as tests/integration/viewer_window.rs does.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// What one run of a command gave.
struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

fn run(command: &mut Command) -> Run {
    let out = command.output().expect("run the command");
    Run {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn j3d(args: &[&str]) -> Run {
    run(Command::new(env!("CARGO_BIN_EXE_j3d")).args(args))
}

/// Runs `j3d args`: it must fail with one line on stderr that mentions `mentions`.
fn assert_one_line_failure(args: &[&str], mentions: &str) -> Run {
    let r = j3d(args);
    assert!(
        matches!(r.code, Some(c) if c != 0),
        "{args:?} exited with {:?}",
        r.code
    );
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert_eq!(
        lines.len(),
        1,
        "{args:?}: stderr should be one line, got {:?}",
        r.stderr
    );
    assert!(
        lines[0].contains(mentions),
        "{args:?}: {:?} does not mention {mentions:?}",
        lines[0]
    );
    r
}

/// What an existing output file holds before a run that must leave it alone.
const OLD: &[u8] = b"an existing file, to be kept byte for byte\n";

/// Writes [`OLD`] to `dir/name`.
fn existing(dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, OLD).unwrap();
    p
}

fn assert_kept(path: &Path, after: &str) {
    let now = std::fs::read(path).unwrap_or_else(|e| panic!("{after}: {}: {e}", path.display()));
    assert_eq!(now, OLD, "{after}: {} was changed", path.display());
}

/// No temporary file was left in `dir`.
fn assert_no_leftovers(dir: &Path) {
    let left: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".part"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

// ---------------------------------------------------------------------------------------------
// Bad arguments (moved here from bad_input.rs)

#[test]
fn view_of_an_unknown_scene_fails_before_opening_a_window() {
    assert_one_line_failure(&["view", "no_such_scene"], "no_such_scene");
}

#[test]
fn unknown_scene() {
    let out = std::env::temp_dir().join("j3d_bad_input_unknown.png");
    assert_one_line_failure(
        &["render", "no_such_scene", "-o", out.to_str().unwrap()],
        "no_such_scene",
    );
    assert!(!out.exists());
}

#[test]
fn unwritable_output() {
    assert_one_line_failure(
        &[
            "render",
            "lighting_example",
            "-o",
            "/nonexistent/dir/x.png",
            "--size",
            "16x16",
        ],
        "/nonexistent/dir/x.png",
    );
}

#[test]
fn zero_size() {
    let out = std::env::temp_dir().join("j3d_bad_input_zero.png");
    assert_one_line_failure(
        &[
            "render",
            "lighting_example",
            "-o",
            out.to_str().unwrap(),
            "--size",
            "0x0",
        ],
        "0x0",
    );
}

#[test]
fn zero_size_fails_without_writing() {
    // A non-zero exit, the size named on the first line, no file.
    let out = std::env::temp_dir().join("j3d_bad_input_zero2.png");
    let _ = std::fs::remove_file(&out);
    for size in ["0x0", "100000x100000", "12", "axb"] {
        let r = j3d(&[
            "render",
            "lighting_example",
            "-o",
            out.to_str().unwrap(),
            "--size",
            size,
        ]);
        assert!(
            matches!(r.code, Some(c) if c != 0),
            "--size {size}: {:?}",
            r.code
        );
        assert!(
            r.stderr.lines().next().unwrap_or("").contains(size),
            "--size {size}: {:?}",
            r.stderr
        );
        assert!(!out.exists());
    }
}

#[test]
fn negative_or_nan_time() {
    let out = std::env::temp_dir().join("j3d_bad_input_time.png");
    for t in ["-5", "NaN", "inf"] {
        let r = j3d(&[
            "render",
            "lighting_example",
            "-o",
            out.to_str().unwrap(),
            "--size",
            "8x8",
            &format!("--time={t}"),
        ]);
        assert!(
            matches!(r.code, Some(c) if c != 0),
            "--time {t}: {:?}",
            r.code
        );
        assert_eq!(r.stderr.lines().count(), 1, "--time {t}: {:?}", r.stderr);
    }
}

/// `--size` and `--window` say which side is wrong and the range, not "not a whole number"
/// for a number that is merely too big.
#[test]
fn sizes_name_the_side_and_the_range() {
    let out = std::env::temp_dir().join(format!("j3d_cli_size_{}.png", std::process::id()));
    for (size, says) in [
        (
            "4294967296x1",
            "the width 4294967296 is out of range: each side must be 1..=16384",
        ),
        (
            "1x99999999999999999999",
            "the height 99999999999999999999 is out of range",
        ),
        (
            "0x48",
            "the width 0 is out of range: each side must be 1..=16384",
        ),
        ("48x0", "the height 0 is out of range"),
        (
            "16384x16384",
            "16384x16384 is 268435456 pixels, more than the 67108864",
        ),
        (
            "12.5x3",
            "the width '12.5' is not a whole number (each side must be 1..=16384)",
        ),
    ] {
        let r = assert_one_line_failure(
            &["render", "lighting_example", "-o", s(&out), "--size", size],
            says,
        );
        assert_eq!(r.code, Some(2), "--size {size}");
        assert!(r.stderr.contains("--size"), "{:?}", r.stderr);
    }
    // The viewer's --window is read the same way, before any window opens.
    let r = assert_one_line_failure(&["view", "--window", "0x48"], "the width 0 is out of range");
    assert!(r.stderr.contains("--window"), "{:?}", r.stderr);
    assert!(!out.exists());
}

/// `--measure-fps` takes a finite number of seconds above 0 (NaN used to measure nothing and
/// print NaN frames per second), checked before any window opens.
#[test]
fn measure_fps_takes_seconds_above_zero() {
    for t in ["NaN", "inf", "0", "-1", "soon"] {
        let r = assert_one_line_failure(
            &["view", &format!("--measure-fps={t}")],
            &format!("'{t}' is not a number of seconds above 0"),
        );
        assert_eq!(r.code, Some(2), "--measure-fps {t}");
    }
}

// ---------------------------------------------------------------------------------------------
// Output files

/// An extension j3d does not write is refused before anything is rendered, with the
/// formats it does write, and an existing file of that name is left alone (it used to be
/// truncated to 0 bytes).
#[test]
fn unsupported_formats_are_refused_first_and_the_file_kept() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["x.bmp", "x.gif", "x.tiff", "x.webp", "x.txt", "noextension"] {
        let path = existing(dir.path(), name);
        let runs: [&[&str]; 3] = [
            &[
                "render",
                "lighting_example",
                "--size",
                "16x16",
                "-o",
                s(&path),
            ],
            &[
                "bench",
                "-w",
                "W1",
                "-n",
                "1",
                "-m",
                "1",
                "-u",
                "0",
                "-o",
                s(&path),
            ],
            // Refused before a window opens: no display is needed.
            &["view", "lighting_example", "--screenshot", s(&path)],
        ];
        for args in runs {
            let r = assert_one_line_failure(args, "use .png, .jpg or .jpeg");
            assert_eq!(r.code, Some(2), "{args:?}");
            assert!(r.stderr.contains(name), "{args:?}: {:?}", r.stderr);
            assert!(r.stdout.is_empty(), "{args:?}: {:?}", r.stdout);
            assert_kept(&path, &format!("{args:?}"));
        }
    }
    assert_no_leftovers(dir.path());
}

/// Whatever fails (the scene, the arguments, the write itself), an existing output file is
/// as it was, and no temporary file is left beside it.
#[test]
fn an_existing_output_survives_every_failure() {
    let dir = tempfile::tempdir().unwrap();
    let png = existing(dir.path(), "out.png");
    let jpg = existing(dir.path(), "out.jpg");
    let empty = dir.path().join("empty.ron");
    std::fs::write(&empty, b"").unwrap();
    let garbage = dir.path().join("garbage.ron");
    std::fs::write(&garbage, b"\xff\xfe Scene((((( \x00").unwrap();
    for out in [&png, &jpg] {
        let o = s(out);
        let runs: [&[&str]; 9] = [
            &["render", "no_such_scene", "-o", o],
            &["render", s(&empty), "-o", o],
            &["render", s(&garbage), "-o", o],
            &["render", "lighting_example", "--size", "0x0", "-o", o],
            &["render", "lighting_example", "--time=-5", "-o", o],
            &["bench", "-w", "W9", "-o", o],
            &["bench", "-n", "0", "-o", o],
            &["bench", "-t", "NaN", "-o", o],
            &[
                "view",
                "lighting_example",
                "--window",
                "0x0",
                "--screenshot",
                o,
            ],
        ];
        for args in runs {
            let r = j3d(args);
            assert!(
                matches!(r.code, Some(c) if c != 0),
                "{args:?}: {:?}",
                r.code
            );
            assert_eq!(r.stderr.lines().count(), 1, "{args:?}: {:?}", r.stderr);
            assert_kept(out, &format!("{args:?}"));
        }
    }
    // The write itself fails: the target is a folder.
    let folder = dir.path().join("folder.png");
    std::fs::create_dir(&folder).unwrap();
    let inside = existing(&folder, "inside.txt");
    let r = assert_one_line_failure(
        &[
            "render",
            "lighting_example",
            "--size",
            "16x16",
            "-o",
            s(&folder),
        ],
        &format!("cannot write {}", folder.display()),
    );
    assert_eq!(r.code, Some(1));
    assert_kept(&inside, "writing over a folder");
    assert_no_leftovers(dir.path());
}

/// `render` writes .png and .jpg exactly as `image`'s own `save` of the renderer's RGB
/// picture does (as it did before the files went through a temporary file), and replaces
/// an existing file.
#[test]
fn render_writes_png_and_jpg_as_before() {
    let dir = tempfile::tempdir().unwrap();
    let lecture = j3d::lectures::find("lighting_example").unwrap();
    let want = crate::common::render(&(lecture.build)().unwrap(), 64, 48, 0.0);
    for name in ["out.png", "out.jpg", "OUT.JPEG"] {
        let path = existing(dir.path(), name);
        let r = j3d(&[
            "render",
            "lighting_example",
            "--size",
            "64x48",
            "-o",
            s(&path),
        ]);
        assert_eq!(r.code, Some(0), "{name}: {}", r.stderr);
        assert_eq!(r.stderr, "", "{name}");
        let reference = dir.path().join(format!("reference_{name}"));
        want.save(&reference).unwrap();
        assert_eq!(
            std::fs::read(&path).unwrap(),
            std::fs::read(&reference).unwrap(),
            "{name} differs from image's save"
        );
    }
    assert_no_leftovers(dir.path());
}

/// `--shadows` and `--shading` draw what the renderer draws with those options.
#[test]
fn render_with_shadows_and_a_shade_model() {
    use j3d::render::{RenderOptions, Renderer};
    let dir = tempfile::tempdir().unwrap();
    let u = (j3d::lectures::find("shadow_example").unwrap().build)().unwrap();
    let mut r = Renderer::new(RenderOptions {
        shadows: true,
        shade_override: Some(j3d::core::ShadeModel::Gouraud),
        ..RenderOptions::default()
    });
    let want = j3d::render_universe(&mut r, &u, 80, 60, 2000.0).unwrap();
    let reference = dir.path().join("reference.png");
    image::DynamicImage::ImageRgba8(want)
        .to_rgb8()
        .save(&reference)
        .unwrap();
    let path = dir.path().join("out.png");
    let args = [
        "render",
        "shadow_example",
        "--time",
        "2000",
        "--size",
        "80x60",
        "--shadows",
        "--shading",
        "gouraud",
        "-o",
        s(&path),
    ];
    let r = j3d(&args);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert_eq!(
        std::fs::read(&path).unwrap(),
        std::fs::read(&reference).unwrap()
    );
    let o = dir.path().join("never.png");
    let r = assert_one_line_failure(
        &["render", "shadow_example", "--shading", "toon", "-o", s(&o)],
        "toon",
    );
    assert_eq!(r.code, Some(2));
    assert!(!o.exists());
}

// ---------------------------------------------------------------------------------------------
// bench flags

/// Counts and the time budget are checked by clap with their ranges: no panic
/// ("capacity overflow"), no 8 TB allocation, no NaN or infinite budget silently ignored.
#[test]
fn bench_flags_are_checked() {
    for (args, says) in [
        (
            ["-n", "18446744073709551615"],
            "18446744073709551615 is not in 1..=1000000",
        ),
        (
            ["-n", "1000000000000"],
            "1000000000000 is not in 1..=1000000",
        ),
        (["-n", "0"], "0 is not in 1..=1000000"),
        (["-m", "1000001"], "1000001 is not in 0..=1000000"),
        (["-u", "99999999999"], "99999999999 is not in 0..=1000000"),
        (["-n", "many"], "'many'"),
        (
            ["-t", "NaN"],
            "'NaN' is not a finite number of seconds, 0 or more",
        ),
        (
            ["-t", "inf"],
            "'inf' is not a finite number of seconds, 0 or more",
        ),
        (
            ["-t", "-1"],
            "'-1' is not a finite number of seconds, 0 or more",
        ),
        (["--shadow-map", "1000"], "power of two"),
        (["--shadow-map", "0"], "power of two"),
        (["--shadow-map", "16384"], "power of two"),
        (["--shadow-map", "big"], "'big'"),
    ] {
        let all = ["bench", "-w", "W1", args[0], args[1]];
        let start = Instant::now();
        let r = assert_one_line_failure(&all, says);
        assert_eq!(r.code, Some(2), "{all:?}");
        assert!(r.stderr.contains(args[0]), "{all:?}: {:?}", r.stderr);
        assert!(
            r.stdout.is_empty(),
            "{all:?}: nothing is timed: {:?}",
            r.stdout
        );
        assert!(start.elapsed() < Duration::from_secs(10), "{all:?}");
    }
}

/// The smallest run still works, and its -o picture is the workload's frame.
#[test]
fn bench_smallest_run_writes_its_picture() {
    let dir = tempfile::tempdir().unwrap();
    let out = existing(dir.path(), "w1.png");
    let r = j3d(&[
        "bench",
        "-w",
        "W1",
        "-n",
        "1",
        "-m",
        "0",
        "-t",
        "0",
        "-u",
        "0",
        "-o",
        s(&out),
    ]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let result = r.stdout.lines().next().unwrap_or_default();
    assert!(
        result.starts_with("RESULT workload=W1 frames=1 "),
        "{:?}",
        r.stdout
    );
    let img = crate::common::load(&out);
    assert_eq!(img.dimensions(), (1280, 720));
    assert_no_leftovers(dir.path());
}

// ---------------------------------------------------------------------------------------------
// The resource budget

/// A scene file of the examples folder, as the tests' working directory sees it.
fn example_scene(name: &str) -> String {
    format!("{}/examples/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The budget flags lower (and raise) the limits of docs/limits.md: a scene over one is
/// refused with one line naming what is too big and the limit, and nothing is written.
#[test]
fn budget_flags_set_the_limits() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("b.png");
    let red = example_scene("red_sphere.ron");
    let textured = example_scene("textured.ron");
    // Thirty spheres of 2304 vertices each, one a line (the first on line 2).
    let spheres = dir.path().join("spheres.ron");
    let text: String = std::iter::once("Scene(branch_graphs: [BranchGroup(children: [\n")
        .chain(std::iter::repeat_n(
            "    Sphere(radius: 0.1, divisions: 64),\n",
            30,
        ))
        .chain(["])])\n"])
        .collect();
    std::fs::write(&spheres, text).unwrap();
    let spheres = s(&spheres).to_owned();
    for (args, says) in [
        (
            vec!["render", &red, "--max-geometry-vertices", "100"],
            "resource limit: Sphere with 48 divisions needs",
        ),
        (
            vec!["--max-geometry-vertices", "100", "render", &red],
            "more than the 100 one geometry may have (Budget::geometry_vertices)",
        ),
        (
            vec!["render", &textured, "--max-texture-texels", "4095"],
            "checker.png is 64x64 = 4096 texels, more than the 4095 one image may have (Budget::texture_texels)",
        ),
        (
            // The 22nd sphere is refused at its line: 21 × 2304 = 48384 are held.
            vec!["render", &spheres, "--max-live-vertices", "50000"],
            "spheres.ron:23:5: resource limit: a GeometryArray needs 2304 vertices, but the geometry alive already holds 48384 of the 50000 all geometry may hold together (Budget::live_vertices)",
        ),
        (
            vec!["render", &red, "--max-frame-vertices", "1000"],
            "resource limit: the frame would make more than 1000 vertices (Budget::frame_vertices)",
        ),
        (
            vec!["render", &red, "--max-frame-instances", "2"],
            "resource limit: the frame would make more than 2 node instances (Budget::frame_instances)",
        ),
    ] {
        let mut args = args;
        args.extend(["--size", "32x32", "-o", s(&out)]);
        let r = assert_one_line_failure(&args, says);
        assert_eq!(r.code, Some(1), "{args:?}");
        assert!(!out.exists(), "{args:?}");
    }
    // At the limit is within it; the largest limit is accepted.
    let r = j3d(&[
        "render",
        &textured,
        "--max-texture-texels",
        "4096",
        "--max-frame-instances",
        "281474976710656",
        "--size",
        "32x32",
        "-o",
        s(&out),
    ]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert_eq!(crate::common::load(&out).dimensions(), (32, 32));
    // Limits that are no number, zero or beyond 2^48 are usage errors.
    for (value, says) in [
        (
            "0",
            "the limit 0 is out of range: it must be 1..=281474976710656",
        ),
        ("281474976710657", "out of range"),
        ("99999999999999999999999", "out of range"),
        ("-5", "'-5' is not a whole number"),
        ("1e6", "'1e6' is not a whole number"),
    ] {
        let r = assert_one_line_failure(
            &["render", &red, "-o", s(&out), "--max-frame-vertices", value],
            says,
        );
        assert_eq!(r.code, Some(2), "{value}");
        assert!(r.stderr.contains("--max-frame-vertices"), "{:?}", r.stderr);
    }
}

// ---------------------------------------------------------------------------------------------
// Warnings

/// `render` prints the frame's warnings (here: two shininess values OpenGL refuses, in three
/// Materials, drawn as Java 3D on Mesa draws them) as "warning: …" lines on stderr, one per value, and
/// still writes the picture.
#[test]
fn render_prints_the_renderers_warnings() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("warns.ron");
    std::fs::write(&scene, WARNING_SCENE).unwrap();
    let out = dir.path().join("warns.png");
    let r = j3d(&["render", s(&scene), "--size", "32x32", "-o", s(&out)]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert_eq!(lines.len(), 2, "{:?}", r.stderr);
    assert!(
        lines[0].starts_with("warning: Material shininess 150 lies outside [1, 128]")
            && lines[0].ends_with("setShininess would clamp it to 128"),
        "{:?}",
        lines[0]
    );
    assert!(
        lines[1].starts_with("warning: Material shininess 500 lies outside [1, 128]")
            && lines[1].ends_with("setShininess would clamp it to 128"),
        "{:?}",
        lines[1]
    );
    assert_eq!(crate::common::load(&out).dimensions(), (32, 32));
}

/// Three spheres whose Materials have a shininess outside [1, 128], two of them the same.
const WARNING_SCENE: &str = r#"Scene(
    branch_graphs: [
        BranchGroup(
            children: [
                Sphere(radius: 0.2, appearance: (material: (shininess: 500.0))),
                Sphere(radius: 0.3, appearance: (material: (shininess: 500.0))),
                Sphere(radius: 0.4, appearance: (material: (shininess: 150.0))),
                DirectionalLight(direction: (0.0, 0.0, -1.0)),
            ],
        ),
    ],
)
"#;

// ---------------------------------------------------------------------------------------------
// The viewer's --screenshot run

/// `j3d view ARGS` under Xvfb, stopped by `timeout` after `secs` seconds (exit code 124).
/// The X authority file is the test's own (`-f`): with its default one, xvfb-run removes
/// its temporary folder at exit and sometimes fails to (exit code 5) while other tests run.
fn view_under_xvfb(args: &[&str], secs: u64) -> (Run, Duration) {
    let _display = crate::common::xvfb();
    let auth = tempfile::tempdir().unwrap();
    let start = Instant::now();
    let r = run(Command::new("timeout")
        .args([&secs.to_string(), "xvfb-run", "-a", "-f"])
        .arg(auth.path().join("Xauthority"))
        .args(["-s", "-screen 0 1280x900x24 +extension GLX"])
        .arg(env!("CARGO_BIN_EXE_j3d"))
        .arg("view")
        .args(args)
        .env("LIBGL_ALWAYS_SOFTWARE", "1"));
    (r, start.elapsed())
}

/// A screenshot run whose scene does not load, or whose screenshot cannot be written, prints
/// the error and exits non-zero within seconds (it used to wait for ever, or exit 0); an
/// existing screenshot file is kept. A good run replaces it, as JPEG too.
#[test]
fn screenshot_runs_end_with_the_error_within_seconds() {
    let dir = tempfile::tempdir().unwrap();
    let shot = existing(dir.path(), "shot.png");
    let empty = dir.path().join("empty.ron");
    std::fs::write(&empty, b"").unwrap();
    let garbage = dir.path().join("garbage.ron");
    std::fs::write(&garbage, b"\xff\xfe Scene((((( \x00").unwrap();
    let alpha = dir.path().join("zero_alpha.ron");
    std::fs::write(&alpha, ZERO_ALPHA_SCENE).unwrap();
    let missing = dir.path().join("no/such/dir/shot.png");
    let cases = [
        (s(&empty), s(&shot), "empty.ron"),
        (s(&garbage), s(&shot), "garbage.ron"),
        (s(&alpha), s(&shot), "zero_alpha.ron"),
        ("lighting_example", s(&missing), "cannot write"),
    ];
    for (scene, target, says) in cases {
        let args = ["--window", "480x360", scene, "--screenshot", target];
        let (r, took) = view_under_xvfb(&args, 20);
        assert_ne!(r.code, Some(124), "{args:?}: still running after 20 s");
        assert_eq!(r.code, Some(1), "{args:?}: {:?}\n{}", r.code, r.stderr);
        assert!(
            r.stderr
                .lines()
                .any(|l| l.starts_with("j3d: ") && l.contains(says)),
            "{args:?}: stderr {:?} does not say {says:?}",
            r.stderr
        );
        assert!(!r.stdout.contains("screenshot"), "{args:?}: {:?}", r.stdout);
        assert!(took < Duration::from_secs(20), "{args:?} took {took:?}");
        assert_kept(&shot, &format!("{args:?}"));
    }
    assert!(!missing.exists());
    // A good run replaces the file, here as JPEG.
    let jpg = existing(dir.path(), "shot.jpg");
    let args = [
        "--window",
        "1000x500",
        "lighting_example",
        "--screenshot",
        s(&jpg),
    ];
    let (r, _) = view_under_xvfb(&args, 120);
    assert_eq!(r.code, Some(0), "{args:?}: {}", r.stderr);
    assert!(r.stdout.contains("screenshot "), "{:?}", r.stdout);
    assert_eq!(
        std::fs::read(&jpg).unwrap()[..3],
        [0xff, 0xd8, 0xff],
        "not a JPEG"
    );
    let img = image::open(&jpg).expect("a JPEG screenshot");
    assert!(
        img.width() >= 1000 && img.height() >= 500,
        "{}x{}",
        img.width(),
        img.height()
    );
    assert_no_leftovers(dir.path());
}

/// A scene whose only Alpha has an enabled phase of length 0.
const ZERO_ALPHA_SCENE: &str = r#"Scene(
    branch_graphs: [
        BranchGroup(
            children: [
                TransformGroup(
                    interpolators: [
                        RotationInterpolator(
                            alpha: (loop_count: -1, increasing_alpha_duration: 0),
                            scheduling_bounds: Everywhere,
                        ),
                    ],
                    children: [ColorCube(scale: 0.4)],
                ),
            ],
        ),
    ],
)
"#;

// ---------------------------------------------------------------------------------------------
// Deferred shading and per-pixel lighting (docs/deferred.md)

/// `j3d render --deferred` draws forward per-pixel Phong's picture, with or without
/// `--shading phong`; `--deferred` with the ray tracer or radiosity is refused before any
/// work, the output file left alone.
#[test]
fn render_deferred_draws_forward_phongs_picture_and_only_with_the_rasterizer() {
    let dir = tempfile::tempdir().unwrap();
    let picture = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let mut args = vec![
            "render",
            "shading_example",
            "--size",
            "160x120",
            "-o",
            s(&out),
        ];
        args.extend_from_slice(extra);
        let r = j3d(&args);
        assert_eq!(r.code, Some(0), "{extra:?}: {}", r.stderr);
        crate::common::load(&out)
    };
    let phong = picture("phong.png", &["--shading", "phong"]);
    let deferred = picture("deferred.png", &["--deferred"]);
    let both = picture("both.png", &["--shading", "phong", "--deferred"]);
    let gouraud = picture("gouraud.png", &[]);
    assert_eq!(deferred, phong);
    assert_eq!(both, phong);
    assert_ne!(
        gouraud, phong,
        "ShadingExample is Gouraud shaded by default"
    );
    for renderer in ["raytrace", "radiosity"] {
        let out = existing(dir.path(), &format!("{renderer}.png"));
        let args = [
            "render",
            "shading_example",
            "--renderer",
            renderer,
            "--deferred",
            "-o",
            s(&out),
        ];
        let started = Instant::now();
        let r = assert_one_line_failure(&args, "--deferred");
        assert_eq!(r.code, Some(1), "{renderer}");
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "refused before any work"
        );
        assert_eq!(std::fs::read(&out).unwrap(), OLD, "{renderer}: output kept");
    }
    assert_no_leftovers(dir.path());
}

/// `j3d bench --phong` and `--deferred` shade per pixel: the same picture, which is W1p's
/// (W1 lit per pixel); the RESULT line counts the fragments and those shaded.
#[test]
fn bench_phong_and_deferred_shade_per_pixel() {
    let dir = tempfile::tempdir().unwrap();
    let bench = |workload: &str, flag: Option<&str>, name: &str| {
        let out = dir.path().join(name);
        let mut args = vec![
            "bench", "-w", workload, "-n", "1", "-m", "0", "-t", "0", "-u", "0",
        ];
        args.extend(flag);
        args.extend(["-o", s(&out)]);
        let r = j3d(&args);
        assert_eq!(r.code, Some(0), "{args:?}: {}", r.stderr);
        let result = r.stdout.lines().next().unwrap_or_default().to_string();
        assert!(
            result.starts_with(&format!("RESULT workload={workload} frames=1 ")),
            "{result}"
        );
        let field = |key: &str| {
            result
                .split_whitespace()
                .find_map(|f| f.strip_prefix(&format!("{key}=")))
                .and_then(|v| v.parse::<u64>().ok())
                .unwrap_or_else(|| panic!("no {key} in {result}"))
        };
        (crate::common::load(&out), (field("frags"), field("shaded")))
    };
    let (gouraud, counts) = bench("W1", None, "w1.png");
    assert_eq!(counts, (257_737, 257_737));
    let (phong, counts) = bench("W1", Some("--phong"), "w1-phong.png");
    assert_eq!(counts, (257_737, 257_737));
    let (deferred, counts) = bench("W1", Some("--deferred"), "w1-deferred.png");
    // W1 has no overdraw: every fragment that passes is visible.
    assert_eq!(counts, (257_737, 257_737));
    let (w1p, counts) = bench("W1p", None, "w1p.png");
    assert_eq!(counts, (257_737, 257_737));
    let (w1p_deferred, _) = bench("W1p", Some("--deferred"), "w1p-deferred.png");
    assert_ne!(phong, gouraud);
    assert_eq!(deferred, phong);
    assert_eq!(w1p, phong);
    assert_eq!(w1p_deferred, phong);
    assert_no_leftovers(dir.path());
}
