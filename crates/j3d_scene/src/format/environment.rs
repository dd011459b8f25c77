//! What surrounds the shapes: `Background` and the fogs.

use super::{BoundsDesc, Triple, one, one_f64};
use serde::Deserialize;

/// `Background`: a colour, or an image file (relative to the scene file).
#[derive(Debug, Deserialize)]
#[serde(rename = "Background", deny_unknown_fields)]
pub struct BackgroundDesc {
    /// The colour (black).
    #[serde(default)]
    pub color: Triple,
    /// An image drawn over the colour.
    #[serde(default)]
    pub image: Option<String>,
    /// `setImageScaleMode` (SCALE_NONE).
    #[serde(default = "scale_none")]
    pub image_scale_mode: ScaleModeDesc,
    /// Where the viewer must be for it to show.
    pub application_bounds: BoundsDesc,
}

fn scale_none() -> ScaleModeDesc {
    ScaleModeDesc::SCALE_NONE
}

/// Background image scale modes.
#[allow(non_camel_case_types)]
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename = "image scale mode")]
pub enum ScaleModeDesc {
    /// At its own size from the top left.
    SCALE_NONE,
    /// Scaled to fit the smaller side.
    SCALE_FIT_MIN,
    /// Scaled to fill the larger side.
    SCALE_FIT_MAX,
    /// Stretched to the canvas.
    SCALE_FIT_ALL,
    /// Tiled.
    SCALE_REPEAT,
    /// At its own size, centred.
    SCALE_NONE_CENTER,
}

/// `LinearFog(color, frontDistance, backDistance)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "LinearFog", deny_unknown_fields)]
pub struct LinearFogDesc {
    /// Fog colour (black).
    #[serde(default)]
    pub color: Triple,
    /// Where the fog starts (0.1).
    #[serde(default = "front_fog")]
    pub front_distance: f64,
    /// Where it is complete (1).
    #[serde(default = "one_f64")]
    pub back_distance: f64,
    /// Which shapes it reaches.
    pub influencing_bounds: BoundsDesc,
}

fn front_fog() -> f64 {
    0.1
}

/// `ExponentialFog(color, density)`.
#[derive(Debug, Deserialize)]
#[serde(rename = "ExponentialFog", deny_unknown_fields)]
pub struct ExponentialFogDesc {
    /// Fog colour (black).
    #[serde(default)]
    pub color: Triple,
    /// Density (1).
    #[serde(default = "one")]
    pub density: f32,
    /// Which shapes it reaches.
    pub influencing_bounds: BoundsDesc,
}
