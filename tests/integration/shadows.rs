//! Shadows by the two-pass z-buffer algorithm (docs/shadows.md), checked against geometry
//! computed here: a pixel of the floor is in shadow exactly when the segment from its point
//! to the light meets a caster. Pixels within a small margin of a shadow edge are not
//! judged (the map's texels and the screen's pixels both round there); every other pixel
//! must be black in the shadow (the only light is the shadowing one, no ambient) and byte
//! for byte the picture without shadows where lit.

use glam::{DMat4, DVec3, DVec4};
use j3d::core::*;
use j3d::render::{RenderOptions, Renderer, Snapshot, shadow_factor};
use j3d::utils::geometry::{Box, Primitive};
use j3d::utils::universe::SimpleUniverse;

const W: u32 = 240;
const H: u32 = 240;

/// A diffuse grey material without ambient or specular: a shadowed point is black.
fn matte() -> Appearance {
    let app = Appearance::new();
    app.set_material(
        Material::with_colors(
            Color3f::ZERO,
            Color3f::ZERO,
            Color3f::splat(0.8),
            Color3f::ZERO,
            1.0,
        )
        .unwrap(),
    )
    .unwrap();
    app
}

/// The floor y = 0 over [−2, 2]², normals up, as an `n × n` grid of quads.
fn floor(n: usize) -> Shape3D {
    let g = QuadArray::new(
        (4 * n * n) as i32,
        GeometryArray::COORDINATES | GeometryArray::NORMALS,
    )
    .unwrap();
    let at = |i: usize| -2.0 + 4.0 * i as f32 / n as f32;
    let mut coords = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let (x0, x1, z0, z1) = (at(i), at(i + 1), at(j), at(j + 1));
            coords.extend([
                Point3f::new(x0, 0.0, z1),
                Point3f::new(x1, 0.0, z1),
                Point3f::new(x1, 0.0, z0),
                Point3f::new(x0, 0.0, z0),
            ]);
        }
    }
    g.set_coordinates(0, &coords).unwrap();
    g.set_normals(0, &vec![Vector3f::Y; coords.len()]).unwrap();
    Shape3D::new(Some(g), Some(matte()))
}

/// A box of half-size `h` centred at `c`.
fn box_at(c: DVec3, h: f32) -> TransformGroup {
    let mut t = Transform3D::new();
    t.set_translation(c);
    let tg = TransformGroup::with_transform(&t).unwrap();
    tg.add_child(&Box::with_size(h, h, h, Some(matte())).unwrap())
        .unwrap();
    tg
}

fn everywhere() -> Bounds {
    BoundingSphere::new(Point3d::ZERO, 100.0).into()
}

/// A universe seeing `scene` from `eye`, looking at the origin.
fn universe(scene: &BranchGroup, eye: DVec3) -> SimpleUniverse {
    let u = SimpleUniverse::new().unwrap();
    let mut t = Transform3D::new();
    t.look_at(eye, DVec3::ZERO, DVec3::Y).unwrap();
    t.invert().unwrap();
    u.get_viewing_platform()
        .get_view_platform_transform()
        .set_transform(&t)
        .unwrap();
    u.add_branch_graph(scene).unwrap();
    u
}

fn options(shadows: bool, shade: ShadeModel) -> RenderOptions {
    RenderOptions {
        shadows,
        shade_override: Some(shade),
        ..RenderOptions::default()
    }
}

fn render(u: &SimpleUniverse, opts: RenderOptions) -> (image::RgbaImage, u32) {
    let mut r = Renderer::new(opts);
    let f = r
        .render(u.get_locale(), u.get_viewer().get_view(), W, H, 0.0)
        .unwrap();
    (f.image.clone(), f.stats.shadow_faces)
}

