//! `com.sun.j3d.utils.behaviors.vp`: behaviours that move the view platform.
//!
//! [`OrbitBehavior`] orbits the viewer around a centre of rotation, with Java 3D's mouse
//! mapping and factors (JAVA3D-REFERENCE.md §7, EXAMPLES-SPEC.md §1.2):
//!
//! | mouse                          | action    | per pixel of motion               |
//! |--------------------------------|-----------|-----------------------------------|
//! | left drag                      | rotate    | 0.01 rad × rotation factor        |
//! | right drag (AWT: Meta + left)  | translate | 0.01 units × translation factor   |
//! | middle drag (AWT: Alt + left)  | zoom      | 0.01 units × zoom factor          |
//! | wheel                          | zoom      | one notch = 50 pixels of zoom     |
//!
//! The view platform's transform is `T(c) · R · T(o)`: the viewer sits at offset `o` (in
//! its own rotated frame) from the centre `c` and looks along its own −Z. A drag of
//! (dx, dy) pixels turns `R` to `R · Rx(dy·0.01) · Ry(dx·0.01)`, so the *viewer* moves: the
//! scene seems to turn the other way, as in Java 3D.

use glam::{DMat3, DMat4, DVec3};
use j3d_core::{J3dError, Result, Transform3D, TransformGroup};

/// A mouse button, as the viewer's window reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MouseButton {
    /// The left (primary) button.
    Left,
    /// The middle button (AWT reports it as Alt + button 1).
    Middle,
    /// The right (secondary) button (AWT reports it as Meta + button 1).
    Right,
}

/// The mouse events OrbitBehavior wakes up on, in canvas pixels (y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MouseEvent {
    /// A button went down at (x, y).
    Pressed {
        /// Column.
        x: i32,
        /// Row.
        y: i32,
    },
    /// The mouse moved to (x, y) with `button` held, and the Alt and Meta keys as given.
    Dragged {
        /// Column.
        x: i32,
        /// Row.
        y: i32,
        /// The button held.
        button: MouseButton,
        /// Alt is down.
        alt: bool,
        /// Meta is down.
        meta: bool,
    },
    /// The wheel turned by `rotation` notches (positive: towards the user, as AWT counts).
    Wheel {
        /// Notches.
        rotation: i32,
    },
}

/// What a drag does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Action {
    Rotate,
    Translate,
    Zoom,
}

/// `com.sun.j3d.utils.behaviors.vp.OrbitBehavior`: mouse navigation of the view platform.
///
/// ```
/// # use j3d_utils::universe::SimpleUniverse;
/// # use j3d_utils::behaviors::vp::{MouseButton, MouseEvent, OrbitBehavior};
/// let u = SimpleUniverse::new().unwrap();
/// u.get_viewing_platform().set_nominal_viewing_transform().unwrap();
/// let mut orbit = OrbitBehavior::new(0);
/// u.get_viewing_platform().set_view_platform_behavior(&mut orbit).unwrap();
/// orbit.process_mouse_event(MouseEvent::Pressed { x: 0, y: 0 }).unwrap();
/// let drag = MouseEvent::Dragged { x: 100, y: 0, button: MouseButton::Left, alt: false, meta: false };
/// orbit.process_mouse_event(drag).unwrap();
/// // 100 pixels turned the viewer by 1 radian about the centre (0, 0, 0).
/// let eye = u.get_viewing_platform().get_view_platform_transform().get_transform().unwrap()
///     .transform_point([0.0, 0.0, 0.0]);
/// assert!((eye.x - 2.41421356 * 1f64.sin()).abs() < 1e-6);
/// ```
#[derive(Clone, Debug)]
pub struct OrbitBehavior {
    target: Option<TransformGroup>,
    rotate_enabled: bool,
    translate_enabled: bool,
    zoom_enabled: bool,
    reverse_rotate: bool,
    reverse_translate: bool,
    reverse_zoom: bool,
    stop_zoom: bool,
    proportional_zoom: bool,
    rot_factors: (f64, f64),
    trans_factors: (f64, f64),
    zoom_factor: f64,
    wheel_zoom_factor: f64,
    min_radius: f64,
    center: DVec3,
    /// The viewer's orientation R.
    rotation: DMat3,
    /// The offset o from the centre, in the rotated frame (without the zoom).
    offset: DVec3,
    distance: f64,
    start_distance: f64,
    /// The transform last written, to notice when someone else moved the platform.
    written: Option<DMat4>,
    mouse: (i32, i32),
}

/// Radians per pixel at factor 1.
const NOMINAL_ROT_FACTOR: f64 = 0.01;
/// Units per pixel at factor 1.
const NOMINAL_TRANS_FACTOR: f64 = 0.01;
/// Units per pixel at factor 1.
const NOMINAL_ZOOM_FACTOR: f64 = 0.01;
/// Per cent of the distance per pixel at factor 1 (PROPORTIONAL_ZOOM).
const NOMINAL_PZOOM_FACTOR: f64 = 1.0;

