//! CubeMapExample, **our addition** (no lecture program exists; EXAMPLES-SPEC.md §4 allows
//! an environment-mapping demo): a chrome ball in an outdoor world, mirrored by a
//! TextureCubeMap, which is the lecture's environment mapping done the way OpenGL does it.
//!
//! - The world around the ball (sky, sun, a tiled ground, four coloured pillars) is painted
//!   into the six faces of a cube map: each texel gets the colour of the world in the
//!   direction that texel stands for ([`TextureCubeMap::face_direction`]).
//! - The same cube map is drawn on a large box around everything, with (s, t, r) = the box's
//!   own coordinates (TexCoordGeneration OBJECT_LINEAR with three planes): a sky box, so the
//!   world the ball reflects is also the world you see behind it.
//! - The ball looks the cube map up with TexCoordGeneration REFLECTION_MAP: at every vertex
//!   the view vector is reflected at the normal, r = u − 2(n·u)n, and the texel in that
//!   direction is what a mirror there would show. REPLACE shows it unchanged; the separate
//!   specular colour adds the sun's highlight on top, right where the sun is mirrored.
//!
//! The lecture's recipe ("reflect the viewer at the surface, compute the image the reflected
//! viewer would see") is approximated here as OpenGL does: the environment is taken to be
//! infinitely far away, so the reflection depends on the direction r only, not on where on
//! the ball it starts.
//!
//! REFLECTION_MAP gives r in eye coordinates, so when the viewer turns, the mirrored world
//! would turn with the viewer. The example's per-frame behaviour fixes that the way a Java 3D
//! program would: it sets the texture transform to the view's rotation, turning r back into
//! the virtual world.

use crate::frame::*;
use crate::interaction::{Interaction, Reaction};
use glam::Vec3;
use j3d_core::*;
use j3d_utils::geometry::{Box, Primitive, Sphere};
use j3d_utils::universe::SimpleUniverse;
use std::sync::Arc;

/// Texels along each side of a face.
const FACE: u32 = 256;

/// The direction towards the sun (normalised): up, behind the viewer and to the left, so
/// that its reflection sits on the front of the ball.
fn sun() -> Vec3 {
    Vec3::new(-0.45, 0.55, 0.7).normalize()
}

/// The example's behaviour: it keeps the mirrored world fixed while the viewer orbits.
pub const CUBE_MAP: Interaction = Interaction {
    click: None,
    right_drag: None,
    key: None,
    frame: Some(keep_the_world_still),
};

/// "Environment mapping with a cube map".
pub fn cube_map_example() -> Result<SimpleUniverse> {
    let cube = environment_cube_map()?;
    // The chrome ball: the cube map in the direction of the reflected view vector.
    let mirror = TextureAttributes::new();
    mirror.set_texture_mode(TextureAttributes::REPLACE)?;
    mirror.set_capability(TextureAttributes::ALLOW_TRANSFORM_WRITE)?;
    let ball = Appearance::new();
    ball.set_texture(cube.clone())?;
    ball.set_texture_attributes(mirror.clone())?;
    ball.set_tex_coord_generation(TexCoordGeneration::with_mode(
        TexCoordGeneration::REFLECTION_MAP,
        TexCoordGeneration::TEXTURE_COORDINATE_3,
    )?)?;
    // Only the specular part matters under REPLACE: the sun's highlight.
    ball.set_material(Material::with_colors(
        Color3f::ZERO,
        Color3f::ZERO,
        Color3f::ZERO,
        Color3f::ONE,
        96.0,
    )?)?;
    let sphere = Sphere::with_divisions(0.5, Primitive::GENERATE_NORMALS, 100, Some(ball))?;

    // The sky box: the same cube map by position, seen from inside (its front faces,
    // which point outwards, are culled).
    let sky = Appearance::new();
    sky.set_texture(cube)?;
    let replace = TextureAttributes::new();
    replace.set_texture_mode(TextureAttributes::REPLACE)?;
    sky.set_texture_attributes(replace)?;
    sky.set_tex_coord_generation(TexCoordGeneration::with_planes(
        TexCoordGeneration::OBJECT_LINEAR,
        TexCoordGeneration::TEXTURE_COORDINATE_3,
        [Vector4f::X, Vector4f::Y, Vector4f::Z, Vector4f::ZERO],
    )?)?;
    let inside = PolygonAttributes::new();
    inside.set_cull_face(PolygonAttributes::CULL_FRONT)?;
    sky.set_polygon_attributes(inside)?;
    let sky_box = Box::with_flags(8.0, 8.0, 8.0, 0, Some(sky))?;

    let the_scene = BranchGroup::new();
    the_scene.add_child(&tg(
        &Transform3D::new(),
        &[sphere.as_ref(), sky_box.as_ref()],
    )?)?;
    the_scene.set_user_data(MirrorTransform(mirror));
    let bg_light = BranchGroup::new();
    let s = sun();
    bg_light.add_child(&directional(WHITE, -s.x, -s.y, -s.z, bounds_max())?)?;
    standard_universe(&the_scene, &bg_light)
}

/// The ball's TextureAttributes, kept as the scene's user data for the behaviour.
struct MirrorTransform(TextureAttributes);

