//! The normal pair force of SPEC §2 and the per-pair constants derived from two radii;
//! the tangential part of the full 2022 law is in `tangential_law.rs`.

use super::{LargePairRule, Material, TangentialConstants};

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

/// Constants of one pair of radii (r_i, r_j).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairConstants {
    /// Stiffness k = A_eff E/(r_i + r_j), A_eff = 2√2 min(r_i, r_j)² [E·L].
    pub stiffness: f64,
    /// Elastic limit δ_e \[L\].
    pub elastic_limit: f64,
    /// End of the interaction δ_cut \[L\]: δ_f for regular pairs, δ_e ρ^(−s) for large ones.
    pub cutoff: f64,
    /// Slope magnitude of the softening branch k δ_e/(δ_f − δ_e) [E·L]; 0 for large pairs.
    pub softening_slope: f64,
    /// Fracture distance δ_f \[L\] (end of the softening branch).
    pub fracture_distance: f64,
}

/// The variants of a pair law, as [`PairLaw::variant`] names them (a const parameter of
/// [`PairLaw::constants_for`]).
pub struct LawVariant;

impl LawVariant {
    /// Cohesion off: repulsion only.
    pub const NO_COHESION: u8 = 0;
    /// Cohesive, large pairs under [`LargePairRule::Strength`].
    pub const STRENGTH: u8 = 1;
    /// Cohesive, large pairs under [`LargePairRule::Energy`].
    pub const ENERGY: u8 = 2;
    /// Cohesive, large pairs under [`LargePairRule::Range`].
    pub const RANGE: u8 = 3;
}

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

    /// The tangential constants of a pair of radii whose sum is `sum`, whose smaller is
    /// `r_eff` \[L\] and whose inverse damping masses add up to `inv_mass_sum` [1/(ρL³)]:
    /// those of [`PairLaw::tangential_of`] with the pair's normal constants.
    #[inline(always)]
    pub fn tangential_constants(
        &self,
        sum: f64,
        r_eff: f64,
        inv_mass_sum: f64,
    ) -> TangentialConstants {
        let normal = self.constants_of(sum, r_eff).stiffness;
        let damping = self.damping_of_sum(normal, inv_mass_sum);
        self.tangential_of(normal, damping, sum)
    }

    /// The tangential constants of a pair of normal stiffness `normal_stiffness` k_n
    /// [E·L], normal damping `normal_damping` c_n [√(Eρ)·L²] and radii summing to `sum`
    /// \[L\]: k_t = (A_t/A_n) k_n = A_t E/(r_i + r_j), c_t = √(A_t/A_n) c_n =
    /// 2(1 − η)/π √(k_t m_eff), cap A_t σ_t,max = k_t (r_i + r_j) σ_t,max/E. (The
    /// kernel derives them from the normal constants it already has.)
    #[inline(always)]
    pub fn tangential_of(
        &self,
        normal_stiffness: f64,
        normal_damping: f64,
        sum: f64,
    ) -> TangentialConstants {
        let stiffness = normal_stiffness * self.tangential_ratio;
        TangentialConstants {
            stiffness,
            damping: normal_damping * self.tangential_damping_ratio,
            cap: stiffness * sum * (self.shear_strength / self.youngs_modulus),
        }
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

    /// Constants of the pair (r_i, r_j) \[L\].
    #[inline(always)]
    pub fn constants(&self, ri: f64, rj: f64) -> PairConstants {
        self.constants_of(ri + rj, ri.min(rj))
    }

    /// Constants of a pair of radii whose sum is `sum` = r_i + r_j and whose smaller is
    /// `r_eff` = min(r_i, r_j) \[L\] (what [`PairLaw::constants`] computes from the radii).
    #[inline(always)]
    pub fn constants_of(&self, sum: f64, r_eff: f64) -> PairConstants {
        match self.variant() {
            LawVariant::NO_COHESION => {
                self.constants_for::<{ LawVariant::NO_COHESION }>(sum, r_eff)
            }
            LawVariant::STRENGTH => self.constants_for::<{ LawVariant::STRENGTH }>(sum, r_eff),
            LawVariant::ENERGY => self.constants_for::<{ LawVariant::ENERGY }>(sum, r_eff),
            _ => self.constants_for::<{ LawVariant::RANGE }>(sum, r_eff),
        }
    }

    /// Which branches of the law apply ([`LawVariant`]): cohesion off, or the large-pair
    /// rule in use.
    #[inline(always)]
    pub fn variant(&self) -> u8 {
        match (self.cohesive, self.large_pair_rule) {
            (false, _) => LawVariant::NO_COHESION,
            (true, LargePairRule::Strength) => LawVariant::STRENGTH,
            (true, LargePairRule::Energy) => LawVariant::ENERGY,
            (true, LargePairRule::Range) => LawVariant::RANGE,
        }
    }

    /// [`PairLaw::constants_of`] for a law of variant `V` (= `self.variant()`), without
    /// branches: a regular and a large pair's values are both computed and one is
    /// selected, so that a loop over pairs runs at full vector width (the force kernel
    /// calls it for every pair at every step). Regular pairs (r_i + r_j ≤ d_m) soften
    /// down to δ_f; large ones end at the rule's δ_cut.
    #[inline(always)]
    pub fn constants_for<const V: u8>(&self, sum: f64, r_eff: f64) -> PairConstants {
        let stiffness = self.normal_area * r_eff * r_eff * self.youngs_modulus / sum;
        let elastic_limit = sum * self.strain_at_strength;
        let delta_f = self.fracture_distance;
        if V == LawVariant::NO_COHESION {
            return PairConstants {
                stiffness,
                elastic_limit,
                cutoff: 0.0,
                softening_slope: 0.0,
                fracture_distance: delta_f,
            };
        }
        let ratio = sum / self.max_pair_diameter;
        let large_cutoff = match V {
            LawVariant::STRENGTH => elastic_limit,
            LawVariant::ENERGY => elastic_limit / ratio.sqrt(),
            _ => elastic_limit / ratio,
        };
        let softening_slope = stiffness * elastic_limit / (delta_f - elastic_limit);
        let regular = sum <= self.max_pair_diameter;
        PairConstants {
            stiffness,
            elastic_limit,
            cutoff: if regular { delta_f } else { large_cutoff },
            softening_slope: if regular { softening_slope } else { 0.0 },
            fracture_distance: delta_f,
        }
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

    /// Largest interaction distance beyond contact, max over pairs of radii in
    /// [r_min, r_max] of δ_cut \[L\].
    pub fn max_cutoff(&self, r_min: f64, r_max: f64) -> f64 {
        // δ_cut is δ_f for regular pairs and at most δ_e(r_i + r_j) for large ones;
        // it is monotone in r_i + r_j within each branch, so the extremes bracket it.
        if !self.cohesive {
            return 0.0;
        }
        let mut best: f64 = 0.0;
        let n = 64;
        for a in 0..=n {
            for b in 0..=n {
                let ri = r_min + (r_max - r_min) * a as f64 / n as f64;
                let rj = r_min + (r_max - r_min) * b as f64 / n as f64;
                best = best.max(self.constants(ri, rj).cutoff);
            }
        }
        // A regular pair at the limit reaches δ_f exactly.
        if 2.0 * r_min <= self.max_pair_diameter {
            best = best.max(self.fracture_distance);
        }
        best
    }

    /// Largest stiffness of any pair with radii in [r_min, r_max], as the time step sees
    /// it: k_n = (A_n/r_eff²) r_max E/2 for two particles of radius r_max (√2 r_max E at
    /// ν = 1/4), or 3.5 k_t when the tangential mode is the stiffer one (ν < 0.19) [E·L].
    pub fn max_stiffness(&self, r_max: f64) -> f64 {
        let normal = 0.5 * self.normal_area * r_max * self.youngs_modulus;
        normal * (TANGENTIAL_MODE_FACTOR * self.tangential_ratio).max(1.0)
    }
}

impl PairConstants {
    /// The elastic/cohesive normal force F_N(δ) at gap δ \[L\] (negative δ = overlap) [E·L²].
    /// Positive values attract (force on i along +n, towards j).
    #[inline(always)]
    pub fn force(&self, gap: f64) -> f64 {
        if gap > self.cutoff {
            0.0
        } else if gap <= self.elastic_limit {
            self.stiffness * gap
        } else {
            self.softening_slope * (self.fracture_distance - gap)
        }
    }

    /// Pair potential U(δ) with F_N = dU/dδ and U = 0 beyond the cutoff [E·L³].
    pub fn potential(&self, gap: f64) -> f64 {
        let k = self.stiffness;
        if gap > self.cutoff {
            0.0
        } else if self.cutoff > self.elastic_limit {
            // Regular pair: softening branch up to δ_f.
            let de = self.elastic_limit;
            let df = self.fracture_distance;
            if gap <= de {
                0.5 * k * gap * gap - 0.5 * k * de * df
            } else {
                -0.5 * k * de * (df - gap) * (df - gap) / (df - de)
            }
        } else {
            0.5 * k * (gap * gap - self.cutoff * self.cutoff)
        }
    }

    /// Work needed to separate the pair from zero gap to beyond the cutoff [E·L³].
    pub fn work_of_separation(&self) -> f64 {
        -self.potential(0.0)
    }

    /// Peak attractive force [E·L²].
    pub fn peak_force(&self) -> f64 {
        self.stiffness * self.elastic_limit.min(self.cutoff)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law(sigma: f64, gamma: f64, rule: LargePairRule) -> PairLaw {
        PairLaw::new(&Material::new(sigma, gamma, 0.95, rule).unwrap())
    }

    #[test]
    fn branches_match_hand_computed_values() {
        // σ_m = 0.1, γ = 3.125e-5: δ_f = 1.25e-3, d_m = 0.0125.
        let l = law(0.1, 3.125e-5, LargePairRule::Strength);
        let (ri, rj) = (0.005, 0.004);
        let c = l.constants(ri, rj);
        let k = 2.0 * 2f64.sqrt() * 0.004 * 0.004 / 0.009;
        assert!((c.stiffness - k).abs() < 1e-15);
        assert!((c.elastic_limit - 0.009 * 0.1).abs() < 1e-18);
        assert_eq!(c.cutoff, 1.25e-3);
        // Overlap: repulsive, linear.
        assert!((c.force(-1e-4) - (-k * 1e-4)).abs() < 1e-18);
        // Elastic cohesion.
        assert!((c.force(5e-4) - k * 5e-4).abs() < 1e-18);
        // Softening: −k δe (δ − δf)/(δf − δe) at δ = 1.1e-3.
        let de = 9e-4;
        let soft = -k * de * (1.1e-3 - 1.25e-3) / (1.25e-3 - de);
        assert!((c.force(1.1e-3) - soft).abs() < 1e-15 * k);
        // Cut-off.
        assert_eq!(c.force(1.2500001e-3), 0.0);
        assert_eq!(c.force(1.0), 0.0);
        assert!(c.force(1.25e-3).abs() < 1e-18);
    }

    #[test]
    fn force_is_continuous_at_the_elastic_limit() {
        let l = law(0.1, 3.125e-5, LargePairRule::Strength);
        let c = l.constants(0.005, 0.005);
        let de = c.elastic_limit;
        let below = c.force(de * (1.0 - 1e-12));
        let above = c.force(de * (1.0 + 1e-12));
        assert!((below - above).abs() < 1e-9 * c.peak_force());
    }

    #[test]
    fn potential_is_the_integral_of_the_force() {
        let l = law(0.1, 3.125e-5, LargePairRule::Strength);
        let c = l.constants(0.0055, 0.0045);
        let n = 20000;
        let (a, b) = (-2e-4, 1.3e-3);
        let h = (b - a) / n as f64;
        let mut integral = 0.0;
        for s in 0..n {
            let x = a + (s as f64 + 0.5) * h;
            integral += c.force(x) * h;
        }
        let du = c.potential(b) - c.potential(a);
        assert!((integral - du).abs() < 1e-6 * du.abs());
    }

    #[test]
    fn large_pair_rules_keep_what_they_promise() {
        // σ_m = 0.1, γ = 1.5625e-5 (d* = 0.05): d_m = 0.00625, δ_f = 6.25e-4.
        let (ri, rj) = (0.005, 0.005);
        let reference = law(0.1, 1.5625e-5, LargePairRule::Strength);
        let c_strength = reference.constants(ri, rj);
        let k = c_strength.stiffness;
        let de = 0.01 * 0.1;
        // strength: peak force k δ_e kept, nothing after.
        assert!((c_strength.peak_force() - k * de).abs() < 1e-15);
        assert_eq!(c_strength.cutoff, de);
        assert_eq!(c_strength.force(de * 1.0000001), 0.0);
        // energy: work of separation ½ k δe δf kept.
        let c_energy = law(0.1, 1.5625e-5, LargePairRule::Energy).constants(ri, rj);
        let target = 0.5 * k * de * 6.25e-4;
        assert!((c_energy.work_of_separation() - target).abs() < 1e-12 * target);
        // range: cut at δ_f.
        let c_range = law(0.1, 1.5625e-5, LargePairRule::Range).constants(ri, rj);
        assert!((c_range.cutoff - 6.25e-4).abs() < 1e-15);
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
