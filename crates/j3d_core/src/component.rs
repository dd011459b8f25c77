//! The machinery shared by every `NodeComponent` (Appearance, Material, geometry, …):
//! a handle that is cheap to clone like a Java reference, capability bits, and the
//! live/compiled state that makes those bits binding.

use crate::error::{J3dError, Result};
use parking_lot::{RwLock, RwLockReadGuard, RwLockWriteGuard};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};

/// A node component's shared state: its data behind a lock plus its capability bits.
pub(crate) struct ComponentCell<T> {
    caps: AtomicU64,
    /// How many live nodes use this component (directly or through an Appearance); it is
    /// live while the count is above zero, as in Java 3D.
    live: AtomicUsize,
    compiled: AtomicBool,
    /// How many times the data was opened for writing: renderers compare it to tell whether
    /// what they derived from the component (a converted texture) is still good.
    changes: AtomicU64,
    class: &'static str,
    data: RwLock<T>,
}

/// The handle every node component type wraps: `Arc<ComponentCell<T>>`.
pub(crate) struct Component<T>(pub(crate) Arc<ComponentCell<T>>);

impl<T> Clone for Component<T> {
    fn clone(&self) -> Self {
        Self(self.0.clone())
    }
}

impl<T> Component<T> {
    /// A new component of Java class `class` holding `data`, with the given default
    /// capability bits (the READ bits Java 3D 1.4+ sets in every constructor).
    pub(crate) fn new(class: &'static str, data: T, default_caps: u64) -> Self {
        Self(Arc::new(ComponentCell {
            caps: AtomicU64::new(default_caps),
            live: AtomicUsize::new(0),
            compiled: AtomicBool::new(false),
            changes: AtomicU64::new(0),
            class,
            data: RwLock::new(data),
        }))
    }

    /// Sets every capability bit, even when live or compiled (see [`crate::inspect`]).
    pub(crate) fn unlock(&self) {
        self.0.caps.store(u64::MAX, Ordering::Relaxed);
    }

    /// Reads the data without any capability check (the renderer's access).
    pub(crate) fn read(&self) -> RwLockReadGuard<'_, T> {
        self.0.data.read()
    }

    /// Writes the data without a capability check (constructors and internal caches).
    pub(crate) fn write_unchecked(&self) -> RwLockWriteGuard<'_, T> {
        // Counted once the lock is held: whoever reads the new count and then the data
        // reads the new data (a reader that sees the old count converts again next time).
        let guard = self.0.data.write();
        self.0.changes.fetch_add(1, Ordering::Release);
        guard
    }

    /// Writes the data after checking capability `bit` when the component is live or
    /// compiled; `method` names the Java method in the error message.
    pub(crate) fn write_checked(&self, bit: u32, method: &str) -> Result<RwLockWriteGuard<'_, T>> {
        self.check(bit, method)?;
        Ok(self.write_unchecked())
    }

    /// Reads the data after checking capability `bit` when the component is live or compiled.
    pub(crate) fn read_checked(&self, bit: u32, method: &str) -> Result<RwLockReadGuard<'_, T>> {
        self.check(bit, method)?;
        Ok(self.0.data.read())
    }

    fn check(&self, bit: u32, method: &str) -> Result<()> {
        if self.is_live_or_compiled() && !self.get_capability(bit) {
            return Err(J3dError::CapabilityNotSet(format!(
                "{}.{method}: capability bit {bit} is not set on this live or compiled object",
                self.0.class
            )));
        }
        Ok(())
    }

    pub(crate) fn is_live_or_compiled(&self) -> bool {
        self.is_live() || self.0.compiled.load(Ordering::Relaxed)
    }

    pub(crate) fn is_live(&self) -> bool {
        self.live_count() > 0
    }

    pub(crate) fn live_count(&self) -> usize {
        self.0.live.load(Ordering::Relaxed)
    }

    /// Adds `n` live users (or, with `live = false`, removes them).
    pub(crate) fn adjust_live(&self, n: usize, live: bool) {
        if live {
            self.0.live.fetch_add(n, Ordering::Relaxed);
        } else {
            let before = self.0.live.fetch_sub(n, Ordering::Relaxed);
            debug_assert!(before >= n, "{n} live users removed from {before}");
        }
    }

    pub(crate) fn set_compiled(&self) {
        self.0.compiled.store(true, Ordering::Relaxed);
    }

    pub(crate) fn get_capability(&self, bit: u32) -> bool {
        bit < 64 && self.0.caps.load(Ordering::Relaxed) & (1 << bit) != 0
    }

    pub(crate) fn set_capability(&self, bit: u32, on: bool) -> Result<()> {
        if self.is_live_or_compiled() {
            return Err(J3dError::RestrictedAccess(
                "Cannot modify capability bits on a live or compiled object".into(),
            ));
        }
        if bit >= 64 {
            return Err(J3dError::IllegalArgument(format!(
                "capability bit {bit} is not in 0..63"
            )));
        }
        if on {
            self.0.caps.fetch_or(1 << bit, Ordering::Relaxed);
        } else {
            self.0.caps.fetch_and(!(1 << bit), Ordering::Relaxed);
        }
        Ok(())
    }

    pub(crate) fn ptr_eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }

    /// How many times the data was opened for writing.
    pub(crate) fn change_count(&self) -> u64 {
        self.0.changes.load(Ordering::Acquire)
    }

    /// The Java class name given at construction.
    pub(crate) fn class_name(&self) -> &'static str {
        self.0.class
    }

    pub(crate) fn id(&self) -> usize {
        Arc::as_ptr(&self.0) as *const () as usize
    }
}