/// Sets the ball's texture transform to the rotation of the view (eye to virtual world), so
/// that the reflection vector is looked up in world directions.
fn keep_the_world_still(u: &SimpleUniverse, _now_ms: f64, _dt: f64) -> Result<Reaction> {
    let mirror: Arc<MirrorTransform> = u
        .get_locale()
        .roots()
        .into_iter()
        .find_map(|r| r.get_user_data::<MirrorTransform>())
        .ok_or_else(|| J3dError::IllegalState("this is not CubeMapExample".into()))?;
    let view = u
        .get_viewing_platform()
        .get_view_platform_transform()
        .get_transform()?;
    let mut m = view.matrix();
    m.w_axis = glam::DVec4::W;
    let turn = Transform3D::from_matrix(m);
    let changed = mirror.0.values().transform != turn;
    if changed {
        mirror.0.set_texture_transform(&turn)?;
    }
    Ok(Reaction {
        changed,
        message: None,
    })
}

/// The cube map of the world around the ball, `FACE` texels square, bilinear.
pub fn environment_cube_map() -> Result<TextureCubeMap> {
    let cube = TextureCubeMap::new(Texture::BASE_LEVEL, Texture::RGB, FACE as i32)?;
    cube.set_mag_filter(Texture::BASE_LEVEL_LINEAR)?;
    cube.set_min_filter(Texture::BASE_LEVEL_LINEAR)?;
    cube.set_boundary_mode_s(Texture::CLAMP_TO_EDGE)?;
    cube.set_boundary_mode_t(Texture::CLAMP_TO_EDGE)?;
    for face in 0..6 {
        // Row 0 is t = 0 (yUp), so the rows go up in t as OpenGL's faces do.
        let pixels = (0..FACE * FACE)
            .map(|k| {
                let (i, j) = (k % FACE, k / FACE);
                let (s, t) = (
                    (i as f32 + 0.5) / FACE as f32,
                    (j as f32 + 0.5) / FACE as f32,
                );
                let d = TextureCubeMap::face_direction(face, s, t).normalize();
                let [r, g, b] = world(d);
                [r, g, b, 255]
            })
            .collect();
        let image = ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, FACE, FACE, pixels)?;
        image.set_y_up(true);
        cube.set_image(0, face, &image)?;
    }
    Ok(cube)
}

/// The colour of the world in the unit direction `d`: a sky from pale at the horizon to
/// deep blue overhead with the sun in it, and below the horizon a ground of 1-unit tiles
/// one unit down, hazy in the distance. Four pillars stand 6 units away: a red one just
/// right of straight ahead, the others beside and behind the viewer.
pub fn world(d: Vec3) -> [u8; 3] {
    let horizon = Vec3::new(0.82, 0.88, 0.95);
    let zenith = Vec3::new(0.16, 0.36, 0.75);
    let azimuth = d.x.atan2(-d.z).to_degrees();
    let elevation = d.y.asin().to_degrees();
    // Azimuth 0 is straight ahead (−z), 90° to the right (+x), 180° behind the viewer.
    let pillars = [
        (12.0, Vec3::new(0.85, 0.15, 0.1)),
        (150.0, Vec3::new(0.95, 0.8, 0.1)),
        (-140.0, Vec3::new(0.2, 0.3, 0.9)),
        (-60.0, Vec3::new(0.75, 0.2, 0.75)),
    ];
    // A pillar 6 units away, 0.5 wide, from the ground (1 down) to 2 up.
    let half_width = (0.25f32 / 6.0).atan().to_degrees();
    let (bottom, top) = (
        -(1.0f32 / 6.0).atan().to_degrees(),
        (2.0f32 / 6.0).atan().to_degrees(),
    );
    let pillar = pillars.iter().find(|(a, _)| {
        let da = (azimuth - a + 540.0).rem_euclid(360.0) - 180.0;
        da.abs() < half_width && (bottom..top).contains(&elevation)
    });
    let c = if let Some((_, colour)) = pillar {
        // Lit from the sun's side: a little darker towards one edge.
        *colour * (0.75 + 0.25 * d.dot(sun()).max(0.0))
    } else if d.y >= 0.0 {
        if d.dot(sun()) > 4f32.to_radians().cos() {
            Vec3::new(1.0, 0.97, 0.85)
        } else {
            horizon.lerp(zenith, d.y.sqrt())
        }
    } else {
        let p = d / -d.y;
        let tile = (p.x.floor() + p.z.floor()).rem_euclid(2.0) == 0.0;
        let ground = if tile {
            Vec3::new(0.35, 0.55, 0.3)
        } else {
            Vec3::new(0.85, 0.85, 0.78)
        };
        // Haze: the ground fades into the horizon colour with distance.
        let distance = (p.x * p.x + p.z * p.z).sqrt();
        horizon.lerp(ground, (-distance / 25.0).exp())
    };
    (c * 255.0)
        .round()
        .clamp(Vec3::ZERO, Vec3::splat(255.0))
        .to_array()
        .map(|v| v as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_world_by_direction() {
        // Straight up: the zenith colour; straight at the sun: the sun.
        assert_eq!(world(Vec3::Y), [41, 92, 191]);
        assert_eq!(world(sun()), [255, 247, 217]);
        // Straight down: the tile under the ball (p = (0, 0): (0 + 0) even, green), no haze.
        assert_eq!(world(-Vec3::Y), [89, 140, 77]);
        // Towards the red pillar (azimuth 12°: a little right of −z).
        let a = 12f32.to_radians();
        let [r, g, b] = world(Vec3::new(a.sin(), 0.0, -a.cos()));
        assert!(r > 150 && g < 40 && b < 30, "{r} {g} {b}");
    }
}
