//! The animation clock: the time the picture shows, whether it plays, and the timeline bar's
//! Play, Pause and Step buttons and time slider. Time is an input of the renderer, so the
//! clock only decides which moment is shown.

use eframe::egui;
use std::time::Instant;

/// How long one press of "Step" advances the animation, in milliseconds.
pub const STEP_MS: f64 = 100.0;
/// The end of the time slider when the example has no alpha to measure it by, in ms.
pub const MAX_TIME_MS: f64 = 20_000.0;

/// The animation clock.
#[derive(Clone, Debug)]
pub struct Playback {
    time_ms: f64,
    playing: bool,
    /// Whether the animation loops over its timeline. An interactive example's clicks and
    /// collisions start alphas at "now", and going back would undo them: its clock runs on,
    /// and its timeline grows with it.
    wraps: bool,
    /// When the clock last advanced while playing.
    last_tick: Option<Instant>,
}

impl Playback {
    /// A clock at t = 0, playing or paused, looping over the timeline when `wraps`.
    pub fn new(playing: bool, wraps: bool) -> Playback {
        Playback {
            time_ms: 0.0,
            playing,
            wraps,
            last_tick: None,
        }
    }

    /// The animation time in milliseconds.
    pub fn time_ms(&self) -> f64 {
        self.time_ms
    }

    /// Whether the clock runs.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// Starts the clock.
    pub fn play(&mut self) {
        self.playing = true;
    }

    /// Play or Pause.
    pub fn toggle(&mut self) {
        self.playing = !self.playing;
    }

    /// The end of the time slider: the example's Alpha timeline (`None` before the example
    /// arrived); for a clock that does not loop, at least the time itself.
    pub fn timeline_ms(&self, timeline: Option<f64>) -> f64 {
        let end = timeline.unwrap_or(MAX_TIME_MS);
        if self.wraps {
            end
        } else {
            end.max(self.time_ms)
        }
    }

    /// Moves the clock to `t` on `timeline`: a looping clock wraps past the end (and before
    /// the start), one that does not loop runs on.
    fn set(&mut self, t: f64, timeline: Option<f64>) {
        let end = timeline.unwrap_or(MAX_TIME_MS);
        self.time_ms = if self.wraps && end > 0.0 && !(0.0..=end).contains(&t) {
            t.rem_euclid(end)
        } else {
            t.max(0.0)
        };
    }

    /// Pauses and moves the clock `steps` steps of [`STEP_MS`] (back when negative).
    pub fn step(&mut self, steps: f64, timeline: Option<f64>) {
        self.playing = false;
        self.set(self.time_ms + steps * STEP_MS, timeline);
    }

    /// Advances the clock by the wall-clock time since the last tick while playing, looping
    /// over `timeline` (the example's Alpha timeline) if the clock wraps.
    pub fn tick(&mut self, timeline: Option<f64>) {
        let now = Instant::now();
        if self.playing {
            if let Some(last) = self.last_tick {
                let t = self.time_ms + now.duration_since(last).as_secs_f64() * 1e3;
                self.set(t, timeline);
            }
            self.last_tick = Some(now);
        } else {
            self.last_tick = None;
        }
    }

    /// Play or Pause, Step and the time slider over [0, `timeline_ms`], filling the width
    /// of `ui`; disabled (not hidden, so that nothing moves) when the example does not
    /// animate.
    pub fn ui(&mut self, ui: &mut egui::Ui, timeline: Option<f64>, animated: bool) {
        ui.add_enabled_ui(animated, |ui| {
            ui.horizontal(|ui| {
                let label = if self.playing { "Pause" } else { "Play" };
                if ui
                    .add_sized([52.0, 20.0], egui::Button::new(label))
                    .on_hover_text("play or pause the animation (Space)")
                    .on_disabled_hover_text("this example does not animate")
                    .clicked()
                {
                    self.toggle();
                }
                if ui
                    .button("Step")
                    .on_hover_text(format!(
                        "pause and go {STEP_MS:.0} ms on (the Right arrow key; Left goes back)"
                    ))
                    .clicked()
                {
                    self.step(1.0, timeline);
                }
                let end = self.timeline_ms(timeline);
                let mut t = self.time_ms;
                // The slider takes the width left beside its value and label.
                ui.spacing_mut().slider_width = (ui.available_width() - 150.0).max(80.0);
                let slider = egui::Slider::new(&mut t, 0.0..=end)
                    .text("time (ms)")
                    // Shown in whole milliseconds, but never rounded: the slider must not
                    // change the time by itself.
                    .custom_formatter(|v, _| format!("{v:.0}"));
                if ui
                    .add(slider)
                    .on_hover_text(format!(
                        "the animation time: 0 to {end:.0} ms, the example's Alpha timeline{}",
                        if self.wraps {
                            " (playback loops over it)"
                        } else {
                            " (it grows as the clock runs on)"
                        }
                    ))
                    .changed()
                {
                    self.playing = false;
                    self.time_ms = t;
                }
            });
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_looping_clock_wraps_at_the_end_of_its_timeline_and_step_goes_on_there() {
        let mut p = Playback::new(false, true);
        p.set(3950.0, Some(4000.0));
        p.step(1.0, Some(4000.0));
        assert_eq!(p.time_ms(), 50.0);
        assert_eq!(p.timeline_ms(Some(4000.0)), 4000.0);
        p.step(-1.0, Some(4000.0));
        assert_eq!(p.time_ms(), 3950.0);
        // At exactly the end, Step moves too.
        p.set(4000.0, Some(4000.0));
        p.step(1.0, Some(4000.0));
        assert_eq!(p.time_ms(), 100.0);
    }

    #[test]
    fn a_clock_that_does_not_loop_runs_on_and_its_timeline_grows() {
        let mut p = Playback::new(false, false);
        p.set(3950.0, Some(4000.0));
        p.step(1.0, Some(4000.0));
        assert_eq!(p.time_ms(), 4050.0);
        assert_eq!(p.timeline_ms(Some(4000.0)), 4050.0);
        p.set(0.0, Some(4000.0));
        p.step(-1.0, Some(4000.0));
        assert_eq!(p.time_ms(), 0.0);
    }
}
