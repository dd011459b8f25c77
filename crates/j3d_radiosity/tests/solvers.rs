//! The solvers: the white furnace (B = E / (1 − ρ) in a closed box), progressive refinement
//! against Gauss–Seidel on the same form factors, the unshot power falling at every shot,
//! cancelling, and bad input.

mod common;
use common::Surface;
use common::*;
use glam::Vec3;
use j3d_radiosity::*;
use std::sync::Arc;

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z)
}

/// The form factors of the closed unit box in 48 patches, `samples²` hemicubes of 128 a patch.
fn furnace_form_factors(rho: f32, samples: u32) -> FormFactors {
    let snap = snapshot(&closed_box(rho, 1.0));
    let mesh = PatchMesh::new(
        &snap,
        MeshOptions {
            patch_area: 1.0 / 8.0,
            element_subdivision: 1,
        },
    )
    .unwrap();
    FormFactors::with_samples(Arc::new(mesh), 128, samples).unwrap()
}

/// The largest relative distance of `values` from `want`.
fn worst(values: &[Vec3], want: f32) -> f32 {
    values
        .iter()
        .map(|b| (*b - Vec3::splat(want)).abs().max_element() / want)
        .fold(0.0, f32::max)
}

/// A closed box whose every patch emits E = 1 and reflects ρ converges to B = E / (1 − ρ)
/// everywhere, by shooting and by Gauss–Seidel, within 0.5 % with 8 × 8 hemicubes a patch
/// (shooting uses F_ji = F_ij A_i / A_j, so the answer is exact only as far as the
/// hemicube factors are reciprocal).
fn furnace(rho: f32) {
    let want = 1.0 / (1.0 - rho);
    let mut ff = furnace_form_factors(rho, 8);
    let gs = GaussSeidel::solve(
        &mut ff,
        GaussSeidelStop {
            tolerance: 1e-7,
            max_sweeps: 10_000,
        },
        &Cancel::new(),
        &mut |_, _| {},
    )
    .unwrap();
    let mut pr = ProgressiveRefinement::new(ff).unwrap();
    pr.run(Stop::residual(1e-6), &Cancel::new(), &mut |_| {})
        .unwrap();
    let (p, g) = (
        worst(pr.element_radiosity(), want),
        worst(&gs.element_radiosity, want),
    );
    println!(
        "furnace ρ = {rho}: progressive within {:.3} %, Gauss-Seidel {:.3} %",
        p * 100.0,
        g * 100.0
    );
    assert!(p < 0.005 && g < 0.005);
    // Before the first shot, the ambient term alone gives the answer: B = E + ρ·R·E.
    let start = ProgressiveRefinement::new(furnace_form_factors(rho, 1)).unwrap();
    assert!(worst(&start.display_radiosity(true), want) < 1e-5);
}

/// One hemicube at each patch centre (the classic method) is off by several per cent at
/// the box's edges; more hemicubes a patch bring it closer.
#[test]
fn furnace_error_falls_with_hemicubes_per_patch() {
    let errors: Vec<f32> = [1, 2, 4]
        .map(|k| {
            let mut pr = ProgressiveRefinement::new(furnace_form_factors(0.5, k)).unwrap();
            pr.run(Stop::residual(1e-6), &Cancel::new(), &mut |_| {})
                .unwrap();
            worst(pr.element_radiosity(), 2.0)
        })
        .to_vec();
    println!("furnace ρ = 0.5, 1, 2, 4 hemicubes a patch edge: {errors:?}");
    assert!(errors[0] > errors[1] && errors[1] > errors[2]);
}

#[test]
fn white_furnace_half_reflectance() {
    furnace(0.5);
}

#[test]
fn white_furnace_high_reflectance() {
    furnace(0.9);
}

