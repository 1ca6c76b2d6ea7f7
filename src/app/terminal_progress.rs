//! The terminal's [`StudyProgress`]: notes on standard error unless quiet, warnings on
//! standard error always, partial results on standard output, indicatif bars and
//! spinners (hidden when quiet).

use crate::study::StudyProgress;
use indicatif::{ProgressBar, ProgressStyle};

/// Prints a study's narration to the terminal.
#[derive(Debug, Clone, Copy, Default)]
pub struct TerminalProgress {
    /// No notes and no bars (warnings and results still print).
    pub quiet: bool,
}

impl TerminalProgress {
    /// The terminal, quiet or not.
    pub fn new(quiet: bool) -> Self {
        Self { quiet }
    }
}

impl StudyProgress for TerminalProgress {
    fn note(&self, line: &str) {
        if !self.quiet {
            eprintln!("{line}");
        }
    }
    fn warning(&self, line: &str) {
        eprintln!("{line}");
    }
    fn partial(&self, line: &str) {
        println!("{line}");
    }
    fn bar(&self, len: u64, unit: &str) -> ProgressBar {
        if self.quiet {
            return ProgressBar::hidden();
        }
        let bar = ProgressBar::new(len);
        let template = format!(
            "{{elapsed_precise}} [{{bar:30}}] {{pos}}/{{len}} {unit} · ETA {{eta}} {{msg}}"
        );
        bar.set_style(
            ProgressStyle::with_template(&template)
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        bar
    }
    fn spinner(&self) -> ProgressBar {
        if self.quiet {
            ProgressBar::hidden()
        } else {
            ProgressBar::new_spinner()
        }
    }
}
