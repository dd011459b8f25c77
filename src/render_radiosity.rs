//! `j3d render … --renderer radiosity`: the scene's snapshot solved by progressive
//! refinement ([`j3d_radiosity`]) and drawn by the rasterizer with the vertex radiosities as
//! Gouraud colours (docs/radiosity.md).

use j3d_radiosity::{
    Cancel, ElementRays, FormFactors, MeshOptions, PatchMesh, Progress, ProgressiveRefinement,
    SolutionError, SolveSettings, Stop, direct_light, ignored_lights, radiosity_snapshot,
    scene_key,
};
use j3d_render::Renderer;
use j3d_utils::universe::SimpleUniverse;
use std::path::PathBuf;
use std::sync::Arc;

/// The most shots a solve makes (the largest `--iterations`, and the bound without it).
pub const MAX_SHOTS: usize = 10_000_000;

/// `--patch-area`'s default.
pub const DEFAULT_PATCH_AREA: f32 = 0.01;
/// `--elements`' default.
pub const DEFAULT_ELEMENTS: u32 = 2;
/// `--hemicube`'s default.
pub const DEFAULT_HEMICUBE: u32 = 128;
/// `--exposure`'s default.
pub const DEFAULT_EXPOSURE: f32 = 1.0;

/// The radiosity flags of `j3d render` (used with `--renderer radiosity`).
#[derive(clap::Args, Clone, Debug, PartialEq)]
pub struct RadiosityArgs {
    /// Radiosity: stop shooting once the unshot power is at most this fraction of the
    /// emitted power, in (0, 1) [default: 0.01, or none with --iterations].
    #[arg(long, value_name = "RESIDUAL", value_parser = parse_residual)]
    pub until: Option<f64>,
    /// Radiosity: stop after this many shots (1..=10000000).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=10_000_000))]
    pub iterations: Option<u64>,
    /// Radiosity: the largest patch area, in virtual-world units squared.
    #[arg(long, value_name = "AREA", default_value_t = DEFAULT_PATCH_AREA, value_parser = parse_area)]
    pub patch_area: f32,
    /// Radiosity: elements along each patch edge (1..=16; 1 makes the elements the patches).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_ELEMENTS, value_parser = clap::value_parser!(u32).range(1..=16))]
    pub elements: u32,
    /// Radiosity: hemicube cells along the top face's edge (an even number of 2..=2048).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_HEMICUBE, value_parser = parse_resolution)]
    pub hemicube: u32,
    /// Radiosity: the factor radiosities are multiplied by before they are shown (above 0).
    #[arg(long, default_value_t = DEFAULT_EXPOSURE, value_parser = parse_exposure)]
    pub exposure: f32,
    /// Radiosity: start from the solution saved in this file, if it is this scene's with
    /// these settings (otherwise solve again, with a warning), and shoot on from there.
    #[arg(long, value_name = "FILE")]
    pub load_solution: Option<PathBuf>,
    /// Radiosity: Java 3D's light nodes as direct light (their first bounce, with shadow
    /// rays, shot on as unshot light; docs/radiosity.md).
    #[arg(long)]
    pub direct_light: bool,
    /// Radiosity: save the solution to this file (docs/radiosity.md: its format).
    #[arg(long, value_name = "FILE")]
    pub save_solution: Option<PathBuf>,
}

impl Default for RadiosityArgs {
    fn default() -> Self {
        RadiosityArgs {
            until: None,
            iterations: None,
            patch_area: DEFAULT_PATCH_AREA,
            elements: DEFAULT_ELEMENTS,
            hemicube: DEFAULT_HEMICUBE,
            exposure: DEFAULT_EXPOSURE,
            direct_light: false,
            load_solution: None,
            save_solution: None,
        }
    }
}

impl RadiosityArgs {
    /// Whether any flag differs from its default (they mean nothing to the rasterizer).
    pub fn given(&self) -> bool {
        *self != RadiosityArgs::default()
    }

    /// When shooting stops: `--until` and `--iterations`, whichever comes first; without
    /// `--iterations`, after [`MAX_SHOTS`] shots at most.
    pub fn stop(&self) -> Stop {
        let residual = match (self.until, self.iterations) {
            (Some(r), _) => r,
            (None, Some(_)) => 0.0,
            (None, None) => 0.01,
        };
        Stop {
            residual,
            max_iterations: self.iterations.map_or(MAX_SHOTS, |n| n as usize),
        }
    }
}

