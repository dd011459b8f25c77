//! The one walk of a scene graph. Everything that goes over a live graph goes through
//! [`walk`]: the renderer's snapshot, the behaviour scheduler, picking, collision detection,
//! capability unlocking and the viewer's inspector. So a TransformGroup composes its
//! transform, a Switch chooses its children, a Link leads into its SharedGroup, and a graph
//! too deep or with a cycle is cut, in exactly one place.
//!
//! * **Transforms**: below a TransformGroup the local-to-vworld transform is the one above it
//!   times the group's own.
//! * **Switches**: [`Children::Shown`] enters only the children a Switch chooses (what is
//!   drawn, picked and collided with); [`Children::All`] enters every child (behaviours,
//!   capability unlocking, inspectors).
//! * **Links**: a Link is followed into its SharedGroup, which then appears on the path
//!   below the Link. A Link whose SharedGroup is already on the path would loop for ever
//!   (Java 3D's SceneGraphCycleException): it is not followed, and the walk reports it.
//! * **Depth**: a node more than [`MAX_DEPTH`] levels below the root is not visited, and
//!   the walk reports it. The walk keeps its own stack, so a deep graph never overflows the
//!   thread's stack.
//! * **Instances**: a SharedGroup is visited once per path to it, so a chain of SharedGroups
//!   each linked twice doubles at every level; a walk stops after [`MAX_VISITS`] visits and
//!   reports it (the renderer's snapshot stops much earlier, at its frame budget:
//!   [`crate::Budget::frame_instances`]).

use crate::groups::{NodeRef, Switch};
use crate::node::Node;
use crate::transform3d::Transform3D;

/// How many levels below its root a walk goes: a node deeper than this is not visited.
/// Real scene graphs are a few dozen levels deep; this limit is only there to stop a graph
/// that was built wrong (a chain thousands of groups long) with a message instead of
/// endless work.
pub const MAX_DEPTH: usize = 4096;

/// How many nodes one walk visits at most (about 4 million, a few seconds of walking): a
/// graph with more paths through its Links than that is cut there, with a report, instead
/// of being walked for hours.
pub const MAX_VISITS: usize = 1 << 22;

/// Which children of a Switch a walk enters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Children {
    /// The children the Switch chooses: the graph as it is drawn.
    Shown,
    /// Every child, whatever the Switch chooses: the graph as it is built.
    All,
}

/// What a walk could not enter.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct WalkReport {
    /// Nodes not visited because they lie more than [`MAX_DEPTH`] levels down.
    pub too_deep: usize,
    /// Links not followed because their SharedGroup is one of their own ancestors.
    pub cycles: usize,
    /// The walk stopped after [`MAX_VISITS`] visits.
    pub too_many: bool,
}

impl WalkReport {
    /// Adds the counts of another walk.
    pub fn add(&mut self, other: WalkReport) {
        self.too_deep += other.too_deep;
        self.cycles += other.cycles;
        self.too_many |= other.too_many;
    }

    /// One sentence for each kind of cut, for a user (empty when nothing was cut).
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.too_deep > 0 {
            out.push(format!(
                "the scene graph is deeper than {MAX_DEPTH} levels: {} node(s) below that depth are left out",
                self.too_deep
            ));
        }
        if self.cycles > 0 {
            out.push(format!(
                "{} Link(s) point at a SharedGroup above themselves (SceneGraphCycleException): not followed",
                self.cycles
            ));
        }
        if self.too_many {
            out.push(format!(
                "the scene graph has more than {MAX_VISITS} node instances (SharedGroups reached through many Links): the walk stops there"
            ));
        }
        out
    }
}

/// One node as the walk meets it.
pub struct Visit<'a> {
    /// The nodes from the walk's root down to this one (this one last). A SharedGroup
    /// reached through a Link follows the Link.
    pub path: &'a [Node],
    /// The node's local-to-vworld transform.
    pub local_to_vworld: &'a Transform3D,
}

impl Visit<'_> {
    /// The node visited.
    pub fn node(&self) -> &Node {
        self.path.last().expect("a visit has at least its own node")
    }
}

