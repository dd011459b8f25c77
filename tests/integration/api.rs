//! API behaviour that mirrors Java 3D 1.5.2 (JAVA3D-REFERENCE.md): defaults, capability
//! rules, live graph editing, Switch, SharedGroup/Link, Alpha and the interpolators.
//!
//! Expected values are written from the reference, not from the implementation.

use crate::common::universe;
use glam::{DMat4, DVec3};
use j3d::core::*;
use j3d::render::Renderer;
use j3d::utils::geometry::{Primitive, Sphere};
use j3d::utils::universe::SimpleUniverse;
use proptest::prelude::*;
use std::f32::consts::{PI, TAU};
use std::f64::consts::PI as PI64;

/// `cases` random cases, and no regression files written next to the tests.
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------------------------------------
// Helpers

struct Shot {
    image: image::RgbaImage,
    warnings: Vec<String>,
}

fn render_at(u: &SimpleUniverse, w: u32, h: u32, t_ms: f64) -> Shot {
    let mut r = Renderer::default();
    let f = r
        .render(u.get_locale(), u.get_viewer().get_view(), w, h, t_ms)
        .unwrap();
    Shot {
        image: f.image.clone(),
        warnings: f.warnings.clone(),
    }
}

fn rgb(img: &image::RgbaImage, x: u32, y: u32) -> [u8; 3] {
    let p = img.get_pixel(x, y);
    [p[0], p[1], p[2]]
}

