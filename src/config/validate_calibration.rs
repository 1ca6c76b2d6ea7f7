//! Range checks of the calibration parts, `[junction]` and `[strain]`.

use super::error::{Bounds, Checker};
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
        c.range("junction.length", j.length, Bounds::open(0.0, INF), "L")?;
        c.range("junction.height", j.height, Bounds::open(0.0, INF), "L")?;
        c.range(
            "junction.thickness",
            j.thickness,
            Bounds::open(0.0, INF),
            "L",
        )?;
        periodic_ok("junction.length", j.length)?;
        periodic_ok("junction.thickness", j.thickness)?;
        // The packing is generated periodic in y too.
        periodic_ok("junction.height", j.height)?;
        c.range(
            "junction.rigid_layer",
            j.rigid_layer,
            Bounds::open(0.0, INF),
            "× d0",
        )?;
        // Each body (H − d)/2 keeps at least two free layers above its rigid layer.
        let largest = (j.height - 2.0 * (j.rigid_layer + 2.0) * d0).min(0.5 * j.length);
        c.range(
            "junction.size",
            j.size,
            Bounds::open_closed(0.0, largest.max(0.0)),
            "L (up to L_x/2 and to H − 2 (rigid_layer + 2) d0)",
        )?;
        c.range(
            "junction.position",
            j.position,
            Bounds::closed_open(0.0, 1.0),
            "× L_x",
        )?;
        c.range(
            "junction.velocity",
            j.velocity,
            Bounds::open_closed(0.0, 1.0),
            "√(E/ρ)",
        )?;
        c.range("junction.travel", j.travel, Bounds::open(0.0, INF), "× d")?;
        c.range(
            "junction.after_separation",
            j.after_separation,
            Bounds::closed_open(0.0, INF),
            "× d",
        )?;
        c.range(
            "junction.check_every",
            j.check_every,
            Bounds::open_closed(0.0, j.travel),
            "× d (up to junction.travel)",
        )?;
        c.range(
            "junction.wear_fraction",
            j.wear_fraction,
            Bounds::open_closed(0.0, 1.0),
            "× d",
        )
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
            c.range(
                "strain.relaxation_time",
                t,
                Bounds::open(0.0, INF),
                "L/√(E/ρ)",
            )?;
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
