//! Velocity-fluctuation profile: per bin of height, the rms speed of the particles
//! about their bin's mean velocity, a granular temperature expressed as a speed.
//!
//! Shear heats the layer that flows. With the paper's weak damping (η = 0.95) the band
//! carries fluctuations as fast as the sliding itself, against a hundredth of it in the
//! solid around (docs/study.md, "The band is hot"); this profile shows where.

use super::binning::Bins;

/// Per bin of `bins`, √⟨|v_i − v̄|²⟩ over the particles whose height `y` (in the bins'
/// coordinate, L or y/H) falls in the bin, v̄ being the bin's mean velocity (all three
/// components) [velocity units of `v`]; None for an empty bin. Two passes (mean, then
/// spread), so a large common velocity does not cancel the spread. Particles outside
/// the bins, with a NaN height or a non-finite velocity, are skipped; `y` and `v` are
/// paired by index.
pub fn fluctuation_profile(y: &[f64], v: &[[f64; 3]], bins: &Bins) -> Vec<Option<f64>> {
    let n = bins.count;
    // Each particle's bin, found once for both passes.
    let bin: Vec<Option<usize>> = y
        .iter()
        .zip(v)
        .map(|(&yi, vi)| {
            vi.iter()
                .all(|c| c.is_finite())
                .then(|| bins.index_of(yi))
                .flatten()
        })
        .collect();
    let mut sum = vec![[0.0f64; 3]; n];
    let mut count = vec![0u32; n];
    for (k, vi) in bin.iter().zip(v) {
        if let Some(k) = *k {
            for c in 0..3 {
                sum[k][c] += vi[c];
            }
            count[k] += 1;
        }
    }
    let mean: Vec<[f64; 3]> = sum
        .iter()
        .zip(&count)
        .map(|(s, &c)| s.map(|x| x / c.max(1) as f64))
        .collect();
    let mut spread = vec![0.0f64; n];
    for (k, vi) in bin.iter().zip(v) {
        if let Some(k) = *k {
            spread[k] += (0..3).map(|c| (vi[c] - mean[k][c]).powi(2)).sum::<f64>();
        }
    }
    spread
        .iter()
        .zip(&count)
        .map(|(&s, &c)| (c > 0).then(|| (s / c as f64).sqrt()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_rng::TestRng;

    #[test]
    fn a_known_spread_about_a_large_mean() {
        // Bin 0: a common velocity (5, 0, 0) plus ±a along y; bin 1 empty; bin 2 one
        // particle (no spread).
        let bins = Bins::normalised(3);
        let a = 0.25;
        let y = [0.1, 0.2, 0.3, 0.9, 1.5];
        let v = [
            [5.0, a, 0.0],
            [5.0, -a, 0.0],
            [5.0, a, 0.0],
            [0.3, 0.4, 0.5],
            [9.0, 9.0, 9.0], // outside the bins
        ];
        let p = fluctuation_profile(&y, &v, &bins);
        // Mean y-velocity a/3: spread² = (2(a − a/3)² + (a + a/3)²)/3 = 8a²/9.
        let expected = (8.0f64 / 9.0).sqrt() * a;
        assert!((p[0].unwrap() - expected).abs() < 1e-15, "{p:?}");
        assert_eq!(p[1], None);
        assert_eq!(p[2], Some(0.0));
    }

    #[test]
    fn non_finite_velocities_are_skipped_and_the_identity_holds() {
        let bins = Bins::normalised(4);
        let mut rng = TestRng(3);
        let mut y = Vec::new();
        let mut v = Vec::new();
        for _ in 0..2000 {
            y.push(rng.uniform());
            v.push([
                rng.uniform() - 0.5,
                2.0 * rng.uniform(),
                rng.uniform() + 1.0,
            ]);
        }
        y.push(0.5);
        v.push([f64::NAN, 0.0, 0.0]);
        let p = fluctuation_profile(&y, &v, &bins);
        // ⟨|v − v̄|²⟩ = ⟨|v|²⟩ − |v̄|² in each bin, to round-off.
        for (k, measured) in p.iter().enumerate() {
            let members: Vec<&[f64; 3]> = y
                .iter()
                .zip(&v)
                .filter(|(&yi, vi)| bins.index_of(yi) == Some(k) && vi[0].is_finite())
                .map(|(_, vi)| vi)
                .collect();
            let m = members.len() as f64;
            let mean: Vec<f64> = (0..3)
                .map(|c| members.iter().map(|vi| vi[c]).sum::<f64>() / m)
                .collect();
            let square = members
                .iter()
                .map(|vi| vi.iter().map(|x| x * x).sum::<f64>())
                .sum::<f64>()
                / m;
            let identity = (square - mean.iter().map(|x| x * x).sum::<f64>()).sqrt();
            assert!((measured.unwrap() - identity).abs() < 1e-12, "bin {k}");
        }
    }
}
