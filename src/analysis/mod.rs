//! Pure-numerics analysis of simulation frames (SPEC §6). No I/O, no
//! dependencies beyond glam's vectors (the rigid-motion fits), deterministic.
//!
//! # Files
//!
//! * [`binning`]: [`Bins`], uniform half-open bins along y (`y == hi` goes
//!   to the last bin).
//! * [`velocity_profile`]: per-bin mean x-velocity, time-averaged over a
//!   ring buffer of frames ([`WindowedProfile`]), returned as v/v0.
//! * [`velocity_fluctuation`]: per-bin rms speed about the bin's mean velocity
//!   (a granular temperature as a speed), of one frame.
//! * [`tbl_bounds`](mod@tbl_bounds): TBL boundaries and thickness from the v/v0 profile
//!   (first threshold crossing from each end, linear interpolation between
//!   neighbouring non-empty bin centres).
//! * [`density_profile`](mod@density_profile): exact sphere–slab volumes and the solid-fraction
//!   profile.
//! * [`savitzky_golay`](mod@savitzky_golay): Savitzky–Golay coefficients and smoothing (display
//!   copy of the density profile, order 3, window 7).
//! * [`gaussian_fit`]: Levenberg–Marquardt fit of ρ_b − a·exp(−(y−y0)²/2s²),
//!   giving ρ_TBL = ρ_b − a, or an explicit [`FitFailure`].
//! * [`clusters`]: connected components of the interaction graph, detached
//!   clusters and body connectivity.
//! * [`rigid_motion`]: exact least-squares rigid motion (translation and finite
//!   rotation, Horn's quaternion method) of a set of points over a window.
//! * [`rigid_clusters`](mod@rigid_clusters): regions moving as one body over the window (patch fits,
//!   links, cores), and [`rim`], their surface particles.
//! * [`wear_particles`]: wear particles by the connectivity or the motion rule, with
//!   their sizes and angular velocities.
//! * [`group_motion`]: a connected group's rigid fit, and whether it wraps around the
//!   periodic box.
//! * [`adjacency`]: the interaction graph as sorted neighbour lists.
//! * [`regime`]: shear-band / mixed / large-particles label per frame and a
//!   tracker of changes and time per regime.
//! * [`block_average`]: mean of a correlated series with its standard error from
//!   block means (the noise of a steady-state average).
//! * [`moving_average`]: exact trailing moving average and steady-state
//!   mean of scalar series (h_TBL/H over time).
//! * `linalg`, `levenberg_marquardt`, `gaussian_model`, `symmetric_eigen`,
//!   `union_find` (private): small dense solver, fixed-size LM, the dip model with its
//!   initial guess, the largest eigenpair of a 4×4 symmetric matrix, disjoint sets.
//!
//! # Conventions
//!
//! * Reduced units E = ρ = L = 1: heights and radii in L, velocities in
//!   L/T with T = L/√(E/ρ), densities in ρ (a solid fraction × ρ).
//! * Profiles are binned in **normalised height y/H** (dimensionless,
//!   [`Bins::normalised`]: 0 = bottom of the bottom layer, 1 = top of the
//!   top layer, 400 bins in the paper), so TBL bounds and thickness come
//!   out directly as fractions of H (h_TBL/H). Velocities are normalised
//!   by the imposed top velocity v0 ([`WindowedProfile::normalised`]).
//! * Empty bins are `None`, never 0; a failed fit is an `Err`, never a
//!   number.

pub mod adjacency;
pub mod aggregates;
pub mod binning;
pub mod block_average;
pub mod clusters;
pub mod density_profile;
pub mod gaussian_fit;
mod gaussian_model;
pub mod group_motion;
mod levenberg_marquardt;
mod linalg;
pub mod moving_average;
pub mod regime;
pub mod rigid_clusters;
pub mod rigid_motion;
pub mod rim;
pub mod savitzky_golay;
mod symmetric_eigen;
pub mod tbl_bounds;
#[cfg(test)]
pub(crate) mod test_rng;
mod union_find;
pub mod velocity_fluctuation;
pub mod velocity_profile;
pub mod wear_particles;
mod window_motion;

pub use adjacency::Adjacency;
pub use binning::Bins;
pub use block_average::{block_mean, BlockMean};
pub use clusters::{find_clusters, BodyTag, Cluster, ClusterReport};
pub use density_profile::{
    accumulate_solid_volume, density_profile, solid_fraction_profile, solid_volume_profile,
    sphere_slab_volume,
};
pub use gaussian_fit::{
    fit_gaussian_dip, fit_gaussian_dip_binned, FitFailure, GaussianFit, GaussianFitOptions,
};
pub use moving_average::{moving_average_series, steady_mean, MovingAverage};
pub use regime::{
    classify, ParseRegimeError, Regime, RegimeInput, RegimeThresholds, RegimeTracker,
};
pub use rigid_clusters::{
    rigid_clusters, RigidCluster, RigidClusters, RigidThresholds, WindowMotion,
};
pub use rigid_motion::{fit_rigid_motion, RigidFit, RigidMotion};
pub use savitzky_golay::{savitzky_golay, savitzky_golay_coefficients, SgError};
pub use tbl_bounds::{
    tbl_bounds, tbl_bounds_default, TblBounds, DEFAULT_LOWER_THRESHOLD, DEFAULT_UPPER_THRESHOLD,
};
pub use velocity_fluctuation::fluctuation_profile;
pub use velocity_profile::{accumulate_velocity, WindowedProfile};
pub use wear_particles::{
    connectivity_wear, in_loose_layer, motion_wear, LayerDensity, MotionRule, WearInput,
    WearParticle, WearReport,
};