fn parse_residual(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(r) if r > 0.0 && r < 1.0 => Ok(r),
        _ => Err(format!("'{s}' is not a residual in (0, 1)")),
    }
}

fn parse_area(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(a) if a.is_finite() && a > 0.0 => Ok(a),
        _ => Err(format!("'{s}' is not a patch area above 0")),
    }
}

fn parse_resolution(s: &str) -> Result<u32, String> {
    match s.trim().parse::<u32>() {
        Ok(n) if (2..=j3d_radiosity::hemicube::MAX_RESOLUTION).contains(&n) && n % 2 == 0 => Ok(n),
        _ => Err(format!(
            "'{s}' is not a hemicube resolution (an even number of 2..={})",
            j3d_radiosity::hemicube::MAX_RESOLUTION
        )),
    }
}

fn parse_exposure(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(e) if e.is_finite() && e > 0.0 => Ok(e),
        _ => Err(format!("'{s}' is not an exposure above 0")),
    }
}

/// What a radiosity render made.
pub struct Solved {
    /// The picture.
    pub image: image::RgbaImage,
    /// What the snapshot and the solver had to say (lights ignored, reflectances clamped,
    /// degenerate triangles skipped).
    pub warnings: Vec<String>,
    /// Where the solver stopped.
    pub progress: Progress,
    /// Patches and elements.
    pub counts: (usize, usize),
}

/// Solves `universe` at animation time `time_ms` and draws it on a `width × height` canvas,
/// calling `progress` after every shot.
pub fn render(
    universe: &SimpleUniverse,
    (width, height): (u32, u32),
    time_ms: f64,
    args: &RadiosityArgs,
    progress: &mut dyn FnMut(&Progress),
) -> Result<Solved, String> {
    j3d_render::check_size(width, height).map_err(|e| e.to_string())?;
    let (locale, view) = (universe.get_locale(), universe.get_viewer().get_view());
    let mut warnings: Vec<String> = j3d_core::run_behaviors(locale, view, time_ms)
        .iter()
        .map(|e| e.to_string())
        .collect();
    let mut renderer = Renderer::default();
    let snap = renderer.snapshot(locale, view, width, height);
    if let Some(over) = &snap.over_budget {
        return Err(format!("resource limit: {over}"));
    }
    warnings.extend(snap.warnings.iter().cloned());
    let options = MeshOptions {
        patch_area: args.patch_area,
        element_subdivision: args.elements,
    };
    let mesh = PatchMesh::new(&snap, options).map_err(|e| e.to_string())?;
    warnings.extend(mesh.warnings.iter().cloned());
    let counts = (mesh.patches.len(), mesh.elements.len());
    let direct = if args.direct_light {
        direct_light(&snap, &mesh, &ElementRays::new(&mesh))
    } else {
        warnings.extend(ignored_lights(&snap));
        Vec::new()
    };
    let ff = FormFactors::new(Arc::new(mesh), args.hemicube).map_err(|e| e.to_string())?;
    let mut solver =
        ProgressiveRefinement::with_direct_light(ff, direct).map_err(|e| e.to_string())?;
    let key = scene_key(
        &snap,
        &SolveSettings {
            mesh: options,
            hemicube: args.hemicube,
            direct_light: args.direct_light,
        },
    );
    if let Some(path) = &args.load_solution {
        match solver.load_solution(path, key) {
            Ok(()) => warnings.push(format!(
                "radiosity: started from {} ({} shots, residual {:.2e})",
                path.display(),
                solver.iterations(),
                solver.residual()
            )),
            Err(e @ SolutionError::OtherScene { .. }) => {
                warnings.push(format!("radiosity: {}: {e}", path.display()))
            }
            Err(e) => return Err(format!("cannot use the solution {}: {e}", path.display())),
        }
    }
    let done = solver
        .run(args.stop(), &Cancel::new(), progress)
        .map_err(|e| e.to_string())?;
    if let Some(path) = &args.save_solution {
        solver
            .save_solution(path, key)
            .map_err(|e| format!("cannot save the solution {}: {e}", path.display()))?;
    }
    let values = solver.display_radiosity(true);
    let solved = radiosity_snapshot(snap, solver.mesh(), &values, args.exposure);
    let image = renderer.render_snapshot(&solved).image.clone();
    Ok(Solved {
        image,
        warnings,
        progress: done,
        counts,
    })
}
