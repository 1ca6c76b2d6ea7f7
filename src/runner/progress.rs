//! What a run or a study says while it works, and where it goes: the library calls a
//! [`Progress`], the caller decides what to show. The command line prints notes and
//! warnings to standard error and partial results to standard output, with indicatif
//! bars (`app::terminal_progress`); a script passes [`Silent`] or its own collector
//! ([`Collected`]). The library never prints: what a study finds comes back in its
//! result type, what a run writes is in its folder.

use indicatif::ProgressBar;

/// The channel a run or a study reports through while it works. Every method has a
/// default that shows nothing, so a caller implements only what it wants to see. It may
/// be called from any thread.
pub trait Progress: Send + Sync {
    /// A line on what the run or study is doing (the scene and its size, a packing
    /// reached, a regime change, a file written).
    fn note(&self, _line: &str) {}
    /// Something the user should know although the work goes on (a packing short of its
    /// tolerance, a particle lost through a rigid layer, a variant left out, a member
    /// skipped).
    fn warning(&self, _line: &str) {}
    /// A result line that arrives before the study ends (one junction's outcome), part
    /// of what the study finds: the command line prints it to standard output.
    fn partial(&self, _line: &str) {}
    /// A bar over `len` units named `unit` (steps, frames); hidden by default.
    fn bar(&self, _len: u64, _unit: &str) -> ProgressBar {
        ProgressBar::hidden()
    }
    /// A spinner for work of unknown length (a packing's generation); hidden by default.
    fn spinner(&self) -> ProgressBar {
        ProgressBar::hidden()
    }
}

/// Shows nothing: for scripts and tests that read only the result.
#[derive(Debug, Clone, Copy, Default)]
pub struct Silent;

impl Progress for Silent {}

/// Keeps every line, in order, each tagged with its kind: for tests and callers that
/// show the study's narration their own way.
#[derive(Debug, Default)]
pub struct Collected {
    lines: std::sync::Mutex<Vec<(LineKind, String)>>,
}

/// What a collected line was.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineKind {
    /// [`Progress::note`].
    Note,
    /// [`Progress::warning`].
    Warning,
    /// [`Progress::partial`].
    Partial,
}

impl Collected {
    /// The lines so far, in the order the study said them.
    pub fn lines(&self) -> Vec<(LineKind, String)> {
        self.lines.lock().map(|l| l.clone()).unwrap_or_default()
    }

    fn push(&self, kind: LineKind, line: &str) {
        if let Ok(mut l) = self.lines.lock() {
            l.push((kind, line.to_string()));
        }
    }
}

impl Progress for Collected {
    fn note(&self, line: &str) {
        self.push(LineKind::Note, line);
    }
    fn warning(&self, line: &str) {
        self.push(LineKind::Warning, line);
    }
    fn partial(&self, line: &str) {
        self.push(LineKind::Partial, line);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collected_keeps_lines_in_order_with_their_kind() {
        let c = Collected::default();
        c.note("a");
        c.warning("b");
        c.partial("c");
        assert_eq!(
            c.lines(),
            vec![
                (LineKind::Note, "a".to_string()),
                (LineKind::Warning, "b".to_string()),
                (LineKind::Partial, "c".to_string())
            ]
        );
        assert!(Silent.bar(10, "steps").is_hidden());
    }
}
