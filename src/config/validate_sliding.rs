//! Range checks of `[sliding]`, the sliding system (its gap control in
//! `validate_gap.rs`).

use super::error::{Bounds, Checker};
use super::validate_reach::Reach;
use super::{ConfigError, SceneConfig, SlidingConfig};

impl SceneConfig {
    /// Checks `[sliding]`: its lengths, first positive then holding the interaction
    /// reach, then the boundary layers (relative to d0) and the loads.
    pub(super) fn validate_sliding(
        &self,
        c: &Checker,
        s: &SlidingConfig,
        reach: &Reach,
    ) -> Result<(), ConfigError> {
        c.ranges(&[
            ("sliding.length", s.length, Bounds::POSITIVE, "L"),
            ("sliding.height", s.height, Bounds::POSITIVE, "L"),
            ("sliding.thickness", s.thickness, Bounds::POSITIVE, "L"),
        ])?;
        // Before the layers (relative to d0): an absurd d0 is named as the cause of
        // the cutoff rather than found too large for a layer.
        reach.periodic_ok(c, "sliding.length", s.length)?;
        reach.periodic_ok(c, "sliding.thickness", s.thickness)?;
        reach.periodic_ok(c, "sliding.height", 0.5 * s.height)?;
        let half_layers = 0.25 * s.height / self.particles.diameter;
        c.ranges(&[
            (
                "sliding.rigid_layer",
                s.rigid_layer,
                Bounds::open(0.0, half_layers),
                "× d0 (below a quarter of the height)",
            ),
            (
                "sliding.layer_roughness",
                s.layer_roughness,
                Bounds::closed_open(0.0, 0.5 * (half_layers - s.rigid_layer)),
                "× d0 (the teeth, rigid_layer + 2 × layer_roughness, below a quarter of the \
                 height)",
            ),
            (
                "sliding.layer_wavelength",
                s.layer_wavelength,
                Bounds::POSITIVE,
                "× d0",
            ),
            (
                "sliding.pressure",
                s.pressure,
                Bounds::closed_open(0.0, 1.0),
                "E",
            ),
            (
                "sliding.velocity",
                s.velocity,
                Bounds::closed_open(0.0, 1.0),
                "√(E/ρ)",
            ),
        ])?;
        super::validate_gap::validate_gap(c, s)
    }
}
