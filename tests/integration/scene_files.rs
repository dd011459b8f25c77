//! Scene files: every file under examples/scenes/ renders to its golden image, a file
//! builds exactly the graph the same API calls build, and mistakes are reported with their
//! line and column, never a panic.
//!
//! Regenerate the goldens on purpose only, and look at every image that changed:
//! `J3D_UPDATE_GOLDEN=1 cargo test --test scene_files`.

use crate::common::*;
use j3d::core::*;
use j3d::scene::{SceneError, parse};
use j3d::utils::geometry::{Primitive, Sphere};
use j3d::utils::universe::SimpleUniverse;
use std::path::Path;

/// The animation time every example is rendered at.
const TIME_MS: f64 = 500.0;

#[test]
fn every_example_scene_renders_to_its_golden() {
    let update = std::env::var_os("J3D_UPDATE_GOLDEN").is_some();
    let dir = root().join("examples/scenes");
    let goldens = root().join("tests/golden/scenes");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    files.sort();
    assert!(files.len() >= 4, "{files:?}");
    let mut changed = Vec::new();
    for file in &files {
        let scene = j3d::scene::load(file).unwrap_or_else(|e| panic!("{e}"));
        let (w, h) = scene.window;
        let ours = render(&scene.universe, w, h, TIME_MS);
        let name = file.file_stem().unwrap().to_string_lossy().into_owned();
        let golden = goldens.join(format!("{name}.png"));
        if update {
            std::fs::create_dir_all(&goldens).unwrap();
            ours.save(&golden).unwrap();
            continue;
        }
        let d = diff(&ours, &load(&golden));
        if d.max != 0 {
            save_for_inspection(&format!("scene_{name}"), &ours);
            changed.push(format!("{name}: max |d| = {} at {:?}", d.max, d.worst_at));
        }
    }
    assert!(changed.is_empty(), "changed: {changed:?}");
}

/// red_sphere.ron, written with the API.
fn red_sphere_by_hand() -> SimpleUniverse {
    let u = SimpleUniverse::new().unwrap();
    u.get_viewing_platform()
        .set_nominal_viewing_transform()
        .unwrap();
    let root = BranchGroup::new();
    let app = Appearance::new();
    app.set_material(
        Material::with_colors(
            Color3f::new(0.3, 0.05, 0.05),
            Color3f::ZERO,
            Color3f::new(0.8, 0.1, 0.1),
            Color3f::ONE,
            40.0,
        )
        .unwrap(),
    )
    .unwrap();
    let sphere = Sphere::with_divisions(0.6, Primitive::GENERATE_NORMALS, 48, Some(app)).unwrap();
    root.add_child(&sphere).unwrap();
    let everywhere: Bounds = BoundingSphere::new(Point3d::ZERO, f64::MAX).into();
    let light =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(1.0, -1.0, -1.0)).unwrap();
    light.set_influencing_bounds(everywhere.clone()).unwrap();
    root.add_child(&light).unwrap();
    let ambient = AmbientLight::with_color(Color3f::splat(0.3)).unwrap();
    ambient.set_influencing_bounds(everywhere.clone()).unwrap();
    root.add_child(&ambient).unwrap();
    let bg = Background::with_color(Color3f::new(0.15, 0.15, 0.2)).unwrap();
    bg.set_application_bounds(everywhere).unwrap();
    root.add_child(&bg).unwrap();
    u.add_branch_graph(&root).unwrap();
    u
}

#[test]
fn a_scene_file_builds_what_the_same_api_calls_build() {
    let file = j3d::scene::load(&root().join("examples/scenes/red_sphere.ron")).unwrap();
    assert_eq!(file.window, (500, 500));
    assert_eq!(file.title, "A red sphere under a directional light");
    let a = render(&file.universe, 500, 500, 0.0);
    let b = render(&red_sphere_by_hand(), 500, 500, 0.0);
    assert!(a == b, "the file and the API calls differ");
}

