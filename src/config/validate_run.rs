//! Range checks of how long a scene runs (`[run]`) and what it writes (`[output]`).

use super::error::{Bounds, Checker};
use super::{ConfigError, SceneConfig};

/// The unit of times.
const TIME: &str = "L/√(E/ρ)";

impl SceneConfig {
    /// Checks `[run]`: at most one of its lengths, each positive, a distance only when
    /// sliding.
    pub(super) fn validate_run(&self, c: &Checker) -> Result<(), ConfigError> {
        let r = &self.run;
        let given = [r.distance.is_some(), r.steps.is_some(), r.time.is_some()];
        if given.iter().filter(|&&g| g).count() > 1 {
            return Err(c.conflict("give at most one of run.distance, run.steps, run.time"));
        }
        if let Some(d) = r.distance {
            c.range("run.distance", d, Bounds::POSITIVE, "L")?;
            if self.sliding.is_none() {
                return Err(c.conflict("run.distance needs a [sliding] scene"));
            }
        }
        c.range_opt("run.time", r.time, Bounds::POSITIVE, TIME)?;
        c.at_least_opt("run.steps", r.steps, 1)
    }

    /// Checks `[output]`.
    pub(super) fn validate_output(&self, c: &Checker) -> Result<(), ConfigError> {
        let o = &self.output;
        c.range("output.frame_time", o.frame_time, Bounds::POSITIVE, TIME)?;
        c.at_least_opt("output.frame_steps", o.frame_steps, 1)?;
        c.range_opt("output.dump_time", o.dump_time, Bounds::POSITIVE, TIME)?;
        c.at_least_opt("output.dump_steps", o.dump_steps, 1)?;
        c.at_least("output.max_points", o.max_points, 1)?;
        c.range(
            "output.color_bands",
            o.color_bands as f64,
            Bounds::closed(0.0, 256.0),
            "(0 = continuous)",
        )
    }
}
