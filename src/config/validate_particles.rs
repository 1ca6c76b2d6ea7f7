//! Range checks of `[particles]`, the diameter distribution.

use super::error::{Bounds, Checker};
use super::{ConfigError, SceneConfig};

const INF: f64 = f64::INFINITY;

impl SceneConfig {
    /// Checks `[particles]`: each value, and a size window wide enough to draw from.
    pub(super) fn validate_particles(&self, c: &Checker) -> Result<(), ConfigError> {
        let p = &self.particles;
        c.ranges(&[
            ("particles.diameter", p.diameter, Bounds::POSITIVE, "L"),
            (
                "particles.size_std",
                p.size_std,
                Bounds::closed_open(0.0, 0.5),
                "× d0",
            ),
            (
                "particles.size_min",
                p.size_min,
                Bounds::open_closed(0.0, 1.0),
                "× d0",
            ),
            (
                "particles.size_max",
                p.size_max,
                Bounds::closed_open(1.0, INF),
                "× d0",
            ),
        ])?;
        if p.size_std > 0.0 && p.size_max - p.size_min < 0.1 * p.size_std {
            // Diameters are drawn by rejection outside [size_min, size_max] d0: a window
            // much narrower than the spread rejects nearly every draw (none at all when
            // it is one point), and generating the packing never ends.
            return Err(ConfigError::Range {
                file: c.file.to_string(),
                key: "particles.size_max".into(),
                value: format!("{}", p.size_max),
                accepted: format!(
                    "at least particles.size_min + 0.1 × particles.size_std = {} × d0 \
                     (give particles.size_std = 0 for equal sizes)",
                    p.size_min + 0.1 * p.size_std
                ),
            });
        }
        c.range("particles.density", p.density, Bounds::POSITIVE, "ρ")
    }
}
