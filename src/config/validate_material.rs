//! The `[material]` section: its range checks, and the material it describes.

use super::error::{Bounds, Checker};
use super::{ConfigError, SceneConfig};
use crate::model::{Material, NORMAL_ONLY_POISSON_RATIO};
use crate::sim::Precision;

impl SceneConfig {
    /// Checks `[material]`, and that the tangential law is not asked of the mixed
    /// precision kernel.
    pub(super) fn validate_material(&self, c: &Checker) -> Result<(), ConfigError> {
        let m = &self.material;
        c.range("material.strength", m.strength, Bounds::open(0.0, 1.0), "E")?;
        c.range_opt(
            "material.surface_energy",
            m.surface_energy,
            Bounds::POSITIVE,
            "E·L",
        )?;
        c.range_opt(
            "material.critical_length",
            m.critical_length,
            Bounds::POSITIVE,
            "L",
        )?;
        if m.surface_energy.is_some() && m.critical_length.is_some() {
            return Err(c.conflict(
                "give either material.surface_energy or material.critical_length, not both",
            ));
        }
        c.ranges(&[
            (
                "material.restitution",
                m.restitution,
                Bounds::closed(0.0, 1.0),
                "",
            ),
            (
                "material.poisson_ratio",
                m.poisson_ratio,
                Bounds::closed(0.0, NORMAL_ONLY_POISSON_RATIO),
                "(0.25: the normal-only law)",
            ),
        ])?;
        c.range_opt(
            "material.shear_strength",
            m.shear_strength,
            Bounds::POSITIVE,
            "E",
        )?;
        if m.poisson_ratio < NORMAL_ONLY_POISSON_RATIO
            && self.integration.precision == Precision::Mixed
        {
            return Err(c.conflict(
                "integration.precision = \"mixed\" is not available with the tangential law (material.poisson_ratio < 0.25): its kernel runs in f64",
            ));
        }
        Ok(())
    }

    /// The material this scene describes (γ from d* if needed; d* = 0.1 when neither
    /// is given).
    pub fn material(&self) -> Result<Material, crate::model::MaterialError> {
        let m = &self.material;
        let normal = match (m.surface_energy, m.critical_length) {
            (Some(g), _) => Material::new(m.strength, g, m.restitution, m.large_pair_rule),
            (None, d) => Material::from_critical_length(
                m.strength,
                d.unwrap_or(0.1),
                m.restitution,
                m.large_pair_rule,
            ),
        }?;
        normal.with_tangential(m.poisson_ratio, m.shear_strength.unwrap_or(m.strength))
    }
}
