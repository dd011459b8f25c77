//! Pixels whose value follows from the lighting equation by hand.
//!
//! Each scene is one flat-shaded triangle whose provoking (last) vertex sits at the origin
//! with normal +Z, so every pixel of the triangle carries exactly the colour lit at that
//! vertex. The expected values are computed here from the formula of JAVA3D-REFERENCE.md
//! §3.7 in double precision, independently of the renderer's code, then rounded the way
//! OpenGL does (×255, ties to even).

use j3d_core::*;
use j3d_render::Renderer;
use j3d_utils::universe::SimpleUniverse;

const SIZE: u32 = 256;
/// A pixel inside the triangle (−0.5,−0.5), (0.5,−0.5), (0,0): world (0.0, −0.41, 0).
const PROBE: (u32, u32) = (128, 180);

fn quantize(c: f64) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}

fn expected(rgb: [f64; 3]) -> [u8; 3] {
    rgb.map(quantize)
}

struct Scene {
    universe: SimpleUniverse,
    lights: BranchGroup,
}

fn scene(material: Material) -> Scene {
    let universe = nominal_universe();
    let tri = TriangleArray::new(3, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
    tri.set_coordinates(
        0,
        &[
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::new(0.5, -0.5, 0.0),
            Point3f::ZERO,
        ],
    )
    .unwrap();
    tri.set_normals(0, &[Vector3f::Z; 3]).unwrap();
    let app = Appearance::new();
    app.set_material(material).unwrap();
    app.set_coloring_attributes(
        ColoringAttributes::with_color(Color3f::ONE, ColoringAttributes::SHADE_FLAT).unwrap(),
    )
    .unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(tri), Some(app))).unwrap();
    universe.add_branch_graph(&root).unwrap();
    Scene {
        universe,
        lights: BranchGroup::new(),
    }
}

/// A SimpleUniverse with the nominal viewing transform (eye at z = 2.414).
fn nominal_universe() -> SimpleUniverse {
    let universe = SimpleUniverse::new().unwrap();
    universe
        .get_viewing_platform()
        .set_nominal_viewing_transform()
        .unwrap();
    universe
}

/// The square [−half, half]² at depth `z`, wound counter-clockwise towards the viewer.
fn square(half: f32, z: f32, format: i32) -> GeometryArray {
    let q = QuadArray::new(4, format).unwrap();
    q.set_coordinates(
        0,
        &[
            Point3f::new(-half, -half, z),
            Point3f::new(half, -half, z),
            Point3f::new(half, half, z),
            Point3f::new(-half, half, z),
        ],
    )
    .unwrap();
    q
}

fn everywhere() -> Bounds {
    BoundingSphere::new(Point3d::ZERO, 100.0).into()
}

fn probe(s: Scene) -> [u8; 3] {
    s.universe.add_branch_graph(&s.lights).unwrap();
    let mut r = Renderer::default();
    let f = r
        .render(
            s.universe.get_locale(),
            s.universe.get_viewer().get_view(),
            SIZE,
            SIZE,
            0.0,
        )
        .unwrap();
    let p = f.image.get_pixel(PROBE.0, PROBE.1);
    [p[0], p[1], p[2]]
}

fn material(a: [f32; 3], e: [f32; 3], d: [f32; 3], s: [f32; 3], shin: f32) -> Material {
    Material::with_colors(a.into(), e.into(), d.into(), s.into(), shin).unwrap()
}

#[test]
fn ambient_only() {
    let s = scene(material([0.8, 0.2, 0.2], [0.0; 3], [0.0; 3], [0.0; 3], 1.0));
    let a = AmbientLight::with_color(Color3f::splat(0.5)).unwrap();
    a.set_influencing_bounds(everywhere()).unwrap();
    s.lights.add_child(&a).unwrap();
    // I = Ka·Ia = (0.4, 0.1, 0.1) → (102, 25.5, 25.5) → ties to even → (102, 26, 26).
    assert_eq!(probe(s), [102, 26, 26]);
}

#[test]
fn ambient_lights_sum_and_clamp_before_ka() {
    let s = scene(material(
        [0.5, 0.5, 0.5],
        [0.1, 0.0, 0.0],
        [0.0; 3],
        [0.0; 3],
        1.0,
    ));
    for _ in 0..3 {
        let a = AmbientLight::with_color(Color3f::splat(0.6)).unwrap();
        a.set_influencing_bounds(everywhere()).unwrap();
        s.lights.add_child(&a).unwrap();
    }
    // Ke + Ka·min(1, 1.8) = (0.6, 0.5, 0.5).
    assert_eq!(probe(s), expected([0.6, 0.5, 0.5]));
}

#[test]
fn directional_diffuse_at_the_normal() {
    let s = scene(material([0.0; 3], [0.0; 3], [0.8; 3], [0.0; 3], 1.0));
    let l =
        DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(-1.0, -1.0, -1.0)).unwrap();
    l.set_influencing_bounds(everywhere()).unwrap();
    s.lights.add_child(&l).unwrap();
    let ndotl = 1.0 / 3f64.sqrt();
    assert_eq!(probe(s), expected([0.8 * ndotl; 3]));
    assert_eq!(expected([0.8 * ndotl; 3]), [118, 118, 118]);
}

