//! The interaction examples: picking says which object is under the mouse, and in
//! InteractionExample a click sets the object moving at the time of the click.

use crate::common::*;
use j3d::lectures::find;

const SIZE: u32 = 700;
/// The cube's centre and the sphere's centre on the 700 × 700 canvas (the sphere sits at
/// (2, 0, −10.5): x_ndc = 2/(10.5 + 2.414)/tan(π/8) = 0.374, so column 350 + 0.374·350).
const CUBE: [u32; 2] = [350, 350];
const SPHERE: [u32; 2] = [481, 350];
const NOTHING: [u32; 2] = [40, 40];

fn click(id: &str, u: &j3d::utils::universe::SimpleUniverse, at: [u32; 2], t: f64) -> String {
    let on_click = find(id)
        .unwrap()
        .interaction
        .and_then(|i| i.click)
        .expect("the example picks");
    on_click(u, at, [SIZE, SIZE], t).unwrap()
}

#[test]
fn interaction_test_reports_the_object_under_the_mouse() {
    let u = (find("interaction_test").unwrap().build)().unwrap();
    assert_eq!(
        click("interaction_test", &u, CUBE, 0.0),
        "The object cube has been selected."
    );
    assert_eq!(
        click("interaction_test", &u, SPHERE, 0.0),
        "The object sphere has been selected."
    );
    assert_eq!(
        click("interaction_test", &u, NOTHING, 0.0),
        "No object has been selected."
    );
}

/// Pixels whose green channel dominates (the sphere).
fn green_pixels(img: &image::RgbImage) -> usize {
    img.pixels()
        .filter(|p| p[1] > 40 && p[1] > 2 * p[0].max(p[2]))
        .count()
}

#[test]
fn a_click_on_the_cube_turns_it_once_from_the_time_of_the_click() {
    let l = find("interaction_example").unwrap();
    let u = (l.build)().unwrap();
    let still = render(&u, SIZE, SIZE, 1000.0);
    assert!(
        still == render(&u, SIZE, SIZE, 0.0),
        "dormant until clicked"
    );
    assert_eq!(
        click("interaction_example", &u, CUBE, 1000.0),
        "The object box has been selected."
    );
    // An eighth of the way through the 2-second turn (π/4: a cube turned by a multiple of
    // π/2 about its axis looks the same) the cube looks different; after it, as before.
    let turned = render(&u, SIZE, SIZE, 1250.0);
    assert!(diff(&turned, &still).max > 100, "the cube turns");
    let done = render(&u, SIZE, SIZE, 3500.0);
    assert!(diff(&done, &still).max <= 1, "one full turn");
    // Scrubbing back before the click shows the cube at rest: time is an input.
    assert!(render(&u, SIZE, SIZE, 500.0) == still);
}

#[test]
fn clicks_on_the_sphere_shrink_it_to_half_then_stretch_it_back() {
    let l = find("interaction_example").unwrap();
    let u = (l.build)().unwrap();
    let full = green_pixels(&render(&u, SIZE, SIZE, 0.0));
    assert!(full > 1000, "{full}");
    assert_eq!(
        click("interaction_example", &u, SPHERE, 0.0),
        "The object sphere has been selected."
    );
    // Scale 0.5: a quarter of the area.
    let small = green_pixels(&render(&u, SIZE, SIZE, 2500.0));
    let ratio = small as f64 / full as f64;
    assert!((ratio - 0.25).abs() < 0.03, "{small} of {full}");
    // The second click (on the smaller sphere, still at its centre) stretches it back.
    assert_eq!(
        click("interaction_example", &u, SPHERE, 3000.0),
        "The object sphere has been selected."
    );
    let back = green_pixels(&render(&u, SIZE, SIZE, 5500.0));
    assert_eq!(back, full);
}

#[test]
fn sound_example_keeps_its_silent_sounds_and_its_bird_flies_nine_units() {
    use j3d::core::*;
    let u = (find("sound_example").unwrap().build)().unwrap();
    let mut sounds = Vec::new();
    let mut stack = u.get_locale().roots();
    while let Some(n) = stack.pop() {
        if let NodeRef::Sound(s) = n.as_ref_kind() {
            sounds.push((n.class_name(), s.values()));
        }
        stack.extend(n.children_unchecked());
    }
    sounds.sort_by_key(|s| s.0);
    let [(bg_class, bg), (point_class, point)] = &sounds[..] else {
        panic!("{sounds:?}")
    };
    assert_eq!((*bg_class, *point_class), ("BackgroundSound", "PointSound"));
    assert_eq!(bg.initial_gain, 0.9);
    assert_eq!(point.initial_gain, 0.6);
    for s in [bg, point] {
        assert!(s.enable && s.loop_count == Sound::INFINITE_LOOPS);
        assert!(s.scheduling_bounds.is_some());
    }
    assert_eq!(
        bg.sound_data.as_ref().unwrap().get_url_string(),
        "bgsound.wav"
    );
    assert_eq!(point.position, Some(Point3f::ZERO));
    // The bird starts 4.5 left of the middle, off the canvas, and is in the middle at 5 s.
    let dark = |img: &image::RgbImage| {
        img.pixels()
            .filter(|p| p[0] < 40 && p[2] < 40 && p[1] < 40)
            .count()
    };
    assert_eq!(dark(&render(&u, 1000, 700, 0.0)), 0);
    assert!(dark(&render(&u, 1000, 700, 5000.0)) > 50);
    assert_eq!(dark(&render(&u, 1000, 700, 10_000.0)), 0);
}

