//! Bad input never panics or hangs: every case gives an `Err` of the documented kind, or the
//! documented clamp, or (for the renderer) a frame with the documented picture.
//!
//! Each render runs on its own thread with a time limit, so a hang fails the test instead
//! of stopping the suite.

use crate::common::universe;
use crate::common::within;
use glam::DVec3;
use j3d::core::*;
use j3d::render::{FrameStats, RenderError, Renderer, check_size};
use j3d::utils::geometry::{Primitive, Sphere};
use j3d::utils::universe::SimpleUniverse;
use std::f32::consts::{FRAC_PI_2, PI};
use std::process::Command;
use std::time::Duration;

// ---------------------------------------------------------------------------------------------
// Helpers

struct Frame {
    image: image::RgbaImage,
    stats: FrameStats,
    warnings: Vec<String>,
}

/// Renders `u` at `w × h` on a separate thread with a time limit.
fn render(u: &SimpleUniverse, w: u32, h: u32, what: &str) -> Frame {
    let u = u.clone();
    within(60, what, move || {
        let mut r = Renderer::default();
        let f = r
            .render(u.get_locale(), u.get_viewer().get_view(), w, h, 0.0)
            .expect("a valid canvas size");
        Frame {
            image: f.image.clone(),
            stats: f.stats,
            warnings: f.warnings.clone(),
        }
    })
}

fn rgb(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 3] {
    let p = img.get_pixel(x, y);
    [p[0], p[1], p[2]]
}

fn all_black(img: &image::RgbaImage) -> bool {
    img.pixels().all(|p| p[0] == 0 && p[1] == 0 && p[2] == 0)
}

fn unlit(color: Color3f) -> Appearance {
    let app = Appearance::new();
    app.set_coloring_attributes(
        ColoringAttributes::with_color(color, ColoringAttributes::SHADE_GOURAUD).unwrap(),
    )
    .unwrap();
    app.set_polygon_attributes(
        PolygonAttributes::with_modes(
            PolygonAttributes::POLYGON_FILL,
            PolygonAttributes::CULL_NONE,
            0.0,
        )
        .unwrap(),
    )
    .unwrap();
    app
}

fn triangles(points: &[Point3f]) -> GeometryArray {
    let g = TriangleArray::new(points.len() as i32, GeometryArray::COORDINATES).unwrap();
    g.set_coordinates(0, points).unwrap();
    g
}

fn shape_scene(g: GeometryArray, app: Appearance) -> SimpleUniverse {
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(g), Some(app))).unwrap();
    universe(&root)
}

fn everywhere() -> Bounds {
    BoundingSphere::new(Point3d::ZERO, 100.0).into()
}

fn bad_floats() -> [f32; 3] {
    [f32::NAN, f32::INFINITY, f32::NEG_INFINITY]
}

/// Every vector with one bad component (and the rest fine).
fn bad_vec3s() -> Vec<Vector3f> {
    let mut out = Vec::new();
    for b in bad_floats() {
        for k in 0..3 {
            let mut v = Vector3f::new(0.5, 0.25, -1.0);
            v[k] = b;
            out.push(v);
        }
    }
    out
}

fn is_illegal<T>(r: &Result<T>) -> bool {
    matches!(r, Err(J3dError::IllegalArgument(_)))
}

fn live_universe_with(node: &impl AsRef<Node>) -> (SimpleUniverse, BranchGroup) {
    let root = BranchGroup::new();
    root.add_child(node).unwrap();
    let u = universe(&root);
    (u, root)
}

// ---------------------------------------------------------------------------------------------
// Transforms

#[test]
fn non_finite_transforms_are_bad_transforms() {
    let tg = TransformGroup::new();
    let good = Transform3D::translation(DVec3::new(1.0, 2.0, 3.0));
    tg.set_transform(&good).unwrap();
    for k in 0..16 {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut rows = Transform3D::new().to_row_major();
            rows[k] = bad;
            let t = Transform3D::from_row_major(rows);
            let r = TransformGroup::with_transform(&t);
            assert!(
                matches!(r, Err(J3dError::BadTransform(_))),
                "with_transform with {bad} at {k}: {r:?}"
            );
            let r = tg.set_transform(&t);
            assert!(
                matches!(r, Err(J3dError::BadTransform(_))),
                "set_transform with {bad} at {k}: {r:?}"
            );
            assert_eq!(
                tg.get_transform().unwrap(),
                good,
                "a rejected transform was stored"
            );
        }
    }
}

#[test]
fn non_affine_transforms_are_bad_transforms() {
    let tg = TransformGroup::new();
    // Bottom row (row-major elements 12..15) must be (0, 0, 0, 1).
    for (k, v) in [(12, 0.5), (13, -1.0), (14, 1e-9), (15, 2.0), (15, 0.0)] {
        let mut rows = Transform3D::new().to_row_major();
        rows[k] = v;
        let t = Transform3D::from_row_major(rows);
        assert!(!t.is_affine());
        assert!(matches!(
            TransformGroup::with_transform(&t),
            Err(J3dError::BadTransform(_))
        ));
        assert!(matches!(
            tg.set_transform(&t),
            Err(J3dError::BadTransform(_))
        ));
        assert_eq!(tg.get_transform().unwrap(), Transform3D::new());
    }
}

#[test]
fn bad_transform_on_a_live_group_is_rejected_and_the_frame_still_renders() {
    let tg = TransformGroup::new();
    tg.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)
        .unwrap();
    tg.add_child(&Shape3D::new(
        Some(triangles(&[
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::new(0.5, -0.5, 0.0),
            Point3f::new(0.0, 0.5, 0.0),
        ])),
        Some(unlit(Color3f::ONE)),
    ))
    .unwrap();
    let (u, _root) = live_universe_with(&tg);
    let mut rows = Transform3D::new().to_row_major();
    rows[3] = f64::NAN;
    assert!(matches!(
        tg.set_transform(&Transform3D::from_row_major(rows)),
        Err(J3dError::BadTransform(_))
    ));
    let f = render(&u, 32, 32, "live scene after a rejected transform");
    assert_eq!(rgb(&f.image, 16, 16), [255, 255, 255]);
}

#[test]
fn huge_but_finite_transforms_render() {
    for s in [1e30, 1e300, -1e300, 1e-300] {
        let mut t = Transform3D::new();
        t.set_uniform_scale_only(s);
        t.set_translation(DVec3::new(s, -s, s));
        let tg = TransformGroup::with_transform(&t).unwrap();
        tg.add_child(&Shape3D::new(
            Some(triangles(&[
                Point3f::new(-0.5, -0.5, 0.0),
                Point3f::new(0.5, -0.5, 0.0),
                Point3f::new(0.0, 0.5, 0.0),
            ])),
            Some(unlit(Color3f::ONE)),
        ))
        .unwrap();
        let (u, _root) = live_universe_with(&tg);
        // Scaled by 1e30 and more and moved as far, the triangle is far outside the view (or
        // its vertices overflow f32 and it is dropped); scaled by 1e-300 it collapses to a
        // point. Either way nothing is drawn, and nothing panics.
        let f = render(&u, 32, 32, &format!("scale {s}"));
        assert!(all_black(&f.image), "scale {s}");
    }
}

// ---------------------------------------------------------------------------------------------
// Colours, directions, positions, attenuation

