//! The energy balance of a run: work done on the system by the driven bodies, change of
//! its kinetic and stored (elastic/cohesive) energy, and energy dissipated by damping.
//!
//! The pair law has no history (SPEC §2: F_N depends on the current gap only; a bond
//! stretched past δ_f and brought back is elastic again), so the pair potential U(δ) =
//! ∫F_N dδ is a state function and the balance
//!
//! ΔE = W_in − D,  E = Σ_free ½ m v² + Σ_driven ½ M v_y² + Σ_pairs U(δ),
//!
//! holds exactly for the continuous equations: W_in = ∫ −F_x v_x dt (the drive keeping
//! the top body at v_x; F_x is the particles' force on it) − p_N A Δy (the normal load),
//! D = ∫ Σ_pairs c v_N² dt (+ Σ m·rate·v² of a global damping).
//!
//! Under the full 2022 law (ν < 1/4) E also holds the rotational energy Σ ½ I ω² and the
//! tangential springs' Σ ½ k_t |ξ|², and D, per step, the work the tangential forces
//! take from the particles' motion less the change of the springs' energy, Σ (F_t·v_t dt
//! − Δ½ k_t |ξ|²): the dashpot, the slip at the cap, the release of a spring whose pair
//! leaves its range, and the O(dt²) work of the spring's own discretisation. The *residual*
//! ΔE − W_in + D is therefore the integration error (time step, precision), which is
//! what the speed-for-accuracy knobs trade; a fixed body does no work.
//!
//! Discretisation: the drive work by the trapezoid rule over the forces of successive
//! evaluations (the impulse the drive supplies in a velocity-Verlet step), the load work
//! exactly from the body's displacement, the dissipation by the midpoint rule (the
//! force evaluation at x_{n+1} sees the half-step velocities v_{n+½}).
//!
//! Not accounted: box deformation ([`super::Simulation::scale_box`]) and a change of law
//! ([`super::Simulation::set_law`]) while the ledger is open. The ledger is not stored in
//! checkpoints.

use super::{BodyKind, EnergyLedger, Simulation};

impl Simulation {
    /// Opens (or reopens, from zero) the energy ledger at the current state: from now
    /// on every step also sums the dissipated power (an extra pass inside the pair
    /// kernel) and the drive work; [`Simulation::energy_balance`] reads the balance.
    /// Opening it changes no trajectory (the forces are the same bits).
    pub fn open_energy_ledger(&mut self) {
        let drive = self.drive_power();
        let mut ledger = EnergyLedger {
            initial_load_potential: self.load_potential(),
            step_start_drive_power: drive,
            ..EnergyLedger::default()
        };
        ledger.record_evaluation(drive, 0.0);
        ledger.initial_energy = self.kinetic_energy()
            + self.rotational_energy()
            + self.body_kinetic_energy()
            + self.potential_energy();
        self.energy = Some(ledger);
    }

    /// The open energy ledger, if any.
    pub fn energy_ledger(&self) -> Option<&EnergyLedger> {
        self.energy.as_ref()
    }

    /// The energy balance since the ledger was opened (None when it is not open). Costs
    /// a pass over the neighbour list (the pair potential).
    pub fn energy_balance(&self) -> Option<EnergyBalance> {
        let ledger = self.energy.as_ref()?;
        let kinetic = self.kinetic_energy();
        let rotational = self.rotational_energy();
        let body_kinetic = self.body_kinetic_energy();
        let potential = self.potential_energy();
        Some(EnergyBalance {
            kinetic,
            rotational,
            body_kinetic,
            potential,
            energy_change: kinetic + rotational + body_kinetic + potential - ledger.initial_energy,
            drive_work: ledger.drive_work,
            load_work: self.load_potential() - ledger.initial_load_potential,
            dissipated: ledger.dissipated,
        })
    }

    /// −Σ_driven F_x v_x: the power of the drives holding the bodies' x-velocities
    /// against the particles' forces, and of a gap control's whole imposed motion
    /// (−F·v) [E·L²·√(E/ρ)].
    pub(super) fn drive_power(&self) -> f64 {
        self.bodies
            .iter()
            .map(|b| match b.kind {
                BodyKind::Driven { velocity_x, .. } => -b.force.x * velocity_x,
                BodyKind::GapControlled { .. } => -b.force.dot(b.velocity),
                BodyKind::Fixed => 0.0,
            })
            .sum()
    }

