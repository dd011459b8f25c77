//! The viewer's radiosity solver, on a thread of its own so that the window stays
//! responsive: the render worker offers it the scene ([`RadiositySolver::offer`]), the
//! interface steps, plays, pauses and resets it ([`Command`]), and it publishes where it is
//! ([`SolverState`]) for both to read, waking the interface each time.
//!
//! A scene whose geometry, materials or solver settings changed (another example, an edit
//! in the inspector, a scene file read again) has another [`scene_key()`]: the solver drops
//! what it was doing between two shots and starts again on the new scene. Navigation does
//! not change the key: the solution does not depend on the view.
//!
//! A scene file's solution is kept beside it (`room.ron` → `room.radiosity`,
//! [`j3d_radiosity::solution_file`]): written when play converges, read when the scene is
//! shown again, so that solving is not repeated. A side file of another scene or other
//! settings is not used (the status says so) and is written over once solved again.

use glam::Vec3;
use j3d_radiosity::{
    Cancel, ElementRays, FormFactors, Gathered, PatchMesh, ProgressiveRefinement, SolveSettings,
    scene_key,
};
use j3d_render::Snapshot;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, Sender, TryRecvError, channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The residual Play stops at unless told otherwise.
pub const DEFAULT_UNTIL: f64 = 1e-3;

/// How often a playing solver publishes its state (and the picture follows it).
const PUBLISH_EVERY: Duration = Duration::from_millis(60);

/// What the interface and the render worker ask of the solver.
pub enum Command {
    /// Solve this scene from the start (its [`scene_key()`] is `key`).
    Scene {
        /// The fingerprint of the scene and settings.
        key: u64,
        /// The scene.
        snap: Box<Snapshot>,
        /// How to mesh and solve it.
        settings: SolveSettings,
        /// Where its solution is kept, if anywhere.
        side_file: Option<PathBuf>,
    },
    /// One shot, then pause.
    Step,
    /// Shoot until the residual is at most this, or [`Command::Pause`].
    Play(f64),
    /// Stop shooting.
    Pause,
    /// Back to B = E (the form factors computed so far are kept).
    Reset,
    /// Explain this element's radiosity ([`SolverState::gathered`]); `None` forgets it.
    Probe(Option<usize>),
}

/// What the solver is doing.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// No scene offered yet.
    NoScene,
    /// Meshing a scene just offered.
    Meshing,
    /// Waiting for a step or play.
    Paused,
    /// Shooting.
    Playing,
    /// The residual asked for is reached, or nothing is left to shoot.
    Converged,
    /// The scene cannot be solved (no emitter, too many patches): why.
    Failed(String),
}

/// The solver's state, as it last published it.
#[derive(Clone, Debug)]
pub struct SolverState {
    /// Counts the publications: a new version asks for a new picture.
    pub version: u64,
    /// The key of the scene being solved.
    pub key: Option<u64>,
    /// What it is doing.
    pub status: Status,
    /// The mesh, once the scene is meshed.
    pub mesh: Option<Arc<PatchMesh>>,
    /// The elements in a BVH, to find the element under a pixel.
    pub rays: Option<Arc<ElementRays>>,
    /// The radiosity B of each element so far.
    pub radiosity: Arc<[Vec3]>,
    /// The ambient term of the unshot radiosity ([`ProgressiveRefinement::ambient`]).
    pub ambient: Vec3,
    /// Shots so far.
    pub iterations: usize,
    /// The unshot power over the emitted power.
    pub residual: f64,
    /// The patch shot last.
    pub shooter: Option<usize>,
    /// (shots, residual) after every shot, from (0, 1).
    pub history: Arc<[[f64; 2]]>,
    /// The last shooter's hemicube: the element each cell sees, face by face
    /// ([`j3d_radiosity::ItemBuffer::faces`]).
    pub hemicube: Option<Arc<j3d_radiosity::HemicubeFaces>>,
    /// The hemicube's resolution.
    pub resolution: u32,
    /// The probed element's radiosity, term by term.
    pub gathered: Option<Gathered>,
    /// What meshing changed (reflectances clamped, triangles skipped).
    pub warnings: Vec<String>,
    /// How many scenes have been started (a scene change starts one).
    pub scenes: usize,
    /// What happened to the side file (read, written, not used and why).
    pub note: Option<String>,
}

impl Default for SolverState {
    fn default() -> Self {
        SolverState {
            version: 0,
            key: None,
            status: Status::NoScene,
            mesh: None,
            rays: None,
            radiosity: Arc::new([]),
            ambient: Vec3::ZERO,
            iterations: 0,
            residual: 1.0,
            shooter: None,
            history: Arc::new([]),
            hemicube: None,
            resolution: 0,
            gathered: None,
            warnings: Vec::new(),
            scenes: 0,
            note: None,
        }
    }
}

