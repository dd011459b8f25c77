//! Resource limits (docs/limits.md): deep graphs go live and are cut with a warning, a
//! graph that expands exponentially through its Links is stopped by the frame budget, and
//! a frame of too many vertices is refused, each before anything big is allocated.
//!
//! Each case runs on a thread of its own (2 MB of stack, so a recursion over a deep graph
//! would overflow it) with a time limit.

use crate::common::universe;
use crate::common::within;
use j3d::core::*;
use j3d::render::{RenderError, RenderOptions, Renderer, Snapshot};
use j3d::utils::geometry::{Primitive, Sphere};

fn triangle() -> Shape3D {
    let g = TriangleArray::new(3, GeometryArray::COORDINATES).unwrap();
    g.set_coordinates(
        0,
        &[
            Point3f::new(-0.5, -0.5, 0.0),
            Point3f::new(0.5, -0.5, 0.0),
            Point3f::new(0.0, 0.5, 0.0),
        ],
    )
    .unwrap();
    Shape3D::new(Some(g), None)
}

/// A chain of `depth` Groups under a BranchGroup, built from the leaf up, with `leaf` at
/// the bottom.
fn chain_bottom_up(depth: usize, leaf: &Shape3D) -> BranchGroup {
    let mut below = Group::new();
    below.add_child(leaf).unwrap();
    for _ in 1..depth {
        let g = Group::new();
        g.add_child(&below).unwrap();
        below = g;
    }
    let root = BranchGroup::new();
    root.add_child(&below).unwrap();
    root
}

#[test]
fn a_100_000_deep_chain_built_bottom_up_goes_live_and_is_dropped() {
    // Marking it live recursed once per level: a stack overflow; dropping it did too.
    within(60, "100 000 levels, bottom-up", || {
        let leaf = triangle();
        let root = chain_bottom_up(100_000, &leaf);
        let u = universe(&root);
        assert!(leaf.is_live(), "the deepest node is live");
        // Detached and dropped: the whole chain goes, without overflowing the stack.
        drop(u);
        drop(root);
    });
}

#[test]
fn a_100_000_deep_chain_built_top_down_takes_linear_time() {
    // Each addChild climbed to the root to look for a cycle: quadratic, over 60 s.
    within(60, "100 000 levels, top-down", || {
        let top = Group::new();
        let mut last = top.clone();
        for _ in 1..100_000 {
            let g = Group::new();
            last.add_child(&g).unwrap();
            last = g;
        }
        let leaf = triangle();
        last.add_child(&leaf).unwrap();
        // The cycle check still sees the top from the bottom.
        assert!(matches!(
            last.add_child(&top),
            Err(J3dError::SceneGraphCycle(_))
        ));
        let root = BranchGroup::new();
        root.add_child(&top).unwrap();
        let _u = universe(&root);
        assert!(leaf.is_live());
    });
}

#[test]
fn a_shape_below_the_depth_limit_is_reported_in_the_frame() {
    within(60, "10 000 levels, rendered", || {
        let root = chain_bottom_up(10_000, &triangle());
        let u = universe(&root);
        let mut r = Renderer::default();
        let frame = r
            .render(u.get_locale(), u.get_viewer().get_view(), 32, 32, 0.0)
            .unwrap();
        assert_eq!(
            frame.warnings,
            ["the scene graph is deeper than 4096 levels: 1 node(s) below that depth are left out"]
        );
        assert_eq!(frame.stats.triangles_submitted, 0);
    });
}

/// SharedGroups `levels` deep, each with two Links to the next, the last holding one
/// triangle: 2^levels instances of it.
fn doubling_chain(levels: usize) -> BranchGroup {
    let mut next = SharedGroup::new();
    next.add_child(&triangle()).unwrap();
    for _ in 1..levels {
        let sg = SharedGroup::new();
        sg.add_child(&Link::new(&next)).unwrap();
        sg.add_child(&Link::new(&next)).unwrap();
        next = sg;
    }
    let root = BranchGroup::new();
    root.add_child(&Link::new(&next)).unwrap();
    root.add_child(&Link::new(&next)).unwrap();
    root
}

#[test]
fn an_exponential_graph_is_stopped_by_the_frame_budget() {
    // 2^24 instances of one triangle: it grew to 20 GB at 20 levels before it was killed.
    within(60, "24 doubling levels", || {
        let root = doubling_chain(24);
        let u = universe(&root);
        let budget = Budget {
            frame_instances: 1000,
            ..Budget::DEFAULT
        };
        let mut r = Renderer::new(RenderOptions {
            budget: Some(budget),
            ..RenderOptions::default()
        });
        let err = r
            .render(u.get_locale(), u.get_viewer().get_view(), 32, 32, 0.0)
            .err()
            .unwrap();
        let RenderError::OverBudget(msg) = &err else {
            panic!("{err}")
        };
        assert!(
            msg.starts_with(
                "the frame would make more than 1000 node instances (Budget::frame_instances): it stops after 1000 instances of "
            ),
            "{msg}"
        );
        // The snapshot alone is cut at the limit, and says so: each triangle instance takes
        // its Shape3D, the SharedGroup above it and the Link to that, and the levels above
        // add their Links and SharedGroups (192 triangles fit in 1000 instances).
        let snap = r.snapshot(u.get_locale(), u.get_viewer().get_view(), 32, 32);
        assert_eq!(snap.over_budget.as_deref(), Some(msg.as_str()));
        assert_eq!(snap.shapes.len(), 192);
        assert_eq!(snap.warnings.len(), 1);
        assert_eq!(&snap.warnings[0], msg);
        // Within the budget the same graph draws all its instances.
        let small = doubling_chain(6);
        let u = universe(&small);
        let frame = r
            .render(u.get_locale(), u.get_viewer().get_view(), 32, 32, 0.0)
            .unwrap();
        assert_eq!(frame.stats.triangles_submitted, 64);
        assert!(frame.warnings.is_empty());
    });
}

#[test]
fn a_frame_of_too_many_vertices_is_refused_before_its_meshes_are_made() {
    // 20 000 spheres of 64 divisions aborted; here the budget is small instead. The 25
    // instances: SimpleUniverse's view branch, the root, and a Primitive group and its
    // Shape3D for each of the 10 spheres that fit.
    let root = BranchGroup::new();
    for _ in 0..20 {
        root.add_child(
            &Sphere::with_divisions(0.5, Primitive::GENERATE_NORMALS, 64, None).unwrap(),
        )
        .unwrap();
    }
    let u = universe(&root);
    let budget = Budget {
        frame_vertices: 10 * 2304,
        ..Budget::DEFAULT
    };
    let mut r = Renderer::new(RenderOptions {
        budget: Some(budget),
        ..RenderOptions::default()
    });
    let err = r
        .render(u.get_locale(), u.get_viewer().get_view(), 32, 32, 0.0)
        .err()
        .unwrap();
    assert_eq!(
        err.to_string(),
        "resource limit: the frame would make more than 23040 vertices (Budget::frame_vertices): it stops after 25 instances of 23040 vertices, the rest of the scene is left out (a shared subgraph counts once per Link that reaches it)"
    );
    // Snapshot::take counts against the global budget, which this scene is far within.
    let snap = Snapshot::take(u.get_locale(), u.get_viewer().get_view(), 32, 32);
    assert_eq!(snap.over_budget, None);
    assert_eq!(snap.shapes.len(), 20);
}