    /// −Σ_driven p A y (y: the body's displacement): the load work is its change [E·L³].
    fn load_potential(&self) -> f64 {
        let area = self.domain.area_xz();
        self.bodies
            .iter()
            .map(|b| match b.kind {
                BodyKind::Driven { pressure, .. } => -pressure * area * b.displacement.y,
                BodyKind::GapControlled { .. } | BodyKind::Fixed => 0.0,
            })
            .sum()
    }

    /// Σ_driven ½ M v_y² [E·L³].
    fn body_kinetic_energy(&self) -> f64 {
        self.bodies
            .iter()
            // A gap control's motion is imposed, like the x-drive: not a degree of freedom.
            .filter(|b| matches!(b.kind, BodyKind::Driven { .. }))
            .map(|b| 0.5 * b.mass * b.velocity.y * b.velocity.y)
            .sum()
    }
}

/// The balance at one instant [E·L³].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyBalance {
    /// Kinetic energy of the free particles.
    pub kinetic: f64,
    /// Rotational kinetic energy of the free particles Σ ½ I ω² (0 under the normal-only
    /// law).
    pub rotational: f64,
    /// ½ M v_y² of the driven bodies (their imposed x-motion is constant and left out).
    pub body_kinetic: f64,
    /// Pair potential Σ U(δ) (and Σ ½ k_t |ξ|² of the tangential springs).
    pub potential: f64,
    /// E − E(opening).
    pub energy_change: f64,
    /// Work of the drives ∫ −F_x v_x dt.
    pub drive_work: f64,
    /// Work of the normal loads −p_N A Δy.
    pub load_work: f64,
    /// Energy dissipated by damping.
    pub dissipated: f64,
}

impl EnergyBalance {
    /// Work done on the system: drives + loads.
    pub fn input_work(&self) -> f64 {
        self.drive_work + self.load_work
    }

    /// ΔE − W_in + D: zero for exact integration.
    pub fn residual(&self) -> f64 {
        self.energy_change - self.input_work() + self.dissipated
    }

