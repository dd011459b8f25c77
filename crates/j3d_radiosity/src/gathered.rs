//! What an element has gathered, and from which patches: the probe's breakdown of a solved
//! (or partly solved) scene.
//!
//! Each shot of patch i sends ΔB_i A_i F_ij ρ_j to element j, which adds it over its area
//! A_j. Summed over every shot so far, with S_i = Σ ΔB_i the radiosity patch i has shot
//! ([`ProgressiveRefinement::shot`]) and reciprocity F_ji = F_ij A_i / A_j:
//!
//! ```text
//! B_j − E_j = ρ_j Σ_i S_i F_ji
//! ```
//!
//! Each term ρ_j S_i F_ji is one patch's contribution to the gathered radiosity; they add up
//! to B_j − E_j exactly (up to the f32 rounding of the shots). The ambient term is not part
//! of it: it is a display estimate of light not shot yet.

use crate::progressive::ProgressiveRefinement;
use crate::{Cancel, RadiosityError};
use glam::Vec3;

/// One patch's share of an element's gathered radiosity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contribution {
    /// The shooting patch i.
    pub patch: usize,
    /// The form factor F_ji from the element to the patch (by reciprocity from F_ij).
    pub form_factor: f32,
    /// The radiosity S_i the patch has shot so far.
    pub shot: Vec3,
    /// Its share ρ_j S_i F_ji of the element's radiosity.
    pub radiosity: Vec3,
}

/// An element's radiosity and where it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Gathered {
    /// The element j.
    pub element: usize,
    /// The patch it belongs to.
    pub patch: usize,
    /// Its radiosity B_j (without the ambient term).
    pub radiosity: Vec3,
    /// Its emission E_j.
    pub emission: Vec3,
    /// Its direct radiosity from the light nodes (zero without them).
    pub direct: Vec3,
    /// Its reflectance ρ_j.
    pub reflectance: Vec3,
    /// Every patch that has sent it light, the largest share (summed over RGB) first.
    pub contributions: Vec<Contribution>,
}

impl Gathered {
    /// The gathered radiosity B_j − E_j − B_direct,j (the light of the patches' shots).
    pub fn gathered(&self) -> Vec3 {
        self.radiosity - self.emission - self.direct
    }

    /// The sum of the contributions, which is [`Gathered::gathered`] up to rounding.
    pub fn total(&self) -> Vec3 {
        self.contributions.iter().map(|c| c.radiosity).sum()
    }
}

impl ProgressiveRefinement {
    /// Where element `element`'s radiosity came from. The rows of the patches that have shot
    /// are needed (those not computed yet, as after a saved solution was loaded, are computed first, in
    /// parallel; `cancel` stops that). `None` for an element index out of range.
    pub fn gathered(
        &mut self,
        element: usize,
        cancel: &Cancel,
    ) -> Result<Option<Gathered>, RadiosityError> {
        let mesh = self.mesh().clone();
        let Some(e) = mesh.elements.get(element) else {
            return Ok(None);
        };
        let shooters: Vec<usize> = (0..mesh.patches.len())
            .filter(|&i| self.shot()[i] != Vec3::ZERO)
            .collect();
        self.form_factors().compute(&shooters, cancel)?;
        let p = &mesh.patches[e.patch as usize];
        let mut contributions = Vec::new();
        for i in shooters {
            let shot = self.shot()[i];
            let row = self.form_factors().row(i);
            let Ok(k) = row.binary_search_by_key(&(element as u32), |&(j, _)| j) else {
                continue;
            };
            let form_factor = self.form_factors().reciprocal(i, element, row[k].1);
            contributions.push(Contribution {
                patch: i,
                form_factor,
                shot,
                radiosity: p.reflectance * shot * form_factor,
            });
        }
        contributions.sort_by(|a, b| {
            b.radiosity
                .element_sum()
                .total_cmp(&a.radiosity.element_sum())
        });
        Ok(Some(Gathered {
            element,
            patch: e.patch as usize,
            radiosity: self.element_radiosity()[element],
            emission: p.emission,
            direct: self.direct(element),
            reflectance: p.reflectance,
            contributions,
        }))
    }
}
