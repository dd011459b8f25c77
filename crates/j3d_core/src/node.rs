//! The node machinery of the scene graph: the shared [`Node`] handle, parents and children,
//! capability bits, and the live and compiled states.
//!
//! A node is a cheap-to-clone handle to shared state, like a Java reference. It has at most
//! one parent: adding a node that already has one is a `MultipleParent` error, and adding an
//! ancestor below its own descendant is a `SceneGraphCycle` error. Once a branch graph is
//! attached to a [`crate::Locale`] it is *live*: from then on every get and set checks its
//! capability bit, and only BranchGroups may be added or removed, exactly as in Java 3D.

use crate::appearance::Appearance;
use crate::behavior::BehaviorData;
use crate::bounds::Bounds;
use crate::error::{J3dError, Result};
use crate::geometry::GeometryArray;
use crate::lights::LightData;
use crate::transform3d::Transform3D;
use crate::traverse::{Children, walk_unlimited};
use crate::vecmath::Color3f;
use parking_lot::RwLock;
use std::any::Any;
use std::collections::HashSet;
use std::sync::{Arc, Weak};

/// Java 3D's `Node` capability bits and the Group bits every group shares.
pub mod caps {
    /// `Node.ALLOW_BOUNDS_READ`.
    pub const ALLOW_BOUNDS_READ: u32 = 3;
    /// `Node.ALLOW_BOUNDS_WRITE`.
    pub const ALLOW_BOUNDS_WRITE: u32 = 4;
    /// `Node.ALLOW_LOCAL_TO_VWORLD_READ`.
    pub const ALLOW_LOCAL_TO_VWORLD_READ: u32 = 11;
    /// `Group.ALLOW_CHILDREN_READ`.
    pub const ALLOW_CHILDREN_READ: u32 = 12;
    /// `Group.ALLOW_CHILDREN_WRITE`.
    pub const ALLOW_CHILDREN_WRITE: u32 = 13;
    /// `Group.ALLOW_CHILDREN_EXTEND`.
    pub const ALLOW_CHILDREN_EXTEND: u32 = 14;
    /// `BranchGroup.ALLOW_DETACH`.
    pub const ALLOW_DETACH: u32 = 17;
    /// `Node.ENABLE_COLLISION_REPORTING`.
    pub const ENABLE_COLLISION_REPORTING: u32 = 0;
    /// `Node.ENABLE_PICK_REPORTING`: a group that shows in pick results' paths.
    pub const ENABLE_PICK_REPORTING: u32 = 1;
    /// `Node.ALLOW_COLLIDABLE_WRITE`.
    pub const ALLOW_COLLIDABLE_WRITE: u32 = 8;
    /// `Node.ALLOW_PARENT_READ`.
    pub const ALLOW_PARENT_READ: u32 = 46;
}

pub(crate) const NODE_READ_CAPS: u64 =
    (1 << 3) | (1 << 5) | (1 << 7) | (1 << 9) | (1 << 11) | (1 << 46) | (1 << 47);

/// The role of a group node.
#[derive(Clone, Debug)]
pub(crate) enum GroupRole {
    Plain,
    Branch,
    Transform(Transform3D),
    Switch(i32),
    Shared,
}

pub(crate) struct GroupData {
    pub(crate) children: Vec<Node>,
    pub(crate) role: GroupRole,
}

pub(crate) struct ShapeData {
    pub(crate) geometries: Vec<GeometryArray>,
    pub(crate) appearance: Option<Appearance>,
}

pub(crate) struct BackgroundData {
    pub(crate) color: Color3f,
    pub(crate) image: Option<crate::texture::ImageComponent2D>,
    pub(crate) image_scale_mode: i32,
    pub(crate) application_bounds: Option<Bounds>,
    pub(crate) application_leaf: Option<Node>,
}

/// What a node is.
pub(crate) enum NodeKind {
    Group(GroupData),
    Link(Option<Node>),
    Shape(ShapeData),
    Light(LightData),
    Background(BackgroundData),
    BoundingLeaf(Option<Bounds>),
    Fog(crate::fog::FogValues),
    Sound(crate::sound::SoundValues),
    Behavior(BehaviorData),
    ViewPlatform,
}

pub(crate) struct NodeState {
    pub(crate) parent: Option<Weak<NodeCell>>,
    /// The id of the Locale this branch graph is attached to (0: none).
    pub(crate) locale: usize,
    pub(crate) caps: u64,
    pub(crate) live: bool,
    pub(crate) compiled: bool,
    pub(crate) user_data: Option<Arc<dyn Any + Send + Sync>>,
    pub(crate) name: Option<String>,
    /// `setCollisionBounds` (`None`: the node takes no part in collisions).
    pub(crate) collision_bounds: Option<Bounds>,
    /// `setCollidable` (true).
    pub(crate) collidable: bool,
    pub(crate) kind: NodeKind,
}

