//! Benchmarks of the ray tracer on lecture scenes at 800×600, side by side with the
//! rasterizer's frame of the same scene in the same run: a whole frame (behaviours, snapshot,
//! BVH, rays) with the BVH built, and refitted from the last frame's (as the viewer traces),
//! and the BVH build alone. `cargo bench -p j3d_raytrace`.

use criterion::{Criterion, criterion_group, criterion_main};
use j3d_raytrace::{Progress, RayTraceOptions, RayTracer, TraceScene};
use j3d_render::{Renderer, Snapshot};
use std::hint::black_box;

const SIZE: (u32, u32) = (800, 600);

fn frames(c: &mut Criterion) {
    let mut g = c.benchmark_group("frame_800x600");
    g.sample_size(20);
    for id in ["lighting_example", "ray_tracing_example"] {
        let u = (j3d_lectures::find(id).unwrap().build)().unwrap();
        let (locale, view) = (u.get_locale(), u.get_viewer().get_view());
        let mut raster = Renderer::default();
        g.bench_function(format!("{id}/raster"), |b| {
            b.iter(|| {
                black_box(
                    raster
                        .render(locale, view, SIZE.0, SIZE.1, 0.0)
                        .unwrap()
                        .stats,
                )
            })
        });
        let tracer = RayTracer::new(RayTraceOptions {
            depth: 5,
            ..Default::default()
        })
        .unwrap();
        g.bench_function(format!("{id}/raytrace_depth5"), |b| {
            b.iter(|| {
                black_box(
                    tracer
                        .render(locale, view, SIZE, 0.0, &Progress::default())
                        .unwrap()
                        .stats,
                )
            })
        });
        // Frame after frame, as the viewer traces: the shapes' BVHs are refitted, not built.
        let mut cache = j3d_raytrace::BvhCache::default();
        g.bench_function(format!("{id}/raytrace_depth5_cached"), |b| {
            b.iter(|| {
                black_box(
                    tracer
                        .render_cached(locale, view, SIZE, 0.0, &Progress::default(), &mut cache)
                        .unwrap()
                        .stats,
                )
            })
        });
    }
    g.finish();
}

fn bvh_build(c: &mut Criterion) {
    let u = (j3d_lectures::find("ray_tracing_example").unwrap().build)().unwrap();
    let snap = Snapshot::take(u.get_locale(), u.get_viewer().get_view(), SIZE.0, SIZE.1);
    c.bench_function("bvh_build/ray_tracing_example", |b| {
        b.iter(|| black_box(TraceScene::new(&snap).triangle_count()))
    });
}

criterion_group!(benches, frames, bvh_build);
criterion_main!(benches);