/// The nodes directly below `node` that a walk enters: a group's children (a Switch's
/// chosen ones for [`Children::Shown`]), a Link's SharedGroup, nothing for a leaf.
pub fn children_of(node: &Node, children: Children) -> Vec<Node> {
    match node.as_ref_kind() {
        NodeRef::Switch(sw) if children == Children::Shown => {
            let which = sw.get_which_child();
            node.children_unchecked()
                .into_iter()
                .enumerate()
                .filter(|(i, _)| which == Switch::CHILD_ALL || which == *i as i32)
                .map(|(_, c)| c)
                .collect()
        }
        NodeRef::Link(link) => link
            .get_shared_group()
            .map(|sg| vec![sg.as_ref().clone()])
            .unwrap_or_default(),
        _ => node.children_unchecked(),
    }
}

/// Visits `root` and the nodes below it in graph order (a node before its children, the
/// children in order), with the transform above `root` being `top`. `visit` returns
/// whether to go below the node it was given. Returns what had to be left out.
pub fn walk(
    root: &Node,
    top: &Transform3D,
    children: Children,
    visit: &mut dyn FnMut(&Visit) -> bool,
) -> WalkReport {
    walk_limited(root, top, children, (MAX_DEPTH, MAX_VISITS), visit)
}

/// [`walk`] without its limits of depth and visits: the graph's own bookkeeping (marking a
/// branch graph live, compiled) must reach every node, however deep or many (it enters a
/// SharedGroup once, so its visits are bounded by the graph's size).
pub(crate) fn walk_unlimited(
    root: &Node,
    children: Children,
    visit: &mut dyn FnMut(&Visit) -> bool,
) -> WalkReport {
    walk_limited(
        root,
        &Transform3D::new(),
        children,
        (usize::MAX, usize::MAX),
        visit,
    )
}

/// [`walk`] with the limits (depth, visits).
fn walk_limited(
    root: &Node,
    top: &Transform3D,
    children: Children,
    (max_depth, max_visits): (usize, usize),
    visit: &mut dyn FnMut(&Visit) -> bool,
) -> WalkReport {
    let mut report = WalkReport::default();
    let mut visits = 0usize;
    // (node, its local-to-vworld transform, its depth below the root)
    let mut stack = vec![(root.clone(), *top, 0usize)];
    let mut path: Vec<Node> = Vec::new();
    while let Some((node, m, depth)) = stack.pop() {
        path.truncate(depth);
        if depth > max_depth {
            report.too_deep += 1;
            continue;
        }
        if visits == max_visits {
            report.too_many = true;
            break;
        }
        visits += 1;
        path.push(node.clone());
        if !visit(&Visit {
            path: &path,
            local_to_vworld: &m,
        }) {
            continue;
        }
        let below = match node.as_ref_kind() {
            NodeRef::TransformGroup(tg) => m * tg.transform_unchecked(),
            _ => m,
        };
        let mut next = children_of(&node, children);
        if let NodeRef::Link(_) = node.as_ref_kind() {
            let cycle = next
                .first()
                .is_some_and(|sg| path.iter().any(|n| n.object_id() == sg.object_id()));
            if cycle {
                report.cycles += 1;
                next.clear();
            }
        }
        // Pushed last to first, so that the first child is visited first.
        stack.extend(next.into_iter().rev().map(|c| (c, below, depth + 1)));
    }
    report
}

