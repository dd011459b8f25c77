//! # j3d_radiosity: radiosity of a j3d Snapshot
//!
//! The lecture's radiosity model: every surface is a light source, diffuse light bounces
//! between surfaces, and the solution does not depend on the view. For each patch i
//!
//! ```text
//! B_i = E_i + ρ_i Σ_j B_j F_ij          (per RGB channel)
//! ```
//!
//! The crate reads a [`j3d_render::Snapshot`] (never the rasterizer's internals) and goes
//! through these steps, each in a module named for it:
//!
//! 1. [`patches`]: the shapes' world-space triangles meshed into patches (shooters) and
//!    elements (receivers), ρ from each Material's diffuse colour, E from its emissive colour;
//! 2. [`hemicube`]: the delta form factors of the hemicube's cells and the item buffer of
//!    element ids, drawn by the project's own rasterizer;
//! 3. [`form_factors`]: F_ij from each patch to every element, one hemicube per patch (or
//!    by [`ray_cast`]ing through the ray tracer's BVH, to compare);
//! 4. [`progressive`]: progressive refinement (shooting), with the ambient term for display;
//! 5. [`gauss_seidel`]: the whole system solved by gathering, to compare;
//! 6. [`display`]: radiosities per vertex and a snapshot that draws them as Gouraud colours;
//! 7. [`gathered`]: where an element's radiosity came from, patch by patch (the probe).
//!
//! Java 3D's light nodes are not part of the radiosity solution unless asked for
//! ([`direct_light()`]: their first bounce, computed analytically, then shot on); otherwise
//! light comes only from emissive shapes ([`ignored_lights`] says so).
//!
//! ```no_run
//! # fn snap() -> j3d_render::Snapshot { unimplemented!() }
//! use j3d_radiosity::*;
//! use std::sync::Arc;
//! let snap = snap();
//! let mesh = Arc::new(PatchMesh::new(&snap, MeshOptions::default())?);
//! let mut solver = ProgressiveRefinement::new(FormFactors::new(mesh, 128)?)?;
//! solver.run(Stop::residual(0.01), &Cancel::new(), &mut |_| {})?;
//! let values = solver.display_radiosity(true);
//! let solved = radiosity_snapshot(snap, solver.mesh(), &values, 1.0);
//! let frame = j3d_render::Renderer::default().render_snapshot(&solved).image.clone();
//! # Ok::<(), RadiosityError>(())
//! ```

pub mod direct_light;
pub mod display;
pub mod element_rays;
pub mod form_factors;
pub mod gathered;
pub mod gauss_seidel;
pub mod hemicube;
pub mod patches;
pub mod progressive;
pub mod ray_cast;
pub mod scene_key;
pub mod solution_file;

pub use direct_light::direct_light;
pub use display::{radiosity_meshes, radiosity_snapshot, vertex_radiosity, with_radiosity_meshes};
pub use element_rays::ElementRays;
pub use form_factors::{FormFactors, Row};
pub use gathered::{Contribution, Gathered};
pub use gauss_seidel::{GaussSeidel, GaussSeidelStop};
pub use hemicube::{Hemicube, HemicubeFaces, ItemBuffer, Placement, delta_form_factor, unfold};
pub use patches::{Element, MeshOptions, Patch, PatchMesh, Surface};
pub use progressive::{Progress, ProgressiveRefinement, Stop};
pub use scene_key::{SolveSettings, scene_key};
pub use solution_file::SolutionError;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Why a scene could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RadiosityError {
    /// The patch area is not a positive finite number.
    #[error("the patch area {0} is not allowed: it must be a positive number")]
    PatchArea(f32),
    /// The element subdivision is out of range.
    #[error(
        "the element subdivision {0} is not allowed: it must be 1..={max}",
        max = patches::MAX_ELEMENT_SUBDIVISION
    )]
    ElementSubdivision(u32),
    /// The patch area is so small that the scene would have too many patches.
    #[error(
        "a patch area of {patch_area} makes more than {limit} patches of this scene: choose a larger one"
    )]
    TooManyPatches {
        /// The area asked for.
        patch_area: f32,
        /// The limit ([`patches::MAX_PATCHES`]).
        limit: usize,
    },
    /// The patches and their subdivision would make too many elements.
    #[error(
        "a patch area of {patch_area} with {element_subdivision}² elements a patch makes more than {limit} elements: choose a larger area or a smaller subdivision"
    )]
    TooManyElements {
        /// The area asked for.
        patch_area: f32,
        /// The subdivision asked for.
        element_subdivision: u32,
        /// The limit ([`patches::MAX_ELEMENTS`]).
        limit: usize,
    },
    /// The hemicube resolution is out of range or odd.
    #[error(
        "the hemicube resolution {0} is not allowed: it must be an even number of 2..={max}",
        max = hemicube::MAX_RESOLUTION
    )]
    HemicubeResolution(u32),
    /// The rays per patch are out of range.
    #[error(
        "{0} rays per patch is not allowed: it must be 1..={max}",
        max = ray_cast::MAX_RAYS
    )]
    Rays(u32),
    /// The hemicubes per patch edge are out of range.
    #[error(
        "{0} hemicubes per patch edge is not allowed: it must be 1..={max}",
        max = form_factors::MAX_SAMPLES
    )]
    Samples(u32),
    /// No patch emits light.
    #[error(
        "nothing to shoot: no shape emits light (in radiosity a light source is a shape whose Material has an emissive colour; Java 3D's light nodes are not used)"
    )]
    NoEmitter,
    /// The work was cancelled through its [`Cancel`] flag.
    #[error("cancelled")]
    Cancelled,
}

/// A cancel flag shared with a solver running on another thread: [`Cancel::cancel`] makes
/// it stop at its next shot (or row of form factors) with [`RadiosityError::Cancelled`].
#[derive(Clone, Debug, Default)]
pub struct Cancel(Arc<AtomicBool>);

impl Cancel {
    /// A flag not set.
    pub fn new() -> Cancel {
        Cancel::default()
    }

    /// Asks the work to stop.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether [`Cancel::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// A warning when `snap` has Java 3D light nodes, which radiosity does not use (its light
/// comes from emissive shapes only); `None` without lights.
pub fn ignored_lights(snap: &j3d_render::Snapshot) -> Option<String> {
    (!snap.lights.is_empty()).then(|| {
        format!(
            "radiosity: the scene's {} light node(s) are ignored; light comes from shapes with an emissive Material colour",
            snap.lights.len()
        )
    })
}
