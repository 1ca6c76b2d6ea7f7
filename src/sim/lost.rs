//! Particles that leave the system: a free particle that has passed through a rigid
//! layer (the discrete layers are not watertight: a particle of the sheared band can be
//! squeezed through a gap between their spheres) and flies off along the bounded y axis.
//!
//! Nothing can reach such a particle any more: no force acts on it, so it would move in
//! a straight line forever, and its displacement alone would trigger a neighbour-list
//! rebuild every few steps (and stretch the cell grid over its whole path). It is
//! therefore **frozen** where it is detected: its velocity is set to zero, its kinetic
//! energy counted as carried off (into the energy ledger's dissipated energy), and it
//! is recorded as lost. It stays in the particle arrays (frames keep one entry per id),
//! at rest outside the system.
//!
//! **Rule** (checked at every list build, only on a bounded y axis with rigid bodies):
//! a free particle is lost when its centre is beyond the outermost rigid-body particle
//! (above the highest or below the lowest) by more than [`LOSS_RANGES`] interaction
//! ranges 2 r_max + δ_cut,max, and moving away from that particle's body (relative
//! y-velocity pointing outwards). It is then out of reach of every other particle; only
//! a body moving more than (LOSS_RANGES − 1) ranges towards it could touch it again.

use super::{LostParticle, Simulation, FREE};
use glam::DVec3;

/// Distance beyond the outermost body particle, in interaction ranges (2 r_max +
/// δ_cut,max), at which a free particle moving away counts as lost [-].
pub const LOSS_RANGES: f64 = 4.0;

/// The outermost rigid-body particle on one side: its centre height [L] and its body's
/// y-velocity [√(E/ρ)].
#[derive(Debug, Clone, Copy)]
struct Edge {
    y: f64,
    body_vy: f64,
}

impl Simulation {
    /// Freezes and records the free particles that have left the system (module doc).
    /// Called at every list build, before the particles are wrapped and sorted.
    pub(super) fn freeze_lost_particles(&mut self) {
        if self.bodies.is_empty() || self.domain.periodic[1] {
            return;
        }
        let p = &self.particles;
        let mut low: Option<Edge> = None;
        let mut high: Option<Edge> = None;
        for i in 0..p.len() {
            let b = p.body[i];
            if b == FREE {
                continue;
            }
            let e = Edge {
                y: p.position[i].y,
                body_vy: self.bodies[b as usize].velocity.y,
            };
            if low.is_none_or(|l| e.y < l.y) {
                low = Some(e);
            }
            if high.is_none_or(|h| e.y > h.y) {
                high = Some(e);
            }
        }
        let (Some(low), Some(high)) = (low, high) else {
            return;
        };
        let margin = LOSS_RANGES * self.pair_reach();
        let mut found = Vec::new();
        for i in 0..p.len() {
            if p.body[i] != FREE {
                continue;
            }
            let (y, vy) = (p.position[i].y, p.velocity[i].y);
            let above = y > high.y + margin && vy > high.body_vy;
            let below = y < low.y - margin && vy < low.body_vy;
            if (above || below) && !self.lost.iter().any(|l| l.id == p.id[i]) {
                found.push(i);
            }
        }
        for &i in &found {
            let p = &mut self.particles;
            let v = p.velocity[i];
            self.lost.push(LostParticle {
                id: p.id[i],
                step: self.step,
                time: self.time,
                position: p.position[i],
                velocity: v,
            });
            if let Some(ledger) = self.energy.as_mut() {
                ledger.dissipated += 0.5 * p.mass[i] * v.length_squared();
            }
            p.velocity[i] = DVec3::ZERO;
            p.force[i] = DVec3::ZERO;
            if p.rotates() {
                if let Some(ledger) = self.energy.as_mut() {
                    ledger.dissipated += 0.2 * p.mass[i] * p.spin[i].length_squared();
                }
                p.spin[i] = DVec3::ZERO;
                p.spin_force[i] = DVec3::ZERO;
            }
        }
    }

