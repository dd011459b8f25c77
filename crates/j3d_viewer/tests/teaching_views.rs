//! The viewer's shadow-map inset and frame views, checked against the renderer's own
//! buffers (no window).

use glam::DVec3;
use j3d_core::*;
use j3d_render::{RenderOptions, Renderer};
use j3d_utils::universe::SimpleUniverse;
use j3d_viewer::gbuffer_view::{FrameView, HEAT_MAX, heat, image as view_image};
use j3d_viewer::shadow_view::inset;

fn matte() -> Appearance {
    let app = Appearance::new();
    app.set_material(Material::new()).unwrap();
    app
}

/// The floor y = 0 over [−2, 2]² and a cube over it, lit by `light`, seen from above.
fn scene(light: &Light) -> SimpleUniverse {
    let root = BranchGroup::new();
    let g = QuadArray::new(4, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
    g.set_coordinates(
        0,
        &[
            Point3f::new(-2.0, 0.0, 2.0),
            Point3f::new(2.0, 0.0, 2.0),
            Point3f::new(2.0, 0.0, -2.0),
            Point3f::new(-2.0, 0.0, -2.0),
        ],
    )
    .unwrap();
    g.set_normals(0, &[Vector3f::Y; 4]).unwrap();
    root.add_child(&Shape3D::new(Some(g), Some(matte())))
        .unwrap();
    let mut t = Transform3D::new();
    t.set_translation(DVec3::new(0.0, 0.6, 0.0));
    let tg = TransformGroup::with_transform(&t).unwrap();
    tg.add_child(&j3d_utils::geometry::Box::with_size(0.3, 0.3, 0.3, Some(matte())).unwrap())
        .unwrap();
    root.add_child(&tg).unwrap();
    light
        .set_influencing_bounds(Bounds::from(BoundingSphere::new(Point3d::ZERO, 100.0)))
        .unwrap();
    light.set_shadow(Some(&ShadowAttributes::new())).unwrap();
    root.add_child(light).unwrap();
    let u = SimpleUniverse::new().unwrap();
    let mut v = Transform3D::new();
    v.look_at(DVec3::new(0.0, 3.0, 4.0), DVec3::ZERO, DVec3::Y)
        .unwrap();
    v.invert().unwrap();
    u.get_viewing_platform()
        .get_view_platform_transform()
        .set_transform(&v)
        .unwrap();
    u.add_branch_graph(&root).unwrap();
    u
}

fn drawn(u: &SimpleUniverse, options: RenderOptions) -> (Renderer, j3d_render::Snapshot) {
    let mut r = Renderer::new(options);
    let snap = r.snapshot(u.get_locale(), u.get_viewer().get_view(), 320, 240);
    r.render_snapshot(&snap);
    (r, snap)
}

#[test]
fn a_directional_lights_inset_is_its_map_in_grey_with_its_frustums_twelve_edges() {
    let sun: Light =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(-0.3, -1.0, -0.2))
            .unwrap()
            .into();
    let u = scene(&sun);
    let (r, snap) = drawn(&u, RenderOptions::default());
    let i = inset(r.shadow_maps(), &snap, sun.object_id()).expect("the sun casts");
    assert_eq!(i.image.dimensions(), (192, 192));
    // The cube is nearer the light than the floor: darker greys, and white where nothing
    // (the map is fitted to the casters, so there is cube at the middle).
    let grey = |x, y| i.image.get_pixel(x, y)[0];
    assert!(grey(96, 96) < 128, "{}", grey(96, 96));
    assert!(
        i.image
            .pixels()
            .all(|p| p[0] == p[1] && p[1] == p[2] && p[3] == 255)
    );
    // The whole frustum lies in front of the viewer: all twelve edges.
    assert_eq!(i.edges.len(), 12);
    assert!(i.caption.contains("DirectionalLight"), "{}", i.caption);
    // Another light id, or a light without a map: no inset.
    assert!(inset(r.shadow_maps(), &snap, usize::MAX).is_none());
}

#[test]
fn a_point_lights_inset_unfolds_its_six_faces() {
    let lamp: Light = PointLight::with_position(
        Color3f::ONE,
        Point3f::new(0.1, 2.0, 0.1),
        Point3f::new(1.0, 0.0, 0.0),
    )
    .unwrap()
    .into();
    let u = scene(&lamp);
    let (r, snap) = drawn(&u, RenderOptions::default());
    let i = inset(r.shadow_maps(), &snap, lamp.object_id()).expect("the lamp casts");
    assert_eq!(i.image.dimensions(), (4 * 192, 3 * 192));
    // Six faces of the cross are opaque, the six other cells transparent.
    let opaque = |c: u32, r: u32| i.image.get_pixel(c * 192 + 96, r * 192 + 96)[3] == 255;
    let cells: Vec<(u32, u32)> = (0..3)
        .flat_map(|r| (0..4).map(move |c| (c, r)))
        .filter(|&(c, r)| opaque(c, r))
        .collect();
    assert_eq!(cells, [(3, 0), (0, 1), (1, 1), (2, 1), (3, 1), (1, 2)]);
    // Straight down (−y, under +z in the cross) the light sees the cube's top: dark.
    assert!(i.image.get_pixel(192 + 96, 2 * 192 + 96)[0] < 128);
    assert!(i.caption.contains("cube map"), "{}", i.caption);
}

