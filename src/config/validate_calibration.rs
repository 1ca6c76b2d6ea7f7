//! Range checks of the calibration parts, `[junction]` and `[strain]`.

use super::error::{Bounds, Checker};
use super::validate_reach::Reach;
use super::{ConfigError, JunctionConfig, SceneConfig, StrainConfig};

impl SceneConfig {
    /// Checks `[junction]`: its lengths, first positive then holding the interaction
    /// `reach`, then the junction and its travel.
    pub(super) fn validate_junction(
        &self,
        c: &Checker,
        j: &JunctionConfig,
        reach: &Reach,
    ) -> Result<(), ConfigError> {
        c.ranges(&[
            ("junction.length", j.length, Bounds::POSITIVE, "L"),
            ("junction.height", j.height, Bounds::POSITIVE, "L"),
            ("junction.thickness", j.thickness, Bounds::POSITIVE, "L"),
        ])?;
        reach.periodic_ok(c, "junction.length", j.length)?;
        reach.periodic_ok(c, "junction.thickness", j.thickness)?;
        // The packing is generated periodic in y too.
        reach.periodic_ok(c, "junction.height", j.height)?;
        c.range(
            "junction.rigid_layer",
            j.rigid_layer,
            Bounds::POSITIVE,
            "× d0",
        )?;
        // Each body (H − d)/2 keeps at least two free layers above its rigid layer.
        let d0 = self.particles.diameter;
        let largest = (j.height - 2.0 * (j.rigid_layer + 2.0) * d0).min(0.5 * j.length);
        c.ranges(&[(
            "junction.size",
            j.size,
            Bounds::open_closed(0.0, largest.max(0.0)),
            "L (up to L_x/2 and to H − 2 (rigid_layer + 2) d0)",
        )])?;
        Self::validate_junction_motion(c, j)
    }

    /// Checks how the `[junction]` moves: where it starts, how fast and how far, how
    /// often separation is checked, and the wear it counts.
    fn validate_junction_motion(c: &Checker, j: &JunctionConfig) -> Result<(), ConfigError> {
        c.ranges(&[
            (
                "junction.position",
                j.position,
                Bounds::closed_open(0.0, 1.0),
                "× L_x",
            ),
            (
                "junction.velocity",
                j.velocity,
                Bounds::open_closed(0.0, 1.0),
                "√(E/ρ)",
            ),
            ("junction.travel", j.travel, Bounds::POSITIVE, "× d"),
            (
                "junction.after_separation",
                j.after_separation,
                Bounds::NON_NEGATIVE,
                "× d",
            ),
            (
                "junction.check_every",
                j.check_every,
                Bounds::open_closed(0.0, j.travel),
                "× d (up to junction.travel)",
            ),
            (
                "junction.wear_fraction",
                j.wear_fraction,
                Bounds::open_closed(0.0, 1.0),
                "× d",
            ),
        ])
    }

    /// Checks `[strain]`.
    pub(super) fn validate_strain(c: &Checker, s: &StrainConfig) -> Result<(), ConfigError> {
        c.range(
            "strain.rate",
            s.rate,
            Bounds::open_closed(0.0, 1.0),
            "√(E/ρ)/L",
        )?;
        c.range(
            "strain.max_strain",
            s.max_strain,
            Bounds::open_closed(0.0, 1.0),
            "",
        )?;
        if let Some(t) = s.relaxation_time {
            c.range("strain.relaxation_time", t, Bounds::POSITIVE, "L/√(E/ρ)")?;
        }
        if let Some(f) = s.fit_strain {
            c.range(
                "strain.fit_strain",
                f,
                Bounds::open_closed(0.0, s.max_strain),
                "(up to strain.max_strain)",
            )?;
        }
        c.at_least("strain.control_steps", s.control_steps, 1)
    }
}
