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
//! (att = 1 / (kc + kl·d + kq·d²) for point and spot lights, d in the light's own units;
//! spot = (−l·axis)^concentration inside the cone, 0 outside; V = 0 when an element lies
//! between x_j and the light). It is added to B_j and, as unshot radiosity, to its patch, so
//! that progressive refinement shoots it on like the light of an emissive patch
//! ([`crate::ProgressiveRefinement::with_direct_light`]). AmbientLights, influencing bounds
//! and scopes are not used: every light that is on lights every surface it sees.

use crate::element_rays::ElementRays;
use crate::patches::PatchMesh;
use glam::Vec3;
use j3d_core::LightKind;
use j3d_raytrace::Ray;
use j3d_render::Snapshot;

/// The direct radiosity of each element from `snap`'s light nodes (zero for all when it has
/// none that are on).
pub fn direct_light(snap: &Snapshot, mesh: &PatchMesh, rays: &ElementRays) -> Vec<Vec3> {
    let mut out = vec![Vec3::ZERO; mesh.elements.len()];
    let size = mesh
        .elements
        .iter()
        .map(|e| e.area.sqrt())
        .fold(0.0f32, f32::max)
        .max(1e-6);
    let lift = 1e-4 * size;
    for light in snap.lights.iter().filter(|l| l.values.enable) {
        let to_world = light.local_to_vworld;
        let scale = to_world.get_scale().max(1e-12) as f32;
        let colour = light.values.color;
        for (j, e) in mesh.elements.iter().enumerate() {
            let x = (e.vertices[0] + e.vertices[1] + e.vertices[2]) / 3.0;
            let origin = x + e.normal * lift;
            let (l, distance, factor) = match light.values.kind {
                LightKind::Ambient => continue,
                LightKind::Directional { direction } => {
                    let d = to_world.transform_vector_f(direction).normalize_or_zero();
                    (-d, f32::INFINITY, 1.0)
                }
                LightKind::Point {
                    position,
                    attenuation,
                } => {
                    let p = to_world.transform_point_f(position);
                    let d = (p - x).length();
                    ((p - x) / d, d, attenuate(attenuation, d / scale))
                }
                LightKind::Spot {
                    position,
                    attenuation,
                    direction,
                    spread_angle,
                    concentration,
                } => {
                    let p = to_world.transform_point_f(position);
                    let d = (p - x).length();
                    let l = (p - x) / d;
                    let axis = to_world.transform_vector_f(direction).normalize_or_zero();
                    let cos = (-l).dot(axis);
                    let spot = if cos < spread_angle.cos() {
                        0.0
                    } else {
                        cos.max(0.0).powf(concentration)
                    };
                    (l, d, attenuate(attenuation, d / scale) * spot)
                }
            };
            let cos = e.normal.dot(l);
            if !(cos > 0.0 && factor > 0.0 && factor.is_finite()) {
                continue;
            }
            let shadow = Ray::new(origin, l, 0.0, distance * (1.0 - 1e-4));
            if rays.occluded(&shadow) {
                continue;
            }
            let rho = mesh.patches[e.patch as usize].reflectance;
            out[j] += rho * colour * (cos * factor);
        }
    }
    out
}

/// 1 / (kc + kl·d + kq·d²), 0 where that is not a positive number.
fn attenuate(k: Vec3, d: f32) -> f32 {
    let denominator = k.x + k.y * d + k.z * d * d;
    if denominator > 0.0 {
        1.0 / denominator
    } else {
        0.0
    }
}
