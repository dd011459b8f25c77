//! CollisionExample with CollisionBehaviour1 and CollisionBehaviour2 (EXAMPLES-SPEC.md
//! §3.15): a blue cube moved with the right mouse button (PickTranslateBehavior) and a
//! group of three objects moved with the keyboard (KeyNavigatorBehavior). When the cube
//! touches the sphere, the sphere turns red until they part; when it touches the golden
//! cylinder, the cylinder slides 0.5 to the right in 2 s, and back on the next touch.
//!
//! The Java behaviours are kept, as one object, as the user data of the scene's
//! BranchGroup; the viewer drives them through [`COLLISION`].

use crate::frame::*;
use crate::interaction::{Drag, Interaction, Reaction};
use j3d_core::collision::{Collision, WakeupOnCollision};
use j3d_core::node::caps::ENABLE_PICK_REPORTING;
use j3d_core::*;
use j3d_utils::behaviors::keyboard::{KeyNavigatorBehavior, NavigationKey, NavigationModifiers};
use j3d_utils::geometry::{Box, Cylinder, Primitive, Sphere};
use j3d_utils::picking::PickTranslateBehavior;
use j3d_utils::universe::SimpleUniverse;
use parking_lot::Mutex;
use std::f64::consts::PI;

/// The behaviours of the example.
struct Behaviours {
    /// `KeyNavigatorBehavior(tgAll)`.
    navigator: Mutex<KeyNavigatorBehavior>,
    /// `PickTranslateBehavior(theScene, canvas, bounds)`, made for the canvas size of the
    /// current drag.
    translate: Mutex<Option<PickTranslateBehavior>>,
    /// CollisionBehaviour1: the colour switch, woken on entry and exit.
    switch: Switch,
    switch_wakeup: WakeupOnCollision,
    /// CollisionBehaviour2: the cylinder's two alphas (right, left), woken on entry.
    cylinder_wakeup: WakeupOnCollision,
    cylinder_alphas: [Alpha; 2],
    move_right_next: Mutex<bool>,
}

/// CollisionExample's behaviours for the viewer.
pub const COLLISION: Interaction = Interaction {
    click: None,
    right_drag: Some(right_drag),
    key: Some(key),
    frame: Some(frame),
};

/// The behaviours and the scene BranchGroup that holds them. (They do not hold the
/// BranchGroup themselves: it holds them, and a cycle would never be freed.)
fn behaviours(u: &SimpleUniverse) -> Result<(Node, std::sync::Arc<Behaviours>)> {
    u.get_locale()
        .roots()
        .into_iter()
        .find_map(|r| r.get_user_data::<Behaviours>().map(|b| (r, b)))
        .ok_or_else(|| J3dError::IllegalState("this is not CollisionExample".into()))
}

fn right_drag(u: &SimpleUniverse, drag: Drag, [w, h]: [u32; 2]) -> Result<()> {
    let (the_scene, b) = behaviours(u)?;
    let mut translate = b.translate.lock();
    match drag {
        Drag::Pressed([x, y]) => {
            let mut t = PickTranslateBehavior::new(&the_scene, u.get_viewer().get_view(), w, h);
            t.mouse_pressed(x as i32, y as i32);
            *translate = Some(t);
            Ok(())
        }
        Drag::Moved([x, y]) => match translate.as_mut() {
            Some(t) => t.mouse_dragged(x as i32, y as i32),
            None => Ok(()),
        },
        Drag::Released => {
            *translate = None;
            Ok(())
        }
    }
}

fn key(u: &SimpleUniverse, k: NavigationKey, pressed: bool, m: NavigationModifiers) {
    if let Ok((_, b)) = behaviours(u) {
        b.navigator.lock().process_key_event(k, pressed, m);
    }
}

/// The keyboard motion, then the two collision behaviours.
fn frame(u: &SimpleUniverse, now_ms: f64, dt: f64) -> Result<Reaction> {
    let (_, b) = behaviours(u)?;
    let moved = b.navigator.lock().integrate(dt)?;
    let roots = u.get_locale().roots();
    let mut said = None;
    match b.switch_wakeup.poll(&roots) {
        Some(Collision::Entry) => {
            b.switch.set_which_child(1)?;
            said = Some("Collision with the sphere: it turns red.".to_string());
        }
        Some(Collision::Exit) => {
            b.switch.set_which_child(0)?;
            said = Some("The sphere is free again: it turns green.".to_string());
        }
        None => {}
    }
    if let Some(Collision::Entry) = b.cylinder_wakeup.poll(&roots) {
        let mut right = b.move_right_next.lock();
        let alpha = &b.cylinder_alphas[if *right { 0 } else { 1 }];
        alpha.set_start_time(now_ms.round() as i64 - alpha.values().trigger_time);
        said = Some(format!(
            "Collision with the cylinder: it moves {}.",
            if *right { "right" } else { "left" }
        ));
        *right = !*right;
    }
    Ok(Reaction {
        changed: moved || said.is_some(),
        message: said,
    })
}

