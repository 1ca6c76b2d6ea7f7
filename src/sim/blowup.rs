//! The error a run stops with when its state blows up.

use thiserror::Error;

/// The state became unphysical: non-finite values, or a particle moved more than the
/// allowed fraction of the reference diameter in a single step.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum BlowUp {
    /// A position or velocity is NaN or infinite.
    #[error(
        "the simulation blew up at step {step} (t = {time:.6}): non-finite positions or \
         velocities. The time step (dt = {dt:.3e}) is probably too large for this material: \
         lower dt_factor"
    )]
    NonFinite {
        /// Step at which it was detected.
        step: u64,
        /// Simulated time [L/√(E/ρ)].
        time: f64,
        /// Time step.
        dt: f64,
    },
    /// A particle moved too far in one step.
    #[error(
        "the simulation blew up at step {step} (t = {time:.6}): a particle moved {moved:.3} d0 \
         in one step (limit {limit:.3} d0). The time step (dt = {dt:.3e}) is probably too \
         large: lower dt_factor"
    )]
    TooFast {
        /// Step at which it was detected.
        step: u64,
        /// Simulated time.
        time: f64,
        /// Time step.
        dt: f64,
        /// Largest displacement in the step, in units of d0.
        moved: f64,
        /// The limit, in units of d0.
        limit: f64,
    },
}
