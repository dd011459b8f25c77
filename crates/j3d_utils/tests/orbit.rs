//! OrbitBehavior moves the view platform by Java 3D's factors: hand-computed transforms
//! after known drags.

use glam::{DMat3, DVec3};
use j3d_core::Transform3D;
use j3d_utils::behaviors::vp::{MouseButton, MouseEvent, OrbitBehavior};
use j3d_utils::universe::SimpleUniverse;

const NOMINAL: f64 = 2.414_213_562_373_095;

fn setup(flags: i32) -> (SimpleUniverse, OrbitBehavior) {
    let u = SimpleUniverse::new().unwrap();
    u.get_viewing_platform()
        .set_nominal_viewing_transform()
        .unwrap();
    let mut orbit = OrbitBehavior::new(flags);
    u.get_viewing_platform()
        .set_view_platform_behavior(&mut orbit)
        .unwrap();
    (u, orbit)
}

fn drag(orbit: &mut OrbitBehavior, by: (i32, i32), button: MouseButton) {
    orbit
        .process_mouse_event(MouseEvent::Pressed { x: 10, y: 10 })
        .unwrap();
    orbit
        .process_mouse_event(MouseEvent::Dragged {
            x: 10 + by.0,
            y: 10 + by.1,
            button,
            alt: false,
            meta: false,
        })
        .unwrap();
}

fn platform(u: &SimpleUniverse) -> Transform3D {
    u.get_viewing_platform()
        .get_view_platform_transform()
        .get_transform()
        .unwrap()
}

fn eye(u: &SimpleUniverse) -> DVec3 {
    platform(u).transform_point(DVec3::ZERO)
}

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).length() < 1e-9
}

#[test]
fn installing_keeps_the_nominal_view() {
    let (u, _) = setup(0);
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, NOMINAL)));
}

#[test]
fn a_left_drag_orbits_the_viewer_by_a_hundredth_of_a_radian_per_pixel() {
    let (u, mut orbit) = setup(0);
    // 50 px right: longitude 0.5 rad about Y; the viewer still looks at the centre.
    drag(&mut orbit, (50, 0), MouseButton::Left);
    assert!(close(
        eye(&u),
        DVec3::new(NOMINAL * 0.5f64.sin(), 0.0, NOMINAL * 0.5f64.cos())
    ));
    let forward = platform(&u).transform_vector(DVec3::new(0.0, 0.0, -1.0));
    assert!(close(forward, -eye(&u).normalize()));
    // 30 px down: latitude 0.3 rad about the viewer's own X (R ← R·Rx), the viewer rises.
    drag(&mut orbit, (0, 30), MouseButton::Left);
    let r = DMat3::from_rotation_y(0.5) * DMat3::from_rotation_x(0.3);
    assert!(close(eye(&u), r * DVec3::new(0.0, 0.0, NOMINAL)));
    assert!(
        eye(&u).y < 0.0,
        "a rotation about +X by +0.3 moves +Z towards −Y"
    );
}

#[test]
fn a_right_drag_translates_in_the_viewers_frame() {
    let (u, mut orbit) = setup(0);
    drag(&mut orbit, (20, 10), MouseButton::Right);
    // x += 20·0.01, y −= 10·0.01 (screen y runs down).
    assert!(close(eye(&u), DVec3::new(0.2, -0.1, NOMINAL)));
    // Meta with the left button is the same (how AWT reports a right drag).
    orbit
        .process_mouse_event(MouseEvent::Pressed { x: 0, y: 0 })
        .unwrap();
    orbit
        .process_mouse_event(MouseEvent::Dragged {
            x: 10,
            y: 0,
            button: MouseButton::Left,
            alt: false,
            meta: true,
        })
        .unwrap();
    assert!(close(eye(&u), DVec3::new(0.3, -0.1, NOMINAL)));
}

#[test]
fn middle_drag_and_wheel_zoom() {
    let (u, mut orbit) = setup(0);
    drag(&mut orbit, (0, 100), MouseButton::Middle);
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, NOMINAL + 1.0)));
    // One notch towards the user is 50 pixels: 0.5 units further.
    orbit
        .process_mouse_event(MouseEvent::Wheel { rotation: 1 })
        .unwrap();
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, NOMINAL + 1.5)));
    orbit
        .process_mouse_event(MouseEvent::Wheel { rotation: -3 })
        .unwrap();
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, NOMINAL)));
}

#[test]
fn flags_reverse_disable_and_stop() {
    let (u, mut orbit) = setup(OrbitBehavior::REVERSE_ALL);
    drag(&mut orbit, (20, 10), MouseButton::Right);
    assert!(close(eye(&u), DVec3::new(-0.2, 0.1, NOMINAL)));

    let (u, mut orbit) = setup(OrbitBehavior::DISABLE_ROTATE | OrbitBehavior::DISABLE_ZOOM);
    drag(&mut orbit, (50, 50), MouseButton::Left);
    drag(&mut orbit, (0, 50), MouseButton::Middle);
    orbit
        .process_mouse_event(MouseEvent::Wheel { rotation: 4 })
        .unwrap();
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, NOMINAL)));

    // STOP_ZOOM: zooming in stops at the minimum radius.
    let (u, mut orbit) = setup(OrbitBehavior::STOP_ZOOM);
    orbit.set_min_radius(1.0).unwrap();
    drag(&mut orbit, (0, -1000), MouseButton::Middle);
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, 1.0)));

    // PROPORTIONAL_ZOOM: 1 % of the distance per pixel.
    let (u, mut orbit) = setup(OrbitBehavior::PROPORTIONAL_ZOOM);
    drag(&mut orbit, (0, 10), MouseButton::Middle);
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, NOMINAL * 1.1)));
}

