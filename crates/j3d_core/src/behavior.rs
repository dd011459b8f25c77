//! Animation: `Alpha`, the interpolators, and the scheduler that runs them at a given time.
//!
//! Time is an input here. [`Alpha::value_at`] evaluates Java 3D's alpha function at a time in
//! milliseconds, and [`update_behaviors`] lets every active interpolator write its target at
//! that time, so any frame of an animation can be rendered exactly, in any order.
//! [`run_behaviors`] is that step for a Locale seen through a View: the first step of every
//! frame, before a renderer reads the graph.

use crate::background::BoundingLeaf;
use crate::bounds::Bounds;
use crate::component::{Component, component_capabilities};
use crate::error::{J3dError, Result};
use crate::groups::TransformGroup;
use crate::node::{Node, NodeKind, WeakNode};
use crate::transform3d::Transform3D;
use crate::traverse::{Children, walk_roots};
use crate::universe::Locale;
use crate::view::View;
use glam::DVec3;
use std::collections::HashSet;

/// The fields of an [`Alpha`]; durations and times in milliseconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlphaValues {
    /// Number of periods, −1 for ever.
    pub loop_count: i32,
    /// INCREASING_ENABLE, DECREASING_ENABLE or both.
    pub mode: i32,
    /// Delay after the start time before the first period.
    pub trigger_time: i64,
    /// A further delay after the trigger time.
    pub phase_delay: i64,
    /// Length of the 0 → 1 phase.
    pub increasing_duration: i64,
    /// Acceleration ramp at each end of the 0 → 1 phase.
    pub increasing_ramp: i64,
    /// Time spent at 1.
    pub at_one_duration: i64,
    /// Length of the 1 → 0 phase.
    pub decreasing_duration: i64,
    /// Acceleration ramp at each end of the 1 → 0 phase.
    pub decreasing_ramp: i64,
    /// Time spent at 0.
    pub at_zero_duration: i64,
    /// The time origin (default 0: the moment the program's clock started).
    pub start_time: i64,
    /// The time the alpha was paused at, if paused.
    pub pause_time: Option<i64>,
}

/// `javax.media.j3d.Alpha`: maps time to a value in [0, 1].
#[derive(Clone)]
pub struct Alpha(pub(crate) Component<AlphaValues>);
component_capabilities!(Alpha);

impl Default for Alpha {
    fn default() -> Self {
        Self::new()
    }
}

/// The ramped 0 → 1 curve over a phase of length `d` with ramp `r` (seconds): constant
/// acceleration for `r`, constant speed, constant deceleration for the last `r`.
fn ramp(dt: f64, d: f64, r: f64) -> f64 {
    if r <= 0.0 {
        return dt / d;
    }
    let a = 1.0 / (r * (d - r));
    if dt < r {
        0.5 * a * dt * dt
    } else if dt < d - r {
        0.5 * a * r * r + a * r * (dt - r)
    } else {
        1.0 - 0.5 * a * (d - dt) * (d - dt)
    }
}

impl Alpha {
    /// `INCREASING_ENABLE`.
    pub const INCREASING_ENABLE: i32 = 1;
    /// `DECREASING_ENABLE`.
    pub const DECREASING_ENABLE: i32 = 2;

    /// `new Alpha()`: loops for ever, 0 → 1 in one second.
    pub fn new() -> Self {
        Self::with_loop(-1, 1000).expect("valid defaults")
    }

    /// `new Alpha(int loopCount, long increasingAlphaDuration)`.
    pub fn with_loop(loop_count: i32, increasing_duration: i64) -> Result<Self> {
        Self::with_phases(
            loop_count,
            Self::INCREASING_ENABLE,
            0,
            0,
            increasing_duration,
            0,
            0,
            0,
            0,
            0,
        )
    }

    /// The six-argument constructor `Alpha(loopCount, triggerTime, phaseDelayDuration,
    /// increasingAlphaDuration, increasingAlphaRampDuration, alphaAtOneDuration)`:
    /// INCREASING_ENABLE, no decreasing phase.
    pub fn with_increasing(
        loop_count: i32,
        trigger_time: i64,
        phase_delay: i64,
        increasing_duration: i64,
        increasing_ramp: i64,
        at_one_duration: i64,
    ) -> Result<Self> {
        Self::with_phases(
            loop_count,
            Self::INCREASING_ENABLE,
            trigger_time,
            phase_delay,
            increasing_duration,
            increasing_ramp,
            at_one_duration,
            0,
            0,
            0,
        )
    }