    /// Every particle lost so far, in the order they were found.
    pub fn lost_particles(&self) -> &[LostParticle] {
        &self.lost
    }

    /// The particles lost since the last call (frames report each once).
    pub fn take_new_lost(&mut self) -> Vec<LostParticle> {
        let new = self.lost[self.lost_reported..].to_vec();
        self.lost_reported = self.lost.len();
        new
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::codec::{Reader, Writer};
    use crate::model::{LargePairRule, Material, PairLaw};
    use crate::sim::{Domain, Particles, Precision, RigidBody, SimulationSettings};

    /// A fixed layer of two particles at y = 0.1, a free particle bonded on top of it, and
    /// a free particle shot upwards from just above: the shot one is frozen once it is
    /// LOSS_RANGES ranges above the layer, the bonded one never; the kinetic energy of
    /// the frozen one goes into the ledger's dissipated energy.
    #[test]
    fn a_particle_flying_off_is_frozen_and_recorded() {
        let law =
            PairLaw::new(&Material::new(0.1, 3.125e-5, 0.95, LargePairRule::Strength).unwrap());
        let r = 0.005;
        let mut particles = Particles::default();
        for x in [0.02, 0.03] {
            particles.push(DVec3::new(x, 0.1, 0.01), DVec3::ZERO, r, 1.0);
        }
        particles.push(DVec3::new(0.025, 0.1 + 1.8 * r, 0.01), DVec3::ZERO, r, 1.0);
        particles.push(
            DVec3::new(0.07, 0.1 + 2.5 * r, 0.01),
            DVec3::new(0.0, 0.5, 0.0),
            r,
            1.0,
        );
        particles.body[0] = 0;
        particles.body[1] = 0;
        let domain = Domain::new(DVec3::new(0.1, 1.0, 0.03), [true, false, true]);
        let settings = SimulationSettings {
            dt: 2e-4,
            skin: 0.3 * 2.0 * r,
            reference_diameter: 2.0 * r,
            max_step_displacement: 0.5,
            precision: Precision::Double,
            global_damping: 0.0,
        };
        let mut sim = Simulation::new(
            particles,
            domain,
            law,
            vec![RigidBody::fixed("bottom")],
            settings,
        );
        sim.open_energy_ledger();
        let shot_ke = 0.5 * sim.particles.mass[3] * 0.25;
        let margin = LOSS_RANGES * (2.0 * r + law.max_cutoff(r, r));
        // The shot particle needs margin / 0.5 of time to get that far, plus one skin.
        let steps = ((margin + 0.01) / 0.5 / settings.dt) as u64 + 200;
        sim.run(steps).unwrap();
        let lost = sim.lost_particles();
        assert_eq!(lost.len(), 1, "{lost:?}");
        assert_eq!(lost[0].id, 3);
        assert!(lost[0].position.y > 0.1 + margin);
        assert!((lost[0].velocity.y - 0.5).abs() < 1e-12);
        let i = sim.particles.id.iter().position(|&id| id == 3).unwrap();
        assert_eq!(sim.particles.velocity[i], DVec3::ZERO);
        let frozen_at = sim.particles.position[i];
        sim.run(500).unwrap();
        let i = sim.particles.id.iter().position(|&id| id == 3).unwrap();
        assert_eq!(
            sim.particles.position[i], frozen_at,
            "a lost particle stays put"
        );
        assert_eq!(sim.lost_particles().len(), 1, "recorded once");
        let dissipated = sim.energy_balance().unwrap().dissipated;
        assert!(dissipated >= shot_ke, "{dissipated} < {shot_ke}");
        // Frames report it once; a checkpoint keeps the record and what was reported.
        assert_eq!(sim.take_new_lost().len(), 1);
        let mut w = Writer::new();
        sim.encode_state(&mut w);
        let restored = Simulation::decode_state(&mut Reader::new(&w.bytes), law).unwrap();
        assert_eq!(restored.lost_particles(), sim.lost_particles());
        assert_eq!(restored.lost_reported, 1);
    }
}
