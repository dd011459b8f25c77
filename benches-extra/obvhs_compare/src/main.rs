//! Our BVH (j3d_raytrace::Bvh, binned SAH, binary) against obvhs's CWBVH (PLOC + reinsertion,
//! 8-wide compressed nodes, SSE node test) on exactly the rays of `j3d bench -w R1|R2|R3`
//! (the workload code is src/raycast.rs of the j3d crate, included as it is).
//!
//! Both cast through the same triangle test (j3d_raytrace's Möller–Trumbore on
//! `TriangleEdges`, the triangles stored in each BVH's leaf order), so what differs is the
//! hierarchy and its traversal only. A third engine, obvhs-tri, is obvhs's hierarchy with its
//! own triangle test (`obvhs::triangle::Triangle::intersect`), the way its examples use it;
//! its hit counts are printed (rays grazing a shared edge may differ from ours). Rounds
//! alternate (ours, obvhs, obvhs-tri, ours, obvhs, ...); the medians are printed.
//!
//!     cargo run --release -- [rounds] [preset]      # preset: fast | medium (default) | slow

#[allow(dead_code)]
#[path = "../../../src/raycast.rs"]
mod raycast;

use glam::Vec3A;
use j3d_raytrace::triangle::TriangleEdges;
use j3d_raytrace::{Bvh, Ray};
use obvhs::BvhBuildParams;
use obvhs::cwbvh::CwBvh;
use obvhs::cwbvh::builder::build_cwbvh_from_tris;
use obvhs::ray::RayHit;
use obvhs::triangle::Triangle;
use rayon::prelude::*;
use std::time::{Duration, Instant};

/// obvhs's BVH with the triangles in its leaf order.
struct Obvhs {
    bvh: CwBvh,
    tris: Vec<TriangleEdges>,
    /// The same triangles as obvhs's own type, for its own triangle test (engine obvhs-tri).
    otris: Vec<Triangle>,
}

fn build_obvhs(tris: &[TriangleEdges], params: BvhBuildParams) -> Obvhs {
    let obv: Vec<Triangle> = tris
        .iter()
        .map(|t| Triangle {
            v0: t.v0.into(),
            v1: (t.v0 + t.e1).into(),
            v2: (t.v0 + t.e2).into(),
        })
        .collect();
    let bvh = build_cwbvh_from_tris(&obv, params, &mut Duration::default());
    let otris = bvh
        .primitive_indices
        .iter()
        .map(|&i| obv[i as usize])
        .collect();
    let tris = bvh
        .primitive_indices
        .iter()
        .map(|&i| tris[i as usize])
        .collect();
    Obvhs { bvh, tris, otris }
}

fn to_obvhs(r: &Ray) -> obvhs::ray::Ray {
    obvhs::ray::Ray::new(Vec3A::from(r.origin), Vec3A::from(r.dir), r.t_min, r.t_max)
}

impl Obvhs {
    /// Closest hit: (t, triangle id in the workload's order).
    fn closest(&self, r: &Ray) -> Option<(f32, u32)> {
        let mut hit = RayHit::none();
        self.bvh
            .ray_traverse(to_obvhs(r), &mut hit, |o, i| {
                self.tris[i]
                    .intersect(r, o.tmax)
                    .map_or(f32::INFINITY, |h| h.0)
            })
            .then(|| (hit.t, self.bvh.primitive_indices[hit.primitive_id as usize]))
    }

    /// [`Obvhs::closest`] with obvhs's own triangle test.
    fn closest_own(&self, r: &Ray) -> Option<(f32, u32)> {
        let mut hit = RayHit::none();
        self.bvh
            .ray_traverse(to_obvhs(r), &mut hit, |o, i| self.otris[i].intersect(o))
            .then(|| (hit.t, self.bvh.primitive_indices[hit.primitive_id as usize]))
    }

