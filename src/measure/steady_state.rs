//! Steady-state averages of a sliding run with their statistical noise, for comparing
//! runs (`thirdbody tradeoff`): p_T, ρ_TBL/ρ0 and h_TBL/H over the frames of the last
//! part of the run, each with a block-average standard error, and the regime label the
//! frames mostly carry.

use super::SummaryPoint;
use crate::analysis::{block_mean, BlockMean, Regime};

/// Blocks of the standard errors. With the ≈ 40 frames of a short run's second half,
/// 5 blocks of 8 frames; the error estimate itself is then uncertain by
/// 1/√(2(n_b − 1)) ≈ 35% (more blocks would be shorter than the correlation of the
/// windowed velocity profile, 10 frames by default, and underestimate the error).
pub const STEADY_STATE_BLOCKS: usize = 5;

/// Steady-state averages over the frames with sliding distance ≥ `from` (unlike
/// `summary.json`, a `large-particles` phase is not dropped: it is part of what a
/// variant does).
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    /// First sliding distance averaged \[L\].
    pub from: f64,
    /// Frames averaged.
    pub frames: usize,
    /// Tangential stress on the top body p_T \[E\].
    pub p_t: Option<BlockMean>,
    /// ρ_TBL/ρ0 over the frames whose Gaussian fit succeeded [-].
    pub rho_tbl: Option<BlockMean>,
    /// h_TBL/H [-].
    pub h_tbl_over_h: Option<BlockMean>,
    /// The most frequent regime label of the frames (None without frames).
    pub regime: Option<Regime>,
    /// Share of the frames carrying that label [-].
    pub regime_share: f64,
}

impl SteadyState {
    /// Averages the frames of `points` from the fraction `from_fraction` of the final
    /// sliding distance on (0.5: the second half), with `blocks` blocks per standard
    /// error.
    pub fn of(points: &[SummaryPoint], from_fraction: f64, blocks: usize) -> SteadyState {
        let last = points.last().map_or(0.0, |p| p.distance);
        let from = from_fraction * last;
        let used: Vec<&SummaryPoint> = points.iter().filter(|p| p.distance >= from).collect();
        let series = |f: &dyn Fn(&SummaryPoint) -> Option<f64>| {
            let v: Vec<f64> = used.iter().filter_map(|p| f(p)).collect();
            block_mean(&v, blocks)
        };
        let mut counts = [0usize; 3];
        for p in &used {
            counts[p.regime.index()] += 1;
        }
        // Ties go to the first label in `Regime::ALL` order.
        let best = Regime::ALL
            .into_iter()
            .max_by_key(|r| (counts[r.index()], std::cmp::Reverse(r.index())))
            .filter(|r| counts[r.index()] > 0);
        SteadyState {
            from,
            frames: used.len(),
            p_t: series(&|p| Some(p.p_t)),
            rho_tbl: series(&|p| p.rho_tbl),
            h_tbl_over_h: series(&|p| Some(p.h_tbl_over_h)),
            regime: best,
            regime_share: best.map_or(0.0, |r| counts[r.index()] as f64 / used.len() as f64),
        }
    }
}

/// A variant's steady-state mean relative to a reference's, with the noise of that
/// comparison.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeError {
    /// (x − x_ref)/|x_ref| [-].
    pub value: f64,
    /// √(se² + se_ref²)/|x_ref|: one standard error of `value` from the two block
    /// standard errors [-] (NaN when either is unknown).
    pub noise: f64,
}

impl RelativeError {
    /// The error of `x` against `reference`; None when either is missing or the
    /// reference mean is 0.
    pub fn of(x: Option<&BlockMean>, reference: Option<&BlockMean>) -> Option<RelativeError> {
        let (x, r) = (x?, reference?);
        if r.mean == 0.0 {
            return None;
        }
        let scale = r.mean.abs();
        Some(RelativeError {
            value: (x.mean - r.mean) / scale,
            noise: x.standard_error.hypot(r.standard_error) / scale,
        })
    }

