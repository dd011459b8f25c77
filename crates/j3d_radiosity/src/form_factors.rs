//! The form factors F_ij from each patch i to the elements j, one hemicube per patch,
//! computed when first asked for and kept.
//!
//! F_ij is the fraction of the power leaving patch i that arrives at element j. Reciprocity,
//! A_i F_ij = A_j F_ji, gives the factor from element j back to patch i, which gathering
//! (Gauss–Seidel) needs: F_ji = F_ij A_i / A_j ([`FormFactors::reciprocal`]).

use crate::element_rays::ElementRays;
use crate::hemicube::{Hemicube, ItemBuffer, Placement};
use crate::patches::{PatchMesh, subdivide};
use crate::ray_cast::{MAX_RAYS, cast_row};
use crate::{Cancel, RadiosityError};
use rayon::prelude::*;
use std::sync::Arc;

/// The most hemicubes per patch edge ([`FormFactors::with_samples`]).
pub const MAX_SAMPLES: u32 = 8;

/// One patch's form factors: (element, F) for every element it sees, in element order.
pub type Row = Arc<[(u32, f32)]>;

/// The form factors of a meshed scene.
pub struct FormFactors {
    mesh: Arc<PatchMesh>,
    samples: usize,
    item_buffer: ItemBuffer,
    /// Rows by ray casting instead: the elements' BVH and the rays per patch.
    ray_cast: Option<(Arc<ElementRays>, u32)>,
    rows: Vec<Option<Row>>,
    scratch: Vec<f32>,
}

impl FormFactors {
    /// Form factors of `mesh`'s patches, by hemicubes of `resolution` cells along the top
    /// face's edge (see [`Hemicube::new`] for the allowed values).
    pub fn new(mesh: Arc<PatchMesh>, resolution: u32) -> Result<FormFactors, RadiosityError> {
        Self::with_samples(mesh, resolution, 1)
    }

    /// [`FormFactors::new`] with `samples²` hemicubes per patch, at the centres of the patch
    /// cut into `samples²` equal triangles, averaged: the outer integral of F_ij over the
    /// patch by the midpoint rule on finer parts (one hemicube at the centre, the classic
    /// method, is `samples` = 1). More samples make the factors between neighbouring
    /// patches, and so reciprocity, more exact at `samples²` times the cost.
    pub fn with_samples(
        mesh: Arc<PatchMesh>,
        resolution: u32,
        samples: u32,
    ) -> Result<FormFactors, RadiosityError> {
        if !(1..=MAX_SAMPLES).contains(&samples) {
            return Err(RadiosityError::Samples(samples));
        }
        let hemicube = Arc::new(Hemicube::new(resolution)?);
        Ok(FormFactors {
            samples: samples as usize,
            item_buffer: ItemBuffer::new(&mesh, hemicube),
            ray_cast: None,
            rows: vec![None; mesh.patches.len()],
            scratch: vec![0.0; mesh.elements.len()],
            mesh,
        })
    }

    /// Form factors of `mesh`'s patches by casting `rays` rays from each patch through the
    /// ray tracer's BVH of the elements ([`crate::ray_cast`]), 1..=[`MAX_RAYS`]. The
    /// hemicube (resolution 128) is kept only to show what a patch sees
    /// ([`FormFactors::hemicube_faces`]).
    pub fn by_ray_casting(mesh: Arc<PatchMesh>, rays: u32) -> Result<FormFactors, RadiosityError> {
        if !(1..=MAX_RAYS).contains(&rays) {
            return Err(RadiosityError::Rays(rays));
        }
        let mut ff = Self::new(mesh, 128)?;
        ff.ray_cast = Some((Arc::new(ElementRays::new(&ff.mesh)), rays));
        Ok(ff)
    }

    /// The mesh.
    pub fn mesh(&self) -> &Arc<PatchMesh> {
        &self.mesh
    }

    /// Patch `i`'s row: the form factors F_ij to the elements it sees (not its own).
    pub fn row(&mut self, i: usize) -> Row {
        if let Some(row) = &self.rows[i] {
            return row.clone();
        }
        let row = match &self.ray_cast {
            Some((rays, n)) => {
                cast_row(rays, &self.mesh, i, *n, &mut self.scratch);
                take_row(&mut self.scratch, &self.mesh.patches[i].elements)
            }
            None => compute_row(
                &mut self.item_buffer,
                &self.mesh,
                (i, self.samples),
                &mut self.scratch,
            ),
        };
        self.rows[i] = Some(row.clone());
        row
    }

