//! A solution saved beside its scene, so that solving is not repeated: the progressive
//! refinement solver's state (the element radiosities B, each patch's unshot ΔB and the
//! radiosity S it has shot, the number of shots), keyed by the [`scene_key`] of the
//! snapshot and solver settings it was solved for. A file for another scene, or other
//! settings, is refused with [`SolutionError::OtherScene`]: the scene is solved again,
//! never shown with a wrong solution. Shooting can go on from a loaded solution.
//!
//! The file is binary, little-endian:
//!
//! ```text
//! "J3DRADIO"                 8 bytes
//! format version             u32 (1)
//! scene key                  u64 (scene_key)
//! patches, elements          u32, u32
//! shots                      u64
//! B of each element          elements × 3 f32
//! ΔB of each patch           patches × 3 f32
//! S of each patch            patches × 3 f32
//! checksum                   u64: FNV-1a of every byte before it
//! ```
//!
//! A file cut short, with a wrong checksum, counts that do not match the mesh, or values
//! that are not finite and non-negative is refused with a [`SolutionError`] saying so.
//!
//! [`scene_key`]: crate::scene_key()

use crate::progressive::ProgressiveRefinement;
use fnv::FnvHasher;
use glam::Vec3;
use std::hash::Hasher;
use std::path::Path;

/// The file's first bytes.
const MAGIC: &[u8; 8] = b"J3DRADIO";
/// The layout's version.
const FORMAT: u32 = 1;

/// Why a solution file cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolutionError {
    /// The file cannot be read or written.
    #[error("{0}")]
    Io(String),
    /// The file does not start as a solution file does.
    #[error("not a j3d radiosity solution")]
    NotASolution,
    /// A layout this version does not read.
    #[error("solution format {0} is not known (this j3d reads format {FORMAT})")]
    Format(u32),
    /// The file is shorter or longer than its counts say, or its checksum is wrong.
    #[error("the solution file is damaged ({0})")]
    Damaged(&'static str),
    /// The file was solved for another scene or other settings.
    #[error(
        "the solution was solved for another scene or other settings (key {file:016x}, this scene {scene:016x}): solve again"
    )]
    OtherScene {
        /// The file's key.
        file: u64,
        /// The scene's.
        scene: u64,
    },
}

/// Reads little-endian values from a byte slice, refusing to read past its end.
struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], SolutionError> {
        let (head, rest) = self
            .0
            .split_first_chunk::<N>()
            .ok_or(SolutionError::Damaged("cut short"))?;
        self.0 = rest;
        Ok(*head)
    }

    fn u32(&mut self) -> Result<u32, SolutionError> {
        self.take().map(u32::from_le_bytes)
    }

    fn u64(&mut self) -> Result<u64, SolutionError> {
        self.take().map(u64::from_le_bytes)
    }

    /// `n` non-negative finite RGB values.
    fn rgb(&mut self, n: usize) -> Result<Vec<Vec3>, SolutionError> {
        if self.0.len() < n.saturating_mul(12) {
            return Err(SolutionError::Damaged("cut short"));
        }
        (0..n)
            .map(|_| {
                let v = Vec3::new(
                    f32::from_le_bytes(self.take()?),
                    f32::from_le_bytes(self.take()?),
                    f32::from_le_bytes(self.take()?),
                );
                if v.is_finite() && v.cmpge(Vec3::ZERO).all() {
                    Ok(v)
                } else {
                    Err(SolutionError::Damaged("a value is negative or not finite"))
                }
            })
            .collect()
    }
}

fn checksum(bytes: &[u8]) -> u64 {
    let mut h = FnvHasher::default();
    h.write(bytes);
    h.finish()
}

impl ProgressiveRefinement {
    /// The solver's state as a solution file's bytes, under `key` (the [`crate::scene_key()`]
    /// of the snapshot and settings it solves).
    pub fn solution_bytes(&self, key: u64) -> Vec<u8> {
        let mut out = Vec::new();
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT.to_le_bytes());
        out.extend_from_slice(&key.to_le_bytes());
        out.extend_from_slice(&(self.unshot().len() as u32).to_le_bytes());
        out.extend_from_slice(&(self.element_radiosity().len() as u32).to_le_bytes());
        out.extend_from_slice(&(self.iterations() as u64).to_le_bytes());
        for list in [self.element_radiosity(), self.unshot(), self.shot()] {
            for v in list {
                for c in v.to_array() {
                    out.extend_from_slice(&c.to_le_bytes());
                }
            }
        }
        let sum = checksum(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Sets the solver's state from a solution file's bytes, which must be for `key`.
    /// Nothing changes when they are refused.
    pub fn restore_bytes(&mut self, bytes: &[u8], key: u64) -> Result<(), SolutionError> {
        if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
            return Err(SolutionError::NotASolution);
        }
        let mut r = Reader(&bytes[MAGIC.len()..]);
        let format = r.u32()?;
        if format != FORMAT {
            return Err(SolutionError::Format(format));
        }
        let file = r.u64()?;
        if file != key {
            return Err(SolutionError::OtherScene { file, scene: key });
        }
        let (patches, elements) = (r.u32()? as usize, r.u32()? as usize);
        if (patches, elements) != (self.unshot().len(), self.element_radiosity().len()) {
            return Err(SolutionError::Damaged(
                "its counts do not match the scene's mesh",
            ));
        }
        let iterations = r.u64()?;
        let b = r.rgb(elements)?;
        let unshot = r.rgb(patches)?;
        let shot = r.rgb(patches)?;
        let body = bytes.len() - r.0.len();
        let sum = r.u64()?;
        if !r.0.is_empty() {
            return Err(SolutionError::Damaged("it goes on after its end"));
        }
        if sum != checksum(&bytes[..body]) {
            return Err(SolutionError::Damaged("wrong checksum"));
        }
        let iterations =
            usize::try_from(iterations).map_err(|_| SolutionError::Damaged("too many shots"))?;
        self.set_state(b, unshot, shot, iterations);
        Ok(())
    }

    /// Writes the solution file of `key` to `path` (beside it first, then renamed over it,
    /// so that a failure leaves an earlier file as it was).
    pub fn save_solution(&self, path: &Path, key: u64) -> Result<(), SolutionError> {
        let io = |e: std::io::Error| SolutionError::Io(e.to_string());
        let mut partial = path.as_os_str().to_owned();
        partial.push(".partial");
        std::fs::write(&partial, self.solution_bytes(key)).map_err(io)?;
        std::fs::rename(&partial, path).map_err(io)
    }

    /// Reads the solution file at `path`, which must be for `key`.
    pub fn load_solution(&mut self, path: &Path, key: u64) -> Result<(), SolutionError> {
        let bytes = std::fs::read(path).map_err(|e| SolutionError::Io(e.to_string()))?;
        self.restore_bytes(&bytes, key)
    }
}