    /// The ten-argument constructor:
    /// `Alpha(loopCount, mode, triggerTime, phaseDelayDuration, increasingAlphaDuration,
    /// increasingAlphaRampDuration, alphaAtOneDuration, decreasingAlphaDuration,
    /// decreasingAlphaRampDuration, alphaAtZeroDuration)`.
    #[allow(clippy::too_many_arguments)]
    pub fn with_phases(
        loop_count: i32,
        mode: i32,
        trigger_time: i64,
        phase_delay: i64,
        increasing_duration: i64,
        increasing_ramp: i64,
        at_one_duration: i64,
        decreasing_duration: i64,
        decreasing_ramp: i64,
        at_zero_duration: i64,
    ) -> Result<Self> {
        if !(1..=3).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "Alpha mode {mode} must be INCREASING_ENABLE, DECREASING_ENABLE or both"
            )));
        }
        if loop_count < -1 {
            return Err(J3dError::IllegalArgument(format!(
                "Alpha loopCount {loop_count} must be -1 or more"
            )));
        }
        let durations = [
            trigger_time,
            phase_delay,
            increasing_duration,
            increasing_ramp,
            at_one_duration,
            decreasing_duration,
            decreasing_ramp,
            at_zero_duration,
        ];
        if durations.iter().any(|&d| d < 0) {
            return Err(J3dError::IllegalArgument(format!(
                "Alpha durations must not be negative: {durations:?}"
            )));
        }
        if durations.iter().any(|&d| d > i64::MAX / 8) {
            return Err(J3dError::IllegalArgument(format!(
                "Alpha durations must be below 2^60 ms: {durations:?}"
            )));
        }
        if mode & Self::INCREASING_ENABLE != 0 && increasing_duration + at_one_duration == 0
            || mode & Self::DECREASING_ENABLE != 0 && decreasing_duration + at_zero_duration == 0
        {
            return Err(J3dError::IllegalArgument(
                "Alpha: an enabled phase has zero length".into(),
            ));
        }
        Ok(Alpha(Component::new(
            "Alpha",
            AlphaValues {
                loop_count,
                mode,
                trigger_time,
                phase_delay,
                increasing_duration,
                increasing_ramp,
                at_one_duration,
                decreasing_duration,
                decreasing_ramp,
                at_zero_duration,
                start_time: 0,
                pause_time: None,
            },
            0,
        )))
    }

    /// The fields.
    pub fn values(&self) -> AlphaValues {
        *self.0.read()
    }

    /// `setStartTime(long)`: the time origin in milliseconds.
    pub fn set_start_time(&self, t: i64) {
        self.0.write_unchecked().start_time = t;
    }

    /// `pause(long time)`: the alpha keeps its value at `time` until resumed.
    pub fn pause(&self, time: i64) {
        self.0.write_unchecked().pause_time = Some(time);
    }

    /// `resume(long time)`: continues, moving the start time by the length of the pause.
    pub fn resume(&self, time: i64) -> Result<()> {
        if time <= 0 {
            return Err(J3dError::IllegalArgument(
                "Alpha.resume: time must be positive".into(),
            ));
        }
        let mut v = self.0.write_unchecked();
        if let Some(p) = v.pause_time.take() {
            v.start_time = v.start_time.saturating_add(time.saturating_sub(p));
        }
        Ok(())
    }

    /// `isPaused()`.
    pub fn is_paused(&self) -> bool {
        self.values().pause_time.is_some()
    }

    /// `finished()` at time `t_ms`: a finite loop count and past the last period.
    pub fn finished_at(&self, t_ms: f64) -> bool {
        let v = self.values();
        let t = v.pause_time.map_or(t_ms, |p| p as f64);
        v.loop_count != -1 && (t - v.start_time as f64) > Self::stop_time(&v)
    }

    /// When the alpha has shown all it does, in milliseconds from time 0: the end of its
    /// last loop, or of its first loop when it loops for ever (`None` while its start time
    /// lies beyond any time worth showing, as for an alpha waiting to be started).
    pub fn timeline_ms(&self) -> Option<f64> {
        let v = self.values();
        if v.start_time > 1_000_000_000 {
            return None;
        }
        let loops = if v.loop_count == -1 {
            1
        } else {
            v.loop_count.max(0)
        };
        Some(
            v.start_time as f64
                + (v.trigger_time + v.phase_delay) as f64
                + loops as f64 * Self::period(&v),
        )
    }

    fn period(v: &AlphaValues) -> f64 {
        let mut p = 0;
        if v.mode & Self::INCREASING_ENABLE != 0 {
            p += v.increasing_duration + v.at_one_duration;
        }
        if v.mode & Self::DECREASING_ENABLE != 0 {
            p += v.decreasing_duration + v.at_zero_duration;
        }
        p as f64
    }

    fn stop_time(v: &AlphaValues) -> f64 {
        (v.trigger_time + v.phase_delay) as f64 + v.loop_count.max(0) as f64 * Self::period(v)
    }

    /// `value(long time)`: the alpha value at `t_ms` milliseconds.
    pub fn value_at(&self, t_ms: f64) -> f32 {
        let v = self.values();
        let t_ms = v.pause_time.map_or(t_ms, |p| p as f64);
        Self::evaluate(&v, (t_ms - v.start_time as f64) * 0.001) as f32
    }

    fn evaluate(v: &AlphaValues, t: f64) -> f64 {
        let s = |ms: i64| ms as f64 * 0.001;
        let t0 = s(v.trigger_time + v.phase_delay);
        let (inc, one, dec) = (
            s(v.increasing_duration),
            s(v.at_one_duration),
            s(v.decreasing_duration),
        );
        let ri = s(v.increasing_ramp).min(inc / 2.0);
        let rd = s(v.decreasing_ramp).min(dec / 2.0);
        let period = Self::period(v) * 0.001;
        let finite = v.loop_count != -1;
        let stop = Self::stop_time(v) * 0.001;
        let increasing = v.mode & Self::INCREASING_ENABLE != 0;
        let decreasing = v.mode & Self::DECREASING_ENABLE != 0;
        match (increasing, decreasing) {
            (true, false) => {
                if t <= t0 {
                    return 0.0;
                }
                if finite && t >= stop {
                    return 1.0;
                }
                let dt = (t - t0).rem_euclid(period);
                if dt >= inc { 1.0 } else { ramp(dt, inc, ri) }
            }
            (false, true) => {
                if t <= t0 {
                    return 1.0;
                }
                if finite && t >= stop {
                    return 0.0;
                }
                let dt = (t - t0).rem_euclid(period);
                if dt >= dec {
                    0.0
                } else {
                    1.0 - ramp(dt, dec, rd)
                }
            }
            _ => {
                if t <= t0 || (finite && t >= stop) {
                    return 0.0;
                }
                let dt = (t - t0).rem_euclid(period);
                if ri == 0.0 && rd == 0.0 {
                    if dt < inc {
                        dt / inc
                    } else if dt < inc + one {
                        1.0
                    } else if dt - inc - one < dec {
                        1.0 - (dt - inc - one) / dec
                    } else {
                        0.0
                    }
                } else {
                    let ri = if ri == 0.0 { 1e-5 } else { ri };
                    let rd = if rd == 0.0 { 1e-5 } else { rd };
                    if dt <= inc {
                        ramp(dt, inc, ri)
                    } else if dt <= inc + one {
                        1.0
                    } else if dt >= inc + one + dec {
                        0.0
                    } else {
                        1.0 - ramp(dt - inc - one, dec, rd)
                    }
                }
            }
        }
    }

    /// The latest time (ms) at or before `t_ms` when the value was still changing, or `None`
    /// if it has not changed since the start. The scheduler uses it for Java 3D's rule that an
    /// interpolator writes only when its alpha changes: of several interpolators driving one
    /// TransformGroup, the one whose alpha changed last is the one whose value is seen.
    pub fn last_change_time(&self, t_ms: f64) -> Option<f64> {
        let v = self.values();
        let t = v.pause_time.map_or(t_ms, |p| p as f64);
        let origin = v.start_time as f64 + v.trigger_time as f64 + v.phase_delay as f64;
        let period = Self::period(&v);
        if t <= origin || period <= 0.0 {
            return None;
        }
        let mut since = t - origin;
        if v.loop_count != -1 {
            let total = v.loop_count as f64 * period;
            if v.loop_count == 0 {
                return None;
            }
            since = since.min(total);
        }
        // Position inside the current period; the end of the last period counts as inside it.
        let mut k = (since / period).floor();
        let mut dt = since - k * period;
        if dt == 0.0 && k > 0.0 && v.loop_count != -1 && since >= v.loop_count as f64 * period {
            k -= 1.0;
            dt = period;
        }
        let base = origin + k * period;
        // Phases in order, each (length, changing?).
        let mut phases: Vec<(f64, bool)> = Vec::with_capacity(4);
        if v.mode & Self::INCREASING_ENABLE != 0 {
            phases.push((v.increasing_duration as f64, true));
            phases.push((v.at_one_duration as f64, false));
        }
        if v.mode & Self::DECREASING_ENABLE != 0 {
            phases.push((v.decreasing_duration as f64, true));
            phases.push((v.at_zero_duration as f64, false));
        }
        let mut start = 0.0;
        for (len, changing) in phases {
            if dt <= start + len {
                return Some(if changing { base + dt } else { base + start });
            }
            start += len;
        }
        Some(base + dt)
    }
}

