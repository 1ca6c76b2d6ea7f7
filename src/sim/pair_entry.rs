//! The constants of one pair, as the force kernel uses them.
//!
//! They depend only on the pair's radii and damping masses, through r_i + r_j,
//! min(r_i, r_j) and the sum of the inverse damping masses. The kernel computes them for
//! each pair at each step from those three sums, which the gather forms from the
//! particles' radii and masses, instead of streaming a per-entry table built at each
//! list build: at 48 bytes per listed pair such a table was 11 MB on the paper's
//! system, more than its particles, list and accumulator together, and filling it cost
//! a pass at every build.

use super::Real;
use crate::model::{PairConstants, PairLaw};

/// The constants of one pair, in the order the force kernel reads them.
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

    /// [`PairEntry::from_sums`] for a law of variant `V` (= `law.variant()`), without
    /// branches (see [`PairLaw::constants_for`]): the same bits.
    #[inline(always)]
    pub fn from_sums_for<const V: u8>(
        law: &PairLaw,
        contact: f64,
        r_eff: f64,
        inv_mass_sum: f64,
    ) -> Self {
        let c = law.constants_for::<V>(contact, r_eff);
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
