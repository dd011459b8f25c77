//! The primitives and NormalGenerator against the OBJ dumps of real Java 3D 1.5.2.
//!
//! The oracle lives in `shared/java3d-oracle/out` beside the repository (override with
//! `J3D_ORACLE_OUT`). Every scene sidecar (`*.json`) says which primitive, with which
//! parameters, each mesh dump (`meshes/*.obj`) belongs to; each dump has one `v`/`vn`/`vt`
//! line per GeometryArray vertex in array order and its faces in the order OpenGL receives
//! them. The tests rebuild every primitive and compare vertex by vertex and face by face.
//! Without the oracle directory they print a note and pass.

use j3d_core::{GeometryArray, GeometryKind, Shape3D};
use j3d_utils::geometry::{
    Box as J3dBox, Cone, Cylinder, GeometryInfo, NormalGenerator, Primitive, Sphere,
};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Largest accepted difference between a dumped value and ours.
const TOLERANCE: f64 = 1e-6;

fn oracle_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("J3D_ORACLE_OUT")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/java3d-oracle/out")
        });
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "note: no Java 3D oracle at {}; skipping the comparison",
            dir.display()
        );
        None
    }
}

/// A parsed OBJ dump.
#[derive(Debug, Default)]
struct Obj {
    v: Vec<[f64; 3]>,
    vn: Vec<[f64; 3]>,
    vt: Vec<[f64; 2]>,
    /// Faces as 0-based vertex indices.
    faces: Vec<Vec<usize>>,
}

fn parse_obj(path: &Path) -> Obj {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut obj = Obj::default();
    for line in text.lines() {
        let mut parts = line.split_whitespace();
        let tag = parts.next();
        let nums = |parts: std::str::SplitWhitespace| -> Vec<f64> {
            parts
                .map(|p| {
                    p.parse::<f64>()
                        .unwrap_or_else(|e| panic!("{}: {line}: {e}", path.display()))
                })
                .collect()
        };
        match tag {
            Some("v") => {
                let n = nums(parts);
                obj.v.push([n[0], n[1], n[2]]);
            }
            Some("vn") => {
                let n = nums(parts);
                obj.vn.push([n[0], n[1], n[2]]);
            }
            Some("vt") => {
                let n = nums(parts);
                obj.vt.push([n[0], n[1]]);
            }
            Some("f") => obj.faces.push(
                parts
                    .map(|p| {
                        let first = p.split('/').next().unwrap_or(p);
                        first
                            .parse::<usize>()
                            .unwrap_or_else(|e| panic!("{}: {line}: {e}", path.display()))
                            - 1
                    })
                    .collect(),
            ),
            _ => {}
        }
    }
    obj
}

/// The largest differences found, per attribute.
#[derive(Debug, Default, Clone, Copy)]
struct MaxError {
    position: f64,
    normal: f64,
    texcoord: f64,
}

impl MaxError {
    fn merge(&mut self, o: MaxError) {
        self.position = self.position.max(o.position);
        self.normal = self.normal.max(o.normal);
        self.texcoord = self.texcoord.max(o.texcoord);
    }
}

fn max_diff<const N: usize>(what: &str, ours: &[[f64; N]], dump: &[[f64; N]]) -> f64 {
    assert_eq!(
        ours.len(),
        dump.len(),
        "{what}: {} values, the dump has {}",
        ours.len(),
        dump.len()
    );
    let mut worst = 0.0f64;
    for (i, (a, b)) in ours.iter().zip(dump).enumerate() {
        let d = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(
            d <= TOLERANCE,
            "{what}: vertex {i} is {a:?}, Java 3D has {b:?}"
        );
        worst = worst.max(d);
    }
    worst
}

/// Compares one geometry array with its dump: vertex count, every position, normal and
/// texture coordinate in array order, and the GL-order faces.
fn compare(what: &str, g: &GeometryArray, obj: &Obj) -> MaxError {
    let raw = g.raw();
    let pos: Vec<[f64; 3]> = raw.coords.iter().map(|p| p.as_dvec3().to_array()).collect();
    let nrm: Vec<[f64; 3]> = raw
        .normals
        .iter()
        .map(|n| n.as_dvec3().to_array())
        .collect();
    let tex: Vec<[f64; 2]> = raw
        .texcoords
        .iter()
        .map(|t| t.as_dvec2().to_array())
        .collect();
    let err = MaxError {
        position: max_diff(&format!("{what} v"), &pos, &obj.v),
        normal: max_diff(&format!("{what} vn"), &nrm, &obj.vn),
        texcoord: max_diff(&format!("{what} vt"), &tex, &obj.vt),
    };
    let faces: Vec<Vec<usize>> = g
        .to_mesh()
        .triangles
        .iter()
        .map(|t| t.iter().map(|&i| i as usize).collect())
        .collect();
    assert_eq!(faces, obj.faces, "{what}: faces differ");
    err
}

