//! Group nodes: Group, BranchGroup, TransformGroup, Switch, SharedGroup and Link.
//!
//! The child operations live on the [`GroupNode`] trait, which every group type implements,
//! so `tg.add_child(&shape)?` reads as it does in Java.

use crate::error::{J3dError, Result};
use crate::node::{GroupData, GroupRole, Node, NodeKind, caps, check_cap_state, node_handle};
use crate::transform3d::Transform3D;
use std::sync::Arc;

const GROUP_READ_CAPS: u64 = (1 << caps::ALLOW_CHILDREN_READ) | (1 << 15);

fn group_data<R>(node: &Node, f: impl FnOnce(&GroupData) -> R) -> R {
    match &node.0.state.read().kind {
        NodeKind::Group(g) => f(g),
        _ => unreachable!("a group handle always holds a group"),
    }
}

/// The child operations of `javax.media.j3d.Group`, shared by every group node.
pub trait GroupNode: AsRef<Node> {
    /// `addChild(Node)`.
    fn add_child(&self, child: &impl AsRef<Node>) -> Result<()> {
        insert_child_at(self.as_ref(), child.as_ref(), None, "addChild")
    }

    /// `insertChild(Node, int index)`.
    fn insert_child(&self, child: &impl AsRef<Node>, index: usize) -> Result<()> {
        insert_child_at(self.as_ref(), child.as_ref(), Some(index), "insertChild")
    }

    /// `setChild(Node, int index)`: replaces the child at `index`. On a live or compiled
    /// group both the old and the new child must be BranchGroups (the old one with
    /// ALLOW_DETACH) and the group needs ALLOW_CHILDREN_WRITE. A refusal changes nothing.
    fn set_child(&self, child: &impl AsRef<Node>, index: usize) -> Result<()> {
        let (group, child) = (self.as_ref(), child.as_ref());
        check_new_child(group, child, "setChild")?;
        if (group.is_live() || group.is_compiled()) && !child.is_branch_group() {
            return Err(J3dError::RestrictedAccess(
                "setChild: only a BranchGroup may be added to a live or compiled group".into(),
            ));
        }
        remove_child_at(group, index)?;
        insert_child_at(group, child, Some(index), "setChild")
    }

    /// `moveTo(BranchGroup)`: detaches `branch` from where it is and adds it as this
    /// group's last child (a live group needs ALLOW_CHILDREN_EXTEND, the branch
    /// ALLOW_DETACH if it is live). A refusal changes nothing.
    fn move_to(&self, branch: &BranchGroup) -> Result<()> {
        let (group, node) = (self.as_ref(), branch.as_ref());
        if group.is_descendant_of(node) {
            return Err(J3dError::SceneGraphCycle(
                "moveTo: the branch is this group or one of its ancestors".into(),
            ));
        }
        group.check_cap(caps::ALLOW_CHILDREN_EXTEND, "moveTo")?;
        branch.detach()?;
        insert_child_at(group, node, None, "moveTo")
    }

    /// `removeChild(int index)`.
    fn remove_child(&self, index: usize) -> Result<()> {
        remove_child_at(self.as_ref(), index)
    }

    /// `removeChild(Node)`: removes the child if it is one of this group's children.
    fn remove_child_node(&self, child: &impl AsRef<Node>) -> Result<()> {
        match self.index_of_child(child)? {
            Some(i) => self.remove_child(i),
            None => Ok(()),
        }
    }

    /// `removeAllChildren()`: on a live or compiled group every child is checked first (a
    /// BranchGroup with ALLOW_DETACH), so a refusal leaves all children in place.
    fn remove_all_children(&self) -> Result<()> {
        let n = self.as_ref();
        let children = n.children_unchecked();
        if n.is_live() || n.is_compiled() {
            n.check_cap(caps::ALLOW_CHILDREN_WRITE, "removeAllChildren")?;
            for child in &children {
                if !child.is_branch_group() {
                    return Err(J3dError::RestrictedAccess(
                        "removeAllChildren: only BranchGroups may be removed from a live or compiled group"
                            .into(),
                    ));
                }
                child.check_cap(caps::ALLOW_DETACH, "removeAllChildren")?;
            }
        }
        for index in (0..children.len()).rev() {
            remove_child_at(n, index)?;
        }
        Ok(())
    }

