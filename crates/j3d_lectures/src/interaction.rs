//! The interaction examples: InteractionTest with PickingTest and InteractionExample with
//! PickingExample (EXAMPLES-SPEC.md §3.13–3.14).
//!
//! The Java programs add a PickMouseBehavior subclass to the scene, which picks on every
//! mouse click. Here the behaviour is the same object, kept in the scene graph as the user
//! data of the scene's BranchGroup, and [`click`] is what its `updateScene` does: the
//! viewer calls it with the clicked pixel and the animation time ("now").

use crate::frame::*;
use j3d_core::*;
use j3d_utils::behaviors::keyboard::{NavigationKey, NavigationModifiers};
use j3d_utils::geometry::{Box, Sphere};
use j3d_utils::picking::{PickCanvas, PickResult};
use j3d_utils::universe::SimpleUniverse;
use parking_lot::Mutex;
use std::f64::consts::PI;

/// A mouse button drag on the canvas, in canvas pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Drag {
    /// The button went down at this pixel.
    Pressed([u32; 2]),
    /// The mouse moved to this pixel with the button held.
    Moved([u32; 2]),
    /// The button went up.
    Released,
}

/// A left click at a pixel of a canvas of the given size, at animation time `now` (ms):
/// the example's PickMouseBehavior. Returns the line the Java program prints.
pub type ClickBehavior = fn(&SimpleUniverse, [u32; 2], [u32; 2], f64) -> Result<String>;
/// A right-button drag on a canvas of the given size: PickTranslateBehavior.
pub type DragBehavior = fn(&SimpleUniverse, Drag, [u32; 2]) -> Result<()>;
/// A key went down (true) or up: KeyNavigatorBehavior.
pub type KeyBehavior = fn(&SimpleUniverse, NavigationKey, bool, NavigationModifiers);
/// Once per frame, before it is drawn, at animation time `now` (ms), `dt` seconds after the
/// last frame: collision behaviours, keyboard motion.
pub type FrameBehavior = fn(&SimpleUniverse, f64, f64) -> Result<Reaction>;

/// What an example's per-frame behaviours did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Reaction {
    /// They changed the scene (it must be drawn again).
    pub changed: bool,
    /// The line the Java program prints, if any.
    pub message: Option<String>,
}

/// An example's own behaviours, called by the viewer with the example's universe.
#[derive(Clone, Copy, Debug)]
pub struct Interaction {
    /// Its pick behaviour.
    pub click: Option<ClickBehavior>,
    /// Its right-button drag behaviour.
    pub right_drag: Option<DragBehavior>,
    /// Its keyboard behaviour.
    pub key: Option<KeyBehavior>,
    /// Its per-frame behaviours.
    pub frame: Option<FrameBehavior>,
}

/// The picking examples' behaviours: a click picks.
pub const PICKING: Interaction = Interaction {
    click: Some(click),
    right_drag: None,
    key: None,
    frame: None,
};

/// The red cube of both examples: Box(0.2) with user data `name`.
fn cube(name: &str) -> Result<Box> {
    let b = Box::with_size(
        0.2,
        0.2,
        0.2,
        Some(app(
            c(0.5, 0.0, 0.0),
            BLACK,
            c(0.5, 0.0, 0.0),
            c(0.8, 0.0, 0.0),
            10.0,
        )?),
    )?;
    b.set_user_data(name.to_string());
    Ok(b)
}

/// The green sphere of both examples: Sphere(0.4), 16 divisions, user data "sphere".
fn sphere() -> Result<Sphere> {
    let s = Sphere::with_appearance(
        0.4,
        Some(app(
            c(0.0, 0.6, 0.0),
            BLACK,
            c(0.0, 0.6, 0.0),
            c(0.0, 0.6, 0.0),
            2.0,
        )?),
    )?;
    s.set_user_data("sphere".to_string());
    Ok(s)
}

/// `tgFBox = Ry(π/6)·Rx(−π/5)`.
fn tilted() -> Transform3D {
    let mut t = rot_y(PI / 6.0);
    t.mul(&rot_x(-PI / 5.0));
    t
}

/// The lights of §3.13: a white directional light (−1, 0, −0.5) and ambient 0.5.
fn lights() -> Result<BranchGroup> {
    let bg = BranchGroup::new();
    bg.add_child(&directional(WHITE, -1.0, 0.0, -0.5, bounds_max())?)?;
    bg.add_child(&ambient(c(0.5, 0.5, 0.5), bounds_max())?)?;
    Ok(bg)
}

/// What a click does in an example: its PickMouseBehavior.
enum Picking {
    /// PickingTest: reports the object.
    Test,
    /// PickingExample: reports the object and sets it moving.
    Example(PickingExample),
}

/// PickingExample's alphas and its "shrink next" flag.
struct PickingExample {
    box_alpha: Alpha,
    shrink_alpha: Alpha,
    stretch_alpha: Alpha,
    shrink_next: Mutex<bool>,
}

