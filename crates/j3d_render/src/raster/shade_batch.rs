//! Fragments waiting to be shaded together: per-pixel lit fragments are gathered, eight at
//! a time, and shaded by the lane-wise illumination equation
//! ([`crate::shading::lighting_lanes`]), then fogged, quantised and blended one by one as
//! [`finish_fragment`] does for a single fragment. Forward per-pixel shading gathers the
//! fragments of one row of a triangle, deferred shading's pass 2 those of one shape in a
//! tile.

use super::fragment::finish_fragment;
use super::shaders::Surface;
use super::state::DrawState;
use super::vertex::Vertex;
use crate::shading::lighting_lanes::{LANES, LaneLighting, LanePoints};
use glam::Vec4;

/// Up to [`LANES`] fragments of one shape: where each goes, its fog depth and alpha, and
/// its surface point (or, until [`ShadeBatch::interpolate`], its barycentric weights).
#[derive(Default)]
pub struct ShadeBatch {
    len: usize,
    at: [usize; LANES],
    fog_depth: [f32; LANES],
    alpha: [f32; LANES],
    points: LanePoints,
    weights: [[f32; LANES]; 2],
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

    /// Adds the fragment of pixel `k` with perspective-correct weights `p1`, `p2` of
    /// vertices 1 and 2; [`ShadeBatch::interpolate`] makes its surface. Returns whether the
    /// batch is full.
    #[inline]
    pub fn push_weights(&mut self, k: usize, p1: f32, p2: f32, fog_depth: f32) -> bool {
        let j = self.len;
        self.at[j] = k;
        self.fog_depth[j] = fog_depth;
        self.weights[0][j] = p1;
        self.weights[1][j] = p2;
        self.len += 1;
        self.len == LANES
    }

    /// The surfaces of the fragments added with [`ShadeBatch::push_weights`], interpolated
    /// from the triangle's vertices `v` lane by lane with the arithmetic of
    /// [`PhongShader::surface_at`](super::shaders::PhongShader::surface_at) (no bump map):
    /// eye position, renormalised normal, alpha.
    #[inline]
    // Lane loops index several arrays by the lane (that is what vectorises).
    #[allow(clippy::needless_range_loop)]
    pub fn interpolate(&mut self, v: &[Vertex; 3]) {
        let [a, b, c] = v;
        let [w1, w2] = &self.weights;
        let [px, py, pz] = &mut self.points.p;
        let [nx, ny, nz] = &mut self.points.n;
        for j in 0..LANES {
            let (p1, p2) = (w1[j], w2[j]);
            let p0 = 1.0 - p1 - p2;
            px[j] = a.eye.x * p0 + b.eye.x * p1 + c.eye.x * p2;
            py[j] = a.eye.y * p0 + b.eye.y * p1 + c.eye.y * p2;
            pz[j] = a.eye.z * p0 + b.eye.z * p1 + c.eye.z * p2;
            let x = a.normal.x * p0 + b.normal.x * p1 + c.normal.x * p2;
            let y = a.normal.y * p0 + b.normal.y * p1 + c.normal.y * p2;
            let z = a.normal.z * p0 + b.normal.z * p1 + c.normal.z * p2;
            self.alpha[j] = a.color.w * p0 + b.color.w * p1 + c.color.w * p2;
            // normalize_or_zero: times the reciprocal length, when it is finite and positive.
            let rcp = 1.0 / ((x * x) + (y * y) + (z * z)).sqrt();
            let ok = rcp.is_finite() && rcp > 0.0;
            nx[j] = if ok { x * rcp } else { 0.0 };
            ny[j] = if ok { y * rcp } else { 0.0 };
            nz[j] = if ok { z * rcp } else { 0.0 };
        }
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