/// Declares the public capability API (`set_capability`, `clear_capability`,
/// `get_capability`, `is_live`) on a node component handle type.
macro_rules! component_capabilities {
    ($ty:ty) => {
        impl $ty {
            /// `setCapability(bit)`: fails with RestrictedAccess on a live or compiled object.
            pub fn set_capability(&self, bit: u32) -> $crate::Result<()> {
                self.0.set_capability(bit, true)
            }
            /// `clearCapability(bit)`: fails with RestrictedAccess on a live or compiled object.
            pub fn clear_capability(&self, bit: u32) -> $crate::Result<()> {
                self.0.set_capability(bit, false)
            }
            /// `getCapability(bit)`.
            pub fn get_capability(&self, bit: u32) -> bool {
                self.0.get_capability(bit)
            }
            /// `isLive()`: the component is used by a live node.
            pub fn is_live(&self) -> bool {
                self.0.is_live()
            }
            /// True when both handles refer to the same Java object.
            pub fn ptr_eq(&self, other: &Self) -> bool {
                self.0.ptr_eq(&other.0)
            }
            /// A number that identifies this object while it exists (its address).
            pub fn object_id(&self) -> usize {
                self.0.id()
            }
            /// How many times the component's fields were opened for writing (by a setter):
            /// equal counts mean nothing changed in between, so a renderer can keep what
            /// it derived from them.
            pub fn change_count(&self) -> u64 {
                self.0.change_count()
            }
        }
    };
}
pub(crate) use component_capabilities;

/// The bits 0..=n that are READ capabilities, given as a list.
pub(crate) const fn bits(list: &[u32]) -> u64 {
    let mut m = 0u64;
    let mut i = 0;
    while i < list.len() {
        m |= 1 << list[i];
        i += 1;
    }
    m
}

/// Err(IllegalArgument) unless every component of the colour is finite.
pub(crate) fn check_color(c: glam::Vec3, what: &str) -> Result<glam::Vec3> {
    if c.is_finite() {
        Ok(c)
    } else {
        Err(J3dError::IllegalArgument(format!(
            "{what} must be finite, got {c:?}"
        )))
    }
}

/// The largest line width and point size drawn (Mesa's limit); larger values are clamped.
pub const MAX_PIXEL_WIDTH: f32 = 255.0;

/// Checks a line width or point size: finite and > 0, clamped to [`MAX_PIXEL_WIDTH`];
/// `method` names the Java method in the error message.
pub(crate) fn check_pixels(v: f32, method: &str) -> Result<f32> {
    if v.is_finite() && v > 0.0 {
        Ok(v.min(MAX_PIXEL_WIDTH))
    } else {
        Err(J3dError::IllegalArgument(format!(
            "{method}: {v} is not a finite number of pixels > 0"
        )))
    }
}
