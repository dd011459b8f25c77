//! Java 3D's light nodes as direct light (an option, off by default: light nodes have no
//! area, so they cannot take part in the exchange between surfaces). The first bounce from
//! every DirectionalLight, PointLight and SpotLight that is on is computed analytically at
//! each element's centre x_j, with a shadow ray through the elements' BVH, as the
//! rasterizer's diffuse term made a radiosity:
//!
//! ```text
//! B_direct,j = ρ_j Σ_L I_L · max(n_j·l, 0) · att_L(d) · spot_L · V_L(x_j)
//! ```
//!
//! with att_L, spot_L and the diffuse term exactly the rasterizer's: the lights are taken to
//! world coordinates by j3d_render's `eye_light` (with the identity for the view) and the sum
//! is its `illuminate_shadowed` for a diffuse-only material ρ_j, whose `S_j` here is the
//! visibility V_L(x_j) (0 when an element lies between x_j and the light). It is added to
//! B_j and, as unshot radiosity, to its patch, so that progressive refinement shoots it on
//! like the light of an emissive patch ([`crate::ProgressiveRefinement::with_direct_light`]).
//! AmbientLights, influencing bounds and scopes are not used: every light that is on lights
//! every surface it sees.

use crate::element_rays::ElementRays;
use crate::patches::PatchMesh;
use glam::Vec3;
use j3d_core::Transform3D;
use j3d_raytrace::Ray;
use j3d_render::{
    EyeLight, LightingOptions, Snapshot, SurfaceMaterial, SurfacePoint, eye_light,
    illuminate_shadowed,
};

/// The direct radiosity of each element from `snap`'s light nodes (zero for all when it has
/// none that are on).
pub fn direct_light(snap: &Snapshot, mesh: &PatchMesh, rays: &ElementRays) -> Vec<Vec3> {
    let mut out = vec![Vec3::ZERO; mesh.elements.len()];
    // The mesh is in world coordinates: the lights are taken there, not to the eye.
    let mut world = snap.camera;
    world.view = Transform3D::new();
    let lights: Vec<EyeLight> = snap
        .lights
        .iter()
        .filter(|l| l.values.enable)
        .filter_map(|l| eye_light(l, &world))
        .collect();
    if lights.is_empty() {
        return out;
    }
    let size = mesh
        .elements
        .iter()
        .map(|e| e.area.sqrt())
        .fold(0.0f32, f32::max)
        .max(1e-6);
    let lift = 1e-4 * size;
    let opts = LightingOptions::default();
    for (j, e) in mesh.elements.iter().enumerate() {
        let x = (e.vertices[0] + e.vertices[1] + e.vertices[2]) / 3.0;
        let origin = x + e.normal * lift;
        // Diffuse only: radiosity surfaces are ideal diffuse reflectors.
        let material = SurfaceMaterial {
            emissive: Vec3::ZERO,
            ambient: Vec3::ZERO,
            diffuse: mesh.patches[e.patch as usize].reflectance,
            specular: Vec3::ZERO,
            shininess: 1.0,
        };
        // V_L(x_j): the shadow ray, asked only for a light that would light the element.
        let visible = |_: usize, l: Vec3, distance: f32| {
            let shadow = Ray::new(origin, l, 0.0, distance * (1.0 - 1e-4));
            if rays.occluded(&shadow) { 0.0 } else { 1.0 }
        };
        let at = SurfacePoint::seen(x, e.normal, &opts);
        let lit = illuminate_shadowed(
            &material,
            Vec3::ZERO,
            &lights,
            &at,
            &opts,
            visible,
            |_, _| {},
        );
        // Unclamped: a radiosity is not a pixel (the exposure maps it to one later).
        out[j] = lit.primary;
    }
    out
}