/// An unlit, double-sided quad [x0, x1] × [y0, y1] at z = 0 in `color`.
fn quad(x0: f32, y0: f32, x1: f32, y1: f32, color: Color3f) -> Shape3D {
    let g = QuadArray::new(4, GeometryArray::COORDINATES).unwrap();
    g.set_coordinates(
        0,
        &[
            Point3f::new(x0, y0, 0.0),
            Point3f::new(x1, y0, 0.0),
            Point3f::new(x1, y1, 0.0),
            Point3f::new(x0, y1, 0.0),
        ],
    )
    .unwrap();
    let app = Appearance::new();
    app.set_coloring_attributes(
        ColoringAttributes::with_color(color, ColoringAttributes::SHADE_FLAT).unwrap(),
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
    Shape3D::new(Some(g), Some(app))
}

const RED: [u8; 3] = [255, 0, 0];
const GREEN: [u8; 3] = [0, 255, 0];
const WHITE: [u8; 3] = [255, 255, 255];
const BLACK: [u8; 3] = [0, 0, 0];

fn red() -> Color3f {
    Color3f::new(1.0, 0.0, 0.0)
}
fn green() -> Color3f {
    Color3f::new(0.0, 1.0, 0.0)
}

/// Pixel column of world x (at z = 0, nominal view) on a canvas `w` wide.
fn col(x: f64, w: u32) -> u32 {
    ((x + 1.0) * 0.5 * w as f64) as u32
}

/// Pixel row of world y (at z = 0, nominal view) on a `w × h` canvas.
fn row(y: f64, w: u32, h: u32) -> u32 {
    // The horizontal extent is [−1, 1]; vertically it is scaled by h/w.
    let yn = y * w as f64 / h as f64;
    ((1.0 - yn) * 0.5 * h as f64) as u32
}

fn everywhere() -> Bounds {
    BoundingSphere::new(Point3d::ZERO, 100.0).into()
}

fn max_diff(a: DMat4, b: DMat4) -> f64 {
    a.to_cols_array()
        .iter()
        .zip(b.to_cols_array().iter())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Java's rotY as a row-major matrix: rows `[c 0 s; 0 1 0; −s 0 c]`.
fn java_rot_y(a: f64) -> Transform3D {
    let (s, c) = a.sin_cos();
    Transform3D::from_row_major([
        c, 0.0, s, 0.0, //
        0.0, 1.0, 0.0, 0.0, //
        -s, 0.0, c, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    ])
}

/// Java's rotZ: rows `[c −s 0; s c 0; 0 0 1]`.
fn java_rot_z(a: f64) -> Transform3D {
    let (s, c) = a.sin_cos();
    Transform3D::from_row_major([
        c, -s, 0.0, 0.0, //
        s, c, 0.0, 0.0, //
        0.0, 0.0, 1.0, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    ])
}

// ---------------------------------------------------------------------------------------------
// Defaults

#[test]
fn material_defaults() {
    let m = Material::new().values();
    assert_eq!(m.ambient, Color3f::splat(0.2));
    assert_eq!(m.emissive, Color3f::ZERO);
    assert_eq!(m.diffuse, Color3f::ONE);
    assert_eq!(m.specular, Color3f::ONE);
    assert_eq!(m.shininess, 64.0);
    assert!(m.lighting_enable);
    assert_eq!(m.color_target, Material::DIFFUSE);
    assert_eq!(
        (
            Material::AMBIENT,
            Material::EMISSIVE,
            Material::DIFFUSE,
            Material::SPECULAR,
            Material::AMBIENT_AND_DIFFUSE
        ),
        (0, 1, 2, 3, 4)
    );
    // The five-argument constructor takes ambient, emissive, diffuse, specular, in that order.
    let m = Material::with_colors(
        Color3f::new(0.1, 0.0, 0.0),
        Color3f::new(0.0, 0.2, 0.0),
        Color3f::new(0.0, 0.0, 0.3),
        Color3f::new(0.4, 0.4, 0.4),
        7.0,
    )
    .unwrap()
    .values();
    assert_eq!(m.ambient, Color3f::new(0.1, 0.0, 0.0));
    assert_eq!(m.emissive, Color3f::new(0.0, 0.2, 0.0));
    assert_eq!(m.diffuse, Color3f::new(0.0, 0.0, 0.3));
    assert_eq!(m.specular, Color3f::splat(0.4));
    assert_eq!(m.shininess, 7.0);
}

#[test]
fn light_defaults() {
    let d = DirectionalLight::new();
    assert_eq!(
        d.kind(),
        LightKind::Directional {
            direction: Vector3f::new(0.0, 0.0, -1.0)
        }
    );
    let v = d.values();
    assert!(v.enable);
    assert_eq!(v.color, Color3f::ONE);
    assert!(
        v.influencing_bounds.is_none(),
        "a light reaches nothing by default"
    );
    assert!(v.scopes.is_empty());

    assert_eq!(
        PointLight::new().kind(),
        LightKind::Point {
            position: Point3f::ZERO,
            attenuation: Point3f::new(1.0, 0.0, 0.0)
        }
    );
    assert_eq!(
        SpotLight::new().kind(),
        LightKind::Spot {
            position: Point3f::ZERO,
            attenuation: Point3f::new(1.0, 0.0, 0.0),
            direction: Vector3f::new(0.0, 0.0, -1.0),
            spread_angle: PI,
            concentration: 0.0,
        }
    );
    assert_eq!(AmbientLight::new().values().color, Color3f::ONE);
    assert_eq!(AmbientLight::new().kind(), LightKind::Ambient);
}

#[test]
fn primitive_view_and_universe_defaults() {
    let s = Sphere::new().unwrap();
    assert_eq!(s.get_divisions(), 16);
    assert_eq!(Sphere::DEFAULT_DIVISIONS, 16);
    assert_eq!(s.get_radius(), 1.0);
    assert_eq!(s.get_num_triangles(), 128);
    assert_eq!(s.get_num_vertices(), 192);
    assert_eq!(
        s.get_primitive_flags() & Primitive::GENERATE_NORMALS,
        Primitive::GENERATE_NORMALS
    );

    let v = View::new().values();
    assert_eq!(v.field_of_view, PI64 / 4.0);
    assert_eq!(v.projection_policy, View::PERSPECTIVE_PROJECTION);
    assert_eq!(v.front_clip_distance, 0.1);
    assert_eq!(v.back_clip_distance, 10.0);
    assert_eq!(v.front_clip_policy, View::PHYSICAL_EYE);
    assert_eq!(v.back_clip_policy, View::PHYSICAL_EYE);
    assert!(!v.local_eye_lighting);
    assert_eq!(v.transparency_sorting_policy, View::TRANSPARENCY_SORT_NONE);
    assert!(v.depth_buffer_freeze_transparent);
    // In virtual-world units on the default 1024-pixel, 90-dpi screen: 0.692 and 69.2.
    let f = View::new().frustum(700, 700, 1.0);
    let ws = 1024.0 * 0.0254 / 90.0;
    assert!((f.near - 0.2 / ws).abs() < 1e-12, "{}", f.near);
    assert!((f.far - 20.0 / ws).abs() < 1e-9, "{}", f.far);
    assert!((f.half_width - (PI64 / 8.0).tan()).abs() < 1e-15);
    // A square canvas: equal extents; 700 × 350 halves the vertical one.
    assert_eq!(f.half_height, f.half_width);
    let f2 = View::new().frustum(700, 350, 1.0);
    assert!((f2.half_height - f2.half_width * 0.5).abs() < 1e-15);
    assert_eq!(ViewPlatform::ACTIVATION_RADIUS, 62.0);

    // SimpleUniverse does not move the viewer until set_nominal_viewing_transform.
    let u = SimpleUniverse::new().unwrap();
    let vpt = u.get_viewing_platform().get_view_platform_transform();
    assert_eq!(vpt.get_transform().unwrap(), Transform3D::new());
    u.get_viewing_platform()
        .set_nominal_viewing_transform()
        .unwrap();
    let z = vpt.get_transform().unwrap().get_translation();
    assert!(
        (z - DVec3::new(0.0, 0.0, 1.0 + 2f64.sqrt())).length() < 1e-12,
        "{z:?}"
    );
}

#[test]
fn field_of_view_spans_the_canvas_width() {
    // After the nominal viewing transform, x ∈ [−1, 1] at z = 0 is exactly the width.
    let root = BranchGroup::new();
    root.add_child(&quad(-1.0, -0.1, 1.0, 0.1, Color3f::ONE))
        .unwrap();
    root.add_child(&quad(1.0, 0.2, 1.5, 0.3, Color3f::ONE))
        .unwrap();
    root.add_child(&quad(-1.5, 0.2, -1.0, 0.3, Color3f::ONE))
        .unwrap();
    let u = universe(&root);
    let (w, h) = (64, 48);
    let shot = render_at(&u, w, h, 0.0);
    for x in 0..w {
        assert_eq!(rgb(&shot.image, x, h / 2), WHITE, "column {x}");
        assert_eq!(rgb(&shot.image, x, row(0.25, w, h)), BLACK, "column {x}");
    }
    // The vertical extent is the horizontal one times h/w: y = ±0.75 at the edges, so the
    // top row's centre sees y = 0.75·(1 − 1/48) = 0.734.
    let top = |y0: f32| {
        let root = BranchGroup::new();
        root.add_child(&quad(-0.5, y0, 0.5, 0.9, Color3f::ONE))
            .unwrap();
        rgb(&render_at(&universe(&root), w, h, 0.0).image, 32, 0)
    };
    assert_eq!(top(0.72), WHITE);
    assert_eq!(top(0.75), BLACK);
}

#[test]
fn component_and_node_defaults() {
    let tg = TransformGroup::new();
    assert_eq!(tg.get_transform().unwrap(), Transform3D::new());
    assert!(tg.get_capability(TransformGroup::ALLOW_TRANSFORM_READ));
    assert!(!tg.get_capability(TransformGroup::ALLOW_TRANSFORM_WRITE));
    assert!(tg.get_capability(BranchGroup::ALLOW_CHILDREN_READ));
    assert!(!tg.get_capability(BranchGroup::ALLOW_CHILDREN_WRITE));
    assert!(!tg.get_capability(BranchGroup::ALLOW_CHILDREN_EXTEND));
    assert!(!BranchGroup::new().get_capability(BranchGroup::ALLOW_DETACH));
    assert_eq!(Switch::new().get_which_child(), Switch::CHILD_NONE);
    assert_eq!((Switch::CHILD_NONE, Switch::CHILD_ALL), (-1, -2));
    let s = Shape3D::default();
    assert!(s.get_capability(Shape3D::ALLOW_GEOMETRY_READ));
    assert!(s.get_capability(Shape3D::ALLOW_APPEARANCE_READ));
    assert!(!s.get_capability(Shape3D::ALLOW_APPEARANCE_WRITE));
    let l = DirectionalLight::new();
    assert!(l.get_capability(Light::ALLOW_STATE_READ));
    assert!(!l.get_capability(Light::ALLOW_STATE_WRITE));
    assert!(Material::new().get_capability(Material::ALLOW_COMPONENT_READ));
    assert!(!Material::new().get_capability(Material::ALLOW_COMPONENT_WRITE));

    let b = Background::new().values();
    assert_eq!(b.color, Color3f::ZERO);
    assert!(b.application_bounds.is_none());
    let ca = ColoringAttributes::new().values();
    assert_eq!(ca.color, Color3f::ONE);
    assert_eq!(ca.shade_model, ColoringAttributes::SHADE_GOURAUD);
    let pa = PolygonAttributes::new().values();
    assert_eq!(pa.polygon_mode, PolygonAttributes::POLYGON_FILL);
    assert_eq!(pa.cull_face, PolygonAttributes::CULL_BACK);
    assert!(!pa.back_face_normal_flip);
    assert_eq!((pa.polygon_offset, pa.polygon_offset_factor), (0.0, 0.0));
    let ra = RenderingAttributes::new().values();
    assert!(ra.depth_buffer_enable && ra.depth_buffer_write_enable && ra.visible);
    assert!(!ra.ignore_vertex_colors);
    let ta = TransparencyAttributes::new().values();
    assert_eq!(ta.mode, TransparencyAttributes::NONE);
    assert_eq!(ta.transparency, 0.0);
    assert_eq!(ta.src_blend, TransparencyAttributes::BLEND_SRC_ALPHA);
    assert_eq!(
        ta.dst_blend,
        TransparencyAttributes::BLEND_ONE_MINUS_SRC_ALPHA
    );
    let app = Appearance::new().values();
    assert!(app.material.is_none());
    assert!(app.coloring_attributes.is_none());
    assert!(app.polygon_attributes.is_none());
    assert!(app.rendering_attributes.is_none());
    assert!(app.transparency_attributes.is_none());

    let bs = BoundingSphere::default();
    assert_eq!((bs.center, bs.radius), (Point3d::ZERO, 1.0));
    let bb = BoundingBox::default();
    assert_eq!(
        (bb.lower, bb.upper),
        (Point3d::splat(-1.0), Point3d::splat(1.0))
    );
    assert_eq!(BoundingPolytope::default().planes().len(), 6);

    let a = Alpha::new().values();
    assert_eq!(a.loop_count, -1);
    assert_eq!(a.mode, Alpha::INCREASING_ENABLE);
    assert_eq!(a.increasing_duration, 1000);
    assert_eq!(
        (
            a.trigger_time,
            a.phase_delay,
            a.increasing_ramp,
            a.at_one_duration,
            a.decreasing_duration,
            a.decreasing_ramp,
            a.at_zero_duration,
            a.start_time
        ),
        (0, 0, 0, 0, 0, 0, 0, 0)
    );
    assert!(!Alpha::new().is_paused());

    let tg = TransformGroup::new();
    let r = RotationInterpolator::new(&Alpha::new(), &tg);
    match r.interpolator() {
        InterpolatorKind::Rotation {
            axis,
            min_angle,
            max_angle,
        } => {
            assert_eq!(axis, Transform3D::new());
            assert_eq!((min_angle, max_angle), (0.0, TAU));
        }
        other => panic!("{other:?}"),
    }
    assert!(r.get_enable());
    assert!(r.get_target().unwrap().ptr_eq(&tg));
    match PositionInterpolator::new(&Alpha::new(), &tg).interpolator() {
        InterpolatorKind::Position { start, end, .. } => assert_eq!((start, end), (0.0, 1.0)),
        other => panic!("{other:?}"),
    }
    match ScaleInterpolator::new(&Alpha::new(), &tg).interpolator() {
        InterpolatorKind::Scale {
            min_scale,
            max_scale,
            ..
        } => assert_eq!((min_scale, max_scale), (0.1, 1.0)),
        other => panic!("{other:?}"),
    }
}

// ---------------------------------------------------------------------------------------------
// Capability rules

#[test]
fn not_live_objects_need_no_capabilities() {
    let tg = TransformGroup::new();
    tg.set_transform(&Transform3D::translation(DVec3::X))
        .unwrap();
    let l = DirectionalLight::new();
    l.set_enable(false).unwrap();
    l.set_color(Color3f::splat(0.5)).unwrap();
    let m = Material::new();
    m.set_diffuse_color(Color3f::splat(0.3)).unwrap();
    let app = Appearance::new();
    app.set_material(m).unwrap();
    let s = Shape3D::default();
    s.set_appearance(Some(app)).unwrap();
    let sw = Switch::new();
    sw.set_which_child(Switch::CHILD_ALL).unwrap();
    let g = Group::new();
    g.add_child(&s).unwrap();
    g.remove_child(0).unwrap();
    // Every write took effect, and the reads need no capability either.
    assert_eq!(tg.get_transform().unwrap().get_translation(), DVec3::X);
    assert!(!l.get_enable().unwrap());
    assert_eq!(l.get_color().unwrap(), Color3f::splat(0.5));
    let app = s.get_appearance().unwrap().unwrap();
    assert_eq!(
        app.get_material().unwrap().unwrap().values().diffuse,
        Color3f::splat(0.3)
    );
    assert_eq!(sw.get_which_child(), Switch::CHILD_ALL);
    assert_eq!(g.num_children().unwrap(), 0);
}

#[test]
fn live_objects_check_their_capabilities() {
    let tg = TransformGroup::new();
    let l_on = DirectionalLight::new();
    l_on.set_capability(Light::ALLOW_STATE_WRITE).unwrap();
    let l_off = DirectionalLight::new();
    let m_rw = Material::new();
    m_rw.set_capability(Material::ALLOW_COMPONENT_WRITE)
        .unwrap();
    let m_ro = Material::new();
    let app = Appearance::new();
    app.set_material(m_ro.clone()).unwrap();
    let s = Shape3D::new(None, Some(app.clone()));
    let sw = Switch::new();
    let root = BranchGroup::new();
    root.add_child(&tg).unwrap();
    root.add_child(&l_on).unwrap();
    root.add_child(&l_off).unwrap();
    root.add_child(&s).unwrap();
    root.add_child(&Shape3D::new(
        None,
        Some({
            let a = Appearance::new();
            a.set_material(m_rw.clone()).unwrap();
            a
        }),
    ))
    .unwrap();
    root.add_child(&sw).unwrap();
    let _u = universe(&root);

    let not_set = |r: Result<()>| matches!(r, Err(J3dError::CapabilityNotSet(_)));
    assert!(not_set(
        tg.set_transform(&Transform3D::translation(DVec3::X))
    ));
    assert!(tg.get_transform().is_ok(), "reads are allowed by default");
    assert!(not_set(l_off.set_enable(false)));
    assert_eq!(l_off.get_enable(), Ok(true));
    l_on.set_enable(false).unwrap();
    assert_eq!(l_on.get_enable(), Ok(false));
    assert!(not_set(l_off.set_color(Color3f::ZERO)));
    assert!(not_set(l_off.set_influencing_bounds(everywhere())));
    assert!(not_set(m_ro.set_diffuse_color(Color3f::ZERO)));
    assert!(not_set(m_ro.set_shininess(3.0)));
    assert!(m_ro.get().is_ok());
    m_rw.set_diffuse_color(Color3f::new(0.0, 0.0, 1.0)).unwrap();
    assert!(not_set(app.set_material(Material::new())));
    assert!(app.get_material().unwrap().is_some());
    assert!(not_set(s.set_appearance(None)));
    assert!(not_set(s.set_geometry(None)));
    assert!(not_set(sw.set_which_child(0)));
    assert_eq!(sw.get_which_child(), Switch::CHILD_NONE);
    assert!(not_set(root.remove_child(0)));
    assert!(not_set(root.add_child(&BranchGroup::new())));
    assert!(root.num_children().is_ok());

    // compile() of a live BranchGroup is restricted.
    assert!(matches!(root.compile(), Err(J3dError::RestrictedAccess(_))));
}

#[test]
fn compiled_objects_check_capabilities_too() {
    let bg = BranchGroup::new();
    let tg_rw = TransformGroup::new();
    tg_rw
        .set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)
        .unwrap();
    let tg_ro = TransformGroup::new();
    bg.add_child(&tg_rw).unwrap();
    bg.add_child(&tg_ro).unwrap();
    bg.compile().unwrap();
    bg.compile().unwrap(); // a second call does nothing
    assert!(tg_ro.is_compiled() && !tg_ro.is_live());
    assert!(matches!(
        tg_ro.set_transform(&Transform3D::translation(DVec3::Y)),
        Err(J3dError::CapabilityNotSet(_))
    ));
    tg_rw
        .set_transform(&Transform3D::translation(DVec3::Y))
        .unwrap();
}

#[test]
fn locale_remove_branch_graph_needs_allow_detach_even_when_not_live() {
    let u = SimpleUniverse::new().unwrap();
    let bg = BranchGroup::new();
    assert!(matches!(
        u.get_locale().remove_branch_graph(&bg),
        Err(J3dError::CapabilityNotSet(_))
    ));
    u.add_branch_graph(&bg).unwrap();
    assert!(matches!(
        u.get_locale().remove_branch_graph(&bg),
        Err(J3dError::CapabilityNotSet(_))
    ));
    assert!(bg.is_live());
}

// ---------------------------------------------------------------------------------------------
// Live graph editing

#[test]
fn branch_groups_detach_and_reattach_on_a_live_graph() {
    let root = BranchGroup::new();
    root.set_capability(BranchGroup::ALLOW_CHILDREN_WRITE)
        .unwrap();
    root.set_capability(BranchGroup::ALLOW_CHILDREN_EXTEND)
        .unwrap();
    root.set_capability(BranchGroup::ALLOW_DETACH).unwrap();
    let part = BranchGroup::new();
    part.set_capability(BranchGroup::ALLOW_DETACH).unwrap();
    part.add_child(&quad(-0.3, -0.3, 0.3, 0.3, red())).unwrap();
    let fixed = BranchGroup::new(); // no ALLOW_DETACH
    fixed.add_child(&quad(0.5, 0.5, 0.9, 0.7, green())).unwrap();
    root.add_child(&part).unwrap();
    root.add_child(&fixed).unwrap();
    let u = universe(&root);
    let (w, h) = (64, 64);
    let centre = (32, 32);
    let corner = (col(0.7, w), row(0.6, w, h));
    let shot = render_at(&u, w, h, 0.0);
    assert_eq!(rgb(&shot.image, centre.0, centre.1), RED);
    assert_eq!(rgb(&shot.image, corner.0, corner.1), GREEN);

    // detach(): gone from the graph and from the picture.
    part.detach().unwrap();
    assert!(!part.is_live());
    assert!(part.get_parent().is_none());
    assert_eq!(root.num_children().unwrap(), 1);
    let shot = render_at(&u, w, h, 0.0);
    assert_eq!(rgb(&shot.image, centre.0, centre.1), BLACK);
    assert_eq!(rgb(&shot.image, corner.0, corner.1), GREEN);

    // Re-attached (the root has ALLOW_CHILDREN_EXTEND): back in the picture.
    root.add_child(&part).unwrap();
    assert!(part.is_live());
    assert_eq!(
        rgb(&render_at(&u, w, h, 0.0).image, centre.0, centre.1),
        RED
    );

    // removeChild(Node) and removeChild(int) need ALLOW_CHILDREN_WRITE (set) and the
    // child's ALLOW_DETACH.
    root.remove_child_node(&part).unwrap();
    assert!(!part.is_live());
    assert_eq!(
        rgb(&render_at(&u, w, h, 0.0).image, centre.0, centre.1),
        BLACK
    );
    let i = root.index_of_child(&fixed).unwrap().unwrap();
    assert!(matches!(
        root.remove_child(i),
        Err(J3dError::CapabilityNotSet(_))
    ));
    assert!(matches!(fixed.detach(), Err(J3dError::CapabilityNotSet(_))));
    assert!(fixed.is_live());
    assert_eq!(
        rgb(&render_at(&u, w, h, 0.0).image, corner.0, corner.1),
        GREEN
    );

    // The whole branch graph leaves the Locale.
    let n = u.get_locale().num_branch_graphs();
    u.get_locale().remove_branch_graph(&root).unwrap();
    assert_eq!(u.get_locale().num_branch_graphs(), n - 1);
    assert!(!root.is_live() && !fixed.is_live());
    let shot = render_at(&u, w, h, 0.0);
    assert!(
        shot.image
            .pixels()
            .all(|p| p[0] == 0 && p[1] == 0 && p[2] == 0)
    );
    // And it can be attached again.
    u.add_branch_graph(&root).unwrap();
    assert_eq!(
        rgb(&render_at(&u, w, h, 0.0).image, corner.0, corner.1),
        GREEN
    );
}

#[test]
fn detach_needs_the_parents_children_write() {
    let root = BranchGroup::new(); // no ALLOW_CHILDREN_WRITE
    let part = BranchGroup::new();
    part.set_capability(BranchGroup::ALLOW_DETACH).unwrap();
    root.add_child(&part).unwrap();
    let _u = universe(&root);
    assert!(matches!(part.detach(), Err(J3dError::CapabilityNotSet(_))));
    assert!(part.is_live());
    assert_eq!(root.num_children().unwrap(), 1);
}

/// In Java 3D a node component is live while a live node uses it; once its branch is
/// detached it is no longer live and its setters work without capabilities.
#[test]
fn components_of_a_detached_branch_are_no_longer_live() {
    let root = BranchGroup::new();
    root.set_capability(BranchGroup::ALLOW_CHILDREN_WRITE)
        .unwrap();
    let part = BranchGroup::new();
    part.set_capability(BranchGroup::ALLOW_DETACH).unwrap();
    let m = Material::new();
    let app = Appearance::new();
    app.set_material(m.clone()).unwrap();
    part.add_child(&Shape3D::new(None, Some(app))).unwrap();
    root.add_child(&part).unwrap();
    let _u = universe(&root);
    assert!(m.is_live());
    part.detach().unwrap();
    assert!(
        !m.is_live(),
        "the material of a detached branch is still live"
    );
    m.set_diffuse_color(Color3f::ZERO).unwrap();
}

#[test]
fn removing_a_child_that_was_never_live_keeps_shared_components_live() {
    // One Material used by a live shape and by a shape in a group that is not live.
    let m = Material::new();
    let shape = || {
        let app = Appearance::new();
        app.set_material(m.clone()).unwrap();
        Shape3D::new(None, Some(app))
    };
    let root = BranchGroup::new();
    root.add_child(&shape()).unwrap();
    let _u = universe(&root);
    let g = Group::new();
    g.add_child(&shape()).unwrap();
    g.remove_child(0).unwrap();
    assert!(m.is_live());
    assert!(matches!(
        m.set_diffuse_color(Color3f::ZERO),
        Err(J3dError::CapabilityNotSet(_))
    ));
}

#[test]
fn a_branch_graph_detached_and_added_again_is_listed_once() {
    let u = SimpleUniverse::new().unwrap();
    // The SimpleUniverse's own view branch is one graph already.
    let views = u.get_locale().num_branch_graphs();
    let bg = BranchGroup::new();
    bg.set_capability(BranchGroup::ALLOW_DETACH).unwrap();
    u.add_branch_graph(&bg).unwrap();
    bg.detach().unwrap();
    u.add_branch_graph(&bg).unwrap();
    assert_eq!(u.get_locale().num_branch_graphs(), views + 1);
    assert_eq!(u.get_locale().roots().len(), views + 1);
}

#[test]
fn a_locale_removes_only_its_own_branch_graphs() {
    let (a, b) = (
        SimpleUniverse::new().unwrap(),
        SimpleUniverse::new().unwrap(),
    );
    let bg = BranchGroup::new();
    bg.set_capability(BranchGroup::ALLOW_DETACH).unwrap();
    a.add_branch_graph(&bg).unwrap();
    assert!(matches!(
        b.get_locale().remove_branch_graph(&bg),
        Err(J3dError::IllegalArgument(_))
    ));
    assert!(bg.is_live());
    a.get_locale().remove_branch_graph(&bg).unwrap();
    assert!(!bg.is_live());
}

#[test]
fn insert_child_needs_children_write_and_add_child_children_extend() {
    let extend_only = BranchGroup::new();
    extend_only
        .set_capability(BranchGroup::ALLOW_CHILDREN_EXTEND)
        .unwrap();
    let write_only = BranchGroup::new();
    write_only
        .set_capability(BranchGroup::ALLOW_CHILDREN_WRITE)
        .unwrap();
    let _u = (universe(&extend_only), universe(&write_only));
    assert!(matches!(
        extend_only.insert_child(&BranchGroup::new(), 0),
        Err(J3dError::CapabilityNotSet(_))
    ));
    extend_only.add_child(&BranchGroup::new()).unwrap();
    write_only.insert_child(&BranchGroup::new(), 0).unwrap();
    assert!(matches!(
        write_only.add_child(&BranchGroup::new()),
        Err(J3dError::CapabilityNotSet(_))
    ));
}

// ---------------------------------------------------------------------------------------------
// Switch and SharedGroup

#[test]
fn switch_selects_what_is_drawn() {
    let sw = Switch::new();
    sw.set_capability(Switch::ALLOW_SWITCH_WRITE).unwrap();
    sw.add_child(&quad(-0.8, -0.2, -0.2, 0.2, red())).unwrap();
    sw.add_child(&quad(0.2, -0.2, 0.8, 0.2, green())).unwrap();
    let root = BranchGroup::new();
    root.add_child(&sw).unwrap();
    let u = universe(&root);
    let (w, h) = (64, 32);
    let (l, r, y) = (col(-0.5, w), col(0.5, w), h / 2);
    let probe = || {
        let s = render_at(&u, w, h, 0.0);
        (rgb(&s.image, l, y), rgb(&s.image, r, y))
    };
    assert_eq!(probe(), (BLACK, BLACK), "CHILD_NONE is the default");
    sw.set_which_child(0).unwrap();
    assert_eq!(probe(), (RED, BLACK));
    sw.set_which_child(1).unwrap();
    assert_eq!(probe(), (BLACK, GREEN));
    sw.set_which_child(Switch::CHILD_ALL).unwrap();
    assert_eq!(probe(), (RED, GREEN));
    sw.set_which_child(2).unwrap(); // past the children: nothing
    assert_eq!(probe(), (BLACK, BLACK));
    sw.set_which_child(Switch::CHILD_NONE).unwrap();
    assert_eq!(probe(), (BLACK, BLACK));
}

#[test]
fn shared_group_is_drawn_at_every_link() {
    let sg = SharedGroup::new();
    sg.add_child(&quad(-0.2, -0.2, 0.2, 0.2, red())).unwrap();
    let root = BranchGroup::new();
    let mut links = Vec::new();
    for x in [-0.5, 0.5] {
        let tg = TransformGroup::with_transform(&Transform3D::translation(DVec3::new(x, 0.0, 0.0)))
            .unwrap();
        let link = Link::new(&sg);
        tg.add_child(&link).unwrap();
        root.add_child(&tg).unwrap();
        links.push(link);
    }
    assert!(links[0].get_shared_group().unwrap().ptr_eq(&sg));
    let u = universe(&root);
    assert!(sg.is_live());
    let (w, h) = (64, 32);
    let s = render_at(&u, w, h, 0.0);
    assert_eq!(rgb(&s.image, col(-0.5, w), h / 2), RED);
    assert_eq!(rgb(&s.image, col(0.5, w), h / 2), RED);
    assert_eq!(rgb(&s.image, 32, h / 2), BLACK);
    // The one SharedGroup is shared, not copied: a Switch in it affects both instances.
    let sg2 = SharedGroup::new();
    let sw = Switch::with_which_child(0);
    sw.set_capability(Switch::ALLOW_SWITCH_WRITE).unwrap();
    sw.add_child(&quad(-0.2, -0.2, 0.2, 0.2, green())).unwrap();
    sg2.add_child(&sw).unwrap();
    let root2 = BranchGroup::new();
    for x in [-0.5, 0.5] {
        let tg = TransformGroup::with_transform(&Transform3D::translation(DVec3::new(x, 0.0, 0.0)))
            .unwrap();
        tg.add_child(&Link::new(&sg2)).unwrap();
        root2.add_child(&tg).unwrap();
    }
    let u2 = universe(&root2);
    let s = render_at(&u2, w, h, 0.0);
    assert_eq!(rgb(&s.image, col(-0.5, w), h / 2), GREEN);
    assert_eq!(rgb(&s.image, col(0.5, w), h / 2), GREEN);
    sw.set_which_child(Switch::CHILD_NONE).unwrap();
    let s = render_at(&u2, w, h, 0.0);
    assert_eq!(rgb(&s.image, col(-0.5, w), h / 2), BLACK);
    assert_eq!(rgb(&s.image, col(0.5, w), h / 2), BLACK);
}

// ---------------------------------------------------------------------------------------------
// Alpha

/// The alpha parameters (milliseconds).
#[derive(Clone, Copy, Debug)]
struct AlphaParams {
    loops: i32,
    mode: i32,
    trigger: i64,
    delay: i64,
    inc: i64,
    inc_ramp: i64,
    one: i64,
    dec: i64,
    dec_ramp: i64,
    zero: i64,
}

impl AlphaParams {
    fn alpha(&self) -> Alpha {
        Alpha::with_phases(
            self.loops,
            self.mode,
            self.trigger,
            self.delay,
            self.inc,
            self.inc_ramp,
            self.one,
            self.dec,
            self.dec_ramp,
            self.zero,
        )
        .unwrap()
    }
}

/// R(dt, D, r) of JAVA3D-REFERENCE.md §7.2.
fn ramp_curve(dt: f64, d: f64, r: f64) -> f64 {
    if r == 0.0 {
        return dt / d;
    }
    let a = 1.0 / (r * (d - r));
    if dt < r {
        0.5 * a * dt * dt
    } else if dt < d - r {
        0.5 * a * r * r + a * r * (dt - r)
    } else {
        1.0 - 0.5 * a * (d - dt) * (d - dt)
    }
}

/// Java 3D's alpha value at `t_ms` (start time 0), transcribed from §7.2 case by case.
#[allow(clippy::if_same_then_else)]
fn reference_alpha(p: &AlphaParams, t_ms: f64) -> f64 {
    let s = |ms: i64| ms as f64 * 0.001;
    let t = t_ms * 0.001;
    let t0 = s(p.trigger + p.delay);
    let (inc, one, dec, zero) = (s(p.inc), s(p.one), s(p.dec), s(p.zero));
    let ri = s(p.inc_ramp).min(inc / 2.0);
    let rd = s(p.dec_ramp).min(dec / 2.0);
    let has_inc = p.mode & 1 != 0;
    let has_dec = p.mode & 2 != 0;
    let period = if has_inc { inc + one } else { 0.0 } + if has_dec { dec + zero } else { 0.0 };
    let finite = p.loops != -1;
    let stop = t0 + p.loops.max(0) as f64 * period;
    let dt = (t - t0).rem_euclid(period);
    match (has_inc, has_dec) {
        (true, false) => {
            if t <= t0 {
                0.0
            } else if finite && t >= stop {
                1.0
            } else if dt >= inc {
                1.0
            } else {
                ramp_curve(dt, inc, ri)
            }
        }
        (false, true) => {
            if t <= t0 {
                1.0
            } else if finite && t >= stop {
                0.0
            } else if dt >= dec {
                0.0
            } else {
                1.0 - ramp_curve(dt, dec, rd)
            }
        }
        _ => {
            if t <= t0 || (finite && t >= stop) {
                0.0
            } else if ri == 0.0 && rd == 0.0 {
                if dt < inc {
                    dt / inc
                } else if dt < inc + one {
                    1.0
                } else if dt - inc - one < dec {
                    1.0 - (dt - inc - one) / dec
                } else {
                    0.0
                }
            } else {
                let ri = if ri == 0.0 { 1e-5 } else { ri };
                let rd = if rd == 0.0 { 1e-5 } else { rd };
                if dt <= inc {
                    ramp_curve(dt, inc, ri)
                } else if dt <= inc + one {
                    1.0
                } else if dt >= inc + one + dec {
                    0.0
                } else {
                    1.0 - ramp_curve(dt - inc - one, dec, rd)
                }
            }
        }
    }
}

fn close(a: f32, b: f64) -> bool {
    (a as f64 - b).abs() < 1e-5
}

#[test]
fn alpha_increasing_at_known_times() {
    let a = Alpha::with_loop(-1, 1000).unwrap();
    for (t, v) in [
        (-100.0, 0.0),
        (0.0, 0.0),
        (250.0, 0.25),
        (500.0, 0.5),
        (999.0, 0.999),
        (1250.0, 0.25),
        (10_500.0, 0.5),
    ] {
        assert!(close(a.value_at(t), v), "t = {t}: {} vs {v}", a.value_at(t));
    }
    // Finite loops end at 1; trigger time and phase delay shift the start.
    let a = Alpha::with_phases(
        2,
        Alpha::INCREASING_ENABLE,
        1000,
        500,
        1000,
        0,
        500,
        0,
        0,
        0,
    )
    .unwrap();
    for (t, v) in [
        (1200.0, 0.0),
        (2000.0, 0.5),
        (2750.0, 1.0),
        (3250.0, 0.25),
        (5000.0, 1.0),
    ] {
        assert!(close(a.value_at(t), v), "t = {t}: {} vs {v}", a.value_at(t));
    }
    assert!(!a.finished_at(4000.0));
    assert!(a.finished_at(4600.0));
}

#[test]
fn alpha_decreasing_at_known_times() {
    let a = Alpha::with_phases(-1, Alpha::DECREASING_ENABLE, 0, 0, 0, 0, 0, 1000, 0, 500).unwrap();
    for (t, v) in [(0.0, 1.0), (250.0, 0.75), (1200.0, 0.0), (1750.0, 0.75)] {
        assert!(close(a.value_at(t), v), "t = {t}: {} vs {v}", a.value_at(t));
    }
    let a = Alpha::with_phases(1, Alpha::DECREASING_ENABLE, 0, 0, 0, 0, 0, 1000, 0, 0).unwrap();
    assert!(close(a.value_at(1500.0), 0.0), "finished: 0");
}

#[test]
fn alpha_increasing_and_decreasing_at_known_times() {
    let both = Alpha::INCREASING_ENABLE | Alpha::DECREASING_ENABLE;
    // No ramps: 1 s up, ½ s at one, 1 s down, ½ s at zero.
    let a = Alpha::with_phases(-1, both, 0, 0, 1000, 0, 500, 1000, 0, 500).unwrap();
    for (t, v) in [
        (500.0, 0.5),
        (1200.0, 1.0),
        (2000.0, 0.5),
        (2700.0, 0.0),
        (3500.0, 0.5),
    ] {
        assert!(close(a.value_at(t), v), "t = {t}: {} vs {v}", a.value_at(t));
    }
    // Ramps: up 1 s with ¼ s ramps, ½ s at one, down 1 s with 0.3 s ramps, 0.2 s at zero.
    let a = Alpha::with_phases(-1, both, 0, 0, 1000, 250, 500, 1000, 300, 200).unwrap();
    let up = 1.0 / (0.25 * 0.75);
    let down = 1.0 / (0.3 * 0.7);
    for (t, v) in [
        (100.0, 0.5 * up * 0.01),
        (500.0, 0.5),
        (900.0, 1.0 - 0.5 * up * 0.01),
        (1200.0, 1.0),
        (1650.0, 1.0 - 0.5 * down * 0.0225),
        (2000.0, 0.5),
        (2600.0, 0.0),
        (2700.0 + 100.0, 0.5 * up * 0.01), // period 2.7 s,
    ] {
        assert!(close(a.value_at(t), v), "t = {t}: {} vs {v}", a.value_at(t));
    }
    // A ramp longer than half its phase is clamped to half of it.
    let a = Alpha::with_phases(-1, Alpha::INCREASING_ENABLE, 0, 0, 1000, 800, 0, 0, 0, 0).unwrap();
    // r = 0.5: a = 1/(0.5·0.5) = 4, at 0.25 s: ½·4·0.0625 = 0.125.
    assert!(close(a.value_at(250.0), 0.125));
    assert!(close(a.value_at(500.0), 0.5));
}

#[test]
fn alpha_start_time_pause_and_resume() {
    let a = Alpha::with_loop(-1, 1000).unwrap();
    a.set_start_time(5000);
    assert!(close(a.value_at(5250.0), 0.25));
    assert!(close(a.value_at(4000.0), 0.0));
    let a = Alpha::with_loop(-1, 1000).unwrap();
    a.pause(1300);
    assert!(a.is_paused());
    assert!(close(a.value_at(5000.0), 0.3), "paused at 1300");
    a.resume(2300).unwrap();
    assert!(!a.is_paused());
    // The start moved by the 1000 ms pause: at 2500 it is where 1500 was.
    assert!(close(a.value_at(2500.0), 0.5));
}

fn alpha_params() -> impl Strategy<Value = AlphaParams> {
    (
        prop_oneof![Just(-1i32), 1i32..4],
        1i32..=3,
        (0i64..2000, 0i64..1000),
        (0i64..3000, 0i64..2000, 0i64..1500),
        (0i64..3000, 0i64..2000, 0i64..1500),
    )
        .prop_filter_map(
            "an enabled phase of zero length",
            |(loops, mode, (trigger, delay), (inc, inc_ramp, one), (dec, dec_ramp, zero))| {
                let p = AlphaParams {
                    loops,
                    mode,
                    trigger,
                    delay,
                    inc,
                    inc_ramp,
                    one,
                    dec,
                    dec_ramp,
                    zero,
                };
                // Zero-length phases that are enabled are rejected (the source divides by
                // them); inc or dec of 0 with a ramp divides by zero in R as well.
                let inc_ok = mode & 1 == 0 || inc > 0;
                let dec_ok = mode & 2 == 0 || dec > 0;
                (inc_ok && dec_ok).then_some(p)
            },
        )
}

proptest! {
    #![proptest_config(config(512))]

    /// The alpha value equals the formula of §7.2 at any time. Times sit half a millisecond
    /// off the whole milliseconds where phases begin and end, away from the jumps.
    #[test]
    fn alpha_matches_the_reference_formula(p in alpha_params(), t in -2000i64..30_000) {
        let a = p.alpha();
        let t = t as f64 + 0.5;
        let want = reference_alpha(&p, t);
        let got = a.value_at(t);
        prop_assert!(close(got, want), "{p:?} at {t}: {got} vs {want}");
        prop_assert!((0.0..=1.0).contains(&got));
        // finished() = finite loops and past the stop time.
        let period = if p.mode & 1 != 0 { p.inc + p.one } else { 0 }
            + if p.mode & 2 != 0 { p.dec + p.zero } else { 0 };
        let stop = (p.trigger + p.delay) as f64 + p.loops.max(0) as f64 * period as f64;
        prop_assert_eq!(a.finished_at(t), p.loops != -1 && t > stop);
    }
}

// ---------------------------------------------------------------------------------------------
// Interpolators

/// A TransformGroup target (ALLOW_TRANSFORM_WRITE when `writable`) holding a red quad on
/// the +X side, and the root it hangs from.
fn target_scene(writable: bool) -> (BranchGroup, TransformGroup) {
    let tg = TransformGroup::new();
    if writable {
        tg.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)
            .unwrap();
    }
    tg.add_child(&quad(0.4, -0.1, 0.8, 0.1, red())).unwrap();
    let root = BranchGroup::new();
    root.add_child(&tg).unwrap();
    (root, tg)
}

