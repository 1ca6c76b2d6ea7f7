//! The Gaussian-dip model ρ(y) = ρ_b − a·exp(−(y − y0)²/(2s²)): value,
//! analytic Jacobian and the data-driven initial guess used by
//! [`super::gaussian_fit`]. Parameters are ordered `[ρ_b, a, y0, s]`.
//! Not public API.

/// Model value and Jacobian row ∂f/∂(ρ_b, a, y0, s) at `y`.
pub(crate) fn model(p: &[f64; 4], y: f64) -> (f64, [f64; 4]) {
    let [b, a, y0, s] = *p;
    let u = (y - y0) / s;
    let g = (-0.5 * u * u).exp();
    let ag = a * g / s;
    (b - a * g, [1.0, -g, -ag * u, -ag * u * u])
}

/// Initial guess `[ρ_b, a, y0, s]` from points sorted by y, `spacing` and
/// `span` the mean point spacing and the y range: ρ_b = 75th percentile,
/// y0 = argmin of a centred moving average (half-width max(2, n/100)
/// points), a = ρ_b − smoothed minimum, s = full width at half depth of the
/// smoothed data / (2√(2 ln 2)), limited to [spacing, span]. `None` when
/// there is no dip (a ≤ 0) or fewer than 2 points.
pub(crate) fn initial_guess(pts: &[(f64, f64)], spacing: f64, span: f64) -> Option<[f64; 4]> {
    let n = pts.len();
    if n < 2 {
        return None;
    }
    let mut vals: Vec<f64> = pts.iter().map(|p| p.1).collect();
    vals.sort_by(f64::total_cmp);
    let b0 = vals[((n - 1) as f64 * 0.75).round() as usize];
    let hw = (n / 100).max(2);
    let smooth: Vec<f64> = (0..n)
        .map(|i| {
            let w = &pts[i.saturating_sub(hw)..(i + hw + 1).min(n)];
            w.iter().map(|p| p.1).sum::<f64>() / w.len() as f64
        })
        .collect();
    let mut kmin = 0;
    for (k, &v) in smooth.iter().enumerate() {
        if v < smooth[kmin] {
            kmin = k;
        }
    }
    let a0 = b0 - smooth[kmin];
    if a0.is_nan() || a0 <= 0.0 {
        return None;
    }
    let half = b0 - 0.5 * a0;
    let left = (0..kmin).rev().find(|&k| smooth[k] >= half).unwrap_or(0);
    let right = (kmin + 1..n).find(|&k| smooth[k] >= half).unwrap_or(n - 1);
    let fwhm = pts[right].0 - pts[left].0;
    let s0 = (fwhm / (8.0 * std::f64::consts::LN_2).sqrt())
        .max(spacing)
        .min(span);
    Some([b0, a0, pts[kmin].0, s0])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobian_matches_finite_differences() {
        // Central differences with step h = 1e-6 have truncation error
        // O(h²·f‴) ≲ 1e-8 (f‴ ~ a/s³ ≈ 600) and round-off O(ε/h) ≈ 1e-10;
        // 1e-7 relative to max(|J|, 1) is safe.
        let p = [0.9, 0.3, 0.47, 0.08];
        for y in [0.3, 0.45, 0.47, 0.52, 0.7] {
            let (_, j) = model(&p, y);
            for k in 0..4 {
                let h = 1e-6;
                let (mut pp, mut pm) = (p, p);
                pp[k] += h;
                pm[k] -= h;
                let fd = (model(&pp, y).0 - model(&pm, y).0) / (2.0 * h);
                assert!(
                    (fd - j[k]).abs() < 1e-7 * j[k].abs().max(1.0),
                    "k={k} y={y}"
                );
            }
        }
    }

    #[test]
    fn initial_guess_of_clean_dip() {
        // Noise-free dip on 200 points: the moving average (5 points, 0.4 s
        // wide) barely changes a dip this wide, so the guess lands within a
        // point spacing of the centre and ~20 % in depth and width.
        let p = [1.0, 0.4, 0.3, 0.05];
        let pts: Vec<(f64, f64)> = (0..200)
            .map(|i| {
                let y = i as f64 / 199.0;
                (y, model(&p, y).0)
            })
            .collect();
        let g = initial_guess(&pts, 1.0 / 199.0, 1.0).expect("dip");
        assert!((g[0] - 1.0).abs() < 0.01);
        assert!((g[1] - 0.4).abs() < 0.08);
        assert!((g[2] - 0.3).abs() < 1.0 / 199.0);
        assert!((g[3] - 0.05).abs() < 0.01);
        let flat = [(0.0, 1.0), (1.0, 1.0), (2.0, 1.0)];
        assert!(initial_guess(&flat, 1.0, 2.0).is_none());
        assert!(initial_guess(&[(0.0, 1.0)], 1.0, 1.0).is_none());
    }
}
