//! The viewer driven through its interface (egui_kittest: no window, no GPU): what it lists,
//! that the picture it shows is exactly the renderer's, and that the animation controls set
//! the time the picture is rendered at.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use j3d_lectures::LECTURES;
use j3d_render::{RenderOptions, Renderer};
use j3d_utils::universe::SimpleUniverse;
use j3d_viewer::app::STEP_MS;
use j3d_viewer::worker::Job;
use j3d_viewer::{ViewerApp, ViewerOptions};
use std::time::{Duration, Instant};

fn viewer(lecture: &str) -> Harness<'static, ViewerApp> {
    viewer_sized(lecture, [1300.0, 800.0])
}

fn viewer_sized(lecture: &str, size: [f32; 2]) -> Harness<'static, ViewerApp> {
    Harness::builder().with_size(size).build_eframe(|cc| {
        ViewerApp::new(
            &cc.egui_ctx,
            ViewerOptions {
                lecture: Some(lecture.into()),
                screenshot: None,
                probe: None,
                tool: Default::default(),
                measure_fps: None,
                window: None,
                split: None,
                start: Default::default(),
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

/// The renderer's picture of `u` with `options` on a `width ×` job-height canvas at the
/// job's time.
fn draw(u: &SimpleUniverse, options: RenderOptions, width: u32, job: &Job) -> image::RgbaImage {
    Renderer::new(options)
        .render(
            u.get_locale(),
            u.get_viewer().get_view(),
            width,
            job.height,
            job.time_ms,
        )
        .unwrap()
        .image
        .clone()
}

/// The renderer's own picture for what the viewer shows.
fn reference(h: &Harness<'static, ViewerApp>) -> image::RgbaImage {
    let job = h.state().shown().unwrap().job.clone();
    let u = (job.source.lecture().unwrap().build)().unwrap();
    draw(&u, job.options, job.width, &job)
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
    assert_eq!(h.state().source().name(), "ShadingExample");
    let shown = h.state().shown().unwrap();
    assert_eq!(shown.job.source.id(), "shading_example");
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
            probe: None,
            tool: Default::default(),
            measure_fps: None,
            window: None,
            split: None,
            start: Default::default(),
        },
    )
    .err()
    .unwrap();
    assert!(err.contains("NoSuchExample"), "{err}");
}

/// The screen position of canvas pixel (x, y) (centre of the pixel).
fn canvas_point(h: &Harness<'static, ViewerApp>, x: u32, y: u32) -> eframe::egui::Pos2 {
    let rect = h.get_by_label("canvas").rect();
    rect.min + eframe::egui::vec2(x as f32 + 0.5, y as f32 + 0.5)
}

fn click_at(h: &mut Harness<'static, ViewerApp>, pos: eframe::egui::Pos2) {
    h.hover_at(pos);
    h.step();
    h.drag_at(pos);
    h.step();
    h.drop_at(pos);
    h.step();
}

/// On CubeMapExample's mirror ball the probe names the cube face the reflected direction
/// hits, and the point on it, as `TextureCubeMap::face_of` computes them.
#[test]
fn probing_the_mirror_ball_names_the_cube_face() {
    let mut h = viewer("cube_map_example");
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    let (x, y) = (job.width / 2, job.height / 2);
    let at = canvas_point(&h, x, y);
    click_at(&mut h, at);
    settle(&mut h);
    let probe = h.state().probe().expect("the click probed a pixel");
    let t = probe.probe.texture.as_ref().expect("the ball is textured");
    let face = t.cube_face.expect("a cube map");
    let want = j3d_core::TextureCubeMap::face_of(t.tex_coord.truncate()).unwrap();
    assert_eq!(face, want);
    // The ball's middle faces the eye: the view bounces straight back, onto +Z.
    assert_eq!(face.face, j3d_core::TextureCubeMap::POSITIVE_Z);
    assert!(
        h.query_by_label_contains(&format!(
            "hits face POSITIVE_Z at ({:.3}, {:.3})",
            face.s, face.t
        ))
        .is_some()
    );
    // And its level of detail: a mirror ball minifies its environment (the reflected
    // direction turns twice as fast as the normal), and the example has no mipmaps.
    assert!(t.lod > 0.0, "{}", t.lod);
    assert!(
        h.query_by_label_contains(&format!(
            "λ = {:.2} (log2 texels per pixel): minified: the base level, min filter (no mipmaps)",
            t.lod
        ))
        .is_some()
    );
}

#[test]
fn clicking_a_pixel_shows_its_equation_term_by_term() {
    let mut h = viewer("lighting_example");
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    // A pixel on the first sphere of the example (left of the middle row).
    let (x, y) = (job.width / 4, job.height / 2);
    let at = canvas_point(&h, x, y);
    click_at(&mut h, at);
    settle(&mut h);
    let probe = h.state().probe().expect("the click probed a pixel").clone();
    let p = &probe.probe;
    assert_eq!((p.x, p.y), (x, y));
    let drawn = h.state().picture().unwrap().get_pixel(x, y).0;
    assert_eq!(p.rendered, drawn);
    // The interface shows the breakdown, and its sum is the drawn pixel within rounding.
    assert!(h.query_by_label(&format!("Pixel ({x}, {y})")).is_some());
    let [r, g, b, _] = drawn;
    assert!(
        h.query_by_label(&format!("drawn: ({r}, {g}, {b})"))
            .is_some(),
        "the drawn colour is shown"
    );
    let [pr, pg, pb, _] = p.predicted_rgba8();
    assert!(
        h.query_by_label(&format!("the terms below add up to: ({pr}, {pg}, {pb})"))
            .is_some()
    );
    for (a, b) in [(pr, r), (pg, g), (pb, b)] {
        assert!(a.abs_diff(b) <= 1, "{:?} vs {drawn:?}", p.predicted_rgba8());
    }
    assert!(
        h.query_all_by_label_contains("Ke + Ka·ΣIa")
            .next()
            .is_some()
    );
    // The shape is named as the scene graph inspector names it: its headers from the
    // branch graph down.
    let universe = &h.state().scene().unwrap().universe;
    let path: Vec<String> = j3d_viewer::inspector::path_to(universe, probe.shape_id.unwrap())
        .unwrap()
        .into_iter()
        .map(|(name, _)| name)
        .collect();
    assert!(path[0].starts_with("branch graph "), "{path:?}");
    assert!(path.last().unwrap().ends_with(": Shape3D"), "{path:?}");
    assert!(
        h.query_by_label_contains(&format!("{}, Gouraud shading", path.join(" / ")))
            .is_some(),
        "{path:?}"
    );
    // A click shows it in the inspector, opened down to its Material's fields.
    h.get_by_label("show in the scene graph").click();
    h.step();
    h.step();
    h.step();
    assert!(
        h.query_by_label_contains("Every branch graph").is_some(),
        "the Scene graph tab shows"
    );
    assert!(
        h.query_by_label_contains(path.last().unwrap()).is_some(),
        "{path:?}"
    );
    assert!(h.query_by_label("Material").is_some());
    assert!(h.query_all_by_label_contains("diffuse Kd").next().is_some());
    assert!(
        h.query_all_by_label_contains("DirectionalLight")
            .next()
            .is_some()
    );
    // The vectors n and v, and l and h of the lights that reach the point, are drawn.
    let labels: Vec<&str> = probe.arrows.iter().map(|a| a.label.as_str()).collect();
    assert!(labels.contains(&"n") && labels.contains(&"v"), "{labels:?}");
    assert!(labels.iter().any(|l| l.starts_with('l')), "{labels:?}");
    assert!(labels.iter().any(|l| l.starts_with('h')), "{labels:?}");
    // Every arrow starts at the probed pixel.
    for a in &probe.arrows {
        assert!((a.from - glam::Vec2::new(x as f32 + 0.5, y as f32 + 0.5)).length() < 1.0);
    }
}

/// Drags from the canvas centre 50 px to the right, in ten moves, and lets the picture settle.
fn drag_50_px_right(h: &mut Harness<'static, ViewerApp>) {
    let job = h.state().shown().unwrap().job.clone();
    let start = canvas_point(h, job.width / 2, job.height / 2);
    h.hover_at(start);
    h.step();
    h.drag_at(start);
    h.step();
    for k in 1..=10 {
        h.hover_at(start + eframe::egui::vec2(5.0 * k as f32, 0.0));
        h.step();
    }
    h.drop_at(start + eframe::egui::vec2(50.0, 0.0));
    h.step();
    settle(h);
}

/// The TextureAttributes of every shape of `universe`.
fn texture_attributes(universe: &SimpleUniverse) -> Vec<j3d_core::TextureAttributes> {
    j3d_viewer::inspector::nodes(universe)
        .into_iter()
        .filter_map(|n| match n.as_ref_kind() {
            j3d_core::NodeRef::Shape3D(s) => s.appearance_unchecked()?.values().texture_attributes,
            _ => None,
        })
        .collect()
}

#[test]
fn dragging_orbits_the_view_and_reset_view_brings_it_back() {
    let mut h = viewer("lighting_example");
    settle(&mut h);
    let before = h.state().picture().unwrap().clone();
    let home = h.state().scene().unwrap().home;
    drag_50_px_right(&mut h);
    // Java 3D's factor: 0.01 rad per pixel. egui starts a drag a few pixels after the press,
    // and the first motion counts from the press, so 50 px turn the viewer by 0.5 rad.
    let scene = h.state().scene().unwrap();
    let eye = scene
        .universe
        .get_viewing_platform()
        .get_view_platform_transform()
        .get_transform()
        .unwrap()
        .transform_point(glam::DVec3::ZERO);
    let d = home.get_translation().length();
    assert!(
        (eye - glam::DVec3::new(d * 0.5f64.sin(), 0.0, d * 0.5f64.cos())).length() < 1e-6,
        "{eye}"
    );
    assert!(
        h.state().picture().unwrap() != &before,
        "the picture follows the view"
    );
    h.get_by_label("Reset view").click();
    h.step();
    settle(&mut h);
    assert!(h.state().picture().unwrap() == &before);
}

/// Orbiting CubeMapExample in the window: the example's per-frame behaviour, which the
/// viewer runs every frame, turns the ball's texture transform with the view, so the mirror
/// keeps showing the world where it is.
#[test]
fn orbiting_the_mirror_ball_turns_its_texture_transform_with_the_view() {
    let mut h = viewer("cube_map_example");
    settle(&mut h);
    drag_50_px_right(&mut h);
    let universe = h.state().scene().unwrap().universe.clone();
    let turns: Vec<glam::DMat4> = texture_attributes(&universe)
        .iter()
        .map(|ta| ta.values().transform.matrix())
        .collect();
    // 50 px at 0.01 rad/px: the view turned 0.5 rad about y, and so did the mirror's lookup.
    let want = glam::DMat4::from_rotation_y(0.5);
    assert!(turns.iter().any(|m| m.abs_diff_eq(want, 1e-9)), "{turns:?}");
}

#[test]
fn changing_a_lights_colour_in_the_inspector_calls_its_setter_and_redraws() {
    let mut h = viewer("lighting_example");
    settle(&mut h);
    let before = h.state().picture().unwrap().clone();
    h.get_by_label("Scene graph").click();
    h.step();
    h.step();
    // The lights' branch graph is open; every light colour has red, green and blue sliders.
    assert!(
        h.query_all_by_label_contains("DirectionalLight")
            .next()
            .is_some()
    );
    let universe = h.state().scene().unwrap().universe.clone();
    let lights = || -> Vec<j3d_core::Light> {
        let mut out = Vec::new();
        let mut stack = universe.get_locale().roots();
        while let Some(n) = stack.pop() {
            if let j3d_core::NodeRef::Light(l) = n.as_ref_kind() {
                out.push(l);
            }
            stack.extend(n.children_unchecked());
        }
        out
    };
    let reds_before: Vec<f32> = lights().iter().map(|l| l.values().color.x).collect();
    h.query_all_by_label("red")
        .next()
        .expect("a colour slider")
        .set_value_accesskit(0.0);
    h.step();
    settle(&mut h);
    let reds_after: Vec<f32> = lights().iter().map(|l| l.values().color.x).collect();
    let changed: Vec<usize> = (0..reds_before.len())
        .filter(|&i| reds_before[i] != reds_after[i])
        .collect();
    assert_eq!(changed.len(), 1, "{reds_before:?} → {reds_after:?}");
    assert_eq!(reds_after[changed[0]], 0.0);
    // The picture on screen is the renderer's picture of the edited scene.
    let job = h.state().shown().unwrap().job.clone();
    let u = &h.state().scene().unwrap().universe;
    let expected = draw(u, job.options, job.width, &job);
    assert!(h.state().picture().unwrap() == &expected);
    assert!(
        h.state().picture().unwrap() != &before,
        "less red light shows"
    );
}

/// TextureExample's texture replaces the lit colour; picking MODULATE in the inspector calls
/// TextureAttributes.setTextureMode, and the picture becomes the renderer's picture of the
/// lit, modulated sphere.
#[test]
fn picking_modulate_in_the_inspector_lights_the_texture() {
    let mut h = viewer("texture_example");
    settle(&mut h);
    let before = h.state().picture().unwrap().clone();
    h.get_by_label("Scene graph").click();
    h.step();
    h.step();
    // Open the sphere, its shape and the shape's texture.
    for header in ["0: Sphere", "0: Shape3D", "Texture"] {
        h.get_by_label(header).click();
        h.step();
        h.step();
    }
    h.get_by_label("texture mode").click();
    h.step();
    h.step();
    h.get_by_label("MODULATE").click();
    h.step();
    settle(&mut h);
    let universe = h.state().scene().unwrap().universe.clone();
    let modes: Vec<i32> = texture_attributes(&universe)
        .iter()
        .map(|ta| ta.values().mode)
        .collect();
    assert_eq!(modes, vec![j3d_core::TextureAttributes::MODULATE]);
    let job = h.state().shown().unwrap().job.clone();
    let expected = draw(&universe, job.options, job.width, &job);
    assert!(h.state().picture().unwrap() == &expected);
    assert!(
        h.state().picture().unwrap() != &before,
        "the lighting shows"
    );
}

#[test]
fn the_split_shows_two_settings_of_the_same_scene_side_by_side() {
    let mut h = viewer("shading_example");
    settle(&mut h);
    h.get_by_label("split").click();
    h.step();
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    let right = job.split.expect("split on");
    assert_eq!(right.shade_override, Some(j3d_core::ShadeModel::Phong));
    assert_eq!(job.options.shade_override, None);
    // Each half is the middle of the renderer's own picture of the whole canvas with its
    // settings: the split keeps the scale of the single view.
    let u = (job.source.lecture().unwrap().build)().unwrap();
    let left_w = job.width / 2;
    let right_w = job.width - left_w;
    let half = |options, width: u32| {
        let whole = draw(&u, options, job.width, &job);
        image::imageops::crop_imm(&whole, (job.width - width) / 2, 0, width, job.height).to_image()
    };
    let (left, right_img) = (half(job.options, left_w), half(right, right_w));
    let shown = h.state().picture().unwrap();
    let view = |x0, w| image::imageops::crop_imm(shown, x0, 0, w, job.height).to_image();
    assert!(view(0, left_w) == left);
    assert!(view(left_w, right_w) == right_img);
    assert!(left != right_img, "flat and Phong differ");
    assert!(
        h.query_by_label_contains("Phong (per pixel) · halfway vector")
            .is_some()
    );
}

/// Waits (stepping the interface) until `done` holds.
fn wait_for(h: &mut Harness<'static, ViewerApp>, what: &str, done: impl Fn(&ViewerApp) -> bool) {
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(30) {
        h.step();
        if done(h.state()) {
            return;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    panic!(
        "timed out waiting for {what}; the status line says: {}",
        h.state().status()
    );
}

fn write_with_new_mtime(path: &std::path::Path, text: &str, age: u64) {
    std::fs::write(path, text).unwrap();
    let f = std::fs::File::options().write(true).open(path).unwrap();
    f.set_modified(std::time::SystemTime::UNIX_EPOCH + Duration::from_secs(1_000_000 + age))
        .unwrap();
}

#[test]
fn a_scene_file_is_shown_and_read_again_when_it_changes() {
    let dir = std::env::temp_dir().join(format!("j3d-viewer-scene-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("sphere.ron");
    let original = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/scenes/red_sphere.ron"),
    )
    .unwrap();
    write_with_new_mtime(&path, &original, 1);
    let mut h = viewer(path.to_str().unwrap());
    settle(&mut h);
    let file_picture = |text_path: &std::path::Path, job: &Job| {
        draw(
            &j3d_scene::load(text_path).unwrap().universe,
            job.options,
            job.width,
            job,
        )
    };
    let job = h.state().shown().unwrap().job.clone();
    assert!(h.state().picture().unwrap() == &file_picture(&path, &job));
    assert!(
        h.query_by_label("A red sphere under a directional light")
            .is_some()
    );
    let red = h.state().picture().unwrap().clone();

    // The sphere turns green in the file: the viewer reads it again.
    write_with_new_mtime(
        &path,
        &original.replace("(0.8, 0.1, 0.1)", "(0.1, 0.8, 0.1)"),
        2,
    );
    wait_for(&mut h, "the edited file", |app| {
        app.is_current() && app.picture().is_some_and(|p| p != &red)
    });
    let job = h.state().shown().unwrap().job.clone();
    assert!(h.state().picture().unwrap() == &file_picture(&path, &job));

    // A mistake is reported with its line and column (a value the API refuses: the Sphere
    // node it belongs to starts on line 9, column 17); the last good picture stays. The error
    // is highlighted.
    let green = h.state().picture().unwrap().clone();
    write_with_new_mtime(&path, &original.replace("radius: 0.6", "radius: -0.6"), 3);
    wait_for(&mut h, "the error", |app| {
        app.status().contains("sphere.ron:9:17:")
    });
    assert!(
        h.query_by_label_contains("the radius must be finite")
            .is_some()
    );
    assert_eq!(h.state().status_level(), j3d_viewer::app::Level::Error);
    assert!(h.state().picture().unwrap() == &green);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_click_in_interaction_test_shows_which_object_is_selected() {
    let mut h = viewer("interaction_test");
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    // The cube sits in the middle of the canvas.
    let at = canvas_point(&h, job.width / 2, job.height / 2);
    click_at(&mut h, at);
    settle(&mut h);
    assert!(
        h.query_by_label("The object cube has been selected.")
            .is_some()
    );
    let corner = canvas_point(&h, 5, 5);
    click_at(&mut h, corner);
    settle(&mut h);
    assert!(h.query_by_label("No object has been selected.").is_some());
}

#[test]
fn a_right_drag_moves_the_cube_in_collision_example_and_the_sphere_reports_the_collision() {
    use eframe::egui::{Event, Modifiers, PointerButton};
    let mut h = viewer("collision_example");
    h.step();
    h.get_by_label("Pause").click();
    h.step();
    settle(&mut h);
    assert!(
        h.state().scene().unwrap().orbit.is_none(),
        "no OrbitBehavior"
    );
    let job = h.state().shown().unwrap().job.clone();
    let start = canvas_point(&h, job.width / 2, job.height / 2);
    let button = |pos, pressed| Event::PointerButton {
        pos,
        button: PointerButton::Secondary,
        pressed,
        modifiers: Modifiers::NONE,
    };
    h.hover_at(start);
    h.step();
    h.event(button(start, true));
    h.step();
    // 30 pixels to the right in steps of 5: 0.6 units, onto the sphere.
    for k in 1..=6 {
        h.hover_at(start + eframe::egui::vec2(5.0 * k as f32, 0.0));
        h.step();
    }
    h.event(button(start + eframe::egui::vec2(30.0, 0.0), false));
    h.step();
    wait_for(&mut h, "the collision", |app| {
        app.status() == "Collision with the sphere: it turns red."
    });
    assert!(
        h.query_by_label("Collision with the sphere: it turns red.")
            .is_some()
    );
}

#[test]
fn the_arrow_keys_fly_collision_examples_objects_with_the_key_navigator() {
    use eframe::egui::Key;
    let mut h = viewer("collision_example");
    h.step();
    h.get_by_label("Pause").click();
    h.step();
    settle(&mut h);
    let before = h.state().picture().unwrap().clone();
    let u = h.state().scene().unwrap().universe.clone();
    let tg_all = || {
        let root = u.get_locale().roots()[1].clone();
        match root.children_unchecked()[0].as_ref_kind() {
            j3d_core::NodeRef::TransformGroup(tg) => tg,
            _ => panic!("tgAll is the scene's first child"),
        }
    };
    let z0 = tg_all().transform_unchecked().get_translation().z;
    h.key_down(Key::ArrowUp);
    for _ in 0..5 {
        h.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    h.key_up(Key::ArrowUp);
    h.step();
    // Up moves the group along its −Z, away from the viewer.
    let z1 = tg_all().transform_unchecked().get_translation().z;
    assert!(z1 < z0 - 0.1, "{z0} → {z1}");
    // It brakes to a stop; then the picture shows the group further away.
    std::thread::sleep(Duration::from_millis(300));
    for _ in 0..5 {
        h.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    settle(&mut h);
    assert!(h.state().picture().unwrap() != &before);
}

#[test]
fn the_time_slider_spans_the_examples_alpha_and_scrubs_exactly() {
    let mut h = viewer("moving_light");
    h.step();
    settle_playing(&mut h);
    // MovingLight turns its light once every 4 s: Alpha(−1, 4000).
    assert_eq!(h.state().timeline_ms(), 4000.0);
    h.get_by_role_and_label(eframe::egui::accesskit::Role::Slider, "time (ms)")
        .set_value_accesskit(1234.0);
    h.step();
    settle(&mut h);
    assert_eq!(h.state().time_ms(), 1234.0);
    assert!(h.query_by_label("Play").is_some(), "scrubbing pauses");
    assert_eq!(h.state().shown().unwrap().job.time_ms, 1234.0);
    assert!(h.state().picture().unwrap() == &reference(&h));
}

/// Steps until the example's universe arrived, while it plays.
fn settle_playing(h: &mut Harness<'static, ViewerApp>) {
    wait_for(h, "the example's universe", |app| app.scene().is_some());
}

#[test]
fn an_interactive_examples_clock_runs_on_instead_of_undoing_clicks() {
    let mut h = viewer("interaction_example");
    h.step();
    h.get_by_label("Pause").click();
    h.step();
    settle(&mut h);
    let end = h.state().timeline_ms();
    h.get_by_role_and_label(eframe::egui::accesskit::Role::Slider, "time (ms)")
        .set_value_accesskit(end - 20.0);
    h.step();
    h.get_by_label("Play").click();
    for _ in 0..10 {
        h.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    // Past the end of the timeline, the clock has not wrapped to 0 (a turn started by a
    // click would start again).
    assert!(
        h.state().time_ms() > end,
        "{} vs {end}",
        h.state().time_ms()
    );
}

/// The frame at a small, a full HD and a 4K window: the canvas keeps at least 60 % of the
/// width, and the toolbar is one line whose every control lies inside the window.
#[test]
fn the_frame_holds_from_800_by_500_to_4k() {
    for size in [[800.0, 500.0], [1920.0, 1080.0], [3840.0, 2160.0]] {
        let mut h = viewer_sized("lighting_example", size);
        settle(&mut h);
        let canvas = h.get_by_label("canvas").rect();
        assert!(
            canvas.width() >= 0.6 * size[0],
            "{size:?}: the canvas is {canvas:?}"
        );
        let toolbar = h.state().toolbar_rect().unwrap();
        let first = h.get_by_label("Examples").rect();
        let renderer = h.get_by_label("renderer").rect();
        let save = h.get_by_label("Save PNG").rect();
        let last = h.get_by_label("Tools").rect();
        // One row: every control at the height of the first, the bar no taller than one
        // control and its margins, and the last control inside the window.
        for r in [renderer, save, last] {
            assert!(
                (r.center().y - first.center().y).abs() < 1.0,
                "{size:?}: {r:?}"
            );
        }
        assert!(
            toolbar.height() < save.height() + 20.0,
            "{size:?}: the toolbar is {toolbar:?}, a button {save:?}"
        );
        assert!(last.max.x <= size[0], "{size:?}: {last:?}");
        // The timeline keeps its place for an example that does not animate: disabled.
        assert!(h.query_by_label("Step").is_some());
        // The picture's size and render time are in the status bar, under the canvas.
        let shown = h.state().shown().unwrap();
        let timings = h
            .get_by_label_contains(&format!(
                "{}×{} · render",
                shown.job.width, shown.job.height
            ))
            .rect();
        assert!(timings.min.y > canvas.max.y, "{timings:?} vs {canvas:?}");
        // Wider than the largest texture the display takes (2048 in the test harness), the
        // picture is rendered at half the size and drawn enlarged, filling the canvas.
        let scale = if size[0] > 2048.0 { 2 } else { 1 };
        assert_eq!(shown.job.scale, scale, "{size:?}");
        assert!(
            (shown.job.width * scale) as f32 >= canvas.width() - 1.0,
            "{size:?}: {} pixels of {scale} for {canvas:?}",
            shown.job.width
        );
    }
}

#[test]
fn space_plays_and_pauses_and_the_arrow_keys_step() {
    use eframe::egui::Key;
    let mut h = viewer("moving_light");
    h.step();
    assert!(h.state().is_playing());
    h.key_press(Key::Space);
    h.step();
    assert!(!h.state().is_playing());
    let t0 = h.state().time_ms();
    h.key_press(Key::ArrowRight);
    h.step();
    assert_eq!(h.state().time_ms(), t0 + STEP_MS);
    h.key_press(Key::ArrowLeft);
    h.step();
    assert!((h.state().time_ms() - t0).abs() < 1e-9);
    h.key_press(Key::Space);
    h.step();
    assert!(h.state().is_playing());
    // After a click on the button, Space still toggles once (the focused button does not
    // take the key as a second press).
    h.get_by_label("Pause").click();
    h.step();
    assert!(!h.state().is_playing());
    h.key_press(Key::Space);
    h.step();
    assert!(h.state().is_playing());
}

#[test]
fn step_at_the_end_of_the_timeline_goes_on_from_its_start() {
    let mut h = viewer("moving_light");
    h.step();
    settle_playing(&mut h);
    h.get_by_label("Pause").click();
    h.step();
    let end = h.state().timeline_ms();
    assert_eq!(end, 4000.0);
    h.get_by_role_and_label(eframe::egui::accesskit::Role::Slider, "time (ms)")
        .set_value_accesskit(end);
    h.step();
    assert_eq!(h.state().time_ms(), end);
    h.get_by_label("Step").click();
    h.step();
    // MovingLight loops: a step past the end is a step into the next loop.
    assert_eq!(h.state().time_ms(), STEP_MS);
    assert_eq!(h.state().timeline_ms(), end);
}

#[test]
fn f1_opens_the_shortcut_sheet_and_escape_closes_it() {
    let mut h = viewer("lighting_example");
    settle(&mut h);
    assert!(!h.state().shortcuts_open());
    h.key_press(eframe::egui::Key::F1);
    h.step();
    h.step();
    assert!(h.state().shortcuts_open());
    assert!(h.query_by_label("play or pause the animation").is_some());
    h.key_press(eframe::egui::Key::Escape);
    h.step();
    assert!(!h.state().shortcuts_open());
}

/// A scene file's Material shininess outside [1, 128] keeps the picture Java 3D on Mesa
/// draws (GL refuses the exponent), and the status line says so.
#[test]
fn an_out_of_range_shininess_is_drawn_as_java_3d_draws_it_and_warned_about() {
    let dir = std::env::temp_dir().join(format!("j3d-viewer-shininess-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("shiny.ron");
    let original = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/scenes/red_sphere.ron"),
    )
    .unwrap();
    std::fs::write(
        &path,
        original.replace("shininess: 40.0", "shininess: 500.0"),
    )
    .unwrap();
    let mut h = viewer(path.to_str().unwrap());
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    let loaded = j3d_scene::load(&path).unwrap().universe;
    assert!(h.state().picture().unwrap() == &draw(&loaded, job.options, job.width, &job));
    let status = h.state().status();
    assert_eq!(h.state().status_level(), j3d_viewer::app::Level::Warning);
    for part in [
        "shininess 500 lies outside [1, 128]",
        "as Java 3D on Mesa draws it",
        "OpenGL refuses an exponent outside [0, 128]",
        "setShininess would clamp it to 128",
    ] {
        assert!(status.contains(part), "{status}");
    }
    assert!(
        h.query_by_label_contains("shininess 500 lies outside")
            .is_some()
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// The probe's worked equation: every light's diffuse and specular share rebuilt from its
/// factors is the renderer's, and the 8-bit value of the sums is the drawn pixel.
#[test]
fn the_probes_worked_equation_reproduces_the_drawn_pixel() {
    use j3d_viewer::worked::{Worked, lit_color, rgb8};
    let mut h = viewer("lighting_example");
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    let (x, y) = (job.width / 4, job.height / 2);
    let at = canvas_point(&h, x, y);
    click_at(&mut h, at);
    settle(&mut h);
    let probe = h.state().probe().expect("the click probed a pixel");
    let p = &probe.probe;
    let equations: Vec<&j3d_render::Equation> = match &p.shading {
        j3d_render::Shading::Gouraud(v) => v.iter().filter_map(|v| v.equation.as_ref()).collect(),
        j3d_render::Shading::PerPixel | j3d_render::Shading::Flat(_) => p.at_pixel.iter().collect(),
        j3d_render::Shading::Unlit => panic!("the sphere is lit"),
    };
    assert!(!equations.is_empty());
    let mut lights = 0;
    for e in equations {
        let w = Worked::of(e, probe.specular);
        for l in &w.lights {
            let t = e
                .lights
                .iter()
                .find(|s| s.light == l.light)
                .and_then(|s| s.term.as_ref())
                .unwrap();
            assert!(
                (l.diffuse - t.diffuse).abs().max_element() < 1e-5,
                "{l:?} vs {t:?}"
            );
            assert!(
                (l.specular - t.specular).abs().max_element() < 1e-5,
                "{l:?} vs {t:?}"
            );
            lights += 1;
        }
        assert!((w.primary - e.sum.primary).abs().max_element() < 1e-5);
        assert!((w.specular - e.sum.specular).abs().max_element() < 1e-5);
    }
    assert!(lights > 0, "a light reaches the sphere");
    let [r, g, b] = rgb8(lit_color(p, probe.specular).unwrap());
    let drawn = h.state().picture().unwrap().get_pixel(x, y).0;
    assert_eq!([r, g, b], [drawn[0], drawn[1], drawn[2]]);
    assert!(
        h.query_by_label_contains(&format!("= ({r}, {g}, {b})"))
            .is_some()
    );
    assert!(
        h.query_all_by_label_contains("Kd · I_L · (n·l) · att · spot = ")
            .next()
            .is_some()
    );
    assert!(
        h.query_all_by_label_contains("Ks · I_L · (n·h)^n · att · spot = ")
            .next()
            .is_some()
    );
}

/// The plots name each highlight lobe by the shapes that use it and mark the spot's cut-off
/// angle in degrees.
#[test]
fn the_plots_name_the_lobes_by_shape_and_mark_the_cut_off() {
    let mut h = viewer("moving_spot_light");
    settle_playing(&mut h);
    h.get_by_label("Plots").click();
    h.step();
    h.step();
    let universe = h.state().scene().unwrap().universe.clone();
    let spread = j3d_viewer::inspector::lights(&universe)
        .iter()
        .find_map(|l| match l.values().kind {
            j3d_core::LightKind::Spot { spread_angle, .. } => Some(spread_angle),
            _ => None,
        })
        .expect("a spot light");
    let cut_off = format!("cut-off {:.1}°", (spread as f64).to_degrees());
    assert!(
        h.query_all_by_label_contains(&cut_off).next().is_some(),
        "{cut_off}"
    );
    assert!(
        h.query_all_by_label_contains(": Shape3D #")
            .next()
            .is_some()
    );
}

/// The scene file the viewer was opened on stays one click away after a lecture example
/// was chosen, and Save PNG says where the file went (its full path).
#[test]
fn the_opened_scene_file_stays_listed_and_saved_says_the_full_path() {
    let dir = std::env::temp_dir().join(format!("j3d-viewer-opened-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("sphere.ron");
    std::fs::copy(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/scenes/red_sphere.ron"),
        &path,
    )
    .unwrap();
    let mut h = viewer(path.to_str().unwrap());
    settle(&mut h);
    h.get_by_label("LightingExample").click();
    settle(&mut h);
    assert_eq!(h.state().source().name(), "LightingExample");
    h.get_by_label(path.to_str().unwrap()).click();
    settle(&mut h);
    assert_eq!(h.state().source().name(), path.display().to_string());

    h.get_by_label("Save PNG").click();
    h.step();
    let status = h.state().status().to_string();
    let saved = std::path::PathBuf::from(status.strip_prefix("saved ").expect(&status));
    assert!(saved.is_absolute(), "{status}");
    let png = image::open(&saved).unwrap().to_rgba8();
    std::fs::remove_file(&saved).ok();
    assert!(&png == h.state().picture().unwrap());
    std::fs::remove_dir_all(&dir).ok();
}

/// The renderer menu's shadows switch: the picture becomes the renderer's own with shadow
/// maps, and differs from the one without.
#[test]
fn the_renderer_menus_shadows_switch_draws_the_renderers_shadow_maps() {
    let mut h = viewer_sized("ray_tracing_example", [800.0, 500.0]);
    settle(&mut h);
    let before = h.state().picture().unwrap().clone();
    let off = h.state().shown().unwrap().job.clone();
    assert!(!off.options.shadows);
    h.get_by_label("renderer").click();
    h.step();
    h.step();
    h.get_by_label("shadows").click();
    h.step();
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    let on = RenderOptions {
        shadows: true,
        ..off.options
    };
    assert_eq!(job.options, on);
    let u = (job.source.lecture().unwrap().build)().unwrap();
    let expected = draw(&u, on, job.width, &job);
    let shown = h.state().picture().unwrap();
    assert!(shown == &expected);
    assert!(shown != &before, "the shadows show");
}

/// "ray traced" shading and a depth of 1 in the renderer menu: the picture is the ray
/// tracer's own at depth 1 (no reflections nor refractions), not the default depth 5's.
#[test]
fn the_renderer_menus_depth_reaches_the_ray_tracer() {
    let mut h = viewer_sized("ray_tracing_example", [800.0, 500.0]);
    settle(&mut h);
    h.get_all_by_role(eframe::egui::Role::ComboBox)
        .next()
        .unwrap()
        .click();
    h.step();
    h.step();
    h.get_by_label("ray traced").click();
    h.step();
    settle(&mut h);
    let depth5 = h.state().picture().unwrap().clone();
    assert_eq!(
        h.state().shown().unwrap().job.ray_trace.map(|o| o.depth),
        Some(5)
    );
    h.get_by_label("renderer").click();
    h.step();
    h.step();
    h.get_by_label("depth").set_value_accesskit(1.0);
    h.step();
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    let options = job.ray_trace.expect("ray traced");
    assert_eq!(
        options,
        j3d_raytrace::RayTraceOptions {
            depth: 1,
            ..j3d_raytrace::RayTraceOptions::default()
        }
    );
    let u = (job.source.lecture().unwrap().build)().unwrap();
    j3d_core::run_behaviors(u.get_locale(), u.get_viewer().get_view(), job.time_ms);
    let snap = Renderer::new(job.options).snapshot(
        u.get_locale(),
        u.get_viewer().get_view(),
        job.width,
        job.height,
    );
    let expected = j3d_raytrace::RayTracer::new(options)
        .unwrap()
        .trace(&snap, &j3d_raytrace::Progress::default())
        .unwrap()
        .image;
    let shown = h.state().picture().unwrap();
    assert!(shown == &expected);
    assert!(shown != &depth5, "depth 1 shows no mirror nor glass");
}

/// The right half's menu holds the renderer menu too: its shadows switch sets the right
/// half's options only, and the right half shows the renderer's shadows picture.
#[test]
fn the_right_halfs_renderer_menu_switches_its_shadows_alone() {
    let mut h = viewer_sized("ray_tracing_example", [800.0, 500.0]);
    settle(&mut h);
    h.get_by_label("split").click();
    h.step();
    settle(&mut h);
    let before = h.state().shown().unwrap().job.clone();
    h.get_by_label("right half").click();
    h.step();
    h.step();
    // The toolbar's renderer menu, then the right half's submenu.
    let renderers: Vec<_> = h.get_all_by_label("renderer").map(|n| n.rect()).collect();
    assert_eq!(renderers.len(), 2);
    h.hover_at(renderers[1].center());
    h.step();
    h.step();
    h.get_by_label("shadows").click();
    h.step();
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    assert_eq!(job.options, before.options);
    let right = RenderOptions {
        shadows: true,
        ..before.split.expect("split on")
    };
    assert_eq!(job.split, Some(right));
    let u = (job.source.lecture().unwrap().build)().unwrap();
    let left_w = job.width / 2;
    let right_w = job.width - left_w;
    let whole = draw(&u, right, job.width, &job);
    let expected =
        image::imageops::crop_imm(&whole, (job.width - right_w) / 2, 0, right_w, job.height)
            .to_image();
    let shown = h.state().picture().unwrap();
    assert!(
        image::imageops::crop_imm(shown, left_w, 0, right_w, job.height).to_image() == expected
    );
}

/// ShadowExample's sun in the inspector: "casts shadows" calls setShadow (off, then on with
/// fresh attributes), "show its shadow map" sends the light's map with the picture, and each
/// picture is the renderer's own of the edited scene.
#[test]
fn the_inspectors_shadow_switch_calls_set_shadow_and_shows_the_lights_map() {
    let mut h = viewer_sized("shadow_example", [1300.0, 800.0]);
    pause(&mut h);
    settle(&mut h);
    h.get_by_label("Scene graph").click();
    h.step();
    h.step();
    let universe = h.state().scene().unwrap().universe.clone();
    let sun = j3d_viewer::inspector::lights(&universe)
        .into_iter()
        .find(|l| l.values().shadow.is_some())
        .expect("ShadowExample's sun casts");
    let shadowed = h.state().picture().unwrap().clone();
    // Open the sun's header.
    h.get_by_label_contains("DirectionalLight")
        .click_accesskit();
    h.step();
    h.step();
    h.get_by_label("casts shadows").click_accesskit();
    h.step();
    settle(&mut h);
    assert!(sun.get_shadow().unwrap().is_none());
    let job = h.state().shown().unwrap().job.clone();
    let expected = draw(&universe, job.options, job.width, &job);
    assert!(h.state().picture().unwrap() == &expected);
    assert!(
        h.state().picture().unwrap() != &shadowed,
        "the shadows are gone"
    );
    h.get_by_label("casts shadows").click_accesskit();
    h.step();
    settle(&mut h);
    assert!(sun.get_shadow().unwrap().is_some());
    assert!(
        h.state().picture().unwrap() == &shadowed,
        "the same shadows again"
    );
    h.get_by_label("show its shadow map").click_accesskit();
    h.step();
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    assert_eq!(job.shadow_light, Some(sun.object_id()));
    assert!(h.state().shadow_inset_shown());
    // The bias's constant part, through its setter.
    // (The DragValue and its prefix's text both say "constant": the text ignores the value.)
    for n in h.get_all_by_label_contains("constant") {
        n.set_value_accesskit(0.0);
    }
    h.step();
    settle(&mut h);
    let bias = sun.get_shadow().unwrap().unwrap().get_bias().unwrap();
    assert_eq!(bias.0, 0.0);
    let expected = draw(&universe, job.options, job.width, &job);
    assert!(h.state().picture().unwrap() == &expected);
}

/// The renderer menu's deferred switch and its shade-count view: the canvas shows the
/// renderer's per-pixel counts of the deferred frame as the heat map (one shading per
/// visible pixel, blue), and the deferred picture before that.
#[test]
fn the_renderer_menus_deferred_switch_and_shade_count_view_show_the_renderers_counts() {
    use j3d_viewer::gbuffer_view::{FrameView, heat, image as view_image};
    let mut h = viewer_sized("shadow_example", [800.0, 500.0]);
    pause(&mut h);
    settle(&mut h);
    h.get_by_label("renderer").click();
    h.step();
    h.step();
    h.get_by_label("deferred").click();
    h.step();
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    assert!(job.options.deferred);
    let u = (job.source.lecture().unwrap().build)().unwrap();
    assert!(h.state().picture().unwrap() == &draw(&u, job.options, job.width, &job));
    h.get_by_label("renderer").click();
    h.step();
    h.step();
    h.get_by_label("shade count").click();
    h.step();
    settle(&mut h);
    let job = h.state().shown().unwrap().job.clone();
    assert_eq!(job.views[0], FrameView::ShadeCount);
    assert!(job.options.count_shading && job.options.deferred);
    let mut r = Renderer::new(job.options);
    j3d_core::run_behaviors(u.get_locale(), u.get_viewer().get_view(), job.time_ms);
    let snap = r.snapshot(
        u.get_locale(),
        u.get_viewer().get_view(),
        job.width,
        job.height,
    );
    r.render_snapshot(&snap);
    let expected = view_image(&r, &snap, FrameView::ShadeCount).unwrap();
    let shown = h.state().picture().unwrap();
    assert!(shown == &expected);
    // Deferred: every pixel the scene covers was shaded once (ShadowExample has no
    // blended shapes), the background none.
    let one = image::Rgba([heat(1)[0], heat(1)[1], heat(1)[2], 255]);
    let zero = image::Rgba([0, 0, 0, 255]);
    assert!(shown.pixels().all(|p| *p == one || *p == zero));
    assert!(shown.pixels().filter(|p| **p == one).count() > 1000);
}

/// Pauses an animated example (it starts playing), so that its picture settles.
fn pause(h: &mut Harness<'static, ViewerApp>) {
    h.step();
    h.get_by_label("Pause").click();
    h.step();
}