    /// `getChild(int index)`.
    fn get_child(&self, index: usize) -> Result<Node> {
        let n = self.as_ref();
        n.check_cap(caps::ALLOW_CHILDREN_READ, "getChild")?;
        group_data(n, |g| g.children.get(index).cloned()).ok_or_else(|| {
            J3dError::IndexOutOfBounds(format!(
                "getChild({index}) on a group with {} children",
                n.children_unchecked().len()
            ))
        })
    }

    /// `numChildren()`.
    fn num_children(&self) -> Result<usize> {
        let n = self.as_ref();
        n.check_cap(caps::ALLOW_CHILDREN_READ, "numChildren")?;
        Ok(group_data(n, |g| g.children.len()))
    }

    /// `indexOfChild(Node)`.
    fn index_of_child(&self, child: &impl AsRef<Node>) -> Result<Option<usize>> {
        let n = self.as_ref();
        n.check_cap(caps::ALLOW_CHILDREN_READ, "indexOfChild")?;
        Ok(group_data(n, |g| {
            g.children.iter().position(|c| c.ptr_eq(child.as_ref()))
        }))
    }

    /// `getAllChildren()`.
    fn get_all_children(&self) -> Result<Vec<Node>> {
        let n = self.as_ref();
        n.check_cap(caps::ALLOW_CHILDREN_READ, "getAllChildren")?;
        Ok(n.children_unchecked())
    }
}

fn insert_child_at(group: &Node, child: &Node, index: Option<usize>, method: &str) -> Result<()> {
    check_new_child(group, child, method)?;
    let child_is_bg = child.is_branch_group();
    let live = {
        let mut g = group.0.state.write();
        if g.live || g.compiled {
            if !child_is_bg {
                return Err(J3dError::RestrictedAccess(format!(
                    "{method}: only a BranchGroup may be added to a live or compiled group"
                )));
            }
            // addChild extends the list; insertChild rewrites it (JAVA3D-REFERENCE.md §1.2).
            let cap = if index.is_some() {
                caps::ALLOW_CHILDREN_WRITE
            } else {
                caps::ALLOW_CHILDREN_EXTEND
            };
            check_cap_state(&g, group.0.class, cap, method)?;
        }
        let live = g.live;
        let NodeKind::Group(data) = &mut g.kind else {
            unreachable!("a group handle always holds a group")
        };
        let at = index.unwrap_or(data.children.len());
        if at > data.children.len() {
            return Err(J3dError::IndexOutOfBounds(format!(
                "{method}: index {at} > {} children",
                data.children.len()
            )));
        }
        data.children.insert(at, child.clone());
        live
    };
    child.0.state.write().parent = Some(Arc::downgrade(&group.0));
    if live {
        child.set_live_recursive(true);
    }
    Ok(())
}

/// What `child` itself must satisfy to be added to `group`: no parent, not a SharedGroup,
/// not an ancestor. (The group's own rules are checked under its lock.)
fn check_new_child(group: &Node, child: &Node, method: &str) -> Result<()> {
    // Read the child's state, then let go of it: formatting `child` below locks it again.
    let (has_parent, shared) = {
        let c = child.0.state.read();
        (
            c.parent.is_some() || c.locale != 0,
            matches!(
                c.kind,
                NodeKind::Group(GroupData {
                    role: GroupRole::Shared,
                    ..
                })
            ),
        )
    };
    if has_parent {
        return Err(J3dError::MultipleParent(format!(
            "{method}: child {child:?} already has a parent"
        )));
    }
    if shared {
        return Err(J3dError::IllegalArgument(format!(
            "{method}: a SharedGroup cannot be a child; reach it through a Link"
        )));
    }
    if group.is_descendant_of(child) {
        return Err(J3dError::SceneGraphCycle(format!(
            "{method}: {child:?} is the group itself or one of its ancestors"
        )));
    }
    Ok(())
}

fn remove_child_at(group: &Node, index: usize) -> Result<()> {
    let (child, was_live) = {
        let mut g = group.0.state.write();
        let was_live = g.live;
        let live = g.live || g.compiled;
        if live {
            check_cap_state(&g, group.0.class, caps::ALLOW_CHILDREN_WRITE, "removeChild")?;
        }
        let NodeKind::Group(data) = &mut g.kind else {
            unreachable!("a group handle always holds a group")
        };
        let Some(child) = data.children.get(index).cloned() else {
            return Err(J3dError::IndexOutOfBounds(format!(
                "removeChild({index}) on a group with {} children",
                data.children.len()
            )));
        };
        if live {
            if !child.is_branch_group() {
                return Err(J3dError::RestrictedAccess(
                    "removeChild: only a BranchGroup may be removed from a live or compiled group"
                        .into(),
                ));
            }
            child.check_cap(caps::ALLOW_DETACH, "removeChild")?;
        }
        data.children.remove(index);
        (child, was_live)
    };
    child.0.state.write().parent = None;
    // Only a child that was live has live users to take back from its components.
    if was_live {
        child.set_live_recursive(false);
    }
    Ok(())
}