#[test]
fn point_light_attenuation_and_specular() {
    let s = scene(material(
        [0.2; 3],
        [0.0; 3],
        [0.1, 0.1, 0.7],
        [0.5; 3],
        64.0,
    ));
    let a = AmbientLight::with_color(Color3f::splat(0.2)).unwrap();
    a.set_influencing_bounds(everywhere()).unwrap();
    s.lights.add_child(&a).unwrap();
    let p = PointLight::with_position(
        Color3f::ONE,
        Point3f::new(1.0, 1.0, 1.5),
        Point3f::new(0.5, 0.5, 0.25),
    )
    .unwrap();
    p.set_influencing_bounds(everywhere()).unwrap();
    s.lights.add_child(&p).unwrap();
    // At the origin: d = |(1, 1, 1.5)|, l = (1, 1, 1.5)/d, h = normalize(l + (0, 0, 1)).
    let d = (1.0f64 + 1.0 + 2.25).sqrt();
    let att = 1.0 / (0.5 + 0.5 * d + 0.25 * d * d);
    let l = [1.0 / d, 1.0 / d, 1.5 / d];
    let h = [l[0], l[1], l[2] + 1.0];
    let hl = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
    let spec = 0.5 * (h[2] / hl).powf(64.0);
    let rgb = [0.1, 0.1, 0.7].map(|kd| 0.04 + att * (kd * l[2] + spec));
    assert_eq!(probe(s), expected(rgb));
}

fn spot_scene(light_at: Point3f) -> Scene {
    let s = scene(material([0.0; 3], [0.0; 3], [1.0; 3], [0.0; 3], 1.0));
    let spot = SpotLight::with_cone(
        Color3f::ONE,
        light_at,
        Point3f::new(1.0, 0.0, 0.0),
        Vector3f::new(0.0, 0.0, -1.0),
        0.3,
        2.0,
    )
    .unwrap();
    spot.set_influencing_bounds(everywhere()).unwrap();
    s.lights.add_child(&spot).unwrap();
    s
}

#[test]
fn spot_light_inside_the_cone() {
    // The vertex is 0.2 off the axis of a spot 1.5 above: cos = 1.5/|(0.2, 0, 1.5)|,
    // inside the 0.3 rad cone; spot = cos², diffuse n·l = cos as well.
    let s = spot_scene(Point3f::new(0.2, 0.0, 1.5));
    let cos = 1.5 / (0.04f64 + 2.25).sqrt();
    assert!(cos > 0.3f64.cos());
    assert_eq!(probe(s), expected([cos.powi(2) * cos; 3]));
}

#[test]
fn spot_light_outside_the_cone_is_dark() {
    // 0.6 off axis at height 1.5 is 0.38 rad off the axis: outside the 0.3 rad cone.
    let s = spot_scene(Point3f::new(0.6, 0.0, 1.5));
    assert_eq!(probe(s), [0, 0, 0]);
}

#[test]
fn bounds_that_miss_the_shape_exclude_the_light() {
    let s = scene(material([0.5; 3], [0.0; 3], [1.0; 3], [0.0; 3], 1.0));
    let a = AmbientLight::with_color(Color3f::splat(0.4)).unwrap();
    a.set_influencing_bounds(everywhere()).unwrap();
    s.lights.add_child(&a).unwrap();
    let l = DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, -1.0)).unwrap();
    l.set_influencing_bounds(Bounds::from(BoundingSphere::new(
        Point3d::new(5.0, 0.0, 0.0),
        1.0,
    )))
    .unwrap();
    s.lights.add_child(&l).unwrap();
    // Only the ambient term: 0.5 · 0.4 = 0.2 → 51.
    assert_eq!(probe(s), [51, 51, 51]);
}

#[test]
fn a_light_without_bounds_lights_nothing() {
    let s = scene(material([0.0; 3], [0.0; 3], [1.0; 3], [0.0; 3], 1.0));
    let l = DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, -1.0)).unwrap();
    s.lights.add_child(&l).unwrap();
    assert_eq!(probe(s), [0, 0, 0]);
}

#[test]
fn emissive_is_not_added_without_lighting() {
    // No normals → lighting off → the ColoringAttributes colour (white), emissive ignored.
    let universe = nominal_universe();
    let tri = TriangleArray::new(3, GeometryArray::COORDINATES).unwrap();
    tri.set_coordinates(
        0,
        &[
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::new(0.5, -0.5, 0.0),
            Point3f::ZERO,
        ],
    )
    .unwrap();
    let app = Appearance::new();
    app.set_material(material([0.0; 3], [1.0, 0.0, 0.0], [0.0; 3], [0.0; 3], 1.0))
        .unwrap();
    app.set_coloring_attributes(
        ColoringAttributes::with_color(
            Color3f::new(0.2, 0.4, 0.6),
            ColoringAttributes::SHADE_GOURAUD,
        )
        .unwrap(),
    )
    .unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(tri), Some(app))).unwrap();
    universe.add_branch_graph(&root).unwrap();
    assert_eq!(
        probe(Scene {
            universe,
            lights: BranchGroup::new()
        }),
        [51, 102, 153]
    );
}

