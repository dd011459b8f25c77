//! CubeMapExample (our addition): the chrome ball mirrors the world of its cube map, the sky
//! box shows the same world, and the example's behaviour keeps the mirrored world still
//! while the viewer orbits.

use crate::common::*;
use j3d::lectures::environment::world;
use j3d::lectures::find;
use j3d::prelude::*;

const SIZE: u32 = 700;

/// The distance from the nominal eye to the origin: 1/tan(π/8).
const EYE: f32 = 2.414_213_6;

fn close(got: &image::Rgb<u8>, want: [u8; 3], tolerance: i32, what: &str) {
    let d = (0..3)
        .map(|k| (got[k] as i32 - want[k] as i32).abs())
        .max()
        .unwrap();
    assert!(d <= tolerance, "{what}: {got:?}, expected {want:?}");
}

/// The ball's centre faces the eye, so it mirrors the direction back to the eye: +z, the
/// horizon behind the viewer. (The sun's highlight adds 0.9225^96·255 < 1 there.) The
/// texel is bilinear between the rows just above and below the horizon, both within a
/// level of the horizon colour.
#[test]
fn the_ball_mirrors_what_is_behind_the_viewer() {
    let u = (find("cube_map_example").unwrap().build)().unwrap();
    let img = render(&u, SIZE, SIZE, 0.0);
    close(
        img.get_pixel(350, 350),
        world(Vector3f::Z),
        2,
        "ball centre",
    );
}

/// The sky box shows the world in the direction of the box point a pixel sees. Pixel
/// (350, 20) looks along (0, 0.390, −1) from the eye at z = 2.414, which meets the box's
/// back face z = −8 at y = 4.06; the box point's direction from the centre is the world
/// direction shown. The sky there is a smooth gradient, so bilinear filtering of the
/// 256-texel face gives it within 2 levels.
#[test]
fn the_sky_box_shows_the_world_in_its_own_directions() {
    let u = (find("cube_map_example").unwrap().build)().unwrap();
    let img = render(&u, SIZE, SIZE, 0.0);
    let tan = (std::f32::consts::PI / 8.0).tan();
    let y = (350.0 - 20.5) / 350.0 * tan;
    // The ray (0, y, −1) from (0, 0, EYE) reaches z = −8 after 8 + EYE.
    let hit = Vector3f::new(0.0, y * (8.0 + EYE), -8.0);
    close(img.get_pixel(350, 20), world(hit.normalize()), 2, "sky box");
}

/// Orbit the viewer 30° to the right around the ball (the eye then sits in direction
/// (sin 30°, 0, cos 30°), azimuth 150°, where the yellow pillar stands behind it). After the
/// example's behaviour has run, the ball's centre mirrors the yellow pillar. Without it the
/// eye-space reflection vector (0, 0, 1) would be looked up as the world's +z, the bare
/// horizon.
#[test]
fn the_behaviour_keeps_the_mirrored_world_still_when_the_viewer_orbits() {
    let lecture = find("cube_map_example").unwrap();
    let u = (lecture.build)().unwrap();
    let mut orbit = Transform3D::new();
    orbit.rot_y(30f64.to_radians());
    orbit.mul(&{
        let mut t = Transform3D::new();
        t.set_translation(Vector3f::new(0.0, 0.0, EYE));
        t
    });
    u.get_viewing_platform()
        .get_view_platform_transform()
        .set_transform(&orbit)
        .unwrap();
    let horizon = world(Vector3f::Z);
    let before = render(&u, SIZE, SIZE, 0.0);
    close(before.get_pixel(350, 350), horizon, 2, "eye-space lookup");
    let frame = lecture.interaction.and_then(|i| i.frame).unwrap();
    assert!(frame(&u, 0.0, 0.0).unwrap().changed);
    let after = render(&u, SIZE, SIZE, 0.0);
    let a = 30f32.to_radians();
    let yellow = world(Vector3f::new(a.sin(), 0.0, a.cos()));
    assert!(
        yellow[0] > 200 && yellow[2] < 60,
        "{yellow:?} is the yellow pillar"
    );
    close(after.get_pixel(350, 350), yellow, 2, "world lookup");
    assert!(
        !frame(&u, 16.0, 0.016).unwrap().changed,
        "nothing to do while the view stays"
    );
}
