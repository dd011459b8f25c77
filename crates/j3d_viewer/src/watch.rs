//! Watching a scene file: it is looked at twice a second, and a change on disk counts as a
//! new version of the [`Source`], which the render worker then reads again.

use crate::source::Source;
use eframe::egui;
use std::time::{Duration, Instant, SystemTime};

/// How often a scene file is looked at for changes.
const FILE_POLL: Duration = Duration::from_millis(500);

/// When the scene file was last seen to change, and when it was last looked at.
#[derive(Clone, Debug, Default)]
pub struct FileWatch {
    seen: Option<(Option<SystemTime>, Instant)>,
}

impl FileWatch {
    /// Looks at the scene file twice a second and counts a new version of `source` when it
    /// changed (a lecture example is left alone).
    pub fn poll(&mut self, ctx: &egui::Context, source: &mut Source) {
        if source.lecture().is_some() {
            return;
        }
        ctx.request_repaint_after(FILE_POLL);
        let now = Instant::now();
        if self
            .seen
            .is_some_and(|(_, last)| now.duration_since(last) < FILE_POLL)
        {
            return;
        }
        let modified = source.modified();
        if let Some((before, _)) = self.seen
            && before != modified
            && let Source::File { version, .. } = source
        {
            *version += 1;
        }
        self.seen = Some((modified, now));
    }
}
