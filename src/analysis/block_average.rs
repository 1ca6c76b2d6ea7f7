//! Mean of a correlated time series with its statistical uncertainty from block
//! averages.
//!
//! Successive frames of a run are correlated (a wear particle lives for many frames,
//! the velocity profile is a moving window), so the naive σ/√n underestimates the
//! uncertainty of a steady-state mean. Cutting the series into a few contiguous blocks
//! much longer than the correlation time makes the block means nearly independent; the
//! standard error of the mean is then s_b/√n_b, s_b the sample standard deviation of
//! the n_b block means (Flyvbjerg & Petersen 1989).

/// A mean and its standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlockMean {
    /// Mean of all samples.
    pub mean: f64,
    /// Standard error of the mean from the block means (NaN with fewer than 2 blocks).
    pub standard_error: f64,
    /// Samples averaged.
    pub samples: usize,
    /// Blocks used.
    pub blocks: usize,
}

/// The mean of `samples` and its block standard error with `blocks` contiguous blocks
/// of equal length (the first `len % blocks` samples are left out of the blocks, not of
/// the mean; fewer blocks when there are fewer samples). None without samples.
pub fn block_mean(samples: &[f64], blocks: usize) -> Option<BlockMean> {
    let n = samples.len();
    if n == 0 {
        return None;
    }
    let mean = samples.iter().sum::<f64>() / n as f64;
    let blocks = blocks.min(n).max(1);
    let len = n / blocks;
    let skip = n - len * blocks;
    let means: Vec<f64> = samples[skip..]
        .chunks(len)
        .map(|c| c.iter().sum::<f64>() / c.len() as f64)
        .collect();
    let standard_error = if blocks < 2 {
        f64::NAN
    } else {
        let m = means.iter().sum::<f64>() / blocks as f64;
        let var = means.iter().map(|b| (b - m) * (b - m)).sum::<f64>() / (blocks - 1) as f64;
        (var / blocks as f64).sqrt()
    };
    Some(BlockMean {
        mean,
        standard_error,
        samples: n,
        blocks,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_rng::TestRng;

    #[test]
    fn constant_series_has_no_error() {
        let b = block_mean(&[2.5; 12], 4).unwrap();
        assert_eq!((b.mean, b.standard_error, b.blocks), (2.5, 0.0, 4));
        assert!(block_mean(&[], 4).is_none());
        assert!(block_mean(&[1.0], 4).unwrap().standard_error.is_nan());
    }

    #[test]
    fn hand_computed_blocks() {
        // Blocks [1, 3] and [5, 7] (the leading 100 is left out of the blocks only):
        // means 2 and 6, s_b = 2√2, error s_b/√2 = 2.
        let b = block_mean(&[100.0, 1.0, 3.0, 5.0, 7.0], 2).unwrap();
        assert!((b.mean - 116.0 / 5.0).abs() < 1e-12);
        assert!((b.standard_error - 2.0).abs() < 1e-12);
    }

    /// For an AR(1) series x_t = a x_{t−1} + ε (correlation time τ = (1+a)/(1−a)
    /// samples), the true standard error of the mean is σ_x √(τ/n); blocks much longer
    /// than τ recover it, while σ_x/√n underestimates it by √τ.
    #[test]
    fn correlated_series_error_matches_theory() {
        let (a, n, trials) = (0.8f64, 4000, 200);
        let tau = (1.0 + a) / (1.0 - a); // 9 samples
        let sigma_x = 1.0 / (1.0 - a * a).sqrt(); // unit innovations
        let expected = sigma_x * (tau / n as f64).sqrt();
        let mut rng = TestRng(7);
        let mut sum_se = 0.0;
        for _ in 0..trials {
            let mut x = 0.0;
            let series: Vec<f64> = (0..n)
                .map(|_| {
                    x = a * x + rng.normal();
                    x
                })
                .collect();
            sum_se += block_mean(&series, 10).unwrap().standard_error;
        }
        let mean_se = sum_se / trials as f64;
        // Blocks of 400 samples ≫ τ = 9: bias O(τ/len) ≈ 2%; 10 blocks give each
        // estimate a ≈ 24% spread, 200 trials average it to ≈ 2%; 10% is ≥ 3σ.
        assert!(
            (mean_se / expected - 1.0).abs() < 0.1,
            "{mean_se} vs {expected}"
        );
    }
}