/// §3.15 "Move the cube with the right mouse button.".
pub fn collision_example() -> Result<SimpleUniverse> {
    // The blue cube, which the mouse moves.
    let cube = Box::with_size(
        0.1,
        0.1,
        0.1,
        Some(app(
            c(0.0, 0.0, 0.7),
            BLACK,
            c(0.0, 0.0, 0.7),
            c(0.0, 0.0, 0.8),
            128.0,
        )?),
    )?;
    // Only the positive octant of the cube: kept as in the Java program.
    cube.set_collision_bounds(Bounds::from(BoundingBox::new(
        Point3d::ZERO,
        Point3d::splat(0.1),
    )));
    let mut tf_box = rot_y(PI / 6.0);
    tf_box.mul(&rot_x(-PI / 5.0));
    let tg_box = tg(&tf_box, &[&cube])?;
    for bit in [
        TransformGroup::ALLOW_TRANSFORM_READ,
        TransformGroup::ALLOW_TRANSFORM_WRITE,
        ENABLE_PICK_REPORTING,
    ] {
        tg_box.set_capability(bit)?;
    }

    // The golden cylinder, which slides when the cube touches it.
    let cylinder = Cylinder::with_divisions(
        0.1,
        0.3,
        Primitive::GENERATE_NORMALS,
        15,
        1,
        Some(app(
            BLACK,
            BLACK,
            c(0.8, 0.4, 0.0),
            c(0.8, 0.8, 0.0),
            100.0,
        )?),
    )?;
    cylinder.set_collision_bounds(Bounds::from(BoundingBox::new(
        Point3d::new(0.0, -0.15, 0.0),
        Point3d::new(0.1, 0.15, 0.1),
    )));
    let mut tf_cylinder = rot_x(-PI / 5.0);
    tf_cylinder.mul(&translation(-0.7, 0.0, 0.0));
    let tgm_cyl = TransformGroup::new();
    tgm_cyl.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    tgm_cyl.add_child(&tg(&tf_cylinder, &[&cylinder])?)?;
    let dormant = || -> Result<Alpha> {
        let a = Alpha::with_loop(1, 2000)?;
        a.set_start_time(i64::MAX);
        Ok(a)
    };
    let (alpha_r, alpha_l) = (dormant()?, dormant()?);
    let identity = Transform3D::new();
    let cyl_move_r = PositionInterpolator::with_axis(&alpha_r, &tgm_cyl, &identity, 0.0, 0.5)?;
    let cyl_move_l = PositionInterpolator::with_axis(&alpha_l, &tgm_cyl, &identity, 0.5, 0.0)?;
    // §3.15 (as §3.14): before any collision both write their alpha-0 position, and the
    // later one in graph order wins; cylMoveR goes last so that the start offset is 0.
    for mover in [&cyl_move_l, &cyl_move_r] {
        mover.set_scheduling_bounds(bounds_max())?;
        tgm_cyl.add_child(mover)?;
    }

    // The sphere whose colour a Switch chooses.
    let green = Sphere::with_appearance(
        0.1,
        Some(app(
            c(0.0, 0.8, 0.0),
            BLACK,
            c(0.0, 0.8, 0.0),
            c(0.0, 0.8, 0.0),
            1.0,
        )?),
    )?;
    let red = Sphere::with_appearance(
        0.1,
        Some(app(
            c(0.6, 0.0, 0.0),
            BLACK,
            c(0.6, 0.0, 0.0),
            c(0.8, 0.0, 0.0),
            20.0,
        )?),
    )?;
    let switch = Switch::new();
    switch.set_capability(Switch::ALLOW_SWITCH_WRITE)?;
    switch.add_child(&green)?;
    switch.add_child(&red)?;
    switch.set_collision_bounds(Bounds::from(BoundingSphere::new(Point3d::ZERO, 0.1)));
    switch.set_which_child(0)?;
    let tg_sphere = tg(&translation(0.7, 0.0, 0.0), &[&switch])?;

    let tg_all = TransformGroup::new();
    tg_all.set_capability(TransformGroup::ALLOW_TRANSFORM_READ)?;
    tg_all.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    tg_all.add_child(&tg_box)?;
    tg_all.add_child(&tg_sphere)?;
    tg_all.add_child(&tgm_cyl)?;

    let the_scene = BranchGroup::new();
    the_scene.add_child(&tg_all)?;
    the_scene.set_user_data(Behaviours {
        navigator: Mutex::new(KeyNavigatorBehavior::new(&tg_all)?),
        translate: Mutex::new(None),
        switch_wakeup: WakeupOnCollision::new(&switch),
        switch: switch.clone(),
        cylinder_wakeup: WakeupOnCollision::new(&cylinder),
        cylinder_alphas: [alpha_r, alpha_l],
        move_right_next: Mutex::new(true),
    });

    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, -1.0, 0.0, -0.5, bounds(100.0))?)?;
    bg_light.add_child(&directional(WHITE, 1.0, -1.0, 0.5, bounds(100.0))?)?;
    standard_universe(&the_scene, &bg_light)
}
