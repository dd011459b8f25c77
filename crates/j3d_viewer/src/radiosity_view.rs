//! The radiosity picture, drawn by the render worker: the scene's lit shapes replaced by the
//! solver's elements in their vertex radiosities (Gouraud colours, lighting off, so it
//! orbits at the rasterizer's full frame rate), optionally the patch mesh as a wire
//! overlay, and the patch shot last outlined in yellow. The coloured meshes are built once
//! per published solver state and reused for every view of it.

use crate::radiosity_solver::{Command, RadiositySolver, SolverState};
use glam::{Vec3, Vec4};
use j3d_core::{PolygonAttributes, ShadeModel, TriangleMesh};
use j3d_radiosity::{PatchMesh, SolveSettings, radiosity_meshes, with_radiosity_meshes};
use j3d_render::{Renderer, ShapeSnapshot, Snapshot};
use std::collections::HashSet;
use std::sync::{Arc, Mutex};

/// The wire overlay's colour.
const WIRE: Vec3 = Vec3::new(0.05, 0.05, 0.05);
/// The shooter's outline colour.
const SHOOTER: Vec3 = Vec3::new(1.0, 0.85, 0.0);
/// How far lines are lifted off their surface, as a fraction of the scene's size, so that
/// the depth test does not hide them in the surface they lie on.
const LIFT: f32 = 2e-3;

/// What a picture in radiosity mode asks for (the part of a [`crate::worker::Job`]).
#[derive(Clone, Debug)]
pub struct RadiosityView {
    /// The solver.
    pub solver: RadiositySolver,
    /// Which halves of the canvas (left or whole, right) show radiosity.
    pub halves: [bool; 2],
    /// How the scene is meshed and solved.
    pub settings: SolveSettings,
    /// Add the ambient term of the unshot light.
    pub ambient: bool,
    /// Draw the patch mesh over the picture.
    pub wire: bool,
    /// Radiosities are multiplied by this before they are shown (then clamped to 1).
    pub exposure: f32,
    /// The solver state's version the picture shows.
    pub version: u64,
    /// Where the scene's solution is kept (beside a scene file), if anywhere.
    pub side_file: Option<std::path::PathBuf>,
    /// The coloured meshes of the last state drawn, shared by the clones of one view.
    pub cache: Arc<Mutex<Cache>>,
}

impl PartialEq for RadiosityView {
    fn eq(&self, other: &RadiosityView) -> bool {
        (self.halves, self.settings, self.ambient, self.wire)
            == (other.halves, other.settings, other.ambient, other.wire)
            && self.exposure == other.exposure
            && self.version == other.version
            && self.side_file == other.side_file
    }
}

/// The meshes built for one solver state, and the probe last sent.
#[derive(Debug, Default)]
pub struct Cache {
    /// (version, ambient, exposure) they were built for.
    built: Option<(u64, bool, f32)>,
    /// Each lit shape's elements in their radiosities.
    meshes: Vec<(usize, Arc<TriangleMesh>)>,
    /// The patch outlines, lifted off their surfaces.
    wire: Option<Arc<TriangleMesh>>,
    /// The shooter's outline.
    shooter: Option<Arc<TriangleMesh>>,
    /// The element the solver was last asked to explain.
    probed: Option<Option<usize>>,
}

/// A radiosity picture.
pub struct Drawn {
    /// The picture.
    pub image: image::RgbaImage,
    /// What meshing changed, and the light nodes radiosity does not use.
    pub warnings: Vec<String>,
}

