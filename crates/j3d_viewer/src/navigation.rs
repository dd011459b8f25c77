//! Input on the canvas that moves the view or goes to the example's own behaviours: drags
//! and the wheel to its OrbitBehavior, a click to its pick behaviour, right-button drags to
//! its PickTranslateBehavior, keys to its KeyNavigatorBehavior, and once a frame its
//! per-frame behaviours (collisions, keyboard motion). Each handler returns a [`Reaction`]:
//! whether the scene changed (a new picture is due) and what the status line says.

use crate::canvas::Shown;
use crate::scene::Scene;
use eframe::egui;
use j3d_lectures::interaction::{
    ClickBehavior, Drag, DragBehavior, FrameBehavior, KeyBehavior, Reaction,
};
use j3d_utils::behaviors::keyboard::{NavigationKey, NavigationModifiers};
use j3d_utils::behaviors::vp::{MouseButton, MouseEvent, OrbitBehavior};
use std::time::{Duration, Instant};

/// What navigation remembers from one frame to the next.
#[derive(Clone, Debug, Default)]
pub struct Navigation {
    /// Wheel movement not yet a whole notch.
    wheel: f32,
    /// When the example's per-frame behaviours last ran.
    last_frame: Option<Instant>,
    /// Where the current right-button drag started (canvas pixels).
    drag_start: Option<[u32; 2]>,
}

impl Navigation {
    /// A right-button drag for an example with a PickTranslateBehavior (`f`); `None` when
    /// the input is not one.
    pub fn right_drag(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        f: Option<DragBehavior>,
        scene: Option<&Scene>,
        shown: Option<&Shown>,
    ) -> Option<Reaction> {
        let (Some(f), Some(scene), Some(shown)) = (f, scene, shown) else {
            return None;
        };
        let rect = response.rect;
        let secondary = egui::PointerButton::Secondary;
        let press = ui.input(|i| i.pointer.press_origin());
        let drag = if response.drag_started_by(secondary) {
            press
                .and_then(|p| shown.pixel_at(ui, rect, p))
                .map(Drag::Pressed)
        } else if response.dragged_by(secondary) {
            response
                .interact_pointer_pos()
                .and_then(|p| shown.pixel_at(ui, rect, p))
                .map(Drag::Moved)
        } else if response.drag_stopped_by(secondary) {
            Some(Drag::Released)
        } else {
            None
        }?;
        // The half of a split canvas the drag started in is the canvas.
        let start = match drag {
            Drag::Pressed(p) => p,
            _ => self.drag_start.unwrap_or([0, 0]),
        };
        let (_, size) = shown.canvas_of(start);
        let shift = shown.shift_of(start[0]);
        let drag = match drag {
            Drag::Pressed(p) => Drag::Pressed([shift.apply(p[0]), p[1]]),
            Drag::Moved(p) => Drag::Moved([shift.apply(p[0]), p[1]]),
            Drag::Released => Drag::Released,
        };
        if let Drag::Pressed(_) = drag {
            self.drag_start = Some(start);
        }
        Some(Reaction {
            changed: true,
            message: f(&scene.universe, drag, size).err().map(|e| e.to_string()),
        })
    }

    /// Drags and the wheel, to the example's OrbitBehavior (`orbit`, if it has one).
    pub fn orbit(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        shown: Option<&Shown>,
        orbit: Option<&mut OrbitBehavior>,
    ) -> Reaction {
        let rect = response.rect;
        let pixel_at = |p| shown.and_then(|s| s.pixel_at(ui, rect, p));
        let (press, modifiers) = ui.input(|i| (i.pointer.press_origin(), i.modifiers));
        let mut events = Vec::new();
        if response.drag_started()
            && let Some([x, y]) = press.and_then(pixel_at)
        {
            events.push(MouseEvent::Pressed {
                x: x as i32,
                y: y as i32,
            });
        }
        if response.dragged()
            && let Some(pos) = response.interact_pointer_pos()
        {
            // In pixels of the picture, as the press (an enlarged picture counts its own).
            let ppp = ui.ctx().pixels_per_point();
            let d = (pos - rect.min) / shown.map_or(1.0 / ppp, |s| s.points_per_pixel(ppp));
            let button = if response.dragged_by(egui::PointerButton::Secondary) {
                MouseButton::Right
            } else if response.dragged_by(egui::PointerButton::Middle) {
                MouseButton::Middle
            } else {
                MouseButton::Left
            };
            events.push(MouseEvent::Dragged {
                x: d.x.floor() as i32,
                y: d.y.floor() as i32,
                button,
                alt: modifiers.alt,
                meta: modifiers.mac_cmd,
            });
        }
        if response.hovered() {
            // Wheel notches: one line is one notch; pixel-precise wheels count 50 points.
            let scroll: f32 = ui.input(|i| {
                i.events
                    .iter()
                    .map(|e| match e {
                        egui::Event::MouseWheel { unit, delta, .. } => match unit {
                            egui::MouseWheelUnit::Line => delta.y,
                            egui::MouseWheelUnit::Point => delta.y / 50.0,
                            egui::MouseWheelUnit::Page => delta.y * 3.0,
                        },
                        _ => 0.0,
                    })
                    .sum()
            });
            self.wheel += scroll;
            let notches = self.wheel.trunc();
            if notches != 0.0 {
                self.wheel -= notches;
                // egui counts up (away from the user) as positive, AWT the other way.
                events.push(MouseEvent::Wheel {
                    rotation: -notches as i32,
                });
            }
        }
        let mut reaction = Reaction::default();
        if events.is_empty() {
            return reaction;
        }
        let Some(orbit) = orbit else {
            return reaction;
        };
        for e in events {
            if let Err(e) = orbit.process_mouse_event(e) {
                reaction.message = Some(e.to_string());
            }
        }
        reaction.changed = true;
        reaction
    }

