//! The OBJ loader on the project's own ship model, and its errors.

use j3d_core::*;
use j3d_utils::loaders::objectfile::ObjectFile;
use std::path::PathBuf;

fn ship() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/models/ship.obj")
}

#[test]
fn groups_become_named_shapes_in_file_order() {
    let scene = ObjectFile::new(0).load(ship()).unwrap();
    let names: Vec<&str> = scene
        .get_named_objects()
        .iter()
        .map(|(n, _)| n.as_str())
        .collect();
    assert_eq!(names, ["schiffsrumpf", "flugdeck", "bruecke", "antenne"]);
    assert_eq!(scene.get_scene_group().num_children().unwrap(), 4);
    // Each part is a box: 6 quads, fan-split into 12 triangles.
    for (_, s) in scene.get_named_objects() {
        assert_eq!(
            s.get_geometry().unwrap().unwrap().to_mesh().triangles.len(),
            12
        );
    }
}

#[test]
fn resize_fits_the_model_into_the_unit_cube() {
    let scene = ObjectFile::new(ObjectFile::RESIZE).load(ship()).unwrap();
    let mut b = BoundingBox::empty();
    for (_, s) in scene.get_named_objects() {
        b.combine(&s.local_bounds());
    }
    // The ship spans x −1.9 … 2.0: centred and divided by half of that largest extent.
    assert!(
        (b.upper.x - 1.0).abs() < 1e-6 && (b.lower.x + 1.0).abs() < 1e-6,
        "{b:?}"
    );
    assert!(b.upper.y <= 1.0 && b.lower.y >= -1.0 && b.upper.z <= 1.0 && b.lower.z >= -1.0);
}

#[test]
fn materials_come_from_the_mtl_file() {
    let scene = ObjectFile::new(0).load(ship()).unwrap();
    let hull = scene.named_object("schiffsrumpf").unwrap();
    let m = hull
        .get_appearance()
        .unwrap()
        .unwrap()
        .get_material()
        .unwrap()
        .unwrap()
        .values();
    assert_eq!(m.diffuse, Color3f::new(0.45, 0.45, 0.5));
    assert_eq!(m.shininess, 40.0);
}

/// A UTF-8 byte order mark before the first line is skipped: the vertex on that line
/// counts (tobj read `\u{FEFF}v` as an unknown statement and the face lost its corner).
#[test]
fn a_byte_order_mark_is_skipped() {
    let obj = "\u{FEFF}v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let scene = ObjectFile::new(0).load_str(obj, "", "bom.obj").unwrap();
    let (_, shape) = &scene.get_named_objects()[0];
    let g = shape.get_geometry().unwrap().unwrap();
    assert_eq!(g.vertex_count(), 3);
}

/// A colour with two numbers made tobj 4.0.5 panic (found by fuzzing): the MTL file is
/// refused as tobj refuses other malformed ones, and the model keeps the default material,
/// as with a missing MTL file.
#[test]
fn a_short_colour_in_the_mtl_file_leaves_the_default_material() {
    let obj = "mtllib m.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let diffuse = |scene: &j3d_utils::loaders::Scene| {
        let (_, shape) = &scene.get_named_objects()[0];
        let app = shape.get_appearance().unwrap().unwrap();
        app.get_material().unwrap().unwrap().values().diffuse
    };
    let default = diffuse(&ObjectFile::new(0).load_str(obj, "", "none.obj").unwrap());
    let red = diffuse(
        &ObjectFile::new(0)
            .load_str(obj, "newmtl red\nKd 1 0 0\n", "r.obj")
            .unwrap(),
    );
    assert_eq!(red, Color3f::new(1.0, 0.0, 0.0));
    for mtl in [
        "newmtl red\nKd 0.15 0.0\n",
        "newmtl red\nKa\n",
        "newmtl red\nKs 1\n",
    ] {
        let scene = ObjectFile::new(0).load_str(obj, mtl, "short.obj").unwrap();
        assert_eq!(diffuse(&scene), default, "{mtl:?}");
    }
}

#[test]
fn boxes_get_facet_normals_at_the_default_crease_angle() {
    // 90° edges are sharper than Java 3D's real default crease angle of 1 rad, so every
    // normal of the (axis-aligned) deck is a face normal: one of the axes.
    let scene = ObjectFile::new(0).load(ship()).unwrap();
    let deck = scene
        .named_object("flugdeck")
        .unwrap()
        .get_geometry()
        .unwrap()
        .unwrap()
        .to_mesh();
    for n in &deck.normals {
        assert!((n.abs().max_element() - 1.0).abs() < 1e-6, "{n:?}");
    }
}

#[test]
fn a_missing_file_is_an_error_that_names_it() {
    let e = ObjectFile::new(0).load("/no/such/model.obj").err().unwrap();
    assert!(
        matches!(&e, J3dError::FileLoad(m) if m.contains("/no/such/model.obj")),
        "{e}"
    );
}