/// The ray through the centre of pixel (x, y): origin and direction in the virtual world.
fn pixel_ray(to_clip: &DMat4, x: u32, y: u32) -> (DVec3, DVec3) {
    let inv = to_clip.inverse();
    let ndc_x = (x as f64 + 0.5) / W as f64 * 2.0 - 1.0;
    let ndc_y = 1.0 - (y as f64 + 0.5) / H as f64 * 2.0;
    let un = |z: f64| {
        let p = inv * DVec4::new(ndc_x, ndc_y, z, 1.0);
        p.truncate() / p.w
    };
    let (a, b) = (un(-1.0), un(1.0));
    (a, (b - a).normalize())
}

/// Whether the segment from `p` along `d` for `t ∈ (0, t_max)` meets the box of centre `c`
/// and half-size `h` (slab test).
fn hits_box(p: DVec3, d: DVec3, t_max: f64, c: DVec3, h: f64) -> bool {
    let (mut t0, mut t1) = (1e-9f64, t_max);
    for k in 0..3 {
        let (o, v, lo, hi) = (p[k], d[k], c[k] - h, c[k] + h);
        if v.abs() < 1e-12 {
            if o < lo || o > hi {
                return false;
            }
            continue;
        }
        let (a, b) = ((lo - o) / v, (hi - o) / v);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
    }
    t0 <= t1
}

/// What the geometry says of a floor pixel.
enum Expect {
    Shadow,
    Lit,
    /// Near an edge, or not the floor: not judged.
    Skip,
}

/// Checks every floor pixel of `on` (shadows) against `off` (no shadows): black where
/// `shadowed(p, margin)` holds with the casters grown by nothing and shrunk by `margin`,
/// equal to `off` where it fails with the casters grown by `margin`. Returns the pixels
/// judged (shadow, lit).
fn check_floor(
    u: &SimpleUniverse,
    on: &image::RgbaImage,
    off: &image::RgbaImage,
    casters: &[(DVec3, f64)],
    to_light: impl Fn(DVec3) -> (DVec3, f64),
    margin: f64,
) -> (usize, usize) {
    let snap = Snapshot::take(u.get_locale(), u.get_viewer().get_view(), W, H);
    let to_clip = snap.camera.vworld_to_clip();
    let (mut dark, mut lit) = (0, 0);
    for y in 0..H {
        for x in 0..W {
            let (o, d) = pixel_ray(&to_clip, x, y);
            if d.y >= 0.0 {
                continue;
            }
            let t = -o.y / d.y;
            let p = o + d * t;
            // Off the floor, or a caster in front of it.
            if p.x.abs() > 1.95
                || p.z.abs() > 1.95
                || casters
                    .iter()
                    .any(|&(c, h)| hits_box(o, d, t, c, h + margin))
            {
                continue;
            }
            let (l, dist) = to_light(p);
            let expect = if casters
                .iter()
                .any(|&(c, h)| hits_box(p, l, dist, c, h - margin))
            {
                Expect::Shadow
            } else if !casters
                .iter()
                .any(|&(c, h)| hits_box(p, l, dist, c, h + margin))
            {
                Expect::Lit
            } else {
                Expect::Skip
            };
            let (a, b) = (on.get_pixel(x, y).0, off.get_pixel(x, y).0);
            match expect {
                Expect::Shadow if b[..3] != [0, 0, 0] => {
                    assert_eq!(
                        a[..3],
                        [0, 0, 0],
                        "pixel ({x}, {y}) at {p} should be in shadow"
                    );
                    dark += 1;
                }
                Expect::Lit => {
                    assert_eq!(a, b, "pixel ({x}, {y}) at {p} should be lit");
                    lit += usize::from(b[..3] != [0, 0, 0]);
                }
                _ => {}
            }
        }
    }
    (dark, lit)
}

fn shadowing(filter: ShadowFilter, size: u32) -> ShadowAttributes {
    let s = ShadowAttributes::new();
    s.set_map_size(size).unwrap();
    s.set_filter(filter).unwrap();
    s
}

