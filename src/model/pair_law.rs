//! A material's pair law: its parameters, pre-combined from the material, and the
//! choice of the normal law they are evaluated with ([`PairLaw::variant`]). The normal
//! law itself (reference force, the kernel's per-pair constants and evaluation) is in
//! `cohesive_law.rs`, registered in `law_variant.rs`; the tangential part of the full
//! 2022 law is in `tangential_law.rs`.

use super::{LargePairRule, Material};

/// Material constants pre-combined for fast evaluation of the pair law.
///
/// Per-pair constants depend on the two radii only (and, for damping, on the two
/// "damping masses", see [`PairLaw::damping`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairLaw {
    /// Young's modulus E \[E\].
    pub youngs_modulus: f64,
    /// σ_m / E [-]: δ_e = (r_i + r_j) σ_m / E.
    pub strain_at_strength: f64,
    /// Fracture distance δ_f = 4γ/σ_m \[L\].
    pub fracture_distance: f64,
    /// Validity limit d_m = 4γE/σ_m² \[L\].
    pub max_pair_diameter: f64,
    /// Large-pair rule.
    pub large_pair_rule: LargePairRule,
    /// Damping prefactor 2(1 − η)/π [-].
    pub damping_factor: f64,
    /// Cohesion on (the full law) or off (repulsive overlaps only, as in the first stage
    /// of packing generation).
    pub cohesive: bool,
    /// Normal contact area over r_eff², A_n/r_eff² = 2√3/(√6 (1 − 2ν)) [-]: 2√2 at
    /// ν = 1/4 (the 2023 paper's A_eff = 2√2 r_eff², SPEC §2), the authors' value
    /// otherwise.
    pub normal_area: f64,
    /// Tangential over normal contact area A_t/A_n = (1 − 4ν)/(1 + ν) [-]; 0 at
    /// ν = 1/4, where the law has no tangential part.
    pub tangential_ratio: f64,
    /// Largest tangential stress of a pair σ_t,max \[E\].
    pub shear_strength: f64,
    /// √(A_t/A_n) [-]: c_t = √(A_t/A_n) c_n (both dashpots 2(1 − η)/π √(k m_eff)).
    pub tangential_damping_ratio: f64,
}

/// A_n/r_eff² at Poisson ratio ν (exactly 2√2 at ν = 1/4, so that the 2023 law keeps
/// its bits) [-].
pub fn normal_area(poisson_ratio: f64) -> f64 {
    if poisson_ratio == super::material::NORMAL_ONLY_POISSON_RATIO {
        2.0 * std::f64::consts::SQRT_2
    } else {
        2.0 * 3f64.sqrt() / (6f64.sqrt() * (1.0 - 2.0 * poisson_ratio))
    }
}

/// A_t/A_n = (1 − 4ν)/(1 + ν) at Poisson ratio ν [-].
pub fn tangential_ratio(poisson_ratio: f64) -> f64 {
    ((1.0 - 4.0 * poisson_ratio) / (1.0 + poisson_ratio)).max(0.0)
}

/// How much stiffer than its normal mode a contact's tangential mode is, per unit of
/// k_t/k_n: a sphere on a fixed partner vibrates tangentially (translation and rolling
/// together, I = (2/5) m r²) at ω² = k_t (1/m + r²/I) = 3.5 k_t/m, normally at k_n/m.
const TANGENTIAL_MODE_FACTOR: f64 = 3.5;

impl PairLaw {
    /// The pair law of a material.
    pub fn new(material: &Material) -> Self {
        PairLaw {
            youngs_modulus: material.youngs_modulus,
            strain_at_strength: material.strength / material.youngs_modulus,
            fracture_distance: material.fracture_distance(),
            max_pair_diameter: material.max_pair_diameter(),
            large_pair_rule: material.large_pair_rule,
            damping_factor: 2.0 * (1.0 - material.restitution) / std::f64::consts::PI,
            cohesive: true,
            normal_area: normal_area(material.poisson_ratio),
            tangential_ratio: tangential_ratio(material.poisson_ratio),
            shear_strength: material.shear_strength,
            tangential_damping_ratio: tangential_ratio(material.poisson_ratio).sqrt(),
        }
    }

    /// True when the law has a tangential part (ν < 1/4): tangential forces, torques,
    /// rotation and a history per pair.
    #[inline(always)]
    pub fn is_tangential(&self) -> bool {
        self.tangential_ratio > 0.0
    }

    /// The same law without cohesion: F_N = k δ for δ ≤ 0, nothing at positive gaps, and
    /// no tangential part (the first stage of packing generation).
    pub fn without_cohesion(mut self) -> Self {
        self.cohesive = false;
        self.tangential_ratio = 0.0;
        self.tangential_damping_ratio = 0.0;
        self
    }

    /// The same law with another restitution coefficient η.
    pub fn with_restitution(mut self, restitution: f64) -> Self {
        self.damping_factor = 2.0 * (1.0 - restitution) / std::f64::consts::PI;
        self
    }

    /// Damping coefficient c = 2(1 − η)/π √(k m_eff) [√(E ρ) L²] of a pair of stiffness
    /// `stiffness` whose damping masses have inverses `inv_mi`, `inv_mj` (0 for a particle
    /// of a fixed body: m_eff is then the other mass; a rigid-body particle counts with the
    /// body's total mass).
    #[inline(always)]
    pub fn damping(&self, stiffness: f64, inv_mi: f64, inv_mj: f64) -> f64 {
        self.damping_of_sum(stiffness, inv_mi + inv_mj)
    }

    /// The same for a pair whose inverse damping masses add up to `inv_mass_sum`
    /// [1/(ρL³)].
    #[inline(always)]
    pub fn damping_of_sum(&self, stiffness: f64, inv_mass_sum: f64) -> f64 {
        self.damping_factor * (stiffness / inv_mass_sum).sqrt()
    }

    /// Largest stiffness of any pair with radii in [r_min, r_max], as the time step sees
    /// it: k_n = (A_n/r_eff²) r_max E/2 for two particles of radius r_max (√2 r_max E at
    /// ν = 1/4), or 3.5 k_t when the tangential mode is the stiffer one (ν < 0.19) [E·L].
    pub fn max_stiffness(&self, r_max: f64) -> f64 {
        let normal = 0.5 * self.normal_area * r_max * self.youngs_modulus;
        normal * (TANGENTIAL_MODE_FACTOR * self.tangential_ratio).max(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law(sigma: f64, gamma: f64, rule: LargePairRule) -> PairLaw {
        PairLaw::new(&Material::new(sigma, gamma, 0.95, rule).unwrap())
    }

    #[test]
    fn damping_uses_the_effective_mass() {
        let l = law(0.1, 3.125e-5, LargePairRule::Strength);
        let k = 0.01;
        let (mi, mj) = (2.0, 3.0);
        let c = l.damping(k, 1.0 / mi, 1.0 / mj);
        let expected = 2.0 * 0.05 / std::f64::consts::PI * (k * mi * mj / (mi + mj)).sqrt();
        assert!((c - expected).abs() < 1e-15);
        // Fixed partner: m_eff = the other mass.
        let c_fixed = l.damping(k, 1.0 / mi, 0.0);
        let expected = 2.0 * 0.05 / std::f64::consts::PI * (k * mi).sqrt();
        assert!((c_fixed - expected).abs() < 1e-15);
    }
}
