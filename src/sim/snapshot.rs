//! The exact state of a simulation as bytes, and the simulation rebuilt from them, such
//! that stepping the restored simulation gives the same bits as stepping the original.
//!
//! What makes this exact: the particles are stored in their current (cell-sorted) order
//! together with the positions the neighbour list was built from. On restore, the list
//! is rebuilt from those built positions, which are already in cell order, so the sort
//! is the identity and the grid, the slabs and the list rows come out as
//! they were; the displacement since the build, which decides the next rebuild, is
//! measured against the same positions. Forces, body masses and the body-force
//! accumulators are stored, not recomputed (a sum in another order would differ in the
//! last bit). The step has no random numbers, so there is no generator state to keep.

use super::{BodyKind, Domain, LostParticle, Particles, RigidBody, Simulation};
use super::{Precision, SimulationSettings, MAX_BODIES};
use crate::codec::{expect_len, DecodeError, Reader, Writer};
use crate::model::PairLaw;
use thiserror::Error;

/// Why a stored state cannot be restored.
#[derive(Debug, Error)]
pub enum RestoreError {
    /// The bytes are not a valid state.
    #[error("simulation state: {0}")]
    Decode(#[from] DecodeError),
    /// The stored particles are not in the order their neighbour list was built in.
    #[error("simulation state: the particles are not in neighbour-list order ({0} out of place); the checkpoint was not written by this program version")]
    NotSorted(usize),
}

fn put_particles(w: &mut Writer, p: &Particles) {
    w.usize(p.len());
    for v in [&p.position, &p.velocity, &p.force] {
        v.iter().for_each(|x| w.dvec3(*x));
    }
    for v in [&p.radius, &p.mass, &p.damping_inv_mass, &p.initial_height] {
        v.iter().for_each(|x| w.f64(*x));
    }
    p.body.iter().for_each(|&b| w.u8(b));
    p.id.iter().for_each(|&i| w.u32(i));
}

fn get_particles(r: &mut Reader) -> Result<Particles, DecodeError> {
    // 3 vectors, 4 scalars, a body byte and an id per particle.
    let n = r.len("particle count", 3 * 24 + 4 * 8 + 1 + 4)?;
    let vecs = |r: &mut Reader, what| (0..n).map(|_| r.dvec3(what)).collect::<Result<Vec<_>, _>>();
    let position = vecs(r, "positions")?;
    let velocity = vecs(r, "velocities")?;
    let force = vecs(r, "forces")?;
    let scalars = |r: &mut Reader, what| (0..n).map(|_| r.f64(what)).collect::<Result<Vec<_>, _>>();
    let radius = scalars(r, "radii")?;
    let mass = scalars(r, "masses")?;
    let damping_inv_mass = scalars(r, "damping masses")?;
    let initial_height = scalars(r, "initial heights")?;
    let body = (0..n)
        .map(|_| r.u8("bodies"))
        .collect::<Result<Vec<_>, _>>()?;
    let id = (0..n)
        .map(|_| r.u32("ids"))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Particles {
        position,
        velocity,
        force,
        radius,
        mass,
        damping_inv_mass,
        initial_height,
        body,
        id,
        spin: Vec::new(),
        spin_force: Vec::new(),
    })
}

fn put_body(w: &mut Writer, b: &RigidBody) {
    w.str(&b.name);
    match b.kind {
        BodyKind::Fixed => w.u8(0),
        BodyKind::Driven {
            velocity_x,
            pressure,
        } => {
            w.u8(1);
            w.f64(velocity_x);
            w.f64(pressure);
        }
        BodyKind::GapControlled {
            velocity_x,
            gap_change,
            gap_ramp,
        } => {
            w.u8(2);
            w.f64(velocity_x);
            w.f64(gap_change);
            w.f64(gap_ramp);
        }
    }
    w.f64(b.mass);
    w.dvec3(b.velocity);
    w.dvec3(b.displacement);
    w.dvec3(b.force);
}