#[test]
fn rotation_interpolator_writes_its_target_at_the_frame_time() {
    let (root, tg) = target_scene(true);
    let alpha = Alpha::with_loop(-1, 4000).unwrap();
    let rot = RotationInterpolator::new(&alpha, &tg);
    rot.set_scheduling_bounds(everywhere()).unwrap();
    root.add_child(&rot).unwrap();
    let u = universe(&root);
    for (t, theta) in [
        (1000.0, PI64 / 2.0),
        (3000.0, 3.0 * PI64 / 2.0),
        (500.0, PI64 / 4.0),
        (1000.0, PI64 / 2.0),
    ] {
        render_at(&u, 16, 16, t);
        let got = tg.get_transform().unwrap();
        let want = java_rot_y(theta);
        assert!(
            max_diff(got.matrix(), want.matrix()) < 1e-6,
            "t = {t}: {got:?} vs rotY({theta})"
        );
    }
}

#[test]
fn rotation_interpolator_with_an_axis_frame_and_angle_range() {
    let (root, tg) = target_scene(true);
    let alpha = Alpha::with_loop(-1, 2000).unwrap();
    // axis = rotX(π/2) carries +Y to +Z: the target turns about Z.
    let mut axis = Transform3D::new();
    axis.rot_x(PI64 / 2.0);
    let rot =
        RotationInterpolator::with_axis(&alpha, &tg, &axis, 0.5, FRAC_PI_2_PLUS_HALF).unwrap();
    rot.set_scheduling_bounds(everywhere()).unwrap();
    root.add_child(&rot).unwrap();
    let u = universe(&root);
    let (w, h) = (64, 64);
    // α = 0.5 at 1000 ms: θ = 0.5·0.5 + 0.5·(π/2 + 0.5) = π/4 + 0.5.
    render_at(&u, w, h, 1000.0);
    let theta = 0.5 * 0.5 + 0.5 * (PI64 / 2.0 + 0.5);
    let got = tg.get_transform().unwrap();
    assert!(
        max_diff(got.matrix(), java_rot_z(theta).matrix()) < 1e-6,
        "{got:?} vs rotZ({theta})"
    );
    // In the picture: at α = 0 (θ = 0.5) the quad is at angle 0.5 + its own 0 from +X;
    // at α → 1 (θ = π/2 + 0.5) it has turned a quarter turn further.
    let probe = |t: f64, angle: f64| {
        let s = render_at(&u, w, h, t);
        let (x, y) = (0.6 * angle.cos(), 0.6 * angle.sin());
        rgb(&s.image, col(x, w), row(y, w, h))
    };
    assert_eq!(probe(0.0, 0.5), RED);
    assert_eq!(probe(0.0, 0.5 + PI64 / 2.0), BLACK);
    assert_eq!(probe(1999.0, 0.5 + PI64 / 2.0), RED);
    assert_eq!(probe(1999.0, 0.5), BLACK);
}

