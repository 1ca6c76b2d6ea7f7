//! Savitzky–Golay smoothing (SPEC §6: display copy of the density profile,
//! order 3, window 7).
//!
//! Coefficients come from the least-squares fit of a polynomial of degree
//! `order` to `window` equally spaced samples (offsets `−h..=h`, `h =
//! (window − 1)/2`), solved through the small normal equations. Edges are
//! handled like scipy's `mode = "interp"`: the polynomial fitted to the
//! first (last) `window` samples is evaluated at the first (last) `h`
//! positions. Smoothing is in sample index; the data unit is preserved.

use super::linalg::solve_in_place;
use std::fmt;

/// Why a Savitzky–Golay filter cannot be applied.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SgError {
    /// The window length is even (it must be odd, ≥ 1).
    EvenWindow,
    /// `order ≥ window`: the fit is not a least-squares smoothing.
    OrderTooHigh,
    /// The data are shorter than the window (no full window to fit).
    DataShorterThanWindow,
    /// The normal equations are numerically singular (very large windows
    /// with high orders).
    Singular,
}

impl fmt::Display for SgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            SgError::EvenWindow => "Savitzky-Golay window must be odd",
            SgError::OrderTooHigh => "Savitzky-Golay order must be below the window",
            SgError::DataShorterThanWindow => "data shorter than the Savitzky-Golay window",
            SgError::Singular => "singular Savitzky-Golay normal equations",
        };
        f.write_str(s)
    }
}

impl std::error::Error for SgError {}

/// Weights `w` (length `window`) such that `Σ_j w_j · data[start + j]` is
/// the value at offset `x0` (in samples, relative to the window centre) of
/// the degree-`order` least-squares polynomial through the window.
/// `x0 = 0` gives the classic interior coefficients, e.g. order 3,
/// window 7 → (−2, 3, 6, 7, 6, 3, −2)/21.
///
/// Offsets are scaled by `1/h` to keep the normal matrix well conditioned:
/// `w = A (AᵀA)⁻¹ e(x0)` with `A_jk = t_j^k`, `t_j = (j − h)/h`, `e_k =
/// (x0/h)^k`.
pub fn savitzky_golay_coefficients(
    order: usize,
    window: usize,
    x0: f64,
) -> Result<Vec<f64>, SgError> {
    if window.is_multiple_of(2) {
        return Err(SgError::EvenWindow);
    }
    if order >= window {
        return Err(SgError::OrderTooHigh);
    }
    let h = (window - 1) / 2;
    if h == 0 {
        return Ok(vec![1.0]); // window 1, order 0: identity
    }
    let hs = h as f64;
    let t: Vec<f64> = (0..window).map(|j| (j as f64 - hs) / hs).collect();
    let m = order + 1;
    // Normal matrix N_kl = Σ_j t_j^(k+l).
    let mut moments = vec![0.0; 2 * order + 1];
    for &tj in &t {
        let mut p = 1.0;
        for mo in moments.iter_mut() {
            *mo += p;
            p *= tj;
        }
    }
    let mut n = vec![0.0; m * m];
    for k in 0..m {
        for l in 0..m {
            n[k * m + l] = moments[k + l];
        }
    }
    let tx = x0 / hs;
    let mut b: Vec<f64> = (0..m).map(|k| tx.powi(k as i32)).collect();
    if !solve_in_place(&mut n, &mut b, m) {
        return Err(SgError::Singular);
    }
    Ok(t.iter()
        .map(|&tj| {
            let mut p = 1.0;
            let mut s = 0.0;
            for bk in &b {
                s += bk * p;
                p *= tj;
            }
            s
        })
        .collect())
}

