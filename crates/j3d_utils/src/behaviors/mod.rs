//! `com.sun.j3d.utils.behaviors`: navigation driven by the mouse.
//!
//! * [`vp`] has the OrbitBehavior the lecture examples install on their viewing platform.

pub mod vp;