#[test]
fn non_finite_colours_are_rejected() {
    let dir = Vector3f::new(0.0, 0.0, -1.0);
    let atten = Point3f::new(1.0, 0.0, 0.0);
    for c in bad_vec3s() {
        assert!(is_illegal(&AmbientLight::with_color(c)), "{c:?}");
        assert!(is_illegal(&AmbientLight::with_state(false, c)));
        assert!(is_illegal(&DirectionalLight::with_direction(c, dir)));
        assert!(is_illegal(&PointLight::with_position(
            c,
            Point3f::ZERO,
            atten
        )));
        assert!(is_illegal(&SpotLight::with_cone(
            c,
            Point3f::ZERO,
            atten,
            dir,
            0.5,
            1.0
        )));
        assert!(is_illegal(&Background::with_color(c)));
        assert!(is_illegal(&ColoringAttributes::with_color(
            c,
            ColoringAttributes::SHADE_FLAT
        )));
        let ok = Color3f::splat(0.5);
        for slot in 0..4 {
            let mut cs = [ok; 4];
            cs[slot] = c;
            assert!(
                is_illegal(&Material::with_colors(cs[0], cs[1], cs[2], cs[3], 10.0)),
                "Material slot {slot} with {c:?}"
            );
        }

        // Setters: rejected, and the old value stays.
        let l = DirectionalLight::new();
        assert!(is_illegal(&l.set_color(c)));
        assert_eq!(l.get_color().unwrap(), Color3f::ONE);
        let m = Material::new();
        assert!(is_illegal(&m.set_ambient_color(c)));
        assert!(is_illegal(&m.set_emissive_color(c)));
        assert!(is_illegal(&m.set_diffuse_color(c)));
        assert!(is_illegal(&m.set_specular_color(c)));
        assert_eq!(m.values(), Material::new().values());
        let bg = Background::with_color(Color3f::new(0.1, 0.2, 0.3)).unwrap();
        assert!(is_illegal(&bg.set_color(c)));
        assert_eq!(bg.values().color, Color3f::new(0.1, 0.2, 0.3));
        let ca = ColoringAttributes::new();
        assert!(is_illegal(&ca.set_color(c)));
        assert_eq!(ca.values().color, Color3f::ONE);
    }
}

#[test]
fn non_finite_light_directions_and_positions_are_rejected() {
    let atten = Point3f::new(1.0, 0.0, 0.0);
    for v in bad_vec3s() {
        assert!(is_illegal(&DirectionalLight::with_direction(
            Color3f::ONE,
            v
        )));
        assert!(is_illegal(&DirectionalLight::with_state(
            true,
            Color3f::ONE,
            v
        )));
        assert!(is_illegal(&PointLight::with_position(
            Color3f::ONE,
            v,
            atten
        )));
        assert!(is_illegal(&SpotLight::with_cone(
            Color3f::ONE,
            v,
            atten,
            Vector3f::Z,
            0.5,
            1.0
        )));
        assert!(is_illegal(&SpotLight::with_cone(
            Color3f::ONE,
            Point3f::ZERO,
            atten,
            v,
            0.5,
            1.0
        )));

        let d = DirectionalLight::new();
        assert!(is_illegal(&d.set_direction(v)));
        assert_eq!(
            d.kind(),
            LightKind::Directional {
                direction: Vector3f::new(0.0, 0.0, -1.0)
            }
        );
        let p = PointLight::new();
        assert!(is_illegal(&p.set_position(v)));
        assert_eq!(p.kind(), PointLight::new().kind());
        let s = SpotLight::new();
        assert!(is_illegal(&s.set_position(v)));
        assert!(is_illegal(&s.set_direction(v)));
        assert_eq!(s.kind(), SpotLight::new().kind());
    }
}

#[test]
fn negative_or_non_finite_attenuation_is_rejected() {
    let mut bad = vec![
        Point3f::new(-1.0, 0.0, 0.0),
        Point3f::new(1.0, -0.5, 0.0),
        Point3f::new(1.0, 0.0, -1e-6),
    ];
    bad.extend(bad_vec3s());
    for a in bad {
        assert!(
            is_illegal(&PointLight::with_position(Color3f::ONE, Point3f::ZERO, a)),
            "{a:?}"
        );
        assert!(is_illegal(&SpotLight::with_cone(
            Color3f::ONE,
            Point3f::ZERO,
            a,
            Vector3f::Z,
            0.5,
            1.0
        )));
        let p = PointLight::new();
        assert!(is_illegal(&p.set_attenuation(a)));
        assert_eq!(p.kind(), PointLight::new().kind());
    }
}

/// Zero attenuation (1/0) is accepted, as in Java 3D; drawing with it must not panic.
#[test]
fn zero_attenuation_saturates_as_in_java3d() {
    let p = PointLight::with_position(Color3f::ONE, Point3f::new(0.0, 0.0, 1.0), Point3f::ZERO)
        .unwrap();
    p.set_influencing_bounds(everywhere()).unwrap();
    let root = BranchGroup::new();
    root.add_child(&p).unwrap();
    root.add_child(&lit_triangle(
        Vector3f::Z,
        ColoringAttributes::SHADE_GOURAUD,
    ))
    .unwrap();
    let u = universe(&root);
    let f = render(&u, 32, 32, "zero attenuation");
    // 1/(0 + 0·d + 0·d²) = ∞: the light saturates the triangle (tests/fidelity.rs
    // zero_attenuation checks the same against real Java 3D), and nothing turns NaN.
    assert_eq!(rgb(&f.image, 16, 22), [255; 3]);
    assert_eq!(rgb(&f.image, 2, 2), [0; 3]);
}

fn spot_values(s: &SpotLight) -> (f32, f32) {
    match s.kind() {
        LightKind::Spot {
            spread_angle,
            concentration,
            ..
        } => (spread_angle, concentration),
        other => panic!("not a spot light: {other:?}"),
    }
}

#[test]
fn spot_spread_angle_and_concentration_are_clamped() {
    let cone = |spread: f32, conc: f32| {
        SpotLight::with_cone(
            Color3f::ONE,
            Point3f::ZERO,
            Point3f::new(1.0, 0.0, 0.0),
            Vector3f::new(0.0, 0.0, -1.0),
            spread,
            conc,
        )
    };
    // Spread: < 0 → 0, > π/2 → π, otherwise kept.
    for (given, want) in [
        (-0.5, 0.0),
        (-100.0, 0.0),
        (0.0, 0.0),
        (1.0, 1.0),
        (FRAC_PI_2, FRAC_PI_2),
        (FRAC_PI_2 + 1e-3, PI),
        (2.0, PI),
        (PI, PI),
        (100.0, PI),
    ] {
        let s = cone(given, 1.0).unwrap();
        assert_eq!(spot_values(&s).0, want, "constructor spread {given}");
        let s = SpotLight::new();
        s.set_spread_angle(given).unwrap();
        assert_eq!(spot_values(&s).0, want, "set_spread_angle({given})");
    }
    // Concentration: clamped to [0, 128].
    for (given, want) in [
        (-5.0, 0.0),
        (0.0, 0.0),
        (64.0, 64.0),
        (128.0, 128.0),
        (200.0, 128.0),
        (1e30, 128.0),
    ] {
        let s = cone(0.5, given).unwrap();
        assert_eq!(spot_values(&s).1, want, "constructor concentration {given}");
        let s = SpotLight::new();
        s.set_concentration(given).unwrap();
        assert_eq!(spot_values(&s).1, want, "set_concentration({given})");
    }
    for b in bad_floats() {
        assert!(is_illegal(&cone(b, 1.0)), "spread {b}");
        assert!(is_illegal(&cone(0.5, b)), "concentration {b}");
        let s = SpotLight::new();
        assert!(is_illegal(&s.set_spread_angle(b)));
        assert!(is_illegal(&s.set_concentration(b)));
        assert_eq!(spot_values(&s), (PI, 0.0));
    }
}