pub(crate) struct NodeCell {
    pub(crate) class: &'static str,
    pub(crate) state: RwLock<NodeState>,
}

impl Drop for NodeCell {
    /// Takes the children (and a Link's SharedGroup) apart with a stack of its own: dropping
    /// a chain of 100 000 groups one inside the next would overflow the thread's stack.
    fn drop(&mut self) {
        fn take_below(state: &mut NodeState, out: &mut Vec<Node>) {
            match &mut state.kind {
                NodeKind::Group(g) => out.append(&mut g.children),
                NodeKind::Link(sg) => out.extend(sg.take()),
                _ => {}
            }
        }
        let mut stack = Vec::new();
        take_below(self.state.get_mut(), &mut stack);
        while let Some(node) = stack.pop() {
            // The last handle to a node: its own children are taken out before it goes.
            if let Ok(mut cell) = Arc::try_unwrap(node.0) {
                take_below(cell.state.get_mut(), &mut stack);
            }
        }
    }
}

/// Any scene-graph node (`javax.media.j3d.Node`): a shared handle.
#[derive(Clone)]
pub struct Node(pub(crate) Arc<NodeCell>);

impl std::fmt::Debug for Node {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = self.0.state.read();
        match &s.name {
            Some(n) => write!(f, "[{n}] {}", self.0.class),
            None => write!(f, "{}", self.0.class),
        }
    }
}

impl AsRef<Node> for Node {
    fn as_ref(&self) -> &Node {
        self
    }
}

/// A reference from one node to another that is not a parent–child link, such as an
/// interpolator's target or a light's scoped group. It is weak: an interpolator is usually a child of its own target,
/// and a strong reference back up would be a cycle that keeps the whole graph alive after
/// the last handle to it is dropped (Java's garbage collector frees such cycles; Rust's
/// reference counts do not). The node it names lives as long as the graph or a handle holds
/// it.
#[derive(Clone, Debug)]
pub struct WeakNode(Weak<NodeCell>);

impl WeakNode {
    /// A weak reference to `node`.
    pub fn new(node: &Node) -> WeakNode {
        WeakNode(Arc::downgrade(&node.0))
    }

    /// The node, if it still exists.
    pub fn upgrade(&self) -> Option<Node> {
        self.0.upgrade().map(Node)
    }
}

impl Node {
    pub(crate) fn create(class: &'static str, kind: NodeKind, extra_caps: u64) -> Node {
        Node(Arc::new(NodeCell {
            class,
            state: RwLock::new(NodeState {
                parent: None,
                locale: 0,
                caps: NODE_READ_CAPS | extra_caps,
                live: false,
                compiled: false,
                user_data: None,
                name: None,
                collision_bounds: None,
                collidable: true,
                kind,
            }),
        }))
    }

