//! `com.sun.j3d.loaders`: the `Scene` a loader returns, and the Wavefront OBJ loader
//! [`objectfile::ObjectFile`].

pub mod objectfile;

use j3d_core::{BranchGroup, Shape3D};

/// `com.sun.j3d.loaders.Scene`: what a loader made of a file.
pub struct Scene {
    scene_group: BranchGroup,
    named_objects: Vec<(String, Shape3D)>,
}

impl Scene {
    /// `getSceneGroup()`: the BranchGroup holding the model.
    pub fn get_scene_group(&self) -> &BranchGroup {
        &self.scene_group
    }

    /// `getNamedObjects()`: every named part (an OBJ group) in file order.
    pub fn get_named_objects(&self) -> &[(String, Shape3D)] {
        &self.named_objects
    }

    /// The named part `name` (`getNamedObjects().get(name)`).
    pub fn named_object(&self, name: &str) -> Option<&Shape3D> {
        self.named_objects
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, s)| s)
    }
}
