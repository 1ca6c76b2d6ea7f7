//! Third-body-layer (TBL) boundaries from a velocity profile (SPEC §6).
//!
//! # Rule
//!
//! The input is v/v0 per bin (dimensionless); bins with `None` or a
//! non-finite value are *empty* and skipped, so "neighbouring" below means
//! neighbouring **non-empty** bins. Each non-empty bin is a sample
//! `(c_k, v_k)` at its bin centre `c_k`.
//!
//! * **Lower bound**: scanning up from the bottom, take the first sample
//!   with `v_j > lower_threshold` and the non-empty sample `i` just below it
//!   (which has `v_i ≤ lower_threshold`). The bound is the linear
//!   interpolation `c_i + (θ − v_i)/(v_j − v_i)·(c_j − c_i)` with
//!   `θ = lower_threshold`. If `j` is the lowest sample, the bound is `c_j`
//!   (no extrapolation below the data).
//! * **Upper bound**: scanning down from the top, take the first sample `j`
//!   with `v_j < upper_threshold` and the non-empty sample `i` just above it
//!   (`v_i ≥ upper_threshold`); the bound is
//!   `c_j + (θ' − v_j)/(v_i − v_j)·(c_i − c_j)` with `θ' =
//!   upper_threshold`. If `j` is the highest sample, the bound is `c_j`.
//! * **Thickness** = `upper − lower`, clamped to 0 if they cross. A bound
//!   is `None` when the profile never crosses its threshold (never exceeds
//!   `lower_threshold`, or never drops below `upper_threshold`); the
//!   thickness is then **0** (all the shear is localised beyond the last
//!   sample, at a boundary of the system). An all-empty profile gives both
//!   `None` and thickness 0.
//!
//! With `lower_threshold < upper_threshold` the interpolated bounds can
//! never cross (the clamp is a safeguard for swapped thresholds).
//! Bounds and thickness are in the unit of the bins: y/H (so the thickness
//! is directly h_TBL/H) when the profile is binned in normalised height.

use super::binning::Bins;

/// SPEC default lower velocity threshold v_th / v0 (dimensionless).
pub const DEFAULT_LOWER_THRESHOLD: f64 = 0.1;
/// SPEC default upper velocity threshold v'_th / v0 (dimensionless).
pub const DEFAULT_UPPER_THRESHOLD: f64 = 0.9;

/// TBL boundaries and thickness, in the unit of the bins (y/H by
/// convention). See the module docs for the exact rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TblBounds {
    /// Lower boundary, or `None` if the profile never exceeds the lower
    /// threshold.
    pub lower: Option<f64>,
    /// Upper boundary, or `None` if the profile never drops below the upper
    /// threshold.
    pub upper: Option<f64>,
    /// `max(upper − lower, 0)`; 0 when either bound is `None`.
    pub thickness: f64,
}

/// TBL bounds of the v/v0 profile `profile` (one entry per bin of `bins`,
/// `None` = empty) with thresholds `lower_threshold` (v_th/v0) and
/// `upper_threshold` (v'_th/v0). Entries beyond `bins.count` are ignored.
/// Rule: see the module documentation (first crossing from each end,
/// linear interpolation between neighbouring non-empty bin centres).
pub fn tbl_bounds(
    profile: &[Option<f64>],
    bins: &Bins,
    lower_threshold: f64,
    upper_threshold: f64,
) -> TblBounds {
    let samples = || {
        profile
            .iter()
            .take(bins.count)
            .enumerate()
            .filter_map(|(k, v)| v.filter(|x| x.is_finite()).map(|x| (bins.centre(k), x)))
    };

    let mut lower = None;
    let mut prev: Option<(f64, f64)> = None;
    for (c, v) in samples() {
        if v > lower_threshold {
            lower = Some(match prev {
                Some((cp, vp)) => cp + (lower_threshold - vp) / (v - vp) * (c - cp),
                None => c,
            });
            break;
        }
        prev = Some((c, v));
    }

    let mut upper = None;
    let mut prev: Option<(f64, f64)> = None;
    for (c, v) in samples().rev() {
        if v < upper_threshold {
            upper = Some(match prev {
                Some((cp, vp)) => c + (upper_threshold - v) / (vp - v) * (cp - c),
                None => c,
            });
            break;
        }
        prev = Some((c, v));
    }

    let thickness = match (lower, upper) {
        (Some(l), Some(u)) => (u - l).max(0.0),
        _ => 0.0,
    };
    TblBounds {
        lower,
        upper,
        thickness,
    }
}

