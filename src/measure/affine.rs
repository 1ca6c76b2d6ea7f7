//! The affine (Voigt) estimate of the elastic moduli of a packing: the reference the
//! measured E and ν are judged against.
//!
//! If every pair followed the box's deformation affinely, the stiffness tensor would
//! be C_ijkl = (1/V) Σ_pairs ℓ² [(k_n − k_s) n_i n_j n_k n_l + k_s δ_ik n_j n_l] (k_n the
//! normal tangent stiffness of the pair, k_s its tangential spring stiffness, 0 under
//! the normal-only law, ℓ its centre distance, n its direction; the terms of the
//! pre-stress are left out, the packing being stress-free). For an isotropic fabric
//! this is λ = Σ (k_n − k_s) ℓ²/(15 V), μ = Σ (k_n − k_s) ℓ²/(15 V) + Σ k_s ℓ²/(6 V),
//! and ν_aff = (k_n − k_s)/(4 k_n + k_s) for a single ratio k_s/k_n: 1/4 without
//! tangential springs (the Cauchy relation, E_aff = Σ k_n ℓ²/(6 V)), and exactly the ν of
//! the 2022 law with its A_t/A_n = (1 − 4ν)/(1 + ν). A disordered packing relaxes
//! non-affinely: the moduli fall below these bounds, shear more than compression, so
//! the measured ν rises above ν_aff.

use crate::sim::Simulation;

/// Affine estimate of a periodic packing's elastic constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AffineModuli {
    /// E_aff = μ(3λ + 2μ)/(λ + μ) for an isotropic fabric \[E\].
    pub youngs_modulus: f64,
    /// ν_aff = λ/(2(λ + μ)) for an isotropic fabric [-].
    pub poisson_ratio: f64,
    /// μ_aff for an isotropic fabric \[E\].
    pub shear_modulus: f64,
    /// Affine uniaxial C_xxxx from the actual fabric \[E\].
    pub c_xxxx: f64,
    /// Affine C_xxyy from the actual fabric \[E\].
    pub c_xxyy: f64,
    /// Interacting pairs per particle (gap ≤ δ_cut) [-].
    pub coordination: f64,
}

/// The affine moduli of the current state of a periodic packing.
pub fn affine_moduli(sim: &Simulation) -> AffineModuli {
    let p = &sim.particles;
    let (mut normal, mut tangential) = (0.0, 0.0);
    let (mut xxxx, mut xxyy, mut pairs) = (0.0, 0.0, 0usize);
    let shifts = sim.domain.image_shifts();
    for i in 0..p.len() {
        for (j, d) in sim
            .neighbours
            .partner_displacements(i, &p.position, &shifts)
        {
            let l = d.length();
            let gap = l - p.radius[i] - p.radius[j];
            let c = sim.law.constants(p.radius[i], p.radius[j]);
            let k = if gap > c.cutoff {
                continue;
            } else if gap <= c.elastic_limit {
                c.stiffness
            } else {
                -c.softening_slope
            };
            let (ri, rj) = (p.radius[i], p.radius[j]);
            let q = p.damping_inv_mass[i] + p.damping_inv_mass[j];
            let ks = match sim.law.is_tangential() {
                true => {
                    sim.law
                        .tangential_constants(ri + rj, ri.min(rj), q)
                        .stiffness
                }
                false => 0.0,
            };
            pairs += 1;
            let n = d / l;
            let (w, ws) = (k * l * l, ks * l * l);
            normal += w;
            tangential += ws;
            xxxx += (w - ws) * n.x.powi(4) + ws * n.x * n.x;
            xxyy += (w - ws) * n.x * n.x * n.y * n.y;
        }
    }
    let v = sim.domain.volume();
    let lambda = (normal - tangential) / (15.0 * v);
    let mu = lambda + tangential / (6.0 * v);
    AffineModuli {
        youngs_modulus: mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu),
        poisson_ratio: lambda / (2.0 * (lambda + mu)),
        shear_modulus: mu,
        c_xxxx: xxxx / v,
        c_xxyy: xxyy / v,
        coordination: 2.0 * pairs as f64 / p.len().max(1) as f64,
    }
}