/// The clamp matters in the picture: a spot pointing away from the surface lights it with a
/// spread above π/2 (which becomes π: no cone) and not with a spread just below.
#[test]
fn spot_spread_above_half_pi_means_no_cone_in_the_picture() {
    let probe = |spread: f32| {
        let spot = SpotLight::with_cone(
            Color3f::ONE,
            Point3f::new(0.0, 0.0, 1.5),
            Point3f::new(1.0, 0.0, 0.0),
            Vector3f::new(0.0, 0.0, 1.0), // away from the triangle
            spread,
            0.0,
        )
        .unwrap();
        spot.set_influencing_bounds(everywhere()).unwrap();
        let root = BranchGroup::new();
        root.add_child(&spot).unwrap();
        root.add_child(&lit_triangle(Vector3f::Z, ColoringAttributes::SHADE_FLAT))
            .unwrap();
        let f = render(&universe(&root), 64, 64, "spot");
        rgb(&f.image, 32, 45)
    };
    // At the flat-shading vertex (the origin) the light is straight above: n·l = 1 and
    // n·h = 1, so Ke + Kd + Ks saturates to white. Outside the cone only the emissive colour
    // (0.1, 0.05, 0) is left: (25.5 → 26, 12.75 → 13, 0).
    assert_eq!(probe(1.6), [255, 255, 255]);
    assert_eq!(probe(1.5), [26, 13, 0]);
}

#[test]
fn shininess_is_clamped_and_nan_rejected() {
    for (given, want) in [
        (0.5, 1.0),
        (0.0, 1.0),
        (-10.0, 1.0),
        (1.0, 1.0),
        (50.0, 50.0),
        (128.0, 128.0),
        (200.0, 128.0),
        (f32::INFINITY, 128.0),
        (f32::NEG_INFINITY, 1.0),
    ] {
        let m = Material::new();
        m.set_shininess(given).unwrap();
        assert_eq!(m.values().shininess, want, "set_shininess({given})");
    }
    let m = Material::new();
    m.set_shininess(20.0).unwrap();
    assert!(is_illegal(&m.set_shininess(f32::NAN)));
    assert_eq!(m.values().shininess, 20.0);
    for b in bad_floats() {
        assert!(is_illegal(&Material::with_colors(
            Color3f::ZERO,
            Color3f::ZERO,
            Color3f::ONE,
            Color3f::ONE,
            b
        )));
    }
    // The constructor keeps an out-of-range shininess as given (Java 3D 1.5.2).
    let m = Material::with_colors(
        Color3f::ZERO,
        Color3f::ZERO,
        Color3f::ONE,
        Color3f::ONE,
        150.0,
    )
    .unwrap();
    assert_eq!(m.values().shininess, 150.0);
}

#[test]
fn other_bad_values_are_rejected() {
    assert!(is_illegal(&TransparencyAttributes::with_mode(
        TransparencyAttributes::BLENDED,
        f32::NAN
    )));
    assert!(is_illegal(&TransparencyAttributes::with_mode(9, 0.5)));
    assert!(is_illegal(&TransparencyAttributes::with_mode(-1, 0.5)));
    let ta = TransparencyAttributes::new();
    assert!(is_illegal(&ta.set_transparency(f32::INFINITY)));
    assert!(is_illegal(&ta.set_transparency_mode(5)));
    assert!(is_illegal(&PolygonAttributes::with_modes(5, 0, 0.0)));
    assert!(is_illegal(&PolygonAttributes::with_modes(2, -1, 0.0)));
    assert!(is_illegal(&PolygonAttributes::new().set_cull_face(3)));
    assert!(is_illegal(&PolygonAttributes::new().set_polygon_mode(-2)));
    assert!(is_illegal(&ColoringAttributes::with_color(Color3f::ONE, 7)));
    assert!(is_illegal(&ColoringAttributes::new().set_shade_model(-1)));
    assert!(is_illegal(&Material::new().set_color_target(5)));
    assert!(is_illegal(&Material::new().set_color_target(-1)));
    assert!(is_illegal(&Switch::new().set_which_child(-3)));
    let v = View::new();
    for fov in [0.0, -1.0, std::f64::consts::PI, 4.0, f64::NAN] {
        assert!(is_illegal(&v.set_field_of_view(fov)), "fov {fov}");
    }
    for d in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(is_illegal(&v.set_front_clip_distance(d)), "front {d}");
        assert!(is_illegal(&v.set_back_clip_distance(d)), "back {d}");
    }
    assert!(is_illegal(&v.set_projection_policy(7)));
    assert!(is_illegal(&v.set_front_clip_policy(0)));
    assert!(is_illegal(&v.set_transparency_sorting_policy(3)));
    assert_eq!(v.values().field_of_view, std::f64::consts::FRAC_PI_4);
    assert!(is_illegal(&BoundingPolytope::new(&[glam::DVec4::X; 3])));
    assert!(is_illegal(&BoundingPolytope::new(&[
        glam::DVec4::X,
        glam::DVec4::Y,
        glam::DVec4::Z,
        glam::DVec4::W,
    ])));
    assert!(is_illegal(&Group::new().set_capability(64)));
    assert!(!Group::new().get_capability(200));
    for r in [-1.0, f32::NAN, f32::INFINITY] {
        assert!(is_illegal(&Sphere::with_radius(r)), "radius {r}");
    }
    assert!(matches!(
        Sphere::with_divisions(1.0, Primitive::GENERATE_NORMALS, i32::MAX, None),
        Err(J3dError::ResourceLimit(_))
    ));
}

// ---------------------------------------------------------------------------------------------
// Geometry that cannot be drawn