/// An open box (a floor, a ceiling light, three coloured walls and a block), as a small
/// Cornell box; elements finer than patches.
fn open_box() -> Snapshot {
    let white = |t| Surface {
        triangles: t,
        reflectance: Vec3::splat(0.73),
        emission: Vec3::ZERO,
    };
    let colour = |t, r: Vec3| Surface {
        triangles: t,
        reflectance: r,
        emission: Vec3::ZERO,
    };
    snapshot(&[
        white(quad(
            v(0., 0., 0.),
            v(0., 0., 1.),
            v(1., 0., 1.),
            v(1., 0., 0.),
        )),
        white(quad(
            v(0., 1., 0.),
            v(1., 1., 0.),
            v(1., 1., 1.),
            v(0., 1., 1.),
        )),
        white(quad(
            v(0., 0., 0.),
            v(1., 0., 0.),
            v(1., 1., 0.),
            v(0., 1., 0.),
        )),
        colour(
            quad(v(0., 0., 0.), v(0., 1., 0.), v(0., 1., 1.), v(0., 0., 1.)),
            v(0.63, 0.065, 0.05),
        ),
        colour(
            quad(v(1., 0., 0.), v(1., 0., 1.), v(1., 1., 1.), v(1., 1., 0.)),
            v(0.14, 0.45, 0.091),
        ),
        Surface {
            triangles: quad(
                v(0.4, 0.999, 0.4),
                v(0.6, 0.999, 0.4),
                v(0.6, 0.999, 0.6),
                v(0.4, 0.999, 0.6),
            ),
            reflectance: Vec3::splat(0.78),
            emission: Vec3::splat(10.0),
        },
        white(quad(
            v(0.3, 0.3, 0.3),
            v(0.6, 0.3, 0.3),
            v(0.6, 0.3, 0.6),
            v(0.3, 0.3, 0.6),
        )),
    ])
}

use j3d_render::Snapshot;

fn open_box_form_factors() -> FormFactors {
    let mesh = PatchMesh::new(
        &open_box(),
        MeshOptions {
            patch_area: 1.0 / 32.0,
            element_subdivision: 2,
        },
    )
    .unwrap();
    FormFactors::new(Arc::new(mesh), 64).unwrap()
}

/// Progressive refinement at residual 10⁻⁴ is within 0.5 % of Gauss–Seidel everywhere lit,
/// and its unshot power never rises.
#[test]
fn progressive_converges_to_gauss_seidel() {
    let mut ff = open_box_form_factors();
    let gs = GaussSeidel::solve(
        &mut ff,
        GaussSeidelStop {
            tolerance: 1e-8,
            max_sweeps: 10_000,
        },
        &Cancel::new(),
        &mut |_, _| {},
    )
    .unwrap();
    let mut pr = ProgressiveRefinement::new(ff).unwrap();
    let mut residuals = vec![pr.residual()];
    let end = pr
        .run(Stop::residual(1e-4), &Cancel::new(), &mut |p| {
            residuals.push(p.residual)
        })
        .unwrap();
    assert!(end.residual <= 1e-4);
    for w in residuals.windows(2) {
        assert!(w[1] <= w[0], "the unshot power rose: {} -> {}", w[0], w[1]);
    }
    let largest = gs
        .element_radiosity
        .iter()
        .fold(0.0f32, |m, b| m.max(b.max_element()));
    let mut worst = 0.0f32;
    for (p, g) in pr.element_radiosity().iter().zip(&gs.element_radiosity) {
        for c in 0..3 {
            // Relative to the element's own value, where it is at least 1 % of the largest.
            if g[c] > 0.01 * largest {
                worst = worst.max((p[c] - g[c]).abs() / g[c]);
            }
        }
    }
    println!(
        "{} shots, {} sweeps, worst difference {:.4} %",
        pr.iterations(),
        gs.sweeps,
        worst * 100.0
    );
    assert!(
        worst < 0.005,
        "progressive differs from Gauss-Seidel by {} %",
        worst * 100.0
    );
}

#[test]
fn cancelled_solvers_stop() {
    let cancel = Cancel::new();
    cancel.cancel();
    let mut pr = ProgressiveRefinement::new(open_box_form_factors()).unwrap();
    assert_eq!(
        pr.run(Stop::iterations(10), &cancel, &mut |_| {}),
        Err(RadiosityError::Cancelled)
    );
    assert_eq!(pr.iterations(), 0);
    let r = GaussSeidel::solve(
        &mut open_box_form_factors(),
        GaussSeidelStop {
            tolerance: 1e-6,
            max_sweeps: 100,
        },
        &cancel,
        &mut |_, _| {},
    );
    assert_eq!(r, Err(RadiosityError::Cancelled));
}

