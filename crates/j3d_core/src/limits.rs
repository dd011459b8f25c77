//! Resource budgets: how big one geometry, one texture image and one frame may be.
//!
//! Java 3D has no such limits: a `Sphere` of 6 000 divisions or a 13 000 × 13 000 texture is
//! allocated until the JVM runs out of heap. Here a request larger than the [`Budget`] is
//! refused *before* anything is allocated, with an error ([`J3dError::ResourceLimit`]) that
//! names what is too big and the limit, so a small input can never make the process abort
//! on a failed allocation. The defaults are far above what a lecture scene needs; a
//! program that needs more raises them with [`Budget::set_global`] (docs/limits.md).
//!
//! * [`Budget::geometry_vertices`]: the vertices of one GeometryArray or one primitive part
//!   (checked by every GeometryArray constructor, the primitives and the loaders);
//! * [`Budget::texture_texels`]: the texels of one image (a texture level, a cube-map face,
//!   a background image), checked from a file's header before it is decoded;
//! * [`Budget::live_vertices`]: the vertices of every geometry alive in the process
//!   together (each GeometryArray reserves its vertices when it is made and gives them back
//!   when its last handle is dropped), so that many geometries, each within its own limit,
//!   cannot together exhaust memory either;
//! * [`Budget::frame_vertices`] and [`Budget::frame_instances`]: what one frame
//!   instantiates, counted by the renderer's snapshot while it walks the graph, every
//!   instance of a shared subgraph counted again (a chain of SharedGroups each linked twice
//!   doubles at every level).

use crate::error::{J3dError, Result};
use parking_lot::RwLock;
use std::sync::atomic::{AtomicU64, Ordering};

/// Limits on the size of what the toolkit allocates (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Budget {
    /// The most vertices one GeometryArray (or one part of a primitive) may have.
    pub geometry_vertices: u64,
    /// The most texels one image may have (width × height).
    pub texture_texels: u64,
    /// The most vertices every GeometryArray alive in the process may hold together.
    pub live_vertices: u64,
    /// The most geometry vertices one frame may draw, summed over every shape instance.
    pub frame_vertices: u64,
    /// The most node instances one frame may make: every node the frame's walk visits (a
    /// node under a SharedGroup once per path to it), a Shape3D once per geometry.
    pub frame_instances: u64,
}

impl Budget {
    /// The defaults: 4 Mi vertices per geometry (a Sphere of about 2 900 divisions, some
    /// 900 MB while it is built), 64 Mi texels per image (8192 × 8192, 256 MB as RGBA),
    /// 32 Mi vertices alive in all (about 3 GB with the meshes drawn from them), 16 Mi
    /// vertices and 512 Ki node instances per frame.
    pub const DEFAULT: Budget = Budget {
        geometry_vertices: 1 << 22,
        texture_texels: 1 << 26,
        live_vertices: 1 << 25,
        frame_vertices: 1 << 24,
        frame_instances: 1 << 19,
    };

    /// The budget the constructors check (the geometry and texture limits) and a renderer
    /// uses unless its options give one: [`Budget::DEFAULT`] until [`Budget::set_global`].
    pub fn global() -> Budget {
        *GLOBAL.read()
    }

    /// Replaces the process-wide budget.
    pub fn set_global(budget: Budget) {
        *GLOBAL.write() = budget;
    }

    /// Err([`J3dError::ResourceLimit`]) when `what` would need more than
    /// [`Budget::geometry_vertices`] vertices.
    pub fn check_vertices(&self, what: &str, vertices: u64) -> Result<()> {
        if vertices > self.geometry_vertices {
            return Err(J3dError::ResourceLimit(format!(
                "{what} needs {vertices} vertices, more than the {} one geometry may have (Budget::geometry_vertices)",
                self.geometry_vertices
            )));
        }
        Ok(())
    }

    /// Reserves `vertices` vertices of `what` (one GeometryArray's, or its index lists')
    /// against [`Budget::live_vertices`], after checking them against
    /// [`Budget::geometry_vertices`]. The reservation is given back when it is dropped.
    pub fn reserve_vertices(&self, what: &str, vertices: u64) -> Result<VertexReservation> {
        self.check_vertices(what, vertices)?;
        let limit = self.live_vertices;
        LIVE_VERTICES
            .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |held| {
                held.checked_add(vertices).filter(|&total| total <= limit)
            })
            .map_err(|held| {
                J3dError::ResourceLimit(format!(
                    "{what} needs {vertices} vertices, but the geometry alive already holds {held} of the {limit} all geometry may hold together (Budget::live_vertices)"
                ))
            })?;
        Ok(VertexReservation(vertices))
    }

    /// Err([`J3dError::ResourceLimit`]) when a `width × height` image `what` has more than
    /// [`Budget::texture_texels`] texels.
    pub fn check_texels(&self, what: &str, width: u64, height: u64) -> Result<()> {
        let texels = width.saturating_mul(height);
        if texels > self.texture_texels {
            return Err(J3dError::ResourceLimit(format!(
                "{what} is {width}x{height} = {texels} texels, more than the {} one image may have (Budget::texture_texels)",
                self.texture_texels
            )));
        }
        Ok(())
    }
}

impl Default for Budget {
    fn default() -> Self {
        Self::DEFAULT
    }
}

static GLOBAL: RwLock<Budget> = parking_lot::const_rwlock(Budget::DEFAULT);

/// The vertices every [`VertexReservation`] alive holds.
static LIVE_VERTICES: AtomicU64 = AtomicU64::new(0);

/// Vertices reserved against [`Budget::live_vertices`] by [`Budget::reserve_vertices`],
/// given back when it is dropped. A GeometryArray holds one for its vertex and index lists.
#[derive(Debug, Default)]
pub struct VertexReservation(u64);

impl VertexReservation {
    /// One reservation holding both (given back together).
    pub fn join(mut self, mut other: VertexReservation) -> VertexReservation {
        self.0 += std::mem::take(&mut other.0);
        self
    }

    /// The vertices every reservation alive in the process holds now.
    pub fn live() -> u64 {
        LIVE_VERTICES.load(Ordering::Relaxed)
    }
}

impl Drop for VertexReservation {
    fn drop(&mut self) {
        LIVE_VERTICES.fetch_sub(self.0, Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_name_the_request_and_the_limit() {
        let b = Budget {
            geometry_vertices: 10,
            texture_texels: 100,
            ..Budget::DEFAULT
        };
        assert!(b.check_vertices("X", 10).is_ok());
        let e = b.check_vertices("Sphere(divisions 40)", 11).unwrap_err();
        assert_eq!(
            e.to_string(),
            "resource limit: Sphere(divisions 40) needs 11 vertices, more than the 10 one geometry may have (Budget::geometry_vertices)"
        );
        assert!(b.check_texels("t.png", 10, 10).is_ok());
        let e = b.check_texels("t.png", 11, 10).unwrap_err().to_string();
        assert!(e.contains("11x10 = 110 texels") && e.contains("100"), "{e}");
        // No overflow for absurd sizes.
        assert!(b.check_texels("t.png", u64::MAX, u64::MAX).is_err());
    }
}