const FRAC_PI_2_PLUS_HALF: f32 = std::f32::consts::FRAC_PI_2 + 0.5;

#[test]
fn interpolators_need_bounds_enable_and_write_capability() {
    // No scheduling bounds: never runs.
    let (root, tg) = target_scene(true);
    let start = Transform3D::translation(DVec3::new(0.0, 0.1, 0.0));
    tg.set_transform(&start).unwrap();
    let rot = RotationInterpolator::new(&Alpha::with_loop(-1, 4000).unwrap(), &tg);
    root.add_child(&rot).unwrap();
    let u = universe(&root);
    render_at(&u, 8, 8, 1000.0);
    assert_eq!(tg.get_transform().unwrap(), start);

    // Bounds out of reach of the viewer's activation sphere (radius 62): never runs.
    let (root, tg) = target_scene(true);
    let rot = RotationInterpolator::new(&Alpha::with_loop(-1, 4000).unwrap(), &tg);
    rot.set_scheduling_bounds(Bounds::from(BoundingSphere::new(
        Point3d::new(500.0, 0.0, 0.0),
        1.0,
    )))
    .unwrap();
    root.add_child(&rot).unwrap();
    let u = universe(&root);
    render_at(&u, 8, 8, 1000.0);
    assert_eq!(tg.get_transform().unwrap(), Transform3D::new());

    // Disabled: never runs.
    let (root, tg) = target_scene(true);
    let rot = RotationInterpolator::new(&Alpha::with_loop(-1, 4000).unwrap(), &tg);
    rot.set_scheduling_bounds(everywhere()).unwrap();
    rot.set_enable(false).unwrap();
    root.add_child(&rot).unwrap();
    let u = universe(&root);
    render_at(&u, 8, 8, 1000.0);
    assert_eq!(tg.get_transform().unwrap(), Transform3D::new());

    // A target without ALLOW_TRANSFORM_WRITE: not written, and the frame says why.
    let (root, tg) = target_scene(false);
    let rot = RotationInterpolator::new(&Alpha::with_loop(-1, 4000).unwrap(), &tg);
    rot.set_scheduling_bounds(everywhere()).unwrap();
    root.add_child(&rot).unwrap();
    let u = universe(&root);
    let s = render_at(&u, 8, 8, 1000.0);
    assert_eq!(tg.get_transform().unwrap(), Transform3D::new());
    assert!(
        s.warnings.iter().any(|w| w.contains("CapabilityNotSet")),
        "{:?}",
        s.warnings
    );
}