    /// True when the error exceeds twice its noise: a measured difference, not a
    /// fluctuation (≈ 95% confidence for Gaussian block means).
    pub fn is_resolved(&self) -> bool {
        self.value.abs() > 2.0 * self.noise
    }

    /// Whether |error| ≤ `bound` is established at two standard errors: Some(true) when
    /// |value| + 2·noise ≤ bound, Some(false) when |value| − 2·noise > bound, None when
    /// the noise does not decide (or is unknown).
    pub fn within(&self, bound: f64) -> Option<bool> {
        let (v, n) = (self.value.abs(), 2.0 * self.noise);
        if !n.is_finite() {
            None
        } else if v + n <= bound {
            Some(true)
        } else if v - n > bound {
            Some(false)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(distance: f64, p_t: f64, rho: Option<f64>, regime: Regime) -> SummaryPoint {
        SummaryPoint {
            distance,
            time: distance * 10.0,
            h_tbl_over_h: 0.5 * p_t,
            rho_tbl: rho,
            p_t,
            p_n: 0.01,
            regime,
        }
    }

    #[test]
    fn second_half_is_averaged_and_the_regime_is_the_most_frequent() {
        // Distances 0.1 … 2.0; the second half starts at 1.0 (11 frames: 1.0 … 2.0).
        let points: Vec<SummaryPoint> = (1..=20)
            .map(|k| {
                let d = 0.1 * k as f64;
                let regime = if k % 3 == 0 {
                    Regime::Mixed
                } else {
                    Regime::ShearBand
                };
                let rho = (k % 2 == 0).then_some(0.8);
                point(d, if d >= 1.0 - 1e-12 { 0.02 } else { 1.0 }, rho, regime)
            })
            .collect();
        let s = SteadyState::of(&points, 0.5, 5);
        assert!((s.from - 1.0).abs() < 1e-12);
        assert_eq!(s.frames, 11);
        let p_t = s.p_t.unwrap();
        assert!((p_t.mean - 0.02).abs() < 1e-15 && p_t.standard_error == 0.0);
        assert_eq!(s.rho_tbl.unwrap().samples, 6); // even k from 10 to 20
                                                   // k = 10…20: multiples of 3 are 12, 15, 18 → 3 mixed, 8 shear-band.
        assert_eq!(s.regime, Some(Regime::ShearBand));
        assert!((s.regime_share - 8.0 / 11.0).abs() < 1e-12);
    }

    #[test]
    fn relative_error_carries_both_noises() {
        let m = |mean, standard_error| BlockMean {
            mean,
            standard_error,
            samples: 40,
            blocks: 5,
        };
        let e = RelativeError::of(Some(&m(1.1, 0.03)), Some(&m(1.0, 0.04))).unwrap();
        assert!((e.value - 0.1).abs() < 1e-12);
        assert!((e.noise - 0.05).abs() < 1e-12);
        assert!(e.is_resolved());
        let e = RelativeError::of(Some(&m(1.05, 0.03)), Some(&m(1.0, 0.04))).unwrap();
        assert!(!e.is_resolved());
        // 5% ± 5%: |error| below 15% at 2σ, undecided for 12%; 5% ± 1%: between 3
        // and 7%.
        assert_eq!(e.within(0.21), Some(true));
        assert_eq!(e.within(0.12), None);
        let tight = RelativeError::of(Some(&m(1.05, 0.006)), Some(&m(1.0, 0.008))).unwrap();
        assert_eq!(tight.within(0.08), Some(true));
        assert_eq!(tight.within(0.02), Some(false));
        assert!(RelativeError::of(None, Some(&m(1.0, 0.1))).is_none());
        assert!(RelativeError::of(Some(&m(1.0, 0.1)), Some(&m(0.0, 0.1))).is_none());
    }
}
