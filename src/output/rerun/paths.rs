//! Entity paths and timelines of the Rerun recording (listed in the README).

/// Application id of the recordings.
pub const APPLICATION_ID: &str = "thirdbody";

/// Timeline: the step number (sequence).
pub const STEP: &str = "step";
/// Timeline: simulated time, as a duration in which 1 s stands for one time unit
/// L/√(E/ρ).
pub const SIM_TIME: &str = "sim_time";
/// Timeline: sliding distance, as a duration in which 1 s stands for 1 L (sliding
/// scenes).
pub const DISTANCE: &str = "distance";

/// Root of the 3D scene (y up, viewed along z).
pub const WORLD: &str = "world";
/// Root of the particle batches: `world/particles/<group>` for the groups of
/// [`crate::output::GroupKind`] (`bottom_layer`, `top_layer`, `lower_body`,
/// `upper_body`).
pub const PARTICLES: &str = "world/particles";
/// Particles of wear particles, drawn again in the highlight colour.
pub const WEAR_PARTICLES: &str = "world/particles/wear_particles";
/// The two TBL bounds, as lines across the particle view.
pub const TBL_BOUNDS: &str = "world/tbl/bounds";
/// The TBL band, a shaded box behind the particles.
pub const TBL_BAND: &str = "world/tbl/band";
/// Outline of the (periodic) box, current height.
pub const DOMAIN: &str = "world/domain";

/// Root of the velocity profile view (2D: v/v0 across, y/H up).
pub const VELOCITY_PROFILE: &str = "profiles/velocity";
/// Root of the density profile view (2D: ρ/ρ0 across, y/H up).
pub const DENSITY_PROFILE: &str = "profiles/density";

/// h_TBL/H, raw (`/raw`) and moving average (`/average`).
pub const H_TBL: &str = "series/h_tbl";
/// ρ_TBL/ρ0 (frames with a successful fit).
pub const RHO_TBL: &str = "series/rho_tbl";
/// Tangential stress p_T \[E\] on the top (`/top`) and bottom (`/bottom`) bodies.
pub const P_T: &str = "series/p_t";
/// Normal stress p_N \[E\] measured on the top body (`/measured`) and imposed
/// (`/imposed`).
pub const P_N: &str = "series/p_n";
/// Kinetic energy of the free particles [E·L³].
pub const KINETIC_ENERGY: &str = "series/kinetic_energy";
/// Number of wear particles.
pub const WEAR_COUNT: &str = "series/wear_particles";
/// Regime changes (text log).
pub const REGIME: &str = "events/regime";

/// Path of a particle group.
pub fn particle_group(name: &str) -> String {
    format!("{PARTICLES}/{name}")
}