    /// The hemicube resolution.
    pub fn resolution(&self) -> u32 {
        self.item_buffer.hemicube().resolution()
    }

    /// Whether patch `i`'s row has been computed.
    pub fn has_row(&self, i: usize) -> bool {
        self.rows[i].is_some()
    }

    /// Computes every row not computed yet, in parallel (one item buffer per thread).
    /// Stops early, with [`RadiosityError::Cancelled`], when `cancel` is set.
    pub fn compute_all(&mut self, cancel: &Cancel) -> Result<(), RadiosityError> {
        let all: Vec<usize> = (0..self.rows.len()).collect();
        self.compute(&all, cancel)
    }

    /// Computes the rows of `patches` not computed yet, in parallel (one item buffer per
    /// thread). Stops early, with [`RadiosityError::Cancelled`], when `cancel` is set.
    pub fn compute(&mut self, patches: &[usize], cancel: &Cancel) -> Result<(), RadiosityError> {
        let mesh = self.mesh.clone();
        let samples = self.samples;
        let hemicube = Arc::new(self.item_buffer.hemicube().clone());
        let missing: Vec<usize> = patches
            .iter()
            .copied()
            .filter(|&i| !self.has_row(i))
            .collect();
        let computed: Vec<(usize, Option<Row>)> = if let Some((rays, n)) = &self.ray_cast {
            missing
                .into_par_iter()
                .map_init(
                    || vec![0.0; mesh.elements.len()],
                    |scratch, i| {
                        if cancel.is_cancelled() {
                            return (i, None);
                        }
                        cast_row(rays, &mesh, i, *n, scratch);
                        (i, Some(take_row(scratch, &mesh.patches[i].elements)))
                    },
                )
                .collect()
        } else {
            missing
                .into_par_iter()
                .map_init(
                    || {
                        (
                            ItemBuffer::new(&mesh, hemicube.clone()),
                            vec![0.0; mesh.elements.len()],
                        )
                    },
                    |(buffer, scratch), i| {
                        if cancel.is_cancelled() {
                            (i, None)
                        } else {
                            (i, Some(compute_row(buffer, &mesh, (i, samples), scratch)))
                        }
                    },
                )
                .collect()
        };
        for (i, row) in computed {
            if row.is_some() {
                self.rows[i] = row;
            }
        }
        if cancel.is_cancelled() {
            return Err(RadiosityError::Cancelled);
        }
        Ok(())
    }

    /// The element ids the five faces of the hemicube at patch `i`'s centre see
    /// ([`ItemBuffer::faces`]): what the shooter sees, to show.
    pub fn hemicube_faces(&mut self, i: usize) -> crate::hemicube::HemicubeFaces {
        let p = &self.mesh.patches[i];
        self.item_buffer.faces(&Placement {
            center: p.center,
            normal: p.normal,
            area: p.area,
        })
    }

    /// The reciprocal form factor F_ji = F_ij A_i / A_j from element `j` to patch `i`,
    /// given F_ij (reciprocity, A_i F_ij = A_j F_ji).
    pub fn reciprocal(&self, i: usize, j: usize, f_ij: f32) -> f32 {
        f_ij * self.mesh.patches[i].area / self.mesh.elements[j].area
    }
}

/// Patch `i`'s row from `samples²` hemicubes, drawn into `scratch` (one entry per element,
/// left all zero).
fn compute_row(
    buffer: &mut ItemBuffer,
    mesh: &PatchMesh,
    (i, samples): (usize, usize),
    scratch: &mut [f32],
) -> Row {
    let p = &mesh.patches[i];
    let parts = subdivide(&p.corners, samples);
    let weight = 1.0 / parts.len() as f32;
    for t in parts {
        let at = Placement {
            center: (t[0] + t[1] + t[2]) / 3.0,
            normal: p.normal,
            area: p.area * weight,
        };
        buffer.gather(&at, weight, mesh, scratch);
    }
    take_row(scratch, &p.elements)
}

/// The row gathered in `scratch` (one entry per element), leaving out the patch's `own`
/// elements; `scratch` is left all zero.
fn take_row(scratch: &mut [f32], own: &std::ops::Range<u32>) -> Row {
    let mut row = Vec::new();
    for (j, f) in scratch.iter_mut().enumerate() {
        if *f > 0.0 && !own.contains(&(j as u32)) {
            row.push((j as u32, *f));
        }
        *f = 0.0;
    }
    row.into()
}
