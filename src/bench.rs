//! `j3d bench`: the standard workloads of shared/perf/RESULTS.md (W1 lecture, W1p lecture
//! per pixel, W2 dense, W3 fill, W3r fill depth-rejected, W4 blend, W5 many lights per
//! pixel), built through the toolkit's own scene graph
//! and drawn through the full pipeline (snapshot included) every frame. The output lines
//! are the ones `shared/perf/run_all.sh` reads from glbench:
//!
//! ```text
//! RESULT workload=W1 frames=N median_ms=.. min_ms=.. max_ms=.. tris=N frags=N width=W height=H
//! FRAMES ms ms ...
//! ```

use clap::Args;
use clap::builder::{PathBufValueParser, RangedU64ValueParser, TypedValueParser};
use j3d_core::*;
use j3d_output::PictureFile;
use j3d_render::{RenderOptions, Renderer};
use j3d_utils::universe::SimpleUniverse;
use std::f32::consts::{PI, TAU};
use std::time::Instant;

/// The most frames a run may time or warm up with (`-n`, `-m`, `-u`): a million frame
/// times are 8 MB, and more would not finish anyway.
pub const MAX_FRAMES: usize = 1_000_000;

/// The flags of glbench.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Workload: W1, W1p, W2, W3, W3r, W4 or W5; or the ray-casting R1, R2, R3 (`-n`
    /// repetitions).
    #[arg(short = 'w', default_value = "W1")]
    pub workload: String,
    /// Most frames to time (1 to 1000000).
    #[arg(short = 'n', default_value_t = 200, value_parser = frames(1))]
    pub max_frames: usize,
    /// Fewest frames to time (0 to 1000000; -n still caps the run, as in glbench).
    #[arg(short = 'm', default_value_t = 5, value_parser = frames(0))]
    pub min_frames: usize,
    /// Time budget in seconds, finite and not negative (stop after it once the minimum is
    /// reached).
    #[arg(short = 't', default_value_t = 2.0, value_parser = parse_budget, allow_negative_numbers = true)]
    pub seconds: f64,
    /// Untimed warm-up frames (0 to 1000000).
    #[arg(short = 'u', default_value_t = 3, value_parser = frames(0))]
    pub warmup: usize,
    /// The workload's first directional light casts shadows with a SIZE² map (our
    /// extension; a power of two, 16 to 8192; default: no shadows).
    #[arg(long, value_name = "SIZE", value_parser = parse_shadow_map)]
    pub shadow_map: Option<u32>,
    /// Keep a shadow map from frame to frame while its light and casters do not change
    /// (`RenderOptions::reuse_shadow_maps`; the workloads are static, so every timed frame
    /// reuses it).
    #[arg(long)]
    pub reuse_shadow_maps: bool,
    /// Draw every lit shape per pixel (forward Phong, `RenderOptions::shade_override`).
    #[arg(long)]
    pub phong: bool,
    /// Deferred shading (per-pixel Phong once per visible pixel, `RenderOptions::deferred`).
    #[arg(long)]
    pub deferred: bool,
    /// Write the last frame to this file (.png, .jpg or .jpeg).
    #[arg(short = 'o', value_parser = PathBufValueParser::new().try_map(PictureFile::new))]
    pub output: Option<PictureFile>,
}

/// A frame count of `least..=MAX_FRAMES`, read as clap reads a ranged number (its message
/// says the range).
fn frames(least: usize) -> RangedU64ValueParser<usize> {
    RangedU64ValueParser::new().range(least as u64..=MAX_FRAMES as u64)
}

/// The `--shadow-map` size: a power of two that ShadowAttributes accepts, checked before
/// anything is built.
fn parse_shadow_map(s: &str) -> std::result::Result<u32, String> {
    let size = s
        .trim()
        .parse::<u32>()
        .map_err(|_| format!("'{s}' is not a map size (a power of two, 16 to 8192)"))?;
    check_map_size(size).map_err(|e| e.to_string())?;
    Ok(size)
}

