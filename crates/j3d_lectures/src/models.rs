//! The model examples (EXAMPLES-SPEC.md §3.24–3.25): a ship loaded from a Wavefront OBJ file,
//! whole (Load3DExample) and one part of it (Extract3DExample). The ship is our own model
//! (assets/models/ship.obj, four boxes) with the part names of the original's ship.

use crate::frame::*;
use j3d_core::*;
use j3d_utils::loaders::Scene;
use j3d_utils::loaders::objectfile::ObjectFile;
use j3d_utils::universe::SimpleUniverse;
use std::f64::consts::PI;

const SHIP_OBJ: &str = include_str!("../../../assets/models/ship.obj");
const SHIP_MTL: &str = include_str!("../../../assets/models/ship.mtl");

/// `new ObjectFile(ObjectFile.RESIZE).load("schiff.obj")`, on our ship.
pub fn load_ship() -> Result<Scene> {
    ObjectFile::new(ObjectFile::RESIZE).load_str(SHIP_OBJ, SHIP_MTL, "assets/models/ship.obj")
}

/// `tgObject = Rz(0.4π)·Ry(0.4π)`.
fn object_transform() -> Transform3D {
    let mut t = rot_z(0.4 * PI);
    t.mul(&rot_y(0.4 * PI));
    t
}

fn universe_with(object: &TransformGroup) -> Result<SimpleUniverse> {
    let the_scene = BranchGroup::new();
    the_scene.add_child(object)?;
    the_scene.add_child(&background(WHITE, bounds_max())?)?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, -1.0, 0.0, -0.5, bounds(100.0))?)?;
    standard_universe(&the_scene, &bg_light)
}

/// §3.24 "An object loaded from a file": the whole ship; the part "flugdeck" (flight deck)
/// gets its own dark-blue appearance.
pub fn load3d_example() -> Result<SimpleUniverse> {
    let scene = load_ship()?;
    if let Some(deck) = scene.named_object("flugdeck") {
        deck.set_appearance(Some(my_default(c(0.0, 0.1, 0.3), 150.0)?))?;
    }
    let tg_object = tg(&object_transform(), &[scene.get_scene_group()])?;
    universe_with(&tg_object)
}

/// §3.25 "A part of an object loaded from a file": only a copy of the hull ("schiffsrumpf").
pub fn extract3d_example() -> Result<SimpleUniverse> {
    let scene = load_ship()?;
    let hull = scene
        .named_object("schiffsrumpf")
        .ok_or_else(|| J3dError::IllegalArgument("the ship has no part named schiffsrumpf".into()))?
        .clone_tree();
    hull.set_appearance(Some(my_default(c(0.0, 0.1, 0.3), 120.0)?))?;
    let tg_object = tg(&object_transform(), &[&hull])?;
    universe_with(&tg_object)
}