#[test]
fn background_colour_clears_with_ties_to_even() {
    let universe = SimpleUniverse::new().unwrap();
    let root = BranchGroup::new();
    let bg = Background::with_color(Color3f::new(0.2, 0.3, 0.5)).unwrap();
    bg.set_application_bounds(everywhere()).unwrap();
    root.add_child(&bg).unwrap();
    universe.add_branch_graph(&root).unwrap();
    let mut r = Renderer::default();
    let f = r
        .render(
            universe.get_locale(),
            universe.get_viewer().get_view(),
            8,
            8,
            0.0,
        )
        .unwrap();
    let p = f.image.get_pixel(3, 3);
    assert_eq!([p[0], p[1], p[2]], [51, 76, 128]);
}

/// An unlit white quad facing the viewer at z = `z`, under fog, over a black background.
fn fogged_quad(z: f32, fog: Fog) -> SimpleUniverse {
    let universe = nominal_universe();
    let q = square(0.2, z, GeometryArray::COORDINATES);
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(q), None)).unwrap();
    fog.set_influencing_bounds(everywhere()).unwrap();
    root.add_child(&fog).unwrap();
    universe.add_branch_graph(&root).unwrap();
    universe
}

fn centre_pixel(u: &SimpleUniverse, options: j3d_render::RenderOptions) -> [u8; 3] {
    let mut r = Renderer::new(options);
    let f = r
        .render(u.get_locale(), u.get_viewer().get_view(), SIZE, SIZE, 0.0)
        .unwrap();
    let p = f.image.get_pixel(SIZE / 2, SIZE / 2);
    [p[0], p[1], p[2]]
}

#[test]
fn linear_fog_at_a_known_depth() {
    // The quad at z = 1 is 1.414 from the eye: f = (4 − 1.414)/(4 − 0.1), colour
    // f·1 + (1 − f)·0.5. Java 3D measured 212 (LECTURES.md finding 3).
    let u = fogged_quad(
        1.0,
        LinearFog::with_distances(Color3f::splat(0.5), 0.1, 4.0).unwrap(),
    );
    let d = 2.414_213_6 - 1.0;
    let f = (4.0 - d) / 3.9;
    assert_eq!(
        centre_pixel(&u, Default::default()),
        expected([f + (1.0 - f) * 0.5; 3])
    );
    assert_eq!(expected([f + (1.0 - f) * 0.5; 3]), [212; 3]);
}

#[test]
fn exponential_fog_at_a_known_depth() {
    // Density 0.5 at 2.414 from the eye (z = 0): f = e^(−1.207).
    let u = fogged_quad(
        0.0,
        ExponentialFog::with_density(Color3f::splat(0.5), 0.5).unwrap(),
    );
    let f = (-0.5f64 * 2.414_213_6).exp();
    assert_eq!(
        centre_pixel(&u, Default::default()),
        expected([f + (1.0 - f) * 0.5; 3])
    );
}

#[test]
fn fog_in_metres_is_thinner() {
    // In metres a virtual unit is half the canvas width: 256 px at 90 dpi → 0.0361 m.
    let u = fogged_quad(
        0.0,
        ExponentialFog::with_density(Color3f::splat(0.5), 0.5).unwrap(),
    );
    let metres = 2.414_213_6 * 256.0 * 0.0254 / 90.0 / 2.0;
    let f = (-0.5f64 * metres).exp();
    let options = j3d_render::RenderOptions {
        fog_in_metres: true,
        ..Default::default()
    };
    assert_eq!(
        centre_pixel(&u, options),
        expected([f + (1.0 - f) * 0.5; 3])
    );
}

#[test]
fn a_line_covers_the_pixel_centres_it_passes() {
    // World x from −0.5 to 0.5 at y = 0.1 is pixels 64.0 to 192.0 on row 115.2 of a
    // 256-pixel canvas: the centres 64.5 … 191.5, i.e. 128 pixels on row 115; neither end
    // lies inside a pixel's diamond, so nothing is added or dropped there.
    let universe = nominal_universe();
    let line = LineArray::new(2, GeometryArray::COORDINATES).unwrap();
    line.set_coordinates(
        0,
        &[Point3f::new(-0.5, 0.1, 0.0), Point3f::new(0.5, 0.1, 0.0)],
    )
    .unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(line), None)).unwrap();
    universe.add_branch_graph(&root).unwrap();
    let (fragments, img) = frame(&universe);
    assert_eq!(fragments, 128);
    let white = |x, y| img.get_pixel(x, y)[0] == 255;
    assert!(white(64, 115) && white(191, 115));
    assert!(!white(63, 115) && !white(192, 115) && !white(100, 114) && !white(100, 116));
}

