//! `VirtualUniverse` and `Locale`: the roots that make branch graphs live.

use crate::error::{J3dError, Result};
use crate::groups::BranchGroup;
use crate::node::Node;
use parking_lot::RwLock;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

static NEXT_LOCALE_ID: AtomicUsize = AtomicUsize::new(1);

/// `javax.media.j3d.VirtualUniverse`.
#[derive(Clone, Default)]
pub struct VirtualUniverse {
    locales: Arc<RwLock<Vec<Locale>>>,
}

impl VirtualUniverse {
    /// `new VirtualUniverse()`.
    pub fn new() -> Self {
        Self::default()
    }

    /// The locales of this universe.
    pub fn get_all_locales(&self) -> Vec<Locale> {
        self.locales.read().clone()
    }
}

/// `javax.media.j3d.Locale`: attaching a BranchGroup here makes its whole subgraph live.
#[derive(Clone)]
pub struct Locale {
    id: usize,
    branches: Arc<RwLock<Vec<BranchGroup>>>,
}

impl Locale {
    /// `new Locale(VirtualUniverse)`.
    pub fn new(universe: &VirtualUniverse) -> Self {
        let l = Locale {
            id: NEXT_LOCALE_ID.fetch_add(1, Ordering::Relaxed),
            branches: Arc::default(),
        };
        universe.locales.write().push(l.clone());
        l
    }

    /// `addBranchGraph(BranchGroup)`: MultipleParent if the group has a parent or is live.
    pub fn add_branch_graph(&self, bg: &BranchGroup) -> Result<()> {
        {
            let mut s = bg.0.0.state.write();
            if s.parent.is_some() || s.locale != 0 || s.live {
                return Err(J3dError::MultipleParent(
                    "addBranchGraph: the BranchGroup already has a parent or is live".into(),
                ));
            }
            s.locale = self.id;
        }
        bg.0.set_live_recursive(true);
        let mut branches = self.branches.write();
        // A graph detached earlier may still be listed (the list is pruned lazily).
        branches.retain(|g| !g.0.ptr_eq(&bg.0));
        branches.push(bg.clone());
        Ok(())
    }

    /// `removeBranchGraph(BranchGroup)`: needs ALLOW_DETACH (checked even when not live).
    pub fn remove_branch_graph(&self, bg: &BranchGroup) -> Result<()> {
        if !bg.get_capability(BranchGroup::ALLOW_DETACH) {
            return Err(J3dError::CapabilityNotSet(
                "Locale.removeBranchGraph: the BranchGroup lacks ALLOW_DETACH".into(),
            ));
        }
        if bg.0.0.state.read().locale != self.id {
            return Err(J3dError::IllegalArgument(
                "Locale.removeBranchGraph: the BranchGroup is not a branch graph of this Locale"
                    .into(),
            ));
        }
        bg.detach()
    }

    /// `replaceBranchGraph(BranchGroup old, BranchGroup new)`: `new` takes `old`'s place
    /// in the list. `old` needs ALLOW_DETACH and must belong to this Locale; `new` must have
    /// no parent and not be live. A refusal changes nothing.
    pub fn replace_branch_graph(&self, old: &BranchGroup, new: &BranchGroup) -> Result<()> {
        {
            let s = new.0.0.state.read();
            if s.parent.is_some() || s.locale != 0 || s.live {
                return Err(J3dError::MultipleParent(
                    "replaceBranchGraph: the new BranchGroup already has a parent or is live"
                        .into(),
                ));
            }
        }
        self.remove_branch_graph(old)?;
        self.add_branch_graph(new)?;
        // The list is pruned lazily, so `old` still holds its slot: `new` moves into it.
        let mut branches = self.branches.write();
        if let Some(i) = branches.iter().position(|g| g.0.ptr_eq(&old.0))
            && let Some(added) = branches.pop()
        {
            branches[i] = added;
        }
        Ok(())
    }

    /// `getAllBranchGraphs()`, in the order they were added.
    pub fn get_all_branch_graphs(&self) -> Vec<BranchGroup> {
        let mut b = self.branches.write();
        b.retain(|g| g.0.0.state.read().locale == self.id);
        b.clone()
    }

    /// `numBranchGraphs()`.
    pub fn num_branch_graphs(&self) -> usize {
        self.get_all_branch_graphs().len()
    }

    /// The root nodes of the live graphs, for renderers and schedulers.
    pub fn roots(&self) -> Vec<Node> {
        self.get_all_branch_graphs()
            .into_iter()
            .map(|b| b.0)
            .collect()
    }
}