#[test]
fn the_heat_map_runs_from_black_through_blue_to_red() {
    assert_eq!(heat(0), [0, 0, 0]);
    assert_eq!(heat(1), [40, 60, 255]);
    assert_eq!(heat(HEAT_MAX), [255, 30, 20]);
    assert_eq!(heat(10 * HEAT_MAX), heat(HEAT_MAX));
    assert_ne!(heat(2), heat(1));
}

#[test]
fn the_views_show_the_renderers_buffers() {
    let sun: Light = DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, -1.0, 0.0))
        .unwrap()
        .into();
    let u = scene(&sun);
    // Forward: depth and shade counts, no G-buffer; the picture is not a view.
    let (r, snap) = drawn(
        &u,
        RenderOptions {
            count_shading: true,
            ..RenderOptions::default()
        },
    );
    assert!(view_image(&r, &snap, FrameView::Picture).is_none());
    assert!(view_image(&r, &snap, FrameView::Normals).is_none());
    let counts = view_image(&r, &snap, FrameView::ShadeCount).unwrap();
    let c = r.shade_counts().unwrap();
    for (x, y, p) in counts.enumerate_pixels() {
        assert_eq!(p.0[..3], heat(c.get(x, y)));
    }
    let depth = view_image(&r, &snap, FrameView::Depth).unwrap();
    // The background (top corner, above the floor's far edge) is white, the floor grey.
    assert_eq!(depth.get_pixel(0, 0).0, [255; 4]);
    assert!(depth.get_pixel(160, 230)[0] < 255);
    // Deferred: the floor's normal (0, 1, 0) in eye space, as (n + 1)/2.
    let (r, snap) = drawn(
        &u,
        RenderOptions {
            deferred: true,
            ..RenderOptions::default()
        },
    );
    let normals = view_image(&r, &snap, FrameView::Normals).unwrap();
    let g = r.gbuffer(&snap);
    let t = g.texel(160, 230).expect("the floor");
    let n = (t.normal + 1.0) * 0.5 * 255.0;
    let p = normals.get_pixel(160, 230);
    assert_eq!(
        p.0[..3],
        [n.x.round() as u8, n.y.round() as u8, n.z.round() as u8]
    );
    assert!(
        t.normal.y > 0.5,
        "the floor faces up, towards the viewer: {t:?}"
    );
    let albedo = view_image(&r, &snap, FrameView::Albedo).unwrap();
    // Material::new's diffuse is white.
    assert_eq!(albedo.get_pixel(160, 230).0, [255; 4]);
    assert_eq!(albedo.get_pixel(0, 0).0, [0, 0, 0, 255]);
}

/// In a shadow the worked equation multiplies each light's terms by S_j, as the renderer
/// does: its 8-bit value is the drawn pixel, shadowed or lit.
#[test]
fn the_worked_equation_multiplies_by_the_shadow_factor() {
    use j3d_render::SpecularModel;
    use j3d_viewer::worked::{lit_color, rgb8};
    let sun: Light = DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, -1.0, 0.0))
        .unwrap()
        .into();
    let u = scene(&sun);
    let (r, snap) = drawn(
        &u,
        RenderOptions {
            shade_override: Some(ShadeModel::Phong),
            ..RenderOptions::default()
        },
    );
    let (mut dark, mut lit) = (0, 0);
    for y in (0..240).step_by(4) {
        for x in (0..320).step_by(4) {
            let Some(p) = r.probe(&snap, x, y) else {
                continue;
            };
            let Some(share) = p.at_pixel.as_ref().and_then(|e| e.lights.first()) else {
                continue;
            };
            if share.shadow_test.is_none() {
                continue;
            }
            match share.shadow {
                0.0 => dark += 1,
                1.0 => lit += 1,
                _ => continue,
            }
            let drawn = r.image().get_pixel(x, y).0;
            let worked = rgb8(lit_color(&p, SpecularModel::HalfVector).unwrap());
            assert_eq!(
                worked,
                [drawn[0], drawn[1], drawn[2]],
                "({x}, {y}): {share:?}"
            );
        }
    }
    assert!(dark > 20 && lit > 200, "{dark} shadowed, {lit} lit");
}
