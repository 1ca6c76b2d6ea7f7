//! The constants of one pair of radii under the normal law (SPEC §2), and the
//! reference force, potential, work of separation and peak force they give.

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

impl PairConstants {
    /// The elastic/cohesive normal force F_N(δ) at gap δ \[L\] (negative δ = overlap) \[E·L²\].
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
