//! The same seed gives bit-identical results for any thread count (a short sliding run).

mod common;
use common::*;
use thirdbody::sim::Simulation;

/// FNV-1a over every particle field, in id order, and the bodies.
fn state_hash(sim: &Simulation) -> u64 {
    let p = &sim.particles;
    let mut order: Vec<usize> = (0..p.len()).collect();
    order.sort_by_key(|&i| p.id[i]);
    let mut h: u64 = 0xcbf29ce484222325;
    let mut eat = |x: u64| {
        for b in x.to_le_bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x100000001b3);
        }
    };
    for &i in &order {
        for v in [p.position[i], p.velocity[i], p.force[i]] {
            eat(v.x.to_bits());
            eat(v.y.to_bits());
            eat(v.z.to_bits());
        }
    }
    if p.rotates() {
        for &i in &order {
            for v in [p.spin[i], p.spin_force[i]] {
                eat(v.x.to_bits());
                eat(v.y.to_bits());
                eat(v.z.to_bits());
            }
        }
    }
    for b in &sim.bodies {
        eat(b.displacement.y.to_bits());
        eat(b.velocity.y.to_bits());
        eat(b.force.x.to_bits());
    }
    h
}

#[test]
fn sliding_run_is_identical_with_one_and_two_threads() {
    identical_with_one_and_two_threads("f64");
}

#[test]
fn mixed_precision_run_is_identical_with_one_and_two_threads() {
    identical_with_one_and_two_threads("mixed");
}

#[test]
fn tangential_law_run_is_identical_with_one_and_two_threads() {
    let text = SMALL_SLIDING.replace("[sliding]", "poisson_ratio = 0.2\n[sliding]");
    let config = scene_config(&text);
    let run = |threads| {
        with_threads(threads, || {
            let mut scene = build(&config);
            assert!(scene.sim.particles.rotates());
            scene.sim.run(600).unwrap();
            let spin = scene.sim.rotational_energy();
            (
                state_hash(&scene.sim),
                scene.sim.neighbours.builds,
                spin.to_bits(),
            )
        })
    };
    let (h1, b1, s1) = run(1);
    let (h2, b2, s2) = run(2);
    assert!(b1 > 1, "the run must rebuild its list at least once");
    assert!(f64::from_bits(s1) > 0.0, "the particles must turn");
    assert_eq!((h1, b1, s1), (h2, b2, s2));
}

fn identical_with_one_and_two_threads(precision: &str) {
    let text = format!("{SMALL_SLIDING}\n[integration]\nprecision = \"{precision}\"\n");
    let config = scene_config(&text);
    let run = |threads| {
        with_threads(threads, || {
            let mut scene = build(&config);
            scene.sim.run(600).unwrap();
            (state_hash(&scene.sim), scene.sim.neighbours.builds)
        })
    };
    let (h1, b1) = run(1);
    let (h2, b2) = run(2);
    assert!(b1 > 1, "the run must rebuild its list at least once");
    assert_eq!((h1, b1), (h2, b2));
}

#[test]
fn energy_balance_is_identical_with_one_and_two_threads() {
    // The dissipated power is summed per slab in list order, slabs in index order.
    let scene = build(&scene_config(SMALL_SLIDING));
    let run = |threads| {
        let mut sim = scene.sim.clone();
        with_threads(threads, move || {
            sim.open_energy_ledger();
            sim.run(400).unwrap();
            let b = sim.energy_balance().unwrap();
            assert!(
                sim.neighbours.slabs.len() >= 2,
                "the parallel path must be taken"
            );
            [b.drive_work, b.load_work, b.dissipated, b.energy_change].map(f64::to_bits)
        })
    };
    assert_eq!(run(1), run(2));
}
