//! The simulation: state + neighbour list + pair law + rigid bodies, advanced by velocity
//! Verlet (SPEC §3; the step itself is in `step.rs`).

use super::pair_block::Quad;
use super::tangential_history::{wrap_count, HistoryTransfer};
use super::{
    chunked_sum, Domain, EnergyLedger, LostParticle, NeighbourList, Particles, Precision,
    RigidBody, FREE,
};
use crate::model::PairLaw;
use glam::DVec3;
use rayon::prelude::*;
use std::time::{Duration, Instant};

/// Numerical settings of a simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSettings {
    /// Time step [L/√(E/ρ)].
    pub dt: f64,
    /// Verlet skin \[L\]: the list is rebuilt when a particle has moved more than skin/2.
    pub skin: f64,
    /// Reference diameter d0 \[L\] (blow-up threshold unit).
    pub reference_diameter: f64,
    /// Largest displacement allowed in one step, as a fraction of d0 [-]; beyond it the
    /// run stops with [`BlowUp::TooFast`](super::BlowUp::TooFast).
    pub max_step_displacement: f64,
    /// Precision of the pair kernel.
    pub precision: Precision,
    /// Global viscous damping rate [√(E/ρ)/L]: f −= m·rate·v on free particles. Zero in
    /// physical runs; used by packing relaxation.
    pub global_damping: f64,
}

/// Wall time spent in each stage of the step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepTimers {
    /// Neighbour list builds (incl. wrapping and sorting).
    pub neighbours: Duration,
    /// Of which: wrapping, sorting by cell and permuting the particles.
    pub neighbour_sort: Duration,
    /// Pair forces.
    pub forces: Duration,
    /// Integration, bodies and checks.
    pub integration: Duration,
}

impl StepTimers {
    /// Of the neighbour stage, the list build itself: what sorting leaves.
    pub fn list_build(&self) -> Duration {
        self.neighbours.saturating_sub(self.neighbour_sort)
    }
}

/// Time spent between two readings of the same timers (each stage saturates at zero).
impl std::ops::Sub for StepTimers {
    type Output = StepTimers;
    fn sub(self, b: StepTimers) -> StepTimers {
        StepTimers {
            neighbours: self.neighbours.saturating_sub(b.neighbours),
            neighbour_sort: self.neighbour_sort.saturating_sub(b.neighbour_sort),
            forces: self.forces.saturating_sub(b.forces),
            integration: self.integration.saturating_sub(b.integration),
        }
    }
}

/// Stage by stage sum.
impl std::ops::AddAssign for StepTimers {
    fn add_assign(&mut self, b: StepTimers) {
        self.neighbours += b.neighbours;
        self.neighbour_sort += b.neighbour_sort;
        self.forces += b.forces;
        self.integration += b.integration;
    }
}