#[test]
fn a_new_rotation_centre_keeps_the_viewer_in_place_and_orbits_it() {
    let (u, mut orbit) = setup(0);
    orbit.set_rotation_center([1.0, 0.0, 0.0]).unwrap();
    drag(&mut orbit, (0, 0), MouseButton::Left);
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, NOMINAL)));
    // A quarter turn (157 px ≈ π/2 rad) about (1, 0, 0).
    drag(&mut orbit, (157, 0), MouseButton::Left);
    let r = DMat3::from_rotation_y(1.57);
    assert!(close(
        eye(&u),
        DVec3::X + r * DVec3::new(-1.0, 0.0, NOMINAL)
    ));
}

#[test]
fn a_transform_set_by_someone_else_becomes_the_new_start() {
    let (u, mut orbit) = setup(0);
    let tg = u.get_viewing_platform().get_view_platform_transform();
    tg.set_transform(&Transform3D::translation(DVec3::new(0.0, 0.0, 5.0)))
        .unwrap();
    drag(&mut orbit, (0, 100), MouseButton::Middle);
    assert!(close(eye(&u), DVec3::new(0.0, 0.0, 6.0)));
}

#[test]
fn bad_values_are_refused() {
    let (_, mut orbit) = setup(0);
    assert!(orbit.set_rot_factors(f64::NAN, 1.0).is_err());
    assert!(orbit.set_zoom_factor(f64::INFINITY).is_err());
    assert!(orbit.set_min_radius(-1.0).is_err());
    assert!(orbit.set_rotation_center([f64::NAN, 0.0, 0.0]).is_err());
    let mut loose = OrbitBehavior::new(0);
    let e = loose
        .process_mouse_event(MouseEvent::Wheel { rotation: 1 })
        .unwrap_err();
    assert!(e.to_string().contains("not installed"), "{e}");
}

mod key_navigator {
    use glam::{DMat3, DVec3};
    use j3d_core::{Transform3D, TransformGroup};
    use j3d_utils::behaviors::keyboard::{
        KeyNavigatorBehavior, NavigationKey as Key, NavigationModifiers as Mods,
    };

    fn target() -> TransformGroup {
        let tg = TransformGroup::new();
        tg.set_transform(&Transform3D::translation(DVec3::new(0.0, 0.0, 1.0)))
            .unwrap();
        tg
    }

    fn position(tg: &TransformGroup) -> DVec3 {
        tg.get_transform().unwrap().get_translation()
    }

    #[test]
    fn up_accelerates_at_128_units_per_second_squared_and_drag_brakes_as_fast() {
        let tg = target();
        let mut nav = KeyNavigatorBehavior::new(&tg).unwrap();
        nav.process_key_event(Key::Up, true, Mods::default());
        // v = 128·0.1 = 12.8 units/s after 0.1 s; it moved v·dt = 1.28 along −Z.
        assert!(nav.integrate(0.1).unwrap());
        assert!((position(&tg) - DVec3::new(0.0, 0.0, 1.0 - 1.28)).length() < 1e-9);
        // Let go: 0.05 s of braking leaves 6.4 units/s, 0.32 further.
        nav.process_key_event(Key::Up, false, Mods::default());
        nav.integrate(0.05).unwrap();
        assert!((position(&tg).z - (1.0 - 1.28 - 0.32)).abs() < 1e-9);
        // Another 0.05 s stops it exactly.
        nav.integrate(0.05).unwrap();
        let stopped = position(&tg);
        assert!(!nav.integrate(0.5).unwrap(), "at rest, nothing moves");
        assert_eq!(position(&tg), stopped);
        // "=" goes home.
        nav.process_key_event(Key::Home, true, Mods::default());
        nav.integrate(0.01).unwrap();
        assert!((position(&tg) - DVec3::new(0.0, 0.0, 1.0)).length() < 1e-12);
    }

    #[test]
    fn left_turns_at_two_thirds_pi_per_second_and_shift_doubles_it() {
        let tg = target();
        let mut nav = KeyNavigatorBehavior::new(&tg).unwrap();
        nav.process_key_event(Key::Left, true, Mods::default());
        nav.integrate(0.3).unwrap();
        let angle = std::f64::consts::TAU / 3.0 * 0.3;
        let m = tg.get_transform().unwrap().matrix();
        let r = DMat3::from_mat4(m);
        let want = DMat3::from_rotation_y(angle);
        assert!((r.x_axis - want.x_axis).length() < 1e-9, "{r:?}");
        let shift = Mods {
            shift: true,
            ..Mods::default()
        };
        nav.process_key_event(Key::Left, true, shift);
        nav.integrate(0.1).unwrap();
        let r = DMat3::from_mat4(tg.get_transform().unwrap().matrix());
        let want = DMat3::from_rotation_y(angle + 2.0 * std::f64::consts::TAU / 3.0 * 0.1);
        assert!((r.x_axis - want.x_axis).length() < 1e-9);
        // A gap over 2 s (a paused window) moves nothing.
        let before = tg.get_transform().unwrap();
        nav.integrate(5.0).unwrap();
        assert_eq!(tg.get_transform().unwrap(), before);
    }
}