/// The solver runs on a background thread and is cancelled from another.
#[test]
fn solver_on_a_background_thread() {
    fn send<T: Send>(_: &T) {}
    let solver = ProgressiveRefinement::new(open_box_form_factors()).unwrap();
    send(&solver);
    let cancel = Cancel::new();
    let flag = cancel.clone();
    let worker = std::thread::spawn(move || {
        let mut pr = ProgressiveRefinement::new(open_box_form_factors()).unwrap();
        pr.run(Stop::residual(0.0), &flag, &mut |p| {
            if p.iterations == 5 {
                flag.cancel();
            }
        })
        .map(|p| p.iterations)
        .unwrap_or_else(|_| pr.iterations())
    });
    assert_eq!(worker.join().unwrap(), 5);
    assert!(cancel.is_cancelled());
}

#[test]
fn no_emitter_is_a_clear_error() {
    let mut ff = form_factors(&closed_box(0.5, 0.0), 1.0 / 2.0, 16);
    let err = ProgressiveRefinement::new(form_factors(&closed_box(0.5, 0.0), 1.0 / 2.0, 16))
        .err()
        .unwrap();
    assert_eq!(err, RadiosityError::NoEmitter);
    assert!(err.to_string().starts_with("nothing to shoot"), "{err}");
    let gs = GaussSeidel::solve(
        &mut ff,
        GaussSeidelStop {
            tolerance: 1e-6,
            max_sweeps: 10,
        },
        &Cancel::new(),
        &mut |_, _| {},
    );
    assert_eq!(gs, Err(RadiosityError::NoEmitter));
}

#[test]
fn reflectance_of_one_or_more_is_clamped_with_a_warning() {
    let snap = snapshot(&closed_box(1.5, 1.0));
    let mesh = PatchMesh::new(&snap, MeshOptions::default()).unwrap();
    assert!(
        mesh.patches
            .iter()
            .all(|p| p.reflectance == Vec3::splat(patches::MAX_REFLECTANCE))
    );
    assert_eq!(mesh.warnings.len(), 1);
    assert!(mesh.warnings[0].contains("clamped"), "{}", mesh.warnings[0]);
    // And it converges.
    let mut pr = ProgressiveRefinement::new(FormFactors::new(Arc::new(mesh), 16).unwrap()).unwrap();
    assert!(
        pr.run(Stop::iterations(50), &Cancel::new(), &mut |_| {})
            .unwrap()
            .residual
            < 1.0
    );
}

#[test]
fn degenerate_triangles_are_skipped_and_counted() {
    let mut s = closed_box(0.5, 1.0);
    s[0].triangles
        .push([v(0., 0., 0.), v(1., 0., 0.), v(2., 0., 0.)]); // collinear
    s[0].triangles
        .push([v(0., 0., 0.), v(0., 0., 0.), v(0., 1., 0.)]); // repeated corner
    s[0].triangles
        .push([v(f32::NAN, 0., 0.), v(1., 0., 0.), v(0., 1., 0.)]); // not finite
    let mesh = PatchMesh::new(
        &snapshot(&s),
        MeshOptions {
            patch_area: 1.0,
            element_subdivision: 1,
        },
    )
    .unwrap();
    assert_eq!(mesh.degenerate_triangles, 3);
    assert_eq!(mesh.patches.len(), 12);
    assert!(
        mesh.warnings
            .iter()
            .any(|w| w.contains("3 triangle(s) without area skipped"))
    );
}

#[test]
fn absurd_sizes_are_refused() {
    let snap = snapshot(&closed_box(0.5, 1.0));
    for area in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        let r = PatchMesh::new(
            &snap,
            MeshOptions {
                patch_area: area,
                element_subdivision: 1,
            },
        );
        assert!(matches!(r, Err(RadiosityError::PatchArea(_))), "{area}");
    }
    let tiny = PatchMesh::new(
        &snap,
        MeshOptions {
            patch_area: 1e-9,
            element_subdivision: 1,
        },
    );
    assert!(matches!(tiny, Err(RadiosityError::TooManyPatches { .. })));
    let fine = PatchMesh::new(
        &snap,
        MeshOptions {
            patch_area: 1e-4,
            element_subdivision: 16,
        },
    );
    assert!(matches!(fine, Err(RadiosityError::TooManyElements { .. })));
    for m in [0, 17] {
        let r = PatchMesh::new(
            &snap,
            MeshOptions {
                patch_area: 0.1,
                element_subdivision: m,
            },
        );
        assert_eq!(r, Err(RadiosityError::ElementSubdivision(m)));
    }
    let mesh = Arc::new(PatchMesh::new(&snap, MeshOptions::default()).unwrap());
    for r in [0, 3, 4096] {
        assert_eq!(
            FormFactors::new(mesh.clone(), r).err(),
            Some(RadiosityError::HemicubeResolution(r))
        );
    }
}

