//! The `View` and where the view platform stands.

use super::Step;
use serde::Deserialize;

/// `View` settings and where the view platform stands.
#[derive(Debug, Deserialize)]
#[serde(rename = "View", deny_unknown_fields, default)]
pub struct ViewDesc {
    /// Horizontal field of view in radians (π/4).
    pub field_of_view: f64,
    /// Front clip distance (0.1, PHYSICAL_EYE policy: metres).
    pub front_clip_distance: f64,
    /// Back clip distance (10).
    pub back_clip_distance: f64,
    /// PERSPECTIVE_PROJECTION or PARALLEL_PROJECTION.
    pub projection_policy: ProjectionPolicy,
    /// Local eye lighting (false: the infinite viewer).
    pub local_eye_lighting: bool,
    /// `setNominalViewingTransform()` (true), unless `view_platform_transform` is given.
    pub nominal_viewing_transform: bool,
    /// The view platform's transform, as Transform3D steps.
    pub view_platform_transform: Option<Vec<Step>>,
}

impl Default for ViewDesc {
    fn default() -> ViewDesc {
        ViewDesc {
            field_of_view: std::f64::consts::FRAC_PI_4,
            front_clip_distance: 0.1,
            back_clip_distance: 10.0,
            projection_policy: ProjectionPolicy::PERSPECTIVE_PROJECTION,
            local_eye_lighting: false,
            nominal_viewing_transform: true,
            view_platform_transform: None,
        }
    }
}

/// `View.setProjectionPolicy`.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename = "projection policy")]
pub enum ProjectionPolicy {
    /// Perspective.
    PERSPECTIVE_PROJECTION,
    /// Parallel.
    PARALLEL_PROJECTION,
}
