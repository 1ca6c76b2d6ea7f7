//! Range checks of `[measurements]`, the wear rule's thresholds included.

use super::error::{Bounds, Checker};
use super::{ConfigError, SceneConfig};

impl SceneConfig {
    /// Checks `[measurements]`.
    pub(super) fn validate_measurements(&self, c: &Checker) -> Result<(), ConfigError> {
        let q = &self.measurements;
        c.at_least("measurements.bins", q.bins as u64, 8)?;
        c.at_least("measurements.velocity_window", q.velocity_window as u64, 1)?;
        c.at_least(
            "measurements.thickness_window",
            q.thickness_window as u64,
            1,
        )?;
        c.ranges(&[
            (
                "measurements.lower_threshold",
                q.lower_threshold,
                Bounds::open(0.0, q.upper_threshold),
                "(below upper_threshold)",
            ),
            (
                "measurements.upper_threshold",
                q.upper_threshold,
                Bounds::open(q.lower_threshold, 1.0),
                "(above lower_threshold)",
            ),
            (
                "measurements.large_particle_fraction",
                q.large_particle_fraction,
                Bounds::open_closed(0.0, 1.0),
                "× H",
            ),
            (
                "measurements.gap_density",
                q.gap_density,
                Bounds::open_closed(0.0, 1.0),
                "× ρ0",
            ),
        ])?;
        self.validate_wear_rule(c)?;
        c.range(
            "measurements.transient_fraction",
            q.transient_fraction,
            Bounds::closed_open(0.0, 1.0),
            "",
        )
    }

    /// Checks the thresholds of the wear rule (`measurements.wear_*`).
    fn validate_wear_rule(&self, c: &Checker) -> Result<(), ConfigError> {
        let q = &self.measurements;
        let of_sliding = "× the window's sliding displacement v0·Δt";
        c.ranges(&[
            (
                "measurements.wear_window",
                q.wear_window,
                Bounds::POSITIVE,
                "L of sliding (cut to the frame interval)",
            ),
            (
                "measurements.wear_residual",
                q.wear_residual,
                Bounds::open_closed(0.0, 1.0),
                of_sliding,
            ),
            (
                "measurements.wear_agreement",
                q.wear_agreement,
                Bounds::open_closed(0.0, 1.0),
                of_sliding,
            ),
            (
                "measurements.wear_rotation_agreement",
                q.wear_rotation_agreement,
                Bounds::open_closed(0.0, std::f64::consts::PI),
                "rad",
            ),
            (
                "measurements.wear_body_tolerance",
                q.wear_body_tolerance,
                Bounds::open_closed(0.0, 1.0),
                of_sliding,
            ),
        ])?;
        c.at_least(
            "measurements.wear_rigid_min_particles",
            q.wear_rigid_min_particles as u64,
            2,
        )
    }
}