/// The class, strip counts and format bits a sidecar states for a geometry.
fn check_sidecar(what: &str, g: &GeometryArray, desc: &Value) {
    let counts = || -> Vec<usize> {
        desc["stripVertexCounts"]
            .as_array()
            .map(|a| {
                a.iter()
                    .filter_map(Value::as_u64)
                    .map(|c| c as usize)
                    .collect()
            })
            .unwrap_or_default()
    };
    let expected = match desc["class"].as_str() {
        Some("TriangleStripArray") => GeometryKind::TriangleStrips(counts()),
        Some("TriangleFanArray") => GeometryKind::TriangleFans(counts()),
        Some("TriangleArray") => GeometryKind::Triangles,
        Some("QuadArray") => GeometryKind::Quads,
        other => panic!("{what}: unexpected class {other:?}"),
    };
    assert_eq!(g.kind(), expected, "{what}: geometry class");
    assert_eq!(
        i64::from(g.vertex_format()),
        desc["vertexFormat"].as_i64().unwrap_or(-1),
        "{what}: vertex format"
    );
    assert_eq!(
        g.vertex_count() as u64,
        desc["vertexCount"].as_u64().unwrap_or(0),
        "{what}: vertex count"
    );
}

fn flags_of(prim: &Value) -> i32 {
    let names = prim["primflags"].as_array().cloned().unwrap_or_default();
    names
        .iter()
        .map(|n| match n.as_str() {
            Some("GENERATE_NORMALS") => Primitive::GENERATE_NORMALS,
            Some("GENERATE_TEXTURE_COORDS") => Primitive::GENERATE_TEXTURE_COORDS,
            Some("GENERATE_NORMALS_INWARD") => Primitive::GENERATE_NORMALS_INWARD,
            Some("GENERATE_TEXTURE_COORDS_Y_UP") => Primitive::GENERATE_TEXTURE_COORDS_Y_UP,
            Some("GEOMETRY_NOT_SHARED") => Primitive::GEOMETRY_NOT_SHARED,
            Some("ENABLE_GEOMETRY_PICKING") => Primitive::ENABLE_GEOMETRY_PICKING,
            Some("ENABLE_APPEARANCE_MODIFY") => Primitive::ENABLE_APPEARANCE_MODIFY,
            other => panic!("unknown primitive flag {other:?}"),
        })
        .fold(0, |a, b| a | b)
}

fn f32_of(v: &Value, key: &str) -> f32 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("primitive without {key}: {v}")) as f32
}

fn i32_of(v: &Value, key: &str) -> i32 {
    v[key]
        .as_i64()
        .unwrap_or_else(|| panic!("primitive without {key}: {v}")) as i32
}

/// Builds the primitive a sidecar describes and returns its parts.
fn build(prim: &Value) -> (String, Vec<Shape3D>) {
    let flags = flags_of(prim);
    let kind = prim["kind"]
        .as_str()
        .unwrap_or_default()
        .rsplit('.')
        .next()
        .unwrap_or_default()
        .to_string();
    let p = match kind.as_str() {
        "Sphere" => Sphere::with_divisions(
            f32_of(prim, "radius"),
            flags,
            i32_of(prim, "divisions_actual"),
            None,
        )
        .map(|s| s.primitive().clone()),
        "Box" => J3dBox::with_flags(
            f32_of(prim, "xdim"),
            f32_of(prim, "ydim"),
            f32_of(prim, "zdim"),
            flags,
            None,
        )
        .map(|b| b.primitive().clone()),
        "Cylinder" => Cylinder::with_divisions(
            f32_of(prim, "radius"),
            f32_of(prim, "height"),
            flags,
            i32_of(prim, "xdivisions"),
            i32_of(prim, "ydivisions"),
            None,
        )
        .map(|c| c.primitive().clone()),
        "Cone" => Cone::with_divisions(
            f32_of(prim, "radius"),
            f32_of(prim, "height"),
            flags,
            i32_of(prim, "xdivisions"),
            i32_of(prim, "ydivisions"),
            None,
        )
        .map(|c| c.primitive().clone()),
        other => panic!("unknown primitive {other}"),
    };
    let p = p.unwrap_or_else(|e| panic!("building {prim}: {e}"));
    let parts = (0..p.num_parts()).filter_map(|i| p.get_shape(i)).collect();
    (kind, parts)
}

/// One mesh dump that belongs to a primitive part.
struct Case {
    mesh: PathBuf,
    what: String,
    geometry: GeometryArray,
    desc: Value,
}