/// A textured line: the line of the test above with texture coordinates s = 0 … 1 along it,
/// and a 2 × 1 texture, red then green, in REPLACE with nearest filtering. The texel flips
/// where s = ½: at x = 0, between pixels 127 and 128 (the line is parallel to the screen,
/// so s is linear across it). Points take the texel at their vertex.
#[test]
fn lines_and_points_are_textured_by_their_texture_coordinates() {
    let universe = nominal_universe();
    let format = GeometryArray::COORDINATES | GeometryArray::TEXTURE_COORDINATE_2;
    let line = LineArray::new(2, format).unwrap();
    line.set_coordinates(
        0,
        &[Point3f::new(-0.5, 0.1, 0.0), Point3f::new(0.5, 0.1, 0.0)],
    )
    .unwrap();
    line.set_texture_coordinates(0, &[TexCoord2f::new(0.0, 0.5), TexCoord2f::new(1.0, 0.5)])
        .unwrap();
    let point = PointArray::new(1, format).unwrap();
    point
        .set_coordinates(0, &[Point3f::new(0.0, -0.3, 0.0)])
        .unwrap();
    point
        .set_texture_coordinates(0, &[TexCoord2f::new(0.9, 0.5)])
        .unwrap();
    let image = ImageComponent2D::new(
        ImageComponent2D::FORMAT_RGB,
        2,
        1,
        vec![[255, 0, 0, 255], [0, 255, 0, 255]],
    )
    .unwrap();
    let texture = Texture2D::new(Texture2D::BASE_LEVEL, Texture2D::RGB, 2, 1).unwrap();
    texture.set_image(0, &image).unwrap();
    let app = Appearance::new();
    app.set_texture(texture).unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(line), Some(app.clone())))
        .unwrap();
    root.add_child(&Shape3D::new(Some(point), Some(app)))
        .unwrap();
    universe.add_branch_graph(&root).unwrap();
    let (fragments, img) = frame(&universe);
    assert_eq!(fragments, 129, "128 line pixels and the point");
    let rgb = |x, y| {
        let p: &image::Rgba<u8> = img.get_pixel(x, y);
        [p[0], p[1], p[2]]
    };
    assert_eq!(rgb(64, 115), [255, 0, 0]);
    assert_eq!(rgb(127, 115), [255, 0, 0]);
    assert_eq!(rgb(128, 115), [0, 255, 0]);
    assert_eq!(rgb(191, 115), [0, 255, 0]);
    // The point at (0, −0.3) lies below the line: the only green pixel there.
    let green_point = (0..SIZE)
        .flat_map(|y| (0..SIZE).map(move |x| (x, y)))
        .filter(|&(x, y)| y > 120 && rgb(x, y) == [0, 255, 0])
        .count();
    assert_eq!(
        green_point, 1,
        "the point shows the texel at s = 0.9: green"
    );
}

fn back_facing_triangle(flip: bool, half_width: f32) -> [u8; 3] {
    // The triangle of `scene` (at half width 0.5), wound clockwise as seen from the viewer,
    // with its normal still pointing at the viewer; the light comes from behind it (travels
    // along +Z).
    let universe = nominal_universe();
    let tri = TriangleArray::new(3, GeometryArray::COORDINATES | GeometryArray::NORMALS).unwrap();
    tri.set_coordinates(
        0,
        &[
            Point3f::new(half_width, -half_width, 0.0),
            Point3f::new(-half_width, -half_width, 0.0),
            Point3f::ZERO,
        ],
    )
    .unwrap();
    tri.set_normals(0, &[Vector3f::Z; 3]).unwrap();
    let app = Appearance::new();
    app.set_material(material(
        [0.0; 3],
        [0.0; 3],
        [1.0, 0.5, 0.25],
        [0.0; 3],
        1.0,
    ))
    .unwrap();
    app.set_polygon_attributes(
        PolygonAttributes::with_normal_flip(
            PolygonAttributes::POLYGON_FILL,
            PolygonAttributes::CULL_NONE,
            0.0,
            flip,
        )
        .unwrap(),
    )
    .unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(tri), Some(app))).unwrap();
    let l = DirectionalLight::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, 1.0)).unwrap();
    l.set_influencing_bounds(everywhere()).unwrap();
    root.add_child(&l).unwrap();
    universe.add_branch_graph(&root).unwrap();
    probe(Scene {
        universe,
        lights: BranchGroup::new(),
    })
}

#[test]
fn two_sided_lighting_flips_the_normal_of_back_faces() {
    // Without the flip the back face is lit with its own normal (+Z) by a light from −Z
    // travelling along +Z: n·l = −1, dark. With backFaceNormalFlip and CULL_NONE it is lit
    // with −Z: n·l = 1, the full diffuse colour.
    assert_eq!(back_facing_triangle(false, 0.5), [0, 0, 0]);
    assert_eq!(back_facing_triangle(true, 0.5), expected([1.0, 0.5, 0.25]));
    // So do the pieces the clipper cuts from a triangle far larger than the view.
    assert_eq!(back_facing_triangle(false, 1000.0), [0, 0, 0]);
    assert_eq!(
        back_facing_triangle(true, 1000.0),
        expected([1.0, 0.5, 0.25])
    );
}

