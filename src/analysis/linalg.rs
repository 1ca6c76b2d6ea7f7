//! Tiny dense linear solver for the small normal-equation systems of the
//! Savitzky–Golay and Gaussian fits (n ≤ ~10). Not public API.

/// Solves `A x = b` in place by Gaussian elimination with partial
/// pivoting. `a` is `n × n` row-major (destroyed), `b` has length `n` and
/// receives `x`. Returns `false` (leaving `b` unspecified) when the slices
/// have the wrong size or the matrix is numerically singular: a pivot
/// smaller than `n · ε · max|A|`, or non-finite entries.
pub(crate) fn solve_in_place(a: &mut [f64], b: &mut [f64], n: usize) -> bool {
    if a.len() != n * n || b.len() != n {
        return false;
    }
    let scale = a.iter().fold(0.0_f64, |m, &x| m.max(x.abs()));
    if !scale.is_finite() || scale == 0.0 {
        return false;
    }
    let tiny = n as f64 * f64::EPSILON * scale;
    for col in 0..n {
        // Partial pivoting: largest |a[row][col]| at or below the diagonal.
        let mut piv = col;
        for row in col + 1..n {
            if a[row * n + col].abs() > a[piv * n + col].abs() {
                piv = row;
            }
        }
        let p = a[piv * n + col];
        if p.is_nan() || p.abs() <= tiny {
            return false;
        }
        if piv != col {
            for k in 0..n {
                a.swap(piv * n + k, col * n + k);
            }
            b.swap(piv, col);
        }
        for row in col + 1..n {
            let f = a[row * n + col] / p;
            if f != 0.0 {
                for k in col..n {
                    a[row * n + k] -= f * a[col * n + k];
                }
                b[row] -= f * b[col];
            }
        }
    }
    for row in (0..n).rev() {
        let mut s = b[row];
        for k in row + 1..n {
            s -= a[row * n + k] * b[k];
        }
        b[row] = s / a[row * n + row];
    }
    b.iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_pivoting_system() {
        // Zero leading pivot forces a row swap. Exact integer solution; a
        // 3×3 elimination loses at most a few ulp: 1e-14.
        let mut a = [0.0, 2.0, 1.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0];
        let mut b = [5.0, 5.0, 12.0]; // x = (1, 1, 3)
        assert!(solve_in_place(&mut a, &mut b, 3));
        for (x, e) in b.iter().zip([1.0, 1.0, 3.0]) {
            assert!((x - e).abs() < 1e-14);
        }
    }

    #[test]
    fn rejects_singular_and_bad_sizes() {
        let mut a = [1.0, 2.0, 2.0, 4.0];
        let mut b = [1.0, 2.0];
        assert!(!solve_in_place(&mut a, &mut b, 2));
        let mut a = [1.0; 3];
        assert!(!solve_in_place(&mut a, &mut b, 2));
    }
}
