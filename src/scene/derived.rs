//! Quantities derived from a scene configuration without building it (`thirdbody check`).

use super::{scene_time_step, size_distribution, Footprint, SceneError};
use crate::config::SceneConfig;
use crate::model::large_pair_fraction;
use rand::SeedableRng;

/// Nominal throughput used for wall-time estimates: particle-steps per second on a
/// 2-core machine (measured with `thirdbody bench` on the paper's system: 1.0e7 with 2
/// threads, see docs/performance.md; the normal-only law).
pub const NOMINAL_PARTICLE_STEPS_PER_SECOND: f64 = 1.0e7;

/// A step under the full 2022 law (ν < 0.25) over one under the normal-only law, on
/// the paper's system: 1.8–1.96 measured with `thirdbody bench` on one core
/// (2026-12-22, README "The model in brief") [-].
pub const TANGENTIAL_COST: f64 = 2.0;

/// Derived quantities of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Derived {
    /// Critical length d* = 32γE/σ_m² \[L\].
    pub critical_length: f64,
    /// Surface energy γ [E·L].
    pub surface_energy: f64,
    /// Validity limit d_m = 4γE/σ_m² \[L\].
    pub max_pair_diameter: f64,
    /// δ_e of two particles of diameter d0 \[L\].
    pub elastic_limit_d0: f64,
    /// δ_f = 4γ/σ_m \[L\].
    pub fracture_distance: f64,
    /// Fraction of size pairs with r_i + r_j > d_m (large-pair rule applies) [-].
    pub large_pair_fraction: f64,
    /// Time step [L/√(E/ρ)].
    pub dt: f64,
    /// Particle count (estimated from the target solid fraction for packings).
    pub particles: u64,
    /// Estimated memory of the particles and their neighbour list \[bytes\]
    /// ([`Footprint::bytes`]).
    pub memory: f64,
    /// Steps of the run.
    pub steps: u64,
    /// Steps between frames.
    pub frame_steps: u64,
    /// Estimated wall time of the run at the nominal throughput \[s\].
    pub estimated_seconds: f64,
}

impl Derived {
    /// Computes the derived quantities.
    pub fn of(config: &SceneConfig) -> Result<Derived, SceneError> {
        let material = config.material()?;
        let dt = scene_time_step(config)?;
        let footprint = Footprint::of(config)?;
        let (steps, frame_steps) = (footprint.run_steps, footprint.frame_steps);
        let d0 = config.particles.diameter;
        // Radii sample for counts and the large-pair fraction.
        let radii: Vec<f64> = if config.particle.is_empty() {
            let sizes = size_distribution(config);
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(config.seed);
            (0..4000).map(|_| 0.5 * sizes.sample(&mut rng)).collect()
        } else {
            config.particle.iter().map(|p| p.radius).collect()
        };
        let particles = footprint.particles;
        Ok(Derived {
            critical_length: material.critical_length(),
            surface_energy: material.surface_energy,
            max_pair_diameter: material.max_pair_diameter(),
            elastic_limit_d0: material.elastic_distance(d0),
            fracture_distance: material.fracture_distance(),
            large_pair_fraction: large_pair_fraction(&radii, material.max_pair_diameter()),
            dt,
            particles,
            memory: footprint.bytes,
            steps,
            frame_steps,
            estimated_seconds: particles as f64 * steps as f64 / NOMINAL_PARTICLE_STEPS_PER_SECOND
                * if material.is_tangential() {
                    TANGENTIAL_COST
                } else {
                    1.0
                },
        })
    }
}