#[test]
fn position_and_scale_interpolators() {
    let (root, tg) = target_scene(true);
    let p = PositionInterpolator::with_axis(
        &Alpha::with_loop(-1, 1000).unwrap(),
        &tg,
        &Transform3D::new(),
        -1.0,
        3.0,
    )
    .unwrap();
    p.set_scheduling_bounds(everywhere()).unwrap();
    root.add_child(&p).unwrap();
    let u = universe(&root);
    render_at(&u, 8, 8, 250.0);
    let t = tg.get_transform().unwrap();
    assert!(
        max_diff(
            t.matrix(),
            DMat4::from_translation(DVec3::new(0.0, 0.0, 0.0))
        ) < 1e-6
    );
    render_at(&u, 8, 8, 750.0);
    let t = tg.get_transform().unwrap();
    assert!(
        max_diff(
            t.matrix(),
            DMat4::from_translation(DVec3::new(2.0, 0.0, 0.0))
        ) < 1e-6
    );

    let (root, tg) = target_scene(true);
    let s = ScaleInterpolator::new(&Alpha::with_loop(-1, 1000).unwrap(), &tg);
    s.set_scheduling_bounds(everywhere()).unwrap();
    root.add_child(&s).unwrap();
    let u = universe(&root);
    render_at(&u, 8, 8, 500.0);
    let t = tg.get_transform().unwrap();
    // 0.1 + 0.5·0.9 = 0.55.
    assert!(
        max_diff(t.matrix(), DMat4::from_scale(DVec3::splat(0.55))) < 1e-6,
        "{t:?}"
    );
}