#[test]
fn a_box_over_a_floor_casts_exactly_its_projection_under_a_directional_light() {
    let dir = DVec3::new(0.4, -1.0, 0.3);
    let (c, h) = (DVec3::new(0.0, 0.6, 0.0), 0.3);
    let scene = BranchGroup::new();
    scene.add_child(&floor(1)).unwrap();
    scene.add_child(&box_at(c, h as f32)).unwrap();
    let light = DirectionalLight::with_direction(Color3f::ONE, dir.as_vec3()).unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    light.set_capability(Light::ALLOW_SHADOW_WRITE).unwrap();
    light
        .set_shadow(Some(&shadowing(ShadowFilter::Hard, 2048)))
        .unwrap();
    scene.add_child(&light).unwrap();
    let u = universe(&scene, DVec3::new(0.5, 4.0, 4.0));
    let (on, faces) = render(&u, options(false, ShadeModel::Phong));
    assert_eq!(faces, 1);
    // The same light without its ShadowAttributes draws the picture without shadows.
    light.set_shadow(None).unwrap();
    let (off, faces) = render(&u, options(false, ShadeModel::Phong));
    assert_eq!(faces, 0);
    let to_light = |_| (-dir.normalize(), f64::INFINITY);
    let (dark, lit) = check_floor(&u, &on, &off, &[(c, h)], to_light, 0.03);
    assert!(
        dark > 500 && lit > 20_000,
        "{dark} shadow and {lit} lit pixels"
    );
}

#[test]
fn a_spot_light_casts_the_central_projection_of_a_box() {
    let pos = DVec3::new(0.3, 2.2, 0.2);
    let (c, h) = (DVec3::new(0.0, 0.9, 0.0), 0.2);
    let scene = BranchGroup::new();
    scene.add_child(&floor(1)).unwrap();
    scene.add_child(&box_at(c, h as f32)).unwrap();
    let light = SpotLight::with_cone(
        Color3f::ONE,
        pos.as_vec3(),
        Point3f::new(1.0, 0.0, 0.0),
        Vector3f::new(0.0, -1.0, 0.0),
        0.7,
        0.0,
    )
    .unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    light.set_capability(Light::ALLOW_SHADOW_WRITE).unwrap();
    light
        .set_shadow(Some(&shadowing(ShadowFilter::Hard, 2048)))
        .unwrap();
    scene.add_child(&light).unwrap();
    let u = universe(&scene, DVec3::new(0.5, 4.0, 4.0));
    let (on, faces) = render(&u, options(false, ShadeModel::Phong));
    assert_eq!(faces, 1);
    light.set_shadow(None).unwrap();
    let (off, _) = render(&u, options(false, ShadeModel::Phong));
    let to_light = |p: DVec3| ((pos - p).normalize(), (pos - p).length());
    let (dark, lit) = check_floor(&u, &on, &off, &[(c, h)], to_light, 0.03);
    assert!(
        dark > 800 && lit > 5_000,
        "{dark} shadow and {lit} lit pixels"
    );
}