/// A lit triangle (−0.5,−0.5), (0.5,−0.5), (0,0) at z = 0 with the given normal everywhere;
/// Ka (0.4, 0.6, 0.8), Ke (0.1, 0.05, 0), Kd 1, Ks 1, shininess 64.
fn lit_triangle(normal: Vector3f, shade: i32) -> Shape3D {
    let g = TriangleArray::new(3, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
    g.set_coordinates(
        0,
        &[
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::new(0.5, -0.5, 0.0),
            Point3f::ZERO,
        ],
    )
    .unwrap();
    g.set_normals(0, &[normal; 3]).unwrap();
    let app = Appearance::new();
    app.set_material(
        Material::with_colors(
            Color3f::new(0.4, 0.6, 0.8),
            Color3f::new(0.1, 0.05, 0.0),
            Color3f::ONE,
            Color3f::ONE,
            64.0,
        )
        .unwrap(),
    )
    .unwrap();
    app.set_coloring_attributes(ColoringAttributes::with_color(Color3f::ONE, shade).unwrap())
        .unwrap();
    Shape3D::new(Some(g), Some(app))
}

#[test]
fn zero_length_normals_give_ambient_and_emissive_only() {
    for shade in [
        ColoringAttributes::SHADE_FLAT,
        ColoringAttributes::SHADE_GOURAUD,
        ColoringAttributes::SHADE_PHONG,
    ] {
        let root = BranchGroup::new();
        root.add_child(&lit_triangle(Vector3f::ZERO, shade))
            .unwrap();
        let a = AmbientLight::with_color(Color3f::splat(0.6)).unwrap();
        a.set_influencing_bounds(everywhere()).unwrap();
        root.add_child(&a).unwrap();
        let d =
            DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, -1.0)).unwrap();
        d.set_influencing_bounds(everywhere()).unwrap();
        root.add_child(&d).unwrap();
        let p = PointLight::with_position(
            Color3f::ONE,
            Point3f::new(0.0, 0.0, 1.0),
            Point3f::new(1.0, 0.0, 0.0),
        )
        .unwrap();
        p.set_influencing_bounds(everywhere()).unwrap();
        root.add_child(&p).unwrap();
        let f = render(&universe(&root), 256, 256, "zero normals");
        // Ke + Ka·Ia = (0.1 + 0.24, 0.05 + 0.36, 0.48) = (0.34, 0.41, 0.48)
        // → (86.7, 104.55, 122.4) → (87, 105, 122); diffuse and specular are 0.
        assert_eq!(
            rgb(&f.image, 128, 180),
            [87, 105, 122],
            "shade model {shade}"
        );
        assert_eq!(rgb(&f.image, 100, 185), [87, 105, 122]);
    }
}

#[test]
fn non_finite_vertex_data_is_rejected() {
    let g = TriangleArray::new(
        3,
        GeometryArray::COORDINATES | GeometryArray::NORMALS | GeometryArray::COLOR_4,
    )
    .unwrap();
    for b in bad_floats() {
        assert!(is_illegal(&g.set_coordinate(1, Point3f::new(0.0, b, 0.0))));
        assert!(is_illegal(&g.set_normal(2, Vector3f::new(b, 0.0, 1.0))));
        assert!(is_illegal(
            &g.set_colors(0, &[Color4f::new(1.0, 1.0, 1.0, b)])
        ));
        assert!(is_illegal(
            &g.set_texture_coordinates(0, &[TexCoord2f::new(b, 0.0)])
        ));
    }
    assert_eq!(g.raw().coords, vec![Point3f::ZERO; 3]);
}