    /// The Java class name of this node ("TransformGroup", "Shape3D", …).
    pub fn class_name(&self) -> &'static str {
        self.0.class
    }

    /// True when both handles refer to the same node.
    pub fn ptr_eq(&self, other: &Node) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }

    /// A number that identifies this node while it exists.
    pub fn object_id(&self) -> usize {
        Arc::as_ptr(&self.0) as *const () as usize
    }

    /// `isLive()`.
    pub fn is_live(&self) -> bool {
        self.0.state.read().live
    }

    /// `isCompiled()`.
    pub fn is_compiled(&self) -> bool {
        self.0.state.read().compiled
    }

    /// `setCapability(bit)`: RestrictedAccess on a live or compiled node.
    pub fn set_capability(&self, bit: u32) -> Result<()> {
        self.change_capability(bit, true)
    }

    /// `clearCapability(bit)`: RestrictedAccess on a live or compiled node.
    pub fn clear_capability(&self, bit: u32) -> Result<()> {
        self.change_capability(bit, false)
    }

    fn change_capability(&self, bit: u32, on: bool) -> Result<()> {
        let mut s = self.0.state.write();
        if s.live || s.compiled {
            return Err(J3dError::RestrictedAccess(
                "Cannot modify capability bits on a live or compiled object".into(),
            ));
        }
        if bit >= 64 {
            return Err(J3dError::IllegalArgument(format!(
                "capability bit {bit} is not in 0..63"
            )));
        }
        if on {
            s.caps |= 1 << bit;
        } else {
            s.caps &= !(1 << bit);
        }
        Ok(())
    }

    /// `getCapability(bit)`.
    pub fn get_capability(&self, bit: u32) -> bool {
        bit < 64 && self.0.state.read().caps & (1 << bit) != 0
    }

    /// `setUserData(Object)`.
    pub fn set_user_data<T: Any + Send + Sync>(&self, data: T) {
        self.0.state.write().user_data = Some(Arc::new(data));
    }

    /// `getUserData()`, downcast to the type it was stored as.
    pub fn get_user_data<T: Any + Send + Sync>(&self) -> Option<Arc<T>> {
        let d = self.0.state.read().user_data.clone()?;
        d.downcast::<T>().ok()
    }

    /// `setName(String)`.
    pub fn set_name(&self, name: impl Into<String>) {
        self.0.state.write().name = Some(name.into());
    }

    /// `setCollisionBounds(Bounds)`: the bounds collisions are tested with, in the node's
    /// local coordinates (j3d tests only nodes that have them).
    pub fn set_collision_bounds(&self, b: impl Into<Option<Bounds>>) {
        self.0.state.write().collision_bounds = b.into();
    }

    /// `getCollisionBounds()`.
    pub fn get_collision_bounds(&self) -> Option<Bounds> {
        self.0.state.read().collision_bounds.clone()
    }

    /// `setCollidable(boolean)`: whether the node and its subtree take part in collisions
    /// (ALLOW_COLLIDABLE_WRITE when live or compiled).
    pub fn set_collidable(&self, on: bool) -> Result<()> {
        let mut s = self.0.state.write();
        check_cap_state(
            &s,
            self.0.class,
            caps::ALLOW_COLLIDABLE_WRITE,
            "setCollidable",
        )?;
        s.collidable = on;
        Ok(())
    }

    /// `getCollidable()`.
    pub fn get_collidable(&self) -> bool {
        self.0.state.read().collidable
    }

    /// `getName()`.
    pub fn get_name(&self) -> Option<String> {
        self.0.state.read().name.clone()
    }

    /// `getParent()`: the parent node, if any (`None` also for a branch graph's root).
    pub fn get_parent(&self) -> Option<Node> {
        self.parent()
    }

    pub(crate) fn parent(&self) -> Option<Node> {
        self.0
            .state
            .read()
            .parent
            .as_ref()
            .and_then(|w| w.upgrade())
            .map(Node)
    }

    /// Checks `bit` when the node is live or compiled (CapabilityNotSet otherwise).
    pub(crate) fn check_cap(&self, bit: u32, method: &str) -> Result<()> {
        let s = self.0.state.read();
        check_cap_state(&s, self.0.class, bit, method)
    }

    /// `getLocalToVworld(Transform3D)`: the product of every TransformGroup above this node.
    /// (For a node under a SharedGroup the path through its Link is not known; the shared
    /// group's own frame is used.)
    pub fn get_local_to_vworld(&self) -> Result<Transform3D> {
        let mut m = Transform3D::new();
        let mut cur = self.parent();
        let mut guard = 0;
        while let Some(n) = cur {
            if let NodeKind::Group(GroupData {
                role: GroupRole::Transform(t),
                ..
            }) = &n.0.state.read().kind
            {
                m = *t * m;
            }
            cur = n.parent();
            guard += 1;
            if guard > 100_000 {
                return Err(J3dError::SceneGraphCycle(
                    "the parent chain does not end".into(),
                ));
            }
        }
        Ok(m)
    }

    /// True when this node is `ancestor` or lies below it. It climbs from this node and
    /// descends from `ancestor` by turns, and stops as soon as either is done, so the cost
    /// is that of the shorter search: adding a fresh node under the end of a long chain (a
    /// graph built top-down) and adding a long chain under a fresh group (bottom-up) both
    /// take a few steps, and a chain of n groups is built in linear time either way.
    pub(crate) fn is_descendant_of(&self, ancestor: &Node) -> bool {
        let mut up = Some(self.clone());
        let mut down = vec![ancestor.clone()];
        loop {
            let Some(n) = up.take() else {
                return false;
            };
            if n.ptr_eq(ancestor) {
                return true;
            }
            up = n.parent();
            let Some(d) = down.pop() else {
                return false;
            };
            if d.ptr_eq(self) {
                return true;
            }
            down.extend(d.children_unchecked());
        }
    }

    pub(crate) fn is_branch_group(&self) -> bool {
        matches!(
            &self.0.state.read().kind,
            NodeKind::Group(GroupData {
                role: GroupRole::Branch,
                ..
            })
        )
    }

    /// Marks this node and its whole subgraph (with the node components it uses) live or
    /// not live. Through the one walk (its own stack: any depth), without its limits; a
    /// SharedGroup under several Links is marked once, so a chain of doubly linked
    /// SharedGroups costs its size, not the number of paths through it, and a Link back to
    /// one of its own ancestors (Java 3D's SceneGraphCycleException) is not followed.
    pub(crate) fn set_live_recursive(&self, live: bool) {
        let mut shared = HashSet::new();
        let mark = if live { Mark::Live } else { Mark::NotLive };
        walk_unlimited(self, Children::All, &mut |v| {
            let n = v.node();
            if n.is_shared_group() && !shared.insert(n.object_id()) {
                return false;
            }
            let mut s = n.0.state.write();
            s.live = live;
            match &s.kind {
                NodeKind::Shape(sh) => mark_shape_components(sh, mark),
                NodeKind::Light(l) => mark_light_components(l, mark),
                _ => {}
            }
            true
        });
    }

    /// Marks this node and its subgraph compiled (not the SharedGroups its Links lead to:
    /// a SharedGroup is compiled by its own `compile()`).
    pub(crate) fn set_compiled_recursive(&self) {
        walk_unlimited(self, Children::All, &mut |v| {
            let mut s = v.node().0.state.write();
            s.compiled = true;
            match &s.kind {
                NodeKind::Shape(sh) => mark_shape_components(sh, Mark::Compiled),
                NodeKind::Light(l) => mark_light_components(l, Mark::Compiled),
                NodeKind::Link(_) => return false,
                _ => {}
            }
            true
        });
    }

    fn is_shared_group(&self) -> bool {
        matches!(
            &self.0.state.read().kind,
            NodeKind::Group(GroupData {
                role: GroupRole::Shared,
                ..
            })
        )
    }

    /// The children of a group (empty for a leaf), without a capability check.
    pub fn children_unchecked(&self) -> Vec<Node> {
        match &self.0.state.read().kind {
            NodeKind::Group(g) => g.children.clone(),
            _ => Vec::new(),
        }
    }
}

