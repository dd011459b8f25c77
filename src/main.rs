//! The `j3d` command: open the viewer (the default), render lecture examples and scene files
//! to PNG or JPEG files, list them, and benchmark the renderer on the standard workloads.

use clap::builder::{PathBufValueParser, TypedValueParser};
use clap::{Parser, Subcommand};
use j3d::render::{MAX_CANVAS_EDGE, MAX_CANVAS_PIXELS};
use j3d_output::PictureFile;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "j3d",
    version,
    about = "Java 3D for Rust: view the lecture examples, render them, list them, benchmark the renderer"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    budget: BudgetArgs,
}

/// The resource budget (docs/limits.md): what a scene may ask for before it is refused with
/// a message. Each flag raises or lowers one limit of `j3d_core::Budget::DEFAULT`.
#[derive(clap::Args)]
struct BudgetArgs {
    /// The most vertices one geometry may have [default: 4194304].
    #[arg(long, global = true, value_name = "N", value_parser = parse_limit, allow_hyphen_values = true)]
    max_geometry_vertices: Option<u64>,
    /// The most texels (width × height) one texture or background image may have
    /// [default: 67108864].
    #[arg(long, global = true, value_name = "N", value_parser = parse_limit, allow_hyphen_values = true)]
    max_texture_texels: Option<u64>,
    /// The most vertices all geometry alive may hold together [default: 33554432].
    #[arg(long, global = true, value_name = "N", value_parser = parse_limit, allow_hyphen_values = true)]
    max_live_vertices: Option<u64>,
    /// The most vertices one frame may draw, over every shape [default: 16777216].
    #[arg(long, global = true, value_name = "N", value_parser = parse_limit, allow_hyphen_values = true)]
    max_frame_vertices: Option<u64>,
    /// The most node instances one frame may make [default: 524288].
    #[arg(long, global = true, value_name = "N", value_parser = parse_limit, allow_hyphen_values = true)]
    max_frame_instances: Option<u64>,
}

impl BudgetArgs {
    /// The default budget with the limits these flags give.
    fn budget(&self) -> j3d::core::Budget {
        let d = j3d::core::Budget::DEFAULT;
        j3d::core::Budget {
            geometry_vertices: self.max_geometry_vertices.unwrap_or(d.geometry_vertices),
            texture_texels: self.max_texture_texels.unwrap_or(d.texture_texels),
            live_vertices: self.max_live_vertices.unwrap_or(d.live_vertices),
            frame_vertices: self.max_frame_vertices.unwrap_or(d.frame_vertices),
            frame_instances: self.max_frame_instances.unwrap_or(d.frame_instances),
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Open the viewer (the default): every lecture example live in a window.
    View {
        /// The example to show first (id or Java class name).
        scene: Option<String>,
        /// Save a screenshot of the window to this file (.png, .jpg or .jpeg) once the
        /// picture shows, then close.
        #[arg(long, value_parser = PathBufValueParser::new().try_map(PictureFile::new))]
        screenshot: Option<PictureFile>,
        /// Probe this canvas pixel X,Y (from the top left) once the picture shows.
        #[arg(long, value_parser = parse_pixel)]
        probe: Option<[u32; 2]>,
        /// The tool the right-hand panel shows first: probe, scene, plots or radiosity (which
        /// also draws the radiosity solution, solving to residual 10⁻³ from the start).
        #[arg(long, default_value = "probe")]
        tool: j3d_viewer::app::Tool,
        /// Play for this many seconds, print the frames per second shown, then close.
        #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
        measure_fps: Option<f64>,
        /// The window's inner size WxH in points.
        #[arg(long, value_parser = parse_size)]
        window: Option<(u32, u32)>,
        /// Split the canvas, the right half with this shading: scene, flat, gouraud, phong or
        /// raytraced.
        #[arg(long)]
        split: Option<j3d_viewer::app::Shading>,
        /// What the canvas shows: picture, normals, depth, albedo or shade-count (the
        /// G-buffer's channels need --deferred).
        #[arg(long, default_value = "picture")]
        view: j3d_viewer::gbuffer_view::FrameView,
        /// Deferred shading: for the right half when split (compared with forward on the
        /// left), otherwise for the whole canvas.
        #[arg(long)]
        deferred: bool,
        /// Show the shadow map of the scene's first light that casts shadows, and its frustum.
        #[arg(long)]
        shadow_map: bool,
    },
    /// Render a lecture example to a PNG or JPEG file.
    Render {
        /// The example's id (its Java class name in snake_case) or Java class name, or a
        /// scene file (`.ron`).
        scene: String,
        /// The output file: .png, or .jpg / .jpeg (the format follows the extension). An
        /// existing file is replaced only once the new picture is complete.
        #[arg(short, long, value_parser = PathBufValueParser::new().try_map(PictureFile::new))]
        output: PictureFile,
        /// Canvas size WxH (Java 3D's horizontal field of view is kept for any aspect); the
        /// example's own window size by default.
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
        /// Animation time in milliseconds since the example's alphas started.
        #[arg(long, default_value_t = 0.0)]
        time: f64,
        /// Shadows on any scene: every directional, spot and point light casts shadows
        /// (the default ShadowAttributes where a light has none of its own).
        #[arg(long)]
        shadows: bool,
        /// Draw every lit shape flat, Gouraud or per-pixel Phong shaded (the viewer's
        /// override) instead of as its ColoringAttributes say.
        #[arg(long, value_enum)]
        shading: Option<Shading>,
        /// Deferred shading (docs/deferred.md): the opaque shapes go into a G-buffer and
        /// every lit shape is shaded per pixel (Phong, whatever --shading says) once per
        /// visible pixel; BLENDED shapes are drawn forward afterwards. Rasterizer only.
        #[arg(long)]
        deferred: bool,
        /// Which renderer draws the picture: the rasterizer (Java 3D's picture), the
        /// recursive ray tracer (docs/ray-tracing.md) or radiosity (docs/radiosity.md).
        #[arg(long, value_enum, default_value_t = RendererChoice::Raster)]
        renderer: RendererChoice,
        /// Ray tracing: the deepest level of the ray tree, 1..=64 (1: primary rays only)
        /// [default: 5].
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=64))]
        depth: Option<u32>,
        /// Ray tracing: N×N stratified samples per pixel, N in 1..=64 [default: 1].
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=64))]
        samples: Option<u32>,
        #[command(flatten)]
        radiosity: j3d::render_radiosity::RadiosityArgs,
    },
    /// List the lecture examples.
    List,
    /// Benchmark a standard workload (see shared/perf/RESULTS.md); prints RESULT and FRAMES lines.
    Bench(j3d::bench::BenchArgs),
}

