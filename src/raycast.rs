//! `j3d bench -w R1|R2|R3`: the ray-casting workloads of shared/perf/raycast/README.md,
//! the same rays through the toolkit's BVH (j3d_raytrace) as Embree's script casts, with a
//! RESULT line in the same format (same hit count and checksum, to within rays that graze
//! an edge two triangles share).
//!
//! * R1: 1280×720 primary rays, closest hit, W2's geometry (32 spheres, 1,000,000 triangles);
//! * R2: the same rays on W1's geometry (6 spheres and a box, 2,712 triangles);
//! * R3: one shadow ray per R1 hit, from the hit towards (−1.6, 1.0, 1.2), any hit.
//!
//! The geometry is built here as the script builds it (world space, its triangle order), so
//! that a triangle's id is the same number in both. [`geometry`], [`primary`] and
//! [`shadow`] are public so that benches-extra/obvhs_compare casts exactly these rays too.

use glam::{DMat3, DVec3, Vec3};
use j3d_raytrace::triangle::TriangleEdges;
use j3d_raytrace::{Bvh, Ray};
use rayon::prelude::*;
use std::time::Instant;

/// Image width in pixels (one primary ray each).
pub const W: usize = 1280;
/// Image height in pixels.
pub const H: usize = 720;
const EYE: Vec3 = Vec3::new(0.0, 0.0, 2.414);
const LIGHT: Vec3 = Vec3::new(-1.6, 1.0, 1.2);

/// The script's UV sphere of radius `r`, `s` slices and `t` stacks (poles without the
/// degenerate triangles), its vertices in f32 as numpy computes them.
fn sphere(r: f32, s: usize, t: usize) -> (Vec<Vec3>, Vec<[usize; 3]>) {
    let mut v = Vec::with_capacity((t + 1) * (s + 1));
    for i in 0..=t {
        let th = std::f32::consts::PI * i as f32 / t as f32;
        for j in 0..=s {
            let ph = (2.0 * std::f32::consts::PI) * j as f32 / s as f32;
            let n = Vec3::new(th.sin() * ph.sin(), th.cos(), th.sin() * ph.cos());
            v.push(r * n);
        }
    }
    let mut idx = Vec::new();
    for a_i in 0..t {
        for b_j in 0..s {
            let a = a_i * (s + 1) + b_j;
            let b = (a_i + 1) * (s + 1) + b_j;
            let c = (a_i + 1) * (s + 1) + b_j + 1;
            let d = a_i * (s + 1) + b_j + 1;
            if a_i != t - 1 {
                idx.push([a, b, c]);
            }
            if a_i != 0 {
                idx.push([a, c, d]);
            }
        }
    }
    (v, idx)
}

/// The script's box of half-extents `h`, rotated by `m` (computed in f64 as numpy does).
fn rotated_box(h: f64, m: DMat3) -> Vec<TriangleEdges> {
    let faces: [([f64; 3], [f64; 3], [f64; 3]); 6] = [
        ([1., 0., 0.], [0., 0., -1.], [0., 1., 0.]),
        ([-1., 0., 0.], [0., 0., 1.], [0., 1., 0.]),
        ([0., 1., 0.], [1., 0., 0.], [0., 0., -1.]),
        ([0., -1., 0.], [1., 0., 0.], [0., 0., 1.]),
        ([0., 0., 1.], [1., 0., 0.], [0., 1., 0.]),
        ([0., 0., -1.], [-1., 0., 0.], [0., 1., 0.]),
    ];
    let mut out = Vec::new();
    for (n, u, w) in faces {
        let (n, u, w) = (DVec3::from(n), DVec3::from(u), DVec3::from(w));
        let c: Vec<Vec3> = [(-1., -1.), (1., -1.), (1., 1.), (-1., 1.)]
            .iter()
            .map(|&(s, t)| (m * ((n + s * u + t * w) * h)).as_vec3())
            .collect();
        out.push(TriangleEdges::new(c[0], c[1], c[2]));
        out.push(TriangleEdges::new(c[0], c[2], c[3]));
    }
    out
}