#[test]
fn points_draw_the_pixel_that_holds_them() {
    let universe = nominal_universe();
    let pts = PointArray::new(2, GeometryArray::COORDINATES).unwrap();
    // World (0, 0) is pixel (128.0, 128.0): the pixel (128, 128); world (−0.5, 0.1) is
    // (64.0, 115.2): the pixel (64, 115).
    pts.set_coordinates(0, &[Point3f::ZERO, Point3f::new(-0.5, 0.1, 0.0)])
        .unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(pts), None)).unwrap();
    universe.add_branch_graph(&root).unwrap();
    let mut r = Renderer::default();
    let f = r
        .render(
            universe.get_locale(),
            universe.get_viewer().get_view(),
            SIZE,
            SIZE,
            0.0,
        )
        .unwrap();
    assert_eq!(f.stats.fragments, 2);
    assert_eq!(f.image.get_pixel(128, 128)[0], 255);
    assert_eq!(f.image.get_pixel(64, 115)[0], 255);
}

#[test]
fn blended_pixel_over_a_known_background_with_each_factor_pair() {
    // An unlit quad of colour (0.8, 0.4, 0.2) and transparency 0.25 (α = 0.75, 191) over the
    // background (0.2, 0.3, 0.5) = (51, 76, 128): mul8(s, α) + mul8(d, 255 − α) per channel.
    let mul8 = |a: u32, b: u32| (a * b + 127) / 255;
    let (s, d) = ([204u32, 102, 51], [51u32, 76, 128]);
    let cases = [
        (
            TransparencyAttributes::BLEND_SRC_ALPHA,
            TransparencyAttributes::BLEND_ONE_MINUS_SRC_ALPHA,
            s.iter()
                .zip(d)
                .map(|(&s, d)| mul8(s, 191) + mul8(d, 64))
                .collect::<Vec<_>>(),
        ),
        (
            TransparencyAttributes::BLEND_ONE,
            TransparencyAttributes::BLEND_ONE,
            s.iter().zip(d).map(|(&s, d)| (s + d).min(255)).collect(),
        ),
        (
            TransparencyAttributes::BLEND_DST_COLOR,
            TransparencyAttributes::BLEND_ZERO,
            s.iter().zip(d).map(|(&s, d)| mul8(s, d)).collect(),
        ),
    ];
    for (src, dst, want) in cases {
        let universe = nominal_universe();
        let q = square(0.5, 0.0, GeometryArray::COORDINATES);
        let app = Appearance::new();
        app.set_coloring_attributes(
            ColoringAttributes::with_color(
                Color3f::new(0.8, 0.4, 0.2),
                ColoringAttributes::SHADE_GOURAUD,
            )
            .unwrap(),
        )
        .unwrap();
        app.set_transparency_attributes(
            TransparencyAttributes::with_blend_functions(
                TransparencyAttributes::BLENDED,
                0.25,
                src,
                dst,
            )
            .unwrap(),
        )
        .unwrap();
        let root = BranchGroup::new();
        root.add_child(&Shape3D::new(Some(q), Some(app))).unwrap();
        let bg = Background::with_color(Color3f::new(0.2, 0.3, 0.5)).unwrap();
        bg.set_application_bounds(everywhere()).unwrap();
        root.add_child(&bg).unwrap();
        universe.add_branch_graph(&root).unwrap();
        let p = probe(Scene {
            universe,
            lights: BranchGroup::new(),
        });
        assert_eq!(p.map(u32::from).to_vec(), want, "factors ({src}, {dst})");
    }
}

/// A lit quad at z = 0 with s = 0.5x + 0.5 and t = 0.5y + 0.5 from TexCoordGeneration,
/// bump mapped by a height map that rises 4/255 per texel in s, lit by one directional light.
fn bumped_quad_centre(height_scale: Option<f32>, light_direction: Vector3f) -> [u8; 3] {
    let universe = nominal_universe();
    let q = square(
        0.5,
        0.0,
        GeometryArray::COORDINATES | GeometryArray::NORMALS,
    );
    q.set_normals(0, &[Vector3f::Z; 4]).unwrap();
    let app = Appearance::new();
    app.set_material(material([0.0; 3], [0.0; 3], [0.8; 3], [0.0; 3], 1.0))
        .unwrap();
    let tcg = TexCoordGeneration::new();
    tcg.set_plane_s(Vector4f::new(0.5, 0.0, 0.0, 0.5)).unwrap();
    tcg.set_plane_t(Vector4f::new(0.0, 0.5, 0.0, 0.5)).unwrap();
    app.set_tex_coord_generation(tcg).unwrap();
    if let Some(scale) = height_scale {
        let ramp = (0..4)
            .flat_map(|_| (0..64u8).map(|i| [i * 4, 0, 0, 255]))
            .collect();
        let image = ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, 64, 4, ramp).unwrap();
        app.set_bump_map(BumpMap::height_map(&image, scale).unwrap())
            .unwrap();
    }
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(q), Some(app))).unwrap();
    let light = DirectionalLight::with_direction(Color3f::ONE, light_direction).unwrap();
    light.set_influencing_bounds(everywhere()).unwrap();
    root.add_child(&light).unwrap();
    universe.add_branch_graph(&root).unwrap();
    centre_pixel(&universe, j3d_render::RenderOptions::default())
}

