//! Fidelity against real Java 3D 1.5.2: every reference scene this toolkit's features cover,
//! rebuilt with the toolkit's API from the numbers in the oracle's JSON sidecars
//! (shared/java3d-oracle/out/*.json, lectures/*.json) and compared with the Java 3D picture
//! in tests/fixtures/java3d/. The bar: at most 0.2 % of the pixels may differ by more than
//! two levels; the worst difference of every scene is printed (`cargo test -- --nocapture`).

use crate::common::*;
use j3d::prelude::*;
use std::f32::consts::PI;

fn fixture(name: &str) -> image::RgbImage {
    load(
        &root()
            .join("tests/fixtures/java3d")
            .join(format!("{name}.png")),
    )
}

fn bounds100() -> Bounds {
    BoundingSphere::new(Point3d::ZERO, 100.0).into()
}

fn material(a: [f32; 3], d: [f32; 3], s: [f32; 3], shininess: f32) -> Appearance {
    let ap = Appearance::new();
    ap.set_material(
        Material::with_colors(a.into(), Color3f::ZERO, d.into(), s.into(), shininess).unwrap(),
    )
    .unwrap();
    ap
}

fn ambient(c: f32) -> AmbientLight {
    let a = AmbientLight::with_color(Color3f::splat(c)).unwrap();
    a.set_influencing_bounds(bounds100()).unwrap();
    a
}

fn check(name: &str, root: &BranchGroup) {
    let ours = render(&universe(root), 256, 256, 0.0);
    assert_matches_java3d(name, &ours, &fixture(name));
}

fn sphere(r: f32, ap: Appearance) -> Sphere {
    Sphere::with_flags(r, Primitive::GENERATE_NORMALS, Some(ap)).unwrap()
}

fn point_light_scene(attenuation: Point3f) -> BranchGroup {
    let root = BranchGroup::new();
    root.add_child(&sphere(
        0.5,
        material([0.2; 3], [0.1, 0.1, 0.7], [1.0; 3], 64.0),
    ))
    .unwrap();
    let p =
        PointLight::with_position(Color3f::ONE, Point3f::new(1.0, 1.0, 2.0), attenuation).unwrap();
    p.set_influencing_bounds(bounds100()).unwrap();
    root.add_child(&p).unwrap();
    root.add_child(&ambient(0.2)).unwrap();
    root
}

#[test]
fn ambient_only() {
    let root = BranchGroup::new();
    root.add_child(&sphere(
        0.5,
        material([0.8, 0.2, 0.2], [0.0; 3], [0.0; 3], 1.0),
    ))
    .unwrap();
    root.add_child(&ambient(0.5)).unwrap();
    check("AmbientOnly", &root);
}

#[test]
fn directional_diffuse() {
    let root = BranchGroup::new();
    root.add_child(&sphere(0.5, material([0.0; 3], [0.8; 3], [0.0; 3], 1.0)))
        .unwrap();
    let l =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(-1.0, -1.0, -1.0)).unwrap();
    l.set_influencing_bounds(bounds100()).unwrap();
    root.add_child(&l).unwrap();
    check("DirectionalDiffuse", &root);
}

#[test]
fn point_specular() {
    check(
        "PointSpecular",
        &point_light_scene(Point3f::new(1.0, 0.0, 0.0)),
    );
}

#[test]
fn point_attenuation() {
    check(
        "PointAttenuation",
        &point_light_scene(Point3f::new(0.5, 0.5, 0.25)),
    );
}

/// Attenuation (0, 0, 0): 1/0 in OpenGL saturates the light; Java 3D draws the sphere white.
#[test]
fn zero_attenuation() {
    check("ZeroAttenuation", &point_light_scene(Point3f::ZERO));
}

