//! Fragments waiting to be shaded together: per-pixel lit fragments are gathered, eight at
//! a time, and shaded by the lane-wise illumination equation
//! ([`crate::shading::lighting_lanes`]), then fogged, quantised and blended one by one as
//! [`finish_fragment`] does for a single fragment. Forward per-pixel shading gathers the
//! fragments of one row of a triangle, deferred shading's pass 2 those of one shape in a
//! tile.

use super::fragment::finish_fragment;
use super::shaders::Surface;
use super::state::DrawState;
use crate::shading::lighting_lanes::{LANES, LaneLighting, LanePoints};
use glam::Vec4;

/// Up to [`LANES`] fragments of one shape: where each goes, its fog depth and alpha, and
/// its surface point.
#[derive(Default)]
pub struct ShadeBatch {
    len: usize,
    at: [usize; LANES],
    fog_depth: [f32; LANES],
    alpha: [f32; LANES],
    points: LanePoints,
}

impl ShadeBatch {
    /// Adds the fragment of pixel `k` (an index into the colours [`ShadeBatch::flush`] gets)
    /// with surface `s`; returns whether the batch is full.
    #[inline]
    pub fn push(&mut self, k: usize, s: &Surface, fog_depth: f32) -> bool {
        let j = self.len;
        self.at[j] = k;
        self.fog_depth[j] = fog_depth;
        self.alpha[j] = s.base.w;
        self.points.set(j, s.eye, s.normal);
        self.len += 1;
        self.len == LANES
    }

    /// Shades the waiting fragments with `lanes` and writes them into `color` through the
    /// last stages of `state`; the batch is empty afterwards.
    #[inline]
    pub fn flush(&mut self, lanes: &LaneLighting, state: &DrawState, color: &mut [u32]) {
        if self.len == 0 {
            return;
        }
        let [r, g, b] = lanes.total(&self.points);
        for j in 0..self.len {
            let c = Vec4::new(r[j], g[j], b[j], self.alpha[j]) * 255.0;
            let k = self.at[j];
            color[k] = finish_fragment(state, c, self.fog_depth[j], color[k]);
        }
        self.len = 0;
    }
}