/// What an interpolator does to its target.
#[derive(Clone, Debug)]
pub enum InterpolatorKind {
    /// `RotationInterpolator`: `axis · Ry(θ) · axis⁻¹`, θ from min to max angle.
    Rotation {
        /// The frame whose Y axis is the rotation axis.
        axis: Transform3D,
        /// Angle at alpha 0 (radians).
        min_angle: f32,
        /// Angle at alpha 1 (radians).
        max_angle: f32,
    },
    /// `PositionInterpolator`: `axis · T(p, 0, 0) · axis⁻¹`.
    Position {
        /// The frame whose X axis is the direction of travel.
        axis: Transform3D,
        /// Position at alpha 0.
        start: f32,
        /// Position at alpha 1.
        end: f32,
    },
    /// `ScaleInterpolator`: `axis · S(s) · axis⁻¹`.
    Scale {
        /// The frame of the scaling.
        axis: Transform3D,
        /// Scale at alpha 0.
        min_scale: f32,
        /// Scale at alpha 1.
        max_scale: f32,
    },
}

pub(crate) struct BehaviorData {
    pub(crate) enable: bool,
    pub(crate) scheduling_bounds: Option<Bounds>,
    pub(crate) scheduling_leaf: Option<BoundingLeaf>,
    pub(crate) alpha: Alpha,
    /// Weak: the interpolator is usually a child of its target ([`WeakNode`]).
    pub(crate) target: WeakNode,
    pub(crate) kind: InterpolatorKind,
}

