//! The neighbour list in a thin periodic box with a large skin: every periodic image of a
//! pair within reach is listed at a build, so a pair that comes into range through an
//! image other than the one nearest at the build is found before the next build. The
//! list-based forces must equal, at every step, a brute-force sum over every pair and
//! every periodic image computed directly from the pair law.

mod common;
use common::periodic_images;
use glam::DVec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use thirdbody::model::{LargePairRule, Material, PairLaw};
use thirdbody::scene::time_step;
use thirdbody::sim::{Domain, Particles, Precision, Simulation, SimulationSettings};

/// Forces on every particle by brute force: all pairs i < j, all 27 images on the
/// periodic axes, the pair law's normal force plus damping (SPEC §2) wherever the gap is
/// within δ_cut. Returns the forces [E·L²], the sum over each particle's pairs of the
/// magnitudes of the elastic and damping terms (the scale of its round-off), the number of
/// interactions through an image that was not the minimum image at the last list build,
/// and the number of pairs interacting through two images at once.
fn brute_force(sim: &Simulation) -> (Vec<DVec3>, Vec<f64>, usize, usize) {
    let p = &sim.particles;
    let domain = &sim.domain;
    let built = &sim.neighbours.built_positions;
    let images_of_a_pair = periodic_images(domain);
    let n = p.len();
    let (mut force, mut scale) = (vec![DVec3::ZERO; n], vec![0.0; n]);
    let (mut other_image, mut two_images) = (0, 0);
    for i in 0..n {
        for j in i + 1..n {
            let mut images = 0;
            let (_, nearest_at_build) = domain.minimum_image_code(built[j] - built[i]);
            for &(code, shift) in &images_of_a_pair {
                let d = p.position[j] - p.position[i] + shift;
                let dist = d.length();
                let gap = dist - p.radius[i] - p.radius[j];
                let c = sim.law.constants(p.radius[i], p.radius[j]);
                if gap > c.cutoff {
                    continue;
                }
                let q = |k: usize| 1.0 / p.mass[k];
                let damping = sim.law.damping(c.stiffness, q(i), q(j));
                let v_n = (p.velocity[j] - p.velocity[i]).dot(d) / dist;
                // Force on i: (F_N + c v_N) along d (attraction and closing pull i to j).
                let f = (c.force(gap) + damping * v_n) / dist * d;
                force[i] += f;
                force[j] -= f;
                // Round-off scale: the elastic and damping terms may nearly cancel.
                let terms = c.force(gap).abs() + (damping * v_n).abs();
                scale[i] += terms;
                scale[j] += terms;
                if code as u32 != nearest_at_build {
                    other_image += 1;
                }
                images += 1;
            }
            two_images += (images > 1) as usize;
        }
    }
    (force, scale, other_image, two_images)
}

/// Thickness 0.5% above 2(2 r_max + δ_cut), where at most one image of a pair interacts;
/// a skin of 0.8 d0 puts the list cutoff well beyond half the thickness, so both z images
/// of many pairs are within reach at a build.
#[test]
fn list_forces_match_an_all_images_brute_force_in_a_thin_periodic_box() {
    let two_images = thin_box_forces(2.01, 0.8, 17);
    // Two images of a pair are a thickness apart, more than twice the longest
    // interaction distance: they cannot both be within it.
    assert_eq!(
        two_images, 0,
        "pair-steps interacting through two images in a box thicker than 2 (2 r_max + δ_cut)"
    );
}

/// Thickness 1.3 (2 r_max + δ_cut), the list's cutoff (skin 0.25 d0) just inside it: a
/// pair can interact through both of its z images at once, which the packing's axis
/// hold (2 r_max + δ_cut + skin/2) allows.
#[test]
fn list_forces_match_an_all_images_brute_force_where_pairs_interact_through_two_images() {
    let two_images = thin_box_forces(1.3, 0.25, 23);
    assert!(
        two_images > 0,
        "no pair interacting through two images at once"
    );
}

