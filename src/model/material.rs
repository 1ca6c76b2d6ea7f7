//! Target material properties and the quantities derived from them.

use super::LargePairRule;
use thiserror::Error;

/// A material as the model sees it: target properties of the continuum solid that the
/// discrete particles must carry (SPEC §2). All values in reduced units (E = ρ = L = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus E \[E\]; 1 in reduced units.
    pub youngs_modulus: f64,
    /// Tensile strength σ_m \[E\].
    pub strength: f64,
    /// Surface energy γ [E·L].
    pub surface_energy: f64,
    /// Restitution coefficient η of a pair (0 = fully damped, 1 = elastic) [-].
    pub restitution: f64,
    /// What to keep for pairs beyond the validity limit d_m.
    pub large_pair_rule: LargePairRule,
    /// Poisson ratio ν of the 2022 law [-], in [0, 1/4]: it sets the normal contact
    /// area A_n = 2√3 r_eff²/(√6 (1 − 2ν)) and the tangential one A_t = A_n (1 − 4ν)/(1 + ν).
    /// At 1/4 (the 2023 paper's model) A_t = 0: no tangential force, no rotation.
    pub poisson_ratio: f64,
    /// Largest tangential stress of a pair σ_t,max \[E\]: the tangential force is capped at
    /// A_t σ_t,max (less beyond contact, see [`super::PairLaw`]). Unused at ν = 1/4.
    pub shear_strength: f64,
}

/// ν of the 2023 paper's law, at which the tangential part vanishes [-].
pub const NORMAL_ONLY_POISSON_RATIO: f64 = 0.25;

/// Why a material is not valid.
#[derive(Debug, Error, PartialEq)]
pub enum MaterialError {
    /// A value outside its accepted range.
    #[error("{name} = {value} is outside the accepted range {range}")]
    OutOfRange {
        /// Parameter name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The accepted range, in words.
        range: &'static str,
    },
}

impl Material {
    /// Builds a material from strength σ_m and surface energy γ, checking ranges.
    pub fn new(
        strength: f64,
        surface_energy: f64,
        restitution: f64,
        large_pair_rule: LargePairRule,
    ) -> Result<Self, MaterialError> {
        let m = Material {
            youngs_modulus: 1.0,
            strength,
            surface_energy,
            restitution,
            large_pair_rule,
            poisson_ratio: NORMAL_ONLY_POISSON_RATIO,
            shear_strength: strength,
        };
        m.validate()?;
        Ok(m)
    }

    /// The same material under the full 2022 law: Poisson ratio ν and pair shear
    /// strength σ_t,max \[E\], checking both.
    pub fn with_tangential(
        mut self,
        poisson_ratio: f64,
        shear_strength: f64,
    ) -> Result<Self, MaterialError> {
        self.poisson_ratio = poisson_ratio;
        self.shear_strength = shear_strength;
        self.validate()?;
        Ok(self)
    }

    /// The same material under the normal-only law of the 2023 paper (ν = 1/4). Packings
    /// are relaxed under it whatever ν: at ν < 1/4 every normal force is the same
    /// multiple A_n(ν)/A_n(1/4) of its ν = 1/4 value and the tangential forces start from
    /// zero history, so a packing at zero stress under one law is at zero stress under
    /// the other.
    pub fn normal_only(mut self) -> Self {
        self.poisson_ratio = NORMAL_ONLY_POISSON_RATIO;
        self.shear_strength = self.strength;
        self
    }

    /// True when the law has a tangential part (ν < 1/4).
    pub fn is_tangential(&self) -> bool {
        self.poisson_ratio < NORMAL_ONLY_POISSON_RATIO
    }

    /// Builds a material from σ_m and the critical length d* = 32 γE/σ_m², deriving γ.
    pub fn from_critical_length(
        strength: f64,
        critical_length: f64,
        restitution: f64,
        large_pair_rule: LargePairRule,
    ) -> Result<Self, MaterialError> {
        let gamma = critical_length * strength * strength / 32.0;
        if !(critical_length.is_finite() && critical_length > 0.0) {
            return Err(MaterialError::OutOfRange {
                name: "critical_length",
                value: critical_length,
                range: "(0, ∞) L",
            });
        }
        Self::new(strength, gamma, restitution, large_pair_rule)
    }

