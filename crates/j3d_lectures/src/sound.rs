//! SoundExample (EXAMPLES-SPEC.md §3.12): a bird flies to and fro in front of the clouds,
//! with a background sound and a point sound that flies with it. The sound nodes are in the
//! graph as in the Java program; j3d has no audio device, so they are silent.

use crate::background::{clouds_background, clouds_lights};
use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::Box;
use j3d_utils::universe::SimpleUniverse;

/// A sound as the example sets it up: enabled, looping for ever, scheduling bounds MAX.
fn looping(sound: Sound) -> Result<Sound> {
    sound.set_enable(true)?;
    sound.set_loop(Sound::INFINITE_LOOPS)?;
    sound.set_scheduling_bounds(bounds_max())?;
    Ok(sound)
}

/// §3.12 "Background and point sound".
pub fn sound_example() -> Result<SimpleUniverse> {
    let bird_app = app(BLACK, BLACK, c(0.1, 0.1, 0.1), c(0.1, 0.1, 0.1), 10.0)?;
    let wings = Box::with_size(0.03, 0.005, 0.3, Some(bird_app.clone()))?;
    let body = Box::with_size(0.1, 0.01, 0.01, Some(bird_app))?;

    let tgm_bird = TransformGroup::new();
    tgm_bird.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    tgm_bird.add_child(&wings)?;
    tgm_bird.add_child(&body)?;
    // 9 units to the right in 10 s and back in 10 s, for ever.
    let alpha = Alpha::with_phases(
        -1,
        Alpha::INCREASING_ENABLE | Alpha::DECREASING_ENABLE,
        0,
        0,
        10_000,
        0,
        0,
        10_000,
        0,
        0,
    )?;
    let flight = PositionInterpolator::with_axis(&alpha, &tgm_bird, &Transform3D::new(), 0.0, 9.0)?;
    flight.set_scheduling_bounds(bounds_max())?;
    tgm_bird.add_child(&flight)?;
    let bird_song = looping(PointSound::with_data(
        MediaContainer::with_file("psound.wav"),
        0.6,
        Point3f::ZERO,
    )?)?;
    tgm_bird.add_child(&bird_song)?;

    let the_scene = BranchGroup::new();
    the_scene.add_child(&tg(&translation(-4.5, 1.7, -5.0), &[&tgm_bird])?)?;
    the_scene.add_child(&clouds_background()?)?;
    the_scene.add_child(&looping(BackgroundSound::with_data(
        MediaContainer::with_file("bgsound.wav"),
        0.9,
    )?)?)?;
    standard_universe(&the_scene, &clouds_lights()?)
}
