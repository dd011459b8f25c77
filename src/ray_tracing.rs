//! `j3d render --renderer raytrace`: a frame ray traced on worker threads while the command
//! line shows a progress bar (indicatif; hidden when stderr is not a terminal).

use indicatif::{ProgressBar, ProgressStyle};
use j3d_raytrace::{Progress, RayTraceOptions, RayTracer, TraceStats, TracedFrame};
use j3d_utils::universe::SimpleUniverse;
use std::time::Duration;

/// Ray traces `universe` on a `width × height` canvas at `time_ms` with `options`, showing
/// the tiles done on stderr while it works.
pub fn trace_with_progress(
    universe: &SimpleUniverse,
    size: (u32, u32),
    time_ms: f64,
    options: RayTraceOptions,
) -> Result<TracedFrame, String> {
    let tracer = RayTracer::new(options).map_err(|e| e.to_string())?;
    let progress = Progress::default();
    let bar = ProgressBar::new(1);
    if let Ok(style) = ProgressStyle::with_template(
        "ray tracing {bar:40} {pos}/{len} tiles, {elapsed} (eta {eta})",
    ) {
        bar.set_style(style);
    }
    let frame = std::thread::scope(|s| {
        let work = s.spawn(|| {
            tracer.render(
                universe.get_locale(),
                universe.get_viewer().get_view(),
                size,
                time_ms,
                &progress,
            )
        });
        while !work.is_finished() {
            let (done, total) = progress.tiles();
            bar.set_length(total.max(1) as u64);
            bar.set_position(done as u64);
            std::thread::sleep(Duration::from_millis(100));
        }
        work.join()
    });
    bar.finish_and_clear();
    match frame {
        Ok(frame) => frame.map_err(|e| e.to_string()),
        Err(_) => Err("the ray tracer stopped unexpectedly".into()),
    }
}

/// One line about a ray-traced frame: the rays by kind, the time and the rate, the BVH.
pub fn summary(s: &TraceStats) -> String {
    format!(
        "ray traced: {} rays ({} primary, {} secondary, {} shadow) in {:.1} ms, {:.2} Mrays/s; BVH of {} triangles built in {:.1} ms",
        s.rays(),
        s.primary_rays,
        s.secondary_rays,
        s.shadow_rays,
        s.trace_seconds * 1e3,
        s.rays() as f64 / s.trace_seconds.max(1e-9) / 1e6,
        s.triangles,
        s.build_seconds * 1e3
    )
}