#[test]
fn spot_light_scene() {
    // A 64×64 grid of quads over [-1, 1]² at z = 0, each (x0,y0),(x1,y0),(x1,y1),(x0,y1).
    let n = 64;
    let quads = QuadArray::new(
        4 * n * n,
        GeometryArray::COORDINATES | GeometryArray::NORMALS,
    )
    .unwrap();
    let at = |i: i32| -1.0 + 2.0 * i as f32 / n as f32;
    let mut coords = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (x0, x1, y0, y1) = (at(i), at(i + 1), at(j), at(j + 1));
            coords.extend([
                Point3f::new(x0, y0, 0.0),
                Point3f::new(x1, y0, 0.0),
                Point3f::new(x1, y1, 0.0),
                Point3f::new(x0, y1, 0.0),
            ]);
        }
    }
    quads.set_coordinates(0, &coords).unwrap();
    quads
        .set_normals(0, &vec![Vector3f::Z; coords.len()])
        .unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(
        Some(quads),
        Some(material([0.0; 3], [1.0; 3], [0.0; 3], 1.0)),
    ))
    .unwrap();
    let spot = SpotLight::with_cone(
        Color3f::ONE,
        Point3f::new(0.0, 0.0, 1.5),
        Point3f::new(1.0, 0.0, 0.0),
        Vector3f::new(0.0, 0.0, -1.0),
        PI / 8.0,
        20.0,
    )
    .unwrap();
    spot.set_influencing_bounds(bounds100()).unwrap();
    root.add_child(&spot).unwrap();
    check("SpotLightScene", &root);
}

#[test]
fn flat_vs_gouraud() {
    let root = BranchGroup::new();
    for (x, model) in [
        (-0.45, ColoringAttributes::SHADE_FLAT),
        (0.45, ColoringAttributes::SHADE_GOURAUD),
    ] {
        let ap = material([0.8; 3], [0.8; 3], [0.0; 3], 1.0);
        ap.set_coloring_attributes(ColoringAttributes::with_color(Color3f::ONE, model).unwrap())
            .unwrap();
        let tg = TransformGroup::with_transform(&Transform3D::translation(glam::DVec3::new(
            x, 0.0, 0.0,
        )))
        .unwrap();
        tg.add_child(
            &Sphere::with_divisions(0.35, Primitive::GENERATE_NORMALS, 10, Some(ap)).unwrap(),
        )
        .unwrap();
        root.add_child(&tg).unwrap();
    }
    let l =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(-1.0, -1.0, -1.0)).unwrap();
    l.set_influencing_bounds(bounds100()).unwrap();
    root.add_child(&l).unwrap();
    root.add_child(&ambient(0.15)).unwrap();
    check("FlatVsGouraud", &root);
}

#[test]
fn bounds_scoping() {
    let root = BranchGroup::new();
    for x in [-0.5, 0.5] {
        let tg = TransformGroup::with_transform(&Transform3D::translation(glam::DVec3::new(
            x, 0.0, 0.0,
        )))
        .unwrap();
        tg.add_child(&sphere(0.35, material([0.8; 3], [0.8; 3], [0.0; 3], 1.0)))
            .unwrap();
        root.add_child(&tg).unwrap();
    }
    let p = PointLight::with_position(
        Color3f::ONE,
        Point3f::new(0.0, 0.0, 2.0),
        Point3f::new(1.0, 0.0, 0.0),
    )
    .unwrap();
    p.set_influencing_bounds(Bounds::from(BoundingSphere::new(
        Point3d::new(-0.5, 0.0, 0.0),
        0.6,
    )))
    .unwrap();
    root.add_child(&p).unwrap();
    root.add_child(&ambient(0.2)).unwrap();
    check("BoundsScoping", &root);
}

#[test]
fn background_color() {
    let root = BranchGroup::new();
    let bg = Background::with_color(Color3f::new(0.2, 0.3, 0.5)).unwrap();
    bg.set_application_bounds(bounds100()).unwrap();
    root.add_child(&bg).unwrap();
    let ap = Appearance::new();
    ap.set_coloring_attributes(
        ColoringAttributes::with_color(
            Color3f::new(1.0, 0.85, 0.2),
            ColoringAttributes::SHADE_GOURAUD,
        )
        .unwrap(),
    )
    .unwrap();
    root.add_child(&sphere(0.5, ap)).unwrap();
    check("BackgroundColor", &root);
}

