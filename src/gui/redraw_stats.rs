//! How fast the panel redraws and how many frames it showed: shown in the status bar
//! and printed when the panel closes.

use std::time::{Duration, Instant};

/// Redraws remembered for the recent rate [-].
const RECENT: usize = 60;

/// Counters of the window's redraws.
#[derive(Debug, Clone)]
pub struct RedrawStats {
    started: Instant,
    /// Redraws (calls of the panel's drawing code).
    pub redraws: u64,
    /// Time spent in the panel's drawing code (layout, rasterising discs; not the
    /// GPU/driver's share) \[s\].
    pub ui_seconds: f64,
    /// Frames drawn (distinct frames put on screen).
    pub frames_drawn: u64,
    /// Frames prepared by the sink but replaced by a newer one before a redraw showed
    /// them (dropped for display).
    pub frames_replaced: u64,
    recent: std::collections::VecDeque<Instant>,
    last_sequence: u64,
}

impl Default for RedrawStats {
    fn default() -> Self {
        RedrawStats {
            started: Instant::now(),
            redraws: 0,
            ui_seconds: 0.0,
            frames_drawn: 0,
            frames_replaced: 0,
            recent: Default::default(),
            last_sequence: 0,
        }
    }
}

impl RedrawStats {
    /// Records a redraw that took `ui` and showed the frame numbered `sequence`.
    pub fn redraw(&mut self, ui: Duration, sequence: u64) {
        self.redraws += 1;
        self.ui_seconds += ui.as_secs_f64();
        if sequence > self.last_sequence {
            self.frames_drawn += 1;
            self.frames_replaced += sequence - self.last_sequence - 1;
            self.last_sequence = sequence;
        }
        self.recent.push_back(Instant::now());
        while self.recent.len() > RECENT {
            self.recent.pop_front();
        }
    }

    /// A new scene (reset): its frames are numbered from where the feed is.
    pub fn restart_numbering(&mut self, sequence: u64) {
        self.last_sequence = sequence;
    }

    /// Redraws per second over the recent redraws (0 with fewer than two).
    pub fn recent_rate(&self) -> f64 {
        match (self.recent.front(), self.recent.back()) {
            (Some(a), Some(b)) if self.recent.len() > 1 && b > a => {
                (self.recent.len() - 1) as f64 / (*b - *a).as_secs_f64()
            }
            _ => 0.0,
        }
    }

    /// Mean time in the drawing code per redraw \[s\].
    pub fn mean_ui_seconds(&self) -> f64 {
        self.ui_seconds / self.redraws.max(1) as f64
    }

    /// The line printed when the panel closes.
    pub fn summary(&self) -> String {
        let wall = self.started.elapsed().as_secs_f64();
        format!(
            "panel: {} redraws in {:.1} s ({:.1} per second; {:.1} per second over the last {}), {:.2} ms per redraw in the panel's code; {} frames drawn, {} replaced before a redraw",
            self.redraws,
            wall,
            self.redraws as f64 / wall.max(1e-9),
            self.recent_rate(),
            self.recent.len(),
            1e3 * self.mean_ui_seconds(),
            self.frames_drawn,
            self.frames_replaced
        )
    }
}