impl OrbitBehavior {
    /// Rotation follows the mouse the other way.
    pub const REVERSE_ROTATE: i32 = 0x010;
    /// Translation follows the mouse the other way.
    pub const REVERSE_TRANSLATE: i32 = 0x020;
    /// Zoom follows the mouse the other way.
    pub const REVERSE_ZOOM: i32 = 0x040;
    /// All three reversed.
    pub const REVERSE_ALL: i32 = 0x070;
    /// Zooming in stops at the minimum radius.
    pub const STOP_ZOOM: i32 = 0x100;
    /// No rotation.
    pub const DISABLE_ROTATE: i32 = 0x200;
    /// No translation.
    pub const DISABLE_TRANSLATE: i32 = 0x400;
    /// No zoom.
    pub const DISABLE_ZOOM: i32 = 0x800;
    /// Zoom by a share of the distance to the centre instead of fixed steps.
    pub const PROPORTIONAL_ZOOM: i32 = 0x1000;

    /// `new OrbitBehavior(canvas, flags)`: not yet attached (see
    /// [`ViewingPlatform::set_view_platform_behavior`](crate::universe::ViewingPlatform::set_view_platform_behavior)).
    pub fn new(flags: i32) -> OrbitBehavior {
        let has = |f: i32| flags & f != 0;
        OrbitBehavior {
            target: None,
            rotate_enabled: !has(Self::DISABLE_ROTATE),
            translate_enabled: !has(Self::DISABLE_TRANSLATE),
            zoom_enabled: !has(Self::DISABLE_ZOOM),
            reverse_rotate: has(Self::REVERSE_ROTATE),
            reverse_translate: has(Self::REVERSE_TRANSLATE),
            reverse_zoom: has(Self::REVERSE_ZOOM),
            stop_zoom: has(Self::STOP_ZOOM),
            proportional_zoom: has(Self::PROPORTIONAL_ZOOM),
            rot_factors: (1.0, 1.0),
            trans_factors: (1.0, 1.0),
            zoom_factor: 1.0,
            wheel_zoom_factor: 50.0,
            min_radius: 0.0,
            center: DVec3::ZERO,
            rotation: DMat3::IDENTITY,
            offset: DVec3::ZERO,
            distance: 0.0,
            start_distance: 0.0,
            written: None,
            mouse: (0, 0),
        }
    }

    /// Attaches the behaviour to the view platform's TransformGroup and takes its current
    /// transform as the starting point (what `ViewingPlatform.setViewPlatformBehavior`
    /// arranges in Java 3D).
    pub(crate) fn attach(&mut self, target: &TransformGroup) -> Result<()> {
        self.target = Some(target.clone());
        self.reset_view()?;
        self.integrate()
    }

    /// `setRotFactors(x, y)`: radians per pixel are `0.01 · factor`.
    pub fn set_rot_factors(&mut self, x: f64, y: f64) -> Result<()> {
        self.rot_factors = (finite("rotation factor", x)?, finite("rotation factor", y)?);
        Ok(())
    }

    /// `setTransFactors(x, y)`: units per pixel are `0.01 · factor`.
    pub fn set_trans_factors(&mut self, x: f64, y: f64) -> Result<()> {
        self.trans_factors = (
            finite("translation factor", x)?,
            finite("translation factor", y)?,
        );
        Ok(())
    }

    /// `setZoomFactor(z)`: units per pixel are `0.01 · z` (with PROPORTIONAL_ZOOM, `z` per
    /// cent of the distance).
    pub fn set_zoom_factor(&mut self, z: f64) -> Result<()> {
        self.zoom_factor = finite("zoom factor", z)?;
        Ok(())
    }

    /// `setMinRadius(r)`: how close STOP_ZOOM and PROPORTIONAL_ZOOM let the viewer come.
    pub fn set_min_radius(&mut self, r: f64) -> Result<()> {
        if !(r >= 0.0 && r.is_finite()) {
            return Err(J3dError::IllegalArgument(format!(
                "OrbitBehavior.setMinRadius: {r} is not a finite radius ≥ 0"
            )));
        }
        self.min_radius = r;
        Ok(())
    }