/// Two Backgrounds apply: red's bounds hold the viewer and reach past the activation sphere,
/// blue's lie wholly inside it but farther away. Java 3D prefers the bounds inside the sphere
/// (BoundingSphere.closestIntersection), so blue shows.
#[test]
fn background_selection_prefers_bounds_inside_the_activation_sphere() {
    let root = BranchGroup::new();
    for (color, centre, radius) in [
        ([0.8, 0.1, 0.1], glam::DVec3::ZERO, 100.0),
        ([0.1, 0.2, 0.8], glam::DVec3::new(10.0, 0.0, 0.0), 5.0),
    ] {
        let bg = Background::with_color(Color3f::from_array(color)).unwrap();
        bg.set_application_bounds(Bounds::from(BoundingSphere::new(centre, radius)))
            .unwrap();
        root.add_child(&bg).unwrap();
    }
    let ap = Appearance::new();
    ap.set_coloring_attributes(
        ColoringAttributes::with_color(
            Color3f::new(1.0, 0.85, 0.2),
            ColoringAttributes::SHADE_GOURAUD,
        )
        .unwrap(),
    )
    .unwrap();
    root.add_child(&sphere(0.5, ap)).unwrap();
    check("BackgroundSelection", &root);
}

/// Blended and ScreenDoor: an opaque box behind a sphere with transparency 0.5.
fn transparent_sphere_over_box(mode: i32) -> BranchGroup {
    let root = BranchGroup::new();
    let tb =
        TransformGroup::with_transform(&Transform3D::translation(glam::DVec3::new(0.2, 0.2, -0.5)))
            .unwrap();
    tb.add_child(
        &Box::with_size(
            0.3,
            0.3,
            0.3,
            Some(material([0.7, 0.1, 0.1], [0.7, 0.1, 0.1], [0.0; 3], 1.0)),
        )
        .unwrap(),
    )
    .unwrap();
    root.add_child(&tb).unwrap();
    let ap = material([0.1, 0.1, 0.9], [0.1, 0.1, 0.9], [0.0; 3], 1.0);
    ap.set_transparency_attributes(TransparencyAttributes::with_mode(mode, 0.5).unwrap())
        .unwrap();
    let ts = TransformGroup::with_transform(&Transform3D::translation(glam::DVec3::new(
        -0.1, -0.1, 0.2,
    )))
    .unwrap();
    ts.add_child(&sphere(0.4, ap)).unwrap();
    root.add_child(&ts).unwrap();
    let l = DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, -1.0)).unwrap();
    l.set_influencing_bounds(bounds100()).unwrap();
    root.add_child(&l).unwrap();
    root.add_child(&ambient(0.2)).unwrap();
    root
}

#[test]
fn blended() {
    check(
        "Blended",
        &transparent_sphere_over_box(TransparencyAttributes::BLENDED),
    );
}

#[test]
fn screen_door() {
    check(
        "ScreenDoor",
        &transparent_sphere_over_box(TransparencyAttributes::SCREEN_DOOR),
    );
}

#[test]
fn textured() {
    check("Textured", &textured_box(|_| {}));
}

/// Textured with CLAMP, bilinear filters and a yellow boundary colour: GL_CLAMP blends the
/// boundary into the edge texels of every face.
#[test]
fn textured_clamp_linear() {
    let root = textured_box(|t| {
        t.set_boundary_mode_s(Texture2D::CLAMP).unwrap();
        t.set_boundary_mode_t(Texture2D::CLAMP).unwrap();
        t.set_min_filter(Texture2D::BASE_LEVEL_LINEAR).unwrap();
        t.set_mag_filter(Texture2D::BASE_LEVEL_LINEAR).unwrap();
        t.set_boundary_color(Color4f::new(1.0, 1.0, 0.0, 1.0))
            .unwrap();
    });
    check("TexturedClampLinear", &root);
}

