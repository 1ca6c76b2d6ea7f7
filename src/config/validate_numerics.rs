//! Range checks of the numerical parameters: `[integration]` (time step, neighbour
//! list) and `[packing]` (the generation of the packings).

use super::error::{Bounds, Checker};
use super::{ConfigError, SceneConfig};

impl SceneConfig {
    /// Checks `[integration]`.
    pub(super) fn validate_integration(&self, c: &Checker) -> Result<(), ConfigError> {
        let i = &self.integration;
        c.ranges(&[
            (
                "integration.dt_factor",
                i.dt_factor,
                Bounds::open_closed(0.0, 2.0),
                "",
            ),
            (
                "integration.skin",
                i.skin,
                Bounds::open_closed(0.0, 5.0),
                "× d0",
            ),
            (
                "integration.max_step_displacement",
                i.max_step_displacement,
                Bounds::open_closed(0.0, 1.0),
                "× d0",
            ),
        ])
    }

    /// Checks `[packing]`.
    pub(super) fn validate_packing(&self, c: &Checker) -> Result<(), ConfigError> {
        let k = &self.packing;
        c.ranges(&[
            (
                "packing.fraction",
                k.fraction,
                Bounds::open_closed(0.0, 0.74),
                "",
            ),
            (
                "packing.insertion_fraction",
                k.insertion_fraction,
                Bounds::open_closed(0.0, k.fraction),
                "(up to packing.fraction)",
            ),
            (
                "packing.stress_tolerance",
                k.stress_tolerance,
                Bounds::POSITIVE,
                "E",
            ),
        ])?;
        c.at_least("packing.max_steps", k.max_steps, 1)?;
        c.range(
            "packing.dt_factor",
            k.dt_factor,
            Bounds::open_closed(0.0, 0.5),
            "",
        )
    }
}