#[test]
fn a_height_map_tilts_the_normal_by_the_lectures_formula() {
    // B(s) = scale·red(s) rises 4/255 per texel of 1/64, so ∂B/∂s = scale·4·64/255; scale
    // 2·255/256 makes it 2. With ∂P/∂s = (2, 0, 0) and ∂P/∂t = (0, 2, 0) the lecture's
    // n + d is (−2·∂B/∂s, 0, 4) = (−4, 0, 4): the normal leans 45° against the slope.
    let scale = 2.0 * 255.0 / 256.0;
    let head_on = Vector3f::new(0.0, 0.0, -1.0);
    assert_eq!(bumped_quad_centre(None, head_on), expected([0.8; 3]));
    let cos45 = 1.0 / 2f64.sqrt();
    assert_eq!(
        bumped_quad_centre(Some(scale), head_on),
        expected([0.8 * cos45; 3])
    );
    // A light along the tilted normal lights it fully; one at right angles not at all.
    assert_eq!(
        bumped_quad_centre(Some(scale), Vector3f::new(1.0, 0.0, -1.0)),
        expected([0.8; 3])
    );
    assert_eq!(
        bumped_quad_centre(Some(scale), Vector3f::new(-1.0, 0.0, -1.0)),
        [0, 0, 0]
    );
}

#[test]
fn of_two_overlapping_fogs_the_closest_applies() {
    // Dense fogs (f = e^(−100·2.4) ≈ 0) show their own colour. Both regions hold the quad at
    // the origin; the first one listed is centred 30 units away, the second on the quad.
    let universe = nominal_universe();
    let q = square(0.2, 0.0, GeometryArray::COORDINATES);
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(q), None)).unwrap();
    let far = ExponentialFog::with_density(Color3f::new(0.0, 1.0, 0.0), 100.0).unwrap();
    far.set_influencing_bounds(Bounds::from(BoundingSphere::new(
        Point3d::new(30.0, 0.0, 0.0),
        100.0,
    )))
    .unwrap();
    let near = ExponentialFog::with_density(Color3f::new(1.0, 0.0, 0.0), 100.0).unwrap();
    near.set_influencing_bounds(Bounds::from(BoundingSphere::new(Point3d::ZERO, 1.0)))
        .unwrap();
    root.add_child(&far).unwrap();
    root.add_child(&near).unwrap();
    universe.add_branch_graph(&root).unwrap();
    assert_eq!(centre_pixel(&universe, Default::default()), [255, 0, 0]);
}

/// Renders `universe` on the SIZE × SIZE canvas at t = 0: the fragment count and the picture.
fn frame(universe: &SimpleUniverse) -> (u64, image::RgbaImage) {
    let mut r = Renderer::default();
    let f = r
        .render(
            universe.get_locale(),
            universe.get_viewer().get_view(),
            SIZE,
            SIZE,
            0.0,
        )
        .unwrap();
    (f.stats.fragments, f.image.clone())
}

/// A white shape with `geometry` and the given line width and point size, rendered.
fn wide(geometry: GeometryArray, line_width: f32, point_size: f32) -> (u64, image::RgbaImage) {
    let universe = nominal_universe();
    let app = Appearance::new();
    app.set_line_attributes(LineAttributes::with_width(line_width).unwrap())
        .unwrap();
    app.set_point_attributes(PointAttributes::with_size(point_size).unwrap())
        .unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(geometry), Some(app)))
        .unwrap();
    universe.add_branch_graph(&root).unwrap();
    frame(&universe)
}

#[test]
fn a_wide_line_is_widened_across_its_minor_axis() {
    // The one-pixel line of `a_line_covers_the_pixel_centres_it_passes` (row 115.2, so row
    // 115, columns 64 … 191), 3 and 4 pixels wide: the rows whose centres lie within half
    // the width, in OpenGL's y-up window coordinates: 114–116, and 113–116 (as in the
    // WideLinesPoints reference of real Java 3D).
    let line = || {
        let l = LineArray::new(2, GeometryArray::COORDINATES).unwrap();
        l.set_coordinates(
            0,
            &[Point3f::new(-0.5, 0.1, 0.0), Point3f::new(0.5, 0.1, 0.0)],
        )
        .unwrap();
        l
    };
    for (width, rows) in [(1.0, 115..=115), (3.0, 114..=116), (4.0, 113..=116)] {
        let (fragments, img) = wide(line(), width, 1.0);
        assert_eq!(
            fragments,
            128 * rows.clone().count() as u64,
            "width {width}"
        );
        let white = |x, y| img.get_pixel(x, y)[0] == 255;
        for y in 110..120 {
            assert_eq!(white(100, y), rows.contains(&y), "width {width}, row {y}");
        }
        assert!(!white(63, 115) && !white(192, 115));
    }
    // 2.4 rounds to 2 pixels, as OpenGL rounds non-antialiased widths.
    assert_eq!(wide(line(), 2.4, 1.0).0, 256);
}