#[test]
fn a_point_lights_cube_map_shadows_in_every_direction_without_seams() {
    // 26 casters around the light: on the six axes (the faces' centres), and on the twelve
    // edge and eight corner directions, where the faces of the cube meet.
    let mut casters = Vec::new();
    for x in -1i32..=1 {
        for y in -1i32..=1 {
            for z in -1i32..=1 {
                if (x, y, z) != (0, 0, 0) {
                    let d = DVec3::new(x as f64, y as f64, z as f64).normalize();
                    casters.push((d, 0.1));
                }
            }
        }
    }
    let scene = BranchGroup::new();
    for &(c, h) in &casters {
        scene.add_child(&box_at(c, h as f32)).unwrap();
    }
    // The room the shadows fall on: it receives, it does not cast.
    let room_app = matte();
    let ra = RenderingAttributes::new();
    ra.set_casts_shadows(false).unwrap();
    room_app.set_rendering_attributes(ra).unwrap();
    let room = Box::with_flags(
        3.0,
        3.0,
        3.0,
        Primitive::GENERATE_NORMALS | Primitive::GENERATE_NORMALS_INWARD,
        Some(room_app),
    )
    .unwrap();
    scene.add_child(&room).unwrap();
    let light = PointLight::with_position(Color3f::ONE, Point3f::ZERO, Point3f::new(1.0, 0.0, 0.0))
        .unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    light
        .set_shadow(Some(&shadowing(ShadowFilter::Hard, 512)))
        .unwrap();
    scene.add_child(&light).unwrap();
    let u = universe(&scene, DVec3::new(0.0, 0.5, 2.0));
    let mut r = Renderer::default();
    let snap = r.snapshot(u.get_locale(), u.get_viewer().get_view(), W, H);
    let faces = r.render_snapshot(&snap).stats.shadow_faces;
    assert_eq!(faces, 6);
    let map = r.shadow_maps()[0].as_ref().expect("the point light's map");
    let to_eye = snap.camera.view.matrix();
    let light_eye = to_eye.transform_point3(DVec3::ZERO).as_vec3();
    // Directions over the whole sphere, at radius 2.5 (inside the room).
    let (mut dark, mut lit) = (0, 0);
    let steps = 120;
    for i in 0..steps {
        for j in 0..2 * steps {
            let theta = std::f64::consts::PI * (i as f64 + 0.5) / steps as f64;
            let phi = std::f64::consts::PI * j as f64 / steps as f64;
            let d = DVec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            );
            let p = d * 2.5;
            let in_shadow = |m: f64| {
                casters
                    .iter()
                    .any(|&(c, h)| hits_box(DVec3::ZERO, d, 2.5, c, h + m))
            };
            let pe = to_eye.transform_point3(p).as_vec3();
            let l = (light_eye - pe).normalize();
            let s = shadow_factor(map, pe, l, l);
            if in_shadow(-0.01) {
                assert_eq!(s, 0.0, "direction {d} should be in shadow");
                dark += 1;
            } else if !in_shadow(0.01) {
                assert_eq!(s, 1.0, "direction {d} should be lit");
                lit += 1;
            }
        }
    }
    assert!(
        dark > 1000 && lit > 10_000,
        "{dark} shadow and {lit} lit directions"
    );
}

/// The number of pixels that differ between the picture with and without shadows.
fn changed_by_shadows(u: &SimpleUniverse, shade: ShadeModel) -> usize {
    let (on, faces) = render(u, options(true, shade));
    assert!(faces > 0, "a map is drawn");
    let (off, _) = render(u, options(false, shade));
    on.pixels()
        .zip(off.pixels())
        .filter(|(a, b)| a != b)
        .count()
}

#[test]
fn no_acne_on_a_floor_lit_at_a_grazing_angle() {
    // Nothing occludes the floor, which casts onto itself: at the default bias and filter no
    // pixel may darken, per pixel or per vertex, for each kind of light.
    let a = 85f64.to_radians();
    let directional = DirectionalLight::with_direction(
        Color3f::ONE,
        Vector3f::new(a.sin() as f32, -a.cos() as f32, 0.2),
    )
    .unwrap();
    let point = PointLight::with_position(
        Color3f::ONE,
        Point3f::new(-2.5, 0.15, 0.3),
        Point3f::new(1.0, 0.0, 0.0),
    )
    .unwrap();
    let spot = SpotLight::with_cone(
        Color3f::ONE,
        Point3f::new(-2.5, 0.2, 0.0),
        Point3f::new(1.0, 0.0, 0.0),
        Vector3f::new(1.0, -0.1, 0.0),
        0.8,
        0.0,
    )
    .unwrap();
    let lights: [(&str, Light); 3] = [
        ("directional", directional.into()),
        ("point", point.into()),
        ("spot", spot.into()),
    ];
    for (name, light) in lights {
        light.set_influencing_bounds(everywhere()).unwrap();
        let scene = BranchGroup::new();
        scene.add_child(&floor(8)).unwrap();
        scene.add_child(&*light).unwrap();
        let u = universe(&scene, DVec3::new(0.3, 3.0, 3.0));
        for shade in [ShadeModel::Phong, ShadeModel::Gouraud] {
            assert_eq!(changed_by_shadows(&u, shade), 0, "{name} light, {shade:?}");
        }
    }
}