    /// `setRotationCenter(p)`: the viewer keeps its place and from now on orbits `p`.
    pub fn set_rotation_center(&mut self, p: impl Into<DVec3>) -> Result<()> {
        let p = p.into();
        if !p.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "OrbitBehavior.setRotationCenter: {p} is not a finite point"
            )));
        }
        self.offset += self.rotation.transpose() * (self.center - p);
        self.center = p;
        Ok(())
    }

    /// `getRotationCenter()`.
    pub fn get_rotation_center(&self) -> DVec3 {
        self.center
    }

    /// `setRotateEnable`, `setTranslateEnable`, `setZoomEnable` in one.
    pub fn set_enables(&mut self, rotate: bool, translate: bool, zoom: bool) {
        (
            self.rotate_enabled,
            self.translate_enabled,
            self.zoom_enabled,
        ) = (rotate, translate, zoom);
    }

    /// Takes the platform's current transform as the new starting point.
    pub fn reset_view(&mut self) -> Result<()> {
        let target = self.target.as_ref().ok_or_else(|| {
            J3dError::IllegalState("OrbitBehavior: not installed on a ViewingPlatform".into())
        })?;
        let m = target.get_transform()?.matrix();
        let (_, rotation, translation) = m.to_scale_rotation_translation();
        self.rotation = DMat3::from_quat(rotation);
        let center_to_view = translation - self.center;
        self.distance = center_to_view.length();
        self.start_distance = self.distance;
        self.offset = self.rotation.transpose() * center_to_view;
        self.written = Some(m);
        Ok(())
    }

    /// Handles one mouse event and moves the platform (AWT's `processMouseEvent`).
    pub fn process_mouse_event(&mut self, e: MouseEvent) -> Result<()> {
        if let MouseEvent::Pressed { x, y } = e {
            self.mouse = (x, y);
            return Ok(());
        }
        self.pick_up_outside_changes()?;
        let (mut long, mut lat) = (0.0, 0.0);
        match e {
            MouseEvent::Pressed { .. } => {}
            MouseEvent::Dragged {
                x,
                y,
                button,
                alt,
                meta,
            } => {
                let (dx, dy) = ((x - self.mouse.0) as f64, (y - self.mouse.1) as f64);
                self.mouse = (x, y);
                match self.action(button, alt, meta) {
                    Some(Action::Rotate) => {
                        let s = if self.reverse_rotate { -1.0 } else { 1.0 };
                        long = s * dx * NOMINAL_ROT_FACTOR * self.rot_factors.0;
                        lat = s * dy * NOMINAL_ROT_FACTOR * self.rot_factors.1;
                    }
                    Some(Action::Translate) => {
                        let s = if self.reverse_translate { -1.0 } else { 1.0 };
                        self.offset.x += s * dx * NOMINAL_TRANS_FACTOR * self.trans_factors.0;
                        self.offset.y -= s * dy * NOMINAL_TRANS_FACTOR * self.trans_factors.1;
                    }
                    Some(Action::Zoom) => self.zoom(dy),
                    None => return Ok(()),
                }
            }
            MouseEvent::Wheel { rotation } => {
                if !self.zoom_enabled {
                    return Ok(());
                }
                // Whole pixels, as Java truncates `rotation · wheelZoomFactor` to an int.
                self.zoom((rotation as f64 * self.wheel_zoom_factor).trunc());
            }
        }
        self.turn(long, lat);
        self.integrate()
    }

    /// The action of a drag: Java 3D's mapping with AWT's view of the buttons (middle =
    /// Alt, right = Meta).
    fn action(&self, button: MouseButton, alt: bool, meta: bool) -> Option<Action> {
        let alt = alt || button == MouseButton::Middle;
        let meta = meta || button == MouseButton::Right;
        match (alt, meta) {
            (false, false) if self.rotate_enabled => Some(Action::Rotate),
            (true, false) if self.zoom_enabled => Some(Action::Zoom),
            (false, true) if self.translate_enabled => Some(Action::Translate),
            _ => None,
        }
    }

    /// Zoom by `pixels` of mouse motion (positive: away from the centre).
    fn zoom(&mut self, pixels: f64) {
        let s = if self.reverse_zoom { -1.0 } else { 1.0 };
        let step = if self.proportional_zoom {
            NOMINAL_PZOOM_FACTOR * self.zoom_factor * pixels * self.distance / 100.0
        } else {
            NOMINAL_ZOOM_FACTOR * self.zoom_factor * pixels
        };
        let d = self.distance + s * step;
        self.distance = if (self.proportional_zoom || self.stop_zoom) && d <= self.min_radius {
            self.min_radius
        } else {
            d
        };
    }

    /// Starts again from the platform's transform when someone else moved it (Java 3D
    /// notices this only after applying the event, and so loses that event's motion).
    fn pick_up_outside_changes(&mut self) -> Result<()> {
        let target = self.target.as_ref().ok_or_else(|| {
            J3dError::IllegalState("OrbitBehavior: not installed on a ViewingPlatform".into())
        })?;
        if Some(target.get_transform()?.matrix()) != self.written {
            self.reset_view()?;
        }
        Ok(())
    }

    /// `R ← R · Rx(lat) · Ry(long)`.
    fn turn(&mut self, long: f64, lat: f64) {
        self.rotation = self.rotation * DMat3::from_rotation_x(lat) * DMat3::from_rotation_y(long);
    }

    /// Writes `T(c) · R · T(o + (0, 0, distance − start))` to the platform.
    fn integrate(&mut self) -> Result<()> {
        let Some(target) = &self.target else {
            return Ok(());
        };
        let zoomed = self.offset + DVec3::new(0.0, 0.0, self.distance - self.start_distance);
        let m = DMat4::from_translation(self.center)
            * DMat4::from_mat3(self.rotation)
            * DMat4::from_translation(zoomed);
        target.set_transform(&Transform3D::from_matrix(m))?;
        self.written = Some(target.get_transform()?.matrix());
        Ok(())
    }
}

fn finite(what: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(J3dError::IllegalArgument(format!(
            "OrbitBehavior: the {what} {v} is not finite"
        )))
    }
}