/// A behaviour node (`javax.media.j3d.Behavior`); the interpolators are its kinds.
#[derive(Clone, Debug)]
pub struct Behavior(pub(crate) Node);

impl std::ops::Deref for Behavior {
    type Target = Node;
    fn deref(&self) -> &Node {
        &self.0
    }
}
impl AsRef<Node> for Behavior {
    fn as_ref(&self) -> &Node {
        &self.0
    }
}

impl Behavior {
    fn create(
        class: &'static str,
        alpha: &Alpha,
        target: &TransformGroup,
        kind: InterpolatorKind,
    ) -> Behavior {
        Behavior(Node::create(
            class,
            NodeKind::Behavior(BehaviorData {
                enable: true,
                scheduling_bounds: None,
                scheduling_leaf: None,
                alpha: alpha.clone(),
                target: WeakNode::new(target),
                kind,
            }),
            0,
        ))
    }

    fn with<R>(&self, f: impl FnOnce(&BehaviorData) -> R) -> R {
        match &self.0.0.state.read().kind {
            NodeKind::Behavior(b) => f(b),
            _ => unreachable!("a behavior handle always holds a behavior"),
        }
    }

    /// Behaviour settings have no capability bits in Java 3D, so they are never refused.
    fn update(&self, f: impl FnOnce(&mut BehaviorData)) -> Result<()> {
        if let NodeKind::Behavior(b) = &mut self.0.0.state.write().kind {
            f(b);
        }
        Ok(())
    }

    /// `setSchedulingBounds(Bounds)`: the behaviour runs only while this region (in its local
    /// coordinates) meets the viewer's activation sphere. `None`, the default, never runs.
    pub fn set_scheduling_bounds(&self, b: impl Into<Option<Bounds>>) -> Result<()> {
        let b = b.into();
        self.update(|d| d.scheduling_bounds = b)
    }