node_handle!(
    /// `javax.media.j3d.Group`: a plain grouping node.
    Group
);
impl GroupNode for Group {}

impl Default for Group {
    fn default() -> Self {
        Self::new()
    }
}

impl Group {
    /// `new Group()`.
    pub fn new() -> Self {
        Group(Node::create(
            "Group",
            NodeKind::Group(GroupData {
                children: Vec::new(),
                role: GroupRole::Plain,
            }),
            GROUP_READ_CAPS,
        ))
    }

    /// A group node of another Java class name (used for utility classes that are Groups,
    /// such as `com.sun.j3d.utils.geometry.Primitive`).
    pub fn with_class_name(class: &'static str) -> Self {
        Group(Node::create(
            class,
            NodeKind::Group(GroupData {
                children: Vec::new(),
                role: GroupRole::Plain,
            }),
            GROUP_READ_CAPS,
        ))
    }
}

node_handle!(
    /// `javax.media.j3d.BranchGroup`: the unit that is attached to and detached from a live graph.
    BranchGroup
);
impl GroupNode for BranchGroup {}

impl Default for BranchGroup {
    fn default() -> Self {
        Self::new()
    }
}

impl BranchGroup {
    /// `ALLOW_DETACH`.
    pub const ALLOW_DETACH: u32 = caps::ALLOW_DETACH;
    /// `ALLOW_CHILDREN_READ`.
    pub const ALLOW_CHILDREN_READ: u32 = caps::ALLOW_CHILDREN_READ;
    /// `ALLOW_CHILDREN_WRITE`.
    pub const ALLOW_CHILDREN_WRITE: u32 = caps::ALLOW_CHILDREN_WRITE;
    /// `ALLOW_CHILDREN_EXTEND`.
    pub const ALLOW_CHILDREN_EXTEND: u32 = caps::ALLOW_CHILDREN_EXTEND;

    /// `new BranchGroup()`.
    pub fn new() -> Self {
        BranchGroup(Node::create(
            "BranchGroup",
            NodeKind::Group(GroupData {
                children: Vec::new(),
                role: GroupRole::Branch,
            }),
            GROUP_READ_CAPS,
        ))
    }

    /// `compile()`: freezes the capability bits of the subgraph. RestrictedAccess if live;
    /// a second call does nothing.
    pub fn compile(&self) -> Result<()> {
        if self.is_live() {
            return Err(J3dError::RestrictedAccess(
                "Cannot compile a live BranchGroup".into(),
            ));
        }
        self.0.set_compiled_recursive();
        Ok(())
    }

    /// `detach()`: removes this BranchGroup from its parent group or its Locale.
    pub fn detach(&self) -> Result<()> {
        let (live, in_locale) = {
            let s = self.0.0.state.read();
            (s.live || s.compiled, s.locale != 0)
        };
        if live {
            self.0.check_cap(caps::ALLOW_DETACH, "detach")?;
        }
        if in_locale {
            self.0.0.state.write().locale = 0;
            self.0.set_live_recursive(false);
            return Ok(());
        }
        if let Some(parent) = self.0.parent() {
            let idx = group_data(&parent, |g| {
                g.children.iter().position(|c| c.ptr_eq(&self.0))
            });
            if let Some(i) = idx {
                // Checked on a live or compiled parent (check_cap knows which).
                parent.check_cap(caps::ALLOW_CHILDREN_WRITE, "detach")?;
                if let NodeKind::Group(data) = &mut parent.0.state.write().kind {
                    data.children.remove(i);
                }
                self.0.0.state.write().parent = None;
                if parent.is_live() {
                    self.0.set_live_recursive(false);
                }
            }
        }
        Ok(())
    }
}

node_handle!(
    /// `javax.media.j3d.TransformGroup`: moves its children by a Transform3D.
    TransformGroup
);
impl GroupNode for TransformGroup {}

