//! Sound: `BackgroundSound` and `PointSound` (javax.media.j3d.Sound and its subclasses),
//! with their `MediaContainer`.
//!
//! j3d has no audio device: sound nodes are part of the scene graph (they can be built,
//! added, inspected and changed, with Java 3D's defaults and checks) but nothing plays.
//! SoundExample keeps its sounds so that its graph is the Java program's graph.

use crate::bounds::Bounds;
use crate::error::{J3dError, Result};
use crate::node::{Node, NodeKind, check_cap_state, node_handle};
use crate::vecmath::Point3f;

/// `javax.media.j3d.MediaContainer`: where a sound's samples come from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MediaContainer {
    url: String,
}

impl MediaContainer {
    /// `new MediaContainer(String path)`: the file is not read (there is no audio device).
    pub fn with_file(path: impl Into<String>) -> MediaContainer {
        MediaContainer { url: path.into() }
    }

    /// `getURLString()`.
    pub fn get_url_string(&self) -> &str {
        &self.url
    }
}

/// Everything a sound node holds.
#[derive(Clone, Debug, PartialEq)]
pub struct SoundValues {
    /// `setEnable` (false by default, as in Java 3D).
    pub enable: bool,
    /// `setSoundData`.
    pub sound_data: Option<MediaContainer>,
    /// `setInitialGain` (1).
    pub initial_gain: f32,
    /// `setLoop`: how often it repeats (0: once; `Sound::INFINITE_LOOPS`: for ever).
    pub loop_count: i32,
    /// `setSchedulingBounds` (`None`: never plays).
    pub scheduling_bounds: Option<Bounds>,
    /// A PointSound's position in its local coordinates; `None` for a BackgroundSound.
    pub position: Option<Point3f>,
}

node_handle!(
    /// `javax.media.j3d.Sound`: the setters BackgroundSound and PointSound share.
    Sound
);

impl Sound {
    /// `INFINITE_LOOPS`.
    pub const INFINITE_LOOPS: i32 = -1;
    /// `ALLOW_SOUND_DATA_WRITE`.
    pub const ALLOW_SOUND_DATA_WRITE: u32 = 13;
    /// `ALLOW_INITIAL_GAIN_WRITE`.
    pub const ALLOW_INITIAL_GAIN_WRITE: u32 = 15;
    /// `ALLOW_LOOP_WRITE`.
    pub const ALLOW_LOOP_WRITE: u32 = 17;
    /// `ALLOW_ENABLE_WRITE`.
    pub const ALLOW_ENABLE_WRITE: u32 = 23;
    /// `ALLOW_SCHEDULING_BOUNDS_WRITE`.
    pub const ALLOW_SCHEDULING_BOUNDS_WRITE: u32 = 25;
    /// PointSound's `ALLOW_POSITION_WRITE`.
    pub const ALLOW_POSITION_WRITE: u32 = 33;

    fn create(class: &'static str, position: Option<Point3f>) -> Sound {
        Sound(Node::create(
            class,
            NodeKind::Sound(SoundValues {
                enable: false,
                sound_data: None,
                initial_gain: 1.0,
                loop_count: 0,
                scheduling_bounds: None,
                position,
            }),
            // The READ bits Java 3D sets (each one below its WRITE bit).
            (1 << 12) | (1 << 14) | (1 << 16) | (1 << 22) | (1 << 24) | (1 << 32),
        ))
    }

    /// Everything the sound holds, without a capability check.
    pub fn values(&self) -> SoundValues {
        match &self.0.0.state.read().kind {
            NodeKind::Sound(s) => s.clone(),
            _ => unreachable!("a sound handle always holds a sound"),
        }
    }

    fn update(&self, bit: u32, method: &str, f: impl FnOnce(&mut SoundValues)) -> Result<()> {
        let mut s = self.0.0.state.write();
        check_cap_state(&s, self.0.0.class, bit, method)?;
        if let NodeKind::Sound(v) = &mut s.kind {
            f(v);
        }
        Ok(())
    }