/// [`tbl_bounds`] with the SPEC thresholds 0.1 and 0.9.
pub fn tbl_bounds_default(profile: &[Option<f64>], bins: &Bins) -> TblBounds {
    tbl_bounds(
        profile,
        bins,
        DEFAULT_LOWER_THRESHOLD,
        DEFAULT_UPPER_THRESHOLD,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// v/v0 rising linearly from 0 at `a` to 1 at `b`, flat outside.
    fn ramp(y: f64, a: f64, b: f64) -> f64 {
        ((y - a) / (b - a)).clamp(0.0, 1.0)
    }

    fn ramp_profile(bins: &Bins, a: f64, b: f64) -> Vec<Option<f64>> {
        (0..bins.count)
            .map(|k| Some(ramp(bins.centre(k), a, b)))
            .collect()
    }

    #[test]
    fn linear_shear_exact_with_interpolation() {
        // Crossings at a + 0.1(b−a) = 0.34 and a + 0.9(b−a) = 0.66; the two
        // bracketing centres lie on the linear part, where linear
        // interpolation is exact. Error = a few ulp of O(1) arithmetic, so
        // 1e-12 is a safe bound (a bin width is 2.5e-3).
        let bins = Bins::normalised(400);
        let b = tbl_bounds_default(&ramp_profile(&bins, 0.3, 0.7), &bins);
        assert!((b.lower.expect("crosses") - 0.34).abs() < 1e-12);
        assert!((b.upper.expect("crosses") - 0.66).abs() < 1e-12);
        assert!((b.thickness - 0.32).abs() < 1e-12);
    }

    #[test]
    fn kink_between_centres_within_one_bin() {
        // A ramp so steep the threshold segment contains the kink:
        // interpolation is no longer exact but stays within one bin width
        // (the crossing is bracketed by the two centres).
        let bins = Bins::normalised(50);
        let (a, bb) = (0.401, 0.423);
        let b = tbl_bounds_default(&ramp_profile(&bins, a, bb), &bins);
        let w = bins.width();
        assert!((b.lower.expect("crosses") - (a + 0.1 * (bb - a))).abs() < w);
        assert!((b.upper.expect("crosses") - (a + 0.9 * (bb - a))).abs() < w);
        assert!(b.thickness >= 0.0 && b.thickness < (bb - a) + 2.0 * w);
    }

    #[test]
    fn noisy_profile_first_crossing_from_each_end() {
        // 10 bins, centres 0.05, 0.15, ..., 0.95. The lower threshold is
        // crossed upwards at bins 1→2 first (0.0→0.2), then the profile
        // dips again; the upper threshold is crossed (from the top) at
        // bins 8→7 first (0.95→0.5), with more crossings below.
        let bins = Bins::normalised(10);
        let v = [0.0, 0.0, 0.2, 0.05, 0.95, 0.3, 1.0, 0.5, 0.95, 1.0];
        let p: Vec<Option<f64>> = v.iter().map(|&x| Some(x)).collect();
        let b = tbl_bounds_default(&p, &bins);
        // lower: 0.15 + (0.1 − 0)/(0.2 − 0)·0.1 = 0.20
        // upper: 0.75 + (0.9 − 0.5)/(0.95 − 0.5)·0.1 = 0.75 + 0.0888…
        // 1e-12: a few flops of O(1) values.
        assert!((b.lower.expect("crosses") - 0.20).abs() < 1e-12);
        let u = 0.75 + 0.4 / 0.45 * 0.1;
        assert!((b.upper.expect("crosses") - u).abs() < 1e-12);
        assert!((b.thickness - (u - 0.20)).abs() < 1e-12);
    }

    #[test]
    fn empty_bins_are_skipped() {
        // Bins 2 and 3 are empty: interpolation bridges bins 1 and 4.
        let bins = Bins::normalised(10);
        let mut p: Vec<Option<f64>> = vec![Some(0.0); 10];
        p[2] = None;
        p[3] = None;
        p[4] = Some(1.0);
        for x in p.iter_mut().skip(5) {
            *x = Some(1.0);
        }
        let b = tbl_bounds_default(&p, &bins);
        // centres 0.15 (v=0) and 0.45 (v=1): bounds at 0.18 and 0.42.
        assert!((b.lower.expect("crosses") - 0.18).abs() < 1e-12);
        assert!((b.upper.expect("crosses") - 0.42).abs() < 1e-12);
    }

    #[test]
    fn crossed_bounds_give_zero() {
        // Swapped thresholds on a ramp: lower at 0.66, upper at 0.34.
        let bins = Bins::normalised(400);
        let b = tbl_bounds(&ramp_profile(&bins, 0.3, 0.7), &bins, 0.9, 0.1);
        assert!(b.lower.expect("crosses") > b.upper.expect("crosses"));
        assert_eq!(b.thickness, 0.0);
    }

    #[test]
    fn never_crossing_and_edges() {
        let bins = Bins::normalised(4);
        // Nothing moves: lower None, upper = top sample, thickness 0.
        let still = vec![Some(0.0); 4];
        let b = tbl_bounds_default(&still, &bins);
        assert_eq!(b.lower, None);
        assert_eq!(b.upper, Some(bins.centre(3)));
        assert_eq!(b.thickness, 0.0);
        // Everything moves with the top: upper None.
        let b = tbl_bounds_default(&[Some(1.0); 4], &bins);
        assert_eq!(b.lower, Some(bins.centre(0)));
        assert_eq!((b.upper, b.thickness), (None, 0.0));
        // Uniform half-speed: bounds at the outermost centres.
        let b = tbl_bounds_default(&[Some(0.5); 4], &bins);
        assert_eq!(b.lower, Some(bins.centre(0)));
        assert_eq!(b.upper, Some(bins.centre(3)));
        assert!((b.thickness - 0.75).abs() < 1e-15);
        // All empty.
        let b = tbl_bounds_default(&[None, None, None, None], &bins);
        assert_eq!((b.lower, b.upper, b.thickness), (None, None, 0.0));
    }
}
