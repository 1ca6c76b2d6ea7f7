//! The full 2022 law in the engine (SPEC §2, ν < 1/4): two spheres sheared against each
//! other (the tangential mode's frequency, energy conservation without damping, the
//! cap), the kernel against the reference law pair by pair, the histories carried
//! through list rebuilds, periodic wraps and changes of owner, and the energy balance
//! with damping off.

mod common;
use glam::DVec3;
use thirdbody::model::{LargePairRule, Material, PairLaw};
use thirdbody::sim::{Domain, Particles, Precision, Simulation, SimulationSettings};

const R: f64 = 0.005;

fn law(restitution: f64, poisson_ratio: f64, shear_strength: f64) -> PairLaw {
    let m = Material::new(0.1, 3.125e-5, restitution, LargePairRule::Strength)
        .unwrap()
        .with_tangential(poisson_ratio, shear_strength)
        .unwrap();
    PairLaw::new(&m)
}

fn settings(law: &PairLaw, dt_factor: f64, skin: f64) -> SimulationSettings {
    let m = 4.0 / 3.0 * std::f64::consts::PI * R * R * R;
    SimulationSettings {
        dt: dt_factor * (m / law.max_stiffness(1.25 * R)).sqrt(),
        skin,
        reference_diameter: 2.0 * R,
        max_step_displacement: 0.5,
        precision: Precision::Double,
        global_damping: 0.0,
    }
}

fn total_energy(sim: &Simulation) -> f64 {
    sim.kinetic_energy() + sim.rotational_energy() + sim.potential_energy()
}

/// Two equal free spheres touching at zero gap (no normal force), their centres moving
/// apart tangentially at ±v0/2: the contact's tangential spring k_t oscillates with
/// translation and rotation together, s̈ = −(2/m + 2·r²/I) k_t s = −7 k_t s/m, so the
/// history is ξ(t) = (v0/ω) sin ωt with ω = √(7 k_t/m).
fn sheared_pair(shear_strength: f64, v0: f64) -> Simulation {
    let law = law(1.0, 0.2, shear_strength);
    let mut p = Particles::default();
    let a = DVec3::splat(0.5);
    p.push(a, DVec3::new(-0.5 * v0, 0.0, 0.0), R, 1.0);
    p.push(
        a + DVec3::new(0.0, 2.0 * R, 0.0),
        DVec3::new(0.5 * v0, 0.0, 0.0),
        R,
        1.0,
    );
    let domain = Domain::new(DVec3::ONE, [false; 3]);
    Simulation::new(p, domain, law, Vec::new(), settings(&law, 0.02, 0.2 * R))
}

#[test]
fn two_sheared_spheres_oscillate_at_the_tangential_frequency() {
    let v0 = 1e-5;
    let mut sim = sheared_pair(10.0, v0);
    let m = sim.particles.mass[0];
    let k_t = sim.law.tangential_constants(2.0 * R, R, 2.0 / m).stiffness;
    let omega = (7.0 * k_t / m).sqrt();
    let e0 = total_energy(&sim);
    let kinetic = sim.kinetic_energy();
    let period = std::f64::consts::TAU / omega;
    let steps = (2.0 * period / sim.settings.dt).ceil() as u64;
    let (mut crossings, mut last, mut largest, mut drift) = (Vec::new(), 0.0, 0.0f64, 0.0f64);
    for _ in 0..steps {
        sim.step().unwrap();
        let xi = sim.pair_history(0, 1).expect("the pair is listed").x;
        if last > 0.0 && xi <= 0.0 {
            crossings.push(sim.time - sim.settings.dt * xi / (xi - last));
        }
        largest = largest.max(xi.abs());
        last = xi;
        drift = drift.max((total_energy(&sim) - e0).abs());
    }
    // Velocity Verlet at ω dt ≈ 0.02·√(7 k_t/k_max)·… ≪ 1: the period to 1e-3, the
    // amplitude to the geometric coupling of the tilting normal (s/r ≈ 1e-4).
    assert_eq!(crossings.len(), 2, "{crossings:?}");
    let measured = crossings[1] - crossings[0];
    assert!(
        (measured / period - 1.0).abs() < 1e-3,
        "period {measured} vs {period}"
    );
    assert!(
        (largest * omega / v0 - 1.0).abs() < 1e-3,
        "amplitude {largest} vs {}",
        v0 / omega
    );
    // No damping, no slip: the energy (translation, rotation, springs) is kept to the
    // integrator's O((ω dt)²).
    assert!(drift < 1e-4 * kinetic, "energy drift {drift} of {kinetic}");
    // Momentum is exact: equal and opposite pair forces.
    let p: DVec3 = (0..2)
        .map(|i| sim.particles.mass[i] * sim.particles.velocity[i])
        .sum();
    assert!(p.length() < 1e-12 * m * v0, "momentum {p}");
    // Both spheres turn the same way (each is dragged by the other's surface).
    let (w0, w1) = (
        sim.particles.angular_velocity(0),
        sim.particles.angular_velocity(1),
    );
    assert!(w0.z * w1.z >= 0.0, "{w0} {w1}");
}