#[test]
fn texture_modes_and_background_scale_mode_reach_the_nodes() {
    let file = j3d::scene::load(&root().join("examples/scenes/textured.ron")).unwrap();
    let mut filters = Vec::new();
    let mut scale_modes = Vec::new();
    let mut stack = file.universe.get_locale().roots();
    while let Some(n) = stack.pop() {
        match n.as_ref_kind() {
            NodeRef::Shape3D(s) => {
                if let Some(t) = s.appearance_unchecked().and_then(|a| a.values().texture) {
                    let v = t.values();
                    filters.push((v.min_filter, v.mag_filter, v.boundary_mode_s));
                }
            }
            NodeRef::Background(b) => scale_modes.push(b.values().image_scale_mode),
            _ => {}
        }
        stack.extend(n.children_unchecked());
    }
    assert_eq!(filters.len(), 6, "the Box's six faces share the appearance");
    for f in filters {
        assert_eq!(
            f,
            (
                Texture2D::BASE_LEVEL_LINEAR,
                Texture2D::BASE_LEVEL_LINEAR,
                Texture2D::WRAP
            )
        );
    }
    assert_eq!(scale_modes, vec![Background::SCALE_REPEAT]);
}

fn error_of(text: &str) -> SceneError {
    match parse(text, Path::new("test.ron"), Path::new(".")) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    }
}

const HEAD: &str = "Scene(\n    branch_graphs: [\n        BranchGroup(children: [\n";
const TAIL: &str = "        ]),\n    ],\n)\n";

/// A file whose fourth line is `node`.
fn with_node(node: &str) -> String {
    format!("{HEAD}            {node}\n{TAIL}")
}

#[test]
fn mistakes_are_reported_with_line_and_column() {
    // Syntax: a missing comma between two fields.
    let e = error_of(&with_node("Sphere(radius: 0.5 divisions: 8),"));
    assert_eq!((e.line, e.column), (4, 32), "{e}");
    // A misspelt field names itself and the fields there are.
    let e = error_of(&with_node("Sphere(radus: 0.5),"));
    assert_eq!(e.line, 4, "{e}");
    assert!(e.kind.to_string().contains("radus"), "{e}");
    assert!(e.kind.to_string().contains("radius"), "{e}");
    // An unknown node.
    let e = error_of(&with_node("Teapot(size: 1.0),"));
    assert_eq!(e.line, 4, "{e}");
    assert!(e.kind.to_string().contains("Teapot"), "{e}");
    // A value the API refuses, at its node.
    let e = error_of(&with_node("Sphere(radius: -1.0),"));
    assert_eq!(e.line, 4, "{e}");
    assert!(e.kind.to_string().contains("radius"), "{e}");
    let e = error_of(&with_node(
        "PointLight(attenuation: (-1.0, 0.0, 0.0), influencing_bounds: Everywhere),",
    ));
    assert_eq!(e.line, 4, "{e}");
    assert!(e.kind.to_string().contains("negative"), "{e}");
    // A texture file that is not there names the file.
    let e = error_of(&with_node(
        "Box(appearance: (texture: (file: \"no/such/image.png\"))),",
    ));
    assert_eq!(e.line, 4, "{e}");
    assert!(e.kind.to_string().contains("no/such/image.png"), "{e}");
    // Lists that do not match the vertex count.
    let e = error_of(&with_node(
        "Shape3D(geometry: TriangleArray(coordinates: [(0,0,0), (1,0,0), (0,1,0)], normals: [(0,0,1)])),",
    ));
    assert_eq!(e.line, 4, "{e}");
    assert!(
        e.kind.to_string().contains("3 coordinates but 1 normals"),
        "{e}"
    );
    // A wrong type.
    let e = error_of(&with_node("Sphere(divisions: \"many\"),"));
    assert_eq!(e.line, 4, "{e}");
    // A branch graph must be a BranchGroup.
    let e = error_of("Scene(branch_graphs: [Group(children: [])])");
    assert!(e.kind.to_string().contains("BranchGroup"), "{e}");
    // Not finite.
    let e = error_of(&with_node(
        "TransformGroup(transform: [Translation(0.0, inf, 0.0)]),",
    ));
    assert_eq!(e.line, 4, "{e}");
    // The error says where: file:line:column.
    assert!(e.to_string().starts_with("test.ron:4:"), "{e}");
}