#[test]
fn degenerate_triangles_draw_nothing() {
    let same = Point3f::new(0.1, 0.2, 0.0);
    let cases: Vec<Vec<Point3f>> = vec![
        vec![same; 3],
        // Collinear, in order and out of order.
        vec![
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::ZERO,
            Point3f::new(0.5, 0.5, 0.0),
        ],
        vec![
            Point3f::new(0.5, 0.5, 0.0),
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::ZERO,
        ],
        // Two equal vertices.
        vec![
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::new(0.5, 0.3, 0.0),
        ],
        // Collinear along the view direction (edge-on).
        vec![
            Point3f::new(0.2, 0.1, 0.0),
            Point3f::new(0.2, 0.1, -1.0),
            Point3f::new(0.2, 0.1, -5.0),
        ],
    ];
    for pts in cases {
        for lit in [false, true] {
            let g =
                TriangleArray::new(3, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
            g.set_coordinates(0, &pts).unwrap();
            g.set_normals(0, &[Vector3f::Z; 3]).unwrap();
            let app = unlit(Color3f::ONE);
            if lit {
                app.set_material(Material::new()).unwrap();
                app.set_coloring_attributes(
                    ColoringAttributes::with_color(Color3f::ONE, ColoringAttributes::SHADE_PHONG)
                        .unwrap(),
                )
                .unwrap();
            }
            let root = BranchGroup::new();
            root.add_child(&Shape3D::new(Some(g), Some(app))).unwrap();
            let a = AmbientLight::new();
            a.set_influencing_bounds(everywhere()).unwrap();
            root.add_child(&a).unwrap();
            let f = render(&universe(&root), 64, 64, "degenerate triangle");
            assert_eq!(f.stats.fragments, 0, "{pts:?} lit {lit}");
            assert!(all_black(&f.image), "{pts:?} lit {lit}");
        }
    }
}

#[test]
fn strips_with_repeated_vertices_draw_only_the_real_triangles() {
    // A strip whose middle triangles are degenerate (repeated vertices join two quads).
    let p = |x: f32, y: f32| Point3f::new(x, y, 0.0);
    let pts = [
        p(-0.9, -0.5),
        p(-0.9, 0.5),
        p(-0.3, -0.5),
        p(-0.3, 0.5),
        p(-0.3, 0.5),
        p(0.3, -0.5),
        p(0.3, -0.5),
        p(0.3, 0.5),
        p(0.9, -0.5),
        p(0.9, 0.5),
    ];
    let g = TriangleStripArray::new(10, GeometryArray::COORDINATES, &[10]).unwrap();
    g.set_coordinates(0, &pts).unwrap();
    let app = unlit(Color3f::ONE);
    app.set_transparency_attributes(
        TransparencyAttributes::with_mode(TransparencyAttributes::BLENDED, 0.5).unwrap(),
    )
    .unwrap();
    let f = render(&shape_scene(g, app), 64, 64, "strip");
    // Left quad and right quad covered once (a single blend: 128); the joining triangles
    // are all degenerate, so the gap between the quads (x in (−0.3, 0.3)) stays empty.
    assert_eq!(rgb(&f.image, 10, 32), [128, 128, 128]);
    assert_eq!(rgb(&f.image, 54, 32), [128, 128, 128]);
    assert_eq!(rgb(&f.image, 32, 32), [0, 0, 0]);
    let covered = f.image.pixels().filter(|p| p[0] != 0).count() as u64;
    assert_eq!(f.stats.fragments, covered, "a pixel was drawn twice");
    assert!(f.image.pixels().all(|p| p[0] == 0 || p[0] == 128));
}

#[test]
fn huge_triangles_do_not_panic() {
    // 1e6 units across, in front of the eye: it covers the whole canvas.
    let big = 1e6f32;
    let f = render(
        &shape_scene(
            triangles(&[
                Point3f::new(-big, -big, -1.0),
                Point3f::new(big, -big, -1.0),
                Point3f::new(0.0, big, -1.0),
            ]),
            unlit(Color3f::new(0.2, 0.4, 0.6)),
        ),
        64,
        48,
        "1e6 triangle",
    );
    for (x, y, _) in f.image.enumerate_pixels() {
        assert_eq!(rgb(&f.image, x, y), [51, 102, 153], "pixel ({x}, {y})");
    }
    assert_eq!(f.stats.fragments, 64 * 48);

    // 1e30: nothing may be drawn but the shape's colour or the background.
    for z in [-1.0f32, -1e30, 1e30] {
        let huge = 1e30f32;
        let f = render(
            &shape_scene(
                triangles(&[
                    Point3f::new(-huge, -huge, z),
                    Point3f::new(huge, -huge, z),
                    Point3f::new(0.0, huge, -1.0),
                ]),
                unlit(Color3f::new(0.2, 0.4, 0.6)),
            ),
            64,
            48,
            "1e30 triangle",
        );
        for (x, y, _) in f.image.enumerate_pixels() {
            let p = rgb(&f.image, x, y);
            assert!(
                p == [0, 0, 0] || p == [51, 102, 153],
                "z {z}: pixel ({x}, {y}) = {p:?}"
            );
        }
    }
}

#[test]
fn largest_finite_coordinates_do_not_panic() {
    let m = f32::MAX;
    for pts in [
        [
            Point3f::new(-m, -m, -1.0),
            Point3f::new(m, -m, -1.0),
            Point3f::new(0.0, m, -1.0),
        ],
        [
            Point3f::new(0.0, 0.0, -m),
            Point3f::new(1.0, 0.0, m),
            Point3f::new(0.0, 1.0, -1.0),
        ],
    ] {
        let f = render(
            &shape_scene(triangles(&pts), unlit(Color3f::new(0.2, 0.4, 0.6))),
            32,
            32,
            "f32::MAX triangle",
        );
        for (x, y, _) in f.image.enumerate_pixels() {
            let p = rgb(&f.image, x, y);
            assert!(
                p == [0, 0, 0] || p == [51, 102, 153],
                "pixel ({x}, {y}) = {p:?}"
            );
        }
    }
}

#[test]
fn shapes_without_geometry_render() {
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(None, None)).unwrap();
    root.add_child(&Shape3D::new(None, Some(unlit(Color3f::ONE))))
        .unwrap();
    root.add_child(&Shape3D::default()).unwrap();
    // Geometry that has no triangles: points and lines, and a geometry left at its zero
    // default coordinates.
    root.add_child(&Shape3D::with_geometry(
        PointArray::new(3, GeometryArray::COORDINATES).unwrap(),
    ))
    .unwrap();
    root.add_child(&Shape3D::with_geometry(
        LineArray::new(2, GeometryArray::COORDINATES).unwrap(),
    ))
    .unwrap();
    root.add_child(&Shape3D::with_geometry(
        TriangleArray::new(6, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap(),
    ))
    .unwrap();
    // A Switch whose index is past its children, and an empty group.
    let sw = Switch::with_which_child(5);
    sw.add_child(&Group::new()).unwrap();
    root.add_child(&sw).unwrap();
    root.add_child(&TransformGroup::new()).unwrap();
    let f = render(&universe(&root), 32, 32, "empty shapes");
    // Only the PointArray's points, all at the origin, draw: one white pixel, as in Java 3D.
    for (x, y, p) in f.image.enumerate_pixels() {
        let want = if (x, y) == (16, 16) { [255; 3] } else { [0; 3] };
        assert_eq!([p[0], p[1], p[2]], want, "pixel ({x}, {y})");
    }
}

#[test]
fn a_view_without_a_view_platform_looks_from_the_origin() {
    let u = VirtualUniverse::new();
    let locale = Locale::new(&u);
    let root = BranchGroup::new();
    root.add_child(&Shape3D::with_geometry(triangles(&[
        Point3f::new(-0.5, -0.5, -3.0),
        Point3f::new(0.5, -0.5, -3.0),
        Point3f::new(0.0, 0.5, -3.0),
    ])))
    .unwrap();
    locale.add_branch_graph(&root).unwrap();
    let view = View::new();
    let f = within(60, "view without platform", move || {
        let mut r = Renderer::default();
        r.render(&locale, &view, 16, 16, 0.0).unwrap().image.clone()
    });
    // Without a platform the eye frame is the identity (snapshot::view_platform_transform):
    // the white triangle 3 units down −Z covers the centre, the corners stay black.
    assert_eq!(rgb(&f, 8, 8), [255; 3]);
    assert_eq!(rgb(&f, 0, 0), [0; 3]);
}

// ---------------------------------------------------------------------------------------------
// Scene-graph rules

#[test]
fn cycles_are_scene_graph_cycle_errors() {
    let g = Group::new();
    assert!(matches!(g.add_child(&g), Err(J3dError::SceneGraphCycle(_))));

    let a = BranchGroup::new();
    let b = TransformGroup::new();
    let c = Group::new();
    a.add_child(&b).unwrap();
    b.add_child(&c).unwrap();
    // a is c's ancestor and has no parent: adding it below c would close a loop.
    assert!(matches!(c.add_child(&a), Err(J3dError::SceneGraphCycle(_))));
    assert!(matches!(
        c.insert_child(&a, 0),
        Err(J3dError::SceneGraphCycle(_))
    ));
    assert_eq!(c.num_children().unwrap(), 0);
    assert!(a.get_parent().is_none());
}

#[test]
fn a_node_with_two_parents_is_a_multiple_parent_error() {
    let s = Shape3D::default();
    let g1 = Group::new();
    let g2 = Group::new();
    g1.add_child(&s).unwrap();
    assert!(matches!(g2.add_child(&s), Err(J3dError::MultipleParent(_))));
    assert!(matches!(
        g2.insert_child(&s, 0),
        Err(J3dError::MultipleParent(_))
    ));
    assert!(matches!(g1.add_child(&s), Err(J3dError::MultipleParent(_))));
    assert_eq!(g2.num_children().unwrap(), 0);
    assert_eq!(g1.num_children().unwrap(), 1);
    assert!(s.get_parent().unwrap().ptr_eq(&g1));

    // A BranchGroup attached to a Locale may not be added below a group, nor attached twice.
    let u = SimpleUniverse::new().unwrap();
    let bg = BranchGroup::new();
    u.add_branch_graph(&bg).unwrap();
    assert!(matches!(
        Group::new().add_child(&bg),
        Err(J3dError::MultipleParent(_))
    ));
    assert!(matches!(
        u.add_branch_graph(&bg),
        Err(J3dError::MultipleParent(_))
    ));
    // Nor may a BranchGroup with a parent be attached to a Locale.
    let child = BranchGroup::new();
    let parent = Group::new();
    parent.add_child(&child).unwrap();
    assert!(matches!(
        u.add_branch_graph(&child),
        Err(J3dError::MultipleParent(_))
    ));
}

#[test]
fn a_shared_group_child_is_an_illegal_argument() {
    let sg = SharedGroup::new();
    let g = Group::new();
    assert!(is_illegal(&g.add_child(&sg)));
    assert!(is_illegal(&g.insert_child(&sg, 0)));
    assert!(is_illegal(&BranchGroup::new().add_child(&sg)));
    assert_eq!(g.num_children().unwrap(), 0);
}

#[test]
fn live_groups_accept_only_branch_groups() {
    let root = BranchGroup::new();
    root.set_capability(BranchGroup::ALLOW_CHILDREN_EXTEND)
        .unwrap();
    root.set_capability(BranchGroup::ALLOW_CHILDREN_WRITE)
        .unwrap();
    root.add_child(&Shape3D::default()).unwrap();
    let _u = universe(&root);
    assert!(root.is_live());
    for child in [
        Node::from(Group::new()),
        Node::from(TransformGroup::new()),
        Node::from(Shape3D::default()),
        Node::from(Switch::new()),
    ] {
        let r = root.add_child(&child);
        assert!(
            matches!(r, Err(J3dError::RestrictedAccess(_))),
            "{child:?}: {r:?}"
        );
        assert!(child.get_parent().is_none());
    }
    // Removing a non-BranchGroup child is restricted too.
    assert!(matches!(
        root.remove_child(0),
        Err(J3dError::RestrictedAccess(_))
    ));
    assert_eq!(root.num_children().unwrap(), 1);
    // A BranchGroup is fine.
    root.add_child(&BranchGroup::new()).unwrap();
    assert_eq!(root.num_children().unwrap(), 2);

    // A compiled (not live) group is restricted in the same way.
    let compiled = BranchGroup::new();
    let inner = Group::new();
    compiled.add_child(&inner).unwrap();
    compiled.compile().unwrap();
    assert!(matches!(
        inner.add_child(&Shape3D::default()),
        Err(J3dError::RestrictedAccess(_))
    ));
}

#[test]
fn capabilities_of_live_or_compiled_objects_are_frozen() {
    let tg = TransformGroup::new();
    let material = Material::new();
    let app = Appearance::new();
    app.set_material(material.clone()).unwrap();
    let shape = Shape3D::new(None, Some(app.clone()));
    tg.add_child(&shape).unwrap();
    let (_u, root) = live_universe_with(&tg);
    for n in [&*tg, &*shape, &*root] {
        assert!(matches!(
            n.set_capability(13),
            Err(J3dError::RestrictedAccess(_))
        ));
        assert!(matches!(
            n.clear_capability(12),
            Err(J3dError::RestrictedAccess(_))
        ));
    }
    assert!(!tg.get_capability(TransformGroup::ALLOW_TRANSFORM_WRITE));
    assert!(matches!(
        material.set_capability(Material::ALLOW_COMPONENT_WRITE),
        Err(J3dError::RestrictedAccess(_))
    ));
    assert!(matches!(
        app.set_capability(Appearance::ALLOW_MATERIAL_WRITE),
        Err(J3dError::RestrictedAccess(_))
    ));

    let bg = BranchGroup::new();
    let g = Group::new();
    bg.add_child(&g).unwrap();
    bg.compile().unwrap();
    assert!(matches!(
        g.set_capability(13),
        Err(J3dError::RestrictedAccess(_))
    ));
    assert!(matches!(
        bg.set_capability(BranchGroup::ALLOW_DETACH),
        Err(J3dError::RestrictedAccess(_))
    ));
}

#[test]
fn set_transform_on_a_live_group_needs_the_write_capability() {
    let tg = TransformGroup::new();
    let (_u, _root) = live_universe_with(&tg);
    let t = Transform3D::translation(DVec3::new(1.0, 0.0, 0.0));
    assert!(matches!(
        tg.set_transform(&t),
        Err(J3dError::CapabilityNotSet(_))
    ));
    assert_eq!(tg.get_transform().unwrap(), Transform3D::new());
    // The read capability is on by default.
    assert!(tg.get_capability(TransformGroup::ALLOW_TRANSFORM_READ));
}

#[test]
fn absurd_canvas_sizes_are_invalid() {
    let u = SimpleUniverse::new().unwrap();
    let mut r = Renderer::default();
    for (w, h) in [
        (0, 0),
        (0, 10),
        (10, 0),
        (100_000, 100_000),
        (16_385, 1),
        (1, 16_385),
        (16_384, 16_384),
        (u32::MAX, u32::MAX),
        (u32::MAX, 1),
    ] {
        let res = r.render(u.get_locale(), u.get_viewer().get_view(), w, h, 0.0);
        match res {
            Err(e) => assert_eq!(e, RenderError::InvalidSize(w, h)),
            Ok(_) => panic!("{w}x{h} was accepted"),
        }
        assert_eq!(check_size(w, h), Err(RenderError::InvalidSize(w, h)));
    }
    // The limits themselves are accepted.
    assert!(check_size(16_384, 4_096).is_ok());
    assert!(check_size(1, 16_384).is_ok());
    // And the renderer still works after the refusals.
    let f = r
        .render(u.get_locale(), u.get_viewer().get_view(), 1, 1, 0.0)
        .unwrap();
    assert_eq!(f.image.dimensions(), (1, 1));
}

#[test]
fn geometry_constructors_reject_bad_vertex_counts() {
    let c = GeometryArray::COORDINATES;
    for n in [4, 5, 0, -3, 2, 7] {
        assert!(is_illegal(&TriangleArray::new(n, c)), "TriangleArray {n}");
    }
    for n in [6, 0, 2, 5, -4, 3] {
        assert!(is_illegal(&QuadArray::new(n, c)), "QuadArray {n}");
    }
    for n in [3, 1, 0, -2] {
        assert!(is_illegal(&LineArray::new(n, c)), "LineArray {n}");
    }
    assert!(is_illegal(&PointArray::new(0, c)));
    assert!(is_illegal(&IndexedTriangleArray::new(3, c, 4)));
    assert!(is_illegal(&IndexedTriangleArray::new(0, c, 3)));
    assert!(is_illegal(&IndexedQuadArray::new(4, c, 6)));
    assert!(is_illegal(&IndexedLineArray::new(2, c, 3)));
    assert!(is_illegal(&IndexedTriangleStripArray::new(4, c, 2, &[2])));
    // Strips: too short, or adding up to more than the vertices.
    assert!(is_illegal(&TriangleStripArray::new(6, c, &[2, 4])));
    assert!(is_illegal(&TriangleStripArray::new(6, c, &[4, 4])));
    assert!(is_illegal(&TriangleFanArray::new(5, c, &[6])));
    assert!(is_illegal(&TriangleFanArray::new(5, c, &[-1])));
    assert!(is_illegal(&LineStripArray::new(4, c, &[1, 3])));
    // A format without coordinates.
    assert!(is_illegal(&TriangleArray::new(3, GeometryArray::NORMALS)));
    // Absurd sizes are refused instead of allocated (the vertex budget, docs/limits.md),
    // index counts too.
    let over_budget = |r: &Result<GeometryArray>| matches!(r, Err(J3dError::ResourceLimit(_)));
    assert!(over_budget(&TriangleArray::new(2_147_483_646, c)));
    assert!(over_budget(&QuadArray::new(2_147_483_644, c)));
    assert!(over_budget(&PointArray::new(i32::MAX, c)));
    assert!(over_budget(&IndexedTriangleArray::new(i32::MAX, c, 3)));
    assert!(over_budget(&IndexedTriangleArray::new(3, c, 2_147_483_646)));
}

#[test]
fn out_of_range_indices_are_errors() {
    let oob = |r: Result<()>| matches!(r, Err(J3dError::IndexOutOfBounds(_)));
    let g = IndexedTriangleArray::new(
        4,
        GeometryArray::COORDINATES | GeometryArray::NORMALS | GeometryArray::COLOR_3,
        6,
    )
    .unwrap();
    assert!(oob(g.set_coordinate_indices(0, &[0, 1, 4])));
    assert!(oob(g.set_coordinate_indices(0, &[0, -1, 2])));
    assert!(oob(g.set_coordinate_indices(5, &[0, 1])));
    assert!(oob(g.set_coordinate_indices(usize::MAX, &[0])));
    assert!(oob(g.set_normal_indices(0, &[7])));
    assert!(oob(g.set_color_indices(0, &[i32::MAX])));
    assert!(oob(g.set_coordinates(3, &[Point3f::ZERO; 2])));
    assert!(oob(g.set_coordinates(usize::MAX, &[Point3f::ZERO])));
    assert!(oob(g.set_normals(4, &[Vector3f::Z])));
    // An attribute the format does not have.
    assert!(is_illegal(
        &g.set_texture_coordinates(0, &[TexCoord2f::ZERO])
    ));
    // The rejected calls left the indices at 0, and the geometry still draws.
    g.set_coordinate_indices(0, &[0, 1, 2, 0, 2, 3]).unwrap();
    assert_eq!(g.to_mesh().triangles.len(), 2);

    let grp = Group::new();
    grp.add_child(&Group::new()).unwrap();
    assert!(matches!(
        grp.get_child(1),
        Err(J3dError::IndexOutOfBounds(_))
    ));
    assert!(oob(grp.remove_child(5)));
    assert!(oob(grp.insert_child(&Group::new(), 3)));
    assert_eq!(grp.num_children().unwrap(), 1);
}

#[test]
fn alpha_rejects_negative_durations_and_bad_modes() {
    let ok = [0i64, 0, 1000, 0, 0, 1000, 0, 0];
    for k in 0..8 {
        let mut d = ok;
        d[k] = -1;
        let r = Alpha::with_phases(-1, 3, d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]);
        assert!(is_illegal(&r), "duration {k} negative");
    }
    for mode in [0, 4, -1, 7] {
        assert!(is_illegal(&Alpha::with_phases(
            -1, mode, 0, 0, 1000, 0, 0, 1000, 0, 0
        )));
    }
    assert!(is_illegal(&Alpha::with_loop(-2, 1000)));
    assert!(is_illegal(&Alpha::with_loop(-1, -5)));
    // An enabled phase of length 0 (the source would divide by it).
    assert!(is_illegal(&Alpha::with_loop(-1, 0)));
    assert!(is_illegal(&Alpha::with_phases(
        -1,
        Alpha::DECREASING_ENABLE,
        0,
        0,
        1000,
        0,
        0,
        0,
        0,
        0
    )));
    let a = Alpha::new();
    assert!(is_illegal(&a.resume(0)));
    assert!(is_illegal(&a.resume(-10)));
}