    /// Checks every field against its accepted range.
    pub fn validate(&self) -> Result<(), MaterialError> {
        let check = |name, value: f64, ok: bool, range| {
            if ok && value.is_finite() {
                Ok(())
            } else {
                Err(MaterialError::OutOfRange { name, value, range })
            }
        };
        check(
            "youngs_modulus",
            self.youngs_modulus,
            self.youngs_modulus > 0.0,
            "(0, ∞) E",
        )?;
        check(
            "strength",
            self.strength,
            self.strength > 0.0 && self.strength < self.youngs_modulus,
            "(0, 1) E",
        )?;
        check(
            "surface_energy",
            self.surface_energy,
            self.surface_energy > 0.0,
            "(0, ∞) E·L",
        )?;
        check(
            "restitution",
            self.restitution,
            (0.0..=1.0).contains(&self.restitution),
            "[0, 1]",
        )?;
        check(
            "poisson_ratio",
            self.poisson_ratio,
            (0.0..=NORMAL_ONLY_POISSON_RATIO).contains(&self.poisson_ratio),
            "[0, 0.25]",
        )?;
        check(
            "shear_strength",
            self.shear_strength,
            self.shear_strength > 0.0,
            "(0, ∞) E",
        )?;
        Ok(())
    }

    /// Critical length scale d* = 32 γE/σ_m² \[L\]: the smallest adhesive wear particle.
    pub fn critical_length(&self) -> f64 {
        32.0 * self.surface_energy * self.youngs_modulus / (self.strength * self.strength)
    }

    /// Validity limit d_m = 4 γE/σ_m² \[L\] on r_i + r_j.
    pub fn max_pair_diameter(&self) -> f64 {
        4.0 * self.surface_energy * self.youngs_modulus / (self.strength * self.strength)
    }

    /// Fracture distance δ_f = 4γ/σ_m \[L\] (independent of the radii).
    pub fn fracture_distance(&self) -> f64 {
        4.0 * self.surface_energy / self.strength
    }

    /// Elastic limit δ_e = (r_i + r_j) σ_m / E \[L\] for a pair of summed radii `sum_radii`.
    pub fn elastic_distance(&self, sum_radii: f64) -> f64 {
        sum_radii * self.strength / self.youngs_modulus
    }

    /// Shear strength of the solid τ_m ≈ 0.22 σ_m \[E\] reported by the 2023 paper for its
    /// model (not the pair's σ_t,max, [`Material::shear_strength`]).
    pub fn paper_shear_strength(&self) -> f64 {
        0.22 * self.strength
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_sets_give_their_critical_length() {
        // SPEC §5 table: (d*, σ_m, γ).
        for (d_star, sigma, gamma) in [
            (0.05, 0.1, 1.5625e-5),
            (0.1, 0.1, 3.125e-5),
            (0.2, 0.1, 6.25e-5),
            (0.1, 0.14, 6.125e-5),
            (0.1, 0.2, 1.25e-4),
        ] {
            let m = Material::new(sigma, gamma, 0.95, LargePairRule::Strength).unwrap();
            assert!((m.critical_length() - d_star).abs() < 1e-12 * d_star);
            let m2 = Material::from_critical_length(sigma, d_star, 0.95, LargePairRule::Strength)
                .unwrap();
            assert!((m2.surface_energy - gamma).abs() < 1e-12 * gamma);
        }
    }

    #[test]
    fn out_of_range_is_refused_with_the_name() {
        let e = Material::new(0.1, -1.0, 0.95, LargePairRule::Strength).unwrap_err();
        assert!(e.to_string().contains("surface_energy"));
        assert!(Material::new(0.1, 1e-5, 1.5, LargePairRule::Strength).is_err());
    }
}
