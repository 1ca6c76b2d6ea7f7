//! The motion of every particle over a frame's window, as the rigid-cluster rule reads
//! it, and one particle's patch fit: shared by the clusters and their rims.

use super::clusters::BodyTag;
use super::rigid_motion::RigidMotion;
use glam::DVec3;

/// Marks a particle that is in no rigid cluster.
pub const NO_CLUSTER: u32 = u32::MAX;

/// The motion of every particle over the window, by id.
#[derive(Clone, Copy, Debug)]
pub struct WindowMotion<'a> {
    /// Centres at the end of the window \[L\] (wrapped in the periodic box).
    pub position: &'a [DVec3],
    /// Displacements over the window, minimum images \[L\].
    pub displacement: &'a [DVec3],
    /// Rigid body of each particle (missing entries: free).
    pub body: &'a [BodyTag],
    /// Periodic length per axis, 0 for a non-periodic axis \[L\].
    pub period: DVec3,
    /// Displacement of the bottom body over the window \[L\] (zero when it is fixed).
    pub bottom: DVec3,
    /// Displacement of the top body over the window \[L\].
    pub top: DVec3,
    /// The scale of the thresholds: the sliding displacement v0·Δt of the window \[L\].
    pub scale: f64,
    /// Duration Δt of the window [L/√(E/ρ)].
    pub duration: f64,
}

impl WindowMotion<'_> {
    /// Minimum image of a separation `d` \[L\].
    pub fn minimum_image(&self, mut d: DVec3) -> DVec3 {
        for a in 0..3 {
            let p = self.period[a];
            if p > 0.0 {
                d[a] -= p * (d[a] / p).round();
            }
        }
        d
    }

    /// Offset of particle `k` from particle `i` at the start of the window \[L\].
    pub fn start_offset(&self, i: usize, k: usize) -> DVec3 {
        let now = self.minimum_image(self.position[k] - self.position[i]);
        now - (self.displacement[k] - self.displacement[i])
    }

    /// The body of particle `i` (free when it has no entry).
    pub(super) fn tag(&self, i: usize) -> BodyTag {
        self.body.get(i).copied().unwrap_or_default()
    }
}

/// One particle's patch fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatchFit {
    /// The motion about the particle's position at the start of the window.
    pub motion: RigidMotion,
    /// Residual: rms misfit over s [-].
    pub residual: f64,
}
