//! Reading and building: where errors are placed, what kind they are, and the base
//! directory of a build.

use super::*;
use j3d_core::{J3dError, NodeRef};
use std::path::PathBuf;

fn error_of(text: &str) -> SceneError {
    match parse(text, Path::new("t.ron"), Path::new(".")) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    }
}

#[test]
fn an_error_deep_in_the_graph_is_placed_at_its_node() {
    let text = "Scene(branch_graphs: [\n  BranchGroup(children: [\n    Group(children: [\n      TransformGroup(children: [ColorCube(), Sphere(radius: -1.0)]),\n    ]),\n  ]),\n])";
    let e = error_of(text);
    assert_eq!((e.line, e.column), (4, 46), "{e}");
    assert!(
        matches!(&e.kind, SceneErrorKind::Api(J3dError::IllegalArgument(m)) if m.contains("radius")),
        "{e:?}"
    );
    assert!(
        e.to_string()
            .starts_with("t.ron:4:46: IllegalArgumentException: "),
        "{e}"
    );
}

#[test]
fn a_texture_error_is_placed_at_the_texture_whatever_the_order_of_fields() {
    let text = "Scene(branch_graphs: [BranchGroup(children: [\n  Box(\n    appearance: (\n      material: (),\n      texture: (y_up: true, file: \"no/such.png\"),\n    ),\n    xdim: 2.0,\n  ),\n])])";
    let e = error_of(text);
    assert_eq!((e.line, e.column), (5, 16), "{e}");
    match &e.kind {
        SceneErrorKind::Image {
            file,
            error: J3dError::FileLoad(m),
        } => {
            assert_eq!(file, "no/such.png");
            assert!(m.contains("no/such.png"), "{m}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn value_errors_name_the_field_and_stay_free_of_rust_type_names() {
    let e = error_of("Scene(branch_graphs: [\n  Group(children: []),\n])");
    assert_eq!((e.line, e.column), (2, 3), "{e}");
    assert_eq!(
        e.kind,
        SceneErrorKind::Value {
            what: "branch_graphs",
            reason: "a branch graph must be a BranchGroup".into()
        }
    );
    let e = error_of(
        "Scene(branch_graphs: [BranchGroup(children: [Shape3D(geometry:\n  PointArray(coordinates: [(0, 0, 0)], colors: [])), Shape3D(geometry:\n  LineArray(coordinates: [(0, 0, 0), (1, 0, 0)], colors: [(1, 1, 1)]))])])",
    );
    assert_eq!((e.line, e.column), (3, 3), "{e}");
    assert!(
        matches!(e.kind, SceneErrorKind::Value { what: "colors", .. }),
        "{e:?}"
    );
    for text in [
        "Scene(branch_graphs: [Teapot()])",
        "Scene(branch_graphs: [BranchGroup(children: [Sphere(appearance: (materal: ()))])])",
        "Scene(view: (field_of_vew: 1.0), branch_graphs: [])",
        "Scene(branch_graphs: [BranchGroup(children: [Shape3D(geometry: Mesh())])])",
    ] {
        let e = error_of(text);
        assert!(matches!(e.kind, SceneErrorKind::Syntax(_)), "{e:?}");
        let message = e.to_string();
        assert!(!message.contains("Desc"), "{message}");
    }
}

#[test]
fn a_view_error_is_placed_at_its_field_or_at_the_view() {
    let e = error_of("Scene(\n  view: (front_clip_distance: -1.0),\n  branch_graphs: [],\n)");
    assert_eq!((e.line, e.column), (2, 31), "{e}");
    assert!(matches!(e.kind, SceneErrorKind::Api(_)), "{e:?}");
    let e = error_of(
        "Scene(\n  view: (\n    field_of_view: 1.0,\n    screen: (dpi: 0.0)),\n  branch_graphs: [])",
    );
    assert_eq!((e.line, e.column), (4, 13), "{e}");
    // The front plane left at its default, behind a back plane set too near.
    let e = error_of("Scene(\n  view: (back_clip_distance: 0.05),\n  branch_graphs: [])");
    assert_eq!((e.line, e.column), (2, 9), "{e}");
    assert!(e.to_string().contains("nearer than the back"), "{e}");
}

#[test]
fn a_file_that_cannot_be_read_is_an_io_error() {
    let e = load(Path::new("no/such/scene.ron")).err().unwrap();
    assert!(
        matches!(
            e.kind,
            SceneErrorKind::Io {
                kind: std::io::ErrorKind::NotFound,
                ..
            }
        ),
        "{e:?}"
    );
    assert_eq!((e.line, e.column), (0, 0));
}

/// A directory of its own holding `t.png`, a `size`×`size` image.
fn dir_with_image(name: &str, size: u32) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("j3d_scene_{name}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    image::RgbImage::from_pixel(size, size, image::Rgb([200, 100, 50]))
        .save(dir.join("t.png"))
        .unwrap();
    dir
}

/// The width of the texture of the scene's one shape.
fn texture_width(scene: &Scene) -> u32 {
    let mut stack = scene.universe.get_locale().roots();
    while let Some(n) = stack.pop() {
        if let NodeRef::Shape3D(s) = n.as_ref_kind() {
            return s
                .appearance_unchecked()
                .unwrap()
                .values()
                .texture
                .unwrap()
                .values()
                .width;
        }
        stack.extend(n.children_unchecked());
    }
    panic!("no shape")
}

#[test]
fn each_build_reads_images_from_its_own_base_dir_even_at_the_same_time() {
    let text = "Scene(branch_graphs: [BranchGroup(children: [Shape3D(\n  geometry: PointArray(coordinates: [(0, 0, 0)]),\n  appearance: (texture: (file: \"t.png\")),\n)])])";
    let desc = format::read(text, Path::new("t.ron")).unwrap();
    let (small, large) = (dir_with_image("small", 4), dir_with_image("large", 16));
    let barrier = std::sync::Barrier::new(2);
    let widths = std::thread::scope(|s| {
        let threads = [&small, &large].map(|dir| {
            let (desc, barrier) = (&desc, &barrier);
            s.spawn(move || {
                (0..20)
                    .map(|_| {
                        barrier.wait();
                        let ctx = BuildContext {
                            file: Path::new("t.ron"),
                            base_dir: dir,
                        };
                        texture_width(&build(desc, &ctx).unwrap())
                    })
                    .collect::<Vec<_>>()
            })
        });
        threads.map(|t| t.join().unwrap())
    });
    assert_eq!(widths, [vec![4; 20], vec![16; 20]]);
    let e = parse(text, Path::new("t.ron"), Path::new("/no/such/dir"))
        .err()
        .unwrap();
    assert_eq!((e.line, e.column), (3, 25), "{e}");
    assert!(e.to_string().contains("/no/such/dir/t.png"), "{e}");
    for dir in [small, large] {
        std::fs::remove_dir_all(dir).unwrap();
    }
}

/// A file of `levels` TransformGroups inside each other under the branch graph, with a
/// red unlit box at the bottom.
fn nested(levels: usize) -> String {
    let mut text = String::from("Scene(branch_graphs: [BranchGroup(children: [\n");
    text.push_str(&"TransformGroup(children: [\n".repeat(levels));
    text.push_str("Box(xdim: 0.5, ydim: 0.5, zdim: 0.5, appearance: (coloring_attributes: (color: (1, 0, 0))))\n");
    text.push_str(&"]),\n".repeat(levels));
    text.push_str("])])\n");
    text
}

/// Runs `f` on a thread with a small stack (256 KiB), as a viewer's worker might have.
fn on_small_stack<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    std::thread::scope(|s| {
        std::thread::Builder::new()
            .stack_size(256 * 1024)
            .spawn_scoped(s, f)
            .unwrap()
            .join()
            .unwrap()
    })
}

#[test]
fn deep_nesting_loads_and_draws_the_shape_at_the_bottom() {
    // 1 000 TransformGroups, and the limit itself: the BranchGroup, 4 094 groups and the
    // box make 4 096 levels. The file is read, and its descriptions dropped, on a small
    // stack; the build's own walk too (the graph it makes is kept, not dropped there: the
    // scene graph is j3d_core's).
    for levels in [1000, format::MAX_NESTING - 2] {
        let text = nested(levels);
        let desc = on_small_stack(|| {
            // One to drop on the small stack, one to keep.
            drop(format::read(&text, Path::new("deep.ron")));
            format::read(&text, Path::new("deep.ron"))
        })
        .unwrap_or_else(|e| panic!("{levels} levels: {e}"));
        let ctx = BuildContext {
            file: Path::new("deep.ron"),
            base_dir: Path::new("."),
        };
        let scene = build(&desc, &ctx).unwrap();
        let view = scene.universe.get_viewer().get_view();
        let mut r = j3d_render::Renderer::default();
        let frame = r
            .render(scene.universe.get_locale(), view, 32, 32, 0.0)
            .unwrap();
        assert!(frame.warnings.is_empty(), "{:?}", frame.warnings);
        assert_eq!(
            frame.image.get_pixel(16, 16).0,
            [255, 0, 0, 255],
            "{levels} levels"
        );
    }
}

#[test]
fn nesting_beyond_the_limit_is_refused_quickly_at_the_first_node_too_deep() {
    let e = error_of(&nested(format::MAX_NESTING - 1));
    // Line 1 holds the BranchGroup (level 1), line k + 1 the group of level k + 1.
    assert_eq!((e.line, e.column), (format::MAX_NESTING + 1, 1), "{e}");
    assert_eq!(
        e.kind,
        SceneErrorKind::TooDeep {
            what: "nodes",
            limit: format::MAX_NESTING
        }
    );
    assert!(
        e.to_string()
            .contains("nodes nest deeper than 4096 levels here"),
        "{e}"
    );
    let text = nested(1_000_000);
    let start = std::time::Instant::now();
    let e = on_small_stack(|| error_of(&text));
    assert!(start.elapsed().as_secs_f64() < 2.0, "{:?}", start.elapsed());
    assert!(
        matches!(e.kind, SceneErrorKind::TooDeep { what: "nodes", .. }),
        "{e}"
    );
    // Brackets that hold no nodes, a million deep.
    let text = format!("Scene(title: {}, branch_graphs: [])", "(".repeat(1_000_000));
    let e = on_small_stack(|| error_of(&text));
    assert_eq!(
        e.kind,
        SceneErrorKind::TooDeep {
            what: "brackets",
            limit: format::MAX_BRACKETS
        },
        "{e}"
    );
    assert_eq!(
        (e.line, e.column),
        (1, 14 + format::MAX_BRACKETS - 1),
        "{e}"
    );
}

#[test]
fn a_byte_order_mark_is_skipped() {
    let text = "\u{FEFF}Scene(\n  window: (0, 48),\n  branch_graphs: [])";
    let e = error_of(text);
    assert_eq!((e.line, e.column), (2, 11), "{e}");
    parse(
        &text.replace("(0, 48)", "(64, 48)"),
        Path::new("t.ron"),
        Path::new("."),
    )
    .unwrap();
}

#[test]
fn a_window_size_the_renderer_refuses_is_placed_at_the_window() {
    for size in ["(0, 48)", "(48, 0)", "(16385, 1)", "(10000, 10000)"] {
        let e = error_of(&format!("Scene(branch_graphs: [],\n window: {size})"));
        assert_eq!((e.line, e.column), (2, 10), "{e}");
        assert!(
            matches!(&e.kind, SceneErrorKind::Value { what: "window", reason } if reason.contains("is not allowed")),
            "{e}"
        );
    }
}

/// A file of its own in the temporary directory, holding `bytes`.
fn temp_file(name: &str, bytes: &[u8]) -> PathBuf {
    let path = std::env::temp_dir().join(format!("j3d_scene_{}_{name}", std::process::id()));
    std::fs::write(&path, bytes).unwrap();
    path
}

#[test]
fn invalid_utf8_is_reported_at_its_line_and_column() {
    let path = temp_file(
        "latin1.ron",
        b"Scene(\n  title: \"Gr\xfc\xdfe\",\n  branch_graphs: [])",
    );
    let e = load(&path).err().unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!((e.line, e.column), (2, 13), "{e}");
    assert_eq!(e.kind, SceneErrorKind::NotUtf8 { byte: 0xFC });
    assert!(e.to_string().contains("not UTF-8"), "{e}");
    let path = temp_file(
        "bom.ron",
        b"\xef\xbb\xbfScene(title: \"\xff\", branch_graphs: [])",
    );
    let e = load(&path).err().unwrap();
    std::fs::remove_file(&path).unwrap();
    assert_eq!((e.line, e.column), (1, 15), "the mark is not a column: {e}");
}

#[test]
fn an_endless_file_is_refused_at_the_size_cap() {
    let start = std::time::Instant::now();
    let e = load(Path::new("/dev/zero")).err().unwrap();
    assert_eq!(
        e.kind,
        SceneErrorKind::TooLarge {
            limit: MAX_FILE_BYTES
        }
    );
    assert!(e.to_string().contains(&MAX_FILE_BYTES.to_string()), "{e}");
    assert!(start.elapsed().as_secs_f64() < 5.0, "{:?}", start.elapsed());
}

#[test]
fn an_empty_file_name_is_refused_as_empty() {
    for (text, what) in [
        ("Box(appearance: (texture: (file: \"\")))", "file"),
        (
            "Box(appearance: (texture: (cube_faces: [\"\", \"\", \"\", \"\", \"\", \"\"])))",
            "cube_faces",
        ),
        (
            "Background(image: \"\", application_bounds: Everywhere)",
            "image",
        ),
    ] {
        let e = error_of(&format!(
            "Scene(branch_graphs: [BranchGroup(children: [{text}])])"
        ));
        assert_eq!(
            e.kind,
            SceneErrorKind::Value {
                what,
                reason: "the file name is empty".into()
            },
            "{e}"
        );
    }
}

#[test]
fn every_view_setting_reaches_the_view() {
    let text = "Scene(view: (
        field_of_view: 1.0,
        front_clip_distance: 0.5,
        back_clip_distance: 40.0,
        front_clip_policy: VIRTUAL_EYE,
        back_clip_policy: VIRTUAL_EYE,
        projection_policy: PARALLEL_PROJECTION,
        local_eye_lighting: true,
        transparency_sorting_policy: TRANSPARENCY_SORT_GEOMETRY,
        depth_buffer_freeze_transparent: false,
        screen: (width_px: 1920, height_px: 1080, dpi: 96.0),
    ), branch_graphs: [])";
    let scene = parse(text, Path::new("t.ron"), Path::new(".")).unwrap();
    let v = scene.universe.get_viewer().get_view().values();
    assert_eq!(v.field_of_view, 1.0);
    assert_eq!((v.front_clip_distance, v.back_clip_distance), (0.5, 40.0));
    assert_eq!(
        (v.front_clip_policy, v.back_clip_policy),
        (j3d_core::View::VIRTUAL_EYE, j3d_core::View::VIRTUAL_EYE)
    );
    assert_eq!(v.projection_policy, j3d_core::View::PARALLEL_PROJECTION);
    assert!(v.local_eye_lighting);
    assert_eq!(
        v.transparency_sorting_policy,
        j3d_core::View::TRANSPARENCY_SORT_GEOMETRY
    );
    assert!(!v.depth_buffer_freeze_transparent);
    assert_eq!(
        v.screen,
        j3d_core::Screen3D {
            width_px: 1920,
            height_px: 1080,
            dpi: 96.0
        }
    );
    // And Java's defaults when the file says nothing.
    let scene = parse(
        "Scene(branch_graphs: [])",
        Path::new("t.ron"),
        Path::new("."),
    )
    .unwrap();
    let (v, java) = (
        scene.universe.get_viewer().get_view().values(),
        j3d_core::View::new().values(),
    );
    assert_eq!(format!("{v:?}"), format!("{java:?}"));
}