impl Default for TransformGroup {
    fn default() -> Self {
        Self::new()
    }
}

impl TransformGroup {
    /// `ALLOW_TRANSFORM_READ` (on by default).
    pub const ALLOW_TRANSFORM_READ: u32 = 17;
    /// `ALLOW_TRANSFORM_WRITE`: needed to animate or drive a live TransformGroup.
    pub const ALLOW_TRANSFORM_WRITE: u32 = 18;
    /// `ALLOW_CHILDREN_EXTEND`.
    pub const ALLOW_CHILDREN_EXTEND: u32 = caps::ALLOW_CHILDREN_EXTEND;

    /// `new TransformGroup()`: the identity transform.
    pub fn new() -> Self {
        Self::from_transform_unchecked(Transform3D::new())
    }

    fn from_transform_unchecked(t: Transform3D) -> Self {
        TransformGroup(Node::create(
            "TransformGroup",
            NodeKind::Group(GroupData {
                children: Vec::new(),
                role: GroupRole::Transform(t),
            }),
            GROUP_READ_CAPS | (1 << Self::ALLOW_TRANSFORM_READ),
        ))
    }

    /// `new TransformGroup(Transform3D t)`: BadTransform for a non-affine or non-finite `t`.
    pub fn with_transform(t: &Transform3D) -> Result<Self> {
        t.validate_for_transform_group()?;
        Ok(Self::from_transform_unchecked(*t))
    }

    /// `setTransform(Transform3D t)`: copies `t`. Needs ALLOW_TRANSFORM_WRITE when live.
    pub fn set_transform(&self, t: &Transform3D) -> Result<()> {
        t.validate_for_transform_group()?;
        let mut s = self.0.0.state.write();
        check_cap_state(
            &s,
            "TransformGroup",
            Self::ALLOW_TRANSFORM_WRITE,
            "setTransform",
        )?;
        if let NodeKind::Group(GroupData {
            role: GroupRole::Transform(m),
            ..
        }) = &mut s.kind
        {
            *m = *t;
        }
        Ok(())
    }

    /// `getTransform(Transform3D t)`: a copy of the transform.
    pub fn get_transform(&self) -> Result<Transform3D> {
        self.0
            .check_cap(Self::ALLOW_TRANSFORM_READ, "getTransform")?;
        Ok(self.transform_unchecked())
    }

    /// The transform without a capability check (for renderers).
    pub fn transform_unchecked(&self) -> Transform3D {
        match &self.0.0.state.read().kind {
            NodeKind::Group(GroupData {
                role: GroupRole::Transform(t),
                ..
            }) => *t,
            _ => Transform3D::new(),
        }
    }
}

node_handle!(
    /// `javax.media.j3d.Switch`: shows none, all, or one of its children.
    Switch
);
impl GroupNode for Switch {}

impl Default for Switch {
    fn default() -> Self {
        Self::new()
    }
}

impl Switch {
    /// `CHILD_NONE`.
    pub const CHILD_NONE: i32 = -1;
    /// `CHILD_ALL`.
    pub const CHILD_ALL: i32 = -2;
    /// `ALLOW_SWITCH_READ`.
    pub const ALLOW_SWITCH_READ: u32 = 17;
    /// `ALLOW_SWITCH_WRITE`.
    pub const ALLOW_SWITCH_WRITE: u32 = 18;

    /// `new Switch()`: CHILD_NONE.
    pub fn new() -> Self {
        Self::with_which_child(Self::CHILD_NONE)
    }

    /// `new Switch(int whichChild)`.
    pub fn with_which_child(which: i32) -> Self {
        Switch(Node::create(
            "Switch",
            NodeKind::Group(GroupData {
                children: Vec::new(),
                role: GroupRole::Switch(which),
            }),
            GROUP_READ_CAPS | (1 << Self::ALLOW_SWITCH_READ),
        ))
    }

    /// `setWhichChild(int)`: an index, CHILD_NONE or CHILD_ALL.
    pub fn set_which_child(&self, which: i32) -> Result<()> {
        if which < Self::CHILD_ALL {
            return Err(J3dError::IllegalArgument(format!(
                "Switch.setWhichChild({which}): not an index, CHILD_NONE or CHILD_ALL"
            )));
        }
        let mut s = self.0.0.state.write();
        check_cap_state(&s, "Switch", Self::ALLOW_SWITCH_WRITE, "setWhichChild")?;
        if let NodeKind::Group(GroupData {
            role: GroupRole::Switch(w),
            ..
        }) = &mut s.kind
        {
            *w = which;
        }
        Ok(())
    }