/// Two interpolators drive one TransformGroup: the one whose alpha changed last wins,
/// whatever their order in the graph.
#[test]
fn of_two_interpolators_on_one_target_the_last_changed_wins() {
    for rotation_first in [true, false] {
        let (root, tg) = target_scene(true);
        // A: turns 0 → π/2 during 0..1000 ms, once.
        let a = RotationInterpolator::with_axis(
            &Alpha::with_phases(1, Alpha::INCREASING_ENABLE, 0, 0, 1000, 0, 0, 0, 0, 0).unwrap(),
            &tg,
            &Transform3D::new(),
            0.0,
            std::f32::consts::FRAC_PI_2,
        )
        .unwrap();
        // B: moves 0 → 1 along X during 2000..3000 ms, once.
        let b = PositionInterpolator::with_axis(
            &Alpha::with_phases(1, Alpha::INCREASING_ENABLE, 2000, 0, 1000, 0, 0, 0, 0, 0).unwrap(),
            &tg,
            &Transform3D::new(),
            0.0,
            1.0,
        )
        .unwrap();
        a.set_scheduling_bounds(everywhere()).unwrap();
        b.set_scheduling_bounds(everywhere()).unwrap();
        if rotation_first {
            root.add_child(&a).unwrap();
            root.add_child(&b).unwrap();
        } else {
            root.add_child(&b).unwrap();
            root.add_child(&a).unwrap();
        }
        let u = universe(&root);
        let translation = |x: f64| Transform3D::translation(DVec3::new(x, 0.0, 0.0));
        for (t, want, who) in [
            (
                500.0,
                java_rot_y(PI64 / 4.0),
                "A is changing, B has not started",
            ),
            (
                1500.0,
                java_rot_y(PI64 / 2.0),
                "A changed last (at 1000), B not yet",
            ),
            (2500.0, translation(0.5), "B is changing"),
            (
                5000.0,
                translation(1.0),
                "B changed last (at 3000), A at 1000",
            ),
            (700.0, java_rot_y(0.7 * PI64 / 2.0), "back in time: A again"),
        ] {
            render_at(&u, 8, 8, t);
            let got = tg.get_transform().unwrap();
            assert!(
                max_diff(got.matrix(), want.matrix()) < 1e-6,
                "rotation first {rotation_first}, t = {t} ({who}): {got:?} vs {want:?}"
            );
        }
    }
}

