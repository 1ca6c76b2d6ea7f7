//! One junction test of a junction sweep: what it measured, where the junction was, its
//! size and its cost.

use crate::measure::JunctionResult;

/// One junction test of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct JunctionRun {
    /// What the test measured.
    pub result: JunctionResult,
    /// x of the junction's centre [× L_x].
    pub position: f64,
    /// Particles in the test [-].
    pub particles: usize,
    /// Wall time \[s\].
    pub wall: f64,
}