fn get_body(r: &mut Reader) -> Result<RigidBody, DecodeError> {
    let name = r.str("body name")?;
    let kind = match r.u8("body kind")? {
        0 => BodyKind::Fixed,
        1 => BodyKind::Driven {
            velocity_x: r.f64("body velocity")?,
            pressure: r.f64("body pressure")?,
        },
        2 => BodyKind::GapControlled {
            velocity_x: r.f64("body velocity")?,
            gap_change: r.f64("body gap change")?,
            gap_ramp: r.f64("body gap ramp")?,
        },
        k => return Err(DecodeError::tag("body kind", k)),
    };
    Ok(RigidBody {
        name,
        kind,
        mass: r.f64("body mass")?,
        velocity: r.dvec3("body velocity")?,
        displacement: r.dvec3("body displacement")?,
        force: r.dvec3("body force")?,
    })
}

impl Simulation {
    /// Appends the exact state (particles in their current order, built positions,
    /// bodies, box, settings, step, time, body-force accumulators) to `w`. The pair law
    /// is not stored: the caller rebuilds it from the configuration.
    pub fn encode_state(&self, w: &mut Writer) {
        put_particles(w, &self.particles);
        self.neighbours
            .built_positions
            .iter()
            .for_each(|x| w.dvec3(*x));
        w.u64(self.neighbours.builds);
        w.seq(&self.bodies, put_body);
        w.dvec3(self.domain.lengths);
        self.domain.periodic.iter().for_each(|&p| w.bool(p));
        let s = &self.settings;
        for v in [
            s.dt,
            s.skin,
            s.reference_diameter,
            s.max_step_displacement,
            s.global_damping,
        ] {
            w.f64(v);
        }
        w.bool(s.precision == Precision::Mixed);
        w.u64(self.step);
        w.f64(self.time);
        w.seq(&self.body_force_sum, |w, v| w.dvec3(*v));
        w.u64(self.body_force_samples);
        w.seq(&self.lost, |w, l| {
            w.u32(l.id);
            w.u64(l.step);
            w.f64(l.time);
            w.dvec3(l.position);
            w.dvec3(l.velocity);
        });
        w.usize(self.lost_reported);
        // Rotation under the full 2022 law: spins, spin forces, and the tangential
        // history of every list entry (the list is rebuilt exactly, in the same order).
        let p = &self.particles;
        w.bool(p.rotates());
        if p.rotates() {
            for v in [&p.spin, &p.spin_force] {
                v.iter().for_each(|x| w.dvec3(*x));
            }
            w.seq(&self.tangential_history, |w, x| w.dvec3(*x));
        }
    }