/// The shade models `--shading` chooses from.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum Shading {
    /// One colour per triangle (its last vertex's).
    Flat,
    /// Colours lit at the vertices, interpolated.
    Gouraud,
    /// The illumination equation at every pixel.
    Phong,
}

impl From<Shading> for j3d::core::ShadeModel {
    fn from(s: Shading) -> Self {
        match s {
            Shading::Flat => j3d::core::ShadeModel::Flat,
            Shading::Gouraud => j3d::core::ShadeModel::Gouraud,
            Shading::Phong => j3d::core::ShadeModel::Phong,
        }
    }
}

/// Which renderer `j3d render` uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum RendererChoice {
    /// The rasterizer (the default): Java 3D's picture.
    Raster,
    /// Recursive (Whitted) ray tracing: shadows, reflection, refraction.
    Raytrace,
    /// Radiosity by progressive refinement, drawn by the rasterizer.
    Radiosity,
}

/// `j3d render --renderer radiosity`: solves with a progress bar on stderr, then draws.
fn render_radiosity(
    universe: &j3d::utils::universe::SimpleUniverse,
    size: (u32, u32),
    time: f64,
    args: &j3d::render_radiosity::RadiosityArgs,
) -> Result<image::RgbaImage, String> {
    let bar = indicatif::ProgressBar::new(1000);
    let style = indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {msg}")
        .map_err(|e| e.to_string())?;
    bar.set_style(style.progress_chars("=> "));
    let stop = args.stop();
    let solved = j3d::render_radiosity::render(universe, size, time, args, &mut |p| {
        // The bar fills as the residual falls (logarithmically) towards --until, or as the
        // shots add up to --iterations, whichever is further.
        let by_residual = if stop.residual > 0.0 {
            p.residual.ln() / stop.residual.ln()
        } else {
            0.0
        };
        let by_shots = p.iterations as f64 / stop.max_iterations as f64;
        let done = by_residual.max(by_shots).clamp(0.0, 1.0);
        bar.set_position((done * 1000.0) as u64);
        bar.set_message(format!(
            "shot {}, residual {:.2e}",
            p.iterations, p.residual
        ));
    });
    bar.finish_and_clear();
    let solved = solved?;
    for w in &solved.warnings {
        eprintln!("warning: {w}");
    }
    eprintln!(
        "radiosity: {} patches, {} elements, {} shots, residual {:.2e}",
        solved.counts.0, solved.counts.1, solved.progress.iterations, solved.progress.residual
    );
    Ok(solved.image)
}

