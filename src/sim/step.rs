//! The velocity-Verlet step (SPEC §3) and the force evaluation it calls: rigid bodies
//! first, then the free particles' half kick and drift, the blow-up checks, the list
//! rebuild when due, the forces, and the second half kick.

use super::forces::compute_forces;
use super::tangential_forces::{compute_tangential_forces, TangentialSources, TangentialTargets};
use super::{chunked_sum, BlowUp, BodyKind, Precision, Simulation, CHUNK, FREE, MAX_BODIES};
use glam::DVec3;
use rayon::prelude::*;
use std::time::Instant;

impl Simulation {
    /// Evaluates pair forces and the bodies' total forces at the current state. Under a
    /// tangential law the pairs' histories are read, not advanced (as at the start of a
    /// run: only a step advances them).
    pub fn evaluate_forces(&mut self) {
        self.evaluate(false);
    }

    /// Pair forces (and, under a tangential law, spin forces, advancing the histories
    /// by dt when `advance`), then the bodies' total forces.
    fn evaluate(&mut self, advance: bool) {
        let t0 = Instant::now();
        if self.law.is_tangential() {
            let dissipation = self.tangential_pair_forces(advance);
            return self.collect_forces(t0, dissipation);
        }
        let (p, acc, nl, rm, law, domain) = (
            &self.particles,
            &mut self.force_accumulator,
            &self.neighbours,
            &self.radius_mass[..],
            &self.law,
            &self.domain,
        );
        let ledger = self.energy.is_some();
        let zeroed = self.accumulator_is_zero;
        let dissipation = match (self.settings.precision, ledger) {
            (Precision::Double, false) => {
                compute_forces::<f64, false>(p, acc, nl, rm, law, domain, zeroed)
            }
            (Precision::Double, true) => {
                compute_forces::<f64, true>(p, acc, nl, rm, law, domain, zeroed)
            }
            (Precision::Mixed, false) => {
                compute_forces::<f32, false>(p, acc, nl, rm, law, domain, zeroed)
            }
            (Precision::Mixed, true) => {
                compute_forces::<f32, true>(p, acc, nl, rm, law, domain, zeroed)
            }
        };
        self.collect_forces(t0, dissipation);
    }

    /// The tangential kernel into the force accumulator (cleared first unless known to
    /// be zero) and the particles' spin forces (cleared first); returns its dissipated
    /// power when the ledger is open.
    fn tangential_pair_forces(&mut self, advance: bool) -> f64 {
        let n = self.particles.len();
        if !self.accumulator_is_zero {
            self.force_accumulator.clear();
        }
        self.force_accumulator.resize(n, Default::default());
        if self.tangential_history.len() != self.neighbours.list.len() {
            self.tangential_history = vec![DVec3::ZERO; self.neighbours.list.len()];
        }
        let p = &mut self.particles;
        p.spin_force
            .par_chunks_mut(CHUNK)
            .for_each(|c| c.fill(DVec3::ZERO));
        let sources = TangentialSources {
            position: &p.position,
            velocity: &p.velocity,
            spin: &p.spin,
            radius_mass: &self.radius_mass,
        };
        let targets = TangentialTargets {
            forces: &mut self.force_accumulator,
            spin_forces: &mut p.spin_force,
            history: &mut self.tangential_history,
        };
        let (nl, law, domain, dt) = (&self.neighbours, &self.law, &self.domain, self.settings.dt);
        use compute_tangential_forces as kernel;
        match (self.energy.is_some(), advance) {
            (false, false) => kernel::<false, false>(sources, targets, nl, law, domain, dt),
            (false, true) => kernel::<false, true>(sources, targets, nl, law, domain, dt),
            (true, false) => kernel::<true, false>(sources, targets, nl, law, domain, dt),
            (true, true) => kernel::<true, true>(sources, targets, nl, law, domain, dt),
        }
    }

