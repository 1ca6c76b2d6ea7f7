//! What `bench` and `bench --scaling` both report: the scene timed and each stage's
//! time per step.

use crate::sim::StepTimers;
use std::time::Duration;

/// The scene timed: its name and size.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchScene {
    /// The scene file (or embedded scene), or `DIR at step N` for `--from`.
    pub source: String,
    /// The scene's `name`.
    pub name: String,
    /// Particles.
    pub particles: usize,
}

/// Time per step of each stage of the step \[ms\].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageTimes {
    /// The neighbour list: sorting and building \[ms\].
    pub neighbours: f64,
    /// Sorting the particles into cells \[ms\].
    pub sort: f64,
    /// Building the list \[ms\].
    pub list: f64,
    /// The pair forces \[ms\].
    pub forces: f64,
    /// The integration \[ms\].
    pub integration: f64,
}

impl StageTimes {
    /// The timers' totals over `steps` steps, per step \[ms\].
    pub fn per_step(t: &StepTimers, steps: u64) -> Self {
        let per = |d: Duration| d.as_secs_f64() / steps.max(1) as f64 * 1e3;
        StageTimes {
            neighbours: per(t.neighbours),
            sort: per(t.neighbour_sort),
            list: per(t.list_build()),
            forces: per(t.forces),
            integration: per(t.integration),
        }
    }
}