/// The Textured checker as a LUMINANCE texture (left, REPLACE: L is the image's red) and as
/// RGB with COMBINE_ADD of texture and object colour (right), on unlit boxes coloured
/// (0.2, 0.3, 0.1) (reference rendered with the oracle harness; source in oracle-additions/).
#[test]
fn textured_luminance_and_combine() {
    let boxed = |x: f32, format: i32, ta: TextureAttributes| {
        let tex = Texture2D::new(Texture2D::BASE_LEVEL, format, 64, 64).unwrap();
        tex.set_image(0, &checker()).unwrap();
        let ap = Appearance::new();
        ap.set_coloring_attributes(
            ColoringAttributes::with_color(
                Color3f::new(0.2, 0.3, 0.1),
                ColoringAttributes::SHADE_GOURAUD,
            )
            .unwrap(),
        )
        .unwrap();
        ap.set_texture(tex).unwrap();
        ap.set_texture_attributes(ta).unwrap();
        rotated_box(x, 0.25, ap)
    };
    let root = BranchGroup::new();
    let replace = TextureAttributes::new();
    replace
        .set_texture_mode(TextureAttributes::REPLACE)
        .unwrap();
    root.add_child(&boxed(-0.45, Texture2D::LUMINANCE, replace))
        .unwrap();
    let combine = TextureAttributes::new();
    combine
        .set_texture_mode(TextureAttributes::COMBINE)
        .unwrap();
    combine
        .set_combine_rgb_mode(TextureAttributes::COMBINE_ADD)
        .unwrap();
    combine
        .set_combine_rgb_source(0, TextureAttributes::COMBINE_TEXTURE_COLOR)
        .unwrap();
    combine
        .set_combine_rgb_source(1, TextureAttributes::COMBINE_OBJECT_COLOR)
        .unwrap();
    combine
        .set_combine_alpha_mode(TextureAttributes::COMBINE_REPLACE)
        .unwrap();
    root.add_child(&boxed(0.45, Texture2D::RGB, combine))
        .unwrap();
    check("TexturedLuminanceCombine", &root);
}

/// Unlit white lines of widths 1 to 4 (and a slanted one of width 3) and points of sizes 1,
/// 2, 4 and 5 (reference rendered with the oracle harness; source in oracle-additions/).
#[test]
fn wide_lines_and_points() {
    let root = BranchGroup::new();
    let line = |x0: f32, y0: f32, x1: f32, y1: f32, w: f32| {
        let la = LineArray::new(2, GeometryArray::COORDINATES).unwrap();
        la.set_coordinates(0, &[Point3f::new(x0, y0, 0.0), Point3f::new(x1, y1, 0.0)])
            .unwrap();
        let ap = Appearance::new();
        ap.set_line_attributes(LineAttributes::with_width(w).unwrap())
            .unwrap();
        Shape3D::new(Some(la), Some(ap))
    };
    let point = |x: f32, y: f32, s: f32| {
        let pa = PointArray::new(1, GeometryArray::COORDINATES).unwrap();
        pa.set_coordinates(0, &[Point3f::new(x, y, 0.0)]).unwrap();
        let ap = Appearance::new();
        ap.set_point_attributes(PointAttributes::with_size(s).unwrap())
            .unwrap();
        Shape3D::new(Some(pa), Some(ap))
    };
    for (i, y) in [0.6f32, 0.3, 0.0, -0.3].into_iter().enumerate() {
        root.add_child(&line(-0.8, y, 0.3, y, (i + 1) as f32))
            .unwrap();
    }
    root.add_child(&line(-0.8, -0.6, 0.3, -0.45, 3.0)).unwrap();
    for (i, s) in [1.0f32, 2.0, 4.0, 5.0].into_iter().enumerate() {
        let x = 0.5 + 0.1 * i as f32;
        root.add_child(&point(x, 0.2, s)).unwrap();
        root.add_child(&point(x + 0.013, -0.55 + 0.007, s)).unwrap();
    }
    check("WideLinesPoints", &root);
}