/// [`walk`] over several roots (a Locale's branch graphs), each from the identity.
pub fn walk_roots(
    roots: &[Node],
    children: Children,
    visit: &mut dyn FnMut(&Visit) -> bool,
) -> WalkReport {
    let mut report = WalkReport::default();
    for r in roots {
        report.add(walk(r, &Transform3D::new(), children, visit));
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::groups::{BranchGroup, Group, GroupNode, Link, SharedGroup, TransformGroup};

    fn names(root: &Node, children: Children) -> Vec<String> {
        let mut out = Vec::new();
        walk(root, &Transform3D::new(), children, &mut |v| {
            out.push(format!("{}@{}", v.node().class_name(), v.path.len()));
            true
        });
        out
    }

    #[test]
    fn graph_order_with_switches_and_links() {
        let bg = BranchGroup::new();
        let sw = Switch::new();
        sw.add_child(&Group::new()).unwrap();
        sw.add_child(&TransformGroup::new()).unwrap();
        sw.set_which_child(1).unwrap();
        let sg = SharedGroup::new();
        sg.add_child(&Group::new()).unwrap();
        bg.add_child(&sw).unwrap();
        bg.add_child(&Link::new(&sg)).unwrap();
        let root = bg.as_ref().clone();
        assert_eq!(
            names(&root, Children::Shown),
            [
                "BranchGroup@1",
                "Switch@2",
                "TransformGroup@3",
                "Link@2",
                "SharedGroup@3",
                "Group@4"
            ]
        );
        assert_eq!(
            names(&root, Children::All),
            [
                "BranchGroup@1",
                "Switch@2",
                "Group@3",
                "TransformGroup@3",
                "Link@2",
                "SharedGroup@3",
                "Group@4"
            ]
        );
    }

    #[test]
    fn transforms_compose_down_the_path() {
        let mut t = Transform3D::new();
        t.set_translation(glam::DVec3::new(1.0, 0.0, 0.0));
        let outer = TransformGroup::with_transform(&t).unwrap();
        let inner = TransformGroup::with_transform(&t).unwrap();
        let leaf = Group::new();
        inner.add_child(&leaf).unwrap();
        outer.add_child(&inner).unwrap();
        let mut seen = Vec::new();
        walk(
            outer.as_ref(),
            &Transform3D::new(),
            Children::All,
            &mut |v| {
                seen.push(v.local_to_vworld.transform_point(glam::DVec3::ZERO).x);
                true
            },
        );
        // The outer group's own transform applies below it, not to itself.
        assert_eq!(seen, [0.0, 1.0, 2.0]);
    }

    #[test]
    fn a_chain_deeper_than_the_limit_is_cut_and_reported() {
        // Built top-down, as a program would; the walk's own stack copes with any depth.
        let root = Group::new();
        let mut last = root.clone();
        for _ in 0..MAX_DEPTH + 10 {
            let g = Group::new();
            last.add_child(&g).unwrap();
            last = g;
        }
        let mut visited = 0;
        let report = walk(
            root.as_ref(),
            &Transform3D::new(),
            Children::All,
            &mut |_| {
                visited += 1;
                true
            },
        );
        assert_eq!(visited, MAX_DEPTH + 1);
        assert_eq!(report.too_deep, 1);
        assert_eq!(report.warnings().len(), 1);
    }

    #[test]
    fn a_walk_stops_after_max_visits() {
        // 24 SharedGroups, each linked twice from the one above: 2^24 paths to the last.
        let mut next = SharedGroup::new();
        for _ in 0..24 {
            let sg = SharedGroup::new();
            sg.add_child(&Link::new(&next)).unwrap();
            sg.add_child(&Link::new(&next)).unwrap();
            next = sg;
        }
        let root = BranchGroup::new();
        root.add_child(&Link::new(&next)).unwrap();
        let mut visited = 0;
        let report = walk(
            root.as_ref(),
            &Transform3D::new(),
            Children::All,
            &mut |_| {
                visited += 1;
                true
            },
        );
        assert_eq!(visited, MAX_VISITS);
        assert!(report.too_many);
        assert!(report.warnings()[0].contains("more than 4194304 node instances"));
    }

    #[test]
    fn returning_false_skips_the_subtree() {
        let bg = BranchGroup::new();
        let g = Group::new();
        g.add_child(&Group::new()).unwrap();
        bg.add_child(&g).unwrap();
        let mut n = 0;
        walk(bg.as_ref(), &Transform3D::new(), Children::All, &mut |v| {
            n += 1;
            v.path.len() < 2
        });
        assert_eq!(n, 2);
    }
}