#[test]
fn six_argument_alpha_is_increasing_only() {
    // Alpha(loopCount 2, trigger 100, phase 50, increasing 1000, ramp 0, atOne 500).
    let a = Alpha::with_increasing(2, 100, 50, 1000, 0, 500).unwrap();
    assert_eq!(a.values().mode, Alpha::INCREASING_ENABLE);
    assert_eq!(a.value_at(150.0), 0.0);
    assert!((a.value_at(650.0) - 0.5).abs() < 1e-6);
    assert_eq!(a.value_at(1400.0), 1.0);
    assert!((a.value_at(1650.0 + 250.0) - 0.25).abs() < 1e-6);
    assert_eq!(a.value_at(10_000.0), 1.0);
}

#[test]
fn each_index_array_of_a_live_geometry_needs_its_own_write_bit() {
    let g = IndexedTriangleArray::new(
        3,
        GeometryArray::COORDINATES | GeometryArray::NORMALS | GeometryArray::COLOR_3,
        3,
    )
    .unwrap();
    // Only the coordinate-index bit is granted.
    g.set_capability(GeometryArray::ALLOW_COORDINATE_INDEX_WRITE)
        .unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::with_geometry(g.clone())).unwrap();
    let _u = universe(&root);
    g.set_coordinate_indices(0, &[0, 1, 2]).unwrap();
    for r in [
        g.set_normal_indices(0, &[0, 1, 2]),
        g.set_color_indices(0, &[0, 1, 2]),
        g.set_texture_coordinate_indices(0, &[0, 1, 2]),
    ] {
        assert!(matches!(r, Err(J3dError::CapabilityNotSet(_))), "{r:?}");
    }
}