#[test]
fn per_vertex_shadows_are_coarse() {
    // Gouraud shading takes S_j at the vertices of a 16×16 grid: inside the shadow the floor is
    // as dark as with per-pixel shadows, but the edge is smeared over whole grid cells.
    let dir = DVec3::new(0.4, -1.0, 0.3);
    let scene = BranchGroup::new();
    scene.add_child(&floor(16)).unwrap();
    scene
        .add_child(&box_at(DVec3::new(0.0, 0.6, 0.0), 0.45))
        .unwrap();
    let light = DirectionalLight::with_direction(Color3f::ONE, dir.as_vec3()).unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    scene.add_child(&light).unwrap();
    let u = universe(&scene, DVec3::new(0.5, 4.0, 4.0));
    let (phong, _) = render(&u, options(true, ShadeModel::Phong));
    let (gouraud, _) = render(&u, options(true, ShadeModel::Gouraud));
    let (gouraud_off, _) = render(&u, options(false, ShadeModel::Gouraud));
    let black = |img: &image::RgbaImage| img.pixels().filter(|p| p.0[..3] == [0, 0, 0]).count();
    assert!(
        black(&gouraud) > black(&gouraud_off) + 500,
        "vertices in the shadow are dark"
    );
    let differ = phong
        .pixels()
        .zip(gouraud.pixels())
        .filter(|(a, b)| a.0.iter().zip(b.0).any(|(x, y)| x.abs_diff(y) > 40))
        .count();
    assert!(
        differ > 200,
        "the per-vertex edge is coarse: {differ} pixels differ"
    );
}

#[test]
fn a_light_with_nothing_to_cast_does_no_work() {
    let app = matte();
    let ra = RenderingAttributes::new();
    ra.set_casts_shadows(false).unwrap();
    app.set_rendering_attributes(ra).unwrap();
    let plane = floor(1);
    plane.set_appearance(Some(app)).unwrap();
    let scene = BranchGroup::new();
    scene.add_child(&plane).unwrap();
    let light = DirectionalLight::with_direction(Color3f::ONE, Vector3f::NEG_Y).unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    light.set_shadow(Some(&ShadowAttributes::new())).unwrap();
    scene.add_child(&light).unwrap();
    // A light that reaches nothing has nothing to do either.
    let far = PointLight::new();
    far.set_influencing_bounds(Bounds::from(BoundingSphere::new(Point3d::splat(50.0), 1.0)))
        .unwrap();
    far.set_shadow(Some(&ShadowAttributes::new())).unwrap();
    scene.add_child(&far).unwrap();
    let u = universe(&scene, DVec3::new(0.0, 3.0, 3.0));
    let (img, faces) = render(&u, options(true, ShadeModel::Phong));
    assert_eq!(faces, 0);
    let (plain, _) = render(&u, options(false, ShadeModel::Phong));
    assert_eq!(img, plain);
}

