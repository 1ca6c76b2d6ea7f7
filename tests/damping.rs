//! Two particles colliding head-on with the cohesion-free law: the restitution that
//! the damping c = 2(1 − η)/π √(k m_eff) gives, and no loss at η = 1 (SPEC §2).

use glam::DVec3;
use thirdbody::model::{LargePairRule, Material, PairLaw};
use thirdbody::sim::{Domain, Particles, Precision, Simulation, SimulationSettings};

/// Relative-velocity ratio after/before a head-on collision of two equal particles.
fn restitution(eta: f64, dt_factor: f64) -> (f64, f64) {
    let material = Material::new(0.1, 3.125e-5, eta, LargePairRule::Strength).unwrap();
    let law = PairLaw::new(&material).without_cohesion();
    let r = 0.005;
    let v = 0.01;
    let mut p = Particles::default();
    p.push(
        DVec3::new(-0.006, 0.0, 0.0),
        DVec3::new(v, 0.0, 0.0),
        r,
        1.0,
    );
    p.push(
        DVec3::new(0.006, 0.0, 0.0),
        DVec3::new(-v, 0.0, 0.0),
        r,
        1.0,
    );
    let m = p.mass[0];
    let k = law.constants(r, r).stiffness;
    let dt = dt_factor * (m / k).sqrt();
    let settings = SimulationSettings {
        dt,
        skin: 0.002,
        reference_diameter: 2.0 * r,
        max_step_displacement: 0.5,
        precision: Precision::Double,
        global_damping: 0.0,
    };
    let domain = Domain::new(DVec3::splat(1.0), [false; 3]);
    let mut sim = Simulation::new(p, domain, law, Vec::new(), settings);
    let e0 = sim.kinetic_energy();
    // Approach (0.002 gap at 2v), contact (π√(m_eff/k)), separation: run well past it.
    let contact = std::f64::consts::PI * (0.5 * m / k).sqrt();
    let steps = ((0.002 / (2.0 * v) + 3.0 * contact) / dt) as u64;
    sim.run(steps).unwrap();
    // Particles may have been reordered; find them by id.
    let of = |id: u32| sim.particles.id.iter().position(|&x| x == id).unwrap();
    let (va, vb) = (
        sim.particles.velocity[of(0)].x,
        sim.particles.velocity[of(1)].x,
    );
    let e1 = sim.kinetic_energy();
    ((vb - va).abs() / (2.0 * v), e1 / e0)
}

#[test]
fn damping_gives_the_linear_dashpot_restitution() {
    // Linear spring–dashpot: ζ = c/(2√(k m_eff)) = (1 − η)/π, e = exp(−πζ/√(1 − ζ²)).
    for eta in [0.95, 0.5] {
        let zeta: f64 = (1.0 - eta) / std::f64::consts::PI;
        let expected = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
        let (e, ratio) = restitution(eta, 0.01);
        // With ~220 steps per contact, velocity Verlet with half-step damping errs by
        // O(dt/T_contact) ≈ 0.5% of the dissipated fraction at most: 2e-3 absolute.
        assert!(
            (e - expected).abs() < 2e-3,
            "η = {eta}: e = {e}, expected {expected}"
        );
        assert!(
            (ratio - e * e).abs() < 4e-3,
            "energy ratio {ratio} vs e² = {}",
            e * e
        );
    }
}

#[test]
fn no_energy_is_lost_without_damping() {
    let (e, ratio) = restitution(1.0, 0.05);
    // Verlet on a linear contact: energy error O((ω dt)²) ≈ 1e-3 at dt_factor 0.05
    // during contact, and it returns after contact to within that.
    assert!((e - 1.0).abs() < 1e-3, "e = {e}");
    assert!((ratio - 1.0).abs() < 2e-3, "KE ratio {ratio}");
}