#[test]
fn remove_all_children_checks_every_child_before_removing_any() {
    let detachable = || {
        let bg = BranchGroup::new();
        bg.set_capability(BranchGroup::ALLOW_DETACH).unwrap();
        bg
    };
    let root = BranchGroup::new();
    root.set_capability(BranchGroup::ALLOW_CHILDREN_WRITE)
        .unwrap();
    root.set_capability(BranchGroup::ALLOW_CHILDREN_READ)
        .unwrap();
    root.add_child(&detachable()).unwrap();
    root.add_child(&Shape3D::default()).unwrap();
    let _u = universe(&root);
    assert!(matches!(
        root.remove_all_children(),
        Err(J3dError::RestrictedAccess(_))
    ));
    assert_eq!(root.num_children().unwrap(), 2);
    // With only BranchGroups that may detach, all go, and the write bit is all it takes.
    let root = BranchGroup::new();
    root.set_capability(BranchGroup::ALLOW_CHILDREN_WRITE)
        .unwrap();
    let (a, b) = (detachable(), detachable());
    root.add_child(&a).unwrap();
    root.add_child(&b).unwrap();
    let _u = universe(&root);
    root.remove_all_children().unwrap();
    assert!(!a.is_live() && !b.is_live());
}

#[test]
fn set_child_move_to_and_replace_branch_graph() {
    let detachable = || {
        let bg = BranchGroup::new();
        bg.set_capability(BranchGroup::ALLOW_DETACH).unwrap();
        bg
    };
    // setChild on a live group: the new BranchGroup takes the old one's index.
    let root = BranchGroup::new();
    for bit in [
        BranchGroup::ALLOW_CHILDREN_WRITE,
        BranchGroup::ALLOW_CHILDREN_READ,
        BranchGroup::ALLOW_CHILDREN_EXTEND,
    ] {
        root.set_capability(bit).unwrap();
    }
    let (a, b, c) = (detachable(), detachable(), detachable());
    root.add_child(&a).unwrap();
    root.add_child(&b).unwrap();
    let u = universe(&root);
    root.set_child(&c, 0).unwrap();
    assert!(!a.is_live() && c.is_live());
    assert!(root.get_child(0).unwrap().ptr_eq(c.as_ref()));
    // A plain Group may not come in, and the refusal leaves b in place.
    assert!(matches!(
        root.set_child(&Group::new(), 1),
        Err(J3dError::RestrictedAccess(_))
    ));
    assert!(root.get_child(1).unwrap().ptr_eq(b.as_ref()));
    // moveTo: b leaves the root and becomes the last child of a (now live again).
    let other = BranchGroup::new();
    other
        .set_capability(BranchGroup::ALLOW_CHILDREN_EXTEND)
        .unwrap();
    u.add_branch_graph(&other).unwrap();
    other.move_to(&b).unwrap();
    assert_eq!(root.num_children().unwrap(), 1);
    assert!(b.get_parent().unwrap().ptr_eq(other.as_ref()));
    assert!(b.is_live());
    // replaceBranchGraph keeps the replaced graph's place in the Locale's list.
    let locale = u.get_locale();
    let graphs = locale.get_all_branch_graphs();
    let at = graphs
        .iter()
        .position(|g| g.as_ref().ptr_eq(root.as_ref()))
        .unwrap();
    // The root went live without ALLOW_DETACH (and cannot get it now): it stays.
    root.set_capability(BranchGroup::ALLOW_DETACH).unwrap_err();
    let fresh = BranchGroup::new();
    assert!(matches!(
        locale.replace_branch_graph(&root, &fresh),
        Err(J3dError::CapabilityNotSet(_))
    ));
    let (old, new) = (detachable(), BranchGroup::new());
    u.add_branch_graph(&old).unwrap();
    let at_old = locale.num_branch_graphs() - 1;
    locale.replace_branch_graph(&old, &new).unwrap();
    let graphs = locale.get_all_branch_graphs();
    assert!(graphs[at_old].as_ref().ptr_eq(new.as_ref()));
    assert!(graphs[at].as_ref().ptr_eq(root.as_ref()));
    assert!(!old.is_live() && new.is_live());
    assert!(matches!(
        locale.replace_branch_graph(&new, &old.clone()),
        Err(J3dError::CapabilityNotSet(_))
    ));
}

#[test]
fn an_unlocked_live_graph_takes_edits_through_the_setters() {
    let root = BranchGroup::new();
    let light = DirectionalLight::new();
    root.add_child(&light).unwrap();
    let app = Appearance::new();
    app.set_material(Material::new()).unwrap();
    root.add_child(&Shape3D::new(None, Some(app.clone())))
        .unwrap();
    root.compile().unwrap();
    let u = universe(&root);
    // Java 3D's rule: no ALLOW_COLOR_WRITE, no change on a live graph.
    let e = light.set_color(red()).unwrap_err();
    assert!(matches!(e, J3dError::CapabilityNotSet(_)), "{e}");
    let m = app.values().material.unwrap();
    assert!(m.set_shininess(10.0).is_err());
    j3d::core::inspect::unlock_capabilities(&root);
    // Reporting bits change what picking reports, so unlocking leaves them alone.
    assert!(!root.get_capability(j3d::core::node::caps::ENABLE_PICK_REPORTING));
    light.set_color(red()).unwrap();
    m.set_shininess(10.0).unwrap();
    // The setters still check their ranges (shininess is clamped to [1, 128]).
    m.set_shininess(1000.0).unwrap();
    assert_eq!(m.values().shininess, 128.0);
    assert_eq!(light.values().color, red());
    drop(u);
}

#[test]
fn combine_settings_are_checked_as_java_3d_checks_them() {
    let ta = TextureAttributes::new();
    ta.set_texture_mode(TextureAttributes::COMBINE).unwrap();
    assert!(ta.set_texture_mode(7).is_err());
    ta.set_combine_rgb_mode(TextureAttributes::COMBINE_DOT3)
        .unwrap();
    assert!(ta.set_combine_rgb_mode(7).is_err());
    ta.set_combine_rgb_source(2, TextureAttributes::COMBINE_OBJECT_COLOR)
        .unwrap();
    assert!(ta.set_combine_rgb_source(3, 0).is_err(), "three arguments");
    assert!(ta.set_combine_rgb_source(0, 4).is_err());
    assert!(
        ta.set_combine_alpha_function(0, TextureAttributes::COMBINE_SRC_COLOR)
            .is_err(),
        "alpha arguments are alphas"
    );
    ta.set_combine_alpha_scale(4).unwrap();
    assert!(ta.set_combine_rgb_scale(3).is_err());
    let c = ta.values().combine;
    assert_eq!(c.rgb_mode, TextureAttributes::COMBINE_DOT3);
    assert_eq!(c.rgb_source[2], TextureAttributes::COMBINE_OBJECT_COLOR);
    assert_eq!(c.alpha_scale, 4);
}

#[test]
fn a_light_or_fog_scoped_to_its_own_group_does_not_keep_the_group_alive() {
    // A scope is a reference, not a parent–child link: a strong one from a child back to its
    // own group would be a cycle that Rust's reference counts never free.
    let group = BranchGroup::new();
    let light = DirectionalLight::new();
    let fog = LinearFog::new();
    group.add_child(&light).unwrap();
    group.add_child(&fog).unwrap();
    light.add_scope(&group).unwrap();
    fog.add_scope(&group).unwrap();
    assert_eq!((light.num_scopes(), fog.num_scopes()), (1, 1));
    let weak = WeakNode::new(group.as_ref());
    drop((group, light, fog));
    assert!(
        weak.upgrade().is_none(),
        "the group outlives every handle to it"
    );
}
