//! The example's live universe as the interface holds it: its OrbitBehavior, the view it
//! started with ("Reset view") and the length of its animation.

use crate::playback::MAX_TIME_MS;
use crate::source::Source;
use j3d_core::Transform3D;
use j3d_utils::behaviors::vp::OrbitBehavior;
use j3d_utils::universe::SimpleUniverse;

/// The example's live universe, as the interface navigates and edits it.
pub struct Scene {
    /// The example or file it belongs to.
    pub source: Source,
    /// The universe (shared with the render thread).
    pub universe: SimpleUniverse,
    /// The example's OrbitBehavior on the viewing platform (`None` for CollisionExample,
    /// which has none).
    pub orbit: Option<OrbitBehavior>,
    /// The platform's transform as the example set it ("Reset view" goes back to it).
    pub home: Transform3D,
    /// The example's Alpha timeline in milliseconds (see [`crate::ViewerApp::timeline_ms`]).
    pub timeline_ms: f64,
}

impl Scene {
    /// The universe the render worker built for `source`, with an OrbitBehavior installed
    /// unless the example has none.
    pub fn new(source: Source, universe: SimpleUniverse) -> Result<Scene, String> {
        let vp = universe.get_viewing_platform();
        let home = vp
            .get_view_platform_transform()
            .get_transform()
            .map_err(|e| e.to_string())?;
        let orbit = if source.lecture().is_none_or(|l| l.orbit) {
            let mut orbit = OrbitBehavior::new(0);
            vp.set_view_platform_behavior(&mut orbit)
                .map_err(|e| e.to_string())?;
            Some(orbit)
        } else {
            None
        };
        let timeline_ms = crate::inspector::nodes(&universe)
            .iter()
            .filter_map(|n| match n.as_ref_kind() {
                j3d_core::NodeRef::Behavior(b) => b.get_alpha().timeline_ms(),
                _ => None,
            })
            .fold(None, |a: Option<f64>, t| Some(a.map_or(t, |a| a.max(t))))
            .map_or(MAX_TIME_MS, |t| t.clamp(1000.0, 600_000.0));
        Ok(Scene {
            source,
            universe,
            orbit,
            home,
            timeline_ms,
        })
    }

    /// Like [`Scene::new`], but a scene file read again keeps the view the user navigated
    /// to in `old`; the flag says whether it did (the picture must then be drawn again).
    pub fn replacing(
        old: Option<&Scene>,
        source: Source,
        universe: SimpleUniverse,
    ) -> Result<(Scene, bool), String> {
        let view = old
            .filter(|old| {
                matches!(
                    (&old.source, &source),
                    (Source::File { path: a, .. }, Source::File { path: b, .. }) if a == b
                )
            })
            .and_then(|old| {
                old.universe
                    .get_viewing_platform()
                    .get_view_platform_transform()
                    .get_transform()
                    .ok()
            });
        let mut scene = Scene::new(source, universe)?;
        let kept = view.is_some_and(|t| scene.set_view(&t).is_ok());
        Ok((scene, kept))
    }

    /// Puts the platform back where the example set it ("Reset view").
    pub fn reset_view(&mut self) -> Result<(), String> {
        let home = self.home;
        self.set_view(&home).map_err(|e| e.to_string())
    }

    /// Moves the platform to `t`; the OrbitBehavior goes on from there.
    fn set_view(&mut self, t: &Transform3D) -> j3d_core::Result<()> {
        self.universe
            .get_viewing_platform()
            .get_view_platform_transform()
            .set_transform(t)
            .and_then(|()| self.orbit.as_mut().map_or(Ok(()), |o| o.reset_view()))
    }
}
