//! The normal pair law of SPEC §2 in one place: a linear spring in compression and
//! cohesion up to the elastic limit δ_e, a softening branch down to the fracture
//! distance δ_f (pairs up to the validity limit d_m), or a cut at the large-pair rule's
//! δ_cut (larger pairs), and a dashpot. The reference force and potential
//! ([`PairConstants`]), the constants the force kernel computes per pair
//! ([`PairEntry`]) and the kernel's branch-free evaluation
//! ([`PairEntry::force_terms`]) are all here, with the law's four variants
//! ([`RepulsiveLaw`], [`StrengthLaw`], [`EnergyLaw`], [`RangeLaw`]), which differ in
//! their per-pair constants only.

use super::{LawVariant, NormalLaw, PairConstants, PairLaw, Real};

/// Cohesion off: F_N = k δ for δ ≤ 0, nothing at positive gaps (the first stage of
/// packing generation).
#[derive(Debug, Clone, Copy, Default)]
pub struct RepulsiveLaw;

/// Cohesive; a large pair keeps the peak force k δ_e and ends there (s = 0).
#[derive(Debug, Clone, Copy, Default)]
pub struct StrengthLaw;

/// Cohesive; a large pair keeps the work of separation, δ_cut = δ_e ρ^(−1/2).
#[derive(Debug, Clone, Copy, Default)]
pub struct EnergyLaw;

/// Cohesive; a large pair keeps the interaction range, δ_cut = δ_e/ρ.
#[derive(Debug, Clone, Copy, Default)]
pub struct RangeLaw;

impl NormalLaw for RepulsiveLaw {
    const VARIANT: LawVariant = LawVariant::NoCohesion;
    #[inline(always)]
    fn constants(law: &PairLaw, sum: f64, r_eff: f64) -> PairConstants {
        let stiffness = law.normal_area * r_eff * r_eff * law.youngs_modulus / sum;
        let elastic_limit = sum * law.strain_at_strength;
        PairConstants {
            stiffness,
            elastic_limit,
            cutoff: 0.0,
            softening_slope: 0.0,
            fracture_distance: law.fracture_distance,
        }
    }
}

impl NormalLaw for StrengthLaw {
    const VARIANT: LawVariant = LawVariant::Strength;
    #[inline(always)]
    fn constants(law: &PairLaw, sum: f64, r_eff: f64) -> PairConstants {
        cohesive_constants(law, sum, r_eff, |elastic_limit, _ratio| elastic_limit)
    }
}

impl NormalLaw for EnergyLaw {
    const VARIANT: LawVariant = LawVariant::Energy;
    #[inline(always)]
    fn constants(law: &PairLaw, sum: f64, r_eff: f64) -> PairConstants {
        cohesive_constants(law, sum, r_eff, |elastic_limit, ratio| {
            elastic_limit / ratio.sqrt()
        })
    }
}

impl NormalLaw for RangeLaw {
    const VARIANT: LawVariant = LawVariant::Range;
    #[inline(always)]
    fn constants(law: &PairLaw, sum: f64, r_eff: f64) -> PairConstants {
        cohesive_constants(law, sum, r_eff, |elastic_limit, ratio| {
            elastic_limit / ratio
        })
    }
}

/// The constants of a cohesive pair, without branches: a regular and a large pair's
/// values are both computed and one is selected. Regular pairs (r_i + r_j ≤ d_m) soften
/// down to δ_f; large ones end at `large_cutoff(δ_e, ρ)`, ρ = (r_i + r_j)/d_m.
#[inline(always)]
fn cohesive_constants(
    law: &PairLaw,
    sum: f64,
    r_eff: f64,
    large_cutoff: impl FnOnce(f64, f64) -> f64,
) -> PairConstants {
    let stiffness = law.normal_area * r_eff * r_eff * law.youngs_modulus / sum;
    let elastic_limit = sum * law.strain_at_strength;
    let delta_f = law.fracture_distance;
    let ratio = sum / law.max_pair_diameter;
    let large_cutoff = large_cutoff(elastic_limit, ratio);
    let softening_slope = stiffness * elastic_limit / (delta_f - elastic_limit);
    let regular = sum <= law.max_pair_diameter;
    PairConstants {
        stiffness,
        elastic_limit,
        cutoff: if regular { delta_f } else { large_cutoff },
        softening_slope: if regular { softening_slope } else { 0.0 },
        fracture_distance: delta_f,
    }
}