    /// The example's per-frame behaviours (`f`), before drawing, at animation time `time_ms`.
    pub fn frame_behaviours(
        &mut self,
        ctx: &egui::Context,
        f: Option<FrameBehavior>,
        scene: Option<&Scene>,
        time_ms: f64,
    ) -> Reaction {
        let (Some(f), Some(scene)) = (f, scene) else {
            return Reaction::default();
        };
        let now = Instant::now();
        let dt = self
            .last_frame
            .map_or(0.0, |t| now.duration_since(t).as_secs_f64());
        self.last_frame = Some(now);
        let reaction = f(&scene.universe, time_ms, dt).unwrap_or_else(|e| Reaction {
            changed: false,
            message: Some(e.to_string()),
        });
        // Keep the behaviours running (keys held, collisions) even when nothing plays.
        ctx.request_repaint_after(Duration::from_millis(16));
        reaction
    }
}

/// A click at canvas pixel `at` on an example with a pick behaviour (`f`: InteractionTest,
/// …): the behaviour runs at animation time `time_ms` and its message is the status line.
pub fn pick(
    f: Option<ClickBehavior>,
    scene: Option<&Scene>,
    shown: Option<&Shown>,
    at: [u32; 2],
    time_ms: f64,
) -> Reaction {
    let (Some(on_click), Some(scene), Some(shown)) = (f, scene, shown) else {
        return Reaction::default();
    };
    let (at, size) = shown.canvas_of(at);
    Reaction {
        changed: true,
        message: Some(match on_click(&scene.universe, at, size, time_ms) {
            Ok(message) => message,
            Err(e) => e.to_string(),
        }),
    }
}

/// Key presses and releases for an example with a KeyNavigatorBehavior (`f`; not while a
/// text field or a value being typed has the keyboard).
pub fn keys(ctx: &egui::Context, f: Option<KeyBehavior>, scene: Option<&Scene>) -> Reaction {
    let mut reaction = Reaction::default();
    let (Some(f), Some(scene)) = (f, scene) else {
        return reaction;
    };
    if ctx.egui_wants_keyboard_input() {
        return reaction;
    }
    let events = ctx.input(|i| i.events.clone());
    for e in events {
        if let egui::Event::Key {
            key,
            pressed,
            repeat: false,
            modifiers,
            ..
        } = e
            && let Some(k) = navigation_key(key)
        {
            let m = NavigationModifiers {
                shift: modifiers.shift,
                alt: modifiers.alt,
                meta: modifiers.mac_cmd,
            };
            f(&scene.universe, k, pressed, m);
            reaction.changed = true;
        }
    }
    reaction
}

/// The KeyNavigatorBehavior key of an egui key.
fn navigation_key(key: egui::Key) -> Option<NavigationKey> {
    Some(match key {
        egui::Key::ArrowUp => NavigationKey::Up,
        egui::Key::ArrowDown => NavigationKey::Down,
        egui::Key::ArrowLeft => NavigationKey::Left,
        egui::Key::ArrowRight => NavigationKey::Right,
        egui::Key::PageUp => NavigationKey::PageUp,
        egui::Key::PageDown => NavigationKey::PageDown,
        egui::Key::Equals => NavigationKey::Home,
        egui::Key::Plus => NavigationKey::Plus,
        egui::Key::Minus => NavigationKey::Minus,
        _ => return None,
    })
}
