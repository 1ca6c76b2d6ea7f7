//! Numerical stability at the extremes of every knob (issue: speed for accuracy). Each
//! case runs a small system and either stays finite and physical or stops with the
//! blow-up error; none may produce NaN. The stable region found is in docs/stability.md.

mod common;
use common::*;
use glam::DVec3;
use thirdbody::analysis::clusters::{find_clusters, BodyTag};
use thirdbody::frame::{Frame, FrameContent};
use thirdbody::runner::PackingCache;
use thirdbody::scene::{build_scene, Scene};
use thirdbody::sim::BlowUp;

/// The small sliding system with extra TOML appended (sections or overrides).
fn sliding(extra: &[&str]) -> Scene {
    let extra: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
    let config = thirdbody::config::SceneConfig::parse(SMALL_SLIDING, "<test>", &extra)
        .unwrap_or_else(|e| panic!("{e}"));
    cached(&config)
}

/// Builds a scene with the packings cached between tests (as the CLI tests do).
fn cached(config: &thirdbody::config::SceneConfig) -> Scene {
    let mut cache = PackingCache {
        dir: Some(std::env::temp_dir().join("thirdbody-test-cache")),
        hits: 0,
        misses: 0,
        warnings: Vec::new(),
    };
    build_scene(config, &mut cache, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// Runs `steps` steps and checks that every particle stays finite.
fn runs_stably(scene: &mut Scene, steps: u64, what: &str) {
    if let Err(e) = scene.sim.run(steps) {
        panic!("{what}: {e}");
    }
    let p = &scene.sim.particles;
    assert!(
        p.position.iter().chain(&p.velocity).all(|v| v.is_finite()),
        "{what}: non-finite state"
    );
}

/// Mean normal stress on the driven body over the run [E] (the particles' force on it
/// per area, time-averaged).
fn mean_body_pressure(scene: &mut Scene) -> f64 {
    let (forces, _) = scene.sim.take_body_force_means();
    let driven = scene
        .sim
        .bodies
        .iter()
        .position(|b| !b.is_fixed())
        .expect("a driven body");
    forces[driven].y / scene.sim.domain.area_xz()
}

#[test]
fn time_step_factor_from_small_to_past_the_stability_limit() {
    // Velocity Verlet on the stiffest, lightest pair is stable for ω dt < 2; in a packing
    // the highest mode is stiffer than one pair, and the limit found here (docs) lies
    // between 0.3 and 0.5 of √(m_min/k_max). Default 0.1.
    runs_stably(
        &mut sliding(&["integration.dt_factor=0.01"]),
        300,
        "dt_factor 0.01",
    );
    runs_stably(
        &mut sliding(&["integration.dt_factor=0.3"]),
        3000,
        "dt_factor 0.3",
    );
    let mut scene = sliding(&["integration.dt_factor=1.0"]);
    match scene.sim.run(3000) {
        Err(BlowUp::TooFast { .. }) | Err(BlowUp::NonFinite { .. }) => {}
        Ok(()) => panic!("dt_factor 1.0 must blow up"),
    }
}

#[test]
fn pressure_from_zero_to_a_fifth_of_e() {
    let mut free = sliding(&["sliding.pressure=0.0"]);
    runs_stably(&mut free, 2000, "p_N = 0");
    let mut hard = sliding(&["sliding.pressure=0.2"]);
    runs_stably(&mut hard, 3000, "p_N = 0.2 E");
    // Under 0.2 E the solid is compressed by ~p/E = 20%, and the load it carries
    // balances the imposed pressure (the body's momentum balance, averaged).
    let p = mean_body_pressure(&mut hard);
    assert!(
        (p.abs() - 0.2).abs() < 0.01 * 0.2,
        "mean normal stress {p:e} E"
    );
}

/// Building the scene or running it stops with the blow-up error (no panic, no NaN, no
/// hang): [`BlowUp`] from the packing's relaxation or from the run, nothing else (a
/// material or configuration error would not be the instability found).
fn fails_loudly(extra: &[&str], what: &str) {
    let extra: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
    let config = thirdbody::config::SceneConfig::parse(SMALL_SLIDING, "<test>", &extra)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut cache = PackingCache {
        dir: Some(std::env::temp_dir().join("thirdbody-test-cache")),
        hits: 0,
        misses: 0,
        warnings: Vec::new(),
    };
    let blow_up = match build_scene(&config, &mut cache, &mut |_| {}) {
        Err(thirdbody::scene::SceneError::Packing(b)) => b,
        Err(e) => panic!("{what}: not the blow-up error: {e}"),
        Ok(mut scene) => match scene.sim.run(2000) {
            Err(b) => b,
            Ok(()) => panic!("{what} was found unstable (docs/stability.md); it now runs: update the docs and this test"),
        },
    };
    let text = blow_up.to_string();
    assert!(
        matches!(blow_up, BlowUp::NonFinite { .. } | BlowUp::TooFast { .. })
            && text.contains("blew up at step")
            && text.contains("lower dt_factor"),
        "{what}: {text}"
    );
    eprintln!("{what}: {text}");
}

#[test]
fn strength_from_two_hundredths_to_half_of_e() {
    runs_stably(
        &mut sliding(&["material.strength=0.02"]),
        2000,
        "σ_m = 0.02 E",
    );
    runs_stably(
        &mut sliding(&["material.strength=0.2"]),
        2000,
        "σ_m = 0.2 E",
    );
    // δ_f = d*σ_m/8 grows with σ_m: the box must stay thicker than the neighbour list's
    // cutoff 2 r_max + δ_cut + skin.
    // Found: from σ_m = 0.3 E the packing explodes when cohesion is switched on (δ_e =
    // σ_m(r_i + r_j)/E reaches second neighbours); the error says so and stops.
    let thick = "sliding.thickness=0.04";
    fails_loudly(&["material.strength=0.5", thick], "σ_m = 0.5 E");
}

#[test]
fn restitution_zero_and_one() {
    runs_stably(&mut sliding(&["material.restitution=0.0"]), 2000, "η = 0");
    runs_stably(&mut sliding(&["material.restitution=1.0"]), 2000, "η = 1");
}

#[test]
fn long_softening_and_large_pairs() {
    // d* = 0.5 L: δ_f = d*σ_m/8 ≫ δ_e. d* = 0.05 L: d_m = d*/8 < d0, every pair large.
    let thick = "sliding.thickness=0.04";
    runs_stably(
        &mut sliding(&["material.critical_length=0.3", thick]),
        2000,
        "d* = 0.3 L",
    );
    runs_stably(
        &mut sliding(&["material.critical_length=0.05"]),
        2000,
        "d* = 0.05 L",
    );
    // Found: d* = 0.5 L (δ_f = 0.625 d0 at σ_m = 0.1 E) explodes in the packing when
    // cohesion is switched on, like σ_m ≥ 0.3 E; the error says so and stops.
    fails_loudly(&["material.critical_length=0.5", thick], "d* = 0.5 L");
}

/// A `[box]` scene with explicit particles (periodic in x and z).
fn explicit(particles: &[(DVec3, f64, DVec3)], size: [f64; 3], extra: &str) -> Scene {
    let mut text = format!(
        "version = 1\nname = \"explicit\"\nseed = 1\n{extra}\n[run]\nsteps = 10\n[box]\nsize = [{}, {}, {}]\nperiodic = [true, false, true]\n",
        size[0], size[1], size[2]
    );
    for (x, r, v) in particles {
        text.push_str(&format!(
            "[[particle]]\nposition = [{}, {}, {}]\nradius = {r}\nvelocity = [{}, {}, {}]\n",
            x.x, x.y, x.z, v.x, v.y, v.z
        ));
    }
    cached(&scene_config(&text))
}

#[test]
fn large_initial_overlaps_push_apart_without_blowing_up() {
    // Two spheres overlapping by half a radius: the elastic energy ½kδ² turns into
    // motion; with dt ∝ √(m/k) a step moves them ~C_dt·δ·√2 = 0.035 d0 at most.
    let r = 0.005;
    let mut scene = explicit(
        &[
            (DVec3::new(0.05, 0.05, 0.05), r, DVec3::ZERO),
            (DVec3::new(0.05 + 1.5 * r, 0.05, 0.05), r, DVec3::ZERO),
            (DVec3::new(0.05, 0.05 + 1.2 * r, 0.05), r, DVec3::ZERO),
        ],
        [0.1, 0.1, 0.1],
        "[material]\nstrength = 0.1\ncritical_length = 0.1",
    );
    let p0 = scene.sim.momentum();
    runs_stably(&mut scene, 2000, "large overlaps");
    assert!((scene.sim.momentum() - p0).length() < 1e-12);
}

#[test]
fn a_system_of_a_few_particles() {
    let r = 0.005;
    let mut scene = explicit(
        &[(DVec3::new(0.01, 0.02, 0.01), r, DVec3::new(0.01, 0.0, 0.0))],
        [0.03, 0.04, 0.03],
        "",
    );
    runs_stably(&mut scene, 500, "one particle");
    let mut scene = explicit(
        &[
            (DVec3::new(0.01, 0.02, 0.01), r, DVec3::new(0.01, 0.0, 0.0)),
            (DVec3::new(0.021, 0.02, 0.01), r, DVec3::ZERO),
        ],
        [0.04, 0.04, 0.03],
        "",
    );
    runs_stably(&mut scene, 2000, "two particles");
}

#[test]
fn a_wear_particle_crossing_the_periodic_boundary_stays_whole() {
    // A bonded clump of 7 spheres (a centre and its 6 axis neighbours at contact)
    // drifting along x through the periodic boundary of a box 0.08 L long, for more
    // than one box length: it must stay one cluster with unchanged bond lengths
    // (pairs across the boundary take their minimum image).
    let r = 0.005;
    let v = DVec3::new(0.5, 0.0, 0.0);
    let c = DVec3::new(0.0, 0.05, 0.05);
    let mut ps = vec![(c, r, v)];
    for a in 0..3 {
        for s in [-1.0, 1.0] {
            let mut d = DVec3::ZERO;
            d[a] = s * 2.0 * r;
            let mut x = c + d;
            x.x = x.x.rem_euclid(0.08);
            ps.push((x, r, v));
        }
    }
    ps[0].0.x = 0.0;
    let mut scene = explicit(
        &ps,
        [0.08, 0.1, 0.1],
        "[material]\nstrength = 0.1\ncritical_length = 0.1",
    );
    let dt = scene.sim.settings.dt;
    let steps = (1.5 * 0.08 / (v.x * dt)).ceil() as u64;
    runs_stably(&mut scene, steps, "drifting clump");
    let frame = Frame::capture(
        &mut scene.sim,
        &scene.kind,
        FrameContent {
            particles: true,
            pairs: true,
        },
    );
    let pairs = frame.pairs.as_ref().expect("pairs");
    let body = vec![BodyTag::Free; 7];
    let report = find_clusters(7, pairs, &body, &scene.sim.particles.radius);
    assert_eq!(report.clusters.len(), 1, "the clump broke: {pairs:?}");
    assert_eq!(pairs.len(), 6, "six bonds");
    // The centre travelled 1.5 box lengths.
    let travelled = scene.sim.time * v.x;
    assert!(travelled > 0.08);
}
