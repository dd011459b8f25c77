//! Walking a scene graph as it is drawn: TransformGroups compose their transforms, a
//! Switch shows only its chosen children, Links lead into their SharedGroup (unless that
//! would close a cycle). Picking and collision detection share this walk; the renderer's
//! snapshot walks the same way, collecting more as it goes.

use crate::groups::{NodeRef, Switch};
use crate::node::Node;
use crate::transform3d::Transform3D;

/// How deep a walk goes before it gives up (a cycle through a Link).
const MAX_DEPTH: usize = 4096;

/// Visits `root` and every node below it that is shown, with the path from `root` (the node
/// itself last) and the node's local-to-vworld transform (the transform above `root` is
/// `top`). `visit` returns whether to go below the node.
pub fn walk(root: &Node, top: &Transform3D, visit: &mut dyn FnMut(&[Node], &Transform3D) -> bool) {
    let mut path = Vec::new();
    step(root, top, &mut path, visit);
}

fn step(
    node: &Node,
    m: &Transform3D,
    path: &mut Vec<Node>,
    visit: &mut dyn FnMut(&[Node], &Transform3D) -> bool,
) {
    if path.len() > MAX_DEPTH {
        return;
    }
    path.push(node.clone());
    if visit(path, m) {
        match node.as_ref_kind() {
            NodeRef::TransformGroup(tg) => {
                let below = *m * tg.transform_unchecked();
                for c in node.children_unchecked() {
                    step(&c, &below, path, visit);
                }
            }
            NodeRef::Switch(sw) => {
                let which = sw.get_which_child();
                for (i, c) in node.children_unchecked().iter().enumerate() {
                    if which == Switch::CHILD_ALL || which == i as i32 {
                        step(c, m, path, visit);
                    }
                }
            }
            NodeRef::Link(link) => {
                // A Link to one of its own ancestors would loop for ever: skipped, as the
                // renderer skips it (SceneGraphCycleException in Java 3D).
                if let Some(sg) = link.get_shared_group()
                    && !path.iter().any(|n| n.object_id() == sg.object_id())
                {
                    step(&sg, m, path, visit);
                }
            }
            _ => {
                for c in node.children_unchecked() {
                    step(&c, m, path, visit);
                }
            }
        }
    }
    path.pop();
}
