//! Pair forces over the neighbour list, and the quantities derived from the same sums
//! (pair potential energy, virial stress).

use super::neighbours::{image, partner};
use super::{chunked_sum, Domain, NeighbourList, Particles};
use crate::model::PairLaw;
use glam::{DMat3, DVec3};
use rayon::prelude::*;

/// Computes the total pair force on every particle: each listed pair once (Newton's
/// third law), slabs of one parity in parallel, then the other. Every particle's force
/// is summed in an order fixed by the list, so the result does not depend on the number
/// of threads.
pub fn compute_forces(
    particles: &mut Particles,
    neighbours: &NeighbourList,
    law: &PairLaw,
    domain: &Domain,
) {
    let pos = &particles.position;
    let vel = &particles.velocity;
    let rad = &particles.radius;
    let dinv = &particles.damping_inv_mass;
    particles
        .force
        .par_iter_mut()
        .for_each(|f| *f = DVec3::ZERO);
    let out = SharedForces(particles.force.as_mut_ptr(), particles.force.len());
    let slabs = &neighbours.slabs;
    let shifts = domain.image_shifts();
    let run_slab = |range: &std::ops::Range<usize>| {
        for i in range.clone() {
            let (xi, vi, ri, qi) = (pos[i], vel[i], rad[i], dinv[i]);
            let mut fi = DVec3::ZERO;
            for &e in neighbours.entries(i) {
                let j = partner(e);
                // The pair's periodic image was fixed at the list build.
                let d = pos[j] - xi + shifts[image(e)];
                let (f_n, c_n, n) = pair_force(law, d, ri, rad[j], qi + dinv[j]);
                let f = (f_n + c_n * (vel[j] - vi).dot(n)) * n;
                fi += f;
                // SAFETY: j lies in this slab or the next one; slabs processed
                // concurrently are two apart, so no other thread touches j.
                unsafe { out.sub(j, f) };
            }
            // SAFETY: i lies in this slab.
            unsafe { out.add(i, fi) };
        }
    };
    if slabs.len() < 2 {
        for s in slabs {
            run_slab(s);
        }
    } else {
        for parity in 0..2 {
            slabs
                .par_iter()
                .skip(parity)
                .step_by(2)
                .for_each(|s| run_slab(s));
        }
    }
}

/// The force array shared by the slab workers; each index is written by one worker at a
/// time (see [`compute_forces`]).
#[derive(Clone, Copy)]
struct SharedForces(*mut DVec3, usize);
unsafe impl Send for SharedForces {}
unsafe impl Sync for SharedForces {}

impl SharedForces {
    #[inline(always)]
    unsafe fn add(&self, i: usize, f: DVec3) {
        assert!(i < self.1);
        *self.0.add(i) += f;
    }
    #[inline(always)]
    unsafe fn sub(&self, i: usize, f: DVec3) {
        assert!(i < self.1);
        *self.0.add(i) -= f;
    }
}

/// The pair force kernel: for the displacement `d` = x_j − x_i, radii `ri`, `rj` and the
/// sum of inverse damping masses `inv_sum` = 1/m_i + 1/m_j (> 0), returns (F_N, c, n):
/// the force on i is (F_N + c·v_N)·n. Beyond the cutoff F_N = c = 0.
///
/// Branch-free (selections, no jumps): whether a listed pair interacts is hard to
/// predict, and a misprediction would cost the whole square-root chain. Equivalent to
/// [`PairLaw::constants`] and [`PairLaw::damping`], arranged to need two square roots
/// and two divisions: with t = 1/√((r_i + r_j)·q), q = inv_sum, k = 2√2 r_eff² t² q and
/// c = 2(1−η)/π · 2^¾ · r_eff · t.
#[inline(always)]
pub fn pair_force(law: &PairLaw, d: DVec3, ri: f64, rj: f64, inv_sum: f64) -> (f64, f64, DVec3) {
    let sum = ri + rj;
    let dist2 = d.length_squared();
    let regular = law.cohesive && sum <= law.max_pair_diameter;
    // Same answer for every pair of a regular material: a well-predicted branch.
    let cutoff = if regular {
        law.fracture_distance
    } else {
        law.constants(ri, rj).cutoff
    };
    let reach = sum + cutoff;
    let inside = (dist2 <= reach * reach) as i64 as f64;
    let inv_dist = 1.0 / dist2.max(f64::MIN_POSITIVE).sqrt();
    let gap = dist2 * inv_dist - sum;
    let elastic_limit = sum * law.strain_at_strength;
    let r_eff = ri.min(rj);
    let t = 1.0 / (sum * inv_sum).sqrt();
    let stiffness = TWO_SQRT_2 * law.youngs_modulus * r_eff * r_eff * t * t * inv_sum;
    let df = law.fracture_distance;
    let elastic = stiffness * gap;
    // Softening; the denominator is guarded for large pairs (δ_f ≤ δ_e), whose cutoff
    // ends the law before this branch is reached.
    let soft = stiffness * elastic_limit * (df - gap) / (df - elastic_limit).max(f64::MIN_POSITIVE);
    let softening = (gap > elastic_limit) as i64 as f64;
    let force = elastic + softening * (soft - elastic);
    let damping = law.damping_factor * TWO_POW_3_4 * law.youngs_modulus.sqrt() * r_eff * t;
    (force * inside, damping * inside, d * inv_dist)
}

