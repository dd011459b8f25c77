//! Scenes built as snapshots by hand: surfaces with a reflectance and an emission.

#![allow(dead_code)]

use glam::{DVec3, Vec3};
use j3d_core::{PolygonAttributes, ShadeModel, Shape3D, TriangleMesh};
use j3d_radiosity::{FormFactors, MeshOptions, PatchMesh};
use j3d_render::{Camera, ShapeSnapshot, Snapshot};
use std::sync::Arc;

/// A surface: triangles (counter-clockwise from the front), ρ and E.
pub struct Surface {
    pub triangles: Vec<[Vec3; 3]>,
    pub reflectance: Vec3,
    pub emission: Vec3,
}

/// A quad a, b, c, d (counter-clockwise from the front) as two triangles.
pub fn quad(a: Vec3, b: Vec3, c: Vec3, d: Vec3) -> Vec<[Vec3; 3]> {
    vec![[a, b, c], [a, c, d]]
}

/// A disc of radius r at height z, facing +z (`up`) or −z, as a fan of `n` triangles.
pub fn disc(r: f32, z: f32, up: bool, n: usize) -> Vec<[Vec3; 3]> {
    let at = |k: usize| {
        let a = std::f32::consts::TAU * k as f32 / n as f32;
        Vec3::new(r * a.cos(), r * a.sin(), z)
    };
    let c = Vec3::new(0.0, 0.0, z);
    (0..n)
        .map(|k| {
            if up {
                [c, at(k), at(k + 1)]
            } else {
                [c, at(k + 1), at(k)]
            }
        })
        .collect()
}

pub fn surface(triangles: Vec<[Vec3; 3]>, reflectance: f32, emission: f32) -> Surface {
    Surface {
        triangles,
        reflectance: Vec3::splat(reflectance),
        emission: Vec3::splat(emission),
    }
}

/// The snapshot of lit shapes with these materials (diffuse ρ, emissive E).
pub fn snapshot(surfaces: &[Surface]) -> Snapshot {
    let camera = Camera::looking(
        DVec3::new(0.0, 0.0, 5.0),
        DVec3::NEG_Z,
        DVec3::Y,
        [-1.0, 1.0, -1.0, 1.0],
        0.1,
        100.0,
        64,
        64,
    );
    let shapes = surfaces
        .iter()
        .map(|s| {
            let mut mesh = TriangleMesh::default();
            for t in &s.triangles {
                let base = mesh.positions.len() as u32;
                mesh.positions.extend(t);
                mesh.triangles.push([base, base + 1, base + 2]);
            }
            mesh.colors = vec![glam::Vec4::ONE; mesh.positions.len()];
            let mut shape = ShapeSnapshot::unlit(
                Shape3D::new(None, None),
                Arc::new(mesh),
                &camera,
                ShadeModel::Gouraud,
                PolygonAttributes::CULL_BACK,
            );
            shape.appearance.lit = true;
            shape.appearance.material.diffuse = s.reflectance;
            shape.appearance.material.emissive = s.emission;
            shape
        })
        .collect();
    Snapshot {
        camera,
        clear_color: Vec3::ZERO,
        background_image: None,
        shapes,
        lights: Vec::new(),
        warnings: Vec::new(),
        over_budget: None,
    }
}

/// The form factors of `surfaces` meshed into patches of at most `patch_area`, elements the
/// patches, hemicubes of `resolution`.
pub fn form_factors(surfaces: &[Surface], patch_area: f32, resolution: u32) -> FormFactors {
    let mesh = PatchMesh::new(
        &snapshot(surfaces),
        MeshOptions {
            patch_area,
            element_subdivision: 1,
        },
    )
    .unwrap();
    FormFactors::new(Arc::new(mesh), resolution).unwrap()
}

/// The surface-to-surface form factor F_ab = (1/A_a) Σ_{patches i of a} A_i Σ_{elements j
/// of b} F_ij.
pub fn surface_factor(ff: &mut FormFactors, a: usize, b: usize) -> f64 {
    let mesh = ff.mesh().clone();
    let sa = &mesh.surfaces[a];
    let sb = &mesh.surfaces[b];
    let (mut total, mut area) = (0.0f64, 0.0f64);
    for (i, p) in mesh.patches.iter().enumerate() {
        if !sa.elements.contains(&p.elements.start) {
            continue;
        }
        let to_b: f64 = ff
            .row(i)
            .iter()
            .filter(|(j, _)| sb.elements.contains(j))
            .map(|&(_, f)| f as f64)
            .sum();
        total += p.area as f64 * to_b;
        area += p.area as f64;
    }
    total / area
}

/// A closed cube of edge 1 seen from inside (every face facing in), each face one surface.
pub fn closed_box(reflectance: f32, emission: f32) -> Vec<Surface> {
    let v = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
    let faces = [
        quad(v(0., 0., 0.), v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.)), // z = 0, +z
        quad(v(0., 0., 1.), v(0., 1., 1.), v(1., 1., 1.), v(1., 0., 1.)), // z = 1, −z
        quad(v(0., 0., 0.), v(0., 1., 0.), v(0., 1., 1.), v(0., 0., 1.)), // x = 0, +x
        quad(v(1., 0., 0.), v(1., 0., 1.), v(1., 1., 1.), v(1., 1., 0.)), // x = 1, −x
        quad(v(0., 0., 0.), v(0., 0., 1.), v(1., 0., 1.), v(1., 0., 0.)), // y = 0, +y
        quad(v(0., 1., 0.), v(1., 1., 0.), v(1., 1., 1.), v(0., 1., 1.)), // y = 1, −y
    ];
    faces
        .into_iter()
        .map(|t| surface(t, reflectance, emission))
        .collect()
}

/// The form factors of `surfaces` meshed into patches of at most `patch_area`, elements the
/// patches, by casting `rays` rays from each patch through the BVH.
pub fn ray_cast_form_factors(surfaces: &[Surface], patch_area: f32, rays: u32) -> FormFactors {
    let mesh = PatchMesh::new(
        &snapshot(surfaces),
        MeshOptions {
            patch_area,
            element_subdivision: 1,
        },
    )
    .unwrap();
    FormFactors::by_ray_casting(Arc::new(mesh), rays).unwrap()
}