#[test]
fn a_fast_slip_is_held_at_the_cap_and_dissipates() {
    // Cap A_t σ_t,max with σ_t,max = 1e-4 E; the elastic energy at the cap,
    // cap²/(2 k_t), is far below the relative kinetic energy: the contact slides.
    let v0 = 1e-3;
    let mut sim = sheared_pair(1e-4, v0);
    let m = sim.particles.mass[0];
    let t = sim.law.tangential_constants(2.0 * R, R, 2.0 / m);
    let e0 = total_energy(&sim);
    let mut largest = 0.0f64;
    for _ in 0..2000 {
        sim.step().unwrap();
        // The tangential part of the force on the particle of id 0.
        let p = &sim.particles;
        let (a, b) = if p.id[0] == 0 { (0, 1) } else { (1, 0) };
        let n = (p.position[b] - p.position[a]).normalize();
        let f = p.force[a];
        largest = largest.max((f - f.dot(n) * n).length());
    }
    assert!(
        largest <= t.cap * (1.0 + 1e-9) && largest > 0.999 * t.cap,
        "largest tangential force {largest}, cap {}",
        t.cap
    );
    let lost = e0 - total_energy(&sim);
    assert!(lost > 0.0, "slip must dissipate: {lost}");
}

/// A small bonded cluster filling a periodic box, shaken and spinning, drifting along x
/// at `drift` [√(E/ρ)]: `skin` [L] sets how often the list is rebuilt, `shear_strength`
/// the pairs' σ_t,max [E].
fn shaken_cluster(skin: f64, restitution: f64, shear_strength: f64, drift: f64) -> Simulation {
    let law = law(restitution, 0.15, shear_strength);
    let side = 0.06;
    let mut p = Particles::default();
    let mut seed = 0x9e3779b97f4a7c15u64;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    // A jittered simple cubic arrangement at contact distance: 6 × 6 × 6 sites.
    let a = side / 6.0;
    for i in 0..6 {
        for j in 0..6 {
            for k in 0..6 {
                let x = DVec3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * a;
                let jitter = DVec3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5) * 0.02 * a;
                let v = DVec3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5) * 0.02 + DVec3::X * drift;
                let r = 0.5 * a * (0.97 + 0.06 * rnd());
                p.push(x + jitter, v, r, 1.0);
            }
        }
    }
    let domain = Domain::new(DVec3::splat(side), [true; 3]);
    let mut sim = Simulation::new(p, domain, law, Vec::new(), settings(&law, 0.05, skin));
    // By id: the particles are already sorted by cell, in an order the skin sets.
    let p = &mut sim.particles;
    for (u, id) in p.spin.iter_mut().zip(&p.id) {
        *u = DVec3::new(0.0, 0.0, 0.01 * ((id % 7) as f64 - 3.0));
    }
    sim
}

