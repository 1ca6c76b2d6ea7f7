//! A particle that left the system (the detection is in `lost.rs`).

use glam::DVec3;

/// A particle that left the system, as it was when detected.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LostParticle {
    /// Stable particle id.
    pub id: u32,
    /// Step at which it was detected.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Centre when detected (unwrapped) \[L\].
    pub position: DVec3,
    /// Velocity it was moving away with [√(E/ρ)].
    pub velocity: DVec3,
}