    fn occluded_own(&self, r: &Ray) -> bool {
        !self
            .bvh
            .ray_traverse_miss(to_obvhs(r), |o, i| self.otris[i].intersect(o))
    }

    fn occluded(&self, r: &Ray) -> bool {
        !self.bvh.ray_traverse_miss(to_obvhs(r), |o, i| {
            self.tris[i]
                .intersect(r, o.tmax)
                .map_or(f32::INFINITY, |h| h.0)
        })
    }
}

/// What one ray gives: the triangle hit (closest hit), or `Some(0)` when occluded (any hit).
type CastFn<'a> = dyn Fn(&Ray) -> Option<u32> + Sync + 'a;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[derive(Default)]
struct Times {
    build_ms: Vec<f64>,
    cast_1t: Vec<f64>,
    cast_2t: Vec<f64>,
}

/// Casts `rays` (closest hit, or any hit when `occlusion`) with `f`, on the current pool;
/// returns (hits, sum of triangle ids) and the seconds it took.
fn cast(rays: &[Ray], parallel: bool, f: &CastFn) -> ((u64, u64), f64) {
    let t = Instant::now();
    let r = if parallel {
        rays.par_iter()
            .filter_map(f)
            .map(|id| (1u64, id as u64))
            .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
    } else {
        rays.iter()
            .filter_map(f)
            .fold((0u64, 0u64), |a, id| (a.0 + 1, a.1 + id as u64))
    };
    (r, t.elapsed().as_secs_f64())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rounds: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(5);
    let (preset, params) = match args.get(2).map(String::as_str).unwrap_or("medium") {
        "fast" => ("fast_build", BvhBuildParams::fast_build()),
        "slow" => ("slow_build", BvhBuildParams::slow_build()),
        _ => ("medium_build", BvhBuildParams::medium_build()),
    };
    let pool1 = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let pool2 = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    println!(
        "obvhs {preset}, obvhs parallel build: {}, {rounds} rounds",
        cfg!(feature = "parallel")
    );
    let primary: Vec<Ray> = (0..raycast::W * raycast::H)
        .map(|k| raycast::primary(k % raycast::W, k / raycast::W))
        .collect();
    for (geom, w2) in [("W2", true), ("W1", false)] {
        let tris = raycast::geometry(w2);
        println!("{geom}: {} triangles", tris.len());
        // The shadow rays of R3 come from the R1 hits (of our BVH, as `j3d bench` makes them).
        let shadow: Vec<Ray> = {
            let bvh = Bvh::build(&tris);
            primary
                .par_iter()
                .filter_map(|r| {
                    let h = bvh.closest(r, |_, _| true)?;
                    Some(raycast::shadow(r, h.t, &tris[h.triangle as usize]))
                })
                .collect()
        };
        let workloads: Vec<(&str, &[Ray], bool)> = if w2 {
            vec![("R1", &primary, false), ("R3", &shadow, true)]
        } else {
            vec![("R2", &primary, false)]
        };
        let mut ours_t: Vec<Times> = workloads.iter().map(|_| Times::default()).collect();
        let mut obv_t: Vec<Times> = workloads.iter().map(|_| Times::default()).collect();
        let mut own_t: Vec<Times> = workloads.iter().map(|_| Times::default()).collect();
        let mut hits0: Vec<u64> = vec![0; workloads.len()];
        let mut checked = false;
        for _round in 0..rounds {
            for engine in 0..3 {
                let t0 = Instant::now();
                let (ours, obv) = if engine == 0 {
                    (Some(pool1.install(|| Bvh::build(&tris))), None)
                } else {
                    (None, Some(pool2.install(|| build_obvhs(&tris, params))))
                };
                let build_ms = t0.elapsed().as_secs_f64() * 1e3;
                let f_closest: Box<CastFn<'_>> = match (&ours, &obv) {
                    (Some(b), _) => Box::new(|r| b.closest(r, |_, _| true).map(|h| h.triangle)),
                    (_, Some(o)) if engine == 1 => Box::new(|r| o.closest(r).map(|h| h.1)),
                    (_, Some(o)) => Box::new(|r| o.closest_own(r).map(|h| h.1)),
                    _ => unreachable!(),
                };
                let f_occl: Box<CastFn<'_>> = match (&ours, &obv) {
                    (Some(b), _) => Box::new(|r| b.occluded(r).then_some(0)),
                    (_, Some(o)) if engine == 1 => Box::new(|r| o.occluded(r).then_some(0)),
                    (_, Some(o)) => Box::new(|r| o.occluded_own(r).then_some(0)),
                    _ => unreachable!(),
                };
                for (k, &(name, rays, occl)) in workloads.iter().enumerate() {
                    let f: &CastFn = if occl { &*f_occl } else { &*f_closest };
                    let times = match engine {
                        0 => &mut ours_t[k],
                        1 => &mut obv_t[k],
                        _ => &mut own_t[k],
                    };
                    times.build_ms.push(build_ms);
                    let (r1, s1) = pool1.install(|| cast(rays, false, f));
                    let (r2, s2) = pool2.install(|| cast(rays, true, f));
                    assert_eq!(r1, r2, "{name}: 1 and 2 threads disagree");
                    if engine == 0 {
                        hits0[k] = r1.0;
                    } else if engine == 1 {
                        assert_eq!(r1.0, hits0[k], "{name}: obvhs hits differ from ours");
                    }
                    times.cast_1t.push(s1);
                    times.cast_2t.push(s2);
                    println!(
                        "  {name} {:5} build {build_ms:7.1} ms  1T {:6.2} Mrays/s  2T {:6.2} Mrays/s  hits {} checksum {}",
                        ["ours", "obvhs", "obvhs-tri"][engine],
                        rays.len() as f64 / s1 / 1e6,
                        rays.len() as f64 / s2 / 1e6,
                        r1.0,
                        r1.1
                    );
                }
                // Once per geometry, with both hierarchies at hand: same hits, same t.
                if engine == 1 && !checked {
                    checked = true;
                    let ours = Bvh::build(&tris);
                    let o = obv.as_ref().unwrap();
                    for &(name, rays, occl) in &workloads {
                        let (mut differ, mut worst) = (0usize, 0f32);
                        let mut sampled = 0;
                        for r in rays.iter() {
                            if occl {
                                differ += (ours.occluded(r) != o.occluded(r)) as usize;
                                continue;
                            }
                            let (a, b) = (ours.closest(r, |_, _| true), o.closest(r));
                            match (a, b) {
                                (Some(a), Some(b)) => {
                                    sampled += 1;
                                    worst = worst.max((a.t - b.0).abs());
                                }
                                (None, None) => {}
                                _ => differ += 1,
                            }
                        }
                        println!(
                            "  {name} check: {differ} rays hit in one and not the other; largest |t_ours - t_obvhs| = {worst:e} over {sampled} hits"
                        );
                        assert_eq!(differ, 0, "{name}: hit sets differ");
                        assert!(worst <= 1e-4, "{name}: nearest t differs by {worst}");
                    }
                }
            }
        }
        for (k, &(name, rays, _)) in workloads.iter().enumerate() {
            for (engine, t) in [
                ("ours", &mut ours_t[k]),
                ("obvhs", &mut obv_t[k]),
                ("obvhs-tri", &mut own_t[k]),
            ] {
                let n = rays.len() as f64;
                println!(
                    "MEDIAN workload={name} engine={engine} rays={} build_ms={:.1} mrays_s_1t={:.2} mrays_s_2t={:.2}",
                    rays.len(),
                    median(&mut t.build_ms),
                    n / median(&mut t.cast_1t) / 1e6,
                    n / median(&mut t.cast_2t) / 1e6,
                );
            }
        }
    }
}
