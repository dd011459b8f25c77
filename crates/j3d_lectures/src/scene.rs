//! The helicopter scene and its variants (EXAMPLES-SPEC.md §3.16–3.19): StaticSceneExample,
//! SimpleAnimation3d, ViewParallelProjection and ClippingPlanes.

use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{Box, Cone, Cylinder, Sphere};
use j3d_utils::universe::SimpleUniverse;
use std::f64::consts::PI;

const PLATFORM_SIZE: f32 = 0.1;
const CABIN_RADIUS: f32 = 0.1;
const ROTOR_LENGTH: f32 = 0.4;
const TAIL_LENGTH: f32 = 0.2;
const TRUNK_HEIGHT: f32 = 0.4;
const LEAVES_HEIGHT: f32 = 0.4;

/// The four appearances of the scene, each from `setToMyDefaultAppearance` (all four
/// material colours equal, so every part glows in its colour even unlit).
struct Colors {
    red: Appearance,
    green: Appearance,
    blue: Appearance,
    brown: Appearance,
}

fn colors(shininess: f32) -> Result<Colors> {
    Ok(Colors {
        red: my_default(c(0.8, 0.0, 0.0), shininess)?,
        green: my_default(c(0.0, 0.7, 0.0), shininess)?,
        blue: my_default(c(0.0, 0.0, 1.0), shininess)?,
        brown: my_default(c(0.5, 0.2, 0.2), shininess)?,
    })
}

/// The tree: a brown trunk (Cylinder) and a green cone of leaves.
fn tree(col: &Colors) -> Result<TransformGroup> {
    let tg_tree = tg(&translation(-0.6, 0.0, 0.0), &[])?;
    let trunk = Cylinder::with_appearance(0.05, TRUNK_HEIGHT, Some(col.brown.clone()))?;
    tg_tree.add_child(&tg(&Transform3D::new(), &[&trunk])?)?;
    let leaves = Cone::with_appearance(0.3, LEAVES_HEIGHT, Some(col.green.clone()))?;
    tg_tree.add_child(&tg(
        &translation(0.0, (TRUNK_HEIGHT + LEAVES_HEIGHT) / 2.0, 0.0),
        &[&leaves],
    )?)?;
    Ok(tg_tree)
}

fn rotor(col: &Colors) -> Result<Box> {
    // Half-extents (0.4, 0.0001, 0.01): seen from the front it is thinner than a pixel row,
    // so it only shows once it turns or rises (LECTURES.md finding 2).
    Box::with_size(ROTOR_LENGTH, 0.0001, 0.01, Some(col.blue.clone()))
}

/// The cabin: a green sphere under its own (identity) TransformGroup.
fn cabin(col: &Colors) -> Result<TransformGroup> {
    let sphere = Sphere::with_appearance(CABIN_RADIUS, Some(col.green.clone()))?;
    tg(&Transform3D::new(), &[&sphere])
}

/// The tail boom, to the right of the cabin.
fn tail(col: &Colors) -> Result<TransformGroup> {
    let boom = Box::with_size(TAIL_LENGTH, 0.02, 0.02, Some(col.green.clone()))?;
    tg(&translation(CABIN_RADIUS + TAIL_LENGTH, 0.0, 0.0), &[&boom])
}

fn platform(col: &Colors) -> Result<TransformGroup> {
    let b = Box::with_size(
        PLATFORM_SIZE,
        PLATFORM_SIZE,
        PLATFORM_SIZE,
        Some(col.red.clone()),
    )?;
    tg(&rot_y(PI / 6.0), &[&b])
}

fn static_scene(shininess: f32, white_background: bool) -> Result<BranchGroup> {
    static_scene_in(colors(shininess)?, white_background)
}

fn static_scene_in(col: Colors, white_background: bool) -> Result<BranchGroup> {
    let the_scene = BranchGroup::new();
    let tg_helicopter = tg(&translation(0.0, PLATFORM_SIZE + CABIN_RADIUS, 0.0), &[])?;
    tg_helicopter.add_child(&cabin(&col)?)?;
    let blades = rotor(&col)?;
    tg_helicopter.add_child(&tg(&translation(0.0, CABIN_RADIUS, 0.0), &[&blades])?)?;
    tg_helicopter.add_child(&tail(&col)?)?;
    let tg_platform = platform(&col)?;
    the_scene.add_child(&tg(
        &translation(0.0, PLATFORM_SIZE, 0.0),
        &[&tg_helicopter, &tg_platform],
    )?)?;
    the_scene.add_child(&tree(&col)?)?;
    if white_background {
        the_scene.add_child(&background(WHITE, bounds_max())?)?;
    }
    Ok(the_scene)
}

fn helicopter_light() -> Result<BranchGroup> {
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, -1.0, 0.0, -0.5, bounds(100.0))?)?;
    Ok(bg_light)
}

/// §3.16 "Static scene composed of elementary objects". Java 3D trap kept: the Material is
/// built with shininess **150**, which the constructor does not clamp; OpenGL then rejects
/// it and keeps shininess 0, so every lit vertex gets the full specular colour.
pub fn static_scene_example() -> Result<SimpleUniverse> {
    standard_universe(&static_scene(150.0, true)?, &helicopter_light()?)
}

/// §3.18 "Parallel projection": the scene (shininess 120) seen orthographically.
pub fn view_parallel_projection() -> Result<SimpleUniverse> {
    let u = standard_universe(&static_scene(120.0, true)?, &helicopter_light()?)?;
    u.get_viewer()
        .get_view()
        .set_projection_policy(View::PARALLEL_PROJECTION)?;
    Ok(u)
}

