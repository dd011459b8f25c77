//! Figures on the Cornell box (RadiosityExample): patches, elements, form-factor time per
//! shot, shots and wall time to residual 1 % and 0.1 % by progressive refinement, and the
//! same with Gauss–Seidel (all rows in parallel, then sweeps). Each figure is the median of
//! `RUNS` runs made one after the other in this process.
//!
//! `cargo bench --bench radiosity_cornell_box` (the patch areas to measure may be
//! given as arguments: `-- 0.04 0.01`).

use j3d::radiosity::*;
use std::sync::Arc;
use std::time::{Duration, Instant};

const RUNS: usize = 3;

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn snapshot() -> j3d::render::Snapshot {
    let u = j3d::lectures::radiosity::radiosity_example().unwrap();
    j3d::render::Renderer::default().snapshot(u.get_locale(), u.get_viewer().get_view(), 400, 400)
}

fn form_factors(snap: &j3d::render::Snapshot, patch_area: f32) -> FormFactors {
    let options = MeshOptions {
        patch_area,
        element_subdivision: 2,
    };
    FormFactors::new(Arc::new(PatchMesh::new(snap, options).unwrap()), 128).unwrap()
}

fn main() {
    let areas: Vec<f32> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let areas = if areas.is_empty() {
        vec![0.04, 0.01]
    } else {
        areas
    };
    let snap = snapshot();
    println!(
        "Cornell box, hemicube 128, 2 x 2 elements a patch, {} threads, median of {RUNS} runs",
        rayon::current_num_threads()
    );
    for area in areas {
        let ff = form_factors(&snap, area);
        let (patches, elements) = (ff.mesh().patches.len(), ff.mesh().elements.len());
        println!("patch area {area}: {patches} patches, {elements} elements");
        for residual in [0.01, 0.001] {
            let mut times = Vec::new();
            let mut shots = 0;
            let mut per_shot = Vec::new();
            for _ in 0..RUNS {
                let mut pr = ProgressiveRefinement::new(form_factors(&snap, area)).unwrap();
                let start = Instant::now();
                while pr.residual() > residual {
                    let next = pr.next_shooter().unwrap();
                    let fresh = !pr.form_factors().has_row(next);
                    let t = Instant::now();
                    pr.shoot();
                    if fresh {
                        per_shot.push(t.elapsed());
                    }
                }
                times.push(start.elapsed());
                shots = pr.iterations();
            }
            println!(
                "  progressive to residual {residual}: {shots} shots, {:.2} s; a shot with a new hemicube {:.2} ms",
                median(times).as_secs_f64(),
                median(per_shot).as_secs_f64() * 1e3
            );
        }
        let mut rows = Vec::new();
        let mut ff = form_factors(&snap, area);
        for _ in 0..RUNS {
            ff = form_factors(&snap, area);
            let t = Instant::now();
            ff.compute_all(&Cancel::new()).unwrap();
            rows.push(t.elapsed());
        }
        println!(
            "  Gauss-Seidel: all {patches} rows {:.2} s (parallel)",
            median(rows).as_secs_f64()
        );
        for tolerance in [0.01, 0.001] {
            let mut times = Vec::new();
            let mut sweeps = 0;
            for _ in 0..RUNS {
                let t = Instant::now();
                let stop = GaussSeidelStop {
                    tolerance,
                    max_sweeps: 1000,
                };
                sweeps = GaussSeidel::solve(&mut ff, stop, &Cancel::new(), &mut |_, _| {})
                    .unwrap()
                    .sweeps;
                times.push(t.elapsed());
            }
            println!(
                "    then {sweeps} sweeps to a change of {tolerance} in {:.3} s",
                median(times).as_secs_f64()
            );
        }
    }
}