/// Walks a sidecar for primitives and pairs each of their parts' geometries with its dump.
fn collect(value: &Value, dir: &Path, out: &mut BTreeMap<PathBuf, Case>) {
    match value {
        Value::Object(map) => {
            if let Some(prim) = map.get("primitive") {
                let (kind, parts) = build(prim);
                let shapes = map
                    .get("children")
                    .and_then(Value::as_array)
                    .cloned()
                    .unwrap_or_default();
                assert_eq!(shapes.len(), parts.len(), "{kind} {prim}: part count");
                for (part, (shape, ours)) in shapes.iter().zip(&parts).enumerate() {
                    let geoms = shape["geometry"].as_array().cloned().unwrap_or_default();
                    let our_geoms = ours.geometries_unchecked();
                    assert_eq!(
                        geoms.len(),
                        our_geoms.len(),
                        "{kind} part {part}: geometry count"
                    );
                    for (desc, g) in geoms.into_iter().zip(our_geoms) {
                        let Some(file) = desc["meshFile"].as_str() else {
                            continue;
                        };
                        let mesh = dir.join(file);
                        let what = format!("{} ({kind} part {part})", mesh.display());
                        out.entry(mesh.clone()).or_insert(Case {
                            mesh,
                            what,
                            geometry: g,
                            desc,
                        });
                    }
                }
            }
            map.values().for_each(|v| collect(v, dir, out));
        }
        Value::Array(items) => items.iter().for_each(|v| collect(v, dir, out)),
        _ => {}
    }
}

fn sidecars(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for d in [dir.to_path_buf(), dir.join("lectures")] {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        files.extend(
            entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "json")),
        );
    }
    files.sort();
    files
}

#[test]
fn every_primitive_mesh_matches_java3d() {
    let Some(dir) = oracle_dir() else { return };
    let mut cases = BTreeMap::new();
    for file in sidecars(&dir) {
        let text =
            std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let json: Value =
            serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        collect(&json, file.parent().unwrap_or(&dir), &mut cases);
    }
    let mut per_kind: BTreeMap<String, (usize, MaxError)> = BTreeMap::new();
    for case in cases.values() {
        check_sidecar(&case.what, &case.geometry, &case.desc);
        let err = compare(&case.what, &case.geometry, &parse_obj(&case.mesh));
        let kind = case
            .what
            .rsplit('(')
            .next()
            .unwrap_or_default()
            .split(' ')
            .next()
            .unwrap_or_default()
            .to_string();
        let entry = per_kind.entry(kind).or_default();
        entry.0 += 1;
        entry.1.merge(err);
    }
    for (kind, (n, e)) in &per_kind {
        eprintln!(
            "{kind}: {n} dumps match; max |Δ| position {:.2e}, normal {:.2e}, texcoord {:.2e}",
            e.position, e.normal, e.texcoord
        );
    }
    // The dumps the task names must be among those compared.
    let required = [
        "meshes/DirectionalDiffuse__shape0.obj",
        "meshes/FlatVsGouraud__shape0.obj",
        "meshes/Blended__shape0.obj",
        "meshes/Textured__shape5.obj",
        "lectures/meshes/ShadingExample__shape0.obj",
        "lectures/meshes/ShadingExample__shape4.obj",
        "lectures/meshes/TesselationResolution__shape0.obj",
        "lectures/meshes/TesselationResolution__shape3.obj",
        "lectures/meshes/StaticSceneExample__shape19.obj",
        "lectures/meshes/StaticSceneExample__shape22.obj",
        "lectures/meshes/StaticSceneExample__shape23.obj",
    ];
    for r in required {
        let path = dir.join(r);
        if path.exists() {
            assert!(cases.keys().any(|k| k.ends_with(r)), "{r} was not compared");
        }
    }
    assert!(
        per_kind.contains_key("Sphere") && per_kind.contains_key("Box"),
        "no primitive dumps found in {}",
        dir.display()
    );
}

/// GeomArrayExample's tetrahedron: GeometryInfo(TRIANGLE_ARRAY) with indexed coordinates.
fn tetrahedron(crease: Option<f64>) -> GeometryArray {
    let pts = [
        glam::Vec3::new(0.5, 0.0, 0.0),
        glam::Vec3::new(-0.5, 0.0, 0.0),
        glam::Vec3::new(0.0, 0.0, -0.6),
        glam::Vec3::new(0.0, 0.7, 0.0),
    ];
    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY).expect("a valid primitive");
    gi.set_coordinates(&pts);
    gi.set_coordinate_indices(&[0, 3, 1, 0, 2, 3, 0, 1, 2, 1, 3, 2])
        .expect("valid indices");
    let mut ng = NormalGenerator::new();
    if let Some(c) = crease {
        ng.set_crease_angle(c);
    }
    ng.generate_normals(&mut gi).expect("normals");
    gi.get_geometry_array().expect("a geometry array")
}

#[test]
fn geom_array_example_normals_match_java3d() {
    let Some(dir) = oracle_dir() else { return };
    for (scene, crease) in [
        ("GeomArrayExample", None),
        ("NormalsForGeomArrays", Some(std::f64::consts::PI)),
    ] {
        let mesh = dir.join(format!("lectures/meshes/{scene}__shape0.obj"));
        if !mesh.exists() {
            eprintln!("note: {} missing", mesh.display());
            continue;
        }
        let g = tetrahedron(crease);
        assert_eq!(g.kind(), GeometryKind::Triangles);
        let e = compare(scene, &g, &parse_obj(&mesh));
        eprintln!(
            "{scene}: matches; max |Δ| position {:.2e}, normal {:.2e}",
            e.position, e.normal
        );
    }
}
