//! The pixel probe adds up to the pixel: for every lecture example and every shade model, the
//! probe's breakdown (emissive + ambient + each light's diffuse and specular, the vertex
//! colours mixed by the interpolation weights for Gouraud and flat shading, then texture and
//! fog) gives the colour the renderer drew, within rounding.

use glam::Vec3;
use j3d::core::*;
use j3d::lectures::LECTURES;
use j3d::render::{Equation, LightReach, PixelProbe, Shading, Snapshot};
use j3d::render::{RenderOptions, Renderer};
use j3d::utils::universe::SimpleUniverse;

const SIZE: u32 = 160;

fn snapshot(u: &SimpleUniverse, w: u32, h: u32, time_ms: f64) -> Snapshot {
    let errors = run_behaviors(u.get_locale(), u.get_viewer().get_view(), time_ms);
    assert!(errors.is_empty(), "{errors:?}");
    Snapshot::take(u.get_locale(), u.get_viewer().get_view(), w, h)
}

/// The equation's sums are its terms added up.
fn assert_terms_add_up(e: &Equation) {
    let diffuse: Vec3 = e
        .lights
        .iter()
        .filter_map(|l| l.term)
        .map(|t| t.diffuse)
        .sum();
    let specular: Vec3 = e
        .lights
        .iter()
        .filter_map(|l| l.term)
        .map(|t| t.specular)
        .sum();
    let primary = e.emissive + e.ambient + diffuse;
    assert!(
        (primary - e.sum.primary).abs().max_element() < 1e-5,
        "{primary} vs {}",
        e.sum.primary
    );
    assert!((specular - e.sum.specular).abs().max_element() < 1e-5);
    for l in &e.lights {
        assert_eq!(
            l.term.is_some(),
            l.reach == LightReach::Reaches && l.kind != "AmbientLight",
            "a term exactly for the lights that reach: {l:?}"
        );
    }
}

fn check(p: &PixelProbe) -> i32 {
    if let Some(e) = &p.at_pixel {
        assert_terms_add_up(e);
    }
    match &p.shading {
        Shading::Gouraud(v) => {
            for e in v.iter().filter_map(|v| v.equation.as_ref()) {
                assert_terms_add_up(e);
            }
        }
        Shading::Flat(v) => assert_terms_add_up(
            v.equation
                .as_ref()
                .expect("the provoking vertex is a mesh vertex"),
        ),
        _ => {}
    }
    let w: f32 = p.weights.iter().sum();
    assert!((w - 1.0).abs() < 1e-4, "weights {:?}", p.weights);
    let predicted = p.predicted_rgba8();
    (0..3)
        .map(|k| (predicted[k] as i32 - p.rendered[k] as i32).abs())
        .max()
        .unwrap()
}

#[test]
fn the_breakdown_adds_up_to_the_pixel_in_every_lecture_and_shade_model() {
    let mut probed = 0;
    for lecture in LECTURES.iter() {
        let u = (lecture.build)().unwrap();
        for shade in [
            None,
            Some(ShadeModel::Flat),
            Some(ShadeModel::Gouraud),
            Some(ShadeModel::Phong),
        ] {
            let mut r = Renderer::new(RenderOptions {
                shade_override: shade,
                ..RenderOptions::default()
            });
            let snap = snapshot(&u, SIZE, SIZE, 500.0);
            r.render_snapshot(&snap);
            let mut worst = (0, None);
            for y in (1..SIZE).step_by(4) {
                for x in (2..SIZE).step_by(4) {
                    let Some(p) = r.probe(&snap, x, y) else {
                        continue;
                    };
                    if p.blended || p.line_or_point {
                        continue;
                    }
                    probed += 1;
                    let d = check(&p);
                    if d > worst.0 {
                        worst = (d, Some((x, y, p.predicted_rgba8(), p.rendered)));
                    }
                }
            }
            assert!(
                worst.0 <= 1,
                "{} with {shade:?}: the probe predicts {:?}",
                lecture.id,
                worst.1
            );
        }
    }
    println!("{probed} pixels probed");
    // A guard against a probe that finds nothing (every lecture shows a lit surface).
    assert!(probed > 10_000, "only {probed} pixels probed");
}