    /// `setSchedulingBoundingLeaf(BoundingLeaf)`.
    pub fn set_scheduling_bounding_leaf(&self, leaf: Option<&BoundingLeaf>) -> Result<()> {
        let leaf = leaf.cloned();
        self.update(|d| d.scheduling_leaf = leaf)
    }

    /// `setEnable(boolean)`.
    pub fn set_enable(&self, on: bool) -> Result<()> {
        self.update(|d| d.enable = on)
    }

    /// `getEnable()`.
    pub fn get_enable(&self) -> bool {
        self.with(|d| d.enable)
    }

    /// `getAlpha()`.
    pub fn get_alpha(&self) -> Alpha {
        self.with(|d| d.alpha.clone())
    }

    /// `getTarget()`: `None` once the target no longer exists (no graph and no handle
    /// holds it, so nothing could see what the interpolator writes).
    pub fn get_target(&self) -> Option<TransformGroup> {
        self.with(|d| d.target.upgrade().map(TransformGroup))
    }

    /// The interpolator's parameters.
    pub fn interpolator(&self) -> InterpolatorKind {
        self.with(|d| d.kind.clone())
    }

    /// `computeTransform(alphaValue, Transform3D)`: what the interpolator writes at `alpha`.
    pub fn compute_transform(&self, alpha: f32) -> Transform3D {
        let lerp = |a: f32, b: f32| ((1.0 - alpha) * a + alpha * b) as f64;
        let (axis, x) = match self.interpolator() {
            InterpolatorKind::Rotation {
                axis,
                min_angle,
                max_angle,
            } => {
                let mut r = Transform3D::new();
                r.rot_y(lerp(min_angle, max_angle));
                (axis, r)
            }
            InterpolatorKind::Position { axis, start, end } => (
                axis,
                Transform3D::translation(DVec3::new(lerp(start, end), 0.0, 0.0)),
            ),
            InterpolatorKind::Scale {
                axis,
                min_scale,
                max_scale,
            } => {
                let mut s = Transform3D::new();
                s.set_uniform_scale_only(lerp(min_scale, max_scale));
                (axis, s)
            }
        };
        let inv = axis.inverse().unwrap_or_default();
        axis * x * inv
    }

    fn scheduling_region(&self) -> Option<Bounds> {
        let (bounds, leaf) =
            self.with(|d| (d.scheduling_bounds.clone(), d.scheduling_leaf.clone()));
        if let Some(leaf) = leaf {
            return leaf.vworld_region();
        }
        let m = self.0.get_local_to_vworld().ok()?;
        bounds.map(|b| b.transform(&m))
    }
}

