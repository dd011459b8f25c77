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
    /// How it casts shadows (our extension; none by default).
    #[serde(default)]
    pub shadow: Option<ShadowDesc>,
}

/// `ShadowAttributes` (our extension): `ShadowAttributes(map_size: 2048, filter: Pcf(5))`.
#[derive(Debug, Deserialize)]
#[serde(rename = "ShadowAttributes", deny_unknown_fields, default)]
pub struct ShadowDesc {
    /// The map's edge in texels, a power of two in 16..=8192 (1024).
    pub map_size: u32,
    /// Constant depth bias in texels (1.5).
    pub constant_bias: f32,
    /// Slope-scaled depth bias in texels per unit of tan θ (1.5).
    pub slope_bias: f32,
    /// `Hard`, `Pcf(k)` or `Poisson(radius)` (`Pcf(3)`).
    pub filter: ShadowFilterDesc,
}

impl Default for ShadowDesc {
    fn default() -> ShadowDesc {
        let v = j3d_core::ShadowValues::default();
        ShadowDesc {
            map_size: v.map_size,
            constant_bias: v.constant_bias,
            slope_bias: v.slope_bias,
            filter: ShadowFilterDesc::Pcf(3),
        }
    }
}

/// A shadow map's filter.
#[derive(Debug, Deserialize)]
pub enum ShadowFilterDesc {
    /// One tap.
    Hard,
    /// k × k percentage-closer taps (k odd, 1..=9).
    Pcf(u32),
    /// 16 Poisson-disk taps over a radius in texels (0, 16].
    Poisson(f32),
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
    /// How it casts shadows (our extension; none by default).
    #[serde(default)]
    pub shadow: Option<ShadowDesc>,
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
    /// How it casts shadows (our extension; none by default).
    #[serde(default)]
    pub shadow: Option<ShadowDesc>,
}

fn pi() -> f32 {
    std::f32::consts::PI
}
