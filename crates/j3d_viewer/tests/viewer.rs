//! The viewer driven through its interface (egui_kittest: no window, no GPU): what it lists,
//! that the picture it shows is exactly the renderer's, and that the animation controls set
//! the time the picture is rendered at.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use j3d_lectures::LECTURES;
use j3d_render::Renderer;
use j3d_viewer::app::STEP_MS;
use j3d_viewer::{ViewerApp, ViewerOptions};
use std::time::{Duration, Instant};

fn viewer(lecture: &str) -> Harness<'static, ViewerApp> {
    Harness::builder()
        .with_size([1000.0, 700.0])
        .build_eframe(|cc| {
            ViewerApp::new(
                &cc.egui_ctx,
                ViewerOptions {
                    lecture: Some(lecture.into()),
                    screenshot: None,
                },
            )
            .unwrap()
        })
}

/// Steps the interface until the picture on screen answers the newest request.
fn settle(h: &mut Harness<'static, ViewerApp>) {
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(60) {
        h.step();
        if h.state().is_current() {
            h.step();
            return;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    panic!("the viewer never showed its picture");
}

/// The renderer's own picture for what the viewer shows.
fn reference(h: &Harness<'static, ViewerApp>) -> image::RgbaImage {
    let job = h.state().shown().unwrap().job;
    let u = (job.lecture.build)().unwrap();
    let mut r = Renderer::new(job.options);
    r.render(
        u.get_locale(),
        u.get_viewer().get_view(),
        job.width,
        job.height,
        job.time_ms,
    )
    .unwrap()
    .image
    .clone()
}

#[test]
fn every_example_is_listed_by_java_name_and_title() {
    let h = viewer("lighting_example");
    for l in LECTURES {
        assert!(
            h.query_all_by_label(l.java_name).next().is_some(),
            "{} is not listed",
            l.java_name
        );
        assert!(
            h.query_all_by_label(l.title).next().is_some(),
            "the title of {} is not shown",
            l.java_name
        );
    }
}

#[test]
fn choosing_an_example_shows_the_renderers_picture_of_it() {
    let mut h = viewer("lighting_example");
    settle(&mut h);
    h.get_by_label("ShadingExample").click();
    settle(&mut h);
    assert_eq!(h.state().lecture().java_name, "ShadingExample");
    let shown = h.state().shown().unwrap();
    assert_eq!(shown.job.lecture.id, "shading_example");
    // The canvas fills the central panel: wider than half the window, never empty.
    assert!(shown.job.width > 500 && shown.job.height > 400, "{shown:?}");
    assert!(h.state().picture().unwrap() == &reference(&h));
    // The toolbar says what is shown and how long it took.
    let size = format!("{}×{}", shown.job.width, shown.job.height);
    assert!(h.query_by_label_contains(&size).is_some());
}

#[test]
fn pause_step_and_the_picture_follow_the_animation_time() {
    // An animated example starts playing.
    let mut h = viewer("moving_light");
    h.step();
    h.get_by_label("Pause").click();
    h.step();
    h.step();
    assert!(h.query_by_label("Play").is_some());
    let t0 = h.state().time_ms();
    h.get_by_label("Step").click();
    h.step();
    h.step();
    assert_eq!(h.state().time_ms(), t0 + STEP_MS);
    // Paused, the clock stands still, and the picture is rendered at exactly that time.
    std::thread::sleep(Duration::from_millis(50));
    settle(&mut h);
    assert_eq!(h.state().time_ms(), t0 + STEP_MS);
    assert_eq!(h.state().shown().unwrap().job.time_ms, t0 + STEP_MS);
    assert!(h.state().picture().unwrap() == &reference(&h));
}

#[test]
fn an_unknown_example_is_an_error_not_a_panic() {
    let ctx = eframe::egui::Context::default();
    let err = ViewerApp::new(
        &ctx,
        ViewerOptions {
            lecture: Some("NoSuchExample".into()),
            screenshot: None,
        },
    )
    .err()
    .unwrap();
    assert!(err.contains("NoSuchExample"), "{err}");
}