macro_rules! interpolator_handle {
    ($(#[$m:meta])* $name:ident) => {
        $(#[$m])*
        #[derive(Clone, Debug)]
        pub struct $name(pub(crate) Behavior);
        impl std::ops::Deref for $name {
            type Target = Behavior;
            fn deref(&self) -> &Behavior {
                &self.0
            }
        }
        impl AsRef<Node> for $name {
            fn as_ref(&self) -> &Node {
                &self.0 .0
            }
        }
    };
}

interpolator_handle!(
    /// `javax.media.j3d.RotationInterpolator`: turns its target about the Y axis of `axis`.
    RotationInterpolator
);

impl RotationInterpolator {
    /// `new RotationInterpolator(Alpha, TransformGroup)`: about Y, 0 to 2π.
    pub fn new(alpha: &Alpha, target: &TransformGroup) -> Self {
        Self::with_axis(
            alpha,
            target,
            &Transform3D::new(),
            0.0,
            std::f32::consts::TAU,
        )
        .expect("the defaults are valid")
    }

    /// `new RotationInterpolator(Alpha, TransformGroup, Transform3D axisOfTransform, float minimumAngle, float maximumAngle)`:
    /// the angles must be finite and the axis frame finite and invertible.
    pub fn with_axis(
        alpha: &Alpha,
        target: &TransformGroup,
        axis: &Transform3D,
        min_angle: f32,
        max_angle: f32,
    ) -> Result<Self> {
        check_interpolator(
            "RotationInterpolator",
            axis,
            [("minimumAngle", min_angle), ("maximumAngle", max_angle)],
        )?;
        Ok(RotationInterpolator(Behavior::create(
            "RotationInterpolator",
            alpha,
            target,
            InterpolatorKind::Rotation {
                axis: *axis,
                min_angle,
                max_angle,
            },
        )))
    }
}

interpolator_handle!(
    /// `javax.media.j3d.PositionInterpolator`: moves its target along the X axis of `axis`.
    PositionInterpolator
);

impl PositionInterpolator {
    /// `new PositionInterpolator(Alpha, TransformGroup)`: along X, 0 to 1.
    pub fn new(alpha: &Alpha, target: &TransformGroup) -> Self {
        Self::with_axis(alpha, target, &Transform3D::new(), 0.0, 1.0)
            .expect("the defaults are valid")
    }

    /// `new PositionInterpolator(Alpha, TransformGroup, Transform3D axisOfTransform, float startPosition, float endPosition)`:
    /// the positions must be finite and the axis frame finite and invertible.
    pub fn with_axis(
        alpha: &Alpha,
        target: &TransformGroup,
        axis: &Transform3D,
        start: f32,
        end: f32,
    ) -> Result<Self> {
        check_interpolator(
            "PositionInterpolator",
            axis,
            [("startPosition", start), ("endPosition", end)],
        )?;
        Ok(PositionInterpolator(Behavior::create(
            "PositionInterpolator",
            alpha,
            target,
            InterpolatorKind::Position {
                axis: *axis,
                start,
                end,
            },
        )))
    }
}

interpolator_handle!(
    /// `javax.media.j3d.ScaleInterpolator`: scales its target uniformly.
    ScaleInterpolator
);

impl ScaleInterpolator {
    /// `new ScaleInterpolator(Alpha, TransformGroup)`: 0.1 to 1.
    pub fn new(alpha: &Alpha, target: &TransformGroup) -> Self {
        Self::with_axis(alpha, target, &Transform3D::new(), 0.1, 1.0)
            .expect("the defaults are valid")
    }

    /// `new ScaleInterpolator(Alpha, TransformGroup, Transform3D axisOfTransform, float minimumScale, float maximumScale)`:
    /// the scales must be finite and the axis frame finite and invertible.
    pub fn with_axis(
        alpha: &Alpha,
        target: &TransformGroup,
        axis: &Transform3D,
        min_scale: f32,
        max_scale: f32,
    ) -> Result<Self> {
        check_interpolator(
            "ScaleInterpolator",
            axis,
            [("minimumScale", min_scale), ("maximumScale", max_scale)],
        )?;
        Ok(ScaleInterpolator(Behavior::create(
            "ScaleInterpolator",
            alpha,
            target,
            InterpolatorKind::Scale {
                axis: *axis,
                min_scale,
                max_scale,
            },
        )))
    }
}

/// The check of an interpolator's constructor. Java 3D accepts anything and writes NaN into
/// its target, which then vanishes; here a parameter that is not finite is an
/// IllegalArgument, and so is an axis frame that is not finite or has no inverse (the motion
/// is `axis · X · axis⁻¹`).
fn check_interpolator(class: &str, axis: &Transform3D, values: [(&str, f32); 2]) -> Result<()> {
    if let Some((what, v)) = values.into_iter().find(|(_, v)| !v.is_finite()) {
        return Err(J3dError::IllegalArgument(format!(
            "{class}: {what} {v} is not finite"
        )));
    }
    if !axis.is_finite() {
        return Err(J3dError::IllegalArgument(format!(
            "{class}: axisOfTransform has NaN or infinite entries"
        )));
    }
    axis.inverse().map_err(|_| {
        J3dError::IllegalArgument(format!(
            "{class}: axisOfTransform has no inverse, so the motion cannot be placed in its frame"
        ))
    })?;
    Ok(())
}

/// Runs every enabled, active interpolator under `roots` at time `t_ms`: each target
/// TransformGroup gets the transform of the interpolator whose alpha changed last (later in
/// graph order on a tie). A behaviour is active while its scheduling region meets
/// `activation` (the view platform's activation sphere in virtual-world coordinates).
/// Errors (a target without ALLOW_TRANSFORM_WRITE) are collected, not fatal, as Java 3D
/// reports them on its behaviour thread and goes on.
pub fn update_behaviors(roots: &[Node], t_ms: f64, activation: &Bounds) -> Vec<J3dError> {
    let found = collect_behaviors(roots);
    // (target, change time, order, behaviour)
    let mut winners: Vec<(TransformGroup, f64, usize, Behavior)> = Vec::new();
    for (order, b) in found.into_iter().enumerate() {
        if !b.get_enable()
            || !b
                .scheduling_region()
                .is_some_and(|r| r.intersect(activation))
        {
            continue;
        }
        let Some(target) = b.get_target() else {
            continue;
        };
        let changed = b
            .get_alpha()
            .last_change_time(t_ms)
            .unwrap_or(f64::NEG_INFINITY);
        match winners.iter_mut().find(|w| w.0.ptr_eq(&target)) {
            Some(w) if changed >= w.1 => *w = (target, changed, order, b),
            Some(_) => {}
            None => winners.push((target, changed, order, b)),
        }
    }
    winners.sort_by_key(|w| w.2);
    let mut errors = Vec::new();
    for (target, _, _, b) in winners {
        let value = b.get_alpha().value_at(t_ms);
        if let Err(e) = target.set_transform(&b.compute_transform(value)) {
            errors.push(e);
        }
    }
    errors
}

/// Every behaviour under `roots` in graph order: in every child of a Switch (a behaviour
/// runs whether or not its branch is shown) and through Links, each behaviour once.
fn collect_behaviors(roots: &[Node]) -> Vec<Behavior> {
    let mut out = Vec::new();
    // Every node is looked at once: a SharedGroup under several Links is entered through
    // the first only (a chain of doubly linked SharedGroups has exponentially many paths).
    let mut seen = HashSet::new();
    walk_roots(roots, Children::All, &mut |v| {
        let n = v.node();
        if !seen.insert(n.object_id()) {
            return false;
        }
        if matches!(n.0.state.read().kind, NodeKind::Behavior(_)) {
            out.push(Behavior(n.clone()));
        }
        true
    });
    out
}

/// The behaviour step of a frame: runs every active interpolator of `locale`'s branch graphs
/// at `t_ms` for the viewer of `view` ([`update_behaviors`] with the view platform's
/// activation sphere). Renderers call it before they take their snapshot of the graph.
pub fn run_behaviors(locale: &Locale, view: &View, t_ms: f64) -> Vec<J3dError> {
    update_behaviors(&locale.roots(), t_ms, &view.activation_sphere())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::GroupNode;
    use std::sync::Arc;

    fn cell_of(node: &Node) -> std::sync::Weak<crate::node::NodeCell> {
        Arc::downgrade(&node.0)
    }

    /// An interpolator below its own target (the lectures' `objSpin.addChild(rotator)`)
    /// does not keep the graph alive: with the last handle gone, both nodes are freed.
    /// (A strong target was a reference cycle: every scene with an interpolator leaked,
    /// once per viewer reload; the fuzzer's leak sanitizer found it.)
    #[test]
    fn a_graph_with_an_interpolator_below_its_target_is_freed() {
        let tg = TransformGroup::new();
        tg.set_capability(TransformGroup::ALLOW_TRANSFORM_WRITE)
            .unwrap();
        let spin = RotationInterpolator::new(&Alpha::with_loop(-1, 1000).unwrap(), &tg);
        tg.add_child(&spin).unwrap();
        let cells = [cell_of(&tg), cell_of(spin.as_ref())];
        assert!(spin.get_target().unwrap().ptr_eq(&tg));
        drop(spin);
        drop(tg);
        assert!(cells.iter().all(|c| c.upgrade().is_none()));
    }

    /// An interpolator whose target exists nowhere any more has no target, and the
    /// behaviours' run passes over it.
    #[test]
    fn an_interpolator_outlives_its_target_harmlessly() {
        let tg = TransformGroup::new();
        let spin = RotationInterpolator::new(&Alpha::with_loop(-1, 1000).unwrap(), &tg);
        spin.set_scheduling_bounds(Bounds::from(crate::BoundingSphere::max()))
            .unwrap();
        drop(tg);
        assert!(spin.get_target().is_none());
        let root = crate::BranchGroup::new();
        root.add_child(&spin).unwrap();
        let everywhere = Bounds::from(crate::BoundingSphere::max());
        assert!(update_behaviors(&[root.as_ref().clone()], 500.0, &everywhere).is_empty());
    }
}
