//! Range checks of the calibration parts, `[junction]` and `[strain]`.

use super::error::Checker;
use super::{ConfigError, JunctionConfig, SceneConfig, StrainConfig};

const INF: f64 = f64::INFINITY;

impl SceneConfig {
    /// Checks `[junction]`; `periodic_ok` checks a periodic length against the
    /// interaction range.
    pub(super) fn validate_junction(
        &self,
        c: &Checker,
        j: &JunctionConfig,
        periodic_ok: &dyn Fn(&str, f64) -> Result<(), ConfigError>,
    ) -> Result<(), ConfigError> {
        let d0 = self.particles.diameter;
        c.range("junction.length", j.length, 0.0, INF, false, false, "L")?;
        c.range("junction.height", j.height, 0.0, INF, false, false, "L")?;
        c.range(
            "junction.thickness",
            j.thickness,
            0.0,
            INF,
            false,
            false,
            "L",
        )?;
        periodic_ok("junction.length", j.length)?;
        periodic_ok("junction.thickness", j.thickness)?;
        // The packing is generated periodic in y too.
        periodic_ok("junction.height", j.height)?;
        c.range(
            "junction.rigid_layer",
            j.rigid_layer,
            0.0,
            INF,
            false,
            false,
            "× d0",
        )?;
        // Each body (H − d)/2 keeps at least two free layers above its rigid layer.
        let largest = (j.height - 2.0 * (j.rigid_layer + 2.0) * d0).min(0.5 * j.length);
        c.range(
            "junction.size",
            j.size,
            0.0,
            largest.max(0.0),
            false,
            true,
            "L (up to L_x/2 and to H − 2 (rigid_layer + 2) d0)",
        )?;
        c.range(
            "junction.velocity",
            j.velocity,
            0.0,
            1.0,
            false,
            true,
            "√(E/ρ)",
        )?;
        c.range("junction.travel", j.travel, 0.0, INF, false, false, "× d")?;
        c.range(
            "junction.check_every",
            j.check_every,
            0.0,
            j.travel,
            false,
            true,
            "× d (up to junction.travel)",
        )?;
        c.range(
            "junction.wear_fraction",
            j.wear_fraction,
            0.0,
            1.0,
            false,
            true,
            "× d",
        )
    }

    /// Checks `[strain]`.
    pub(super) fn validate_strain(c: &Checker, s: &StrainConfig) -> Result<(), ConfigError> {
        c.range("strain.rate", s.rate, 0.0, 1.0, false, true, "√(E/ρ)/L")?;
        c.range("strain.max_strain", s.max_strain, 0.0, 1.0, false, true, "")?;
        if let Some(t) = s.relaxation_time {
            c.range(
                "strain.relaxation_time",
                t,
                0.0,
                INF,
                false,
                false,
                "L/√(E/ρ)",
            )?;
        }
        if let Some(f) = s.fit_strain {
            c.range(
                "strain.fit_strain",
                f,
                0.0,
                s.max_strain,
                false,
                true,
                "(up to strain.max_strain)",
            )?;
        }
        c.at_least("strain.control_steps", s.control_steps, 1)
    }
}