#[test]
fn alpha_with_enormous_durations_does_not_panic() {
    let big = i64::MAX;
    let r = within(10, "huge Alpha", move || {
        let mut out = Vec::new();
        for (inc, one, dec, zero, trigger) in [
            (big, big, 0, 0, 0),
            (big, 0, big, 0, 0),
            (1000, 0, 1000, 0, big),
            (big / 2, big / 2, big / 2, big / 2, big / 2),
        ] {
            if let Ok(a) = Alpha::with_phases(3, 3, trigger, 0, inc, 0, one, dec, 0, zero) {
                for t in [0.0, 1e3, 1e18, 1e300, f64::MAX] {
                    out.push(a.value_at(t));
                    a.finished_at(t);
                    a.last_change_time(t);
                }
            }
        }
        out
    });
    for v in r {
        assert!((0.0..=1.0).contains(&v), "alpha value {v}");
    }
}

/// Runs the test `name` of this binary in a child process (with `CHILD_ENV` set), so that
/// a stack overflow or a hang fails one test instead of killing the whole suite.
fn run_in_child(name: &str, secs: u64) -> std::result::Result<String, String> {
    use std::process::Stdio;
    // Test names count from the test crate's root: this module's path without the crate.
    let module = module_path!().split_once("::").map_or("", |(_, m)| m);
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            &format!("{module}::{name}"),
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD_ENV, name)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start the child test process");
    let start = std::time::Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(secs) {
            child.kill().ok();
            return Err(format!("{name}: still running after {secs} s"));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    if out.status.success() && text.contains("1 passed") {
        Ok(text)
    } else {
        Err(format!(
            "{name}: child exited with {:?}:\n{text}",
            out.status
        ))
    }
}