    /// Copies the accumulated pair forces (and spin forces) out to the particles, adds
    /// the global drag, sums each body's force, and records the evaluation in the
    /// energy ledger; `t0` started the evaluation's timer.
    fn collect_forces(&mut self, t0: Instant, mut dissipation: f64) {
        let ledger = self.energy.is_some();
        let rate = self.settings.global_damping;
        if rate > 0.0 && ledger {
            let p = &self.particles;
            dissipation += chunked_sum(0..p.len(), 0.0, |i| match p.body[i] == FREE {
                true => p.mass[i] * rate * p.velocity[i].length_squared(),
                false => 0.0,
            });
        }
        // One pass per fixed chunk: the pair forces copied out of the accumulator (which
        // is left zeroed for the next evaluation), the
        // global drag added to the free particles', and each rigid particle's force
        // added to its body's sum; the chunks' sums are then added in order (the bits of
        // `chunked_sum` over one-body terms: the skipped terms are +0, which leaves a sum
        // unchanged).
        let with_bodies = !self.bodies.is_empty();
        let p = &mut self.particles;
        let (f, v, m, b) = (&mut p.force, &p.velocity, &p.mass, &p.body);
        let partial: Vec<BodySums> = f
            .par_chunks_mut(CHUNK)
            .zip(self.force_accumulator.par_chunks_mut(CHUNK))
            .enumerate()
            .map(|(c, (fc, ac))| {
                let lo = c * CHUNK;
                let mut acc = BodySums::default();
                for (k, (f, a)) in fc.iter_mut().zip(ac).enumerate() {
                    let i = lo + k;
                    *f = a.xyz();
                    *a = Default::default();
                    match b[i] {
                        FREE if rate > 0.0 => *f -= m[i] * rate * v[i],
                        FREE => {}
                        body if with_bodies => acc.0[body as usize] += *f,
                        _ => {}
                    }
                }
                acc
            })
            .collect();
        self.accumulator_is_zero = true;
        if with_bodies {
            let sums = partial.into_iter().fold(BodySums::default(), |a, b| a + b);
            for (k, b) in self.bodies.iter_mut().enumerate() {
                b.force = sums.0[k];
            }
        }
        if self.energy.is_some() {
            let drive = self.drive_power();
            if let Some(l) = self.energy.as_mut() {
                l.record_evaluation(drive, dissipation);
            }
        }
        self.timers.forces += t0.elapsed();
    }

    /// Advances one velocity-Verlet step.
    pub fn step(&mut self) -> Result<(), BlowUp> {
        self.step_with(SecondKick {
            pending: false,
            deferred: false,
        })
    }

    /// Advances one step. With `kick.deferred` the free particles' second half kick is
    /// left for the next step's first pass, which then applies both half kicks in turn
    /// (the same operations in the same order, one pass over the particles fewer); the
    /// caller must run that next step, with `kick.pending`, before anything reads the
    /// velocities.
    fn step_with(&mut self, kick: SecondKick) -> Result<(), BlowUp> {
        let SecondKick { pending, deferred } = kick;
        let t0 = Instant::now();
        let dt = self.settings.dt;
        let half = 0.5 * dt;
        self.refresh_kick(half);
        let area = self.domain.area_xz();
        // 1. Rigid bodies: first half of their velocity update, and their displacement.
        let (mut body_v, body_dx) = self.move_bodies(half, area);
        // 2. Half kick and drift of the free particles, rigid motion of the others.
        let (step2, since2) = self.kick_and_drift(pending, &body_v, &body_dx);
        // Spins: the same half kicks (no drift: a sphere's orientation does not matter).
        let spin2 = match self.particles.rotates() {
            true => self.kick_spins(if pending { 2 } else { 1 }),
            false => 0.0,
        };
        // 3. Blow-up checks.
        self.check_motion(step2, spin2, since2)?;
        self.timers.integration += t0.elapsed();
        // 4. Neighbour list when anything moved more than half the skin.
        if since2.sqrt() > 0.5 * self.effective_skin() {
            self.rebuild();
        }
        // 5. Forces at the new positions (damping with the half-step velocities), the
        //    tangential histories advanced by dt.
        self.evaluate(true);
        // 6. Second half kick.
        let t1 = Instant::now();
        for (k, b) in self.bodies.iter_mut().enumerate() {
            if let BodyKind::Driven { pressure, .. } = b.kind {
                b.velocity.y += half * (b.force.y - pressure * area) / b.mass;
            }
            body_v[k] = b.velocity;
            self.body_force_sum[k] += b.force;
        }
        self.refresh_kick(half);
        if !deferred {
            self.second_half_kick(&body_v);
        }
        if let Some(l) = self.energy.as_mut() {
            l.close_step(dt);
        }
        self.body_force_samples += 1;
        self.step += 1;
        self.time += dt;
        self.timers.integration += t1.elapsed();
        Ok(())
    }