/// Savitzky–Golay smoothed copy of `data` (same unit, same length), with
/// polynomial degree `order` and odd `window`; edges by polynomial
/// interpolation of the first/last window (scipy `mode = "interp"`).
///
/// Errors (never a partial result): even window, `order ≥ window`, data
/// shorter than the window ([`SgError::DataShorterThanWindow`]; the caller
/// may then choose to display the raw data), or singular normal equations.
pub fn savitzky_golay(data: &[f64], order: usize, window: usize) -> Result<Vec<f64>, SgError> {
    let centre = savitzky_golay_coefficients(order, window, 0.0)?;
    let n = data.len();
    if n < window {
        return Err(SgError::DataShorterThanWindow);
    }
    let h = (window - 1) / 2;
    let mut out = vec![0.0; n];
    let dot = |w: &[f64], start: usize| -> f64 {
        w.iter()
            .zip(&data[start..start + window])
            .map(|(a, b)| a * b)
            .sum()
    };
    for (i, o) in out.iter_mut().enumerate().take(n - h).skip(h) {
        *o = dot(&centre, i - h);
    }
    for i in 0..h {
        let x0 = i as f64 - h as f64; // offset in the first window
        let w = savitzky_golay_coefficients(order, window, x0)?;
        out[i] = dot(&w, 0);
        // Mirror position in the last window: offset −x0.
        let w = savitzky_golay_coefficients(order, window, -x0)?;
        out[n - 1 - i] = dot(&w, n - window);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classic_order3_window7() {
        // Solving a 4×4 well-conditioned system: coefficients are exact to
        // a few ulp of O(0.1) values; 1e-12 as required.
        let w = savitzky_golay_coefficients(3, 7, 0.0).expect("valid");
        let expect = [-2.0, 3.0, 6.0, 7.0, 6.0, 3.0, -2.0];
        for (a, e) in w.iter().zip(expect) {
            assert!((a - e / 21.0).abs() < 1e-12);
        }
    }

    #[test]
    fn classic_order2_window5_and_moving_average() {
        // (−3, 12, 17, 12, −3)/35 and order 0 = flat moving average.
        let w = savitzky_golay_coefficients(2, 5, 0.0).expect("valid");
        for (a, e) in w.iter().zip([-3.0, 12.0, 17.0, 12.0, -3.0]) {
            assert!((a - e / 35.0).abs() < 1e-12);
        }
        let w = savitzky_golay_coefficients(0, 5, 0.0).expect("valid");
        assert!(w.iter().all(|a| (a - 0.2).abs() < 1e-14));
    }

    #[test]
    fn cubic_reproduced_everywhere() {
        // A degree-3 fit reproduces a cubic exactly, edges included. Values
        // reach ~10⁴; weights are O(1) with ~10 terms, so the error is a few
        // ulp of the largest term: 1e-9 relative is very safe.
        let f = |x: f64| 2.0 - 0.5 * x + 0.03 * x * x - 0.001 * x * x * x;
        let data: Vec<f64> = (0..60).map(|i| f(i as f64 * 0.7 - 10.0)).collect();
        let s = savitzky_golay(&data, 3, 7).expect("valid");
        for (a, b) in s.iter().zip(&data) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0), "{a} vs {b}");
        }
        // Same with a larger window and order 4 (still contains cubics).
        let s = savitzky_golay(&data, 4, 11).expect("valid");
        for (a, b) in s.iter().zip(&data) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0));
        }
    }

    #[test]
    fn edges_match_polynomial_fit_of_first_window() {
        // Edge value = fitted polynomial of the first window at its start.
        let data = [0.0, 1.0, 0.0, 2.0, 0.0, 1.0, 5.0, 3.0];
        let s = savitzky_golay(&data, 1, 5).expect("valid");
        // Linear fit of (−2..2 → 0,1,0,2,0): mean 0.6, slope 0.1 → f(−2) = 0.4.
        assert!((s[0] - 0.4).abs() < 1e-12);
        assert!((s[1] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn errors() {
        assert_eq!(savitzky_golay(&[1.0; 10], 3, 6), Err(SgError::EvenWindow));
        assert_eq!(savitzky_golay(&[1.0; 10], 7, 7), Err(SgError::OrderTooHigh));
        assert_eq!(
            savitzky_golay(&[1.0; 5], 3, 7),
            Err(SgError::DataShorterThanWindow)
        );
        assert_eq!(savitzky_golay(&[1.0, 2.0], 0, 1), Ok(vec![1.0, 2.0]));
    }
}
