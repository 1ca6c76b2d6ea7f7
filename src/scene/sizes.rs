//! Particle diameters: a log-normal distribution with a given mode and standard
//! deviation, truncated (SPEC §4).

use rand::Rng;
use rand_distr::{Distribution, LogNormal};

/// A truncated log-normal diameter distribution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SizeDistribution {
    /// Mode d0 \[L\].
    pub mode: f64,
    /// Standard deviation relative to d0 [-] (0 = monodisperse).
    pub relative_std: f64,
    /// Lower truncation relative to d0 [-].
    pub min: f64,
    /// Upper truncation relative to d0 [-].
    pub max: f64,
}

impl SizeDistribution {
    /// σ of ln d such that the untruncated distribution with mode d0 has standard
    /// deviation `relative_std`·d0: solves e^(3σ²/2)·√(e^(σ²) − 1) = s by bisection
    /// (the mode is e^(μ−σ²), so μ = ln d0 + σ²). For s = 0.1: σ = 0.09832.
    pub fn sigma_ln(&self) -> f64 {
        let s = self.relative_std;
        if s <= 0.0 {
            return 0.0;
        }
        let f = |x: f64| (1.5 * x * x).exp() * (x * x).exp_m1().sqrt() - s;
        let (mut lo, mut hi) = (0.0, 2.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// μ of ln d [ln L].
    pub fn mu_ln(&self) -> f64 {
        let s = self.sigma_ln();
        self.mode.ln() + s * s
    }

    /// Draws one diameter \[L\] (rejection outside the truncation).
    pub fn sample<R: Rng>(&self, rng: &mut R) -> f64 {
        let sigma = self.sigma_ln();
        if sigma == 0.0 {
            return self.mode;
        }
        let dist = match LogNormal::new(self.mu_ln(), sigma) {
            Ok(d) => d,
            Err(_) => return self.mode,
        };
        let (lo, hi) = (self.min * self.mode, self.max * self.mode);
        loop {
            let d = dist.sample(rng);
            if (lo..=hi).contains(&d) {
                return d;
            }
        }
    }

    /// Smallest and largest possible radius \[L\].
    pub fn radius_bounds(&self) -> (f64, f64) {
        if self.relative_std <= 0.0 {
            (0.5 * self.mode, 0.5 * self.mode)
        } else {
            (0.5 * self.min * self.mode, 0.5 * self.max * self.mode)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn sigma_matches_the_spec() {
        let d = SizeDistribution {
            mode: 0.01,
            relative_std: 0.1,
            min: 0.75,
            max: 1.25,
        };
        assert!((d.sigma_ln() - 0.09832).abs() < 5e-6, "{}", d.sigma_ln());
    }

    #[test]
    fn samples_are_truncated_with_the_right_mode() {
        let d = SizeDistribution {
            mode: 0.01,
            relative_std: 0.1,
            min: 0.75,
            max: 1.25,
        };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let n = 200_000;
        let mut hist = [0u32; 20];
        for _ in 0..n {
            let x = d.sample(&mut rng);
            assert!((0.0075..=0.0125).contains(&x));
            hist[(((x - 0.0075) / 0.005 * 20.0) as usize).min(19)] += 1;
        }
        // 20 bins of 0.025 d0; d0 is the edge between bins 9 and 10, which carry nearly
        // equal mass. The next bins hold ≈ (0.0375/0.0983)²/2 ≈ 7% less density, far
        // beyond the ≈ 1% Poisson noise of 10⁴ samples per bin: the peak is bin 9 or 10.
        let peak = (0..20).max_by_key(|&k| hist[k]).unwrap();
        assert!((9..=10).contains(&peak), "peak bin {peak}: {hist:?}");
        let mono = SizeDistribution {
            relative_std: 0.0,
            ..d
        };
        assert_eq!(mono.sample(&mut rng), 0.01);
    }
}
