//! The terminal's [`Progress`]: notes on standard error unless quiet, warnings on
//! standard error always, partial results on standard output, indicatif bars and
//! spinners (hidden when quiet). While a bar is drawing, notes and warnings are printed
//! above it (`ProgressBar::println`), so they do not tear it.

use crate::runner::Progress;
use indicatif::{ProgressBar, ProgressStyle};
use std::sync::Mutex;

/// Prints what a run or a study says to the terminal.
#[derive(Debug, Default)]
pub struct TerminalProgress {
    /// No notes and no bars (warnings and results still print).
    pub quiet: bool,
    /// The last bar handed out, while it draws.
    drawing: Mutex<Option<ProgressBar>>,
}

impl TerminalProgress {
    /// The terminal, quiet or not.
    pub fn new(quiet: bool) -> Self {
        Self {
            quiet,
            drawing: Mutex::new(None),
        }
    }

    /// Prints a line on standard error, above the bar that is drawing if there is one.
    fn line(&self, line: &str) {
        let drawing = self.drawing.lock().ok();
        match drawing.as_ref().and_then(|d| d.as_ref()) {
            Some(bar) if !bar.is_hidden() && !bar.is_finished() => bar.println(line),
            _ => eprintln!("{line}"),
        }
    }

    /// Keeps `bar` as the one that draws, and hands it out.
    fn drawing(&self, bar: ProgressBar) -> ProgressBar {
        if let Ok(mut d) = self.drawing.lock() {
            *d = Some(bar.clone());
        }
        bar
    }
}

impl Progress for TerminalProgress {
    fn note(&self, line: &str) {
        if !self.quiet {
            self.line(line);
        }
    }
    fn warning(&self, line: &str) {
        self.line(line);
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
            "{{elapsed_precise}} [{{bar:30}}] {{pos}}/{{len}} {unit} · {{per_sec}} · ETA {{eta}} {{msg}}"
        );
        bar.set_style(
            ProgressStyle::with_template(&template)
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        self.drawing(bar)
    }
    fn spinner(&self) -> ProgressBar {
        if self.quiet {
            ProgressBar::hidden()
        } else {
            self.drawing(ProgressBar::new_spinner())
        }
    }
}