/// The closest object's user data under pixel (x, y) of a `size` canvas, picked as
/// PickingTest does: PickCanvas in BOUNDS mode, 2-pixel tolerance, the PRIMITIVE node.
fn picked_name(
    u: &SimpleUniverse,
    root: &Node,
    [x, y]: [u32; 2],
    [w, h]: [u32; 2],
) -> Result<Option<String>> {
    let mut pc = PickCanvas::new(u.get_viewer().get_view(), w, h, root);
    pc.set_mode(PickCanvas::BOUNDS);
    pc.set_tolerance(2.0)?;
    pc.set_shape_location(x as i32, y as i32);
    Ok(pc
        .pick_closest()
        .and_then(|r| r.get_node(PickResult::PRIMITIVE))
        .and_then(|n| n.get_user_data::<String>())
        .map(|s| s.to_string()))
}

/// The example's pick behaviour reacts to a click at pixel `at` of a `size` canvas at
/// animation time `now_ms`; returns the line the Java program prints.
pub fn click(u: &SimpleUniverse, at: [u32; 2], size: [u32; 2], now_ms: f64) -> Result<String> {
    for root in u.get_locale().roots() {
        let Some(picking) = root.get_user_data::<Picking>() else {
            continue;
        };
        let name = picked_name(u, &root, at, size)?;
        let Some(name) = name else {
            return Ok("No object has been selected.".into());
        };
        if let Picking::Example(p) = &*picking {
            // Alpha(1, 2000) has trigger time 0: start = now − triggerTime.
            let now = now_ms.round() as i64;
            let start = |a: &Alpha| a.set_start_time(now - a.values().trigger_time);
            match name.as_str() {
                "box" => start(&p.box_alpha),
                "sphere" => {
                    let mut shrink = p.shrink_next.lock();
                    start(if *shrink {
                        &p.shrink_alpha
                    } else {
                        &p.stretch_alpha
                    });
                    *shrink = !*shrink;
                }
                _ => {}
            }
        }
        return Ok(format!("The object {name} has been selected."));
    }
    Err(J3dError::IllegalState(
        "this example has no pick behaviour".into(),
    ))
}

/// An Alpha(1, 2000) that waits (start time Long.MAX_VALUE) until a click starts it.
fn dormant_alpha() -> Result<Alpha> {
    let a = Alpha::with_loop(1, 2000)?;
    a.set_start_time(i64::MAX);
    Ok(a)
}

/// §3.13 "Which object is selected?": a red cube and a distant green sphere; a click
/// reports the object under the mouse.
pub fn interaction_test() -> Result<SimpleUniverse> {
    let the_scene = BranchGroup::new();
    the_scene.add_child(&tg(&tilted(), &[cube("cube")?.as_ref()])?)?;
    the_scene.add_child(&tg(&translation(2.0, 0.0, -10.5), &[sphere()?.as_ref()])?)?;
    the_scene.set_user_data(Picking::Test);
    standard_universe(&the_scene, &lights()?)
}

/// §3.14 "Click the objects with the left mouse button.": a click on the cube turns it once
/// about its tilted axis (2 s); clicks on the sphere shrink it to half and stretch it back.
pub fn interaction_example() -> Result<SimpleUniverse> {
    let the_scene = BranchGroup::new();
    let box_alpha = dormant_alpha()?;
    let tgm_box = TransformGroup::new();
    tgm_box.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    tgm_box.add_child(&cube("box")?)?;
    let spin = RotationInterpolator::new(&box_alpha, &tgm_box);
    spin.set_scheduling_bounds(bounds_max())?;
    tgm_box.add_child(&spin)?;
    the_scene.add_child(&tg(&tilted(), &[tgm_box.as_ref()])?)?;

    let shrink_alpha = dormant_alpha()?;
    let stretch_alpha = dormant_alpha()?;
    let tgm_sphere = TransformGroup::new();
    tgm_sphere.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    tgm_sphere.add_child(&sphere()?)?;
    let identity = Transform3D::new();
    let shrinker = ScaleInterpolator::with_axis(&shrink_alpha, &tgm_sphere, &identity, 1.0, 0.5)?;
    let stretcher = ScaleInterpolator::with_axis(&stretch_alpha, &tgm_sphere, &identity, 0.5, 1.0)?;
    // EXAMPLES-SPEC §3.14: before any click both write their alpha-0 scale on the first frame
    // and the later one in graph order wins. The stretcher goes first so that the shrinker's
    // 1.0 holds: the intended starting size.
    for s in [&stretcher, &shrinker] {
        s.set_scheduling_bounds(bounds_max())?;
        tgm_sphere.add_child(s)?;
    }
    the_scene.add_child(&tg(&translation(2.0, 0.0, -10.5), &[tgm_sphere.as_ref()])?)?;
    the_scene.set_user_data(Picking::Example(PickingExample {
        box_alpha,
        shrink_alpha,
        stretch_alpha,
        shrink_next: Mutex::new(true),
    }));
    standard_universe(&the_scene, &lights()?)
}
