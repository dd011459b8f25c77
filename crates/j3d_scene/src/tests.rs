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
fn a_view_error_is_placed_at_the_view() {
    let e = error_of("Scene(\n  view: (front_clip_distance: -1.0),\n  branch_graphs: [],\n)");
    assert_eq!((e.line, e.column), (2, 9), "{e}");
    assert!(matches!(e.kind, SceneErrorKind::Api(_)), "{e:?}");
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
