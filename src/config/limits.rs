//! `[limits]`: how large a scene may be before anything is built. A scene whose
//! estimated particle count, memory or step count exceeds them is refused with the key
//! that made it so large (`crate::scene::Footprint`).

use super::error::{Bounds, Checker};
use super::ConfigError;
use serde::{Deserialize, Serialize};

/// Most particles a simulation can hold: the neighbour list stores a partner index in
/// 27 bits (`crate::sim::IMAGE_SHIFT`) [-].
pub const PARTICLE_INDEX_LIMIT: u64 = 1 << 27;

/// `[limits]`: refusals before allocation. Every field has a default; a scene needs the
/// section only to raise or lower one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LimitsConfig {
    /// Largest particle count of a scene [-], in [1, 2^27]. Default 2^27 = 134 217 728,
    /// the neighbour list's index width.
    pub max_particles: u64,
    /// Largest estimated memory of a scene \[bytes\], e.g. `8e9`. Default: none, the
    /// machine's available memory (`MemAvailable` of /proc/meminfo, read by the
    /// command line; no memory check where it is unknown).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_memory: Option<f64>,
    /// Largest number of steps of a run [-], at least 1. Default 1e10: 5e5 L of sliding
    /// of the default scene (2e4 steps per L), a year of its 3.5e4 particles at the
    /// nominal 1e7 particle-steps/s.
    pub max_steps: u64,
}

impl Default for LimitsConfig {
    fn default() -> Self {
        LimitsConfig {
            max_particles: PARTICLE_INDEX_LIMIT,
            max_memory: None,
            max_steps: 10_000_000_000,
        }
    }
}

impl LimitsConfig {
    /// True when every field has its default (the section is then not written out).
    pub fn is_default(&self) -> bool {
        *self == LimitsConfig::default()
    }

    /// Checks every value against its accepted range.
    pub(crate) fn validate(&self, c: &Checker) -> Result<(), ConfigError> {
        if !(1..=PARTICLE_INDEX_LIMIT).contains(&self.max_particles) {
            return Err(ConfigError::Range {
                file: c.file.to_string(),
                key: "limits.max_particles".into(),
                value: self.max_particles.to_string(),
                accepted: format!(
                    "integers in [1, {PARTICLE_INDEX_LIMIT}] (2^27, the neighbour list's index width)"
                ),
            });
        }
        if let Some(m) = self.max_memory {
            c.range(
                "limits.max_memory",
                m,
                Bounds::open(0.0, f64::INFINITY),
                "bytes",
            )?;
        }
        c.at_least("limits.max_steps", self.max_steps, 1)
    }
}