/// The `-t` budget: a finite number of seconds, 0 or more.
fn parse_budget(s: &str) -> std::result::Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(t) if t.is_finite() && t >= 0.0 => Ok(t),
        _ => Err(format!(
            "'{s}' is not a finite number of seconds, 0 or more"
        )),
    }
}

/// A mesh of the workloads: indexed triangles with normals.
struct Mesh {
    positions: Vec<Point3f>,
    normals: Vec<Vector3f>,
    indices: Vec<i32>,
}

impl Mesh {
    /// The UV sphere of RESULTS.md: (T+1)·(S+1) vertices, 2·S·(T−1) triangles.
    fn uv_sphere(r: f32, slices: usize, stacks: usize) -> Mesh {
        let mut m = Mesh {
            positions: Vec::new(),
            normals: Vec::new(),
            indices: Vec::new(),
        };
        for i in 0..=stacks {
            let th = PI * i as f32 / stacks as f32;
            for j in 0..=slices {
                let ph = TAU * j as f32 / slices as f32;
                let n = Vector3f::new(th.sin() * ph.sin(), th.cos(), th.sin() * ph.cos());
                m.normals.push(n);
                m.positions.push(n * r);
            }
        }
        let id = |i: usize, j: usize| (i * (slices + 1) + j) as i32;
        for i in 0..stacks {
            for j in 0..slices {
                let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
                if i != stacks - 1 {
                    m.indices.extend([a, b, c]);
                }
                if i != 0 {
                    m.indices.extend([a, c, d]);
                }
            }
        }
        m
    }

    /// Six faces of four vertices each, flat normals, face order +x, −x, +y, −y, +z, −z.
    fn cube(h: f32) -> Mesh {
        let faces = [
            (Vector3f::X, Vector3f::new(0.0, 0.0, -1.0), Vector3f::Y),
            (Vector3f::NEG_X, Vector3f::Z, Vector3f::Y),
            (Vector3f::Y, Vector3f::X, Vector3f::new(0.0, 0.0, -1.0)),
            (Vector3f::NEG_Y, Vector3f::X, Vector3f::Z),
            (Vector3f::Z, Vector3f::X, Vector3f::Y),
            (Vector3f::NEG_Z, Vector3f::NEG_X, Vector3f::Y),
        ];
        let mut m = Mesh {
            positions: Vec::new(),
            normals: Vec::new(),
            indices: Vec::new(),
        };
        for (k, (n, u, w)) in faces.iter().enumerate() {
            for (s, t) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                m.positions.push((*n + *u * s + *w * t) * h);
                m.normals.push(*n);
            }
            let b = 4 * k as i32;
            m.indices.extend([b, b + 1, b + 2, b, b + 2, b + 3]);
        }
        m
    }

    /// A quad in the z = 0 plane facing +z.
    fn quad(qx: f32, qy: f32) -> Mesh {
        Mesh {
            positions: vec![
                Point3f::new(-qx, -qy, 0.0),
                Point3f::new(qx, -qy, 0.0),
                Point3f::new(qx, qy, 0.0),
                Point3f::new(-qx, qy, 0.0),
            ],
            normals: vec![Vector3f::Z; 4],
            indices: vec![0, 1, 2, 0, 2, 3],
        }
    }

    fn geometry(&self) -> Result<GeometryArray> {
        let g = IndexedTriangleArray::new(
            self.positions.len() as i32,
            GeometryArray::COORDINATES
                | GeometryArray::NORMALS
                | GeometryArray::USE_COORD_INDEX_ONLY,
            self.indices.len() as i32,
        )?;
        g.set_coordinates(0, &self.positions)?;
        g.set_normals(0, &self.normals)?;
        g.set_coordinate_indices(0, &self.indices)?;
        Ok(g)
    }
}