fn parse_pixel(s: &str) -> Result<[u32; 2], String> {
    let (x, y) = s
        .split_once(',')
        .ok_or_else(|| format!("pixel '{s}' is not X,Y"))?;
    let whole = |v: &str| {
        v.trim()
            .parse::<u32>()
            .map_err(|_| format!("'{v}' is not a whole number of pixels"))
    };
    Ok([whole(x)?, whole(y)?])
}

/// A canvas size `WxH`: each side a whole number of 1..=MAX_CANVAS_EDGE, the area at most
/// MAX_CANVAS_PIXELS (the renderer's limits); the message names the side that is wrong.
fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("size '{s}' is not WIDTHxHEIGHT"))?;
    let side = |name: &str, v: &str| {
        let v = v.trim();
        let digits = !v.is_empty() && v.bytes().all(|b| b.is_ascii_digit());
        match v.parse::<u32>() {
            Ok(n) if (1..=MAX_CANVAS_EDGE).contains(&n) => Ok(n),
            // A whole number too big for u32 is as much out of range.
            _ if digits => Err(format!(
                "the {name} {v} is out of range: each side must be 1..={MAX_CANVAS_EDGE}"
            )),
            _ => Err(format!(
                "the {name} '{v}' is not a whole number (each side must be 1..={MAX_CANVAS_EDGE})"
            )),
        }
    };
    let (w, h) = (side("width", w)?, side("height", h)?);
    if u64::from(w) * u64::from(h) > MAX_CANVAS_PIXELS {
        return Err(format!(
            "{w}x{h} is {} pixels, more than the {MAX_CANVAS_PIXELS} a canvas may have",
            u64::from(w) * u64::from(h)
        ));
    }
    // The renderer's own check, in case its limits grow rules of their own.
    j3d::render::check_size(w, h).map_err(|e| e.to_string())?;
    Ok((w, h))
}

/// A limit of the budget: a whole number of 1..=2^48 (a limit of 0 would refuse every
/// scene; more than 2^48 is no limit at all on any machine).
fn parse_limit(s: &str) -> Result<u64, String> {
    const MAX: u64 = 1 << 48;
    match s.trim().parse::<u64>() {
        Ok(n) if (1..=MAX).contains(&n) => Ok(n),
        _ if !s.trim().is_empty() && s.trim().bytes().all(|b| b.is_ascii_digit()) => Err(format!(
            "the limit {s} is out of range: it must be 1..={MAX}"
        )),
        _ => Err(format!(
            "'{s}' is not a whole number (a limit must be 1..={MAX})"
        )),
    }
}

/// A duration for `--measure-fps`: a finite number of seconds above 0.
fn parse_seconds(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(t) if t.is_finite() && t > 0.0 => Ok(t),
        _ => Err(format!("'{s}' is not a number of seconds above 0")),
    }
}