/// A handle on the solver thread (cheap to clone; the thread ends with the last handle).
#[derive(Clone)]
pub struct RadiositySolver {
    commands: Sender<Command>,
    state: Arc<Mutex<SolverState>>,
    /// The key last offered, so that a scene is sent once.
    offered: Arc<Mutex<Option<u64>>>,
}

impl std::fmt::Debug for RadiositySolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RadiositySolver").finish_non_exhaustive()
    }
}

impl RadiositySolver {
    /// Starts the solver thread; `wake` is called after every publication.
    pub fn spawn(wake: impl Fn() + Send + 'static) -> RadiositySolver {
        let (commands, rx) = channel();
        let state = Arc::new(Mutex::new(SolverState::default()));
        let shared = state.clone();
        std::thread::Builder::new()
            .name("j3d-radiosity".into())
            .spawn(move || SolverThread::new(shared, Box::new(wake)).run(rx))
            .expect("the radiosity thread starts");
        RadiositySolver {
            commands,
            state,
            offered: Arc::default(),
        }
    }

    /// Sends a command (ignored once the thread is gone).
    pub fn send(&self, command: Command) {
        let _ = self.commands.send(command);
    }

    /// The state last published.
    pub fn state(&self) -> SolverState {
        self.state.lock().expect("not poisoned").clone()
    }

    /// The version last published.
    pub fn version(&self) -> u64 {
        self.state.lock().expect("not poisoned").version
    }

    /// Offers the scene of `snap` with `settings`, its solution kept in `side_file`: when
    /// its key differs from the one offered last, the solver starts again on it. Returns
    /// the key.
    pub fn offer(
        &self,
        snap: &Snapshot,
        settings: SolveSettings,
        side_file: Option<PathBuf>,
    ) -> u64 {
        let key = scene_key(snap, &settings);
        let mut offered = self.offered.lock().expect("not poisoned");
        if *offered != Some(key) {
            *offered = Some(key);
            self.send(Command::Scene {
                key,
                snap: Box::new(copy(snap)),
                settings,
                side_file,
            });
        }
        key
    }
}

/// A copy of what radiosity reads from a snapshot (its shapes, lights and camera).
pub fn copy(snap: &Snapshot) -> Snapshot {
    Snapshot {
        camera: snap.camera,
        clear_color: snap.clear_color,
        background_image: snap.background_image.clone(),
        shapes: snap.shapes.clone(),
        lights: snap.lights.clone(),
        warnings: Vec::new(),
        over_budget: None,
    }
}

/// One scene being solved.
struct Session {
    key: u64,
    solver: ProgressiveRefinement,
    rays: Arc<ElementRays>,
    history: Vec<[f64; 2]>,
    warnings: Vec<String>,
    side_file: Option<PathBuf>,
    note: Option<String>,
    /// Shots made since the solution was read or written.
    unsaved: bool,
}

/// The solver thread's own state.
struct SolverThread {
    shared: Arc<Mutex<SolverState>>,
    wake: Box<dyn Fn() + Send>,
    session: Option<Session>,
    status: Status,
    /// The residual play stops at, while playing.
    playing: Option<f64>,
    /// The residual play stopped at last (converged once reached).
    until: f64,
    probe: Option<usize>,
    scenes: usize,
    version: u64,
}

impl SolverThread {
    fn new(shared: Arc<Mutex<SolverState>>, wake: Box<dyn Fn() + Send>) -> SolverThread {
        SolverThread {
            shared,
            wake,
            session: None,
            status: Status::NoScene,
            playing: None,
            until: DEFAULT_UNTIL,
            probe: None,
            scenes: 0,
            version: 0,
        }
    }

    /// Takes commands (without waiting while playing) and shoots, until every handle is
    /// dropped.
    fn run(mut self, rx: Receiver<Command>) {
        let mut published = Instant::now();
        loop {
            // Play waits for a scene to shoot in.
            let command = if self.playing.is_some() && self.session.is_some() {
                match rx.try_recv() {
                    Ok(c) => Some(c),
                    Err(TryRecvError::Empty) => None,
                    Err(TryRecvError::Disconnected) => return,
                }
            } else {
                match rx.recv() {
                    Ok(c) => Some(c),
                    Err(_) => return,
                }
            };
            if let Some(command) = command {
                self.handle(command);
                published = Instant::now();
                continue;
            }
            let Some(until) = self.playing else { continue };
            if !self.shoot(until) {
                self.playing = None;
                self.save();
                self.publish(true);
            } else if published.elapsed() >= PUBLISH_EVERY {
                self.publish(true);
                published = Instant::now();
            }
        }
    }

    /// One shot unless the residual is at most `until` or nothing is left; whether it shot.
    fn shoot(&mut self, until: f64) -> bool {
        let Some(s) = &mut self.session else {
            return false;
        };
        if s.solver.residual() <= until || s.solver.shoot().is_none() {
            return false;
        }
        s.history
            .push([s.solver.iterations() as f64, s.solver.residual()]);
        s.unsaved = true;
        true
    }

