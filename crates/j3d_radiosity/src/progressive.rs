//! Progressive refinement (Cohen, Chen, Wallace and Greenberg 1988): the lecture's "stepwise
//! refinement". Every patch starts with B_i = ΔB_i = E_i; each step shoots the unshot
//! radiosity ΔB of the patch with the most unshot power (ΔB_i A_i, summed over RGB) to every
//! element j it sees, by one hemicube:
//!
//! ```text
//! ΔΦ_j = ρ_j ΔB_i A_i F_ij      B_j += ΔΦ_j / A_j      ΔB_p(j) += ΔΦ_j / A_p(j)      ΔB_i = 0
//! ```
//!
//! (the lecture's B_i += ρ_i F_{i0 i} ΔB_{i0}, written with reciprocity for elements). It can
//! stop after any step; the residual is the unshot power over the emitted power, which falls
//! at every step. For display the unshot power is spread as an ambient term
//! ([`ProgressiveRefinement::ambient`]).

use crate::form_factors::FormFactors;
use crate::patches::PatchMesh;
use crate::{Cancel, RadiosityError};
use glam::{DVec3, Vec3};
use std::sync::Arc;

/// When shooting stops: at a residual (unshot power / emitted power) or after a number of
/// shots, whichever comes first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stop {
    /// Stop once the residual is at most this.
    pub residual: f64,
    /// Stop after this many shots.
    pub max_iterations: usize,
}

impl Stop {
    /// Stop at `residual`, after at most a million shots.
    pub fn residual(residual: f64) -> Stop {
        Stop {
            residual,
            max_iterations: 1_000_000,
        }
    }

    /// Stop after `n` shots (or once nothing is left to shoot).
    pub fn iterations(n: usize) -> Stop {
        Stop {
            residual: 0.0,
            max_iterations: n,
        }
    }
}

/// Where a solver is, after a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Shots so far.
    pub iterations: usize,
    /// The unshot power over the emitted power.
    pub residual: f64,
    /// The patch shot last, if any.
    pub shooter: Option<usize>,
}

/// The progressive refinement solver.
pub struct ProgressiveRefinement {
    form_factors: FormFactors,
    /// Radiosity B of each element.
    element_b: Vec<Vec3>,
    /// Unshot radiosity ΔB of each patch.
    unshot: Vec<Vec3>,
    /// The radiosity each patch has shot so far, Σ ΔB over its shots (what its row of form
    /// factors carried to the others: [`crate::gathered`]).
    shot: Vec<Vec3>,
    /// The direct radiosity of each element from the light nodes (empty without them).
    direct: Vec<Vec3>,
    /// Σ E_i A_i over patches and channels.
    emitted: f64,
    iterations: usize,
    last_shooter: Option<usize>,
}

/// Σ over channels of a patch's power `b · area`.
fn power(b: Vec3, area: f32) -> f64 {
    (b.as_dvec3() * area as f64).element_sum()
}

impl ProgressiveRefinement {
    /// The solver at its start, B = ΔB = E. [`RadiosityError::NoEmitter`] when no patch emits.
    pub fn new(form_factors: FormFactors) -> Result<ProgressiveRefinement, RadiosityError> {
        Self::with_direct_light(form_factors, Vec::new())
    }

    /// The solver at its start with the light nodes' direct radiosity `direct` of each
    /// element ([`crate::direct_light()`]; empty for none) added to B and, as unshot
    /// radiosity, to each patch: B_j = E_j + B_direct,j, ΔB_i = E_i + Σ_{j ∈ i} B_direct,j A_j
    /// / A_i. [`RadiosityError::NoEmitter`] when nothing emits or is lit.
    pub fn with_direct_light(
        form_factors: FormFactors,
        direct: Vec<Vec3>,
    ) -> Result<ProgressiveRefinement, RadiosityError> {
        let patches = form_factors.mesh().patches.len();
        let mut solver = ProgressiveRefinement {
            element_b: Vec::new(),
            unshot: Vec::new(),
            shot: vec![Vec3::ZERO; patches],
            direct,
            emitted: 0.0,
            iterations: 0,
            last_shooter: None,
            form_factors,
        };
        solver.reset();
        solver.emitted = solver.unshot_power();
        if !(solver.emitted > 0.0 && solver.emitted.is_finite()) {
            return Err(RadiosityError::NoEmitter);
        }
        Ok(solver)
    }

    /// Back to the start, B = E (plus the direct light) and ΔB likewise, keeping the form
    /// factors computed so far.
    pub fn reset(&mut self) {
        let mesh = self.form_factors.mesh().clone();
        self.element_b = mesh
            .elements
            .iter()
            .map(|e| mesh.patches[e.patch as usize].emission)
            .collect();
        self.unshot = mesh.patches.iter().map(|p| p.emission).collect();
        for (j, d) in self.direct.iter().enumerate() {
            let e = &mesh.elements[j];
            self.element_b[j] += *d;
            let p = e.patch as usize;
            self.unshot[p] += *d * (e.area / mesh.patches[p].area);
        }
        self.shot = vec![Vec3::ZERO; mesh.patches.len()];
        self.iterations = 0;
        self.last_shooter = None;
    }