pub(crate) fn check_cap_state(s: &NodeState, class: &str, bit: u32, method: &str) -> Result<()> {
    if (s.live || s.compiled) && s.caps & (1 << bit) == 0 {
        return Err(J3dError::CapabilityNotSet(format!(
            "{class}.{method}: capability bit {bit} is not set on this live or compiled node"
        )));
    }
    Ok(())
}

/// What happens to a node component when a node that uses it changes state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Mark {
    /// One more live user.
    Live,
    /// One live user fewer.
    NotLive,
    /// Under a compiled branch.
    Compiled,
    /// Every capability bit set (see [`crate::inspect`]).
    Unlock,
}

impl Mark {
    pub(crate) fn apply<T>(self, c: &crate::component::Component<T>) {
        match self {
            Mark::Live => c.adjust_live(1, true),
            Mark::NotLive => c.adjust_live(1, false),
            Mark::Compiled => c.set_compiled(),
            Mark::Unlock => c.unlock(),
        }
    }
}

pub(crate) fn mark_shape_components(sh: &ShapeData, mark: Mark) {
    if let Some(a) = &sh.appearance {
        a.mark(mark);
    }
    for g in &sh.geometries {
        mark.apply(&g.0);
    }
}

/// The node components a light uses (its ShadowAttributes) follow the light's state.
pub(crate) fn mark_light_components(l: &crate::lights::LightData, mark: Mark) {
    if let Some(s) = &l.values.shadow {
        mark.apply(&s.0);
    }
}

/// Declares a typed node handle: a newtype over [`Node`] that derefs to it.
macro_rules! node_handle {
    ($(#[$m:meta])* $name:ident) => {
        $(#[$m])*
        #[derive(Clone, Debug)]
        pub struct $name(pub(crate) $crate::node::Node);
        impl std::ops::Deref for $name {
            type Target = $crate::node::Node;
            fn deref(&self) -> &$crate::node::Node {
                &self.0
            }
        }
        impl AsRef<$crate::node::Node> for $name {
            fn as_ref(&self) -> &$crate::node::Node {
                &self.0
            }
        }
        impl From<$name> for $crate::node::Node {
            fn from(h: $name) -> $crate::node::Node {
                h.0
            }
        }
        impl From<&$name> for $crate::node::Node {
            fn from(h: &$name) -> $crate::node::Node {
                h.0.clone()
            }
        }
    };
}
pub(crate) use node_handle;