#[test]
fn shadow_mistakes_are_reported_at_their_light() {
    for (shadow, says) in [
        ("map_size: 1000", "power of two"),
        ("map_size: 0", "power of two"),
        ("map_size: 16384", "power of two"),
        ("constant_bias: -1.0", "negative"),
        ("slope_bias: inf", "finite"),
        ("filter: Pcf(4)", "odd"),
        ("filter: Poisson(0.0)", "radius"),
    ] {
        let e = error_of(&with_node(&format!(
            "DirectionalLight(influencing_bounds: Everywhere, shadow: ShadowAttributes({shadow})),"
        )));
        assert_eq!(e.line, 4, "{e}");
        assert!(e.kind.to_string().contains(says), "{shadow}: {e}");
    }
}

#[test]
fn texture_mistakes_are_reported() {
    let e = error_of(&with_node(
        "Sphere(appearance: (texture: (cube_faces: [\"a.png\", \"b.png\"]))),",
    ));
    assert!(e.kind.to_string().contains("six files"), "{e}");
    let e = error_of(&with_node(
        "Sphere(appearance: (texture: (boundary_mode_s: WRAP))),",
    ));
    assert!(
        e.kind.to_string().contains("either `file` or `cube_faces`"),
        "{e}"
    );
    let e = error_of(&with_node(
        "Sphere(appearance: (texture_attributes: (texture_mode: COMBINE, combine: (rgb_source: [COMBINE_TEXTURE_COLOR])))),",
    ));
    assert!(
        e.kind
            .to_string()
            .contains("rgb_source needs three entries, got 1"),
        "{e}"
    );
    let e = error_of(&with_node(
        "Sphere(appearance: (texture_attributes: (texture_mode: COMBINE, combine: (rgb_scale: 3)))),",
    ));
    assert!(e.kind.to_string().contains("3 is not 1, 2 or 4"), "{e}");
}

/// mirror_ball.ron: the cube map, the generation modes, COMBINE and the faces' modes arrive
/// at the nodes as the file says.
#[test]
fn cube_maps_generation_modes_and_combine_reach_the_nodes() {
    let file = j3d::scene::load(&root().join("examples/scenes/mirror_ball.ron")).unwrap();
    let mut seen = Vec::new();
    let mut stack = file.universe.get_locale().roots();
    while let Some(n) = stack.pop() {
        if let NodeRef::Shape3D(s) = n.as_ref_kind()
            && let Some(a) = s.appearance_unchecked().map(|a| a.values())
        {
            let t = a.texture.unwrap().values();
            assert_eq!(t.kind, TextureKind::CubeMap);
            assert_eq!((t.width, t.height), (64, 64));
            assert!(t.images.iter().all(|face| face[0].is_some()), "six faces");
            assert_eq!(t.boundary_mode_s, Texture::CLAMP_TO_EDGE);
            let g = a.tex_coord_generation.unwrap().values();
            assert_eq!(g.format, TexCoordGeneration::TEXTURE_COORDINATE_3);
            let ta = a.texture_attributes.unwrap().values();
            seen.push((g.mode, ta.mode, ta.combine.rgb_source));
        }
        stack.extend(n.children_unchecked());
    }
    seen.sort();
    seen.dedup();
    use TextureAttributes as T;
    let default_sources = [
        T::COMBINE_TEXTURE_COLOR,
        T::COMBINE_PREVIOUS_TEXTURE_UNIT_STATE,
        T::COMBINE_CONSTANT_COLOR,
    ];
    assert_eq!(
        seen,
        vec![
            (
                TexCoordGeneration::OBJECT_LINEAR,
                T::REPLACE,
                default_sources
            ),
            (
                TexCoordGeneration::NORMAL_MAP,
                T::COMBINE,
                [
                    T::COMBINE_TEXTURE_COLOR,
                    T::COMBINE_CONSTANT_COLOR,
                    T::COMBINE_CONSTANT_COLOR
                ]
            ),
            (
                TexCoordGeneration::REFLECTION_MAP,
                T::REPLACE,
                default_sources
            ),
        ]
    );
}

#[test]
fn a_missing_file_is_an_error() {
    let e = j3d::scene::load(Path::new("no/such/scene.ron"))
        .err()
        .unwrap();
    assert!(e.to_string().contains("no/such/scene.ron"), "{e}");
}