const TWO_SQRT_2: f64 = 2.0 * std::f64::consts::SQRT_2;
/// 2^(3/4) = √(2√2).
const TWO_POW_3_4: f64 = 1.681_792_830_507_429;

/// Total pair potential energy Σ_pairs U(δ) [E·L³].
pub fn pair_potential_energy(
    particles: &Particles,
    neighbours: &NeighbourList,
    law: &PairLaw,
    domain: &Domain,
) -> f64 {
    let p = particles;
    chunked_sum(0..p.len(), 0.0, |i| {
        let mut u = 0.0;
        for j in neighbours.partners(i) {
            let d = domain.minimum_image(p.position[j] - p.position[i]);
            let gap = d.length() - p.radius[i] - p.radius[j];
            u += law.constants(p.radius[i], p.radius[j]).potential(gap);
        }
        u
    })
}

/// Contact (virial) stress of the elastic pair forces over `volume`, tension positive [E]:
/// σ = −(1/V) Σ_pairs f_j ⊗ r_ij, with r_ij = x_j − x_i and f_j the force on j from i.
/// Damping and kinetic terms are left out: this is the quasi-static stress of a packing
/// at rest.
pub fn virial_stress(
    particles: &Particles,
    neighbours: &NeighbourList,
    law: &PairLaw,
    domain: &Domain,
    volume: f64,
) -> DMat3 {
    let p = particles;
    let sum = chunked_sum(0..p.len(), DMat3::ZERO, |i| {
        let mut s = DMat3::ZERO;
        for j in neighbours.partners(i) {
            let d = domain.minimum_image(p.position[j] - p.position[i]);
            let dist = d.length();
            let gap = dist - p.radius[i] - p.radius[j];
            let f_n = law.constants(p.radius[i], p.radius[j]).force(gap);
            if f_n != 0.0 {
                // Force on j from i is −F_N n (attraction pulls j towards i).
                let n = d / dist;
                let f_j = -f_n * n;
                s += DMat3::from_cols(f_j * d.x, f_j * d.y, f_j * d.z);
            }
        }
        s
    });
    // Each pair appears once. A repulsive contact pushes j along +r, so f_j ⊗ r is
    // positive and the (compressive) stress negative.
    sum * (-1.0 / volume)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{LargePairRule, Material};

    /// The fast kernel agrees with the reference law (constants + damping) to round-off
    /// in every branch.
    #[test]
    fn kernel_matches_the_reference_law() {
        for (gamma, rule) in [
            (3.125e-5, LargePairRule::Strength),
            (1.5625e-5, LargePairRule::Strength),
            (1.5625e-5, LargePairRule::Energy),
            (1.5625e-5, LargePairRule::Range),
        ] {
            let law = PairLaw::new(&Material::new(0.1, gamma, 0.9, rule).unwrap());
            let (ri, rj) = (0.0051, 0.0043);
            let (mi, mj) = (2.1e-6, 7.0e-7);
            let c = law.constants(ri, rj);
            for s in 0..400 {
                let gap = -3e-4 + 2e-3 * s as f64 / 400.0;
                if (gap - c.cutoff).abs() < 1e-12 {
                    continue; // exactly at the cut: either side is right to round-off
                }
                let d = DVec3::new(0.3, -0.8, 0.2).normalize() * (ri + rj + gap);
                let (f, damp, n) = pair_force(&law, d, ri, rj, 1.0 / mi + 1.0 / mj);
                let expected_force = c.force(gap);
                match gap > c.cutoff {
                    true => assert_eq!((f, damp), (0.0, 0.0), "gap {gap}"),
                    false => {
                        let scale = c.peak_force();
                        assert!(
                            (f - expected_force).abs() < 1e-12 * scale,
                            "gap {gap}: {f} vs {expected_force}"
                        );
                        let ref_damp = law.damping(c.stiffness, 1.0 / mi, 1.0 / mj);
                        assert!((damp - ref_damp).abs() < 1e-12 * ref_damp);
                        assert!((n - d.normalize()).length() < 1e-15);
                    }
                }
            }
        }
    }
}