const CHILD_ENV: &str = "J3D_BAD_INPUT_CHILD";

fn is_child(name: &str) -> bool {
    std::env::var(CHILD_ENV).is_ok_and(|v| v == name)
}

/// The scene of `a_link_cycle_renders_without_hanging`: a SharedGroup holding a shape and a
/// Link to itself, and two SharedGroups linking to each other.
fn link_cycle_scene() -> SimpleUniverse {
    let sg = SharedGroup::new();
    let app = unlit(Color3f::ONE);
    app.set_transparency_attributes(
        TransparencyAttributes::with_mode(TransparencyAttributes::BLENDED, 0.5).unwrap(),
    )
    .unwrap();
    sg.add_child(&Shape3D::new(
        Some(triangles(&[
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::new(0.5, -0.5, 0.0),
            Point3f::new(0.0, 0.5, 0.0),
        ])),
        Some(app),
    ))
    .unwrap();
    sg.add_child(&Link::new(&sg)).unwrap();
    let s1 = SharedGroup::new();
    let s2 = SharedGroup::new();
    s1.add_child(&Link::new(&s2)).unwrap();
    s2.add_child(&Link::new(&s1)).unwrap();

    let root = BranchGroup::new();
    root.add_child(&Link::new(&sg)).unwrap();
    root.add_child(&Link::new(&s1)).unwrap();
    universe(&root)
}

/// The body, run only inside the child process.
#[test]
fn link_cycle_child_process() {
    if !is_child("link_cycle_child_process") {
        return;
    }
    let u = link_cycle_scene();
    let f = render(&u, 64, 64, "link cycle");
    // The shape is drawn once (a single 50 % blend), not once per trip round the loop.
    assert_eq!(rgb(&f.image, 32, 32), [128, 128, 128]);
    let covered = f.image.pixels().filter(|p| p[0] != 0).count() as u64;
    assert_eq!(f.stats.fragments, covered);
    assert!(!f.warnings.is_empty(), "the cycle should be reported");
}

#[test]
fn a_link_cycle_renders_without_hanging() {
    if let Err(e) = run_in_child("link_cycle_child_process", 120) {
        panic!("{e}");
    }
}