fn run(cli: Cli) -> Result<(), String> {
    // Before anything is built: the constructors check the global budget.
    j3d::core::Budget::set_global(cli.budget.budget());
    let command = cli.command.unwrap_or(Command::View {
        scene: None,
        screenshot: None,
        probe: None,
        tool: j3d_viewer::app::Tool::Probe,
        measure_fps: None,
        window: None,
        split: None,
        view: Default::default(),
        deferred: false,
        shadow_map: false,
    });
    match command {
        Command::View {
            scene,
            screenshot,
            probe,
            tool,
            measure_fps,
            window,
            split,
            view,
            deferred,
            shadow_map,
        } => j3d_viewer::run(j3d_viewer::ViewerOptions {
            lecture: scene,
            screenshot,
            probe,
            tool,
            measure_fps,
            window: window.map(|(w, h)| [w as f32, h as f32]),
            split,
            start: j3d_viewer::settings::StartViews {
                view,
                deferred,
                shadow_map,
            },
        }),
        Command::List => {
            for l in j3d::lectures::LECTURES {
                println!(
                    "{:<26} {:<24} {}{}",
                    l.id,
                    l.java_name,
                    l.title,
                    if l.animated { " (animated)" } else { "" }
                );
            }
            Ok(())
        }
        Command::Render {
            scene,
            output,
            size,
            time,
            shadows,
            shading,
            deferred,
            renderer,
            depth,
            samples,
            radiosity,
        } => {
            if !time.is_finite() || time < 0.0 {
                return Err(format!(
                    "--time {time} must be a non-negative number of milliseconds"
                ));
            }
            if renderer != RendererChoice::Radiosity && radiosity.given() {
                return Err("--until, --iterations, --patch-area, --elements, --hemicube, --exposure, --direct-light, --load-solution and --save-solution need --renderer radiosity".into());
            }
            if deferred && renderer != RendererChoice::Raster {
                return Err("--deferred is the rasterizer's (--renderer raster); the ray tracer and radiosity shade each visible point once anyway".into());
            }
            let (universe, window) = if scene.ends_with(".ron") {
                let s =
                    j3d::scene::load(std::path::Path::new(&scene)).map_err(|e| e.to_string())?;
                (s.universe, s.window)
            } else {
                let lecture = j3d::lectures::find(&scene).ok_or_else(|| {
                    format!("no lecture example named '{scene}' (try `j3d list`)")
                })?;
                let u = (lecture.build)()
                    .map_err(|e| format!("building {}: {e}", lecture.java_name))?;
                (u, lecture.window)
            };
            let size = size.unwrap_or(window);
            if renderer == RendererChoice::Raytrace {
                let d = j3d::raytrace::RayTraceOptions::default();
                let options = j3d::raytrace::RayTraceOptions {
                    depth: depth.unwrap_or(d.depth),
                    samples: samples.unwrap_or(d.samples),
                    ..d
                };
                let frame = j3d::ray_tracing::trace_with_progress(&universe, size, time, options)?;
                for w in &frame.warnings {
                    eprintln!("warning: {w}");
                }
                if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
                    eprintln!("{}", j3d::ray_tracing::summary(&frame.stats));
                }
                let rgb = image::DynamicImage::ImageRgba8(frame.image).to_rgb8();
                return output
                    .write(&image::DynamicImage::ImageRgb8(rgb))
                    .map_err(|e| e.to_string());
            }
            if renderer == RendererChoice::Radiosity {
                let image = render_radiosity(&universe, size, time, &radiosity)?;
                let rgb = image::DynamicImage::ImageRgba8(image).to_rgb8();
                return output
                    .write(&image::DynamicImage::ImageRgb8(rgb))
                    .map_err(|e| e.to_string());
            }
            let mut renderer = j3d::render::Renderer::new(j3d::render::RenderOptions {
                shadows,
                shade_override: shading.map(Into::into),
                deferred,
                ..Default::default()
            });
            let frame = renderer
                .render(
                    universe.get_locale(),
                    universe.get_viewer().get_view(),
                    size.0,
                    size.1,
                    time,
                )
                .map_err(|e| e.to_string())?;
            // What went wrong without stopping the frame (a behaviour that could not write
            // its target, a graph cut at the depth limit, a Link cycle) is said, not lost.
            for w in &frame.warnings {
                eprintln!("warning: {w}");
            }
            let rgb = image::DynamicImage::ImageRgba8(frame.image.clone()).to_rgb8();
            output
                .write(&image::DynamicImage::ImageRgb8(rgb))
                .map_err(|e| e.to_string())
        }
        Command::Bench(args) => j3d::bench::run(&args),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // --help and --version print as clap formats them.
        Err(e) if !e.use_stderr() => {
            print!("{e}");
            return ExitCode::SUCCESS;
        }
        // Mistakes get one line, like every other error of the command.
        Err(e) => {
            let text = e.to_string();
            let first = text
                .lines()
                .next()
                .unwrap_or("invalid arguments")
                .trim_start_matches("error: ");
            eprintln!("j3d: {first} (see `j3d --help`)");
            return ExitCode::from(2);
        }
    };
    // A ray-tracing flag without the ray tracer is a mistake on the command line too.
    if let Some(Command::Render {
        renderer: RendererChoice::Raster,
        depth,
        samples,
        ..
    }) = &cli.command
        && (depth.is_some() || samples.is_some())
    {
        eprintln!("j3d: --depth and --samples need --renderer raytrace (see `j3d --help`)");
        return ExitCode::from(2);
    }
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("j3d: {e}");
            ExitCode::FAILURE
        }
    }
}