/// A running simulation. A particle belongs to rigid body k when `particles.body[i] ==
/// k`, else it is free ([`FREE`]). Particles are re-sorted by cell at every neighbour
/// list build; `particles.id` keeps their identity.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// Particle state.
    pub particles: Particles,
    /// The box.
    pub domain: Domain,
    /// The pair law.
    pub law: PairLaw,
    /// Rigid bodies.
    pub bodies: Vec<RigidBody>,
    /// Neighbour list.
    pub neighbours: NeighbourList,
    /// Each particle's radius [L] and inverse damping mass [1/(ρL³)] side by side, in
    /// the list's particle order, for the force kernel's gather (one load per partner);
    /// refreshed at each list build.
    pub(super) radius_mass: Vec<[f64; 2]>,
    /// The force kernel's padded accumulator, one quad per particle (kept between steps:
    /// a step allocates only its few per-chunk and per-slab partial sums, not per
    /// particle).
    pub(super) force_accumulator: Vec<Quad>,
    /// True when every quad of `force_accumulator` is zero (the copy-out left it so).
    pub(super) accumulator_is_zero: bool,
    /// Under a tangential law: each list entry's tangential history ξ [L], in list order
    /// (see `tangential_history.rs`); empty otherwise.
    pub(super) tangential_history: Vec<DVec3>,

    /// Each particle's half-step velocity change per unit force, (dt/2)/m_i
    /// [√(E/ρ)/(E·L²)], for the `kick_half` = dt/2 it was computed with; recomputed after
    /// every list rebuild (which may reorder the particles).
    pub(super) kick: Vec<f64>,
    /// The dt/2 of `kick` [L/√(E/ρ)] (NaN: not computed yet).
    pub(super) kick_half: f64,
    /// Numerical settings.
    pub settings: SimulationSettings,
    /// Steps done.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Sum over steps of each body's force, since the last [`Simulation::take_body_force_means`].
    pub(super) body_force_sum: Vec<DVec3>,
    pub(super) body_force_samples: u64,
    max_cutoff: f64,
    pub(super) max_radius: f64,
    /// The skin in use [L]: `settings.skin`, or less when it would exceed a periodic
    /// length (see [`Simulation::list_reach`]).
    effective_skin: f64,
    /// Box lengths at the last neighbour list build [L] (see [`Simulation::scale_box`]).
    lengths_at_build: DVec3,
    /// Stage timings.
    pub timers: StepTimers,
    /// The energy ledger, when opened ([`Simulation::open_energy_ledger`]).
    pub(super) energy: Option<EnergyLedger>,
    /// Particles that left the system, frozen where found (see `lost.rs`).
    pub(super) lost: Vec<LostParticle>,
    /// How many of `lost` frames have reported ([`Simulation::take_new_lost`]).
    pub(super) lost_reported: usize,
}

impl Simulation {
    /// Assembles a simulation. `particles.body` says which body each particle belongs
    /// to (indices into `bodies`, or [`FREE`]); body masses and damping masses are set
    /// here. Computes the initial neighbour list and forces.
    pub fn new(
        mut particles: Particles,
        domain: Domain,
        law: PairLaw,
        mut bodies: Vec<RigidBody>,
        settings: SimulationSettings,
    ) -> Self {
        assert!(
            bodies.len() <= MAX_BODIES,
            "at most {MAX_BODIES} rigid bodies"
        );
        for (k, b) in bodies.iter_mut().enumerate() {
            b.mass = (0..particles.len())
                .filter(|&i| particles.body[i] == k as u8)
                .map(|i| particles.mass[i])
                .sum();
        }
        for i in 0..particles.len() {
            let k = particles.body[i];
            if k == FREE || k as usize >= bodies.len() {
                particles.body[i] = FREE;
                particles.damping_inv_mass[i] = 1.0 / particles.mass[i];
            } else {
                let b = &bodies[k as usize];
                particles.damping_inv_mass[i] = if b.is_fixed() { 0.0 } else { 1.0 / b.mass };
                particles.velocity[i] = b.velocity;
            }
        }
        particles.set_rotation(law.is_tangential());
        let mut sim = Self::unbuilt(particles, domain, law, bodies, settings);
        sim.rebuild();
        sim.evaluate_forces();
        sim
    }

    /// The simulation at step 0 with its derived ranges set and no neighbour list yet
    /// (the caller builds it: [`Simulation::rebuild`], or a checkpoint's exact rebuild).
    pub(super) fn unbuilt(
        particles: Particles,
        domain: Domain,
        law: PairLaw,
        bodies: Vec<RigidBody>,
        settings: SimulationSettings,
    ) -> Self {
        let (r_min, r_max) = particles.radius_range();
        let nb = bodies.len();
        Simulation {
            particles,
            domain,
            law,
            bodies,
            neighbours: NeighbourList::default(),
            radius_mass: Vec::new(),
            force_accumulator: Vec::new(),
            accumulator_is_zero: false,
            tangential_history: Vec::new(),
            kick: Vec::new(),
            kick_half: f64::NAN,
            settings,
            step: 0,
            time: 0.0,
            body_force_sum: vec![DVec3::ZERO; nb],
            body_force_samples: 0,
            max_cutoff: law.max_cutoff(r_min, r_max),
            max_radius: r_max,
            effective_skin: settings.skin,
            lengths_at_build: domain.lengths,
            timers: StepTimers::default(),
            energy: None,
            lost: Vec::new(),
            lost_reported: 0,
        }
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.particles.len()
    }