/// A small box with a 64×64 checkerboard of single texels, mipmapped by TextureLoader's
/// GENERATE_MIPMAP and minified through MULTI_LEVEL_LINEAR. Java 3D makes each level by
/// nearest-neighbour scaling, so every level of this board is white: the box is white
/// (reference rendered with the oracle harness; source in oracle-additions/).
#[test]
fn textured_mipmap() {
    use j3d::utils::image::TextureLoader;
    let board = image::RgbImage::from_fn(64, 64, |x, y| {
        image::Rgb(if (x + y) % 2 == 0 { [255; 3] } else { [0; 3] })
    });
    let texture = TextureLoader::from_image(
        &image::DynamicImage::ImageRgb8(board),
        TextureLoader::GENERATE_MIPMAP,
    )
    .get_texture()
    .unwrap();
    texture
        .set_min_filter(Texture2D::MULTI_LEVEL_LINEAR)
        .unwrap();
    texture.set_mag_filter(Texture2D::BASE_LEVEL_POINT).unwrap();
    let ap = Appearance::new();
    ap.set_texture(texture).unwrap();
    ap.set_texture_attributes(replace()).unwrap();
    let root = BranchGroup::new();
    root.add_child(&rotated_box(0.0, 0.1, ap)).unwrap();
    check("TexturedMipmap", &root);
}

/// The oracle's checker: 64×64 texels in 8×8-texel cells, white where (cx + cy) is even and
/// blue otherwise, with a red marker in the top-left cell of the picture.
fn checker() -> ImageComponent2D {
    let pixels: Vec<[u8; 4]> = (0..64 * 64)
        .map(|k| {
            let (cx, cy) = ((k % 64) / 8, (k / 64) / 8);
            match (cx, cy) {
                (0, 0) => [230, 30, 30, 255],
                _ if (cx + cy) % 2 == 0 => [255, 255, 255, 255],
                _ => [40, 80, 200, 255],
            }
        })
        .collect();
    ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, 64, 64, pixels).unwrap()
}

/// TextureAttributes with REPLACE.
fn replace() -> TextureAttributes {
    let ta = TextureAttributes::new();
    ta.set_texture_mode(TextureAttributes::REPLACE).unwrap();
    ta
}

/// A textured Box of half-extent `half` (normals and texture coordinates generated) under
/// T(x, 0, 0)·rotY(40°)·rotX(30°), as the oracle's textured scenes place it.
fn rotated_box(x: f32, half: f32, ap: Appearance) -> TransformGroup {
    let mut t = Transform3D::new();
    t.set_translation(Vector3f::new(x, 0.0, 0.0));
    let mut ry = Transform3D::new();
    ry.rot_y(40f64.to_radians());
    let mut rx = Transform3D::new();
    rx.rot_x(30f64.to_radians());
    t.mul(&ry);
    t.mul(&rx);
    let tg = TransformGroup::with_transform(&t).unwrap();
    tg.add_child(
        &Box::with_flags(
            half,
            half,
            half,
            Primitive::GENERATE_NORMALS | Primitive::GENERATE_TEXTURE_COORDS,
            Some(ap),
        )
        .unwrap(),
    )
    .unwrap();
    tg
}

/// The checker on a rotated box; REPLACE, unlit, and by default nearest and WRAP
/// (`configure` changes the texture).
fn textured_box(configure: impl Fn(&Texture2D)) -> BranchGroup {
    let texture = Texture2D::new(Texture2D::BASE_LEVEL, Texture2D::RGB, 64, 64).unwrap();
    texture.set_image(0, &checker()).unwrap();
    configure(&texture);
    let ap = Appearance::new();
    ap.set_texture(texture).unwrap();
    ap.set_texture_attributes(replace()).unwrap();
    let root = BranchGroup::new();
    root.add_child(&rotated_box(0.0, 0.4, ap)).unwrap();
    root
}