/// The constants of one pair, as the force kernel uses them.
///
/// They depend only on the pair's radii and damping masses, through r_i + r_j,
/// min(r_i, r_j) and the sum of the inverse damping masses. The kernel computes them for
/// each pair at each step from those three sums, which the gather forms from the
/// particles' radii and masses, instead of streaming a per-entry table built at each
/// list build: at 48 bytes per listed pair such a table was 11 MB on the paper's
/// system, more than its particles, list and accumulator together, and filling it cost
/// a pass at every build.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PairEntry<T = f64> {
    /// Contact distance r_i + r_j \[L\].
    pub contact: T,
    /// Stiffness k [E·L].
    pub stiffness: T,
    /// Elastic limit δ_e \[L\].
    pub elastic_limit: T,
    /// Softening slope k δ_e/(δ_f − δ_e) [E·L]; 0 when the law has no softening branch
    /// for this pair (large pairs, cohesion off).
    pub softening_slope: T,
    /// End of the interaction δ_cut \[L\] (0 without cohesion).
    pub cutoff: T,
    /// Damping coefficient c [√(Eρ)·L²].
    pub damping: T,
}

impl PairEntry<f64> {
    /// The constants of the pair of radii (`ri`, `rj`) \[L\] with inverse damping masses
    /// `qi`, `qj` [1/(ρL³)] under `law`.
    pub fn new(law: &PairLaw, ri: f64, rj: f64, qi: f64, qj: f64) -> Self {
        Self::from_sums(law, ri + rj, ri.min(rj), qi + qj)
    }

    /// The constants of a pair whose radii add up to `contact` and whose smaller radius
    /// is `r_eff` \[L\], and whose inverse damping masses add up to `inv_mass_sum`
    /// [1/(ρL³)] (positive: pairs of two immovable particles are never listed), under
    /// `law`: the operations of [`PairLaw::constants`] and [`PairLaw::damping`], so the
    /// same bits as [`PairEntry::new`] for any order of the two particles (IEEE
    /// addition and min are commutative).
    #[inline(always)]
    pub fn from_sums(law: &PairLaw, contact: f64, r_eff: f64, inv_mass_sum: f64) -> Self {
        let c = law.constants_of(contact, r_eff);
        Self::with_constants(law, contact, c, inv_mass_sum)
    }

    /// [`PairEntry::from_sums`] for the law `L` (the one `law.variant()` names), without
    /// branches (see [`NormalLaw::constants`]): the same bits.
    #[inline(always)]
    pub fn from_sums_for<L: NormalLaw>(
        law: &PairLaw,
        contact: f64,
        r_eff: f64,
        inv_mass_sum: f64,
    ) -> Self {
        let c = L::constants(law, contact, r_eff);
        Self::with_constants(law, contact, c, inv_mass_sum)
    }

    #[inline(always)]
    fn with_constants(law: &PairLaw, contact: f64, c: PairConstants, inv_mass_sum: f64) -> Self {
        PairEntry {
            contact,
            stiffness: c.stiffness,
            elastic_limit: c.elastic_limit,
            softening_slope: c.softening_slope,
            cutoff: c.cutoff,
            damping: law.damping_of_sum(c.stiffness, inv_mass_sum),
        }
    }

    /// The same constants rounded to `U`.
    #[inline(always)]
    pub fn cast<U: Real>(&self) -> PairEntry<U> {
        PairEntry {
            contact: U::from_f64(self.contact),
            stiffness: U::from_f64(self.stiffness),
            elastic_limit: U::from_f64(self.elastic_limit),
            softening_slope: U::from_f64(self.softening_slope),
            cutoff: U::from_f64(self.cutoff),
            damping: U::from_f64(self.damping),
        }
    }
}

impl<T: Real> PairEntry<T> {
    /// The kernel's evaluation of the law ([`PairConstants::force`] plus the dashpot).
    /// For a pair of squared distance `dist2` = |d|² (d = x_j − x_i) and `vdot` =
    /// (v_j − v_i)·d, under a law of fracture distance `fracture_distance` = δ_f \[L\],
    /// returns the scale s such that the force on i is s·d (and −s·d on j): s = (F_N +
    /// c·v_N)/|d| with v_N = vdot/|d|, and 0 beyond the cutoff.
    ///
    /// Branch-free (selections, no jumps), one square root and one division.
    #[inline(always)]
    pub fn force_scale(&self, dist2: T, vdot: T, fracture_distance: T) -> T {
        self.force_terms(dist2, vdot, fracture_distance).0
    }