    /// True without particles.
    pub fn is_empty(&self) -> bool {
        self.particles.is_empty()
    }

    /// The Verlet skin in use \[L\] (see [`Simulation::rebuild`]).
    pub fn effective_skin(&self) -> f64 {
        self.effective_skin
    }

    /// Largest interaction distance beyond contact δ_cut of any pair \[L\].
    pub fn max_cutoff(&self) -> f64 {
        self.max_cutoff
    }

    /// Largest centre distance at which a pair interacts, 2 r_max + δ_cut \[L\].
    pub fn pair_reach(&self) -> f64 {
        2.0 * self.max_radius + self.max_cutoff
    }

    /// Replaces the pair law (e.g. a new material); the neighbour list is rebuilt with the
    /// new interaction range and the forces re-evaluated.
    pub fn set_law(&mut self, law: PairLaw) {
        self.law = law;
        self.particles.set_rotation(law.is_tangential());
        if !law.is_tangential() {
            self.tangential_history = Vec::new();
        }
        let (r_min, r_max) = self.particles.radius_range();
        self.max_cutoff = law.max_cutoff(r_min, r_max);
        self.rebuild();
        self.evaluate_forces();
    }

    /// Deforms the periodic box affinely: every box length and every particle position is
    /// multiplied by `factors` (per axis, > 0), velocities are kept (they are the
    /// particles' motion relative to the deforming box); the material tests drive the
    /// box this way. The displacement test of [`Simulation::step`] sees the affine
    /// displacements, which bounds the change of every pair within the box; a pair
    /// across a periodic boundary also changes by the change of the box length, so the
    /// list is rebuilt here once any length has changed by more than 2% of the skin
    /// since the last build (LAMMPS likewise counts the box change against the skin).
    pub fn scale_box(&mut self, factors: DVec3) {
        let scaled = self.domain.lengths * factors;
        self.domain.set_lengths(scaled);
        self.particles
            .position
            .par_iter_mut()
            .for_each(|x| *x *= factors);
        let changed = (scaled - self.lengths_at_build).abs().max_element();
        if changed > BOX_CHANGE_PER_SKIN * self.effective_skin {
            self.rebuild();
        }
    }

    /// Freezes the particles that left the system (see `lost.rs`), wraps positions,
    /// sorts the particles by cell and rebuilds the list.
    pub fn rebuild(&mut self) {
        let t0 = Instant::now();
        self.freeze_lost_particles();
        let domain = self.domain;
        let keeps_history = self.law.is_tangential();
        let mut transfer = HistoryTransfer::default();
        if keeps_history {
            let lengths = domain.lengths;
            transfer.wraps = self
                .particles
                .position
                .par_iter_mut()
                .map(|p| {
                    let before = *p;
                    *p = domain.wrap(before);
                    wrap_count(before, *p, lengths)
                })
                .collect();
            if self.tangential_history.len() == self.neighbours.list.len() {
                transfer.history = std::mem::take(&mut self.tangential_history);
                transfer.offsets = std::mem::take(&mut self.neighbours.offsets);
                transfer.list = std::mem::take(&mut self.neighbours.list);
            }
        } else {
            self.particles
                .position
                .par_iter_mut()
                .for_each(|p| *p = domain.wrap(*p));
        }
        let reach = self.list_reach();
        let order = self.cell_order(reach);
        if order.iter().enumerate().any(|(k, &o)| o != k) {
            self.particles.permute(&order);
        }
        // The kick factors follow the particles' order (and masses): recomputed at the
        // next step.
        self.kick_half = f64::NAN;
        self.timers.neighbour_sort += t0.elapsed();
        self.build_list(reach);
        if keeps_history {
            let nl = &self.neighbours;
            self.tangential_history = if transfer.list.is_empty() {
                vec![DVec3::ZERO; nl.list.len()]
            } else {
                transfer.carry_over(&order, &nl.offsets, &nl.list)
            };
            // The histories take 24 bytes per entry; the build's copy of the particles
            // is not kept between builds under this law.
            self.neighbours.release_build_copy();
        }
        self.timers.neighbours += t0.elapsed();
    }