    fn handle(&mut self, command: Command) {
        match command {
            Command::Scene {
                key,
                snap,
                settings,
                side_file,
            } => {
                self.scenes += 1;
                self.session = None;
                self.status = Status::Meshing;
                self.publish(false);
                match start(key, &snap, settings, side_file) {
                    Ok(s) => {
                        self.session = Some(s);
                        self.status = Status::Paused;
                    }
                    Err(e) => {
                        self.status = Status::Failed(e);
                        self.playing = None;
                    }
                }
                self.publish(true);
            }
            Command::Step => {
                self.playing = None;
                self.shoot(0.0);
                self.publish(true);
            }
            Command::Play(until) => {
                self.playing = Some(until);
                self.until = until;
                self.publish(false);
            }
            Command::Pause => {
                self.playing = None;
                self.publish(true);
            }
            Command::Reset => {
                if let Some(s) = &mut self.session {
                    s.solver.reset();
                    s.history = vec![[0.0, 1.0]];
                }
                self.playing = None;
                self.publish(true);
            }
            Command::Probe(element) => {
                self.probe = element;
                self.publish(false);
            }
        }
    }

    /// Publishes the state (with the last shooter's hemicube when `hemicube`) and wakes the
    /// interface.
    fn publish(&mut self, hemicube: bool) {
        self.version += 1;
        let mut state = SolverState {
            version: self.version,
            scenes: self.scenes,
            ..SolverState::default()
        };
        if let Some(s) = &mut self.session {
            let solver = &mut s.solver;
            let reached = solver.next_shooter().is_none()
                || (self.playing.is_none() && solver.residual() <= self.until);
            self.status = if reached {
                Status::Converged
            } else if self.playing.is_some() {
                Status::Playing
            } else {
                Status::Paused
            };
            state.key = Some(s.key);
            state.mesh = Some(solver.mesh().clone());
            state.rays = Some(s.rays.clone());
            state.radiosity = solver.element_radiosity().into();
            state.ambient = solver.ambient();
            state.iterations = solver.iterations();
            state.residual = solver.residual();
            state.shooter = solver.progress().shooter;
            state.history = s.history.as_slice().into();
            state.resolution = solver.form_factors().resolution();
            if hemicube && let Some(i) = state.shooter {
                state.hemicube = Some(Arc::new(solver.form_factors().hemicube_faces(i)));
            } else {
                state.hemicube = self
                    .shared
                    .lock()
                    .expect("not poisoned")
                    .hemicube
                    .clone()
                    .filter(|_| state.shooter.is_some());
            }
            state.gathered = self
                .probe
                .and_then(|e| solver.gathered(e, &Cancel::new()).ok().flatten());
            state.warnings = s.warnings.clone();
            state.note = s.note.clone();
        }
        state.status = self.status.clone();
        *self.shared.lock().expect("not poisoned") = state;
        (self.wake)();
    }
}

impl SolverThread {
    /// Writes the solution to the side file, if there is one and shots were made since it
    /// was read or written, and notes how that went.
    fn save(&mut self) {
        let Some(s) = &mut self.session else {
            return;
        };
        let Some(path) = s.side_file.as_ref().filter(|_| s.unsaved) else {
            return;
        };
        s.unsaved = false;
        s.note = Some(match s.solver.save_solution(path, s.key) {
            Ok(()) => format!("solution saved to {}", path.display()),
            Err(e) => format!("cannot save the solution to {}: {e}", path.display()),
        });
    }
}

/// Meshes `snap` and sets up the solver, starting from the side file's solution when it is
/// this scene's: the error message when it cannot be solved.
fn start(
    key: u64,
    snap: &Snapshot,
    settings: SolveSettings,
    side_file: Option<PathBuf>,
) -> Result<Session, String> {
    let mesh = PatchMesh::new(snap, settings.mesh).map_err(|e| e.to_string())?;
    let mut warnings = mesh.warnings.clone();
    let rays = Arc::new(ElementRays::new(&mesh));
    let direct = if settings.direct_light {
        j3d_radiosity::direct_light(snap, &mesh, &rays)
    } else {
        warnings.extend(j3d_radiosity::ignored_lights(snap));
        Vec::new()
    };
    let ff = FormFactors::new(Arc::new(mesh), settings.hemicube).map_err(|e| e.to_string())?;
    let mut solver =
        ProgressiveRefinement::with_direct_light(ff, direct).map_err(|e| e.to_string())?;
    let mut history = vec![[0.0, 1.0]];
    let note = side_file.as_ref().filter(|p| p.exists()).map(|path| {
        match solver.load_solution(path, key) {
            Ok(()) => {
                history.push([solver.iterations() as f64, solver.residual()]);
                format!("solution read from {}", path.display())
            }
            Err(e) => format!("{} not used: {e}", path.display()),
        }
    });
    Ok(Session {
        key,
        solver,
        rays,
        history,
        warnings,
        side_file,
        note,
        unsaved: false,
    })
}