/// One object: mesh, material colour (ambient = diffuse), specular grey level, shininess,
/// translation and rotations (degrees), alpha.
struct Object {
    geometry: GeometryArray,
    color: Color3f,
    specular: f32,
    shininess: f32,
    at: Vector3f,
    rot_y: f32,
    rot_x: f32,
    alpha: f32,
}

struct Workload {
    width: u32,
    height: u32,
    objects: Vec<Object>,
    ambient: Color3f,
    lights: Vec<Light>,
    /// Lit per pixel (W1p, W5: RESULTS.md's GLSL programs) instead of per vertex.
    per_pixel: bool,
}

fn point(color: Color3f, at: Point3f, atten: Point3f) -> Result<Light> {
    Ok(PointLight::with_position(color, at, atten)?.into())
}

fn directional(color: Color3f, dir: Vector3f) -> Result<Light> {
    Ok(DirectionalLight::with_direction(color, dir)?.into())
}

fn workload(name: &str) -> std::result::Result<Workload, String> {
    let e = |e: J3dError| e.to_string();
    let obj =
        |g: &GeometryArray, color: Color3f, specular: f32, shininess: f32, at: Vector3f| Object {
            geometry: g.clone(),
            color,
            specular,
            shininess,
            at,
            rot_y: 0.0,
            rot_x: 0.0,
            alpha: 1.0,
        };
    Ok(match name {
        "W1" | "W1p" => {
            let s = Mesh::uv_sphere(0.28, 15, 16).geometry().map_err(e)?;
            let b = Mesh::cube(0.25).geometry().map_err(e)?;
            let centres = [
                (1.10, 0.00),
                (0.55, 0.52),
                (-0.55, 0.52),
                (-1.10, 0.00),
                (-0.55, -0.52),
                (0.55, -0.52),
            ];
            let colors = [
                (0.9, 0.2, 0.2),
                (0.9, 0.6, 0.1),
                (0.9, 0.9, 0.2),
                (0.2, 0.8, 0.3),
                (0.2, 0.7, 0.9),
                (0.3, 0.3, 0.9),
            ];
            let mut objects: Vec<Object> = centres
                .iter()
                .zip(colors)
                .map(|(&(x, y), (r, g, bl))| {
                    obj(
                        &s,
                        Color3f::new(r, g, bl),
                        0.7,
                        40.0,
                        Vector3f::new(x, y, 0.0),
                    )
                })
                .collect();
            let mut bx = obj(&b, Color3f::new(0.55, 0.55, 0.6), 0.3, 10.0, Vector3f::ZERO);
            bx.rot_y = 35.0;
            bx.rot_x = 25.0;
            objects.push(bx);
            let spot = SpotLight::with_cone(
                Color3f::new(0.9, 0.9, 0.7),
                Point3f::new(1.2, 1.2, 1.6),
                Point3f::new(1.0, 0.0, 0.0),
                Vector3f::new(-1.2, -1.2, -1.6),
                20f32.to_radians(),
                8.0,
            )
            .map_err(e)?;
            Workload {
                width: 1280,
                height: 720,
                objects,
                ambient: Color3f::splat(0.2),
                lights: vec![
                    directional(Color3f::splat(0.7), Vector3f::new(-0.5, -0.5, -1.0)).map_err(e)?,
                    point(
                        Color3f::new(0.6, 0.5, 0.4),
                        Point3f::new(-1.6, 1.0, 1.2),
                        Point3f::new(1.0, 0.0, 0.2),
                    )
                    .map_err(e)?,
                    spot.into(),
                ],
                per_pixel: name == "W1p",
            }
        }
        "W2" => {
            let s = Mesh::uv_sphere(0.20, 125, 126).geometry().map_err(e)?;
            let mut objects = Vec::new();
            for row in 0..4 {
                for col in 0..8 {
                    let (c, r) = (col as f32, row as f32);
                    let color = Color3f::new(0.3 + 0.09 * c, 0.3 + 0.18 * r, 0.85 - 0.07 * c);
                    objects.push(obj(
                        &s,
                        color,
                        0.5,
                        30.0,
                        Vector3f::new(-1.47 + 0.42 * c, 0.66 - 0.44 * r, 0.0),
                    ));
                }
            }
            Workload {
                width: 1280,
                height: 720,
                objects,
                ambient: Color3f::splat(0.1),
                lights: vec![
                    directional(Color3f::splat(0.6), Vector3f::new(-0.3, -0.4, -1.0)).map_err(e)?,
                    point(
                        Color3f::new(0.8, 0.5, 0.3),
                        Point3f::new(-1.2, 0.8, 1.0),
                        Point3f::new(1.0, 0.0, 0.5),
                    )
                    .map_err(e)?,
                    point(
                        Color3f::new(0.3, 0.5, 0.8),
                        Point3f::new(1.2, -0.8, 1.0),
                        Point3f::new(1.0, 0.0, 0.5),
                    )
                    .map_err(e)?,
                ],
                per_pixel: false,
            }
        }
        "W3" | "W3r" | "W5" => {
            let q = Mesh::quad(5.0, 3.0).geometry().map_err(e)?;
            // W5 "many lights": W3's quads, with a highlight, under 16 point lights.
            let many = name == "W5";
            let (specular, shininess) = if many { (0.5, 30.0) } else { (0.0, 1.0) };
            let mut objects: Vec<Object> = (0..64)
                .map(|k| {
                    let h = TAU * k as f32 / 64.0;
                    let color = Color3f::new(
                        0.5 + 0.4 * h.cos(),
                        0.5 + 0.4 * (h - TAU / 3.0).cos(),
                        0.5 + 0.4 * (h + TAU / 3.0).cos(),
                    );
                    obj(
                        &q,
                        color,
                        specular,
                        shininess,
                        Vector3f::new(0.0, 0.0, -0.05 * k as f32),
                    )
                })
                .collect();
            if name != "W3r" {
                objects.reverse();
            }
            let lights = if many {
                // Light i = 4·a + b: a = 0..3 along x (outer), b = 0..3 along y (inner).
                (0..16)
                    .map(|i| {
                        let (a, b) = ((i / 4) as f32, (i % 4) as f32);
                        point(
                            Color3f::splat(0.2),
                            Point3f::new(-1.5 + a, -0.75 + 0.5 * b, 0.5),
                            Point3f::new(1.0, 0.0, 1.0),
                        )
                    })
                    .collect::<Result<Vec<_>>>()
                    .map_err(e)?
            } else {
                vec![
                    directional(Color3f::splat(0.5), Vector3f::new(0.0, 0.0, -1.0)).map_err(e)?,
                    point(
                        Color3f::splat(0.5),
                        Point3f::new(0.0, 0.0, 1.0),
                        Point3f::new(1.0, 0.0, 0.0),
                    )
                    .map_err(e)?,
                ]
            };
            Workload {
                width: 1920,
                height: 1080,
                objects,
                ambient: Color3f::splat(0.2),
                lights,
                per_pixel: many,
            }
        }
        "W4" => {
            let s = Mesh::uv_sphere(0.35, 32, 32).geometry().map_err(e)?;
            let objects = (0..32)
                .map(|i| {
                    let fi = i as f32;
                    let a = 2.399_963_2 * fi;
                    let rho = ((fi + 0.5) / 32.0).sqrt();
                    let f = (0.618_034 * fi).fract();
                    let h = TAU * fi / 32.0;
                    let color = Color3f::new(
                        0.5 + 0.45 * h.cos(),
                        0.5 + 0.45 * (h - TAU / 3.0).cos(),
                        0.5 + 0.45 * (h + TAU / 3.0).cos(),
                    );
                    let mut o = obj(
                        &s,
                        color,
                        0.4,
                        24.0,
                        Vector3f::new(1.3 * rho * a.cos(), 0.75 * rho * a.sin(), -0.6 + 1.2 * f),
                    );
                    o.alpha = 0.5;
                    o
                })
                .collect();
            Workload {
                width: 1280,
                height: 720,
                objects,
                ambient: Color3f::splat(0.2),
                lights: vec![
                    directional(Color3f::splat(0.8), Vector3f::new(-0.4, -0.6, -1.0)).map_err(e)?,
                ],
                per_pixel: false,
            }
        }
        other => {
            return Err(format!(
                "unknown workload '{other}' (W1, W1p, W2, W3, W3r, W4 or W5)"
            ));
        }
    })
}

