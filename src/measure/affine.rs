//! The affine (Voigt) estimate of the elastic moduli of a central-force packing: the
//! reference the measured E and ν are judged against.
//!
//! If every pair followed the box's deformation affinely, the stiffness tensor would
//! be C_ijkl = (1/V) Σ_pairs k_t ℓ² n_i n_j n_k n_l (k_t the tangent stiffness of the
//! pair, ℓ its centre distance, n its direction; the terms of the pre-stress are left
//! out, the packing being stress-free). For an isotropic fabric this is λ = μ =
//! Σ k_t ℓ²/(15 V): the Cauchy relation, E_aff = Σ k_t ℓ²/(6 V) and ν_aff = 1/4
//! exactly, the Poisson ratio the model is built for. A disordered packing relaxes
//! non-affinely: the moduli fall below these bounds, shear more than compression, so
//! the measured ν rises above 1/4.

use crate::sim::Simulation;

/// Affine estimate of a periodic packing's elastic constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AffineModuli {
    /// E_aff = Σ k_t ℓ²/(6V) for an isotropic fabric [E].
    pub youngs_modulus: f64,
    /// Affine uniaxial C_xxxx from the actual fabric [E].
    pub c_xxxx: f64,
    /// Affine C_xxyy from the actual fabric [E].
    pub c_xxyy: f64,
    /// Interacting pairs per particle (gap ≤ δ_cut) [-].
    pub coordination: f64,
}

/// The affine moduli of the current state of a periodic packing.
pub fn affine_moduli(sim: &Simulation) -> AffineModuli {
    let p = &sim.particles;
    let (mut sum, mut xxxx, mut xxyy, mut pairs) = (0.0, 0.0, 0.0, 0usize);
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
            pairs += 1;
            let n = d / l;
            let w = k * l * l;
            sum += w;
            xxxx += w * n.x.powi(4);
            xxyy += w * n.x * n.x * n.y * n.y;
        }
    }
    let v = sim.domain.volume();
    AffineModuli {
        youngs_modulus: sum / (6.0 * v),
        c_xxxx: xxxx / v,
        c_xxyy: xxyy / v,
        coordination: 2.0 * pairs as f64 / p.len().max(1) as f64,
    }
}