    /// The rigid bodies' first half of their velocity update (a driven body's y by its
    /// force and the pressure over `area` \[L²\]; a gap-controlled body's by the imposed
    /// path) and their displacement over the step; returns each body's velocity
    /// \[√(E/ρ)\] and displacement \[L\].
    fn move_bodies(&mut self, half: f64, area: f64) -> ([DVec3; MAX_BODIES], [DVec3; MAX_BODIES]) {
        let dt = self.settings.dt;
        let mut body_v = [DVec3::ZERO; MAX_BODIES];
        let mut body_dx = [DVec3::ZERO; MAX_BODIES];
        for (k, b) in self.bodies.iter_mut().enumerate() {
            match b.kind {
                BodyKind::Fixed => b.velocity = DVec3::ZERO,
                BodyKind::Driven {
                    velocity_x,
                    pressure,
                } => {
                    b.velocity.x = velocity_x;
                    b.velocity.z = 0.0;
                    b.velocity.y += half * (b.force.y - pressure * area) / b.mass;
                }
                BodyKind::GapControlled { velocity_x, .. } => {
                    // The step's y-displacement is the imposed one exactly, so a held
                    // gap moves the body's particles by exactly 0 along y.
                    let dx = velocity_x * dt;
                    let dy = b.kind.imposed_y(b.displacement.x + dx) - b.displacement.y;
                    b.velocity = DVec3::new(velocity_x, dy / dt, 0.0);
                    body_v[k] = b.velocity;
                    body_dx[k] = DVec3::new(dx, dy, 0.0);
                    b.displacement += body_dx[k];
                    continue;
                }
            }
            body_v[k] = b.velocity;
            body_dx[k] = b.velocity * dt;
            b.displacement += body_dx[k];
        }
        (body_v, body_dx)
    }

    /// Half kick (two with `pending`: the previous step's second one first) and drift of
    /// the free particles, the rigid motion `body_v`, `body_dx` of the others; returns
    /// the largest squared step and the largest squared displacement since the list was
    /// built \[L²\] (NaN-propagating maxima, exact in any order).
    fn kick_and_drift(
        &mut self,
        pending: bool,
        body_v: &[DVec3; MAX_BODIES],
        body_dx: &[DVec3; MAX_BODIES],
    ) -> (f64, f64) {
        let dt = self.settings.dt;
        let p = &mut self.particles;
        let built = &self.neighbours.built_positions;
        let kick = &self.kick;
        let (x, v, f, body) = (&mut p.position, &mut p.velocity, &p.force, &p.body);
        x.par_chunks_mut(CHUNK)
            .zip(v.par_chunks_mut(CHUNK))
            .enumerate()
            .map(|(c, (xc, vc))| {
                let lo = c * CHUNK;
                let mut step2: f64 = 0.0;
                let mut since2: f64 = 0.0;
                for k in 0..xc.len() {
                    let i = lo + k;
                    let b = body[i];
                    let dx = if b == FREE {
                        let mut vi = vc[k];
                        if pending {
                            // The previous step's second half kick.
                            vi += f[i] * kick[i];
                        }
                        vi += f[i] * kick[i];
                        vc[k] = vi;
                        vi * dt
                    } else {
                        vc[k] = body_v[b as usize];
                        body_dx[b as usize]
                    };
                    xc[k] += dx;
                    step2 = nan_max(step2, dx.length_squared());
                    since2 = nan_max(since2, (xc[k] - built[i]).length_squared());
                }
                (step2, since2)
            })
            .reduce(|| (0.0, 0.0), |a, b| (nan_max(a.0, b.0), nan_max(a.1, b.1)))
    }