    /// The direct radiosity of element `j` from the light nodes (zero without them).
    pub fn direct(&self, j: usize) -> Vec3 {
        self.direct.get(j).copied().unwrap_or(Vec3::ZERO)
    }

    /// Sets B, ΔB, S and the shot count (a loaded solution; the lengths are the mesh's).
    pub(crate) fn set_state(
        &mut self,
        element_b: Vec<Vec3>,
        unshot: Vec<Vec3>,
        shot: Vec<Vec3>,
        iterations: usize,
    ) {
        self.element_b = element_b;
        self.unshot = unshot;
        self.shot = shot;
        self.iterations = iterations;
        self.last_shooter = None;
    }

    /// The mesh.
    pub fn mesh(&self) -> &Arc<PatchMesh> {
        self.form_factors.mesh()
    }

    /// The form factors (those computed so far are kept).
    pub fn form_factors(&mut self) -> &mut FormFactors {
        &mut self.form_factors
    }

    /// The unshot power Σ ΔB_i A_i, summed over RGB.
    pub fn unshot_power(&self) -> f64 {
        let mesh = self.form_factors.mesh();
        self.unshot
            .iter()
            .zip(&mesh.patches)
            .map(|(&u, p)| power(u, p.area))
            .sum()
    }

    /// The residual: unshot power over emitted power (1 before the first shot).
    pub fn residual(&self) -> f64 {
        self.unshot_power() / self.emitted
    }

    /// Where the solver is.
    pub fn progress(&self) -> Progress {
        Progress {
            iterations: self.iterations,
            residual: self.residual(),
            shooter: self.last_shooter,
        }
    }

    /// The patch with the most unshot power, `None` when nothing is left to shoot.
    pub fn next_shooter(&self) -> Option<usize> {
        let mesh = self.form_factors.mesh();
        let (i, best) = self
            .unshot
            .iter()
            .zip(&mesh.patches)
            .map(|(&u, p)| power(u, p.area))
            .enumerate()
            .fold(
                (0, 0.0),
                |best, (i, w)| if w > best.1 { (i, w) } else { best },
            );
        (best > 0.0).then_some(i)
    }

    /// One step: shoots the patch with the most unshot power and returns it (`None`, and
    /// nothing changes, when nothing is left to shoot).
    pub fn shoot(&mut self) -> Option<usize> {
        let i = self.next_shooter()?;
        let row = self.form_factors.row(i);
        let mesh = self.form_factors.mesh().clone();
        let shot = std::mem::take(&mut self.unshot[i]);
        self.shot[i] += shot;
        let power = shot * mesh.patches[i].area;
        for &(j, f) in row.iter() {
            let e = &mesh.elements[j as usize];
            let p = e.patch as usize;
            let received = mesh.patches[p].reflectance * power * f;
            self.element_b[j as usize] += received / e.area;
            self.unshot[p] += received / mesh.patches[p].area;
        }
        self.iterations += 1;
        self.last_shooter = Some(i);
        Some(i)
    }

    /// Shoots until `stop` (or nothing is left to shoot), calling `progress` after every
    /// shot; checks `cancel` before every shot ([`RadiosityError::Cancelled`] when set).
    pub fn run(
        &mut self,
        stop: Stop,
        cancel: &Cancel,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Progress, RadiosityError> {
        while self.iterations < stop.max_iterations && self.residual() > stop.residual {
            if cancel.is_cancelled() {
                return Err(RadiosityError::Cancelled);
            }
            if self.shoot().is_none() {
                break;
            }
            progress(&self.progress());
        }
        Ok(self.progress())
    }

    /// Shots so far.
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// The radiosity B of each element (what has arrived so far).
    pub fn element_radiosity(&self) -> &[Vec3] {
        &self.element_b
    }

    /// The unshot radiosity ΔB of each patch.
    pub fn unshot(&self) -> &[Vec3] {
        &self.unshot
    }

    /// The radiosity each patch has shot so far, Σ ΔB over its shots.
    pub fn shot(&self) -> &[Vec3] {
        &self.shot
    }

    /// The ambient term of Cohen et al. (1988), per channel: the unshot radiosity averaged
    /// over the area, times the interreflection factor R = 1 / (1 − ρ_avg), with ρ_avg the
    /// area-weighted mean reflectance.
    pub fn ambient(&self) -> Vec3 {
        let mesh = self.form_factors.mesh();
        let (mut area, mut rho, mut unshot) = (0.0, DVec3::ZERO, DVec3::ZERO);
        for (p, u) in mesh.patches.iter().zip(&self.unshot) {
            let a = p.area as f64;
            area += a;
            rho += p.reflectance.as_dvec3() * a;
            unshot += u.as_dvec3() * a;
        }
        if area <= 0.0 {
            return Vec3::ZERO;
        }
        let r = DVec3::ONE / (DVec3::ONE - rho / area);
        (r * unshot / area).as_vec3()
    }

    /// The element radiosities to show: B, plus ρ times the ambient term when `ambient`.
    pub fn display_radiosity(&self, ambient: bool) -> Vec<Vec3> {
        let mesh = self.form_factors.mesh();
        let a = if ambient { self.ambient() } else { Vec3::ZERO };
        self.element_b
            .iter()
            .zip(&mesh.elements)
            .map(|(&b, e)| b + mesh.patches[e.patch as usize].reflectance * a)
            .collect()
    }
}
