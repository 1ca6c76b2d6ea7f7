//! Least-squares fit of a Gaussian dip to a density profile (SPEC §6):
//! ρ(y) = ρ_b − a·exp(−(y − y0)²/(2s²)); ρ_TBL = ρ_b − a.
//!
//! Levenberg–Marquardt on the four parameters (ρ_b, a, y0, s) with the
//! analytic Jacobian, Marquardt's diagonal scaling `(JᵀJ + λ·diag JᵀJ) δ =
//! −Jᵀr`, λ ÷10 on an accepted step and ×10 on a rejected one (see
//! `levenberg_marquardt.rs`). The initial guess is taken from the data
//! (`gaussian_model.rs`): ρ_b = 75th percentile, y0 = argmin of a centred
//! moving average (half-width max(2, n/100) points), a = ρ_b − smoothed
//! minimum, s = full width at half depth of the smoothed data / (2√(2 ln
//! 2)), limited to [spacing, span].
//!
//! # Failure criteria (a failed fit is never returned as a number)
//!
//! * [`FitFailure::InvalidInput`]: `y` and `rho` differ in length, or all
//!   finite points share one height.
//! * [`FitFailure::TooFewPoints`]: fewer than `max(min_points, 5)` finite
//!   points.
//! * [`FitFailure::NotConverged`]: `max_iterations` accepted steps without
//!   a relative step ≤ `step_tolerance` (ρ_b, a relative to |ρ_b| + |a| of
//!   the initial guess; y0, s relative to the data span) or a relative cost
//!   decrease ≤ `cost_tolerance`; or non-finite parameters. (No λ ≤ 1e16
//!   lowering the cost means a minimum to round-off: converged.)
//! * [`FitFailure::NoDip`]: depth a ≤ 0 (or no dip in the initial guess),
//!   or the dip is not significant: a < `min_significance` × σ_a, with σ_a
//!   the standard error of a from the covariance rms²·(JᵀJ)⁻¹ at the
//!   solution (singular JᵀJ counts as no dip). The default 5 leaves margin
//!   for the look-elsewhere effect of fitting centre and width to noise
//!   (a per-point test like a < 3·rms would reject real broad dips lying
//!   under large bin-to-bin layering noise).
//! * [`FitFailure::WidthOutOfRange`]: s below the mean point spacing
//!   (one bin width for binned data) or above the data span.
//! * [`FitFailure::CentreOutOfRange`]: y0 outside `[min y, max y]`.
//!
//! Units: y in L or y/H (width and centre in the same unit), ρ in M/L³ or
//! as a fraction (baseline, depth in the same unit).

use super::binning::Bins;
use super::gaussian_model::{initial_guess, model};
use super::levenberg_marquardt::{inverse_diagonal, levenberg_marquardt, LmOptions};

/// Tuning of [`fit_gaussian_dip`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaussianFitOptions {
    /// Maximum number of accepted Levenberg–Marquardt steps (default 200).
    pub max_iterations: usize,
    /// Relative step size below which the fit has converged (default 1e-10).
    pub step_tolerance: f64,
    /// Relative cost decrease below which the fit has converged (default 1e-12).
    pub cost_tolerance: f64,
    /// Minimum depth / standard error of the depth (default 5).
    pub min_significance: f64,
    /// Minimum number of finite points (default 8; never below 5).
    pub min_points: usize,
}

impl Default for GaussianFitOptions {
    fn default() -> Self {
        GaussianFitOptions {
            max_iterations: 200,
            step_tolerance: 1e-10,
            cost_tolerance: 1e-12,
            min_significance: 5.0,
            min_points: 8,
        }
    }
}