/// One Phong-shaded square facing the viewer, lit by one point light straight in front.
fn lit_square(light: &Node, shade: i32) -> SimpleUniverse {
    let u = SimpleUniverse::new().unwrap();
    u.get_viewing_platform()
        .set_nominal_viewing_transform()
        .unwrap();
    let q = QuadArray::new(4, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
    q.set_coordinates(
        0,
        &[
            Point3f::new(-1.0, -1.0, 0.0),
            Point3f::new(1.0, -1.0, 0.0),
            Point3f::new(1.0, 1.0, 0.0),
            Point3f::new(-1.0, 1.0, 0.0),
        ],
    )
    .unwrap();
    q.set_normals(0, &[Vector3f::Z; 4]).unwrap();
    let app = Appearance::new();
    app.set_material(
        Material::with_colors(
            Color3f::new(0.2, 0.2, 0.2),
            Color3f::new(0.1, 0.0, 0.0),
            Color3f::new(0.6, 0.6, 0.6),
            Color3f::new(0.5, 0.5, 0.5),
            10.0,
        )
        .unwrap(),
    )
    .unwrap();
    app.set_coloring_attributes(ColoringAttributes::with_color(Color3f::ONE, shade).unwrap())
        .unwrap();
    let root = BranchGroup::new();
    let shape = Shape3D::new(Some(q), Some(app));
    shape.set_name("square");
    root.add_child(&shape).unwrap();
    root.add_child(light).unwrap();
    let far = AmbientLight::with_color(Color3f::ONE).unwrap();
    far.set_influencing_bounds(Bounds::from(BoundingSphere::new(
        Point3d::new(50.0, 0.0, 0.0),
        1.0,
    )))
    .unwrap();
    root.add_child(&far).unwrap();
    u.add_branch_graph(&root).unwrap();
    u
}

#[test]
fn a_point_light_in_front_of_the_centre_gives_the_hand_computed_terms() {
    let light = PointLight::with_position(
        Color3f::ONE,
        Point3f::new(0.0, 0.0, 1.0),
        Point3f::new(1.0, 0.5, 0.25),
    )
    .unwrap();
    light
        .set_influencing_bounds(Bounds::from(BoundingSphere::new(Point3d::ZERO, 10.0)))
        .unwrap();
    let u = lit_square(&light, ColoringAttributes::SHADE_PHONG);
    let snap = snapshot(&u, 200, 200, 0.0);
    let mut r = Renderer::default();
    r.render_snapshot(&snap);
    // Pixel (100, 100) has its centre half a pixel off the middle: world (0.01, −0.01, 0)
    // since 200 pixels span x ∈ [−1, 1] at z = 0 under the nominal view.
    let p = r
        .probe(&snap, 100, 100)
        .expect("the square covers the centre");
    assert_eq!(p.shape_name.as_deref(), Some("square"));
    assert_eq!(p.shade, ShadeModel::Phong);
    assert!(matches!(p.shading, Shading::PerPixel));
    let e = p.at_pixel.as_ref().unwrap();
    assert!((e.normal - Vec3::Z).length() < 1e-5);
    let point = &e.lights[0];
    assert_eq!(point.kind, "PointLight");
    assert_eq!(point.reach, LightReach::Reaches);
    // The ambient light sits 50 units away with bounds of radius 1: it does not reach.
    assert_eq!(e.lights[1].reach, LightReach::OutsideBounds);
    assert_eq!(e.ambient_light, Vec3::ZERO);
    let t = point.term.unwrap();
    // d = √(1 + 2·0.01²) ≈ 1.0001; att = 1/(1 + 0.5·d + 0.25·d²).
    let d = (1.0f64 + 2.0 * 0.01 * 0.01).sqrt();
    let att = 1.0 / (1.0 + 0.5 * d + 0.25 * d * d);
    assert!(
        (t.attenuation as f64 - att).abs() < 1e-4,
        "{}",
        t.attenuation
    );
    assert_eq!(t.spot, 1.0);
    let n_dot_l = 1.0 / d;
    assert!((t.n_dot_l as f64 - n_dot_l).abs() < 1e-4);
    assert!((t.diffuse.x as f64 - 0.6 * n_dot_l * att).abs() < 1e-4);
    // I = Ke + Kd·att·(n·l) + Ks·att·(n·h)^10 ≈ 0.1 + 0.6·0.571 + 0.5·0.571 = 0.729 (red).
    let expected_red = 0.1 + (0.6 * n_dot_l + 0.5) * att;
    assert!((p.predicted().x as f64 - expected_red).abs() < 1e-3);
    assert!((p.rendered[0] as f64 - expected_red * 255.0).abs() <= 1.0);
}

#[test]
fn gouraud_shows_the_vertex_equations_and_their_weights() {
    let light =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, -1.0)).unwrap();
    light
        .set_influencing_bounds(Bounds::from(BoundingSphere::new(Point3d::ZERO, 10.0)))
        .unwrap();
    let u = lit_square(&light, ColoringAttributes::SHADE_GOURAUD);
    let snap = snapshot(&u, 200, 200, 0.0);
    let mut r = Renderer::default();
    r.render_snapshot(&snap);
    let p = r.probe(&snap, 40, 150).unwrap();
    let Shading::Gouraud(v) = &p.shading else {
        panic!("{:?}", p.shading)
    };
    for v in v.iter() {
        let e = v.equation.as_ref().unwrap();
        // Every vertex sees the light head on: 0.1 + 0.6 and a full highlight 0.5, clamped
        // separately, as OpenGL's separate specular colour does.
        assert!((v.color.primary.x - 0.7).abs() < 1e-6);
        assert!((v.color.specular.x - 0.5).abs() < 1e-6);
        assert!((e.position.z + 2.414_213_5).abs() < 1e-4);
    }
    assert_eq!(p.rendered[0], 255);
    assert_eq!(p.predicted_rgba8()[0], 255);
    assert_eq!(r.probe(&snap, 0, 0).map(|p| p.shape), Some(0));
    assert!(r.probe(&snap, 200, 0).is_none(), "outside the canvas");
}