/// §3.19 "Static scene with elementary objects badly clipped": a 30° field of view and
/// clip planes 0.33 m and 0.345 m from the eye (physical metres: on a 1024-pixel screen a slab
/// from 2.284 to 2.388 units in front of the eye, slicing through the objects).
pub fn clipping_planes() -> Result<SimpleUniverse> {
    let u = standard_universe(&static_scene(120.0, true)?, &helicopter_light()?)?;
    let view = u.get_viewer().get_view();
    view.set_field_of_view(PI / 6.0)?;
    view.set_back_clip_distance(0.345)?;
    view.set_front_clip_distance(0.33)?;
    Ok(u)
}

/// §3.17 "A simple animation": the rotor starts slowly, speeds up, the helicopter rises
/// along a slanted axis, hovers and lands. Times in ms from the start.
pub fn simple_animation3d() -> Result<SimpleUniverse> {
    let rotor_start: i64 = 2000;
    let slow_turns: i32 = 2;
    let slow_turn: i64 = 1500;
    let fast_turn: i64 = 500;
    let one_way_flight: i64 = 2000;
    let hover: i64 = 1000;
    let wait_take_off: i64 = 1000;
    let ramp: i64 = 300;
    let flight_start = rotor_start + slow_turns as i64 * slow_turn + wait_take_off; // 6000
    let fast_turns = (1 + (wait_take_off + 2 * one_way_flight + hover) / fast_turn) as i32; // 13

    let col = colors(120.0)?;
    let the_scene = BranchGroup::new();
    let blades = rotor(&col)?;
    let tgm_rotor = tg(&Transform3D::new(), &[&blades])?;
    tgm_rotor.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    let slow_alpha = Alpha::with_phases(
        slow_turns,
        Alpha::INCREASING_ENABLE,
        rotor_start,
        0,
        slow_turn,
        0,
        0,
        0,
        0,
        0,
    )?;
    let slow = RotationInterpolator::with_axis(
        &slow_alpha,
        &tgm_rotor,
        &Transform3D::new(),
        0.0,
        (PI as f32) * 2.0,
    )?;
    slow.set_scheduling_bounds(bounds_max())?;
    tgm_rotor.add_child(&slow)?;
    let fast_start = rotor_start + slow_turns as i64 * slow_turn;
    let fast_alpha = Alpha::with_phases(
        fast_turns,
        Alpha::INCREASING_ENABLE,
        fast_start,
        0,
        fast_turn,
        0,
        0,
        0,
        0,
        0,
    )?;
    let fast = RotationInterpolator::with_axis(
        &fast_alpha,
        &tgm_rotor,
        &Transform3D::new(),
        0.0,
        (PI as f32) * 2.0,
    )?;
    fast.set_scheduling_bounds(bounds_max())?;
    tgm_rotor.add_child(&fast)?;
    let tg_rotor = tg(&translation(0.0, CABIN_RADIUS, 0.0), &[&tgm_rotor])?;

    let tgm_helicopter = TransformGroup::new();
    tgm_helicopter.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
    tgm_helicopter.add_child(&cabin(&col)?)?;
    tgm_helicopter.add_child(&tg_rotor)?;
    tgm_helicopter.add_child(&tail(&col)?)?;
    let flight_alpha = Alpha::with_phases(
        1,
        Alpha::INCREASING_ENABLE + Alpha::DECREASING_ENABLE,
        flight_start,
        0,
        one_way_flight,
        ramp,
        hover,
        one_way_flight,
        ramp,
        0,
    )?;
    // The flight goes along the x axis of Rz(0.4π): up and slightly to the right.
    let flight = PositionInterpolator::with_axis(
        &flight_alpha,
        &tgm_helicopter,
        &rot_z(0.4 * PI),
        0.0,
        0.5,
    )?;
    flight.set_scheduling_bounds(bounds_max())?;
    tgm_helicopter.add_child(&flight)?;
    let tg_helicopter = tg(
        &translation(0.0, PLATFORM_SIZE + CABIN_RADIUS, 0.0),
        &[&tgm_helicopter],
    )?;
    let tg_platform = platform(&col)?;
    the_scene.add_child(&tg(
        &translation(0.0, PLATFORM_SIZE, 0.0),
        &[&tg_helicopter, &tg_platform],
    )?)?;
    the_scene.add_child(&tree(&col)?)?;
    standard_universe(&the_scene, &helicopter_light()?)
}

fn wire_frame() -> Result<PolygonAttributes> {
    let pa = PolygonAttributes::new();
    pa.set_polygon_mode(PolygonAttributes::POLYGON_LINE)?;
    Ok(pa)
}

/// §3.20 "Some objects as wire frame models": the green parts (cabin, tail, tree top) drawn
/// with POLYGON_LINE, back faces still culled.
pub fn tesselation_example() -> Result<SimpleUniverse> {
    let col = colors(120.0)?;
    col.green.set_polygon_attributes(wire_frame()?)?;
    standard_universe(&static_scene_in(col, true)?, &helicopter_light()?)
}

/// §3.21 "Objects as wire frame models": every part with one black POLYGON_LINE appearance.
pub fn tesselation_bw_example() -> Result<SimpleUniverse> {
    let black = my_default(BLACK, 120.0)?;
    black.set_polygon_attributes(wire_frame()?)?;
    let col = Colors {
        red: black.clone(),
        green: black.clone(),
        blue: black.clone(),
        brown: black,
    };
    standard_universe(&static_scene_in(col, true)?, &helicopter_light()?)
}
