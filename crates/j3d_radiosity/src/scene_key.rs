//! A fingerprint of what a radiosity solution depends on: the geometry and materials of a
//! snapshot's shapes (positions, triangles, local-to-world transforms, lighting on or off,
//! diffuse and emissive colours, the average colour of a texture; with direct light, the
//! light nodes) and the solver's settings. Not the camera: the solution
//! does not depend on the view. The viewer solves again when it changes, and a saved
//! solution is only used for the scene it was solved for.
//!
//! The hash is 64-bit FNV-1a over the values' little-endian bytes, the same on every
//! machine and in every build.

use crate::patches::MeshOptions;
use fnv::FnvHasher;
use j3d_render::Snapshot;
use std::hash::Hasher;

/// What a solution depends on besides the scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveSettings {
    /// How the scene is meshed.
    pub mesh: MeshOptions,
    /// The hemicube resolution.
    pub hemicube: u32,
    /// Java 3D's light nodes as direct light ([`crate::direct_light()`]).
    pub direct_light: bool,
}

impl Default for SolveSettings {
    fn default() -> Self {
        SolveSettings {
            mesh: MeshOptions::default(),
            hemicube: 128,
            direct_light: false,
        }
    }
}

/// The fingerprint of `snap`'s geometry and materials solved with `settings`.
pub fn scene_key(snap: &Snapshot, settings: &SolveSettings) -> u64 {
    let mut h = FnvHasher::default();
    let f32s = |h: &mut FnvHasher, v: &[f32]| v.iter().for_each(|x| h.write(&x.to_le_bytes()));
    h.write(&settings.mesh.patch_area.to_le_bytes());
    h.write(&settings.mesh.element_subdivision.to_le_bytes());
    h.write(&settings.hemicube.to_le_bytes());
    h.write(&[u8::from(settings.direct_light)]);
    if settings.direct_light {
        // Every light's values, as their debug text: kind, colour, switch, transform.
        for l in &snap.lights {
            h.write(
                format!(
                    "{:?}{:?}{:?}",
                    l.values.kind, l.values.color, l.values.enable
                )
                .as_bytes(),
            );
            for x in l.local_to_vworld.matrix().to_cols_array() {
                h.write(&x.to_le_bytes());
            }
        }
    }
    h.write(&(snap.shapes.len() as u64).to_le_bytes());
    for shape in &snap.shapes {
        let a = &shape.appearance;
        h.write(&[u8::from(a.lit)]);
        f32s(&mut h, &a.material.diffuse.to_array());
        f32s(&mut h, &a.material.emissive.to_array());
        let texture = a.texturing.as_ref().map(crate::patches::texture_average);
        f32s(&mut h, &texture.unwrap_or(glam::Vec3::ONE).to_array());
        for x in shape.local_to_vworld.to_cols_array() {
            h.write(&x.to_le_bytes());
        }
        let mesh = &shape.mesh;
        h.write(&(mesh.positions.len() as u64).to_le_bytes());
        for p in &mesh.positions {
            f32s(&mut h, &p.to_array());
        }
        h.write(&(mesh.triangles.len() as u64).to_le_bytes());
        for t in &mesh.triangles {
            t.iter().for_each(|i| h.write(&i.to_le_bytes()));
        }
    }
    h.finish()
}