    /// |residual| / W_in, the error measure of a driven run (NaN without work input).
    pub fn relative_residual(&self) -> f64 {
        let w = self.input_work();
        if w > 0.0 {
            self.residual().abs() / w
        } else {
            f64::NAN
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{
        state_fingerprint, BodyKind, Domain, Particles, Precision, RigidBody, Simulation,
        SimulationSettings, FREE,
    };
    use crate::model::{LargePairRule, Material, PairLaw};
    use glam::DVec3;

    const R: f64 = 0.005;

    fn law(restitution: f64) -> PairLaw {
        PairLaw::new(&Material::new(0.1, 3.125e-5, restitution, LargePairRule::Strength).unwrap())
    }

    /// dt = `dt_factor`·√(m/k) for particles of radius R (the scene's rule for one size).
    fn settings(law: &PairLaw, dt_factor: f64) -> SimulationSettings {
        let m = 4.0 / 3.0 * std::f64::consts::PI * R * R * R;
        let k = law.constants(R, R).stiffness;
        SimulationSettings {
            dt: dt_factor * (m / k).sqrt(),
            skin: 0.002,
            reference_diameter: 2.0 * R,
            max_step_displacement: 0.5,
            precision: Precision::Double,
            global_damping: 0.0,
        }
    }

    fn open_box() -> Domain {
        Domain::new(DVec3::splat(1.0), [false; 3])
    }

    /// Two equal particles released from an overlap δ0 = −δ_e/2 stay in the linear
    /// branch (|δ| ≤ δ_e/2), where the gap obeys the damped oscillator m_eff δ̈ = −kδ −
    /// cδ̇ with ζ = c/(2√(k m_eff)) = (1 − η)/π: its energy ½ m_eff δ̇² + ½ k δ² decays
    /// analytically, and what it loses is what the ledger must call dissipated.
    #[test]
    fn two_particles_dissipate_what_the_damped_oscillator_loses() {
        let law = law(0.5);
        let c = law.constants(R, R);
        let d0 = -0.5 * c.elastic_limit;
        let mut p = Particles::default();
        p.push(DVec3::ZERO, DVec3::ZERO, R, 1.0);
        p.push(DVec3::new(2.0 * R + d0, 0.0, 0.0), DVec3::ZERO, R, 1.0);
        let m_eff = 0.5 * p.mass[0];
        let s = settings(&law, 0.02);
        let mut sim = Simulation::new(p, open_box(), law, Vec::new(), s);
        sim.open_energy_ledger();
        let omega = (c.stiffness / m_eff).sqrt();
        let zeta: f64 = 0.5 / std::f64::consts::PI;
        let omega_d = omega * (1.0 - zeta * zeta).sqrt();
        // Three periods.
        let steps = (3.0 * std::f64::consts::TAU / omega / s.dt).round() as u64;
        sim.run(steps).unwrap();
        let t = sim.time;
        let decay = (-zeta * omega * t).exp();
        let (cos, sin) = ((omega_d * t).cos(), (omega_d * t).sin());
        let gap = d0 * decay * (cos + zeta / (1.0 - zeta * zeta).sqrt() * sin);
        let rate = -d0 * decay * omega / (1.0 - zeta * zeta).sqrt() * sin;
        let e0 = 0.5 * c.stiffness * d0 * d0;
        let lost = e0 - (0.5 * m_eff * rate * rate + 0.5 * c.stiffness * gap * gap);
        let b = sim.energy_balance().unwrap();
        // ω dt = 0.02·√2 ≈ 0.03: Verlet's energy error O((ω dt)²) ≈ 1e-3 of E0, and the
        // half-step velocity in the dashpot an O(ζ ω dt) ≈ 0.5% change of the
        // dissipated energy; 1% of E0 bounds both.
        assert!(
            (b.dissipated - lost).abs() < 0.01 * e0,
            "dissipated {} vs analytic {lost} (E0 {e0})",
            b.dissipated
        );
        assert!(b.residual().abs() < 0.01 * e0, "residual {}", b.residual());
        assert_eq!(b.input_work(), 0.0);
    }

    /// A tetrahedron of bonded particles shaken gently (every gap stays inside the
    /// linear branch, so the force is smooth), run for a fixed time at dt_factor 0.1,
    /// 0.05, 0.025; returns the largest |residual| over the run at each, and the
    /// energy dissipated at the first.
    fn cluster_residuals(restitution: f64) -> ([f64; 3], f64) {
        let law = law(restitution);
        let c = law.constants(R, R);
        let a = 2.0 * R;
        let corners = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(a, 0.0, 0.0),
            DVec3::new(0.5 * a, 0.75f64.sqrt() * a, 0.0),
            DVec3::new(0.5 * a, a / 12f64.sqrt(), (2.0f64 / 3.0).sqrt() * a),
        ];
        // Velocities of order 0.05 δ_e ω (zero total momentum): gaps of a few % of δ_e.
        let m = 4.0 / 3.0 * std::f64::consts::PI * R * R * R;
        let v = 0.05 * c.elastic_limit * (c.stiffness / m).sqrt();
        let kicks = [
            DVec3::new(1.0, -0.5, 0.3),
            DVec3::new(-0.7, 0.8, -0.2),
            DVec3::new(0.1, 0.4, 0.9),
            DVec3::new(-0.4, -0.7, -1.0),
        ];
        let run = |dt_factor: f64| {
            let mut p = Particles::default();
            for (x, k) in corners.iter().zip(kicks) {
                p.push(*x, k * v, R, 1.0);
            }
            let s = settings(&law, dt_factor);
            let mut sim = Simulation::new(p, open_box(), law, Vec::new(), s);
            sim.open_energy_ledger();
            // 40 √(m/k) (a few oscillation periods), sampled 40 times: the residual
            // oscillates with the motion, so its largest value is compared.
            let every = ((m / c.stiffness).sqrt() / s.dt).round() as u64;
            let mut worst: f64 = 0.0;
            for _ in 0..40 {
                sim.run(every).unwrap();
                worst = worst.max(sim.energy_balance().unwrap().residual().abs());
            }
            (worst, sim.energy_balance().unwrap().dissipated)
        };
        let (r1, d1) = run(0.1);
        let residuals = [r1, run(0.05).0, run(0.025).0];
        println!(
            "η = {restitution}: residuals {:.3e} {:.3e} {:.3e}, dissipated {d1:.3e}",
            residuals[0], residuals[1], residuals[2]
        );
        (residuals, d1)
    }

    /// Without damping the residual is velocity Verlet's energy error, O(dt²): each
    /// halving of dt divides it by 4 (asserted > 3.5). With strong damping (η = 0.5)
    /// the dashpot's half-step velocity dominates, O(dt): each halving divides it by 2
    /// (asserted > 1.7). At η = 0.95 the two comparable parts partly cancel, so the
    /// convergence is not monotone at these steps (measured: 1.1e-13, 4.7e-15, 1.0e-14
    /// against a dissipated 2.6e-11); it is not asserted.
    #[test]
    fn residual_shrinks_as_dt_squared_or_dt_on_a_tiny_cluster() {
        let ([a, b, c], _) = cluster_residuals(1.0);
        assert!(
            a / b > 3.5 && b / c > 3.5,
            "undamped: {a:.3e} {b:.3e} {c:.3e}"
        );
        let ([a, b, c], dissipated) = cluster_residuals(0.5);
        assert!(
            a / b > 1.7 && b / c > 1.7,
            "damped: {a:.3e} {b:.3e} {c:.3e}"
        );
        // The residual is a small fraction of what flows: O(ζ ω dt) ≈ 2.5% at most.
        assert!(
            a < 0.025 * dissipated,
            "residual {a} vs dissipated {dissipated}"
        );
    }

    /// A free particle bonded between a fixed particle and a driven one, dragged at v_x
    /// under a (pulling) load until the bonds soften: the drive and the load do work, bonds store
    /// and release it, the dashpots dissipate it; the balance closes to the integration
    /// error and improves with dt.
    fn drag(dt_factor: f64) -> super::EnergyBalance {
        let law = law(0.95);
        let mut p = Particles::default();
        for k in 0..3 {
            p.push(
                DVec3::new(0.0, k as f64 * 2.0 * R, 0.0),
                DVec3::ZERO,
                R,
                1.0,
            );
        }
        p.body = vec![0, FREE, 1];
        let body = |name: &str, kind| RigidBody {
            name: name.into(),
            kind,
            mass: 0.0,
            velocity: DVec3::ZERO,
            displacement: DVec3::ZERO,
            force: DVec3::ZERO,
        };
        let bodies = vec![
            body("bottom", BodyKind::Fixed),
            body(
                "top",
                BodyKind::Driven {
                    velocity_x: 0.01,
                    pressure: -0.005,
                },
            ),
        ];
        let s = settings(&law, dt_factor);
        // A negative pressure pulls the body up: p·A = −5e-7 ≈ 7% of a bond's peak
        // force k δ_e, so the chain is in tension and the drag does positive work.
        let domain = Domain::new(DVec3::new(0.01, 1.0, 0.01), [false; 3]);
        let mut sim = Simulation::new(p, domain, law, bodies, s);
        sim.open_energy_ledger();
        // R of drag: the bonds tilt, stretch past δ_e and soften.
        let steps = (R / 0.01 / s.dt).round() as u64;
        sim.run(steps).unwrap();
        sim.energy_balance().unwrap()
    }

    #[test]
    fn balance_of_a_dragged_chain_closes() {
        let (b1, b2) = (drag(0.1), drag(0.05));
        println!(
            "{b1:?}\nresidual {:.3e} / {:.3e} of the work",
            b1.relative_residual(),
            b2.relative_residual()
        );
        assert!(b1.drive_work > 0.0 && b1.load_work != 0.0 && b1.dissipated > 0.0);
        // The balance terms are of the order of the work; the residual is the
        // integration error, O(ω dt) at most relative to what flows: 2% at ω dt ≈ 0.14.
        assert!(b1.relative_residual() < 0.02, "{}", b1.relative_residual());
        assert!(b2.relative_residual() < b1.relative_residual());
    }

    #[test]
    fn opening_the_ledger_changes_no_trajectory() {
        let run = |ledger: bool| {
            let law = law(0.9);
            let mut p = Particles::default();
            for k in 0..5 {
                let x = DVec3::new(k as f64 * 1.9 * R, 0.3 * R * (k % 2) as f64, 0.0);
                p.push(x, DVec3::new(0.0, 0.01 * k as f64, 0.0), R, 1.0);
            }
            let mut sim = Simulation::new(p, open_box(), law, Vec::new(), settings(&law, 0.1));
            if ledger {
                sim.open_energy_ledger();
            }
            sim.run(500).unwrap();
            state_fingerprint(&sim)
        };
        assert_eq!(run(false), run(true));
    }
}