/// A successful fit of ρ(y) = baseline − depth·exp(−(y − centre)²/(2·width²)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaussianFit {
    /// ρ_b, the density far from the dip (unit of ρ).
    pub baseline: f64,
    /// a > 0, the depth of the dip (unit of ρ).
    pub depth: f64,
    /// y0, the height of the minimum (unit of y).
    pub centre: f64,
    /// s > 0, the Gaussian standard deviation (unit of y).
    pub width: f64,
    /// √(Σ r² / (n − 4)), residual rms (unit of ρ).
    pub residual_rms: f64,
    /// Standard error of `depth` from the covariance (unit of ρ).
    pub depth_std_error: f64,
    /// Accepted Levenberg–Marquardt steps.
    pub iterations: usize,
}

impl GaussianFit {
    /// ρ_TBL = baseline − depth, the fitted minimum density (unit of ρ).
    pub fn minimum(&self) -> f64 {
        self.baseline - self.depth
    }

    /// Model value at height `y` (unit of ρ).
    pub fn evaluate(&self, y: f64) -> f64 {
        model(&[self.baseline, self.depth, self.centre, self.width], y).0
    }
}

/// Why no Gaussian dip was fitted (see the module docs for the criteria).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitFailure {
    /// Mismatched slice lengths or zero height span.
    InvalidInput,
    /// Not enough finite points.
    TooFewPoints,
    /// Iteration limit reached or parameters became non-finite.
    NotConverged,
    /// Depth ≤ 0 or not significant.
    NoDip,
    /// Width below the point spacing or above the data span.
    WidthOutOfRange,
    /// Centre outside the data range.
    CentreOutOfRange,
}

impl std::fmt::Display for FitFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FitFailure::InvalidInput => "invalid input",
            FitFailure::TooFewPoints => "too few points",
            FitFailure::NotConverged => "fit did not converge",
            FitFailure::NoDip => "no significant dip",
            FitFailure::WidthOutOfRange => "dip width out of range",
            FitFailure::CentreOutOfRange => "dip centre out of range",
        })
    }
}

impl std::error::Error for FitFailure {}

