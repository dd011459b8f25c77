//! Alpha and the interpolators that turn, move and scale a TransformGroup.

use super::{BoundsDesc, Step, one};
use serde::Deserialize;

/// `Alpha`: the ten-argument constructor, with Java's defaults (`new Alpha()`).
#[derive(Clone, Debug, Deserialize)]
#[serde(rename = "Alpha", deny_unknown_fields, default)]
pub struct AlphaDesc {
    /// Loops (-1: for ever).
    pub loop_count: i32,
    /// INCREASING_ENABLE (1), DECREASING_ENABLE (2) or both (3).
    pub mode: i32,
    /// Milliseconds before the first loop.
    pub trigger_time: i64,
    /// Milliseconds of delay after the trigger.
    pub phase_delay_duration: i64,
    /// Milliseconds from 0 to 1.
    pub increasing_alpha_duration: i64,
    /// Acceleration ramp of the increasing phase.
    pub increasing_alpha_ramp_duration: i64,
    /// Milliseconds at 1.
    pub alpha_at_one_duration: i64,
    /// Milliseconds from 1 to 0.
    pub decreasing_alpha_duration: i64,
    /// Acceleration ramp of the decreasing phase.
    pub decreasing_alpha_ramp_duration: i64,
    /// Milliseconds at 0.
    pub alpha_at_zero_duration: i64,
}

impl Default for AlphaDesc {
    fn default() -> AlphaDesc {
        AlphaDesc {
            loop_count: -1,
            mode: 1,
            trigger_time: 0,
            phase_delay_duration: 0,
            increasing_alpha_duration: 1000,
            increasing_alpha_ramp_duration: 0,
            alpha_at_one_duration: 0,
            decreasing_alpha_duration: 0,
            decreasing_alpha_ramp_duration: 0,
            alpha_at_zero_duration: 0,
        }
    }
}

/// An interpolator of its TransformGroup.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename = "interpolator")]
pub enum InterpolatorDesc {
    /// `RotationInterpolator(alpha, target, axisOfTransform, minimumAngle, maximumAngle)`:
    /// about the Y axis of `axis`.
    RotationInterpolator {
        /// Its Alpha.
        alpha: AlphaDesc,
        /// `axisOfTransform` as steps (identity: about Y).
        #[serde(default)]
        axis: Vec<Step>,
        /// Radians at alpha 0.
        #[serde(default)]
        minimum_angle: f32,
        /// Radians at alpha 1 (2π).
        #[serde(default = "full_turn")]
        maximum_angle: f32,
        /// Where it is active (Java 3D never runs a behaviour without scheduling bounds).
        scheduling_bounds: BoundsDesc,
    },
    /// `PositionInterpolator`: along the X axis of `axis`.
    PositionInterpolator {
        /// Its Alpha.
        alpha: AlphaDesc,
        /// `axisOfTransform` as steps.
        #[serde(default)]
        axis: Vec<Step>,
        /// Position at alpha 0.
        #[serde(default)]
        start_position: f32,
        /// Position at alpha 1.
        #[serde(default = "one")]
        end_position: f32,
        /// Where it is active.
        scheduling_bounds: BoundsDesc,
    },
    /// `ScaleInterpolator`.
    ScaleInterpolator {
        /// Its Alpha.
        alpha: AlphaDesc,
        /// `axisOfTransform` as steps.
        #[serde(default)]
        axis: Vec<Step>,
        /// Scale at alpha 0 (0.1).
        #[serde(default = "tenth")]
        minimum_scale: f32,
        /// Scale at alpha 1.
        #[serde(default = "one")]
        maximum_scale: f32,
        /// Where it is active.
        scheduling_bounds: BoundsDesc,
    },
}

fn full_turn() -> f32 {
    std::f32::consts::TAU
}

fn tenth() -> f32 {
    0.1
}