impl RadiosityView {
    /// Draws `snap` in radiosity (offering its scene to the solver first, which starts
    /// again when the scene changed); `probe` (a pixel of this picture) asks the solver to
    /// explain the element there. `None` while the solver has no solution of this scene
    /// yet (the caller draws the ordinary picture meanwhile).
    pub fn draw(
        &self,
        snap: &Snapshot,
        renderer: &mut Renderer,
        probe: Option<[u32; 2]>,
    ) -> Option<Drawn> {
        let key = self
            .solver
            .offer(snap, self.settings, self.side_file.clone());
        let state = self.solver.state();
        if state.key != Some(key) {
            return None;
        }
        let mesh = state.mesh.clone()?;
        let mut cache = self.cache.lock().expect("not poisoned");
        let wanted = (state.version, self.ambient, self.exposure);
        if cache.built != Some(wanted) {
            let values = displayed(&state, &mesh, self.ambient);
            cache.meshes = radiosity_meshes(&mesh, &values, self.exposure);
            let lift = LIFT * size(&mesh);
            let all: Vec<usize> = (0..mesh.patches.len()).collect();
            cache.wire = Some(outline(&mesh, &all, lift, WIRE));
            cache.shooter = state
                .shooter
                .map(|i| outline(&mesh, &[i], 2.0 * lift, SHOOTER));
            cache.built = Some(wanted);
        }
        let element = probe.and_then(|[x, y]| {
            let rays = state.rays.as_ref()?;
            rays.at_pixel(&snap.camera, x, y)
        });
        if cache.probed != Some(element) {
            cache.probed = Some(element);
            self.solver.send(Command::Probe(element));
        }
        let mut solved = with_radiosity_meshes(crate::radiosity_solver::copy(snap), &cache.meshes);
        let mut lines = Vec::new();
        if self.wire {
            lines.extend(cache.wire.clone().map(|m| (m, 1)));
        }
        lines.extend(cache.shooter.clone().map(|m| (m, 3)));
        for (m, width) in lines {
            let mut shape = ShapeSnapshot::unlit(
                j3d_core::Shape3D::new(None, None),
                m,
                &solved.camera,
                ShadeModel::Flat,
                PolygonAttributes::CULL_NONE,
            );
            shape.appearance.line_width = width;
            solved.shapes.push(shape);
        }
        drop(cache);
        let image = renderer.render_snapshot(&solved).image.clone();
        Some(Drawn {
            image,
            warnings: state.warnings,
        })
    }
}

/// The element radiosities to show: B, plus ρ times the ambient term when `ambient`.
fn displayed(state: &SolverState, mesh: &PatchMesh, ambient: bool) -> Vec<Vec3> {
    let a = if ambient { state.ambient } else { Vec3::ZERO };
    state
        .radiosity
        .iter()
        .zip(&mesh.elements)
        .map(|(&b, e)| b + mesh.patches[e.patch as usize].reflectance * a)
        .collect()
}

/// The length of the diagonal of the box around the mesh.
fn size(mesh: &PatchMesh) -> f32 {
    let (lo, hi) = mesh
        .patches
        .iter()
        .flat_map(|p| p.corners)
        .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    (hi - lo).length().max(1e-6)
}

/// The edges of the patches `which`, each once, lifted by `lift` along its patch's normal,
/// as lines in `colour`.
fn outline(mesh: &PatchMesh, which: &[usize], lift: f32, colour: Vec3) -> Arc<TriangleMesh> {
    let mut m = TriangleMesh::default();
    let mut seen = HashSet::new();
    for &i in which {
        let p = &mesh.patches[i];
        let up = p.normal * lift;
        for k in 0..3 {
            let (a, b) = (p.corners[k], p.corners[(k + 1) % 3]);
            let key = |v: Vec3| v.to_array().map(f32::to_bits);
            let edge = if key(a) <= key(b) {
                (key(a), key(b), key(p.normal))
            } else {
                (key(b), key(a), key(p.normal))
            };
            if !seen.insert(edge) {
                continue;
            }
            let first = m.positions.len() as u32;
            m.positions.extend([a + up, b + up]);
            m.colors.extend([Vec4::from((colour, 1.0)); 2]);
            m.lines.push([first, first + 1]);
        }
    }
    Arc::new(m)
}