#[test]
fn shadow_capabilities_are_enforced_on_live_lights_and_shapes() {
    let light = DirectionalLight::new();
    let attrs = ShadowAttributes::new();
    light.set_shadow(Some(&attrs)).unwrap();
    let ra = RenderingAttributes::new();
    let app = Appearance::new();
    app.set_rendering_attributes(ra.clone()).unwrap();
    let shape = Shape3D::new(None, Some(app));
    let scene = BranchGroup::new();
    scene.add_child(&light).unwrap();
    scene.add_child(&shape).unwrap();
    let _u = universe(&scene, DVec3::new(0.0, 0.0, 3.0));
    assert!(attrs.is_live());
    assert!(matches!(
        light.set_shadow(None),
        Err(J3dError::CapabilityNotSet(_))
    ));
    assert!(matches!(
        attrs.set_map_size(512),
        Err(J3dError::CapabilityNotSet(_))
    ));
    assert!(matches!(
        ra.set_casts_shadows(false),
        Err(J3dError::CapabilityNotSet(_))
    ));
    // The READ bits are set by default, as in Java 3D.
    assert_eq!(attrs.get_map_size().unwrap(), 1024);
    assert!(light.get_shadow().unwrap().is_some());
    assert!(ra.get_receives_shadows().unwrap());
    // An ambient light has nothing to cast along.
    assert!(AmbientLight::new().set_shadow(Some(&attrs)).is_err());
}

#[test]
fn the_probe_shows_each_lights_shadow_factor() {
    let scene = BranchGroup::new();
    scene.add_child(&floor(1)).unwrap();
    scene
        .add_child(&box_at(DVec3::new(0.0, 0.6, 0.0), 0.3))
        .unwrap();
    let light =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.4, -1.0, 0.3)).unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    light.set_shadow(Some(&ShadowAttributes::new())).unwrap();
    scene.add_child(&light).unwrap();
    let u = universe(&scene, DVec3::new(0.5, 4.0, 4.0));
    let mut r = Renderer::new(options(false, ShadeModel::Phong));
    let snap = r.snapshot(u.get_locale(), u.get_viewer().get_view(), W, H);
    let image = r.render_snapshot(&snap).image.clone();
    let (mut dark, mut lit) = (0, 0);
    for y in (0..H).step_by(3) {
        for x in (0..W).step_by(3) {
            let Some(p) = r.probe(&snap, x, y) else {
                continue;
            };
            // The floor is the first shape; its only light is the directional one.
            if p.shape != 0 {
                continue;
            }
            let s = p.at_pixel.as_ref().unwrap().lights[0].shadow;
            let rendered = image.get_pixel(x, y).0;
            let predicted = (p.predicted().x.clamp(0.0, 1.0) * 255.0).round() as i32;
            assert!(
                (predicted - rendered[0] as i32).abs() <= 1,
                "({x}, {y}): {p:?}"
            );
            if s == 0.0 {
                dark += 1;
                assert_eq!(rendered[..3], [0, 0, 0]);
            } else if s == 1.0 {
                lit += 1;
            }
        }
    }
    assert!(
        dark > 50 && lit > 1000,
        "{dark} shadowed and {lit} lit pixels probed"
    );
}

#[test]
fn a_cube_map_larger_than_2048_is_drawn_at_2048_with_a_warning() {
    let scene = BranchGroup::new();
    scene.add_child(&floor(1)).unwrap();
    scene
        .add_child(&box_at(DVec3::new(0.0, 0.5, 0.0), 0.2))
        .unwrap();
    let light = PointLight::with_position(
        Color3f::ONE,
        Point3f::new(0.0, 1.5, 0.0),
        Point3f::new(1.0, 0.0, 0.0),
    )
    .unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    light
        .set_shadow(Some(&shadowing(ShadowFilter::Hard, 4096)))
        .unwrap();
    scene.add_child(&light).unwrap();
    let u = universe(&scene, DVec3::new(0.0, 3.0, 3.0));
    let mut r = Renderer::default();
    let f = r
        .render(u.get_locale(), u.get_viewer().get_view(), 64, 64, 0.0)
        .unwrap();
    assert_eq!(f.stats.shadow_faces, 6);
    assert!(
        f.warnings.iter().any(|w| w.contains("2048")),
        "{:?}",
        f.warnings
    );
    assert_eq!(r.shadow_maps()[0].as_ref().unwrap().size, 2048);
}

