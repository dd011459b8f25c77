//! SharedGroups, Links and ObjectFile models in scene files.

use super::*;
use j3d_core::traverse::{Children, walk_roots};
use j3d_core::{NodeRef, Transform3D};
use std::path::PathBuf;

fn scene_of(text: &str, dir: &Path) -> Scene {
    parse(text, Path::new("t.ron"), dir).unwrap_or_else(|e| panic!("{e}"))
}

fn error_of(text: &str) -> SceneError {
    match parse(text, Path::new("t.ron"), Path::new(".")) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    }
}

/// Every Shape3D instance the drawing walk meets: its name and where its origin lands.
fn shape_instances(scene: &Scene) -> Vec<(Option<String>, [f64; 3])> {
    let mut out = Vec::new();
    let report = walk_roots(
        &scene.universe.get_locale().roots(),
        Children::Shown,
        &mut |v| {
            if let NodeRef::Shape3D(s) = v.node().as_ref_kind() {
                let m: &Transform3D = v.local_to_vworld;
                let o = m.matrix().transform_point3(glam::DVec3::ZERO);
                out.push((s.get_name(), [o.x, o.y, o.z]));
            }
            true
        },
    );
    assert!(report.warnings().is_empty(), "{:?}", report.warnings());
    out
}

const TWO_BALLS: &str = r#"Scene(
    shared_groups: [
        SharedGroup(name: "pair", children: [
            TransformGroup(transform: [Translation(0.0, 1.0, 0.0)], children: [Link(shared_group: "ball")]),
            TransformGroup(transform: [Translation(0.0, -1.0, 0.0)], children: [Link(shared_group: "ball")]),
        ]),
        SharedGroup(name: "ball", children: [
            Shape3D(name: "dot", geometry: PointArray(coordinates: [(0.0, 0.0, 0.0)])),
        ]),
    ],
    branch_graphs: [
        BranchGroup(children: [
            TransformGroup(transform: [Translation(-2.0, 0.0, 0.0)], children: [Link(shared_group: "pair")]),
            TransformGroup(transform: [Translation(2.0, 0.0, 0.0)], children: [Link(name: "right", shared_group: "pair")]),
        ]),
    ],
)"#;

#[test]
fn links_instance_their_shared_group_wherever_they_stand() {
    let scene = scene_of(TWO_BALLS, Path::new("."));
    let mut at = shape_instances(&scene);
    at.sort_by(|a, b| a.1.partial_cmp(&b.1).unwrap());
    let dot = Some("dot".to_string());
    assert_eq!(
        at,
        vec![
            (dot.clone(), [-2.0, -1.0, 0.0]),
            (dot.clone(), [-2.0, 1.0, 0.0]),
            (dot.clone(), [2.0, -1.0, 0.0]),
            (dot, [2.0, 1.0, 0.0]),
        ]
    );
    // Both Links of the branch graph share one SharedGroup, named as the file names it.
    let mut links = Vec::new();
    walk_roots(
        &scene.universe.get_locale().roots(),
        Children::All,
        &mut |v| {
            if let NodeRef::Link(l) = v.node().as_ref_kind()
                && v.path.len() == 3
            {
                links.push((l.get_name(), l.get_shared_group().unwrap()));
            }
            true
        },
    );
    assert_eq!(links.len(), 2);
    assert_eq!(links[1].0.as_deref(), Some("right"));
    assert_eq!(links[0].1.object_id(), links[1].1.object_id());
    assert_eq!(links[0].1.get_name().as_deref(), Some("pair"));
}

#[test]
fn a_link_cycle_is_refused_at_the_link_that_closes_it() {
    let text = "Scene(\n  shared_groups: [\n    SharedGroup(name: \"a\", children: [Link(shared_group: \"b\")]),\n    SharedGroup(name: \"b\", children: [Group(children: [\n      Link(shared_group: \"a\")])]),\n  ],\n  branch_graphs: [BranchGroup(children: [Link(shared_group: \"a\")])],\n)";
    let e = error_of(text);
    assert_eq!((e.line, e.column), (5, 7), "{e}");
    assert_eq!(
        e.to_string(),
        "t.ron:5:7: shared_group: this Link makes a cycle: SharedGroup a → b → a (a SharedGroup may not reach itself through Links)"
    );
    // A SharedGroup linking itself, even when no branch graph links it.
    let e = error_of(
        "Scene(shared_groups: [SharedGroup(name: \"me\", children: [\n  Link(shared_group: \"me\")])], branch_graphs: [])",
    );
    assert_eq!((e.line, e.column), (2, 3), "{e}");
    assert!(e.to_string().contains("SharedGroup me → me"), "{e}");
}