    /// `setEnable(boolean)`.
    pub fn set_enable(&self, on: bool) -> Result<()> {
        self.update(Self::ALLOW_ENABLE_WRITE, "setEnable", |v| v.enable = on)
    }

    /// `setSoundData(MediaContainer)`.
    pub fn set_sound_data(&self, data: Option<MediaContainer>) -> Result<()> {
        self.update(Self::ALLOW_SOUND_DATA_WRITE, "setSoundData", |v| {
            v.sound_data = data
        })
    }

    /// `setInitialGain(float)`: a finite gain ≥ 0.
    pub fn set_initial_gain(&self, gain: f32) -> Result<()> {
        if !(gain >= 0.0 && gain.is_finite()) {
            return Err(J3dError::IllegalArgument(format!(
                "Sound.setInitialGain: {gain} is not a finite gain ≥ 0"
            )));
        }
        self.update(Self::ALLOW_INITIAL_GAIN_WRITE, "setInitialGain", |v| {
            v.initial_gain = gain
        })
    }

    /// `setLoop(int)`: repeats, or `INFINITE_LOOPS`.
    pub fn set_loop(&self, loop_count: i32) -> Result<()> {
        if loop_count < Self::INFINITE_LOOPS {
            return Err(J3dError::IllegalArgument(format!(
                "Sound.setLoop: {loop_count} is neither a count ≥ 0 nor INFINITE_LOOPS"
            )));
        }
        self.update(Self::ALLOW_LOOP_WRITE, "setLoop", |v| {
            v.loop_count = loop_count
        })
    }

    /// `setSchedulingBounds(Bounds)`.
    pub fn set_scheduling_bounds(&self, b: impl Into<Option<Bounds>>) -> Result<()> {
        let b = b.into();
        self.update(
            Self::ALLOW_SCHEDULING_BOUNDS_WRITE,
            "setSchedulingBounds",
            |v| v.scheduling_bounds = b,
        )
    }

    /// PointSound's `setPosition(Point3f)`; refused for a BackgroundSound.
    pub fn set_position(&self, p: Point3f) -> Result<()> {
        if !p.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "PointSound.setPosition: {p} is not a finite point"
            )));
        }
        if self.values().position.is_none() {
            return Err(J3dError::IllegalArgument(
                "setPosition: a BackgroundSound has no position".into(),
            ));
        }
        self.update(Self::ALLOW_POSITION_WRITE, "setPosition", |v| {
            v.position = Some(p)
        })
    }
}

/// `javax.media.j3d.BackgroundSound`: a sound heard the same everywhere.
pub struct BackgroundSound;

/// `javax.media.j3d.PointSound`: a sound at a point of the scene.
pub struct PointSound;

// The Java subclasses are one Sound handle here, so their constructors return that.
#[allow(clippy::new_ret_no_self)]
impl BackgroundSound {
    /// `new BackgroundSound()`: no data, gain 1, off.
    pub fn new() -> Sound {
        Sound::create("BackgroundSound", None)
    }

    /// `new BackgroundSound(MediaContainer, float initialGain)`.
    pub fn with_data(data: MediaContainer, initial_gain: f32) -> Result<Sound> {
        let s = Self::new();
        s.set_sound_data(Some(data))?;
        s.set_initial_gain(initial_gain)?;
        Ok(s)
    }
}

#[allow(clippy::new_ret_no_self)]
impl PointSound {
    /// `new PointSound()`: at the origin, no data, gain 1, off.
    pub fn new() -> Sound {
        Sound::create("PointSound", Some(Point3f::ZERO))
    }

    /// `new PointSound(MediaContainer, float initialGain, Point3f position)`.
    pub fn with_data(data: MediaContainer, initial_gain: f32, position: Point3f) -> Result<Sound> {
        let s = Self::new();
        s.set_sound_data(Some(data))?;
        s.set_initial_gain(initial_gain)?;
        s.set_position(position)?;
        Ok(s)
    }
}
