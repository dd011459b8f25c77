//! `com.sun.j3d.utils.behaviors`: navigation driven by the mouse.
//!
//! * [`vp`] has the OrbitBehavior the lecture examples install on their viewing platform.
//! * [`keyboard`] has the KeyNavigatorBehavior of CollisionExample.

pub mod keyboard;
pub mod vp;
