//! Deterministic pseudo-random numbers for the unit tests only
//! (splitmix64 + Box–Muller); compiled under `cfg(test)`.

/// splitmix64 generator with uniform and standard-normal samples.
pub(crate) struct TestRng(pub u64);

impl TestRng {
    /// Next raw 64-bit output (splitmix64).
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in the open interval (0, 1) (53-bit resolution).
    pub(crate) fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal N(0, 1) by Box–Muller (cosine branch only).
    pub(crate) fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moments_are_plausible() {
        // 10⁵ samples: the sample mean has σ = 1/√n ≈ 0.003 and the sample
        // variance σ ≈ √(2/n) ≈ 0.0045; 5σ bounds are 0.016 and 0.023.
        let mut r = TestRng(1);
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|_| r.normal()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.016);
        assert!((var - 1.0).abs() < 0.023);
        let u = TestRng(2).uniform();
        assert!(u > 0.0 && u < 1.0);
    }
}
