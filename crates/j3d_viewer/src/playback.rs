//! The animation clock: the time the picture shows, whether it plays, and the toolbar's Play,
//! Pause and Step buttons and time slider. Time is an input of the renderer, so the clock
//! only decides which moment is shown.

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
    /// When the clock last advanced while playing.
    last_tick: Option<Instant>,
}

impl Playback {
    /// A clock at t = 0, playing or paused.
    pub fn new(playing: bool) -> Playback {
        Playback {
            time_ms: 0.0,
            playing,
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

    /// The end of the time slider: the example's Alpha timeline (`None` before the example
    /// arrived), or the time itself once an interactive example's clock ran past it.
    pub fn timeline_ms(&self, timeline: Option<f64>) -> f64 {
        // An interactive example's clock runs on past it (see `tick`).
        timeline.unwrap_or(MAX_TIME_MS).max(self.time_ms)
    }

    /// Advances the clock by the wall-clock time since the last tick while playing; `wraps`
    /// says whether the animation may loop over `timeline` (the example's Alpha timeline).
    pub fn tick(&mut self, timeline: Option<f64>, wraps: bool) {
        let now = Instant::now();
        if self.playing {
            if let Some(last) = self.last_tick {
                self.time_ms += now.duration_since(last).as_secs_f64() * 1e3;
                // The animation loops over its timeline, except where the user's clicks and
                // collisions start alphas at "now": going back would undo them.
                if self.time_ms > self.timeline_ms(timeline) && wraps {
                    self.time_ms = 0.0;
                }
            }
            self.last_tick = Some(now);
        } else {
            self.last_tick = None;
        }
    }

    /// Play or Pause, Step and the time slider over [0, `timeline_ms`], in the toolbar.
    pub fn ui(&mut self, ui: &mut egui::Ui, timeline: Option<f64>) {
        let label = if self.playing { "Pause" } else { "Play" };
        if ui.button(label).clicked() {
            self.playing = !self.playing;
        }
        if ui.button("Step").clicked() {
            self.playing = false;
            self.time_ms = (self.time_ms + STEP_MS).min(self.timeline_ms(timeline));
        }
        let mut t = self.time_ms;
        let slider = egui::Slider::new(&mut t, 0.0..=self.timeline_ms(timeline))
            .text("time (ms)")
            // Shown in whole milliseconds, but never rounded: the slider must not
            // change the time by itself.
            .custom_formatter(|v, _| format!("{v:.0}"));
        if ui.add(slider).changed() {
            self.playing = false;
            self.time_ms = t;
        }
    }
}