/// Draws `u` at `time_ms` with `r`: the picture and (faces in use, faces reused).
fn frame(r: &mut Renderer, u: &SimpleUniverse, time_ms: f64) -> (image::RgbaImage, (u32, u32)) {
    let f = r
        .render(u.get_locale(), u.get_viewer().get_view(), W, H, time_ms)
        .unwrap();
    let s = f.stats;
    (f.image.clone(), (s.shadow_faces, s.shadow_faces_reused))
}

#[test]
fn a_reused_map_is_redrawn_when_its_light_or_a_caster_changes() {
    let scene = BranchGroup::new();
    scene.add_child(&floor(4)).unwrap();
    let caster = box_at(DVec3::new(0.0, 0.6, 0.0), 0.3);
    caster
        .set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)
        .unwrap();
    scene.add_child(&caster).unwrap();
    let sun = DirectionalLight::with_direction(Color3f::splat(0.6), Vector3f::new(0.4, -1.0, 0.3))
        .unwrap();
    sun.set_influencing_bounds(everywhere()).unwrap();
    sun.set_capability(DirectionalLight::ALLOW_DIRECTION_WRITE)
        .unwrap();
    sun.set_shadow(Some(&shadowing(ShadowFilter::Hard, 512)))
        .unwrap();
    scene.add_child(&sun).unwrap();
    let lamp = PointLight::with_position(
        Color3f::splat(0.6),
        Point3f::new(-0.8, 1.5, 0.5),
        Point3f::new(1.0, 0.0, 0.0),
    )
    .unwrap();
    lamp.set_influencing_bounds(everywhere()).unwrap();
    lamp.set_shadow(Some(&shadowing(ShadowFilter::Hard, 256)))
        .unwrap();
    scene.add_child(&lamp).unwrap();
    let u = universe(&scene, DVec3::new(0.5, 4.0, 4.0));
    let reusing = RenderOptions {
        reuse_shadow_maps: true,
        ..options(false, ShadeModel::Phong)
    };
    let mut r = Renderer::new(reusing);
    // What a renderer without reuse draws of the scene as it is now.
    let fresh = |u: &SimpleUniverse| {
        let mut r = Renderer::new(options(false, ShadeModel::Phong));
        frame(&mut r, u, 0.0).0
    };
    // One face for the directional light, six for the point light.
    let (first, faces) = frame(&mut r, &u, 0.0);
    assert_eq!(faces, (7, 0));
    let (again, faces) = frame(&mut r, &u, 0.0);
    assert_eq!(faces, (7, 7));
    assert_eq!(again, first);
    // A caster moves: both maps are drawn again.
    let mut t = Transform3D::new();
    t.set_translation(DVec3::new(0.5, 0.6, -0.2));
    caster.set_transform(&t).unwrap();
    let (moved, faces) = frame(&mut r, &u, 0.0);
    assert_eq!(faces, (7, 0));
    assert_ne!(moved, first);
    assert_eq!(moved, fresh(&u));
    assert_eq!(frame(&mut r, &u, 0.0).1, (7, 7));
    // The directional light turns: its map is drawn again, the point light's is kept.
    sun.set_direction(Vector3f::new(-0.5, -1.0, 0.2)).unwrap();
    let (turned, faces) = frame(&mut r, &u, 0.0);
    assert_eq!(faces, (7, 6));
    assert_ne!(turned, moved);
    assert_eq!(turned, fresh(&u));
    // Without reuse every frame draws every face.
    let mut plain = Renderer::new(options(false, ShadeModel::Phong));
    frame(&mut plain, &u, 0.0);
    assert_eq!(frame(&mut plain, &u, 0.0).1, (7, 0));
}