#[test]
fn sound_setters_check_their_values() {
    use j3d::core::*;
    let bg = BackgroundSound::new();
    assert!(!bg.values().enable, "Java 3D sounds start disabled");
    assert!(bg.set_initial_gain(-1.0).is_err());
    assert!(bg.set_initial_gain(f32::NAN).is_err());
    assert!(bg.set_loop(-2).is_err());
    assert!(bg.set_position(Point3f::ONE).is_err(), "no position");
    let p = PointSound::new();
    p.set_position(Point3f::new(1.0, 2.0, 3.0)).unwrap();
    assert_eq!(p.values().position, Some(Point3f::new(1.0, 2.0, 3.0)));
}

mod collision {
    use super::*;
    use j3d::lectures::interaction::Drag;
    use j3d::utils::universe::SimpleUniverse;

    const S: u32 = 400;

    fn drag_cube(u: &SimpleUniverse, from: [u32; 2], dx: i32) {
        let f = find("collision_example")
            .unwrap()
            .interaction
            .unwrap()
            .right_drag
            .unwrap();
        f(u, Drag::Pressed(from), [S, S]).unwrap();
        // Steps of 5 pixels: PickTranslateBehavior ignores jumps of 50 or more.
        let steps = dx.abs() / 5;
        for k in 1..=steps {
            let x = from[0] as i32 + dx.signum() * 5 * k;
            f(u, Drag::Moved([x as u32, from[1]]), [S, S]).unwrap();
        }
        f(u, Drag::Released, [S, S]).unwrap();
    }

    fn frame(u: &SimpleUniverse, t: f64) -> Option<String> {
        let f = find("collision_example")
            .unwrap()
            .interaction
            .unwrap()
            .frame
            .unwrap();
        let r = f(u, t, 0.016).unwrap();
        assert_eq!(
            r.changed,
            r.message.is_some(),
            "no keys held: only collisions change things"
        );
        r.message
    }

    /// Mean column of the pixels matching `pred`, and how many.
    fn where_is(img: &image::RgbImage, pred: impl Fn(&image::Rgb<u8>) -> bool) -> (f64, usize) {
        let (mut sum, mut n) = (0.0, 0);
        for (x, _, p) in img.enumerate_pixels() {
            if pred(p) {
                sum += x as f64;
                n += 1;
            }
        }
        (sum / n.max(1) as f64, n)
    }

    fn red(p: &image::Rgb<u8>) -> bool {
        p[0] > 60 && p[1] < 30 && p[2] < 30
    }
    fn golden(p: &image::Rgb<u8>) -> bool {
        p[0] > 60 && p[1] > 25 && p[2] < 20
    }

    #[test]
    fn touching_the_sphere_turns_it_red_until_they_part() {
        let u = (find("collision_example").unwrap().build)().unwrap();
        assert!(
            !find("collision_example").unwrap().orbit,
            "no OrbitBehavior"
        );
        render(&u, S, S, 0.0);
        assert_eq!(frame(&u, 0.0), None, "nothing collides at the start");
        assert_eq!(where_is(&render(&u, S, S, 0.0), red).1, 0);
        // The cube is in the middle; 0.55 to the right its corner reaches the sphere at 0.7.
        drag_cube(&u, [200, 200], 30);
        assert_eq!(
            frame(&u, 100.0).as_deref(),
            Some("Collision with the sphere: it turns red.")
        );
        assert!(where_is(&render(&u, S, S, 100.0), red).1 > 100);
        // 0.02 units per pixel of drag: the cube went 0.6 right, 120 pixels on this canvas.
        drag_cube(&u, [320, 200], -30);
        assert_eq!(
            frame(&u, 200.0).as_deref(),
            Some("The sphere is free again: it turns green.")
        );
        assert_eq!(where_is(&render(&u, S, S, 200.0), red).1, 0);
    }

    /// The cylinder's offset: the translation its PositionInterpolators wrote into tgmCyl.
    fn cylinder_offset(u: &SimpleUniverse, t: f64) -> f64 {
        use j3d::core::NodeRef;
        render(u, S, S, t);
        let mut stack = u.get_locale().roots();
        while let Some(n) = stack.pop() {
            if let NodeRef::Behavior(b) = n.as_ref_kind() {
                return b
                    .get_target()
                    .unwrap()
                    .transform_unchecked()
                    .get_translation()
                    .x;
            }
            stack.extend(n.children_unchecked());
        }
        panic!("no interpolator")
    }

    #[test]
    fn touching_the_cylinder_slides_it_right_then_back_left() {
        let u = (find("collision_example").unwrap().build)().unwrap();
        assert!(where_is(&render(&u, S, S, 0.0), golden).1 > 100);
        assert_eq!(cylinder_offset(&u, 0.0), 0.0, "the intended start offset");
        drag_cube(&u, [200, 200], -30);
        assert_eq!(
            frame(&u, 1000.0).as_deref(),
            Some("Collision with the cylinder: it moves right.")
        );
        // 0.5 units in 2 s, from the time of the collision.
        assert_eq!(cylinder_offset(&u, 500.0), 0.0);
        assert!((cylinder_offset(&u, 2000.0) - 0.25).abs() < 1e-6);
        assert!((cylinder_offset(&u, 3500.0) - 0.5).abs() < 1e-6);
        // Part (the cylinder went right, the cube follows it), then touch again: back left.
        assert_eq!(frame(&u, 3600.0), None, "still touching after the slide");
        drag_cube(&u, [80, 200], 30);
        let parted = frame(&u, 3700.0);
        assert_eq!(parted, None, "the cylinder does not react to an exit");
        drag_cube(&u, [200, 200], -10);
        let touched = frame(&u, 4000.0);
        assert_eq!(
            touched.as_deref(),
            Some("Collision with the cylinder: it moves left.")
        );
        assert!((cylinder_offset(&u, 7000.0) - 0.0).abs() < 1e-6);
    }
}
