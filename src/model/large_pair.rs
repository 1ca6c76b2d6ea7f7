//! The rule for pairs larger than the validity limit d_m (SPEC §2, "Validity limit").

use serde::{Deserialize, Serialize};

/// What to keep of the target material when a pair exceeds d_m = 4γE/σ_m², i.e. when
/// r_i + r_j > d_m and the softening branch would be ill-defined (δ_f < δ_e).
///
/// With ρ = (r_i + r_j)/d_m > 1, the elastic branch is cut at δ_cut = δ_e · ρ^(−s) and
/// nothing follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum LargePairRule {
    /// s = 0: the peak force k·δ_e is kept (the pair is brittle at the target strength).
    #[default]
    Strength,
    /// s = 1/2: the work of separation ½·k·δ_e·δ_f of the regular law is kept.
    Energy,
    /// s = 1: the interaction range is kept (cut at δ_f).
    Range,
}

impl LargePairRule {
    /// The exponent s of δ_cut = δ_e · ρ^(−s).
    pub fn exponent(self) -> f64 {
        match self {
            LargePairRule::Strength => 0.0,
            LargePairRule::Energy => 0.5,
            LargePairRule::Range => 1.0,
        }
    }

    /// The name used in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            LargePairRule::Strength => "strength",
            LargePairRule::Energy => "energy",
            LargePairRule::Range => "range",
        }
    }
}

/// Fraction of all particle pairs (i < j, every pair of the given radii, not only the
/// neighbouring ones) whose summed radii exceed `d_m`: the share of size pairs to which
/// the large-pair rule applies. Exact, O(N log N).
pub fn large_pair_fraction(radii: &[f64], d_m: f64) -> f64 {
    let n = radii.len();
    if n < 2 {
        return 0.0;
    }
    let mut sorted: Vec<f64> = radii.to_vec();
    sorted.sort_by(f64::total_cmp);
    // For each i, count j > i (in sorted order) with r_i + r_j > d_m.
    let mut count: u64 = 0;
    for (i, &ri) in sorted.iter().enumerate() {
        let rest = &sorted[i + 1..];
        let first = rest.partition_point(|&rj| ri + rj <= d_m);
        count += (rest.len() - first) as u64;
    }
    let total = (n as u64) * (n as u64 - 1) / 2;
    count as f64 / total as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fraction_counts_pairs_over_the_limit() {
        // Radii 1, 2, 3: sums 3, 4, 5. With d_m = 3.5, two of three pairs exceed it.
        let f = large_pair_fraction(&[2.0, 1.0, 3.0], 3.5);
        assert!((f - 2.0 / 3.0).abs() < 1e-15);
        assert_eq!(large_pair_fraction(&[1.0, 1.0], 2.0), 0.0);
        assert_eq!(large_pair_fraction(&[1.0], 0.0), 0.0);
    }
}
