//! The eigenvector of the largest eigenvalue of a small symmetric matrix, by cyclic
//! Jacobi rotations (deterministic: a fixed sweep order, no randomness). Used by the
//! rigid-motion fit ([`super::rigid_motion`]) on Horn's 4×4 quaternion matrix. Not
//! public API.

/// Largest eigenvalue of the symmetric 4×4 matrix `a` (row-major, only symmetric input
/// is meaningful) and a unit eigenvector of it. Ties between equal largest eigenvalues
/// go to the lower index, so the answer depends only on the matrix. None for non-finite
/// input.
pub(crate) fn largest_eigenpair4(a: [[f64; 4]; 4]) -> Option<(f64, [f64; 4])> {
    if a.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    let mut m = a;
    let mut v = [[0.0; 4]; 4];
    for (k, row) in v.iter_mut().enumerate() {
        row[k] = 1.0;
    }
    let scale = m.iter().flatten().fold(0.0_f64, |s, x| s.max(x.abs()));
    if scale == 0.0 {
        return Some((0.0, [1.0, 0.0, 0.0, 0.0]));
    }
    // Jacobi converges quadratically; 64 sweeps is far beyond what a 4×4 needs.
    for _ in 0..64 {
        let off: f64 = (0..4)
            .flat_map(|p| (p + 1..4).map(move |q| (p, q)))
            .map(|(p, q)| m[p][q] * m[p][q])
            .sum();
        if off.sqrt() <= 1e-15 * scale {
            break;
        }
        for p in 0..4 {
            for q in p + 1..4 {
                if m[p][q].abs() <= 1e-300 {
                    continue;
                }
                // Rotation in the (p, q) plane that zeroes m[p][q].
                let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for row in &mut m {
                    let (mkp, mkq) = (row[p], row[q]);
                    row[p] = c * mkp - s * mkq;
                    row[q] = s * mkp + c * mkq;
                }
                let (mp, mq) = (m[p], m[q]);
                m[p] = std::array::from_fn(|k| c * mp[k] - s * mq[k]);
                m[q] = std::array::from_fn(|k| s * mp[k] + c * mq[k]);
                for row in &mut v {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    let mut best = 0;
    for k in 1..4 {
        if m[k][k] > m[best][best] {
            best = k;
        }
    }
    let vector = [v[0][best], v[1][best], v[2][best], v[3][best]];
    Some((m[best][best], vector))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_largest_eigenpair() {
        // A = Q diag(3, −1, 0.5, 2) Qᵀ with Q a product of two plane rotations: the
        // answer is 3 and Q's first column. Jacobi on a 4×4 is exact to a few ulp of
        // the largest |entry|: 1e-12.
        let (c1, s1) = (0.6_f64, 0.8_f64);
        let (c2, s2) = (0.28_f64, 0.96_f64);
        let mut q = [[0.0; 4]; 4];
        // Rotation (0,1) by (c1, s1) then (0,2)·(2,3) mixes.
        let r1 = [
            [c1, -s1, 0.0, 0.0],
            [s1, c1, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let r2 = [
            [c2, 0.0, 0.0, -s2],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [s2, 0.0, 0.0, c2],
        ];
        for i in 0..4 {
            for j in 0..4 {
                q[i][j] = (0..4).map(|k| r2[i][k] * r1[k][j]).sum();
            }
        }
        let d = [3.0, -1.0, 0.5, 2.0];
        let mut a = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                a[i][j] = (0..4).map(|k| q[i][k] * d[k] * q[j][k]).sum();
            }
        }
        let (lambda, v) = largest_eigenpair4(a).unwrap();
        assert!((lambda - 3.0).abs() < 1e-12, "{lambda}");
        let dot: f64 = (0..4).map(|k| v[k] * q[k][0]).sum();
        assert!((dot.abs() - 1.0).abs() < 1e-12, "{dot}");
        assert!(largest_eigenpair4([[f64::NAN; 4]; 4]).is_none());
        assert_eq!(largest_eigenpair4([[0.0; 4]; 4]).unwrap().0, 0.0);
    }
}
