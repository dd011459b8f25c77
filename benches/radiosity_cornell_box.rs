//! Figures on the Cornell box (RadiosityExample): patches, elements, form-factor time per
//! shot, shots and wall time to residual 1 % and 0.1 % by progressive refinement, and the
//! same with Gauss–Seidel (all rows, then sweeps). Each figure is the median of `RUNS` runs
//! made one after the other in this process. The rows are computed in rounds that
//! alternate one by one (serial) and all in parallel, each with the process's CPU time
//! beside the wall time: on a machine shared with other work the CPU time says how much of
//! the cores the process got.
//!
//! `cargo bench --bench radiosity_cornell_box` (the patch areas to measure may be
//! given as arguments: `-- 0.04 0.01`).

use j3d::radiosity::*;
use std::sync::Arc;
use std::time::{Duration, Instant};

const RUNS: usize = 3;

/// The process's CPU time (user + system) in seconds, from /proc/self/stat (Linux; 0
/// elsewhere).
fn cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return 0.0;
    };
    // The fields after the command name in parentheses; utime and stime are the 12th and
    // 13th of them, in clock ticks (100 a second on Linux).
    let fields: Vec<&str> = stat
        .rsplit(')')
        .next()
        .unwrap_or("")
        .split_whitespace()
        .collect();
    let tick = |i: usize| {
        fields
            .get(i)
            .and_then(|f| f.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    (tick(11) + tick(12)) / 100.0
}

fn median_f(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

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
        let (mut serial, mut parallel) = (Vec::new(), Vec::new());
        let mut ff = form_factors(&snap, area);
        for _ in 0..RUNS {
            ff = form_factors(&snap, area);
            let (t, cpu) = (Instant::now(), cpu_seconds());
            for i in 0..patches {
                ff.row(i);
            }
            serial.push((t.elapsed().as_secs_f64(), cpu_seconds() - cpu));
            ff = form_factors(&snap, area);
            let (t, cpu) = (Instant::now(), cpu_seconds());
            ff.compute_all(&Cancel::new()).unwrap();
            parallel.push((t.elapsed().as_secs_f64(), cpu_seconds() - cpu));
        }
        for (name, runs) in [("one by one", serial), ("in parallel", parallel)] {
            let wall = median_f(runs.iter().map(|r| r.0).collect());
            let cpu = median_f(runs.iter().map(|r| r.1).collect());
            println!(
                "  Gauss-Seidel: all {patches} rows {name}: {wall:.2} s wall, {cpu:.2} s CPU ({:.2} cores used)",
                cpu / wall
            );
        }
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
