//! Struct-of-arrays particle state.

use glam::DVec3;

/// Body index of a particle that belongs to no rigid body.
pub const FREE: u8 = u8::MAX;

/// Particle state, one array per field (struct of arrays). Index order may change when
/// the simulation sorts particles spatially; `id` keeps each particle's original index.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Particles {
    /// Centre positions \[L\].
    pub position: Vec<DVec3>,
    /// Velocities [√(E/ρ)].
    pub velocity: Vec<DVec3>,
    /// Total pair force of the last force evaluation [E·L²].
    pub force: Vec<DVec3>,
    /// Radii \[L\].
    pub radius: Vec<f64>,
    /// Masses ρ·(4/3)πr³ [ρ·L³].
    pub mass: Vec<f64>,
    /// Inverse of the mass used in the pair damping: 1/m for a free particle, 1/M for a
    /// particle of a moving rigid body of total mass M, 0 for a fixed body [1/(ρL³)].
    pub damping_inv_mass: Vec<f64>,
    /// Height y of the particle at the start of the run \[L\] (colouring, mixing).
    pub initial_height: Vec<f64>,
    /// Rigid body index, or [`FREE`].
    pub body: Vec<u8>,
    /// Stable identifier: the particle's index when the scene was built.
    pub id: Vec<u32>,
    /// Spin u = r ω: the surface velocity of each particle's rotation [√(E/ρ)] (ω the
    /// angular velocity [√(E/ρ)/L]). Empty when the pair law has no tangential part
    /// (ν = 1/4): particles then do not rotate.
    pub spin: Vec<DVec3>,
    /// Torque over radius τ/r of the last force evaluation [E·L²] (the spin changes at
    /// the rate spin_force/((2/5) m); rigid-body particles do not rotate, theirs is not
    /// used); empty with [`Particles::spin`].
    pub spin_force: Vec<DVec3>,
}

impl Particles {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.position.len()
    }

    /// True when there is no particle.
    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }

    /// Appends a free particle of density `density` \[ρ\].
    pub fn push(&mut self, position: DVec3, velocity: DVec3, radius: f64, density: f64) {
        let mass = density * 4.0 / 3.0 * std::f64::consts::PI * radius * radius * radius;
        self.id.push(self.position.len() as u32);
        self.position.push(position);
        self.velocity.push(velocity);
        self.force.push(DVec3::ZERO);
        self.radius.push(radius);
        self.mass.push(mass);
        self.damping_inv_mass.push(1.0 / mass);
        self.initial_height.push(position.y);
        self.body.push(FREE);
    }

    /// Reorders every array so that new index k holds old particle `order[k]`.
    pub fn permute(&mut self, order: &[usize]) {
        debug_assert_eq!(order.len(), self.len());
        fn apply<T: Copy + Send + Sync>(v: &mut Vec<T>, order: &[usize]) {
            use rayon::prelude::*;
            let tmp: Vec<T> = order.par_iter().map(|&o| v[o]).collect();
            *v = tmp;
        }
        apply(&mut self.position, order);
        apply(&mut self.velocity, order);
        apply(&mut self.force, order);
        apply(&mut self.radius, order);
        apply(&mut self.mass, order);
        apply(&mut self.damping_inv_mass, order);
        apply(&mut self.initial_height, order);
        apply(&mut self.body, order);
        apply(&mut self.id, order);
        if !self.spin.is_empty() {
            apply(&mut self.spin, order);
            apply(&mut self.spin_force, order);
        }
    }

    /// True when the particles carry rotation ([`Particles::spin`]).
    pub fn rotates(&self) -> bool {
        !self.spin.is_empty()
    }

    /// Gives every particle a spin and a spin force (zero) when `on` and they have none;
    /// drops both when not `on`.
    pub fn set_rotation(&mut self, on: bool) {
        if on && self.spin.len() != self.len() {
            self.spin = vec![DVec3::ZERO; self.len()];
            self.spin_force = vec![DVec3::ZERO; self.len()];
        } else if !on {
            self.spin = Vec::new();
            self.spin_force = Vec::new();
        }
    }

    /// Angular velocity ω = u/r of particle `i` [√(E/ρ)/L] (zero without rotation).
    pub fn angular_velocity(&self, i: usize) -> DVec3 {
        match self.spin.get(i) {
            Some(u) => *u / self.radius[i],
            None => DVec3::ZERO,
        }
    }

    /// Smallest and largest radius \[L\]; (0, 0) when empty.
    pub fn radius_range(&self) -> (f64, f64) {
        if self.radius.is_empty() {
            return (0.0, 0.0);
        }
        let lo = self.radius.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = self.radius.iter().copied().fold(0.0, f64::max);
        (lo, hi)
    }

    /// Total solid volume Σ 4/3 π r³ \[L³\].
    pub fn solid_volume(&self) -> f64 {
        self.radius
            .iter()
            .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r * r * r)
            .sum()
    }
}