    /// Sets the skin in use for the current box and returns the list reach δ_cut,max +
    /// skin [L]. Every periodic image of a pair within reach is listed (see
    /// [`NeighbourList`]), so a thin box keeps the configured skin; the list only needs
    /// its cutoff 2 r_max + δ_cut + skin not to exceed any periodic length, so that the
    /// two nearest images along each axis are all that can be within reach (image codes
    /// shift by at most one length). A skin beyond that, L − (2 r_max + δ_cut), which is
    /// at least 2 r_max + δ_cut in a box the configuration accepts, is reduced to it.
    pub(super) fn list_reach(&mut self) -> f64 {
        let interaction = self.pair_reach();
        let room = self.domain.min_periodic_length() - interaction;
        self.effective_skin = self.settings.skin.min(room.max(0.0));
        self.max_cutoff + self.effective_skin
    }

    /// Lays out the cell grid for the list reach `reach` [L] and returns the particles'
    /// cell order (see [`NeighbourList::sort_order`]).
    pub(super) fn cell_order(&mut self, reach: f64) -> Vec<usize> {
        let width = 2.0 * self.max_radius + reach;
        self.neighbours
            .sort_order(&self.particles.position, &self.domain, width)
    }

    /// Builds the list for particles already in cell order (the last
    /// [`NeighbourList::sort_order`]).
    pub(super) fn build_list(&mut self, reach: f64) {
        let domain = self.domain;
        self.neighbours.build(&self.particles, &domain, reach);
        let p = &self.particles;
        self.radius_mass.clear();
        self.radius_mass.extend(
            p.radius
                .iter()
                .zip(&p.damping_inv_mass)
                .map(|(&r, &q)| [r, q]),
        );
        self.lengths_at_build = domain.lengths;
    }

    /// Mean force on each body [E·L²] over the steps since the last reset (or since the
    /// start), and the number of steps averaged, leaving the accumulators alone. With no
    /// step done yet, the current forces.
    pub fn body_force_means(&self) -> (Vec<DVec3>, u64) {
        let n = self.body_force_samples;
        let means = if n == 0 {
            self.bodies.iter().map(|b| b.force).collect()
        } else {
            self.body_force_sum.iter().map(|s| *s / n as f64).collect()
        };
        (means, n)
    }

    /// Starts the body-force means afresh: the next [`Simulation::body_force_means`]
    /// averages the steps from here on.
    pub fn reset_body_force_means(&mut self) {
        self.body_force_sum
            .iter_mut()
            .for_each(|s| *s = DVec3::ZERO);
        self.body_force_samples = 0;
    }

    /// [`Simulation::body_force_means`], then [`Simulation::reset_body_force_means`]:
    /// what a frame at the end of an interval takes.
    pub fn take_body_force_means(&mut self) -> (Vec<DVec3>, u64) {
        let means = self.body_force_means();
        self.reset_body_force_means();
        means
    }

    /// Kinetic energy of the free particles Σ ½ m v² [E·L³] (lab frame; rigid bodies
    /// excluded).
    pub fn kinetic_energy(&self) -> f64 {
        let p = &self.particles;
        0.5 * chunked_sum(0..p.len(), 0.0, |i| {
            if p.body[i] == FREE {
                p.mass[i] * p.velocity[i].length_squared()
            } else {
                0.0
            }
        })
    }

