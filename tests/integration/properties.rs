//! Whole-pipeline properties on the lecture examples:
//!
//! * a picture is byte-identical whatever the number of threads the renderer runs on;
//! * an animation frame depends only on its time, not on the frames drawn before it.

use j3d::lectures::LECTURES;
use j3d::render::Renderer;
use proptest::prelude::*;

/// `cases` random cases, and no regression files written next to the tests.
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Renders lecture `l` at `t_ms` on a `w × h` canvas inside a pool of `threads` threads.
fn render_in_pool(
    l: &j3d::lectures::Lecture,
    threads: usize,
    w: u32,
    h: u32,
    t_ms: f64,
) -> Vec<u8> {
    let universe = (l.build)().unwrap();
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| {
            let mut r = Renderer::default();
            j3d::render_universe(&mut r, &universe, w, h, t_ms)
                .unwrap()
                .into_raw()
        })
}

fn time_for(l: &j3d::lectures::Lecture) -> f64 {
    if l.animated { 1234.5 } else { 0.0 }
}

#[test]
fn lectures_are_identical_for_any_number_of_threads() {
    assert!(!LECTURES.is_empty());
    for l in LECTURES {
        // A canvas that is not a whole number of 64-pixel tiles.
        let (w, h) = (257, 193);
        let t = time_for(l);
        let reference = render_in_pool(l, 1, w, h, t);
        let colours: std::collections::HashSet<&[u8]> = reference.chunks(4).collect();
        assert!(colours.len() > 1, "{}: a blank picture", l.id);
        for n in [2, 3, 7] {
            let img = render_in_pool(l, n, w, h, t);
            let differing = img
                .chunks(4)
                .zip(reference.chunks(4))
                .filter(|(a, b)| a != b)
                .count();
            assert_eq!(
                differing, 0,
                "{}: {n} threads differ from 1 thread in {differing} pixels",
                l.id
            );
        }
    }
}

#[test]
fn a_lecture_at_its_window_size_is_identical_for_any_number_of_threads() {
    let l = &LECTURES[0];
    let (w, h) = l.window;
    let reference = render_in_pool(l, 1, w, h, time_for(l));
    for n in [2, 3, 7] {
        assert!(
            render_in_pool(l, n, w, h, time_for(l)) == reference,
            "{}: {n} threads",
            l.id
        );
    }
    // The global pool too.
    let universe = (l.build)().unwrap();
    let img = j3d::render_universe(&mut Renderer::default(), &universe, w, h, time_for(l))
        .unwrap()
        .into_raw();
    assert!(img == reference);
}

proptest! {
    #![proptest_config(config(12))]

    /// Drawing the frames of an animation in any order gives the same frames: a frame at
    /// time t is the same whether drawn first, after a later frame, or with a reused renderer.
    #[test]
    fn animation_frames_depend_only_on_their_time(
        which in 0usize..64,
        t1 in 0.0f64..20_000.0,
        t2 in 0.0f64..20_000.0,
    ) {
        let animated: Vec<_> = LECTURES.iter().filter(|l| l.animated).collect();
        prop_assume!(!animated.is_empty());
        let l = animated[which % animated.len()];
        let (w, h) = (96, 96);

        let fresh = |t: f64| {
            let u = (l.build)().unwrap();
            j3d::render_universe(&mut Renderer::default(), &u, w, h, t)
                .unwrap()
                .into_raw()
        };
        let first_t1 = fresh(t1);
        let first_t2 = fresh(t2);

        // One universe and one renderer: t2, then t1, then t2 again.
        let u = (l.build)().unwrap();
        let mut r = Renderer::default();
        let a = j3d::render_universe(&mut r, &u, w, h, t2).unwrap().into_raw();
        let b = j3d::render_universe(&mut r, &u, w, h, t1).unwrap().into_raw();
        let c = j3d::render_universe(&mut r, &u, w, h, t2).unwrap().into_raw();
        prop_assert!(a == first_t2, "{} at {t2} after nothing", l.id);
        prop_assert!(b == first_t1, "{} at {t1} after {t2}", l.id);
        prop_assert!(c == first_t2, "{} at {t2} after {t1}", l.id);
    }
}