/// The mesh conforms: inside each quad (two triangles cut into patches and elements) every
/// element edge is shared by two elements, so no vertex of one lies inside the edge of
/// another (a T-junction would leave an interior edge used once); the edges used once all
/// lie on the quad's outline, and the elements tile the quad's area.
#[test]
fn the_mesh_conforms() {
    let snap = open_box();
    let mesh = PatchMesh::new(
        &snap,
        MeshOptions {
            patch_area: 1.0 / 50.0,
            element_subdivision: 3,
        },
    )
    .unwrap();
    let key = |p: Vec3| p.to_array().map(f32::to_bits);
    for s in &mesh.surfaces {
        let p = &snap.shapes[s.shape].mesh.positions;
        let outline = [(p[0], p[1]), (p[1], p[2]), (p[4], p[5]), (p[5], p[3])];
        let quad_area = 0.5
            * ((p[1] - p[0]).cross(p[2] - p[0]).length()
                + (p[4] - p[3]).cross(p[5] - p[3]).length());
        let range = s.elements.start as usize..s.elements.end as usize;
        let area: f32 = mesh.elements[range.clone()].iter().map(|e| e.area).sum();
        assert!(
            (area - quad_area).abs() < 1e-5 * quad_area.max(1.0),
            "{area} vs {quad_area}"
        );
        let mut edges = std::collections::HashMap::new();
        for e in &mesh.elements[range] {
            for k in 0..3 {
                let (a, b) = (e.vertices[k], e.vertices[(k + 1) % 3]);
                let edge = if key(a) < key(b) {
                    (key(a), key(b))
                } else {
                    (key(b), key(a))
                };
                edges.entry(edge).or_insert((0, (a + b) * 0.5)).0 += 1;
            }
        }
        for (count, middle) in edges.values() {
            assert!(*count <= 2);
            if *count == 1 {
                let on_outline = outline.iter().any(|&(a, b)| {
                    let t = (middle - a).dot(b - a) / (b - a).length_squared();
                    (a + (b - a) * t - middle).length() < 1e-6
                });
                assert!(
                    on_outline,
                    "an edge used once inside the quad at {middle}: a T-junction"
                );
            }
        }
    }
}

/// The probe's breakdown: on every element of the small Cornell box after 60 shots, the
/// contributions ρ_j S_i F_ji of the patches that shot add up to the gathered radiosity
/// B_j − E_j within 10⁻⁴ of B_j (the shots add the same terms in f32, in another order).
/// Reset goes back to B = E with nothing shot, keeping the rows.
#[test]
fn contributions_add_up_to_the_gathered_radiosity() {
    let mut pr = ProgressiveRefinement::new(open_box_form_factors()).unwrap();
    pr.run(Stop::iterations(60), &Cancel::new(), &mut |_| {})
        .unwrap();
    let elements = pr.mesh().elements.len();
    let mut with_light = 0;
    for j in 0..elements {
        let g = pr.gathered(j, &Cancel::new()).unwrap().unwrap();
        let scale = g.radiosity.max_element().max(1e-6);
        let error = (g.total() - g.gathered()).abs().max_element() / scale;
        assert!(
            error < 1e-4,
            "element {j}: {:?} against {:?}",
            g.total(),
            g.gathered()
        );
        if g.gathered().max_element() > 0.0 {
            with_light += 1;
            assert!(!g.contributions.is_empty());
            let shares: Vec<f32> = g
                .contributions
                .iter()
                .map(|c| c.radiosity.element_sum())
                .collect();
            assert!(shares.windows(2).all(|w| w[0] >= w[1]), "largest first");
        }
    }
    assert!(with_light > elements / 2, "{with_light} of {elements} lit");
    assert!(pr.gathered(elements, &Cancel::new()).unwrap().is_none());
    pr.reset();
    assert_eq!(pr.iterations(), 0);
    assert_eq!(pr.residual(), 1.0);
    assert!(pr.shot().iter().all(|s| *s == Vec3::ZERO));
    let first = pr.next_shooter().unwrap();
    assert!(pr.form_factors().has_row(first));
}