#[test]
fn a_reused_map_follows_an_animated_light() {
    // ShadowExample's light orbits: every new time draws its map again, the same time
    // reuses it, and each picture is the one a fresh renderer draws.
    let u = (j3d::lectures::find("shadow_example").unwrap().build)().unwrap();
    let reusing = RenderOptions {
        reuse_shadow_maps: true,
        ..RenderOptions::default()
    };
    let mut r = Renderer::new(reusing);
    let mut last = None;
    for (t, reused) in [
        (0.0, false),
        (0.0, true),
        (700.0, false),
        (1400.0, false),
        (1400.0, true),
    ] {
        let (img, (faces, kept)) = frame(&mut r, &u, t);
        assert!(faces > 0, "ShadowExample casts shadows");
        assert_eq!(kept, if reused { faces } else { 0 }, "t = {t}");
        let mut fresh = Renderer::default();
        assert_eq!(img, frame(&mut fresh, &u, t).0, "t = {t}");
        if !reused {
            assert_ne!(Some(&img), last.as_ref(), "t = {t}: the shadow moves");
        }
        last = Some(img);
    }
}

#[test]
fn unlit_shapes_cast_shadows_but_receive_none() {
    // A box without a Material, and one whose Material has lighting off: both are unlit
    // and opaque, so both block the light; the floor under them is exactly as dark as
    // under a lit box.
    let dir = DVec3::new(0.4, -1.0, 0.3);
    let (c, h) = (DVec3::new(0.0, 0.6, 0.0), 0.3);
    let no_material = Appearance::new();
    let lighting_off = matte();
    let m = Material::new();
    m.set_lighting_enable(false).unwrap();
    lighting_off.set_material(m).unwrap();
    for (what, app) in [("no Material", no_material), ("lighting off", lighting_off)] {
        let mut t = Transform3D::new();
        t.set_translation(c);
        let tg = TransformGroup::with_transform(&t).unwrap();
        tg.add_child(&Box::with_size(h as f32, h as f32, h as f32, Some(app)).unwrap())
            .unwrap();
        let scene = BranchGroup::new();
        scene.add_child(&floor(1)).unwrap();
        scene.add_child(&tg).unwrap();
        let light = DirectionalLight::with_direction(Color3f::ONE, dir.as_vec3()).unwrap();
        light.set_influencing_bounds(everywhere()).unwrap();
        light.set_capability(Light::ALLOW_SHADOW_WRITE).unwrap();
        light
            .set_shadow(Some(&shadowing(ShadowFilter::Hard, 2048)))
            .unwrap();
        scene.add_child(&light).unwrap();
        let u = universe(&scene, DVec3::new(0.5, 4.0, 4.0));
        let (on, faces) = render(&u, options(false, ShadeModel::Phong));
        assert_eq!(faces, 1, "{what}");
        light.set_shadow(None).unwrap();
        let (off, _) = render(&u, options(false, ShadeModel::Phong));
        let to_light = |_| (-dir.normalize(), f64::INFINITY);
        let (dark, lit) = check_floor(&u, &on, &off, &[(c, h)], to_light, 0.03);
        assert!(
            dark > 500 && lit > 20_000,
            "{what}: {dark} shadow and {lit} lit pixels"
        );
    }
    // An unlit shape alone has nothing to receive its shadow: no map, no work.
    let unlit = Box::with_size(0.2, 0.2, 0.2, Some(Appearance::new())).unwrap();
    let lonely = BranchGroup::new();
    lonely.add_child(&unlit).unwrap();
    let light = DirectionalLight::with_direction(Color3f::ONE, dir.as_vec3()).unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    light.set_shadow(Some(&ShadowAttributes::new())).unwrap();
    lonely.add_child(&light).unwrap();
    let u = universe(&lonely, DVec3::new(0.5, 4.0, 4.0));
    assert_eq!(render(&u, options(false, ShadeModel::Phong)).1, 0);
}
