//! Least-squares rigid motion of a set of points over a window: translation and a
//! finite rotation, fitted exactly (Horn's quaternion method, the closed-form
//! Kabsch/Procrustes solution), not linearised as ω × r. A rolling aggregate turns by
//! ~0.4 rad over the wear window; a linear fit would misread that as strain.
//!
//! Points are given by their offsets from a reference point at the start of the window
//! \[L\] and their displacements over the window \[L\]; the motion maps the offset r to
//! r + t + (R − I) r.

use super::symmetric_eigen::largest_eigenpair4;
use glam::{DQuat, DVec3};

/// A rigid motion about a reference point: x − o ↦ R (x − o) + t, o the reference
/// point at the start of the window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidMotion {
    /// The rotation R, a unit quaternion with w ≥ 0 [-].
    pub rotation: DQuat,
    /// Displacement of the reference point \[L\].
    pub translation: DVec3,
}

impl RigidMotion {
    /// No motion.
    pub const IDENTITY: RigidMotion = RigidMotion {
        rotation: DQuat::IDENTITY,
        translation: DVec3::ZERO,
    };

    /// A pure translation by `t` \[L\].
    pub fn translation(t: DVec3) -> Self {
        RigidMotion {
            rotation: DQuat::IDENTITY,
            translation: t,
        }
    }

    /// The displacement \[L\] of the point that was at offset `r` \[L\] from the reference
    /// point at the start of the window.
    pub fn displacement_at(&self, r: DVec3) -> DVec3 {
        self.translation + self.rotation * r - r
    }

    /// Rotation angle in [0, π] \[rad\].
    pub fn angle(&self) -> f64 {
        let q = self.rotation;
        2.0 * DVec3::new(q.x, q.y, q.z).length().atan2(q.w.abs())
    }

    /// Rotation vector: unit axis × angle (right-handed) \[rad\].
    pub fn rotation_vector(&self) -> DVec3 {
        let q = if self.rotation.w < 0.0 {
            -self.rotation
        } else {
            self.rotation
        };
        let v = DVec3::new(q.x, q.y, q.z);
        let s = v.length();
        if s == 0.0 {
            DVec3::ZERO
        } else {
            v * (2.0 * s.atan2(q.w) / s)
        }
    }
}

/// A fitted motion and how well it fits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidFit {
    /// The least-squares rigid motion.
    pub motion: RigidMotion,
    /// Root-mean-square distance between the moved points and where they went \[L\].
    pub rms: f64,
    /// Root-mean-square distance of the points from their centroid at the start (the
    /// radius of gyration of the point set) \[L\].
    pub gyration_radius: f64,
}

