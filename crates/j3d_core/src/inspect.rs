//! For inspectors and teaching tools, not part of Java 3D: unlocking a live graph so that
//! it can be edited through the API's own setters.
//!
//! Java 3D lets a live or compiled graph change only where the program set a capability
//! bit beforehand, and it never lets capability bits change once the graph is live. The
//! lecture examples set few bits, so a viewer that lets a student change a light's colour
//! or a material's shininess while the example runs must lift that rule for the graph it
//! shows. [`unlock_capabilities`] does that, once, for a whole graph; every edit then still
//! goes through the setter, with its range checks.

use crate::groups::NodeRef;
use crate::node::caps::{ENABLE_COLLISION_REPORTING, ENABLE_PICK_REPORTING};
use crate::node::{Mark, Node};
use crate::transform3d::Transform3D;
use crate::traverse::{Children, walk};
use std::collections::HashSet;

/// Sets every ALLOW capability bit of every node under `root` (itself included, SharedGroups
/// reached through Links too), and every capability bit of the node components their
/// shapes use (the Appearance and each of its components).
pub fn unlock_capabilities(root: &Node) {
    // A SharedGroup under several Links is unlocked once.
    let mut done = HashSet::new();
    walk(root, &Transform3D::new(), Children::All, &mut |v| {
        let n = v.node();
        if !done.insert(n.object_id()) {
            return false;
        }
        {
            // Every ALLOW_* bit; the two ENABLE_*_REPORTING bits change what picking and
            // collisions report, not what may be changed, so they stay as the program set them.
            let mut st = n.0.state.write();
            let reporting = (1 << ENABLE_COLLISION_REPORTING) | (1 << ENABLE_PICK_REPORTING);
            st.caps = (st.caps & reporting) | !reporting;
        }
        if let NodeRef::Shape3D(s) = n.as_ref_kind()
            && let Some(app) = s.appearance_unchecked()
        {
            app.mark(Mark::Unlock);
        }
        true
    });
}