    /// Total momentum of the free particles [ρL³·√(E/ρ)].
    pub fn momentum(&self) -> DVec3 {
        let p = &self.particles;
        chunked_sum(0..p.len(), DVec3::ZERO, |i| {
            if p.body[i] == FREE {
                p.mass[i] * p.velocity[i]
            } else {
                DVec3::ZERO
            }
        })
    }

    /// Pair potential energy [E·L³].
    /// Pair potential energy [E·L³]: the normal pair potentials and, under a tangential
    /// law, the tangential springs' ½ k_t |ξ|².
    pub fn potential_energy(&self) -> f64 {
        let normal = super::pair_potential_energy(
            &self.particles,
            &self.neighbours,
            &self.law,
            &self.domain,
        );
        if self.law.is_tangential() && self.tangential_history.len() == self.neighbours.list.len() {
            normal
                + super::tangential_forces::tangential_energy(
                    &self.neighbours,
                    &self.tangential_history,
                    &self.radius_mass,
                    &self.law,
                )
        } else {
            normal
        }
    }

    /// The tangential history ξ of the pair of particles with ids `a` and `b` \[L\]: the
    /// elastic tangential displacement of b relative to a (summed over the images of
    /// the pair that are listed); None when the pair is not listed or the law has no
    /// tangential part.
    pub fn pair_history(&self, a: u32, b: u32) -> Option<DVec3> {
        if self.tangential_history.len() != self.neighbours.list.len() {
            return None;
        }
        let p = &self.particles;
        let mut found = None;
        for i in 0..p.len() {
            let (lo, hi) = (self.neighbours.offsets[i], self.neighbours.offsets[i + 1]);
            for e in lo as usize..hi as usize {
                let j = super::neighbours::partner(self.neighbours.list[e]);
                let h = self.tangential_history[e];
                let sign = match (p.id[i], p.id[j]) {
                    (x, y) if (x, y) == (a, b) => 1.0,
                    (x, y) if (x, y) == (b, a) => -1.0,
                    _ => continue,
                };
                *found.get_or_insert(DVec3::ZERO) += sign * h;
            }
        }
        found
    }

    /// Rotational kinetic energy of the free particles Σ ½ I ω² = Σ (1/5) m |u|² [E·L³]
    /// (I = (2/5) m r², u = r ω); 0 without rotation.
    pub fn rotational_energy(&self) -> f64 {
        let p = &self.particles;
        if !p.rotates() {
            return 0.0;
        }
        0.2 * chunked_sum(0..p.len(), 0.0, |i| {
            if p.body[i] == FREE {
                p.mass[i] * p.spin[i].length_squared()
            } else {
                0.0
            }
        })
    }

    /// Fraction of the list's entries within their pair's interaction range now [-]
    /// (see [`super::interacting_fraction`]).
    pub fn interacting_fraction(&self) -> f64 {
        super::interacting_fraction(&self.particles, &self.neighbours, &self.law, &self.domain)
    }

    /// Bytes of particle state and neighbour data.
    pub fn memory_bytes(&self) -> usize {
        let p = &self.particles;
        24 * (p.position.capacity() + p.velocity.capacity() + p.force.capacity())
            + 8 * (p.radius.capacity()
                + p.mass.capacity()
                + p.damping_inv_mass.capacity()
                + p.initial_height.capacity())
            + p.body.capacity()
            + 4 * p.id.capacity()
            + self.neighbours.memory_bytes()
            + 16 * self.radius_mass.capacity()
            + 32 * self.force_accumulator.capacity()
            + 24 * (p.spin.capacity() + p.spin_force.capacity())
            + 24 * self.tangential_history.capacity()
    }
}

/// Box length change since the last list build, as a fraction of the skin, that makes
/// [`Simulation::scale_box`] rebuild the list.
const BOX_CHANGE_PER_SKIN: f64 = 0.02;

/// Largest number of rigid bodies.
pub const MAX_BODIES: usize = 4;