/// Fits the rigid motion that best takes each point `start[k]` (offset from the
/// reference point at the start of the window) to `start[k] + displacement[k]`, all
/// points weighted alike. Exact for any rotation angle. With fewer than three points,
/// or points on a line, the rotation about the line is undetermined and the fit picks
/// one (the residual is unaffected). None for empty, mismatched or non-finite input.
pub fn fit_rigid_motion(start: &[DVec3], displacement: &[DVec3]) -> Option<RigidFit> {
    let n = start.len();
    if n == 0 || displacement.len() != n {
        return None;
    }
    let inv = 1.0 / n as f64;
    let a_mean = start.iter().sum::<DVec3>() * inv;
    let b_mean = start
        .iter()
        .zip(displacement)
        .map(|(a, u)| *a + *u)
        .sum::<DVec3>()
        * inv;
    // Cross-covariance S_ij = Σ a'_i b'_j of the centred point sets.
    let mut s = [[0.0; 3]; 3];
    for (a, u) in start.iter().zip(displacement) {
        let pa = *a - a_mean;
        let pb = *a + *u - b_mean;
        let (pa, pb) = (pa.to_array(), pb.to_array());
        for i in 0..3 {
            for j in 0..3 {
                s[i][j] += pa[i] * pb[j];
            }
        }
    }
    let [[sxx, sxy, sxz], [syx, syy, syz], [szx, szy, szz]] = s;
    // Horn (1987): the unit quaternion maximising Σ b'·R a' is the eigenvector of the
    // largest eigenvalue of this symmetric matrix (order w, x, y, z).
    let horn = [
        [sxx + syy + szz, syz - szy, szx - sxz, sxy - syx],
        [syz - szy, sxx - syy - szz, sxy + syx, szx + sxz],
        [szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy],
        [sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz],
    ];
    let (_, q) = largest_eigenpair4(horn)?;
    let mut rotation = DQuat::from_xyzw(q[1], q[2], q[3], q[0]).normalize();
    if rotation.w < 0.0 {
        rotation = -rotation;
    }
    if !rotation.is_finite() {
        return None;
    }
    let mut misfit = 0.0;
    let mut spread = 0.0;
    for (a, u) in start.iter().zip(displacement) {
        let pa = *a - a_mean;
        let pb = *a + *u - b_mean;
        misfit += (rotation * pa - pb).length_squared();
        spread += pa.length_squared();
    }
    let motion = RigidMotion {
        rotation,
        translation: b_mean - rotation * a_mean,
    };
    Some(RigidFit {
        motion,
        rms: (misfit * inv).sqrt(),
        gyration_radius: (spread * inv).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_rng::TestRng;

    fn cloud(rng: &mut TestRng, n: usize, size: f64) -> Vec<DVec3> {
        (0..n)
            .map(|_| {
                DVec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * size
                    - DVec3::splat(0.5 * size)
            })
            .collect()
    }

    #[test]
    fn recovers_a_large_finite_rotation_exactly() {
        // 0.45 rad about an oblique axis plus a translation: exact data, so the fit is
        // exact to rounding (offsets ~1e-2 L: 1e-15 L of misfit is a few ulp).
        let mut rng = TestRng(7);
        let start = cloud(&mut rng, 13, 0.02);
        let axis = DVec3::new(0.2, -0.1, 1.0).normalize();
        let q = DQuat::from_axis_angle(axis, 0.45);
        let t = DVec3::new(0.01, -0.002, 0.0005);
        let u: Vec<DVec3> = start.iter().map(|&r| t + q * r - r).collect();
        let fit = fit_rigid_motion(&start, &u).unwrap();
        assert!(fit.rms < 1e-15, "rms {}", fit.rms);
        let w = fit.motion.rotation_vector();
        assert!((w - axis * 0.45).length() < 1e-13, "{w}");
        assert!((fit.motion.angle() - 0.45).abs() < 1e-13);
        assert!((fit.motion.translation - t).length() < 1e-15);
        for (&r, &ur) in start.iter().zip(&u) {
            assert!((fit.motion.displacement_at(r) - ur).length() < 1e-15);
        }
    }

    #[test]
    fn the_misfit_of_a_simple_shear_is_what_the_rotation_cannot_take() {
        // Simple shear u_x = γ y on a symmetric planar cross (±h along x and y): the
        // best rotation is γ/2 for small γ and the misfit is the pure strain's,
        // rms = (γ/2)·h·√(4/5) for the 5 points (centre included), up to O(γ²).
        let h = 0.01;
        let start = [
            DVec3::ZERO,
            DVec3::X * h,
            -DVec3::X * h,
            DVec3::Y * h,
            -DVec3::Y * h,
        ];
        let gamma = 1e-3;
        let u: Vec<DVec3> = start.iter().map(|r| DVec3::X * gamma * r.y).collect();
        let fit = fit_rigid_motion(&start, &u).unwrap();
        let expected = 0.5 * gamma * h * (4.0_f64 / 5.0).sqrt();
        assert!((fit.rms - expected).abs() < 1e-3 * expected, "{}", fit.rms);
        assert!((fit.motion.rotation_vector().z + 0.5 * gamma).abs() < 1e-3 * gamma);
    }

    #[test]
    fn refuses_bad_input() {
        assert!(fit_rigid_motion(&[], &[]).is_none());
        assert!(fit_rigid_motion(&[DVec3::ZERO], &[]).is_none());
        assert!(fit_rigid_motion(&[DVec3::X], &[DVec3::NAN]).is_none());
        // One point: a pure translation.
        let f = fit_rigid_motion(&[DVec3::X], &[DVec3::Y]).unwrap();
        assert_eq!(f.rms, 0.0);
        assert!((f.motion.displacement_at(DVec3::X) - DVec3::Y).length() < 1e-15);
    }
}