/// Runs 400 stirred steps of 160 cohesive particles in a box of thickness
/// `thickness` × (2 r_max + δ_cut) with a Verlet skin of `skin` d0, checking the list's
/// forces against the brute force at every step; returns the pair-steps interacting
/// through two images at once.
fn thin_box_forces(thickness: f64, skin: f64, seed: u64) -> usize {
    let d0 = 0.01;
    let (r_min, r_max) = (0.5 * d0, 0.55 * d0);
    let material = Material::new(0.1, 3.125e-5, 0.8, LargePairRule::Strength).unwrap();
    let law = PairLaw::new(&material);
    let interaction = 2.0 * r_max + law.max_cutoff(r_min, r_max);
    let lengths = DVec3::new(12.0 * d0, 12.0 * d0, thickness * interaction);
    let skin = skin * d0;
    assert!(interaction + skin > 0.5 * lengths.z && interaction + skin <= lengths.z);
    let domain = Domain::new(lengths, [true; 3]);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut particles = Particles::default();
    let speed = 0.2;
    let mut centres: Vec<(DVec3, f64)> = Vec::new();
    let images_of_a_pair = periodic_images(&domain);
    while centres.len() < 160 {
        let x = DVec3::new(
            rng.random::<f64>() * lengths.x,
            rng.random::<f64>() * lengths.y,
            rng.random::<f64>() * lengths.z,
        );
        let r = r_min + (r_max - r_min) * rng.random::<f64>();
        // Small overlaps at most (through any image): a random packing, not a blow-up.
        let clear = centres.iter().all(|&(y, s)| {
            images_of_a_pair
                .iter()
                .all(|&(_, shift)| (y - x + shift).length() > 0.95 * (r + s))
        });
        if clear {
            centres.push((x, r));
        }
    }
    for &(x, r) in &centres {
        let v = DVec3::new(
            rng.random::<f64>() - 0.5,
            rng.random::<f64>() - 0.5,
            rng.random::<f64>() - 0.5,
        );
        particles.push(x, speed * v, r, 1.0);
    }
    let settings = SimulationSettings {
        dt: time_step(0.2, &law, 1.0, r_min, r_max),
        skin,
        reference_diameter: d0,
        max_step_displacement: 0.5,
        precision: Precision::Double,
        global_damping: 0.0,
    };
    let mut sim = Simulation::new(particles, domain, law, Vec::new(), settings);
    assert_eq!(sim.effective_skin(), skin, "the skin is not reduced");
    let (mut other_image, mut doubly_listed, mut two_images) = (0, 0, 0);
    for step in 0..400 {
        if step % 20 == 10 {
            // Stir again: cohesion and damping slow the particles down.
            for v in sim.particles.velocity.iter_mut() {
                *v += speed
                    * DVec3::new(
                        rng.random::<f64>() - 0.5,
                        rng.random::<f64>() - 0.5,
                        rng.random::<f64>() - 0.5,
                    );
            }
        }
        sim.step().unwrap();
        // The forces of the current velocities (the step's used the half-step ones).
        sim.evaluate_forces();
        let (expected, scale, other, two) = brute_force(&sim);
        other_image += other;
        two_images += two;
        for i in 0..sim.len() {
            let err = (sim.particles.force[i] - expected[i]).length();
            assert!(
                err <= 1e-12 * scale[i],
                "step {step}, particle {i}: list {:?} vs all images {:?}",
                sim.particles.force[i],
                expected[i]
            );
            let row: Vec<u32> = sim.neighbours.entries(i).to_vec();
            doubly_listed += row
                .iter()
                .enumerate()
                .filter(|&(k, &e)| row[..k].iter().any(|&f| (f ^ e) & ((1 << 27) - 1) == 0))
                .count();
        }
    }
    let builds = sim.neighbours.builds;
    assert!(
        builds > 10,
        "{builds} builds: the test must cross many builds"
    );
    assert!(doubly_listed > 0, "no pair listed through two images");
    assert!(
        other_image > 0,
        "no interaction through an image other than the nearest one at the build"
    );
    two_images
}