/// Every lecture reference of shared/java3d-oracle/out/lectures/ this issue covers, rendered
/// through the lecture ports at the reference's size and time.
#[test]
fn lecture_references() {
    let cases: &[(&str, &str, f64)] = &[
        ("LightingExample", "lighting_example", 0.0),
        ("LightingExample2_t0", "lighting_example2", 0.0),
        ("LightingExample2_t1000", "lighting_example2", 1000.0),
        ("MovingLight_t0", "moving_light", 0.0),
        ("MovingLight_t1000", "moving_light", 1000.0),
        ("MovingLight_t2000", "moving_light", 2000.0),
        ("MovingLight_t3000", "moving_light", 3000.0),
        ("MovingSpotLight_t0", "moving_spot_light", 0.0),
        ("MovingSpotLight_t500", "moving_spot_light", 500.0),
        ("MovingSpotLight_t1000", "moving_spot_light", 1000.0),
        ("ShadingExample", "shading_example", 0.0),
        ("TesselationResolution", "tesselation_resolution", 0.0),
        ("StaticSceneExample", "static_scene_example", 0.0),
        ("SimpleAnimation3d_t0", "simple_animation3d", 0.0),
        ("SimpleAnimation3d_t3000", "simple_animation3d", 3000.0),
        ("SimpleAnimation3d_t7000", "simple_animation3d", 7000.0),
        ("SimpleAnimation3d_t8500", "simple_animation3d", 8500.0),
        ("SimpleAnimation3d_t10000", "simple_animation3d", 10000.0),
        ("ViewParallelProjection", "view_parallel_projection", 0.0),
        ("ClippingPlanes", "clipping_planes", 0.0),
        ("GeomArrayExample", "geom_array_example", 0.0),
        ("NormalsForGeomArrays", "normals_for_geom_arrays", 0.0),
        ("TransparencyExample", "transparency_example", 0.0),
        ("LinFogExample", "lin_fog_example", 0.0),
        ("ExpFogExample", "exp_fog_example", 0.0),
        ("TesselationExample", "tesselation_example", 0.0),
        ("TesselationBWExample", "tesselation_bw_example", 0.0),
        ("TextureExample", "texture_example", 0.0),
        ("EnvironmentMapExample", "environment_map_example", 0.0),
        ("InteractionTest", "interaction_test", 0.0),
        // InteractionExample's first frame is InteractionTest's (both objects at rest).
        ("InteractionTest", "interaction_example", 0.0),
        ("CollisionExample", "collision_example", 0.0),
    ];
    let mut failures = Vec::new();
    for &(reference, id, t) in cases {
        let lecture = j3d::lectures::find(id).unwrap_or_else(|| panic!("no lecture {id}"));
        let u = (lecture.build)().unwrap();
        let ours = render(&u, 400, 400, t);
        let want = fixture(&format!("lectures/{reference}"));
        if let Err(e) = std::panic::catch_unwind(|| assert_matches_java3d(reference, &ours, &want))
        {
            failures.push((reference, e));
        }
    }
    assert!(
        failures.is_empty(),
        "lecture references that differ: {:?}",
        failures.iter().map(|f| f.0).collect::<Vec<_>>()
    );
}

#[test]
fn lecture_texture_asset_is_the_formula_image() {
    let ours = j3d::lectures::assets::lecture_texture();
    let reference = fixture("lecture_texture");
    assert_eq!(diff(&ours, &reference).max, 0);
}

/// BackgroundExample at its window size and at half of it: the image is not scaled, so the
/// small canvas shows only the image's top-left quarter.
#[test]
fn background_example_at_two_sizes() {
    let u = (j3d::lectures::find("background_example").unwrap().build)().unwrap();
    for (name, w, h) in [
        ("BackgroundExample", 1000, 700),
        ("BackgroundExample_500x350", 500, 350),
    ] {
        assert_matches_java3d(
            name,
            &render(&u, w, h, 0.0),
            &fixture(&format!("lectures/{name}")),
        );
    }
}

#[test]
fn lecture_clouds_asset_is_the_formula_image() {
    assert_eq!(
        diff(
            &j3d::lectures::assets::lecture_clouds(),
            &fixture("lecture_clouds")
        )
        .max,
        0
    );
}