/// Fits the Gaussian dip to the points (`y[i]`, `rho[i]`); non-finite
/// points are ignored, order does not matter. See the module docs for the
/// algorithm and the exact failure criteria.
pub fn fit_gaussian_dip(
    y: &[f64],
    rho: &[f64],
    opts: &GaussianFitOptions,
) -> Result<GaussianFit, FitFailure> {
    if y.len() != rho.len() {
        return Err(FitFailure::InvalidInput);
    }
    let mut pts: Vec<(f64, f64)> = y
        .iter()
        .zip(rho)
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .map(|(&a, &b)| (a, b))
        .collect();
    let n = pts.len();
    if n < opts.min_points.max(5) {
        return Err(FitFailure::TooFewPoints);
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (ymin, ymax) = (pts[0].0, pts[n - 1].0);
    let span = ymax - ymin;
    if span.is_nan() || span <= 0.0 {
        return Err(FitFailure::InvalidInput);
    }
    let spacing = span / (n - 1) as f64;
    let p = initial_guess(&pts, spacing, span).ok_or(FitFailure::NoDip)?;

    let lm = LmOptions {
        max_iterations: opts.max_iterations,
        step_tolerance: opts.step_tolerance,
        cost_tolerance: opts.cost_tolerance,
    };
    let dscale = p[0].abs() + p[1].abs();
    let scale = [dscale, dscale, span, span];
    let sol = levenberg_marquardt(&pts, p, scale, model, &lm).ok_or(FitFailure::NotConverged)?;
    let (mut p, c, iterations) = (sol.params, sol.cost, sol.iterations);
    p[3] = p[3].abs();
    let [baseline, depth, centre, width] = p;
    if depth.is_nan() || depth <= 0.0 {
        return Err(FitFailure::NoDip);
    }
    if !(width >= spacing && width <= span) {
        return Err(FitFailure::WidthOutOfRange);
    }
    if !(centre >= ymin && centre <= ymax) {
        return Err(FitFailure::CentreOutOfRange);
    }
    let residual_rms = (c / (n - 4) as f64).sqrt();
    let var = inverse_diagonal(&pts, &p, &model, 1).ok_or(FitFailure::NoDip)?;
    if var.is_nan() || var < 0.0 {
        return Err(FitFailure::NoDip);
    }
    let depth_std_error = residual_rms * var.sqrt();
    if depth < opts.min_significance * depth_std_error {
        return Err(FitFailure::NoDip);
    }
    Ok(GaussianFit {
        baseline,
        depth,
        centre,
        width,
        residual_rms,
        depth_std_error,
        iterations,
    })
}

/// Fits a binned profile (`profile[k]` at `bins.centre(k)`) using only the
/// bins whose centre lies in `[lo, hi]` (e.g. excluding the rigid layers).
pub fn fit_gaussian_dip_binned(
    profile: &[f64],
    bins: &Bins,
    lo: f64,
    hi: f64,
    opts: &GaussianFitOptions,
) -> Result<GaussianFit, FitFailure> {
    let (y, rho): (Vec<f64>, Vec<f64>) = profile
        .iter()
        .take(bins.count)
        .enumerate()
        .map(|(k, &v)| (bins.centre(k), v))
        .filter(|&(c, _)| c >= lo && c <= hi)
        .unzip();
    fit_gaussian_dip(&y, &rho, opts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_rng::TestRng;

    /// 400 bin centres on [0, 1] and ρ = b − a·exp(−(y−y0)²/2s²) + σ·N(0,1).
    fn synthetic(b: f64, a: f64, y0: f64, s: f64, sigma: f64, seed: u64) -> (Vec<f64>, Vec<f64>) {
        let bins = Bins::normalised(400);
        let mut rng = TestRng(seed);
        let y: Vec<f64> = (0..400).map(|k| bins.centre(k)).collect();
        let rho = y
            .iter()
            .map(|&yy| b - a * (-(yy - y0).powi(2) / (2.0 * s * s)).exp() + sigma * rng.normal())
            .collect();
        (y, rho)
    }

    /// Tolerance for depth and baseline: the naive standard error is
    /// σ/√N_dip, N_dip = points within ±2s of the centre (clipped to the
    /// data). Correlations between the four parameters inflate it about 2×
    /// (the fit's own σ_a is 0.0034 vs a naive 0.0018 for the main test), so
    /// 8 × naive ≈ 4 real standard errors. Centre and width: the same times
    /// s/a (a shift δ changes the model by ~a·δ/s over the dip).
    fn tolerances(a: f64, y0: f64, s: f64, sigma: f64) -> (f64, f64) {
        let inside = ((y0 + 2.0 * s).min(1.0) - (y0 - 2.0 * s).max(0.0)) * 400.0;
        let t = 8.0 * sigma / inside.sqrt();
        (t, t * s / a)
    }

    #[test]
    fn recovers_noise_free_dip_exactly() {
        // Zero residual at the optimum: parameters to ~the step tolerance.
        let (y, rho) = synthetic(0.9, 0.3, 0.47, 0.08, 0.0, 1);
        let opts = GaussianFitOptions {
            min_significance: 0.0, // σ_a = 0 here: significance is moot
            ..Default::default()
        };
        let f = fit_gaussian_dip(&y, &rho, &opts).expect("fit");
        for (got, want) in [
            (f.baseline, 0.9),
            (f.depth, 0.3),
            (f.centre, 0.47),
            (f.width, 0.08),
        ] {
            assert!((got - want).abs() < 1e-8, "{got} vs {want}");
        }
        assert!((f.minimum() - 0.6).abs() < 1e-8);
        assert!((f.evaluate(0.47) - 0.6).abs() < 1e-8);
    }

    #[test]
    fn recovers_noisy_dip() {
        let (b, a, y0, s, sigma) = (0.9, 0.3, 0.47, 0.08, 0.02);
        let (tr, ty) = tolerances(a, y0, s, sigma);
        for seed in [7, 8, 9] {
            let (y, rho) = synthetic(b, a, y0, s, sigma, seed);
            let f = fit_gaussian_dip(&y, &rho, &GaussianFitOptions::default()).expect("fit");
            assert!((f.baseline - b).abs() < tr, "baseline {}", f.baseline);
            assert!((f.depth - a).abs() < tr, "depth {}", f.depth);
            assert!((f.minimum() - (b - a)).abs() < 2.0 * tr);
            assert!((f.centre - y0).abs() < ty, "centre {}", f.centre);
            assert!((f.width - s).abs() < ty, "width {}", f.width);
            // rms estimates σ: relative error ~1/√(2n) ≈ 3.5 %, allow 15 %.
            assert!((f.residual_rms / sigma - 1.0).abs() < 0.15);
            assert!((f.depth - a).abs() < 4.0 * f.depth_std_error);
            assert!(f.depth > 5.0 * f.depth_std_error);
        }
    }

    #[test]
    fn dip_near_the_edge() {
        // Centre 1.2 s from the bottom of the data: part of the dip is cut.
        let (b, a, y0, s, sigma) = (1.0, 0.4, 0.06, 0.05, 0.02);
        let (tr, ty) = tolerances(a, y0, s, sigma);
        let (y, rho) = synthetic(b, a, y0, s, sigma, 42);
        let f = fit_gaussian_dip(&y, &rho, &GaussianFitOptions::default()).expect("fit");
        assert!((f.baseline - b).abs() < tr);
        assert!((f.depth - a).abs() < tr);
        assert!((f.centre - y0).abs() < ty);
        assert!((f.width - s).abs() < ty);
    }

    #[test]
    fn flat_profile_fails() {
        // Any failure reason is acceptable (NoDip in most seeds; a wandering
        // fit may end as WidthOutOfRange or NotConverged); 300 seeds tried
        // during development all failed.
        for seed in 100..106 {
            let (y, rho) = synthetic(0.85, 0.0, 0.5, 0.1, 0.02, seed);
            let r = fit_gaussian_dip(&y, &rho, &GaussianFitOptions::default());
            assert!(r.is_err(), "seed {seed}: {r:?}");
        }
        let y: Vec<f64> = (0..50).map(f64::from).collect();
        let r = fit_gaussian_dip(&y, &[0.7; 50], &GaussianFitOptions::default());
        assert_eq!(r, Err(FitFailure::NoDip));
    }

    #[test]
    fn dip_centred_outside_the_data_fails() {
        // Only the rising tail of a dip centred below the range is seen.
        let (y, rho) = synthetic(0.9, 0.3, -0.15, 0.1, 0.005, 3);
        let r = fit_gaussian_dip(&y, &rho, &GaussianFitOptions::default());
        assert_eq!(r, Err(FitFailure::CentreOutOfRange));
    }

    #[test]
    fn bad_inputs_and_binned_wrapper() {
        let opts = GaussianFitOptions::default();
        assert_eq!(
            fit_gaussian_dip(&[0.0; 3], &[1.0; 4], &opts),
            Err(FitFailure::InvalidInput)
        );
        assert_eq!(
            fit_gaussian_dip(&[0.0, 1.0, 2.0], &[1.0, 0.5, 1.0], &opts),
            Err(FitFailure::TooFewPoints)
        );
        assert_eq!(
            fit_gaussian_dip(&[0.5; 10], &[1.0; 10], &opts),
            Err(FitFailure::InvalidInput)
        );
        // Binned wrapper excluding the outer 10 % (rigid layers) on each side.
        let (_, rho) = synthetic(0.9, 0.3, 0.47, 0.08, 0.01, 5);
        let bins = Bins::normalised(400);
        let f = fit_gaussian_dip_binned(&rho, &bins, 0.1, 0.9, &opts).expect("fit");
        assert!((f.centre - 0.47).abs() < 0.01);
    }
}