#[test]
fn a_big_point_is_a_square_around_its_pixel() {
    // World (0.0, −0.1) is window (128.0, 140.8): the pixel (128, 140), nearest corner
    // (128, 141).
    let point = || {
        let p = PointArray::new(1, GeometryArray::COORDINATES).unwrap();
        p.set_coordinates(0, &[Point3f::new(0.0, -0.1, 0.0)])
            .unwrap();
        p
    };
    for (size, xs, ys) in [
        (1.0, 128..=128, 140..=140),
        (5.0, 126..=130, 138..=142),
        (4.0, 126..=129, 139..=142),
    ] {
        let (fragments, img) = wide(point(), 1.0, size);
        assert_eq!(fragments, (xs.clone().count() * ys.clone().count()) as u64);
        for y in 134..148 {
            for x in 122..136 {
                let inside = xs.contains(&x) && ys.contains(&y);
                assert_eq!(
                    img.get_pixel(x, y)[0] == 255,
                    inside,
                    "size {size} at ({x}, {y})"
                );
            }
        }
    }
}

#[test]
fn widths_and_sizes_refuse_what_opengl_refuses() {
    for bad in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert!(LineAttributes::with_width(bad).is_err(), "{bad}");
        assert!(PointAttributes::with_size(bad).is_err(), "{bad}");
    }
    // Beyond Mesa's limit the width is clamped.
    let l = LineAttributes::with_width(1000.0).unwrap();
    assert_eq!(l.values().line_width, 255.0);
}

/// A 64×64 checkerboard of single black and white texels on a quad 16 pixels wide (four
/// texels per pixel: λ = 2), with the given minification filter; the pixel values drawn.
/// `levels` gives the texture its mipmap levels: `None` none, `Some(true)` the 2×2
/// averages (grey), `Some(false)` TextureLoader's GENERATE_MIPMAP (Java's nearest scaling).
fn minified_checkerboard(levels: Option<bool>, min_filter: i32) -> Vec<u8> {
    use j3d_utils::image::TextureLoader;
    let board = image::RgbImage::from_fn(64, 64, |x, y| {
        image::Rgb(if (x + y) % 2 == 0 { [0; 3] } else { [255; 3] })
    });
    let flags = if levels == Some(false) {
        TextureLoader::GENERATE_MIPMAP
    } else {
        0
    };
    let loader = TextureLoader::from_image(&image::DynamicImage::ImageRgb8(board), flags);
    let texture = match levels {
        Some(true) => {
            // Every level below the base is the 2×2 average of a single-texel board: 128.
            let t = Texture2D::new(Texture2D::MULTI_LEVEL_MIPMAP, Texture2D::RGB, 64, 64).unwrap();
            t.set_image(0, &loader.get_image().unwrap()).unwrap();
            let mut n = 32;
            let mut level = 1;
            while n >= 1 {
                let grey = vec![[128, 128, 128, 255]; (n * n) as usize];
                let img = ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, n, n, grey).unwrap();
                t.set_image(level, &img).unwrap();
                n /= 2;
                level += 1;
            }
            t
        }
        _ => loader.get_texture().unwrap(),
    };
    texture.set_min_filter(min_filter).unwrap();
    let universe = nominal_universe();
    let quad = square(
        0.0625,
        0.0,
        GeometryArray::COORDINATES | GeometryArray::TEXTURE_COORDINATE_2,
    );
    quad.set_texture_coordinates(
        0,
        &[
            TexCoord2f::new(0.0, 0.0),
            TexCoord2f::new(1.0, 0.0),
            TexCoord2f::new(1.0, 1.0),
            TexCoord2f::new(0.0, 1.0),
        ],
    )
    .unwrap();
    let app = Appearance::new();
    app.set_texture(texture).unwrap();
    let root = BranchGroup::new();
    root.add_child(&Shape3D::new(Some(quad), Some(app)))
        .unwrap();
    universe.add_branch_graph(&root).unwrap();
    let (_, image) = frame(&universe);
    // The quad covers pixels 120 … 135 on both axes.
    let mut out = Vec::new();
    for y in 120..136 {
        for x in 120..136 {
            out.push(image.get_pixel(x, y)[0]);
        }
    }
    out
}