/// The forces and spin forces the kernel sums equal those of the reference law
/// evaluated pair by pair (minimum image, every pair once, its history as the engine
/// holds it), to round-off.
#[test]
fn the_kernel_sums_the_reference_law() {
    let mut sim = shaken_cluster(0.1 * R, 0.9, 0.1, 0.05);
    sim.run(150).unwrap();
    sim.evaluate_forces();
    let p = &sim.particles;
    let n = p.len();
    let (mut force, mut spin_force) = (vec![DVec3::ZERO; n], vec![DVec3::ZERO; n]);
    let mut with_history = 0;
    for i in 0..n {
        for j in i + 1..n {
            let d = sim.domain.minimum_image(p.position[j] - p.position[i]);
            let (ri, rj) = (p.radius[i], p.radius[j]);
            let c = sim.law.constants(ri, rj);
            let gap = d.length() - ri - rj;
            if gap > c.cutoff {
                continue;
            }
            let unit = d / d.length();
            let v = p.velocity[j] - p.velocity[i];
            let q = 1.0 / p.mass[i] + 1.0 / p.mass[j];
            let damping = sim
                .law
                .damping(c.stiffness, 1.0 / p.mass[i], 1.0 / p.mass[j]);
            let normal = (c.force(gap) + damping * v.dot(unit)) * unit;
            let history = sim.pair_history(p.id[i], p.id[j]).unwrap_or_default();
            with_history += (history != DVec3::ZERO) as usize;
            let t = sim
                .law
                .tangential_constants(ri + rj, ri.min(rj), q)
                .evaluate(unit, gap, c.cutoff, v, p.spin[i] + p.spin[j], history, 0.0);
            force[i] += normal + t.force;
            force[j] -= normal + t.force;
            spin_force[i] += t.spin_force;
            spin_force[j] += t.spin_force;
        }
    }
    assert!(with_history > n, "{with_history} pairs with a history");
    let scale = force.iter().map(|f| f.length()).fold(0.0, f64::max);
    let g_scale = spin_force.iter().map(|f| f.length()).fold(0.0, f64::max);
    assert!(g_scale > 0.0);
    for i in 0..n {
        assert!(
            (p.force[i] - force[i]).length() < 1e-10 * scale,
            "particle {i}: {} vs {}",
            p.force[i],
            force[i]
        );
        assert!(
            (p.spin_force[i] - spin_force[i]).length() < 1e-10 * g_scale,
            "particle {i}: {} vs {}",
            p.spin_force[i],
            spin_force[i]
        );
    }
}

/// Every pair keeps its history through the rebuilds, whatever their frequency: a
/// cluster drifting through the periodic box (wraps) with rebuilds every few steps
/// (re-sorts, changes of owner and of image) ends with the histories of the same
/// cluster rebuilt rarely, to round-off.
#[test]
fn histories_survive_rebuilds_wraps_and_changes_of_owner() {
    let mut often = shaken_cluster(0.02 * R, 0.9, 0.1, 0.05);
    let mut rarely = shaken_cluster(0.6 * R, 0.9, 0.1, 0.05);
    let steps = 400;
    often.run(steps).unwrap();
    rarely.run(steps).unwrap();
    assert!(
        often.neighbours.builds > 4 * rarely.neighbours.builds.max(1),
        "{} vs {} builds",
        often.neighbours.builds,
        rarely.neighbours.builds
    );
    // The drift of 0.05 over the run crosses the box boundary along x.
    assert!(often.time * 0.05 > 0.1 * often.domain.lengths.x);
    let n = often.len() as u32;
    let (mut compared, mut largest, mut worst) = (0, 0.0f64, 0.0f64);
    for a in 0..n {
        for b in a + 1..n {
            let (x, y) = (often.pair_history(a, b), rarely.pair_history(a, b));
            let (x, y) = (x.unwrap_or_default(), y.unwrap_or_default());
            if x == DVec3::ZERO && y == DVec3::ZERO {
                continue;
            }
            compared += 1;
            largest = largest.max(y.length());
            worst = worst.max((x - y).length());
        }
    }
    assert!(compared > 100, "{compared} pairs with a history");
    assert!(
        worst < 1e-6 * largest,
        "worst difference {worst} of {largest}"
    );
}

/// Without damping and below the cap, the shaken cluster keeps its energy
/// (translation, rotation, normal and tangential springs) to the integrator's order:
/// halving dt divides the largest deviation by about four.
#[test]
fn without_damping_the_energy_is_kept_to_second_order() {
    let drift = |factor: f64| {
        let mut sim = shaken_cluster(0.3 * R, 1.0, 10.0, 0.0);
        sim.settings.dt *= factor;
        let e0 = total_energy(&sim);
        let scale = sim.kinetic_energy() + sim.rotational_energy();
        let steps = (300.0 / factor) as u64;
        let mut worst = 0.0f64;
        sim.open_energy_ledger();
        for _ in 0..steps / 10 {
            sim.run(10).unwrap();
            worst = worst.max((total_energy(&sim) - e0).abs());
        }
        let b = sim.energy_balance().unwrap();
        (worst / scale, b.residual().abs() / scale)
    };
    let (coarse, coarse_ledger) = drift(1.0);
    let (fine, fine_ledger) = drift(0.5);
    eprintln!("energy: {coarse:.3e} then {fine:.3e}; ledger residual {coarse_ledger:.3e} then {fine_ledger:.3e}");
    assert!(coarse < 2e-3 && fine < coarse / 2.5, "{coarse} then {fine}");
    assert!(
        fine_ledger < 1e-3 && fine_ledger < coarse_ledger,
        "{coarse_ledger} then {fine_ledger}"
    );
}