    /// The blow-up checks of a step: every squared step, spin and displacement
    /// (`step2`, `spin2`, `since2`) and every body velocity finite, and no particle
    /// moved more than `max_step_displacement` diameters.
    fn check_motion(&self, step2: f64, spin2: f64, since2: f64) -> Result<(), BlowUp> {
        let dt = self.settings.dt;
        let d0 = self.settings.reference_diameter;
        if !step2.is_finite()
            || !spin2.is_finite()
            || !since2.is_finite()
            || self.bodies.iter().any(|b| !b.velocity.is_finite())
        {
            return Err(BlowUp::NonFinite {
                step: self.step,
                time: self.time,
                dt,
            });
        }
        let moved = step2.sqrt() / d0;
        if moved > self.settings.max_step_displacement {
            return Err(BlowUp::TooFast {
                step: self.step,
                time: self.time,
                dt,
                moved,
                limit: self.settings.max_step_displacement,
            });
        }
        Ok(())
    }

    /// The second half kick of the spins and of the free particles' velocities; the
    /// others take their body's velocity `body_v` \[√(E/ρ)\].
    fn second_half_kick(&mut self, body_v: &[DVec3; MAX_BODIES]) {
        if self.particles.rotates() {
            self.kick_spins(1);
        }
        let kick = &self.kick;
        let p = &mut self.particles;
        let (v, f, body) = (&mut p.velocity, &p.force, &p.body);
        v.par_chunks_mut(CHUNK).enumerate().for_each(|(c, vc)| {
            let lo = c * CHUNK;
            for (k, vk) in vc.iter_mut().enumerate() {
                let i = lo + k;
                let b = body[i];
                if b == FREE {
                    *vk += f[i] * kick[i];
                } else {
                    *vk = body_v[b as usize];
                }
            }
        });
    }

    /// `halves` half kicks of the free particles' spins by their spin forces:
    /// u += G (dt/2)/((2/5) m), each half kick rounded on its own (the bits of separate
    /// kicks); returns the largest |u|² (NaN when any is not finite).
    fn kick_spins(&mut self, halves: u32) -> f64 {
        let kick = &self.kick;
        let p = &mut self.particles;
        let (u, g, body) = (&mut p.spin, &p.spin_force, &p.body);
        u.par_chunks_mut(CHUNK)
            .enumerate()
            .map(|(c, uc)| {
                let mut largest: f64 = 0.0;
                for (k, uk) in uc.iter_mut().enumerate() {
                    let i = c * CHUNK + k;
                    if body[i] != FREE {
                        continue;
                    }
                    let factor = kick[i] * SPIN_KICK;
                    for _ in 0..halves {
                        *uk += g[i] * factor;
                    }
                    largest = nan_max(largest, uk.length_squared());
                }
                largest
            })
            .reduce(|| 0.0, nan_max)
    }

    /// Makes `kick` hold (dt/2)/m_i for `half` = dt/2 and the current particle order.
    fn refresh_kick(&mut self, half: f64) {
        if self.kick_half.to_bits() != half.to_bits() || self.kick.len() != self.particles.len() {
            self.kick.clear();
            self.kick
                .extend(self.particles.mass.iter().map(|&m| half / m));
            self.kick_half = half;
        }
    }

    /// Runs `n` steps, stopping at the first blow-up: the same bits as `n` calls of
    /// [`Simulation::step`]. Between two of its steps nothing reads the velocities, so
    /// each step's second half kick of the free particles is done in the next step's
    /// first pass (see `SecondKick`); the last step does its own. With the energy
    /// ledger open, which reads the velocities at the end of every step, the steps are
    /// run one by one.
    pub fn run(&mut self, n: u64) -> Result<(), BlowUp> {
        let fuse = self.energy.is_none();
        for k in 0..n {
            self.step_with(SecondKick {
                pending: fuse && k > 0,
                deferred: fuse && k + 1 < n,
            })?;
        }
        Ok(())
    }
}

