//! What the viewer shows: a lecture example, or a scene file that is read again whenever it
//! changes on disk.

use j3d_lectures::Lecture;
use j3d_utils::universe::SimpleUniverse;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::SystemTime;

/// A lecture example or a scene file.
#[derive(Clone, Debug)]
pub enum Source {
    /// A ported lecture example.
    Lecture(&'static Lecture),
    /// A scene file; `version` counts the times it was seen to change.
    File {
        /// The file.
        path: Arc<Path>,
        /// How often it changed since the viewer opened it.
        version: u64,
    },
}

impl PartialEq for Source {
    fn eq(&self, other: &Source) -> bool {
        match (self, other) {
            (Source::Lecture(a), Source::Lecture(b)) => a.id == b.id,
            (
                Source::File { path, version },
                Source::File {
                    path: p2,
                    version: v2,
                },
            ) => path == p2 && version == v2,
            _ => false,
        }
    }
}

impl Source {
    /// A lecture example by id or Java name, or a scene file (a name ending in `.ron`).
    pub fn find(name: &str) -> Result<Source, String> {
        if name.ends_with(".ron") {
            let path = PathBuf::from(name);
            if !path.is_file() {
                return Err(format!("no scene file {name}"));
            }
            return Ok(Source::File {
                path: path.into(),
                version: 0,
            });
        }
        j3d_lectures::find(name)
            .map(Source::Lecture)
            .ok_or_else(|| format!("no lecture example named '{name}' (try `j3d list`)"))
    }

    /// A short name: the lecture id or the file name (used in PNG file names).
    pub fn id(&self) -> String {
        match self {
            Source::Lecture(l) => l.id.to_string(),
            Source::File { path, .. } => path
                .file_stem()
                .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned()),
        }
    }

    /// The Java class name, or the file's path.
    pub fn name(&self) -> String {
        match self {
            Source::Lecture(l) => l.java_name.to_string(),
            Source::File { path, .. } => path.display().to_string(),
        }
    }

    /// The lecture, if it is one.
    pub fn lecture(&self) -> Option<&'static Lecture> {
        match self {
            Source::Lecture(l) => Some(l),
            Source::File { .. } => None,
        }
    }

    /// Whether the time matters (a scene file may hold interpolators, so it always does).
    pub fn animated(&self) -> bool {
        self.lecture().is_none_or(|l| l.animated)
    }

    /// Builds the universe.
    pub fn build(&self) -> Result<(SimpleUniverse, String), String> {
        match self {
            Source::Lecture(l) => (l.build)()
                .map(|u| (u, l.title.to_string()))
                .map_err(|e| format!("building {}: {e}", l.java_name)),
            Source::File { path, .. } => j3d_scene::load(path)
                .map(|s| (s.universe, s.title))
                .map_err(|e| e.to_string()),
        }
    }

    /// When the file last changed (`None` for a lecture, or a file that cannot be read).
    pub fn modified(&self) -> Option<SystemTime> {
        match self {
            Source::Lecture(_) => None,
            Source::File { path, .. } => std::fs::metadata(path).and_then(|m| m.modified()).ok(),
        }
    }
}
