//! Collisions: `WakeupOnCollisionEntry` and `WakeupOnCollisionExit`.
//!
//! A behaviour arms a node; it is told when that node's collision bounds begin to meet
//! (entry) or stop meeting (exit) the collision bounds of any other collidable node of
//! the scene. Bounds are compared in the virtual world, so moving either node counts.
//! Nodes below the armed node, and the nodes above it, are not "other" nodes; a node
//! with `setCollidable(false)` takes itself and its subtree out of the test.

use crate::bounds::Bounds;
use crate::node::Node;
use crate::traverse::{Children, walk_roots};
use parking_lot::Mutex;

/// What changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Collision {
    /// The armed node began to touch another (WakeupOnCollisionEntry).
    Entry,
    /// It stopped touching every other (WakeupOnCollisionExit).
    Exit,
}

/// `WakeupOnCollisionEntry(armingNode)` and `WakeupOnCollisionExit(armingNode)` in one: it
/// remembers whether the armed node was colliding at the last test.
#[derive(Debug)]
pub struct WakeupOnCollision {
    armed: Node,
    colliding: Mutex<bool>,
}

impl WakeupOnCollision {
    /// Arms `node` (it needs collision bounds to collide at all).
    pub fn new(node: &impl AsRef<Node>) -> WakeupOnCollision {
        WakeupOnCollision {
            armed: node.as_ref().clone(),
            colliding: Mutex::new(false),
        }
    }

    /// The armed node.
    pub fn armed(&self) -> &Node {
        &self.armed
    }

    /// Tests the armed node against the other collidable nodes under `roots` and returns
    /// the change since the last test, if any.
    pub fn poll(&self, roots: &[Node]) -> Option<Collision> {
        let now = colliding(&self.armed, roots);
        let mut was = self.colliding.lock();
        let event = match (*was, now) {
            (false, true) => Some(Collision::Entry),
            (true, false) => Some(Collision::Exit),
            _ => None,
        };
        *was = now;
        event
    }
}

/// Whether `armed`'s collision bounds meet those of another collidable node under `roots`.
pub fn colliding(armed: &Node, roots: &[Node]) -> bool {
    // (path, bounds in the virtual world) of every node with collision bounds.
    let mut found: Vec<(Vec<usize>, Bounds)> = Vec::new();
    walk_roots(roots, Children::Shown, &mut |v| {
        let n = v.node();
        if !n.get_collidable() {
            return false;
        }
        if let Some(b) = n.get_collision_bounds() {
            found.push((
                v.path.iter().map(Node::object_id).collect(),
                b.transform(v.local_to_vworld),
            ));
        }
        true
    });
    let id = armed.object_id();
    let Some((armed_path, armed_bounds)) = found.iter().find(|(p, _)| p.last() == Some(&id)) else {
        return false;
    };
    found.iter().any(|(path, b)| {
        let related = path.contains(&id) || armed_path.contains(path.last().expect("not empty"));
        !related && b.intersect(armed_bounds)
    })
}