/// Where a step does the free particles' second half kicks (both false: as
/// [`Simulation::step`] does, the velocities complete when it returns).
#[derive(Debug, Clone, Copy)]
struct SecondKick {
    /// The previous step's is still due: done in this step's first pass, before the
    /// step's own first half kick.
    pending: bool,
    /// This step's is left to the next step's first pass.
    deferred: bool,
}

/// m/I · r² = 5/2: a spin u = r ω changes at G/((2/5) m) = 2.5 G/m.
const SPIN_KICK: f64 = 2.5;

#[inline(always)]
fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// Per-body force sums of one chunk.
#[derive(Debug, Clone, Copy, Default)]
struct BodySums([DVec3; MAX_BODIES]);

impl std::ops::Add for BodySums {
    type Output = BodySums;
    fn add(mut self, o: BodySums) -> BodySums {
        for k in 0..MAX_BODIES {
            self.0[k] += o.0[k];
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::super::{
        state_fingerprint, Domain, Particles, Precision, RigidBody, SimulationSettings,
    };
    use super::*;
    use crate::model::{LargePairRule, Material, PairLaw};

    /// A sheared block: a fixed bottom row, a driven top row under pressure, free
    /// particles between them with scattered velocities, periodic in x and z (several
    /// slabs) and long enough for list rebuilds.
    fn sheared_block() -> Simulation {
        let r = 0.005;
        let law =
            PairLaw::new(&Material::new(0.1, 3.125e-5, 0.9, LargePairRule::Strength).unwrap());
        let a = 1.96 * r;
        let (nx, ny, nz) = (16, 6, 3);
        let mut p = Particles::default();
        let mut body = Vec::new();
        for i in 0..nx {
            for j in 0..ny {
                for k in 0..nz {
                    let x = DVec3::new(i as f64 + 0.5 * (j % 2) as f64, j as f64, k as f64) * a;
                    let h = ((i * 7 + j * 13 + k * 29) % 17) as f64 / 17.0 - 0.5;
                    p.push(
                        x,
                        DVec3::new(0.02 * h, 0.01 * h, -0.015 * h),
                        r * (1.0 + 0.05 * h),
                        1.0,
                    );
                    body.push(match j {
                        0 => 0,
                        j if j == ny - 1 => 1,
                        _ => FREE,
                    });
                }
            }
        }
        p.body = body;
        let mut top = RigidBody::fixed("top");
        top.kind = BodyKind::Driven {
            velocity_x: 0.05,
            pressure: 0.001,
        };
        let m = 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
        let settings = SimulationSettings {
            dt: 0.1 * (m / law.constants(r, r).stiffness).sqrt(),
            skin: 0.2 * r,
            reference_diameter: 2.0 * r,
            max_step_displacement: 0.5,
            precision: Precision::Double,
            global_damping: 0.0,
        };
        let domain = Domain::new(
            DVec3::new(nx as f64 * a, 1.0, nz as f64 * a),
            [true, false, true],
        );
        Simulation::new(
            p,
            domain,
            law,
            vec![RigidBody::fixed("bottom"), top],
            settings,
        )
    }

    /// `run(n)` defers each second half kick to the next step's first pass: the same
    /// bits as n single steps, list rebuilds included.
    #[test]
    fn a_run_gives_the_bits_of_single_steps() {
        let (mut a, mut b) = (sheared_block(), sheared_block());
        let builds = a.neighbours.builds;
        for n in [1, 2, 300, 7] {
            a.run(n).unwrap();
            for _ in 0..n {
                b.step().unwrap();
            }
            assert_eq!(
                state_fingerprint(&a),
                state_fingerprint(&b),
                "after {} steps",
                a.step
            );
        }
        assert!(
            a.neighbours.builds > builds + 2,
            "{} builds",
            a.neighbours.builds - builds
        );
        assert!(a.neighbours.slabs.len() >= 4);
    }
}