/// The message of the error of `text`, which must be at `line`.
fn message_at(text: &str, line: usize) -> String {
    let e = error_of(text);
    assert_eq!(e.line, line, "{e}");
    e.to_string()
}

#[test]
fn values_that_would_draw_nothing_are_refused_with_their_field_and_line() {
    let view = |v: &str| format!("Scene(\n  view: ({v}),\n  branch_graphs: [])");
    // The front clip plane behind the back one, in the same unit or not.
    let m = message_at(&view("front_clip_distance: 20.0"), 2);
    assert!(
        m.contains("front clip distance 20 must be nearer than the back clip distance 10"),
        "{m}"
    );
    let m = message_at(
        &view("back_clip_distance: 2.0, back_clip_policy: VIRTUAL_EYE, front_clip_distance: 0.5"),
        2,
    );
    assert!(m.contains("nearer than the back"), "{m}");
    // A front plane beyond the default back one is fine with a back plane beyond it.
    parse(
        &view("front_clip_distance: 20.0, back_clip_distance: 100.0"),
        Path::new("t.ron"),
        Path::new("."),
    )
    .unwrap();
    // LookAt without a frame, as a view platform's transform and as a group's.
    for (look, why) in [
        (
            "eye: (0, 0, 1), center: (0, 0, 1), up: (0, 1, 0)",
            "same point",
        ),
        (
            "eye: (0, 0, 1), center: (0, 0, 0), up: (0, 0, 1)",
            "parallel",
        ),
        (
            "eye: (0, 0, 1), center: (0, 0, 0), up: (0, 0, 0)",
            "up vector is zero",
        ),
        (
            "eye: (0, 0, 1), center: (0, NaN, 0), up: (0, 1, 0)",
            "finite",
        ),
        (
            "eye: (0, 0, 1), center: (0, 0, 0), up: (0, inf, 0)",
            "finite",
        ),
    ] {
        let m = message_at(
            &view(&format!("view_platform_transform: [LookAt({look})]")),
            2,
        );
        assert!(m.contains("lookAt") && m.contains(why), "{m}");
        let m = message_at(
            &format!(
                "Scene(branch_graphs: [BranchGroup(children: [\n  TransformGroup(transform: [LookAt({look})])])])"
            ),
            2,
        );
        assert!(m.contains(why), "{m}");
    }
    // Interpolator values that are not finite, at the interpolator.
    for (kind, field) in [
        ("RotationInterpolator", "minimum_angle"),
        ("RotationInterpolator", "maximum_angle"),
        ("PositionInterpolator", "start_position"),
        ("PositionInterpolator", "end_position"),
        ("ScaleInterpolator", "minimum_scale"),
        ("ScaleInterpolator", "maximum_scale"),
    ] {
        for bad in ["NaN", "inf", "-inf", "1e39"] {
            let m = message_at(
                &format!(
                    "Scene(branch_graphs: [BranchGroup(children: [TransformGroup(interpolators: [\n  {kind}(alpha: (), {field}: {bad}, scheduling_bounds: Everywhere)])])])"
                ),
                2,
            );
            assert!(m.contains(kind) && m.contains("is not finite"), "{m}");
        }
    }
    // f64 values beyond single precision, and texture coordinates without a fraction.
    let node = |n: &str| format!("Scene(branch_graphs: [BranchGroup(children: [\n  {n}])])");
    let m = message_at(
        &node(
            "LinearFog(front_distance: -1e308, back_distance: 1e308, influencing_bounds: Everywhere)",
        ),
        2,
    );
    assert!(
        m.contains("LinearFog: front distance -1e308 is beyond single precision"),
        "{m}"
    );
    let m = message_at(
        &node(
            "LinearFog(front_distance: -3e38, back_distance: 3e38, influencing_bounds: Everywhere)",
        ),
        2,
    );
    assert!(m.contains("too far apart"), "{m}");
    let m = message_at(
        &node(
            "Shape3D(geometry: TriangleArray(coordinates: [(0, 0, 0), (1, 0, 0), (0, 1, 0)], texture_coordinates: [(0, 0), (3e38, 0), (0, 1)]))",
        ),
        2,
    );
    assert!(
        m.contains("setTextureCoordinates: value 1") && m.contains("16777216"),
        "{m}"
    );
    let m = message_at(
        &node(
            "Box(appearance: (texture_attributes: (texture_mode: MODULATE,\n  transform: [Scale(1e300)])))",
        ),
        2,
    );
    assert!(m.contains("setTextureTransform: the entry 1e300"), "{m}");
}

#[test]
fn invert_after_look_at_places_the_view_platform_at_the_eye() {
    // Java's idiom: t.lookAt(eye, center, up); t.invert(); vpTransform.setTransform(t).
    let text = "Scene(\n  view: (view_platform_transform: [LookAt(eye: (1, 2, 5), center: (1, 2, 0), up: (0, 1, 0)), Invert]),\n  branch_graphs: [])";
    let scene = parse(text, Path::new("t.ron"), Path::new(".")).unwrap();
    let t = scene
        .universe
        .get_viewing_platform()
        .get_view_platform_transform()
        .get_transform()
        .unwrap();
    // Looking down −z from (1, 2, 5): the platform is that translation and no rotation.
    let expected = glam::DMat4::from_translation(glam::DVec3::new(1.0, 2.0, 5.0));
    assert!(t.matrix().abs_diff_eq(expected, 1e-12), "{:?}", t.matrix());
    // A step list with no inverse is refused, naming the step.
    let m = message_at(
        "Scene(\n  view: (view_platform_transform: [Scale(0), Invert]),\n  branch_graphs: [])",
        2,
    );
    assert!(m.contains("Invert") && m.contains("no inverse"), "{m}");
}