    /// Rebuilds a simulation from [`Simulation::encode_state`] bytes and its pair law;
    /// stepping it gives the same bits as stepping the simulation that was stored.
    pub fn decode_state(r: &mut Reader, law: PairLaw) -> Result<Simulation, RestoreError> {
        let particles = get_particles(r)?;
        let n = particles.len();
        let built = (0..n)
            .map(|_| r.dvec3("built positions"))
            .collect::<Result<Vec<_>, _>>()?;
        let builds = r.u64("list builds")?;
        let bodies = r.seq("bodies", 8, get_body)?;
        if bodies.len() > MAX_BODIES {
            return Err(DecodeError::Invalid {
                what: "bodies",
                detail: format!("{} bodies, at most {MAX_BODIES}", bodies.len()),
            }
            .into());
        }
        let lengths = r.dvec3("box lengths")?;
        let mut periodic = [false; 3];
        for p in &mut periodic {
            *p = r.bool("periodicity")?;
        }
        let settings = SimulationSettings {
            dt: r.f64("dt")?,
            skin: r.f64("skin")?,
            reference_diameter: r.f64("d0")?,
            max_step_displacement: r.f64("blow-up threshold")?,
            global_damping: r.f64("global damping")?,
            precision: if r.bool("precision")? {
                Precision::Mixed
            } else {
                Precision::Double
            },
        };
        let step = r.u64("step")?;
        let time = r.f64("time")?;
        let body_force_sum = r.seq("body force sums", 24, |r| r.dvec3("body force sum"))?;
        expect_len("body force sums", body_force_sum.len(), bodies.len())?;
        let body_force_samples = r.u64("body force samples")?;
        // Lost particles (absent from checkpoints written before they were recorded).
        let (lost, lost_reported) = if r.remaining() > 0 {
            let lost = r.seq("lost particles", 60, |r| {
                Ok(LostParticle {
                    id: r.u32("lost particle id")?,
                    step: r.u64("lost particle step")?,
                    time: r.f64("lost particle time")?,
                    position: r.dvec3("lost particle position")?,
                    velocity: r.dvec3("lost particle velocity")?,
                })
            })?;
            let reported = r.usize("lost particles reported")?;
            if reported > lost.len() {
                return Err(DecodeError::Invalid {
                    what: "lost particles reported",
                    detail: format!("{reported}, of {} lost", lost.len()),
                }
                .into());
            }
            (lost, reported)
        } else {
            (Vec::new(), 0)
        };
        // Rotation (absent from checkpoints written before the tangential law).
        let mut particles = particles;
        let mut history = Vec::new();
        if r.remaining() > 0 && r.bool("rotation")? {
            let vecs =
                |r: &mut Reader, what| (0..n).map(|_| r.dvec3(what)).collect::<Result<Vec<_>, _>>();
            particles.spin = vecs(r, "spins")?;
            particles.spin_force = vecs(r, "spin forces")?;
            history = r.seq("tangential histories", 24, |r| {
                r.dvec3("tangential history")
            })?;
        }
        if particles.rotates() != law.is_tangential() {
            return Err(DecodeError::Invalid {
                what: "rotation",
                detail: format!(
                    "the state {} rotation but the scene's pair law is {}",
                    if particles.rotates() { "has" } else { "has no" },
                    if law.is_tangential() {
                        "tangential (ν < 0.25)"
                    } else {
                        "normal-only (ν = 0.25)"
                    }
                ),
            }
            .into());
        }
        let domain = Domain::new(lengths, periodic);
        let mut sim = Simulation::unbuilt(particles, domain, law, bodies, settings);
        sim.step = step;
        sim.time = time;
        sim.body_force_sum = body_force_sum;
        sim.body_force_samples = body_force_samples;
        sim.lost = lost;
        sim.lost_reported = lost_reported;
        // Rebuild the list exactly as it was built: from the built positions, which are
        // already in cell order (the sort must be the identity).
        let current = std::mem::replace(&mut sim.particles.position, built);
        let reach = sim.list_reach();
        let order = sim.cell_order(reach);
        let misplaced = order.iter().enumerate().filter(|&(k, &o)| k != o).count();
        if misplaced > 0 {
            return Err(RestoreError::NotSorted(misplaced));
        }
        sim.build_list(reach);
        sim.neighbours.builds = builds;
        sim.particles.position = current;
        if sim.law.is_tangential() {
            expect_len(
                "tangential histories",
                history.len(),
                sim.neighbours.list.len(),
            )?;
            sim.tangential_history = history;
        }
        Ok(sim)
    }
}

/// The bytes of a state, for tests and comparisons: every particle field in id order
/// and the bodies (the order the particles happen to be sorted in is left out).
pub fn state_fingerprint(sim: &Simulation) -> Vec<u8> {
    let p = &sim.particles;
    let mut order: Vec<usize> = (0..p.len()).collect();
    order.sort_by_key(|&i| p.id[i]);
    let mut w = Writer::new();
    for &i in &order {
        w.u32(p.id[i]);
        for v in [p.position[i], p.velocity[i], p.force[i]] {
            w.dvec3(v);
        }
    }
    if p.rotates() {
        for &i in &order {
            w.dvec3(p.spin[i]);
            w.dvec3(p.spin_force[i]);
        }
        // Each entry's history by the ids of its pair (the list order follows the
        // particles' sort, which the fingerprint leaves out).
        let mut entries: Vec<(u32, u32, [u64; 3])> = Vec::new();
        for i in 0..p.len() {
            let (lo, hi) = (sim.neighbours.offsets[i], sim.neighbours.offsets[i + 1]);
            for e in lo as usize..hi as usize {
                let j = super::neighbours::partner(sim.neighbours.list[e]);
                let h = sim.tangential_history[e];
                entries.push((p.id[i], p.id[j], h.to_array().map(f64::to_bits)));
            }
        }
        entries.sort_unstable();
        for (a, b, h) in entries {
            w.u32(a);
            w.u32(b);
            h.iter().for_each(|&x| w.u64(x));
        }
    }
    for b in &sim.bodies {
        w.dvec3(b.velocity);
        w.dvec3(b.displacement);
        w.dvec3(b.force);
    }
    w.u64(sim.step);
    w.f64(sim.time);
    w.bytes
}