/// Builds the workload as a Java 3D universe: the camera of RESULTS.md (eye at z = 2.414,
/// 45° vertical field of view, clip planes 0.1 and 10 in virtual units), one Shape3D per
/// object under its TransformGroup, the lights with unbounded influence.
fn universe(w: &Workload, shadow_map: Option<u32>) -> Result<SimpleUniverse> {
    let u = SimpleUniverse::new()?;
    let view = u.get_viewer().get_view();
    let aspect = w.width as f64 / w.height as f64;
    view.set_field_of_view(2.0 * ((22.5f64).to_radians().tan() * aspect).atan())?;
    view.set_front_clip_policy(View::VIRTUAL_EYE)?;
    view.set_back_clip_policy(View::VIRTUAL_EYE)?;
    view.set_front_clip_distance(0.1)?;
    view.set_back_clip_distance(10.0)?;
    view.set_transparency_sorting_policy(View::TRANSPARENCY_SORT_GEOMETRY)?;
    u.get_viewing_platform()
        .get_view_platform_transform()
        .set_transform(&Transform3D::translation(glam::DVec3::new(0.0, 0.0, 2.414)))?;
    let bounds = Bounds::from(BoundingSphere::max());
    let root = BranchGroup::new();
    let bg = Background::with_color(Color3f::new(0.10, 0.10, 0.20))?;
    bg.set_application_bounds(bounds.clone())?;
    root.add_child(&bg)?;
    let amb = AmbientLight::with_color(w.ambient)?;
    amb.set_influencing_bounds(bounds.clone())?;
    root.add_child(&amb)?;
    for l in &w.lights {
        l.set_influencing_bounds(bounds.clone())?;
        root.add_child(l)?;
    }
    if let Some(size) = shadow_map {
        let shadow = ShadowAttributes::new();
        shadow.set_map_size(size)?;
        let first = w
            .lights
            .iter()
            .find(|l| l.class_name() == "DirectionalLight");
        if let Some(l) = first {
            l.set_shadow(Some(&shadow))?;
        }
    }
    for o in &w.objects {
        let ap = Appearance::new();
        ap.set_material(Material::with_colors(
            o.color,
            Color3f::ZERO,
            o.color,
            Color3f::splat(o.specular),
            o.shininess,
        )?)?;
        if o.alpha < 1.0 {
            ap.set_transparency_attributes(TransparencyAttributes::with_mode(
                TransparencyAttributes::BLENDED,
                1.0 - o.alpha,
            )?)?;
        }
        let mut t = Transform3D::translation(o.at);
        let mut ry = Transform3D::new();
        ry.rot_y((o.rot_y as f64).to_radians());
        let mut rx = Transform3D::new();
        rx.rot_x((o.rot_x as f64).to_radians());
        t.mul(&ry);
        t.mul(&rx);
        let tg = TransformGroup::with_transform(&t)?;
        tg.add_child(&Shape3D::new(Some(o.geometry.clone()), Some(ap)))?;
        root.add_child(&tg)?;
    }
    u.add_branch_graph(&root)?;
    Ok(u)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// A workload built as a Java 3D universe, ready to draw.
pub struct BenchScene {
    /// The scene.
    pub universe: SimpleUniverse,
    /// The canvas size (width, height).
    pub size: (u32, u32),
    /// Whether the workload is defined lit per pixel (W1p, W5).
    pub per_pixel: bool,
}

impl BenchScene {
    /// The render options of the workload: per-pixel Phong for W1p and W5 or when `phong`
    /// asks for it, deferred shading when `deferred` does.
    pub fn options(&self, phong: bool, deferred: bool) -> RenderOptions {
        RenderOptions {
            shade_override: (phong || self.per_pixel).then_some(ShadeModel::Phong),
            deferred,
            ..RenderOptions::default()
        }
    }
}

/// Workload `name` (W1, W1p, W2, W3, W3r, W4 or W5), its first directional light casting
/// shadows with a `shadow_map`² map if given.
pub fn workload_universe(
    name: &str,
    shadow_map: Option<u32>,
) -> std::result::Result<BenchScene, String> {
    let w = workload(name)?;
    let universe = universe(&w, shadow_map).map_err(|e| e.to_string())?;
    Ok(BenchScene {
        universe,
        size: (w.width, w.height),
        per_pixel: w.per_pixel,
    })
}

/// Runs the benchmark and prints its two lines.
pub fn run(args: &BenchArgs) -> std::result::Result<(), String> {
    if args.workload.starts_with('R') {
        return crate::raycast::run(&args.workload, args.max_frames.min(MAX_FRAMES));
    }
    let scene = workload_universe(&args.workload, args.shadow_map)?;
    let u = &scene.universe;
    let (width, height) = scene.size;
    let (locale, view) = (u.get_locale(), u.get_viewer().get_view());
    let mut r = Renderer::new(RenderOptions {
        reuse_shadow_maps: args.reuse_shadow_maps,
        ..scene.options(args.phong, args.deferred)
    });
    let frame = |r: &mut Renderer| {
        r.render(locale, view, width, height, 0.0)
            .map(|f| f.stats)
            .map_err(|e| e.to_string())
    };
    for _ in 0..args.warmup {
        frame(&mut r)?;
    }
    // At most MAX_FRAMES times (8 MB), even for arguments that did not come through clap.
    let mut times = Vec::with_capacity(args.max_frames.min(MAX_FRAMES));
    let start = Instant::now();
    while times.len() < args.max_frames.max(1) {
        let t0 = Instant::now();
        frame(&mut r)?;
        times.push(t0.elapsed().as_secs_f64() * 1e3);
        if times.len() >= args.min_frames && start.elapsed().as_secs_f64() >= args.seconds {
            break;
        }
    }
    let stats = frame(&mut r)?;
    if let Some(out) = &args.output {
        let img = r
            .render(locale, view, width, height, 0.0)
            .map_err(|e| e.to_string())?
            .image
            .clone();
        let rgb = image::DynamicImage::ImageRgba8(img).to_rgb8();
        out.write(&image::DynamicImage::ImageRgb8(rgb))
            .map_err(|e| e.to_string())?;
    }
    let frames: Vec<String> = times.iter().map(|t| format!("{t:.4}")).collect();
    let (min, max) = times
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &t| (a.min(t), b.max(t)));
    let med = median(&mut times.clone());
    let result = format!(
        "RESULT workload={} frames={} median_ms={med:.4} min_ms={min:.4} max_ms={max:.4} tris={} frags={} width={} height={} threads={} shaded={}",
        args.workload,
        times.len(),
        stats.triangles_submitted,
        stats.fragments,
        width,
        height,
        rayon::current_num_threads(),
        stats.fragments_shaded
    );
    print_lines(&[&result, &format!("FRAMES {}", frames.join(" "))])
}

/// Prints the result lines; a reader that stopped reading (`j3d bench | head -1`) is not an
/// error, any other failure to write is.
fn print_lines(lines: &[&str]) -> std::result::Result<(), String> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match lines.iter().try_for_each(|l| writeln!(out, "{l}")) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(format!("writing the results: {e}"))
        }
        _ => Ok(()),
    }
}
