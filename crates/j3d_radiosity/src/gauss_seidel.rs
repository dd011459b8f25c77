//! The whole radiosity system solved by Gauss–Seidel iteration (gathering), on the same
//! form factors as progressive refinement, to compare with it. Each sweep visits the
//! elements in order and sets
//!
//! ```text
//! B_j = E_j + ρ_j Σ_i F_ji B_i,      F_ji = F_ij A_i / A_j   (reciprocity)
//! ```
//!
//! using the newest patch radiosities B_i = Σ_{j ∈ i} B_j A_j / A_i at once. Every row of
//! form factors is needed before the first sweep ([`FormFactors::compute_all`]).

use crate::form_factors::FormFactors;
use crate::{Cancel, RadiosityError};
use glam::Vec3;

/// When Gauss–Seidel stops: once a sweep changes the radiosities by at most `tolerance`
/// of the emitted power (Σ_j A_j |ΔB_j| over elements and channels, over Σ_i A_i E_i: the
/// same units as progressive refinement's residual), or after `max_sweeps` sweeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaussSeidelStop {
    /// The power a sweep may change, as a fraction of the emitted power.
    pub tolerance: f64,
    /// The most sweeps.
    pub max_sweeps: usize,
}

/// A Gauss–Seidel solution.
#[derive(Clone, Debug, PartialEq)]
pub struct GaussSeidel {
    /// The radiosity B of each element.
    pub element_radiosity: Vec<Vec3>,
    /// Sweeps done.
    pub sweeps: usize,
    /// The power the last sweep changed, as a fraction of the emitted power.
    pub change: f64,
}

impl GaussSeidel {
    /// Solves the system of `form_factors`' mesh, computing the rows still missing first
    /// (in parallel). `cancel` is checked between rows and between sweeps;
    /// `progress(sweep, change)` is called after every sweep.
    pub fn solve(
        form_factors: &mut FormFactors,
        stop: GaussSeidelStop,
        cancel: &Cancel,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<GaussSeidel, RadiosityError> {
        form_factors.compute_all(cancel)?;
        let mesh = form_factors.mesh().clone();
        let emitted = mesh.emitted_power().element_sum();
        if !(emitted > 0.0 && emitted.is_finite()) {
            return Err(RadiosityError::NoEmitter);
        }
        // Columns: for each element j, (i, F_ji) over the patches i that see it.
        let mut gather: Vec<Vec<(u32, f32)>> = vec![Vec::new(); mesh.elements.len()];
        for i in 0..mesh.patches.len() {
            for &(j, f) in form_factors.row(i).iter() {
                gather[j as usize].push((i as u32, form_factors.reciprocal(i, j as usize, f)));
            }
        }
        let mut element_b: Vec<Vec3> = mesh
            .elements
            .iter()
            .map(|e| mesh.patches[e.patch as usize].emission)
            .collect();
        let mut patch_b: Vec<Vec3> = mesh.patches.iter().map(|p| p.emission).collect();
        let (mut sweeps, mut change) = (0, f64::INFINITY);
        while sweeps < stop.max_sweeps && change > stop.tolerance {
            if cancel.is_cancelled() {
                return Err(RadiosityError::Cancelled);
            }
            let mut changed = 0.0f64;
            for (j, e) in mesh.elements.iter().enumerate() {
                let p = e.patch as usize;
                let incoming: Vec3 = gather[j]
                    .iter()
                    .map(|&(i, f)| patch_b[i as usize] * f)
                    .sum();
                let b = mesh.patches[p].emission + mesh.patches[p].reflectance * incoming;
                let delta = b - element_b[j];
                element_b[j] = b;
                patch_b[p] += delta * (e.area / mesh.patches[p].area);
                changed += (delta.abs().as_dvec3() * e.area as f64).element_sum();
            }
            sweeps += 1;
            change = changed / emitted;
            progress(sweeps, change);
        }
        Ok(GaussSeidel {
            element_radiosity: element_b,
            sweeps,
            change,
        })
    }
}