#[test]
fn bump_maps_reject_bad_scales_and_ignore_degenerate_texture_coordinates() {
    let image = ImageComponent2D::new(
        ImageComponent2D::FORMAT_RGB,
        2,
        1,
        vec![[0, 0, 0, 255], [255, 0, 0, 255]],
    )
    .unwrap();
    for b in bad_floats() {
        assert!(is_illegal(&BumpMap::height_map(&image, b)));
    }
    // A lit triangle with no texture coordinates (all (0, 0)) has no ∂P/∂s: the bump map
    // leaves the normal alone and the triangle is lit as without it, never NaN.
    let draw = |bump: bool| {
        let tri =
            TriangleArray::new(3, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
        tri.set_coordinates(
            0,
            &[
                Point3f::new(-0.5, -0.5, 0.0),
                Point3f::new(0.5, -0.5, 0.0),
                Point3f::new(0.0, 0.5, 0.0),
            ],
        )
        .unwrap();
        tri.set_normals(0, &[Vector3f::Z; 3]).unwrap();
        let app = Appearance::new();
        app.set_material(Material::new()).unwrap();
        if bump {
            app.set_bump_map(BumpMap::height_map(&image, 1.0).unwrap())
                .unwrap();
        }
        let root = BranchGroup::new();
        root.add_child(&Shape3D::new(Some(tri), Some(app))).unwrap();
        let light = DirectionalLight::new();
        light
            .set_influencing_bounds(Bounds::from(BoundingSphere::new(Point3d::ZERO, 100.0)))
            .unwrap();
        root.add_child(&light).unwrap();
        render(&universe(&root), 64, 64, "bump without texture coordinates").image
    };
    let (plain, bumped) = (draw(false), draw(true));
    assert_eq!(rgb(&bumped, 32, 40), rgb(&plain, 32, 40));
    assert!(!all_black(&bumped));
}

#[test]
fn image_formats_outside_java3ds_ten_and_cube_faces_outside_six_are_refused() {
    for format in [0, 11, -1] {
        let e = ImageComponent2D::new(format, 1, 1, vec![[0; 4]]);
        assert!(is_illegal(&e), "format {format}");
    }
    for format in 1..=10 {
        assert!(
            ImageComponent2D::new(format, 1, 1, vec![[0; 4]]).is_ok(),
            "format {format}"
        );
    }
    let cube = TextureCubeMap::new(Texture::BASE_LEVEL, Texture::RGB, 1).unwrap();
    let image = ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, 1, 1, vec![[0; 4]]).unwrap();
    assert!(is_illegal(&cube.set_image(0, 6, &image)));
    assert!(is_illegal(&TextureCubeMap::new(
        Texture::BASE_LEVEL,
        Texture::RGB,
        0
    )));
    assert!(is_illegal(&TexCoordGeneration::with_mode(7, 0)));
    let ta = TextureAttributes::new();
    let mut nan = Transform3D::new();
    nan.set_translation(Vector3f::new(f32::NAN, 0.0, 0.0));
    assert!(is_illegal(&ta.set_texture_transform(&nan)));
}

// ---------------------------------------------------------------------------------------------
// Values that would silently draw nothing

#[test]
fn look_at_without_a_frame_is_refused_and_leaves_the_matrix() {
    let (eye, center, up) = (DVec3::new(0.0, 0.0, 2.0), DVec3::ZERO, DVec3::Y);
    let mut t = Transform3D::new();
    t.look_at(eye, center, up).unwrap();
    assert_eq!(t.transform_point(DVec3::ZERO), DVec3::new(0.0, 0.0, -2.0));
    let before = t;
    for (eye, center, up, why) in [
        (eye, eye, up, "same point"),
        (eye, center, DVec3::Z, "parallel"),
        (eye, center, DVec3::new(0.0, 1e-9, -1.0), "parallel"),
        (eye, center, DVec3::ZERO, "up vector is zero"),
        (eye, DVec3::new(0.0, f64::NAN, 0.0), up, "finite"),
        (eye, center, DVec3::new(0.0, f64::INFINITY, 0.0), "finite"),
        (
            DVec3::splat(-1e308),
            DVec3::splat(1e308),
            up,
            "too far apart",
        ),
    ] {
        match t.look_at(eye, center, up) {
            Err(J3dError::IllegalArgument(m)) => assert!(m.contains(why), "{m}"),
            other => panic!("{eye} {center} {up}: {other:?}"),
        }
        assert_eq!(t, before);
    }
    // Huge but sound: up is only a direction.
    t.look_at(eye, center, DVec3::new(0.0, 1e300, 0.0)).unwrap();
    assert_eq!(t, before);
}

#[test]
fn interpolator_values_that_are_not_finite_are_refused() {
    let (alpha, tg, id) = (Alpha::new(), TransformGroup::new(), Transform3D::new());
    for bad in bad_floats() {
        for (a, b) in [(bad, 1.0), (0.0, bad)] {
            assert!(is_illegal(&RotationInterpolator::with_axis(
                &alpha, &tg, &id, a, b
            )));
            assert!(is_illegal(&PositionInterpolator::with_axis(
                &alpha, &tg, &id, a, b
            )));
            assert!(is_illegal(&ScaleInterpolator::with_axis(
                &alpha, &tg, &id, a, b
            )));
        }
    }
    let mut flat = Transform3D::new();
    flat.set_scale(0.0);
    let e = ScaleInterpolator::with_axis(&alpha, &tg, &flat, 0.1, 1.0)
        .err()
        .unwrap();
    assert!(
        e.to_string().contains("axisOfTransform has no inverse"),
        "{e}"
    );
    // A zero scale is a value, not a mistake.
    ScaleInterpolator::with_axis(&alpha, &tg, &id, 0.0, 1.0).unwrap();
}

#[test]
fn the_front_clip_plane_must_stay_nearer_than_the_back_one() {
    let v = View::new();
    let e = v.set_front_clip_distance(10.0).err().unwrap();
    assert!(
        e.to_string()
            .contains("front clip distance 10 must be nearer than the back clip distance 10"),
        "{e}"
    );
    assert!(is_illegal(&v.set_back_clip_distance(0.05)));
    // A back plane 0.5 virtual units away, nearer than the front one (0.1 m: 0.69 units on
    // the default screen).
    v.set_back_clip_policy(View::VIRTUAL_EYE).unwrap();
    assert!(is_illegal(&v.set_back_clip_distance(0.5)));
    assert_eq!(
        v.values().back_clip_distance,
        10.0,
        "a refused call changes nothing"
    );
    // A screen so narrow that 0.1 m is farther than 10 virtual units.
    let v = View::new();
    v.set_back_clip_policy(View::VIRTUAL_EYE).unwrap();
    let tiny = Screen3D {
        width_px: 1,
        height_px: 1,
        dpi: 90.0,
    };
    assert!(is_illegal(&v.set_screen(tiny)));
    // Moving both out in the order that keeps them apart works.
    let v = View::new();
    v.set_back_clip_distance(100.0).unwrap();
    v.set_front_clip_distance(20.0).unwrap();
    let f = v.frustum(64, 64, 1.0);
    assert!(f.near < f.far);
}

#[test]
fn fog_distances_beyond_single_precision_are_refused() {
    for (front, back) in [(-1e308, 1e308), (0.1, 1e39), (-3e38, 3e38), (f64::NAN, 1.0)] {
        let r = LinearFog::with_distances(Color3f::ZERO, front, back);
        assert!(is_illegal(&r), "{front} {back}");
    }
    LinearFog::with_distances(Color3f::ZERO, -1e30, 1e30).unwrap();
}

#[test]
fn texture_coordinates_and_transforms_without_a_fraction_are_refused() {
    let g = TriangleArray::new(
        3,
        GeometryArray::COORDINATES | GeometryArray::TEXTURE_COORDINATE_2,
    )
    .unwrap();
    let at = |s: f32| [TexCoord2f::ZERO, TexCoord2f::new(s, 0.0), TexCoord2f::ONE];
    for s in [3e38, -3e38, 16_777_217.0 * 2.0] {
        let e = g.set_texture_coordinates(0, &at(s)).err().unwrap();
        assert!(e.to_string().contains("value 1"), "{e}");
    }
    g.set_texture_coordinates(0, &at(16_777_216.0)).unwrap();
    let ta = TextureAttributes::new();
    for s in [1e300, 1e30, 2e7] {
        let mut t = Transform3D::new();
        t.set_scale(s);
        assert!(is_illegal(&ta.set_texture_transform(&t)), "{s}");
    }
    let mut t = Transform3D::new();
    t.set_scale(1000.0);
    ta.set_texture_transform(&t).unwrap();
}