/// The triangles of W1 or W2, in the script's order.
pub fn geometry(w2: bool) -> Vec<TriangleEdges> {
    let mut tris = Vec::new();
    let mut place = |v: &[Vec3], idx: &[[usize; 3]], at: Vec3| {
        tris.extend(
            idx.iter()
                .map(|t| TriangleEdges::new(v[t[0]] + at, v[t[1]] + at, v[t[2]] + at)),
        );
    };
    if w2 {
        let (v, idx) = sphere(0.20, 125, 126);
        for r in 0..4 {
            for c in 0..8 {
                // The script computes the offsets in f64 and stores them in f32.
                let at = Vec3::new(
                    (-1.47 + 0.42 * c as f64) as f32,
                    (0.66 - 0.44 * r as f64) as f32,
                    0.0,
                );
                place(&v, &idx, at);
            }
        }
    } else {
        let (v, idx) = sphere(0.28, 15, 16);
        for p in [
            (1.10, 0.0),
            (0.55, 0.52),
            (-0.55, 0.52),
            (-1.10, 0.0),
            (-0.55, -0.52),
            (0.55, -0.52),
        ] {
            place(&v, &idx, Vec3::new(p.0, p.1, 0.0));
        }
        let rot = |axis: char, deg: f64| {
            let (s, c) = deg.to_radians().sin_cos();
            if axis == 'x' {
                DMat3::from_cols_array(&[1., 0., 0., 0., c, s, 0., -s, c])
            } else {
                DMat3::from_cols_array(&[c, 0., -s, 0., 1., 0., s, 0., c])
            }
        };
        tris.extend(rotated_box(0.25, rot('y', 35.0) * rot('x', 25.0)));
    }
    tris
}

/// The primary ray through pixel (x, y): vertical field of view 45°, direction normalised
/// in f64 and stored in f32, as the script makes it.
pub fn primary(x: usize, y: usize) -> Ray {
    let t = 22.5f64.to_radians().tan();
    let r = t * W as f64 / H as f64;
    let px = ((x as f64 + 0.5) / W as f64 * 2.0 - 1.0) * r;
    let py = (1.0 - (y as f64 + 0.5) / H as f64 * 2.0) * t;
    let d = DVec3::new(px, py, -1.0).normalize().as_vec3();
    Ray::new(EYE, d, 0.0, f32::INFINITY)
}

/// The shadow ray of R3 from the hit of `ray` at `t` on `tri`.
pub fn shadow(ray: &Ray, t: f32, tri: &TriangleEdges) -> Ray {
    let p = ray.at(t);
    let mut ng = tri.e1.cross(tri.e2).normalize();
    if ng.dot(ray.dir) > 0.0 {
        ng = -ng;
    }
    let p = p + 1e-4 * ng;
    let to = LIGHT - p;
    let dist = to.length();
    Ray::new(p, to / dist, 0.0, dist)
}

/// The median of `v` (sorted in place).
fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Runs workload `name` (R1, R2 or R3) `reps` times and prints its RESULT line.
pub fn run(name: &str, reps: usize) -> Result<(), String> {
    let (w2, occlusion) = match name {
        "R1" => (true, false),
        "R2" => (false, false),
        "R3" => (true, true),
        other => return Err(format!("unknown workload '{other}' (R1, R2 or R3)")),
    };
    let tris = geometry(w2);
    let t0 = Instant::now();
    let bvh = Bvh::build(&tris);
    let build_ms = t0.elapsed().as_secs_f64() * 1e3;
    let mut rays: Vec<Ray> = (0..W * H).map(|k| primary(k % W, k / W)).collect();
    if occlusion {
        rays = rays
            .par_iter()
            .filter_map(|r| {
                let h = bvh.closest(r, |_, _| true)?;
                Some(shadow(r, h.t, &tris[h.triangle as usize]))
            })
            .collect();
    }
    let cast = || -> (u64, u64) {
        if occlusion {
            let n = rays.par_iter().filter(|r| bvh.occluded(r)).count() as u64;
            (n, n)
        } else {
            rays.par_iter()
                .filter_map(|r| bvh.closest(r, |_, _| true))
                .map(|h| (1u64, h.triangle as u64))
                .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
        }
    };
    let mut times = Vec::with_capacity(reps);
    let mut result = (0, 0);
    for _ in 0..reps.max(1) {
        let t = Instant::now();
        result = cast();
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let med = median(&mut times);
    println!(
        "RESULT workload={name} engine=j3d-{}T rays={} hits={} checksum={} build_ms={build_ms:.1} median_ms={med:.2} mrays_s={:.2}",
        rayon::current_num_threads(),
        rays.len(),
        result.0,
        result.1,
        rays.len() as f64 / med / 1e3
    );
    Ok(())
}
