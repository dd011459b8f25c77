//! Golden images of every lecture port, compared byte for byte. They guard the renderer
//! against unintended changes; the fidelity tests say how close the goldens are to Java 3D.
//!
//! Regenerate on purpose only, and look at every image that changed:
//! `J3D_UPDATE_GOLDEN=1 cargo test --test golden`.

use crate::common::*;

/// (lecture id, animation time in ms) at 400×400.
const FRAMES: &[(&str, f64)] = &[
    ("lighting_example", 0.0),
    ("lighting_example2", 1000.0),
    ("moving_light", 1000.0),
    ("moving_spot_light", 500.0),
    ("shading_example", 0.0),
    ("tesselation_resolution", 0.0),
    ("static_scene_example", 0.0),
    ("simple_animation3d", 7000.0),
    ("view_parallel_projection", 0.0),
    ("clipping_planes", 0.0),
    ("geom_array_example", 0.0),
    ("normals_for_geom_arrays", 0.0),
    ("transparency_example", 0.0),
    ("lin_fog_example", 0.0),
    ("exp_fog_example", 0.0),
    ("tesselation_example", 0.0),
    ("tesselation_bw_example", 0.0),
    ("texture_example", 0.0),
    ("environment_map_example", 0.0),
    ("cube_map_example", 0.0),
    ("bump_map_example", 0.0),
    ("shadow_example", 2000.0),
    ("background_example", 0.0),
    ("interaction_test", 0.0),
    ("interaction_example", 0.0),
    ("sound_example", 5000.0),
    ("collision_example", 0.0),
    ("load3d_example", 0.0),
    ("extract3d_example", 0.0),
];

#[test]
fn lecture_goldens() {
    let update = std::env::var_os("J3D_UPDATE_GOLDEN").is_some();
    let dir = root().join("tests/golden");
    let mut changed = Vec::new();
    for &(id, t) in FRAMES {
        let lecture = j3d::lectures::find(id).unwrap();
        let ours = render(&(lecture.build)().unwrap(), 400, 400, t);
        let path = dir.join(format!("{id}_t{t}.png"));
        if update {
            std::fs::create_dir_all(&dir).unwrap();
            ours.save(&path).unwrap();
            continue;
        }
        let golden = load(&path);
        let d = diff(&ours, &golden);
        if d.max != 0 {
            save_for_inspection(&format!("golden_{id}"), &ours);
            changed.push(format!(
                "{id} at {t} ms: max |d| = {} at {:?}",
                d.max, d.worst_at
            ));
        }
    }
    assert!(
        changed.is_empty(),
        "frames differ from their golden images: {changed:#?}"
    );
}

/// The SIMD span loops (AVX2 where the CPU has it, SSE2) and the scalar loop compute the
/// same operations in the same order, so every lecture frame comes out byte-identical
/// whichever loop draws it.
#[test]
fn every_span_loop_draws_the_same_bytes() {
    use j3d::render::{RenderOptions, Renderer, SpanLoop};
    for &(id, t) in FRAMES {
        let u = (j3d::lectures::find(id).unwrap().build)().unwrap();
        let draw = |span_loop| {
            let mut r = Renderer::new(RenderOptions {
                span_loop,
                ..RenderOptions::default()
            });
            j3d::render_universe(&mut r, &u, 200, 200, t).unwrap()
        };
        let auto = draw(SpanLoop::Auto);
        assert!(auto == draw(SpanLoop::Sse2), "{id}: SSE2 differs");
        assert!(auto == draw(SpanLoop::Scalar), "{id}: scalar differs");
    }
}