/// A saved solution loads back exactly (and shooting goes on from it); a file for another
/// scene, a damaged one (cut short, a flipped byte, garbage, a wrong format) and a missing
/// one are refused with a clear error, and the solver is left as it was.
#[test]
fn solutions_save_and_load_and_bad_files_are_refused() {
    let snap = open_box();
    let settings = SolveSettings {
        mesh: MeshOptions {
            patch_area: 0.05,
            element_subdivision: 2,
        },
        hemicube: 64,
        direct_light: false,
    };
    let key = scene_key(&snap, &settings);
    let solver = || {
        let mesh = Arc::new(PatchMesh::new(&snap, settings.mesh).unwrap());
        ProgressiveRefinement::new(FormFactors::new(mesh, settings.hemicube).unwrap()).unwrap()
    };
    let mut a = solver();
    a.run(Stop::iterations(40), &Cancel::new(), &mut |_| {})
        .unwrap();
    let dir = std::env::temp_dir().join(format!("j3d-solution-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("box.radiosity");
    a.save_solution(&path, key).unwrap();

    let mut b = solver();
    b.load_solution(&path, key).unwrap();
    assert_eq!(b.element_radiosity(), a.element_radiosity());
    assert_eq!(
        (b.iterations(), b.residual()),
        (a.iterations(), a.residual())
    );
    assert_eq!(b.shot(), a.shot());
    // Shooting goes on from the loaded state exactly as from the original.
    a.shoot();
    b.shoot();
    assert_eq!(b.element_radiosity(), a.element_radiosity());

    // Another scene (a colour changed) or other settings: another key.
    let mut other = open_box();
    other.shapes[0].appearance.material.diffuse *= 0.9;
    let other_key = scene_key(&other, &settings);
    assert_ne!(other_key, key);
    let finer = SolveSettings {
        hemicube: 128,
        ..settings
    };
    assert_ne!(scene_key(&snap, &finer), key);
    let mut c = solver();
    let e = c.load_solution(&path, other_key).unwrap_err();
    assert!(matches!(e, SolutionError::OtherScene { .. }), "{e}");
    assert!(e.to_string().contains("another scene"), "{e}");
    assert_eq!(c.iterations(), 0, "left as it was");

    let bytes = std::fs::read(&path).unwrap();
    let mut flipped = bytes.clone();
    flipped[100] ^= 0x40;
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty", Vec::new(), "not a j3d radiosity solution"),
        (
            "garbage",
            b"hello world, not a solution".to_vec(),
            "not a j3d radiosity solution",
        ),
        (
            "cut short",
            bytes[..bytes.len() / 2].to_vec(),
            "damaged (cut short)",
        ),
        ("flipped", flipped, "damaged"),
        (
            "longer",
            [bytes.clone(), vec![0]].concat(),
            "damaged (it goes on after its end)",
        ),
        (
            "format 9",
            [&bytes[..8], &9u32.to_le_bytes(), &bytes[12..]].concat(),
            "format 9",
        ),
    ];
    for (what, data, message) in cases {
        let e = c.restore_bytes(&data, key).unwrap_err();
        assert!(e.to_string().contains(message), "{what}: {e}");
        assert_eq!(c.iterations(), 0, "{what}: left as it was");
    }
    let e = c
        .load_solution(&dir.join("missing.radiosity"), key)
        .unwrap_err();
    assert!(matches!(e, SolutionError::Io(_)), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The small Cornell box solved with hemicube form factors (resolution 256) and with
/// ray-cast ones (20 000 rays a patch): the area-weighted mean radiosity of every surface
/// agrees within 1 % (0.46 % measured), and the median element within 6 % (4.5 %; 95th
/// percentile 19 %, largest 50 %, next to the lamp). Elements differ more than surfaces:
/// 20 000 rays a patch put only tens to hundreds of hits on a small element (noise), and one
/// hemicube sees from the patch's centre while the rays start all over the patch, which
/// matters most for the patches nearest a source.
#[test]
fn ray_cast_and_hemicube_solutions_agree_on_the_cornell_box() {
    let mesh = Arc::new(
        PatchMesh::new(
            &open_box(),
            MeshOptions {
                patch_area: 1.0 / 32.0,
                element_subdivision: 2,
            },
        )
        .unwrap(),
    );
    let solve = |ff: FormFactors| {
        let mut pr = ProgressiveRefinement::new(ff).unwrap();
        pr.run(Stop::residual(1e-4), &Cancel::new(), &mut |_| {})
            .unwrap();
        pr.element_radiosity().to_vec()
    };
    let hemicube = solve(FormFactors::new(mesh.clone(), 256).unwrap());
    let rays = solve(FormFactors::by_ray_casting(mesh.clone(), 20_000).unwrap());
    let mut worst_surface = 0.0f32;
    let mut elements = Vec::new();
    for s in &mesh.surfaces {
        let range = s.elements.start as usize..s.elements.end as usize;
        let mean = |b: &[Vec3]| {
            let (sum, area) = range.clone().fold((Vec3::ZERO, 0.0), |(sum, area), j| {
                (
                    sum + b[j] * mesh.elements[j].area,
                    area + mesh.elements[j].area,
                )
            });
            (sum / area).element_sum()
        };
        let (h, r) = (mean(&hemicube), mean(&rays));
        worst_surface = worst_surface.max((h - r).abs() / h);
        for j in range {
            let (h, r) = (hemicube[j].element_sum(), rays[j].element_sum());
            if h > 0.0 {
                elements.push((h - r).abs() / h);
            }
        }
    }
    elements.sort_by(f32::total_cmp);
    let median = elements[elements.len() / 2];
    let p95 = elements[elements.len() * 95 / 100];
    println!(
        "Cornell box, hemicube against ray casting: surfaces within {:.2} %, elements: median {:.2} %, 95th percentile {:.2} %, largest {:.1} %",
        worst_surface * 100.0,
        median * 100.0,
        p95 * 100.0,
        elements.last().unwrap() * 100.0
    );
    assert!(worst_surface < 0.01 && median < 0.06);
}

/// A textured shape reflects its diffuse colour times the texture's average colour; the
/// scene key sees the texture, so another texture is another solution.
#[test]
fn textures_are_averaged_into_the_reflectance() {
    use glam::Vec4;
    use j3d_render::{Texels, TextureImage, Texturing};
    let floor = quad(v(0., 0., 0.), v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.));
    let mut snap = snapshot(&[common::surface(floor, 0.8, 1.0)]);
    let texture = |texels: Vec<Vec4>| Texturing {
        texels: std::sync::Arc::new(Texels::Image(TextureImage {
            width: texels.len() as u32,
            height: 1,
            texels,
            format: j3d_core::Texture::RGB,
            wrap_s: j3d_core::Texture::WRAP,
            wrap_t: j3d_core::Texture::WRAP,
            linear_mag: false,
            linear_min: false,
            boundary: Vec4::ZERO,
            levels: Vec::new(),
            linear_levels: false,
        })),
        transform: None,
        mode: j3d_core::TextureAttributes::MODULATE,
        blend_color: Vec4::ZERO,
        combine: Default::default(),
    };
    let settings = SolveSettings::default();
    let plain = scene_key(&snap, &settings);
    snap.shapes[0].appearance.texturing = Some(texture(vec![
        Vec4::new(1.0, 0.5, 0.0, 1.0),
        Vec4::new(0.0, 0.5, 1.0, 1.0),
        Vec4::new(0.5, 0.2, 0.5, 1.0),
        Vec4::new(0.5, 0.8, 0.5, 1.0),
    ]));
    let mesh = PatchMesh::new(&snap, MeshOptions::default()).unwrap();
    for p in &mesh.patches {
        assert!(
            (p.reflectance - Vec3::splat(0.4)).abs().max_element() < 1e-6,
            "{:?}",
            p.reflectance
        );
    }
    let textured = scene_key(&snap, &settings);
    snap.shapes[0].appearance.texturing = Some(texture(vec![Vec4::new(0.2, 0.4, 0.6, 1.0)]));
    let mesh = PatchMesh::new(&snap, MeshOptions::default()).unwrap();
    let want = Vec3::new(0.16, 0.32, 0.48);
    assert!((mesh.patches[0].reflectance - want).abs().max_element() < 1e-6);
    let other = scene_key(&snap, &settings);
    assert!(plain != textured && textured != other && plain != other);
}

/// Direct light from a PointLight over a floor: every element centre gets exactly
/// ρ · I · cos θ · att (attenuation (1, 0, 0)), except in the shadow of a small square half
/// way up, which gets none; the light is then shot on (the residual starts at 1 and
/// falls), and the probe's breakdown counts it as direct light.
#[test]
fn point_light_as_direct_light_with_a_shadow() {
    use j3d_core::{LightKind, LightValues};
    let floor = quad(v(0., 0., 0.), v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.));
    let blocker = quad(
        v(0.3, 0.3, 0.5),
        v(0.6, 0.3, 0.5),
        v(0.6, 0.6, 0.5),
        v(0.3, 0.6, 0.5),
    );
    let mut snap = snapshot(&[
        common::surface(floor, 0.5, 0.0),
        common::surface(blocker, 0.5, 0.0),
    ]);
    let light = v(0.5, 0.5, 1.0);
    snap.lights.push(j3d_render::LightSnapshot {
        values: LightValues {
            enable: true,
            color: Vec3::new(1.0, 0.8, 0.6),
            influencing_bounds: None,
            influencing_bounding_leaf: None,
            scopes: Vec::new(),
            kind: LightKind::Point {
                position: light,
                attenuation: Vec3::new(1.0, 0.0, 0.0),
            },
            shadow: None,
        },
        local_to_vworld: Default::default(),
        vworld_region: None,
        node_id: 0,
    });
    let mesh = Arc::new(
        PatchMesh::new(
            &snap,
            MeshOptions {
                patch_area: 1.0 / 64.0,
                element_subdivision: 1,
            },
        )
        .unwrap(),
    );
    let direct = direct_light(&snap, &mesh, &ElementRays::new(&mesh));
    let floor = mesh.surfaces[0].elements.clone();
    let (mut lit, mut shadowed) = (0, 0);
    let on_floor = (floor.start as usize..floor.end as usize)
        .zip(&direct[floor.start as usize..floor.end as usize]);
    for (j, &d) in on_floor {
        let e = &mesh.elements[j];
        let c = (e.vertices[0] + e.vertices[1] + e.vertices[2]) / 3.0;
        // Where the ray to the light crosses z = 0.5.
        let m = (c + light) / 2.0;
        let inside = |x: f32| (0.3..=0.6).contains(&x);
        let near_edge = |x: f32| (x - 0.3).abs() < 0.01 || (x - 0.6).abs() < 0.01;
        if near_edge(m.x) || near_edge(m.y) {
            continue;
        }
        if inside(m.x) && inside(m.y) {
            assert_eq!(d, Vec3::ZERO, "element {j} at {c} is in the shadow");
            shadowed += 1;
        } else {
            let cos = (light - c).normalize().z;
            let want = Vec3::new(1.0, 0.8, 0.6) * 0.5 * cos;
            assert!((d - want).abs().max_element() < 1e-5, "{j}: {d:?} {want:?}");
            lit += 1;
        }
    }
    assert!(
        lit > 30 && shadowed > 4,
        "{lit} lit, {shadowed} in the shadow"
    );
    // Without light nodes nor emitters there is nothing to shoot; with them, the solver
    // starts from the direct light and shoots it on.
    let ff = || FormFactors::new(mesh.clone(), 64).unwrap();
    assert!(matches!(
        ProgressiveRefinement::new(ff()),
        Err(RadiosityError::NoEmitter)
    ));
    let mut pr = ProgressiveRefinement::with_direct_light(ff(), direct.clone()).unwrap();
    assert_eq!(pr.residual(), 1.0);
    pr.run(Stop::iterations(20), &Cancel::new(), &mut |_| {})
        .unwrap();
    assert!(pr.residual() < 1.0);
    let j = mesh.surfaces[1].elements.start as usize;
    let g = pr.gathered(j, &Cancel::new()).unwrap().unwrap();
    assert_eq!(g.direct, direct[j]);
    assert!((g.total() - g.gathered()).abs().max_element() <= 1e-4 * g.radiosity.max_element());
    pr.reset();
    assert_eq!(pr.element_radiosity()[j], direct[j]);
}
