//! `com.sun.j3d.utils.universe`: SimpleUniverse, ViewingPlatform and Viewer.
//!
//! A [`SimpleUniverse`] builds the usual Java 3D frame: one Locale, a ViewingPlatform (a
//! BranchGroup holding a TransformGroup with the ViewPlatform) and a Viewer with a default
//! View. As in Java 3D it does **not** move the viewer: call
//! `get_viewing_platform().set_nominal_viewing_transform()` to step back to
//! z = 1/tan(fov/2) = 2.414, from where x ∈ [−1, 1] at z = 0 spans the canvas width.

use glam::DVec3;
use j3d_core::{
    BranchGroup, GroupNode, Locale, Result, Transform3D, TransformGroup, View, ViewPlatform,
    VirtualUniverse,
};

/// `com.sun.j3d.utils.universe.Viewer`: owns the View.
#[derive(Clone, Debug)]
pub struct Viewer {
    view: View,
}

impl Viewer {
    /// `getView()`.
    pub fn get_view(&self) -> &View {
        &self.view
    }
}

/// `com.sun.j3d.utils.universe.ViewingPlatform`: the branch that carries the viewer.
#[derive(Clone, Debug)]
pub struct ViewingPlatform {
    branch: BranchGroup,
    transform: TransformGroup,
    platform: ViewPlatform,
    view: View,
}

impl ViewingPlatform {
    fn new(view: &View) -> Result<Self> {
        let branch = BranchGroup::new();
        for bit in [
            BranchGroup::ALLOW_DETACH,
            BranchGroup::ALLOW_CHILDREN_WRITE,
            BranchGroup::ALLOW_CHILDREN_EXTEND,
        ] {
            branch.set_capability(bit)?;
        }
        let transform = TransformGroup::new();
        transform.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)?;
        let platform = ViewPlatform::new();
        transform.add_child(&platform)?;
        branch.add_child(&transform)?;
        view.attach_view_platform(&platform);
        Ok(Self {
            branch,
            transform,
            platform,
            view: view.clone(),
        })
    }

    /// `setNominalViewingTransform()`: the viewer steps back along +Z to 1/tan(fov/2), so
    /// that x ∈ [−1, 1] at z = 0 spans the canvas width (2.414 for the default π/4).
    pub fn set_nominal_viewing_transform(&self) -> Result<()> {
        let fov = self.view.values().field_of_view;
        let t = Transform3D::translation(DVec3::new(0.0, 0.0, 1.0 / (fov / 2.0).tan()));
        self.transform.set_transform(&t)
    }

    /// `setViewPlatformBehavior(behavior)`: installs an OrbitBehavior on this platform's
    /// TransformGroup, starting from the transform it has now.
    pub fn set_view_platform_behavior(
        &self,
        behavior: &mut crate::behaviors::vp::OrbitBehavior,
    ) -> Result<()> {
        behavior.attach(&self.transform)
    }

    /// `getViewPlatformTransform()`: the TransformGroup above the ViewPlatform (it has
    /// ALLOW_TRANSFORM_WRITE, so navigation can move it).
    pub fn get_view_platform_transform(&self) -> &TransformGroup {
        &self.transform
    }

    /// `getViewPlatform()`.
    pub fn get_view_platform(&self) -> &ViewPlatform {
        &self.platform
    }

    /// The BranchGroup of the platform (Java: the ViewingPlatform is itself a BranchGroup).
    pub fn branch_group(&self) -> &BranchGroup {
        &self.branch
    }
}

/// `com.sun.j3d.utils.universe.SimpleUniverse`.
#[derive(Clone)]
pub struct SimpleUniverse {
    universe: VirtualUniverse,
    locale: Locale,
    viewing_platform: ViewingPlatform,
    viewer: Viewer,
}

impl SimpleUniverse {
    /// `new SimpleUniverse()`: a universe, a locale, a viewing platform and a viewer whose
    /// View has every Java 3D default. The canvas size is given when rendering.
    pub fn new() -> Result<Self> {
        let universe = VirtualUniverse::new();
        let locale = Locale::new(&universe);
        let view = View::new();
        let viewing_platform = ViewingPlatform::new(&view)?;
        locale.add_branch_graph(&viewing_platform.branch)?;
        Ok(Self {
            universe,
            locale,
            viewing_platform,
            viewer: Viewer { view },
        })
    }

    /// `addBranchGraph(BranchGroup)`: makes the graph live.
    pub fn add_branch_graph(&self, bg: &BranchGroup) -> Result<()> {
        self.locale.add_branch_graph(bg)
    }

    /// `getViewingPlatform()`.
    pub fn get_viewing_platform(&self) -> &ViewingPlatform {
        &self.viewing_platform
    }

    /// `getViewer()`.
    pub fn get_viewer(&self) -> &Viewer {
        &self.viewer
    }

    /// `getLocale()`.
    pub fn get_locale(&self) -> &Locale {
        &self.locale
    }

    /// The VirtualUniverse.
    pub fn universe(&self) -> &VirtualUniverse {
        &self.universe
    }
}
