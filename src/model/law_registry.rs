//! The registry of normal pair laws: the law a [`PairLaw`] names
//! ([`PairLaw::variant`]), the dispatch from that choice to code compiled for the law
//! ([`LawVariant::dispatch`]), and what the parameters derive through it (a pair's
//! constants, the largest cutoff).

use super::{
    EnergyLaw, LargePairRule, LawVariant, LawVisitor, NormalLaw, PairConstants, PairLaw, RangeLaw,
    RepulsiveLaw, StrengthLaw,
};

impl LawVariant {
    /// Runs `visitor` for the law this variant names.
    #[inline(always)]
    pub fn dispatch<V: LawVisitor>(self, visitor: V) -> V::Output {
        match self {
            LawVariant::NoCohesion => visitor.visit::<RepulsiveLaw>(),
            LawVariant::Strength => visitor.visit::<StrengthLaw>(),
            LawVariant::Energy => visitor.visit::<EnergyLaw>(),
            LawVariant::Range => visitor.visit::<RangeLaw>(),
        }
    }
}

impl PairLaw {
    /// Constants of the pair (r_i, r_j) \[L\].
    #[inline(always)]
    pub fn constants(&self, ri: f64, rj: f64) -> PairConstants {
        self.constants_of(ri + rj, ri.min(rj))
    }

    /// Constants of a pair of radii whose sum is `sum` = r_i + r_j and whose smaller is
    /// `r_eff` = min(r_i, r_j) \[L\] (what [`PairLaw::constants`] computes from the radii).
    #[inline(always)]
    pub fn constants_of(&self, sum: f64, r_eff: f64) -> PairConstants {
        /// [`NormalLaw::constants`] of the law the variant names.
        struct Constants<'a>(&'a PairLaw, f64, f64);
        impl LawVisitor for Constants<'_> {
            type Output = PairConstants;
            #[inline(always)]
            fn visit<L: NormalLaw>(self) -> PairConstants {
                L::constants(self.0, self.1, self.2)
            }
        }
        self.variant().dispatch(Constants(self, sum, r_eff))
    }

    /// Which normal law applies ([`LawVariant`]): cohesion off, or the cohesive law
    /// under the large-pair rule in use.
    #[inline(always)]
    pub fn variant(&self) -> LawVariant {
        match (self.cohesive, self.large_pair_rule) {
            (false, _) => LawVariant::NoCohesion,
            (true, LargePairRule::Strength) => LawVariant::Strength,
            (true, LargePairRule::Energy) => LawVariant::Energy,
            (true, LargePairRule::Range) => LawVariant::Range,
        }
    }

    /// Largest interaction distance beyond contact, max over pairs of radii in
    /// \[r_min, r_max\] of δ_cut \[L\].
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
}
