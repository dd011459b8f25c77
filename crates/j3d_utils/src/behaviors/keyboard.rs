//! `com.sun.j3d.utils.behaviors.keyboard`: KeyNavigatorBehavior, flying a TransformGroup
//! with the arrow keys (JAVA3D-REFERENCE.md §7).
//!
//! Motion is integrated over the elapsed time, with Java's constants: every direction
//! accelerates at 128 units/s² up to 128 units/s while its key is held and brakes at the
//! same rate when it is let go; turning is 2π/3 rad/s at once.
//!
//! | key | motion |
//! |---|---|
//! | Up / Down | forward (−Z) / back, in the target's own frame |
//! | Left / Right | turn about the target's Y axis (with Alt: slide sideways) |
//! | PageUp / PageDown | pitch about X (with Alt: move up / down) |
//! | `=` | back to the transform the target had when the navigator was made |
//! | `+` / `-` | grow / shrink the scale |
//!
//! Shift moves 3× faster and turns 2× faster; Meta moves and turns at a tenth.

use glam::{DMat4, DQuat, DVec3};
use j3d_core::{Result, Transform3D, TransformGroup};

/// The keys the navigator listens to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NavigationKey {
    /// Up arrow.
    Up,
    /// Down arrow.
    Down,
    /// Left arrow.
    Left,
    /// Right arrow.
    Right,
    /// Page Up.
    PageUp,
    /// Page Down.
    PageDown,
    /// `=`: home.
    Home,
    /// `+`: grow.
    Plus,
    /// `-`: shrink.
    Minus,
}

/// The modifier keys held.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NavigationModifiers {
    /// Shift.
    pub shift: bool,
    /// Alt.
    pub alt: bool,
    /// Meta.
    pub meta: bool,
}

/// Units per second² (and per second, the top speed) of every motion.
const MMX: f64 = 128.0;
/// Radians per second of turning.
const TURN: f64 = std::f64::consts::TAU / 3.0;

/// `KeyNavigatorBehavior(TransformGroup target)`.
#[derive(Clone, Debug)]
pub struct KeyNavigatorBehavior {
    target: TransformGroup,
    home: Transform3D,
    held: Vec<NavigationKey>,
    modifiers: NavigationModifiers,
    /// Velocity in the target's frame.
    velocity: DVec3,
}

impl KeyNavigatorBehavior {
    /// Navigates `target`; `=` returns it to the transform it has now.
    pub fn new(target: &TransformGroup) -> Result<KeyNavigatorBehavior> {
        Ok(KeyNavigatorBehavior {
            target: target.clone(),
            home: target.get_transform()?,
            held: Vec::new(),
            modifiers: NavigationModifiers::default(),
            velocity: DVec3::ZERO,
        })
    }

    /// A key went down (`pressed`) or up, with these modifiers.
    pub fn process_key_event(
        &mut self,
        key: NavigationKey,
        pressed: bool,
        modifiers: NavigationModifiers,
    ) {
        self.held.retain(|k| *k != key);
        if pressed {
            self.held.push(key);
        }
        self.modifiers = modifiers;
    }

    fn down(&self, k: NavigationKey) -> bool {
        self.held.contains(&k)
    }

    /// −1, 0 or +1 from a pair of keys.
    fn axis(&self, minus: NavigationKey, plus: NavigationKey) -> f64 {
        match (self.down(minus), self.down(plus)) {
            (true, false) => -1.0,
            (false, true) => 1.0,
            _ => 0.0,
        }
    }

    /// Moves the target for `dt` seconds of the keys held (Java skips gaps over 2 s).
    /// Returns whether the target moved.
    pub fn integrate(&mut self, dt: f64) -> Result<bool> {
        let dt = if (0.0..=2.0).contains(&dt) { dt } else { 0.0 };
        let idle = self.held.is_empty() && self.velocity == DVec3::ZERO;
        if (dt == 0.0 && !self.down(NavigationKey::Home)) || idle {
            return Ok(false);
        }
        let NavigationModifiers { shift, alt, meta } = self.modifiers;
        let (move_scale, turn_scale, size_scale) = match (shift, meta) {
            (true, false) => (3.0, 2.0, 4.0),
            (false, true) => (0.1, 0.1, 0.1),
            (true, true) => (0.3, 0.5, 0.1),
            (false, false) => (1.0, 1.0, 4.0),
        };
        use NavigationKey::*;
        // The direction each held key pushes in (target frame).
        let push = DVec3::new(
            if alt { self.axis(Left, Right) } else { 0.0 },
            if alt {
                self.axis(PageDown, PageUp)
            } else {
                0.0
            },
            self.axis(Up, Down),
        );
        for k in 0..3 {
            let v = self.velocity[k];
            if push[k] != 0.0 {
                // Accelerate towards the pushed direction up to the top speed.
                let top = MMX * move_scale;
                self.velocity[k] = (v + push[k] * MMX * move_scale * dt).clamp(-top, top);
            } else {
                // Brake to a stop without overshooting.
                let brake = MMX * dt;
                self.velocity[k] = if v.abs() <= brake {
                    0.0
                } else {
                    v - brake * v.signum()
                };
            }
        }
        let m = self.target.get_transform()?.matrix();
        let (scale, rotation, position) = m.to_scale_rotation_translation();
        let (mut scale, mut rotation, mut position) = (scale.x, rotation, position);
        // Left turns towards +Y rotation (to the left), PageUp towards −X (nose down), as
        // Java's quaternions do.
        let turn = |minus, plus| {
            if alt {
                0.0
            } else {
                -self.axis(minus, plus) * TURN * turn_scale * dt
            }
        };
        let (yaw, pitch) = (turn(Left, Right), turn(PageDown, PageUp));
        rotation =
            (rotation * DQuat::from_rotation_y(yaw) * DQuat::from_rotation_x(pitch)).normalize();
        position += rotation * (self.velocity * dt * scale);
        if self.down(Plus) {
            scale *= 1.0 + size_scale * dt;
        } else if self.down(Minus) {
            scale /= 1.0 + size_scale * dt;
        }
        let mut t = Transform3D::from_matrix(DMat4::from_scale_rotation_translation(
            DVec3::splat(scale),
            rotation,
            position,
        ));
        if self.down(Home) {
            self.velocity = DVec3::ZERO;
            t = self.home;
        }
        self.target.set_transform(&t)?;
        Ok(true)
    }
}
