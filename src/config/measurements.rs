//! `[measurements]`: the TBL, density, wear-particle and regime measurements of sliding
//! scenes (SPEC §6), computed every frame. Every field documents its unit and default;
//! the wear rule's thresholds also say why their defaults are what they are
//! (docs/wear-rule.md).

use serde::{Deserialize, Serialize};

/// How wear particles are found (`measurements.wear_rule`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum WearRule {
    /// Rigid clusters that move with neither body, found from the particles'
    /// displacements over a short window, plus the detached clusters (SPEC §6).
    #[default]
    Motion,
    /// Connected components of the interaction graph that touch neither body (the
    /// earlier rule; blind to debris pressed between the bodies).
    Connectivity,
}

impl WearRule {
    /// The name used in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            WearRule::Motion => "motion",
            WearRule::Connectivity => "connectivity",
        }
    }
}

/// `[measurements]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeasurementsConfig {
    /// Bins over the current height H [-]. Default 400.
    pub bins: usize,
    /// Frames the velocity profile is averaged over [-]. Default 10.
    pub velocity_window: usize,
    /// Lower TBL threshold v_th/v0, scanning up from the bottom [-]. Default 0.1.
    pub lower_threshold: f64,
    /// Upper TBL threshold v'_th/v0, scanning down from the top [-]. Default 0.9.
    pub upper_threshold: f64,
    /// Frames of the moving average of h_TBL/H [-]. Default 10.
    pub thickness_window: usize,
    /// Regime `large-particles` when a wear particle's equivalent diameter exceeds this
    /// fraction of H [-]. Default 0.3.
    pub large_particle_fraction: f64,
    /// Below this ρ_TBL/ρ0 there is a gap between the bodies [-]. Default 0.9.
    pub gap_density: f64,
    /// Particles a detached cluster needs to count as a wear particle [-]. Default 2.
    pub min_wear_particles: u32,
    /// How wear particles are found: `"motion"` (default) or `"connectivity"`.
    pub wear_rule: WearRule,
    /// Window of the motion rule, in sliding distance of the top body \[L\]: each frame
    /// compares the particles' positions with those this much sliding earlier. Default
    /// 0.02 (2 d0; 0.2 time units at v0 = 0.1): the sliding displacement s over it is
    /// many times the bodies' thermal vibration (~1e-4 L measured) and a rolling
    /// aggregate 5 d0 across turns by ~0.4 rad, while the bodies barely change. A
    /// window longer than the frame interval is cut to the frame interval; with v0 = 0
    /// it is the frame interval.
    pub wear_window: f64,
    /// Largest residual of a rigidly moving particle: rms misfit of the rigid motion
    /// fitted to it and its interacting neighbours over the window, over s [-]. Default
    /// 0.05. Measured in the 0.3 L regime scenes (docs/wear-rule.md): the bodies'
    /// vibration misfits by 0.007 s (median), 0.03 s at the 90th percentile next to the
    /// band; a granular band by 0.1–0.3 s. An affine shear across a band h thick
    /// misfits by ≈ 0.4 d0/h whatever the window, so 0.05 also calls flowing a uniform
    /// shear across fewer than 8 d0.
    pub wear_residual: f64,
    /// Largest difference between the displacement of a neighbour and the one a
    /// particle's fitted motion predicts for it, over s, for the two to move as one
    /// [-]. Default 0.05: inside a rigid region the mismatch is of the order of the
    /// residuals (≤ 0.03 s measured); neighbours slipping by more than 5% of the
    /// sliding are not one body.
    pub wear_agreement: f64,
    /// Largest angle between the fitted rotations of two neighbours for the two to move
    /// as one \[rad\]. Default 0.05: inside a body or an aggregate the patch rotations
    /// scatter by ±0.015 rad over the default window, while an aggregate of the full
    /// 2022 law rolling between the bodies turns by 0.1–0.4 rad (measured in the 0.3 L
    /// mixed and large-particles scenes with ν = 0.2). Without it a few rolling
    /// contacts whose translations happen to agree join the aggregate to both bodies.
    pub wear_rotation_agreement: f64,
    /// A rigid cluster moves with a body when its centroid displacement is within this
    /// fraction of s of the body's (0 for the bottom, the top body's for the top) and
    /// its rotation moves its radius of gyration by less than that [-]. Default 0.2:
    /// the bodies' bulk rings elastically, its free particles moving by 0.9–1.1 times
    /// the top layer's displacement in steady sliding (measured); a particle rolling
    /// between the bodies moves its centre by ≈ s/2.
    pub wear_body_tolerance: f64,
    /// Particles a rigid cluster's core needs: linked particles whose own neighbourhood
    /// moves rigidly, its rim of surface particles coming on top [-]. Default 30: the
    /// rigid-looking clumps of the start-up and of a dense band have cores of 9–27
    /// particles in the 0.3 L regime scenes (measured), while a disc 5 d0 across has a
    /// core of ~40 and the paper's smallest wear particles (~d* = 10 d0) one of ~200.
    pub wear_rigid_min_particles: u32,
    /// Fraction of the run's sliding distance left out of the steady-state summary as
    /// start-up transient [-]. Default 0.2.
    pub transient_fraction: f64,
    /// Write `profiles.csv` (velocity and density profiles of every frame). Default true.
    pub profiles: bool,
}

impl Default for MeasurementsConfig {
    fn default() -> Self {
        MeasurementsConfig {
            bins: 400,
            velocity_window: 10,
            lower_threshold: 0.1,
            upper_threshold: 0.9,
            thickness_window: 10,
            large_particle_fraction: 0.3,
            gap_density: 0.9,
            min_wear_particles: 2,
            wear_rule: WearRule::Motion,
            wear_window: 0.02,
            wear_residual: 0.05,
            wear_agreement: 0.05,
            wear_rotation_agreement: 0.05,
            wear_body_tolerance: 0.2,
            wear_rigid_min_particles: 30,
            transient_fraction: 0.2,
            profiles: true,
        }
    }
}