#[test]
fn a_malformed_file_is_an_error_not_a_panic() {
    let e = ObjectFile::new(0)
        .load_str("v 0 0 0\nv 1 0 0\nf 1 2 9\n", "", "broken.obj")
        .err()
        .unwrap();
    assert!(e.to_string().contains("broken.obj"), "{e}");
    let e = ObjectFile::new(0)
        .load_str("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "", "nan.obj")
        .err();
    assert!(e.is_some(), "a NaN vertex is refused");
}

#[test]
fn a_concave_face_is_split_into_triangles_inside_it() {
    // An L-shaped hexagon, one face: a fan from its first corner would cover the notch.
    let obj = "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n";
    let scene = ObjectFile::new(0).load_str(obj, "", "l.obj").unwrap();
    let mesh = scene
        .named_object("default")
        .unwrap()
        .get_geometry()
        .unwrap()
        .unwrap()
        .to_mesh();
    assert_eq!(mesh.triangles.len(), 4);
    let area: f32 = mesh
        .triangles
        .iter()
        .map(|t| {
            let p = t.map(|i| mesh.positions[i as usize]);
            (p[1] - p[0]).cross(p[2] - p[0]).z * 0.5
        })
        .sum();
    assert!(
        (area - 3.0).abs() < 1e-5,
        "every triangle inside, none twice: {area}"
    );
}

fn triangles(scene: &j3d_utils::loaders::Scene) -> Vec<usize> {
    scene
        .get_named_objects()
        .iter()
        .map(|(_, s)| s.get_geometry().unwrap().unwrap().to_mesh().triangles.len())
        .collect()
}

#[test]
fn a_face_cycling_over_the_same_corners_is_one_triangle_at_once() {
    // 20 000 corners over the same three vertices: ear clipping took cubic time (20 s at
    // 4 000); the repeats are dropped, and so are corners at the same position.
    let cycle = " 1 2 3".repeat(20_000 / 3);
    let obj = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nf{cycle} 4\n");
    let scene = ObjectFile::new(0).load_str(&obj, "", "cycle.obj").unwrap();
    assert_eq!(triangles(&scene), [1]);
}

/// Collinear corners cost no more than others: 20 000 corners on a line and one apex are cut
/// into the 19 999 triangles of the fan from the apex, and a face whose corners all lie on
/// the line (no area) is fanned from its first corner, as `triangulate` documents, in linear
/// work.
#[test]
fn collinear_corners_are_cut_in_linear_work() {
    let n = 20_000;
    let on_line: String = (0..n)
        .map(|i| format!("v {} 0 0\n", i as f32 / n as f32))
        .collect();
    let corners: String = (1..=n).map(|i| format!(" {i}")).collect();
    let with_apex = format!("{on_line}v 0.5 1 0\nf{corners} {}\n", n + 1);
    let scene = ObjectFile::new(0)
        .load_str(&with_apex, "", "apex.obj")
        .unwrap();
    assert_eq!(triangles(&scene), [n - 1]);
    let flat = format!("{on_line}f{corners}\n");
    let scene = ObjectFile::new(0).load_str(&flat, "", "flat.obj").unwrap();
    assert_eq!(triangles(&scene), [n - 2]);
}

#[test]
fn a_group_without_faces_is_skipped() {
    // A trailing `g`, `usemtl` or `o` line opened an empty group, and the whole load failed
    // with "TriangleArray: vertexCount 0".
    for tail in ["g empty\n", "usemtl red\n", "o nothing\n"] {
        let obj = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\ng tri\nf 1 2 3\n{tail}");
        let scene = ObjectFile::new(0).load_str(&obj, "", "t.obj").unwrap();
        assert_eq!(triangles(&scene), [1], "{tail}");
        assert_eq!(scene.get_named_objects()[0].0, "tri");
    }
}

#[test]
fn a_face_of_fewer_than_three_corners_is_reported_with_its_line() {
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\ng short\nf 1 2\n";
    let e = ObjectFile::new(0)
        .load_str(obj, "", "short.obj")
        .err()
        .unwrap();
    assert_eq!(
        e.to_string(),
        "cannot load short.obj: 5: a face needs at least 3 corners, this one has 2"
    );
}

#[test]
fn errors_name_the_line() {
    // Not UTF-8 on line 3.
    let mut bytes = b"v 0 0 0\nv 1 0 0\nv 0 \xff 0\nf 1 2 3\n".to_vec();
    bytes.push(b'\n');
    let dir = std::env::temp_dir().join(format!("j3d-obj-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("latin1.obj");
    std::fs::write(&p, &bytes).unwrap();
    let e = ObjectFile::new(0).load(&p).err().unwrap().to_string();
    assert!(
        e.ends_with("latin1.obj: 3: not UTF-8 text (byte 20)"),
        "{e}"
    );
    // A vertex that is not a number, on line 2.
    let e = ObjectFile::new(0)
        .load_str("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "", "bad.obj")
        .err()
        .unwrap()
        .to_string();
    assert!(e.starts_with("cannot load bad.obj: 2: "), "{e}");
    // A face past the vertices, on line 3.
    let e = ObjectFile::new(0)
        .load_str("v 0 0 0\nv 1 0 0\nf 1 2 9\n", "", "broken.obj")
        .err()
        .unwrap()
        .to_string();
    assert!(e.starts_with("cannot load broken.obj: 3: "), "{e}");
}

#[test]
fn resize_copes_with_vertices_at_the_edge_of_float() {
    // The extent 6e38 overflowed a float: scale 0, the model collapsed to a point.
    let obj = "v -3e38 -3e38 0\nv 3e38 -3e38 0\nv 0 3e38 0\nf 1 2 3\n";
    let scene = ObjectFile::new(ObjectFile::RESIZE)
        .load_str(obj, "", "huge.obj")
        .unwrap();
    let mesh = scene.get_named_objects()[0]
        .1
        .get_geometry()
        .unwrap()
        .unwrap()
        .to_mesh();
    let xs: Vec<f32> = mesh.positions.iter().map(|p| p.x).collect();
    let ys: Vec<f32> = mesh.positions.iter().map(|p| p.y).collect();
    assert_eq!(xs, [-1.0, 1.0, 0.0]);
    assert_eq!(ys, [-1.0, -1.0, 1.0]);
}