#[test]
fn mipmap_levels_decide_what_a_minified_checkerboard_shows() {
    // Without mipmaps every pixel takes one texel: here every pixel centre falls on a black
    // texel (4 texels per pixel, an even step), so the board turns black: aliasing.
    let base = minified_checkerboard(None, Texture2D::BASE_LEVEL_POINT);
    assert!(base.iter().all(|&v| v == 0), "{base:?}");
    // Averaged levels: both MULTI_LEVEL filters (and NICEST) give exactly that grey at λ = 2.
    for filter in [
        Texture2D::MULTI_LEVEL_LINEAR,
        Texture2D::MULTI_LEVEL_POINT,
        Texture2D::NICEST,
    ] {
        let mip = minified_checkerboard(Some(true), filter);
        assert!(mip.iter().all(|&v| v == 128), "{filter}: {mip:?}");
    }
    // A mipmapped texture with a BASE_LEVEL filter still uses only the base.
    assert_eq!(
        minified_checkerboard(Some(true), Texture2D::BASE_LEVEL_POINT),
        base
    );
    // Java 3D's GENERATE_MIPMAP scales each level by nearest neighbour, keeping the texels
    // at odd (x, y), which are black on this board: every level is black, and so is the
    // minified board, mipmaps or not (the TexturedMipmap reference of real Java 3D shows
    // the same on the opposite board: white).
    let java = minified_checkerboard(Some(false), Texture2D::MULTI_LEVEL_LINEAR);
    assert!(java.iter().all(|&v| v == 0), "{java:?}");
}

#[test]
fn generate_mipmap_makes_every_level_down_to_one_texel() {
    use j3d_utils::image::TextureLoader;
    let img = image::RgbImage::from_fn(8, 2, |x, _| image::Rgb([x as u8 * 30, 0, 0]));
    let t = TextureLoader::from_image(
        &image::DynamicImage::ImageRgb8(img),
        TextureLoader::GENERATE_MIPMAP,
    )
    .get_texture()
    .unwrap();
    let v = t.values();
    assert_eq!(v.mipmap_mode, Texture2D::MULTI_LEVEL_MIPMAP);
    let sizes: Vec<(u32, u32)> = v.images[0]
        .iter()
        .map(|l| {
            let d = l.as_ref().unwrap().data();
            (d.width, d.height)
        })
        .collect();
    assert_eq!(sizes, [(8, 2), (4, 1), (2, 1), (1, 1)]);
    // Level 1 takes every second column by nearest neighbour (Java2D's scaling picks the
    // texel under each new texel's centre): columns 1, 3, 5, 7.
    let l1 = v.images[0][1].as_ref().unwrap().data();
    let reds: Vec<u8> = l1.pixels.iter().map(|p| p[0]).collect();
    assert_eq!(reds, [30, 90, 150, 210]);
}

#[test]
fn a_scoped_fog_reaches_only_the_shapes_under_its_scopes() {
    // Two white quads at z = 1 (left and right of the middle), each under its own group;
    // a linear fog (as in `linear_fog_at_a_known_depth`, 212) scoped to the left group.
    let universe = nominal_universe();
    let root = BranchGroup::new();
    let group = |x: f32| {
        let g = TransformGroup::with_transform(&Transform3D::translation([x as f64, 0.0, 0.0]))
            .unwrap();
        g.add_child(&Shape3D::new(
            Some(square(0.2, 1.0, GeometryArray::COORDINATES)),
            None,
        ))
        .unwrap();
        root.add_child(&g).unwrap();
        g
    };
    let (left, _right) = (group(-0.3), group(0.3));
    let fog = LinearFog::with_distances(Color3f::splat(0.5), 0.1, 4.0).unwrap();
    fog.set_influencing_bounds(everywhere()).unwrap();
    fog.add_scope(&left).unwrap();
    assert_eq!(fog.num_scopes(), 1);
    root.add_child(&fog).unwrap();
    universe.add_branch_graph(&root).unwrap();
    let (_, image) = frame(&universe);
    // x = ∓0.3 at z = 1 is 0.3·(128/1.414) ≈ 27 pixels from the middle.
    let (l, rr) = (
        image.get_pixel(128 - 27, 128),
        image.get_pixel(128 + 27, 128),
    );
    assert_eq!([l[0], l[1], l[2]], [212; 3], "fogged");
    assert_eq!([rr[0], rr[1], rr[2]], [255; 3], "out of the fog's scope");
}

#[test]
fn get_texture_resamples_to_the_nearest_power_of_two_unless_allowed() {
    use j3d_utils::image::TextureLoader;
    let size = |w: u32, h: u32, flags: i32| {
        let img = image::DynamicImage::ImageRgb8(image::RgbImage::new(w, h));
        let v = TextureLoader::from_image(&img, flags)
            .get_texture()
            .unwrap()
            .values();
        let d = v.images[0][0].as_ref().unwrap().data();
        assert_eq!((d.width, d.height), (v.width, v.height));
        (v.width, v.height)
    };
    // 96 is halfway between 64 and 128: up. 40 is nearer 32. 1 and powers stay.
    assert_eq!(size(96, 40, 0), (128, 32));
    assert_eq!(size(100, 150, 0), (128, 128));
    assert_eq!(size(1, 64, 0), (1, 64));
    assert_eq!(
        size(96, 40, TextureLoader::ALLOW_NON_POWER_OF_TWO),
        (96, 40)
    );
    // With mipmaps the chain starts from the resampled size: 128×32 … 1×1, 8 levels.
    let img = image::DynamicImage::ImageRgb8(image::RgbImage::new(96, 40));
    let t = TextureLoader::from_image(&img, TextureLoader::GENERATE_MIPMAP)
        .get_texture()
        .unwrap();
    assert_eq!(t.values().images[0].len(), 8);
}
