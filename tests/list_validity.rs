//! Between two builds the neighbour list holds every pair that can interact. The list is
//! rebuilt when a particle has moved more than skin/2 since the build (SPEC §3); checked
//! here by brute force at every step of a sliding run whose driven body moves three
//! times as fast as the default, so that pairs of a free particle and a body particle
//! close in quickly.

mod common;
use common::{build, periodic_images, scene_config, SMALL_SLIDING};
use thirdbody::sim::{Simulation, FREE};

/// The pairs (i, j), i < j, not both rigid, that interact now through some periodic
/// image (gap ≤ δ_cut), and whether each is in the list.
fn interacting_pairs(sim: &Simulation) -> Vec<(usize, usize, bool)> {
    let p = &sim.particles;
    let images_of_a_pair = periodic_images(&sim.domain);
    let mut out = Vec::new();
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            if p.body[i] != FREE && p.body[j] != FREE {
                continue;
            }
            let c = sim.law.constants(p.radius[i], p.radius[j]);
            let interacts = images_of_a_pair.iter().any(|&(_, shift)| {
                let d = p.position[j] - p.position[i] + shift;
                d.length() - p.radius[i] - p.radius[j] <= c.cutoff
            });
            if interacts {
                let listed = sim.neighbours.partners(i).any(|k| k == j)
                    || sim.neighbours.partners(j).any(|k| k == i);
                out.push((i, j, listed));
            }
        }
    }
    out
}

#[test]
fn every_interacting_pair_is_listed_at_every_step_of_a_fast_slide() {
    let text = SMALL_SLIDING.replace("velocity = 0.1", "velocity = 0.3");
    let mut sim = build(&scene_config(&text)).sim;
    let builds = sim.neighbours.builds;
    let (mut checked, mut rigid_partner) = (0usize, 0usize);
    for step in 0..300 {
        sim.step().unwrap();
        for (i, j, listed) in interacting_pairs(&sim) {
            assert!(
                listed,
                "step {step}: pair ({i}, {j}) interacts but is not listed"
            );
            checked += 1;
            rigid_partner +=
                (sim.particles.body[i] != FREE || sim.particles.body[j] != FREE) as usize;
        }
    }
    let builds = sim.neighbours.builds - builds;
    assert!(
        builds >= 5,
        "{builds} builds: the test must span several list lifetimes"
    );
    assert!(
        rigid_partner > 0 && checked > 100 * 300,
        "{checked} pair-steps, {rigid_partner} with a body"
    );
}