    /// `getWhichChild()`.
    pub fn get_which_child(&self) -> i32 {
        match &self.0.0.state.read().kind {
            NodeKind::Group(GroupData {
                role: GroupRole::Switch(w),
                ..
            }) => *w,
            _ => Self::CHILD_NONE,
        }
    }
}

node_handle!(
    /// `javax.media.j3d.SharedGroup`: a subgraph drawn wherever a [`Link`] points at it.
    SharedGroup
);
impl GroupNode for SharedGroup {}

impl Default for SharedGroup {
    fn default() -> Self {
        Self::new()
    }
}

impl SharedGroup {
    /// `new SharedGroup()`.
    pub fn new() -> Self {
        SharedGroup(Node::create(
            "SharedGroup",
            NodeKind::Group(GroupData {
                children: Vec::new(),
                role: GroupRole::Shared,
            }),
            GROUP_READ_CAPS,
        ))
    }

    /// `compile()`.
    pub fn compile(&self) -> Result<()> {
        self.0.set_compiled_recursive();
        Ok(())
    }
}

node_handle!(
    /// `javax.media.j3d.Link`: a leaf that instances a [`SharedGroup`].
    Link
);

impl Link {
    /// `new Link(SharedGroup)`. SceneGraphCycle if the shared group is an ancestor of the
    /// place where the link is later added (checked when drawing).
    pub fn new(shared: &SharedGroup) -> Self {
        Link(Node::create(
            "Link",
            NodeKind::Link(Some(shared.0.clone())),
            0,
        ))
    }

    /// `getSharedGroup()`.
    pub fn get_shared_group(&self) -> Option<SharedGroup> {
        match &self.0.0.state.read().kind {
            NodeKind::Link(sg) => sg.clone().map(SharedGroup),
            _ => None,
        }
    }
}

/// What a node is, for code that walks a graph (renderers, inspectors).
#[derive(Clone, Debug)]
pub enum NodeRef {
    /// A Group, BranchGroup or SharedGroup (plain grouping).
    Group(Node),
    /// A TransformGroup.
    TransformGroup(TransformGroup),
    /// A Switch.
    Switch(Switch),
    /// A Link to a shared group.
    Link(Link),
    /// A Shape3D.
    Shape3D(crate::shape::Shape3D),
    /// Any light.
    Light(crate::lights::Light),
    /// A Background.
    Background(crate::background::Background),
    /// A BoundingLeaf.
    BoundingLeaf(crate::background::BoundingLeaf),
    /// A Behavior (interpolators).
    Behavior(crate::behavior::Behavior),
    /// A ViewPlatform.
    ViewPlatform(Node),
    /// A LinearFog or ExponentialFog.
    Fog(crate::fog::Fog),
    /// A BackgroundSound or PointSound.
    Sound(crate::sound::Sound),
}

impl Node {
    /// What this node is, as a typed handle.
    pub fn as_ref_kind(&self) -> NodeRef {
        let s = self.0.state.read();
        let n = self.clone();
        match &s.kind {
            NodeKind::Group(g) => match g.role {
                GroupRole::Transform(_) => NodeRef::TransformGroup(TransformGroup(n)),
                GroupRole::Switch(_) => NodeRef::Switch(Switch(n)),
                _ => NodeRef::Group(n),
            },
            NodeKind::Link(_) => NodeRef::Link(Link(n)),
            NodeKind::Shape(_) => NodeRef::Shape3D(crate::shape::Shape3D(n)),
            NodeKind::Light(_) => NodeRef::Light(crate::lights::Light(n)),
            NodeKind::Background(_) => NodeRef::Background(crate::background::Background(n)),
            NodeKind::BoundingLeaf(_) => NodeRef::BoundingLeaf(crate::background::BoundingLeaf(n)),
            NodeKind::Behavior(_) => NodeRef::Behavior(crate::behavior::Behavior(n)),
            NodeKind::ViewPlatform => NodeRef::ViewPlatform(n),
            NodeKind::Fog(_) => NodeRef::Fog(crate::fog::Fog(n)),
            NodeKind::Sound(_) => NodeRef::Sound(crate::sound::Sound(n)),
        }
    }
}