    /// [`PairEntry::force_scale`]'s scale s, with the 1/|d| \[1/L\] and the gap δ \[L\] it
    /// computed on the way (the tangential kernel needs both).
    #[inline(always)]
    pub fn force_terms(&self, dist2: T, vdot: T, fracture_distance: T) -> (T, T, T) {
        let c = self;
        let inv_dist = T::ONE / dist2.max(T::MIN_POSITIVE).sqrt();
        let gap = dist2 * inv_dist - c.contact;
        let elastic = c.stiffness * gap;
        let soft = c.softening_slope * (fracture_distance - gap);
        let force = if gap > c.elastic_limit { soft } else { elastic };
        let s = (force + c.damping * vdot * inv_dist) * inv_dist;
        let s = if gap <= c.cutoff { s } else { T::ZERO };
        (s, inv_dist, gap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{LargePairRule, Material};
    use glam::DVec3;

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

    /// The registry's dispatch gives each variant's own constants, bit for bit, and
    /// names the variant the law selects.
    #[test]
    fn dispatch_gives_each_variants_constants() {
        fn bits(c: PairConstants) -> [u64; 5] {
            [
                c.stiffness,
                c.elastic_limit,
                c.cutoff,
                c.softening_slope,
                c.fracture_distance,
            ]
            .map(f64::to_bits)
        }
        let (sum, r_eff) = (0.0102, 0.0049);
        for rule in [
            LargePairRule::Strength,
            LargePairRule::Energy,
            LargePairRule::Range,
        ] {
            let l = law(0.1, 1.5625e-5, rule);
            for l in [l, l.without_cohesion()] {
                let own = match l.variant() {
                    LawVariant::NoCohesion => RepulsiveLaw::constants(&l, sum, r_eff),
                    LawVariant::Strength => StrengthLaw::constants(&l, sum, r_eff),
                    LawVariant::Energy => EnergyLaw::constants(&l, sum, r_eff),
                    LawVariant::Range => RangeLaw::constants(&l, sum, r_eff),
                };
                assert_eq!(bits(l.constants_of(sum, r_eff)), bits(own), "{rule:?}");
            }
        }
        assert_eq!(
            law(0.1, 1.5625e-5, LargePairRule::Energy).variant(),
            EnergyLaw::VARIANT
        );
        assert_eq!(
            law(0.1, 1.5625e-5, LargePairRule::Range)
                .without_cohesion()
                .variant(),
            RepulsiveLaw::VARIANT
        );
    }

    /// The fast kernel agrees with the reference law (constants + damping) to round-off
    /// in every branch.
    #[test]
    fn kernel_matches_the_reference_law() {
        for (gamma, rule) in [
            (3.125e-5, LargePairRule::Strength),
            (1.5625e-5, LargePairRule::Strength),
            (1.5625e-5, LargePairRule::Energy),
            (1.5625e-5, LargePairRule::Range),
        ] {
            let law = PairLaw::new(&Material::new(0.1, gamma, 0.9, rule).unwrap());
            let (ri, rj) = (0.0051, 0.0043);
            let (mi, mj) = (2.1e-6, 7.0e-7);
            let c = law.constants(ri, rj);
            for s in 0..400 {
                let gap = -3e-4 + 2e-3 * s as f64 / 400.0;
                if (gap - c.cutoff).abs() < 1e-12 {
                    continue; // exactly at the cut: either side is right to round-off
                }
                let d = DVec3::new(0.3, -0.8, 0.2).normalize() * (ri + rj + gap);
                let entry = PairEntry::new(&law, ri, rj, 1.0 / mi, 1.0 / mj);
                // At rest the scale is F_N/|d|; a normal velocity v adds c·v/|d| (v
                // chosen so that c·v is as large as the peak force: no cancellation).
                let dist = d.length();
                let ref_damp = law.damping(c.stiffness, 1.0 / mi, 1.0 / mj);
                let v = c.peak_force() / ref_damp;
                let df = law.fracture_distance;
                let at_rest = entry.force_scale(d.length_squared(), 0.0, df);
                let moving = entry.force_scale(d.length_squared(), dist * v, df);
                let (f, damp) = (at_rest * dist, (moving - at_rest) * dist / v);
                let expected_force = c.force(gap);
                match gap > c.cutoff {
                    true => assert_eq!((f, damp), (0.0, 0.0), "gap {gap}"),
                    false => {
                        let scale = c.peak_force();
                        assert!(
                            (f - expected_force).abs() < 1e-12 * scale,
                            "gap {gap}: {f} vs {expected_force}"
                        );
                        assert!(
                            (damp - ref_damp).abs() < 1e-9 * ref_damp,
                            "{damp} vs {ref_damp}"
                        );
                    }
                }
            }
        }
    }
}
