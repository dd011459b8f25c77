//! The viewer's radiosity mode without a window: the solver thread's state machine (step,
//! reset, play to a residual, a scene change starting again, a scene it cannot solve) and
//! the picture and probe drawn from it.

use j3d_radiosity::{MeshOptions, SolveSettings};
use j3d_render::{Renderer, Snapshot};
use j3d_viewer::radiosity_solver::{Command, DEFAULT_UNTIL, RadiositySolver, SolverState, Status};
use j3d_viewer::radiosity_view::RadiosityView;
use std::time::{Duration, Instant};

/// A lecture's snapshot on a `w × h` canvas.
fn snapshot(id: &str, w: u32, h: u32) -> Snapshot {
    let lecture = j3d_lectures::find(id).unwrap();
    let u = (lecture.build)().unwrap();
    Renderer::default().snapshot(u.get_locale(), u.get_viewer().get_view(), w, h)
}

/// Coarse settings, so that the tests solve quickly.
fn settings() -> SolveSettings {
    SolveSettings {
        mesh: MeshOptions {
            patch_area: 0.16,
            element_subdivision: 1,
        },
        hemicube: 32,
        direct_light: false,
    }
}

/// Waits (at most a minute) for the solver's state to satisfy `done`.
fn wait(solver: &RadiositySolver, what: &str, done: impl Fn(&SolverState) -> bool) -> SolverState {
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(60) {
        let s = solver.state();
        if done(&s) {
            return s;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    panic!(
        "the solver never got to: {what} ({:?})",
        solver.state().status
    );
}

#[test]
fn step_reset_and_play() {
    let solver = RadiositySolver::spawn(|| {});
    assert_eq!(solver.state().status, Status::NoScene);
    let snap = snapshot("radiosity_example", 64, 64);
    let key = solver.offer(&snap, settings(), None);
    let s = wait(&solver, "meshed", |s| {
        s.key == Some(key) && s.status == Status::Paused
    });
    assert_eq!((s.iterations, s.residual, s.scenes), (0, 1.0, 1));
    assert_eq!(*s.history, [[0.0, 1.0]]);
    // The same scene seen from elsewhere (another canvas) is not solved again.
    assert_eq!(
        solver.offer(&snapshot("radiosity_example", 80, 50), settings(), None),
        key
    );

    for _ in 0..3 {
        solver.send(Command::Step);
    }
    let s = wait(&solver, "three shots", |s| s.iterations == 3);
    assert_eq!(s.status, Status::Paused);
    assert_eq!(s.history.len(), 4);
    assert!(
        s.history.windows(2).all(|w| w[1][1] < w[0][1]),
        "{:?}",
        s.history
    );
    let faces = s.hemicube.expect("the shooter's hemicube");
    assert_eq!(faces[0].len(), 32 * 32);
    assert!(faces[1..].iter().all(|f| f.len() == 32 * 16));
    assert!(s.shooter.is_some());

    solver.send(Command::Reset);
    let s = wait(&solver, "reset", |s| s.iterations == 0);
    assert_eq!((s.residual, s.history.len(), s.shooter), (1.0, 1, None));
    assert_eq!(s.scenes, 1, "a reset keeps the scene");

    solver.send(Command::Play(0.05));
    let s = wait(&solver, "converged", |s| s.status == Status::Converged);
    assert!(
        s.residual <= 0.05 && s.iterations > 3,
        "{} {}",
        s.iterations,
        s.residual
    );
    assert_eq!(s.history.len(), s.iterations + 1);
}

#[test]
fn a_changed_scene_stops_the_solve_and_starts_again() {
    let solver = RadiositySolver::spawn(|| {});
    let snap = snapshot("radiosity_example", 64, 64);
    let key = solver.offer(&snap, settings(), None);
    wait(&solver, "meshed", |s| s.key == Some(key));
    solver.send(Command::Play(1e-9));
    wait(&solver, "shooting", |s| {
        s.status == Status::Playing && s.iterations > 2
    });
    // An edit: the first lit shape's diffuse colour.
    let mut edited = snapshot("radiosity_example", 64, 64);
    let shape = edited.shapes.iter_mut().find(|s| s.appearance.lit).unwrap();
    shape.appearance.material.diffuse *= 0.5;
    let new_key = solver.offer(&edited, settings(), None);
    assert_ne!(new_key, key);
    let s = wait(&solver, "the new scene", |s| s.key == Some(new_key));
    assert_eq!(s.scenes, 2);
    solver.send(Command::Pause);
    let s = wait(&solver, "paused", |s| s.status == Status::Paused);
    assert_eq!(s.key, Some(new_key));
    // Other solver settings are another solution too.
    let finer = SolveSettings {
        hemicube: 64,
        ..settings()
    };
    assert_ne!(solver.offer(&edited, finer, None), new_key);
    wait(&solver, "the third scene", |s| s.scenes == 3);
}

#[test]
fn a_scene_without_emitter_says_why() {
    let solver = RadiositySolver::spawn(|| {});
    let key = solver.offer(&snapshot("lighting_example", 64, 64), settings(), None);
    let s = wait(&solver, "failed", |s| matches!(s.status, Status::Failed(_)));
    let Status::Failed(e) = s.status else {
        unreachable!()
    };
    assert!(e.starts_with("nothing to shoot"), "{e}");
    assert_eq!(s.key, None);
    assert_ne!(key, 0);
    // Step and play do nothing (and do not panic) without a solution; each is answered.
    let v = solver.version();
    solver.send(Command::Step);
    solver.send(Command::Play(0.01));
    solver.send(Command::Reset);
    let s = wait(&solver, "the commands answered", |s| s.version >= v + 3);
    assert!(matches!(s.status, Status::Failed(_)) && s.iterations == 0);
}

/// The picture is the solution's (it changes as light is shot), and a probe on it asks the
/// solver for the breakdown of the element under the pixel, whose contributions add up to
/// its gathered radiosity.
#[test]
fn the_picture_and_the_probe_follow_the_solver() {
    let solver = RadiositySolver::spawn(|| {});
    let snap = snapshot("radiosity_example", 96, 96);
    let view = |version| RadiosityView {
        solver: solver.clone(),
        halves: [true, false],
        settings: settings(),
        ambient: false,
        wire: version == u64::MAX,
        exposure: 1.0,
        version,
        side_file: None,
        cache: Default::default(),
    };
    let mut renderer = Renderer::default();
    // Offered by the first picture, which cannot be drawn yet.
    let first = view(0).draw(&snap, &mut renderer, None);
    let s = wait(&solver, "meshed", |s| s.mesh.is_some());
    let before = first
        .or_else(|| view(s.version).draw(&snap, &mut renderer, None))
        .unwrap()
        .image;
    for _ in 0..5 {
        solver.send(Command::Step);
    }
    let s = wait(&solver, "five shots", |s| s.iterations == 5);
    let after = view(s.version)
        .draw(&snap, &mut renderer, Some([30, 88]))
        .unwrap()
        .image;
    let sum = |img: &image::RgbaImage| img.pixels().map(|p| p.0[0] as u64).sum::<u64>();
    assert!(sum(&after) > sum(&before), "light spread");
    // The patch mesh over it: dark lines on the lit floor, the shooter outlined in yellow.
    let wired = view(u64::MAX)
        .draw(&snap, &mut renderer, Some([30, 88]))
        .unwrap()
        .image;
    let dark = |img: &image::RgbaImage| img.pixels().filter(|p| p.0[0] < 20 && p.0[1] < 20).count();
    assert!(
        dark(&wired) > dark(&after) + 100,
        "{} {}",
        dark(&wired),
        dark(&after)
    );
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/test-output");
    std::fs::create_dir_all(&out).unwrap();
    image::imageops::resize(&wired, 384, 384, image::imageops::FilterType::Nearest)
        .save(out.join("radiosity_wire.png"))
        .unwrap();
    let s = wait(&solver, "the probe", |s| s.gathered.is_some());
    let g = s.gathered.unwrap();
    let mesh = s.mesh.unwrap();
    assert!(mesh.patches[g.patch].normal.y > 0.99, "a floor patch");
    assert!(g.gathered().max_element() > 0.0);
    let error = (g.total() - g.gathered()).abs().max_element() / g.radiosity.max_element();
    assert!(error < 1e-4, "{error}");
}

/// Play pressed before the scene arrived (the viewer's `--tool radiosity`) shoots once it
/// does.
#[test]
fn play_before_the_scene_waits_for_it() {
    let solver = RadiositySolver::spawn(|| {});
    solver.send(Command::Play(0.05));
    std::thread::sleep(Duration::from_millis(50));
    solver.offer(&snapshot("radiosity_example", 64, 64), settings(), None);
    let s = wait(&solver, "converged", |s| s.status == Status::Converged);
    assert!(s.iterations > 0 && s.residual <= 0.05);
}

/// A solution converged by play is written to the side file; a new solver on the same
/// scene starts from it (converged, no shot needed), one on an edited scene does not use
/// it and says why.
#[test]
fn the_side_file_keeps_the_solution() {
    let dir = std::env::temp_dir().join(format!("j3d-side-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let side = dir.join("box.radiosity");
    let snap = snapshot("radiosity_example", 64, 64);
    let first = RadiositySolver::spawn(|| {});
    first.offer(&snap, settings(), Some(side.clone()));
    first.send(Command::Play(DEFAULT_UNTIL));
    let solved = wait(&first, "converged", |s| s.status == Status::Converged);
    assert!(side.exists());
    assert!(
        solved
            .note
            .as_deref()
            .unwrap()
            .starts_with("solution saved to")
    );

    let second = RadiositySolver::spawn(|| {});
    let written = std::fs::metadata(&side).unwrap().modified().unwrap();
    second.offer(&snap, settings(), Some(side.clone()));
    let s = wait(&second, "read", |s| s.mesh.is_some());
    assert_eq!(s.status, Status::Converged);
    // Play on a solution read converged: nothing to shoot (play's answer, then its end),
    // nothing written again.
    let v = s.version;
    second.send(Command::Play(DEFAULT_UNTIL));
    let s = wait(&second, "play answered", |s| s.version >= v + 2);
    assert_eq!(
        std::fs::metadata(&side).unwrap().modified().unwrap(),
        written
    );
    assert_eq!(s.status, Status::Converged);
    assert_eq!(
        (s.iterations, s.residual),
        (solved.iterations, solved.residual)
    );
    assert_eq!(s.radiosity, solved.radiosity);
    assert!(s.note.as_deref().unwrap().starts_with("solution read from"));

    let mut edited = snapshot("radiosity_example", 64, 64);
    let shape = edited.shapes.iter_mut().find(|s| s.appearance.lit).unwrap();
    shape.appearance.material.diffuse *= 0.5;
    let third = RadiositySolver::spawn(|| {});
    third.offer(&edited, settings(), Some(side.clone()));
    let s = wait(&third, "meshed", |s| s.mesh.is_some());
    assert_eq!(s.iterations, 0);
    let note = s.note.unwrap();
    assert!(
        note.contains("not used") && note.contains("another scene"),
        "{note}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Through the interface: "radiosity" in the renderer menu draws the solution, the
/// Radiosity tab's Step shoots once a click and Reset goes back, and the picture on screen
/// answers the solver's state.
#[test]
fn the_renderer_menu_and_the_radiosity_tab_drive_the_solver() {
    use egui_kittest::Harness;
    use egui_kittest::kittest::Queryable;
    use j3d_viewer::{ViewerApp, ViewerOptions};
    let mut h = Harness::builder()
        .with_size([1300.0, 800.0])
        .build_eframe(|cc| {
            ViewerApp::new(
                &cc.egui_ctx,
                ViewerOptions {
                    lecture: Some("radiosity_example".into()),
                    ..Default::default()
                },
            )
            .unwrap()
        });
    let until =
        |h: &mut Harness<'static, ViewerApp>, what: &str, done: &dyn Fn(&ViewerApp) -> bool| {
            let start = Instant::now();
            while start.elapsed() < Duration::from_secs(120) {
                h.step();
                if done(h.state()) {
                    return;
                }
                std::thread::sleep(Duration::from_millis(5));
            }
            panic!("the viewer never got to: {what}");
        };
    until(&mut h, "a picture", &|a| a.picture().is_some());
    h.get_by_label("renderer").click();
    h.step();
    h.step();
    h.get_by_label("radiosity").click();
    h.step();
    h.get_by_label("Radiosity").click();
    h.step();
    until(&mut h, "meshed", &|a| {
        a.radiosity().solver().state().mesh.is_some()
    });
    for _ in 0..2 {
        h.get_by_label("Step (1 shot)").click();
        h.step();
    }
    until(&mut h, "two shots", &|a| {
        a.radiosity().solver().state().iterations == 2
    });
    let version = h.state().radiosity().solver().version();
    until(&mut h, "the picture of the two shots", &|a| {
        a.is_current()
            && a.shown()
                .and_then(|s| s.job.radiosity.as_ref())
                .is_some_and(|r| r.halves == [true, false] && r.version >= version)
    });
    h.get_by_label("Reset").click();
    h.step();
    until(&mut h, "reset", &|a| {
        a.radiosity().solver().state().iterations == 0
    });
    assert_eq!(h.state().radiosity().solver().state().scenes, 1);
}
