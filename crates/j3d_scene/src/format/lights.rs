//! The four lights.

use super::{BoundsDesc, Triple};
use serde::Deserialize;

/// `AmbientLight`.
#[derive(Debug, Deserialize)]
#[serde(rename = "AmbientLight", deny_unknown_fields)]
pub struct AmbientLightDesc {
    /// On (true).
    #[serde(default = "yes")]
    pub enable: bool,
    /// Colour (white).
    #[serde(default = "white")]
    pub color: Triple,
    /// Where it lights (none: it lights nothing, as in Java 3D).
    #[serde(default)]
    pub influencing_bounds: Option<BoundsDesc>,
}

fn white() -> Triple {
    (1.0, 1.0, 1.0)
}

fn yes() -> bool {
    true
}

fn down_z() -> Triple {
    (0.0, 0.0, -1.0)
}

fn no_attenuation() -> Triple {
    (1.0, 0.0, 0.0)
}

/// `DirectionalLight`.
#[derive(Debug, Deserialize)]
#[serde(rename = "DirectionalLight", deny_unknown_fields)]
pub struct DirectionalLightDesc {
    /// On.
    #[serde(default = "yes")]
    pub enable: bool,
    /// Colour (white).
    #[serde(default = "white")]
    pub color: Triple,
    /// The way the light travels (0, 0, −1).
    #[serde(default = "down_z")]
    pub direction: Triple,
    /// Where it lights.
    #[serde(default)]
    pub influencing_bounds: Option<BoundsDesc>,
}

/// `PointLight`.
#[derive(Debug, Deserialize)]
#[serde(rename = "PointLight", deny_unknown_fields)]
pub struct PointLightDesc {
    /// On.
    #[serde(default = "yes")]
    pub enable: bool,
    /// Colour (white).
    #[serde(default = "white")]
    pub color: Triple,
    /// Position (0, 0, 0).
    #[serde(default)]
    pub position: Triple,
    /// (constant, linear, quadratic) attenuation, (1, 0, 0).
    #[serde(default = "no_attenuation")]
    pub attenuation: Triple,
    /// Where it lights.
    #[serde(default)]
    pub influencing_bounds: Option<BoundsDesc>,
}

/// `SpotLight`.
#[derive(Debug, Deserialize)]
#[serde(rename = "SpotLight", deny_unknown_fields)]
pub struct SpotLightDesc {
    /// On.
    #[serde(default = "yes")]
    pub enable: bool,
    /// Colour (white).
    #[serde(default = "white")]
    pub color: Triple,
    /// Position (0, 0, 0).
    #[serde(default)]
    pub position: Triple,
    /// (constant, linear, quadratic) attenuation, (1, 0, 0).
    #[serde(default = "no_attenuation")]
    pub attenuation: Triple,
    /// The cone's axis (0, 0, −1).
    #[serde(default = "down_z")]
    pub direction: Triple,
    /// Half-angle of the cone in radians (π: no cone).
    #[serde(default = "pi")]
    pub spread_angle: f32,
    /// Spot exponent in [0, 128] (0).
    #[serde(default)]
    pub concentration: f32,
    /// Where it lights.
    #[serde(default)]
    pub influencing_bounds: Option<BoundsDesc>,
}

fn pi() -> f32 {
    std::f32::consts::PI
}
