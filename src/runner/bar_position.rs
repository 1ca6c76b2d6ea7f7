//! The progress bar of a run, moved on every 64 steps.

use super::{Flow, Observer, Runner, Trigger};
use indicatif::ProgressBar;

/// Steps between two updates of the bar.
pub const PROGRESS_STEPS: u64 = 64;

/// Sets the bar's position to the step.
pub struct BarPosition {
    /// The bar (hidden when quiet).
    pub bar: ProgressBar,
}

impl Observer for BarPosition {
    fn trigger(&self) -> Trigger {
        Trigger::Periodic(PROGRESS_STEPS)
    }

    fn act(&mut self, runner: &Runner<'_>) -> anyhow::Result<Flow> {
        self.bar.set_position(runner.sim.step);
        Ok(Flow::Continue)
    }
}
