//! The `View` and where the view platform stands.

use super::{Located, Step};
use serde::Deserialize;

/// `View` settings and where the view platform stands: every setting of the View, with
/// Java's defaults. The settings the View can refuse are placed, so that the refusal is
/// reported at the field.
#[derive(Debug, Deserialize)]
#[serde(rename = "View", deny_unknown_fields, default)]
pub struct ViewDesc {
    /// Horizontal field of view in radians (π/4).
    pub field_of_view: Located<f64>,
    /// Front clip distance (0.1, in the unit of `front_clip_policy`).
    pub front_clip_distance: Located<f64>,
    /// Back clip distance (10, in the unit of `back_clip_policy`).
    pub back_clip_distance: Located<f64>,
    /// `setFrontClipPolicy` (PHYSICAL_EYE: metres from the eye).
    pub front_clip_policy: ClipPolicy,
    /// `setBackClipPolicy` (PHYSICAL_EYE).
    pub back_clip_policy: ClipPolicy,
    /// PERSPECTIVE_PROJECTION or PARALLEL_PROJECTION.
    pub projection_policy: ProjectionPolicy,
    /// Local eye lighting (false: the infinite viewer).
    pub local_eye_lighting: bool,
    /// `setTransparencySortingPolicy` (TRANSPARENCY_SORT_NONE: blended shapes in graph
    /// order).
    pub transparency_sorting_policy: TransparencySortingPolicy,
    /// `setDepthBufferFreezeTransparent` (true: blended shapes do not write depth).
    pub depth_buffer_freeze_transparent: bool,
    /// The screen whose physical width turns PHYSICAL_EYE distances into virtual units.
    pub screen: Located<ScreenDesc>,
    /// `setNominalViewingTransform()` (true), unless `view_platform_transform` is given.
    pub nominal_viewing_transform: bool,
    /// The view platform's transform, as Transform3D steps.
    pub view_platform_transform: Located<Option<Vec<Step>>>,
}

impl Default for ViewDesc {
    fn default() -> ViewDesc {
        ViewDesc {
            field_of_view: Located::unplaced(std::f64::consts::FRAC_PI_4),
            front_clip_distance: Located::unplaced(0.1),
            back_clip_distance: Located::unplaced(10.0),
            front_clip_policy: ClipPolicy::PHYSICAL_EYE,
            back_clip_policy: ClipPolicy::PHYSICAL_EYE,
            projection_policy: ProjectionPolicy::PERSPECTIVE_PROJECTION,
            local_eye_lighting: false,
            transparency_sorting_policy: TransparencySortingPolicy::TRANSPARENCY_SORT_NONE,
            depth_buffer_freeze_transparent: true,
            screen: Located::unplaced(ScreenDesc::default()),
            nominal_viewing_transform: true,
            view_platform_transform: Located::unplaced(None),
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

/// `View.setFrontClipPolicy` and `setBackClipPolicy`: what unit a clip distance is in.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename = "clip policy")]
pub enum ClipPolicy {
    /// Metres from the eye, through the screen's physical width.
    PHYSICAL_EYE,
    /// Virtual-world units from the eye.
    VIRTUAL_EYE,
}

/// `View.setTransparencySortingPolicy`.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename = "transparency sorting policy")]
pub enum TransparencySortingPolicy {
    /// Blended shapes in graph order.
    TRANSPARENCY_SORT_NONE,
    /// Blended shapes back to front.
    TRANSPARENCY_SORT_GEOMETRY,
}

/// The `Screen3D` of the View: 1024 × 768 pixels at 90 dpi.
#[derive(Debug, Deserialize)]
#[serde(rename = "Screen3D", deny_unknown_fields, default)]
pub struct ScreenDesc {
    /// Width in pixels (1024).
    pub width_px: u32,
    /// Height in pixels (768).
    pub height_px: u32,
    /// Dots per inch (90).
    pub dpi: f64,
}

impl Default for ScreenDesc {
    fn default() -> ScreenDesc {
        let s = j3d_core::Screen3D::default();
        ScreenDesc {
            width_px: s.width_px,
            height_px: s.height_px,
            dpi: s.dpi,
        }
    }
}