#[test]
fn shared_group_names_are_checked() {
    let e = error_of(
        "Scene(shared_groups: [SharedGroup(name: \"a\")],\n  branch_graphs: [BranchGroup(children: [Link(shared_group: \"b\")])])",
    );
    assert_eq!(
        e.to_string(),
        "t.ron:2:42: shared_group: no SharedGroup is named \"b\" (the file's shared_groups: a)"
    );
    let e =
        error_of("Scene(branch_graphs: [BranchGroup(children: [\n  Link(shared_group: \"b\")])])");
    assert!(
        e.to_string()
            .ends_with("no SharedGroup is named \"b\": the file has no shared_groups"),
        "{e}"
    );
    let e = error_of(
        "Scene(shared_groups: [\n  SharedGroup(name: \"a\"),\n  SharedGroup(name: \"a\")], branch_graphs: [])",
    );
    assert_eq!(
        e.to_string(),
        "t.ron:3:3: name: a SharedGroup named \"a\" is already listed, at line 2"
    );
    let e = error_of("Scene(shared_groups: [SharedGroup(name: \"\")], branch_graphs: [])");
    assert!(
        e.to_string()
            .ends_with("a SharedGroup's name may not be empty"),
        "{e}"
    );
}

#[test]
fn a_mistake_in_a_shared_group_no_link_names_is_reported() {
    let e = error_of(
        "Scene(shared_groups: [SharedGroup(name: \"spare\", children: [\n  Sphere(radius: -1.0)])], branch_graphs: [])",
    );
    assert_eq!((e.line, e.column), (2, 3), "{e}");
    assert!(e.to_string().contains("radius"), "{e}");
}

/// The repository's OBJ model, relative to which a scene file names it.
fn models_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/models")
}

#[test]
fn an_object_file_loads_its_model_with_the_flags() {
    let scene = scene_of(
        r#"Scene(branch_graphs: [BranchGroup(children: [
            ObjectFile(name: "ship", file: "ship.obj", flags: [RESIZE, TRIANGULATE], crease_angle: 0.5),
        ])])"#,
        &models_dir(),
    );
    // One Shape3D per OBJ group, the model scaled into [-1, 1]³ (RESIZE) around the origin.
    assert_eq!(shape_instances(&scene).len(), 4);
    let bounds = j3d_render::Snapshot::take(
        scene.universe.get_locale(),
        scene.universe.get_viewer().get_view(),
        8,
        8,
    )
    .shapes
    .iter()
    .map(|s| s.vworld_bounds)
    .reduce(|mut a, b| {
        a.combine(&b);
        a
    })
    .unwrap();
    let extent = bounds.upper - bounds.lower;
    assert!((extent.max_element() - 2.0).abs() < 1e-5, "{bounds:?}");
    // The model's scene group carries the node's name, with the four parts below it.
    let mut parts_under_ship = 0;
    walk_roots(
        &scene.universe.get_locale().roots(),
        Children::All,
        &mut |v| {
            let named_ship = |n: &j3d_core::Node| n.get_name().as_deref() == Some("ship");
            if matches!(v.node().as_ref_kind(), NodeRef::Shape3D(_))
                && v.path.iter().any(named_ship)
            {
                parts_under_ship += 1;
            }
            true
        },
    );
    assert_eq!(parts_under_ship, 4);
}

#[test]
fn object_file_mistakes_are_placed_at_the_node() {
    for (angle, says) in [
        ("NaN", "crease_angle: NaN is not an angle of 0 to π radians"),
        (
            "-0.1",
            "crease_angle: -0.1 is not an angle of 0 to π radians",
        ),
        ("3.5", "crease_angle: 3.5 is not an angle of 0 to π radians"),
    ] {
        let e = error_of(&format!(
            "Scene(branch_graphs: [BranchGroup(children: [\n  ObjectFile(file: \"ship.obj\", crease_angle: {angle})])])"
        ));
        assert_eq!(e.to_string(), format!("t.ron:2:3: {says}"));
    }
    let e = error_of(
        "Scene(branch_graphs: [BranchGroup(children: [\n  ObjectFile(file: \"no/such.obj\")])])",
    );
    assert_eq!((e.line, e.column), (2, 3), "{e}");
    assert!(e.to_string().contains("no/such.obj"), "{e}");
    let e = error_of("Scene(branch_graphs: [BranchGroup(children: [ObjectFile(file: \"\")])])");
    assert!(
        e.to_string().ends_with("file: the file name is empty"),
        "{e}"
    );
}