/// The oracle's cube map: six 32×32 faces of 8×8-texel cells, each face in its own colour
/// (full and halved in a checkerboard) with the top-left cell of the picture white, so that
/// a face turned or flipped shows.
fn cube_map() -> TextureCubeMap {
    const BASE: [[u8; 3]; 6] = [
        [220, 60, 60],
        [60, 200, 200],
        [60, 200, 60],
        [200, 60, 200],
        [60, 60, 220],
        [220, 200, 60],
    ];
    let map = TextureCubeMap::new(Texture::BASE_LEVEL, Texture::RGB, 32).unwrap();
    for (face, b) in BASE.into_iter().enumerate() {
        let pixels: Vec<[u8; 4]> = (0..32 * 32)
            .map(|k| {
                let (x, y) = (k % 32, k / 32);
                let [r, g, b] = match (x < 8 && y < 8, (x / 8 + y / 8) % 2 == 0) {
                    (true, _) => [255; 3],
                    (false, true) => b,
                    (false, false) => b.map(|c| c / 2),
                };
                [r, g, b, 255]
            })
            .collect();
        let image = ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, 32, 32, pixels).unwrap();
        map.set_image(0, face, &image).unwrap();
    }
    map
}

/// A TextureCubeMap on a REFLECTION_MAP sphere, a NORMAL_MAP sphere and a box whose
/// (s, t, r) are its object coordinates turned by a texture transform (reference rendered
/// with the oracle harness; source in oracle-additions/). The reflecting sphere shows the
/// +Z face in its middle (the view bounces straight back) and the faces behind the viewer
/// around it.
#[test]
fn cube_map_reflection() {
    let map = cube_map();
    let appearance = |mode: i32, planes: Option<[Vector4f; 3]>, turn: Option<Transform3D>| {
        let ap = Appearance::new();
        ap.set_texture(map.clone()).unwrap();
        let ta = replace();
        if let Some(t) = turn {
            ta.set_texture_transform(&t).unwrap();
        }
        ap.set_texture_attributes(ta).unwrap();
        let format = TexCoordGeneration::TEXTURE_COORDINATE_3;
        let g = match planes {
            Some([s, t, r]) => {
                TexCoordGeneration::with_planes(mode, format, [s, t, r, Vector4f::ZERO]).unwrap()
            }
            None => TexCoordGeneration::with_mode(mode, format).unwrap(),
        };
        ap.set_tex_coord_generation(g).unwrap();
        ap
    };
    let at = |x: f32, y: f32, rot: Option<Transform3D>, child: &Node| {
        let mut t = Transform3D::new();
        t.set_translation(Vector3f::new(x, y, 0.0));
        if let Some(r) = rot {
            t.mul(&r);
        }
        let tg = TransformGroup::with_transform(&t).unwrap();
        tg.add_child(child).unwrap();
        tg
    };
    let ball = |mode| {
        Sphere::with_divisions(
            0.35,
            Primitive::GENERATE_NORMALS,
            48,
            Some(appearance(mode, None, None)),
        )
        .unwrap()
    };
    let root = BranchGroup::new();
    root.add_child(&at(
        -0.42,
        0.3,
        None,
        ball(TexCoordGeneration::REFLECTION_MAP).as_ref(),
    ))
    .unwrap();
    root.add_child(&at(
        0.42,
        0.3,
        None,
        ball(TexCoordGeneration::NORMAL_MAP).as_ref(),
    ))
    .unwrap();
    let mut turn = Transform3D::new();
    turn.rot_y(45f64.to_radians());
    let mut rot = Transform3D::new();
    rot.rot_y(30f64.to_radians());
    let mut rx = Transform3D::new();
    rx.rot_x(20f64.to_radians());
    rot.mul(&rx);
    let planes = [Vector4f::X, Vector4f::Y, Vector4f::Z];
    let cube = Box::with_flags(
        0.25,
        0.25,
        0.25,
        Primitive::GENERATE_NORMALS,
        Some(appearance(
            TexCoordGeneration::OBJECT_LINEAR,
            Some(planes),
            Some(turn),
        )),
    )
    .unwrap();
    root.add_child(&at(0.0, -0.45, Some(rot), cube.as_ref()))
        .unwrap();
    check("CubeMapReflection", &root);
}
