//! Gap-controlled sliding (`sliding.normal = "gap"`): the top body's height is imposed
//! and p_N is measured. The gap of a finished pressure-controlled run, imposed on the
//! same system, must give back that run's p_N.

mod common;
use common::*;
use thirdbody::config::SceneConfig;
use thirdbody::frame::{Frame, FrameContent};
use thirdbody::scene::{Scene, SceneKind, TOP};

/// The tiny sliding system of the CLI tests (L = H = 0.1, d0 = 0.01, B = 3 d0, the
/// normal-only law), with `extra` overrides.
fn tiny(extra: &[&str]) -> SceneConfig {
    let text = r#"
version = 1
name = "tiny-gap"
seed = 5
[material]
strength = 0.1
critical_length = 0.1
poisson_ratio = 0.25
[sliding]
length = 0.1
height = 0.1
thickness = 0.03
pressure = 0.01
velocity = 0.1
"#;
    let sets: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
    SceneConfig::parse(text, "<test>", &sets).unwrap_or_else(|e| panic!("{e}"))
}

fn initial_height(scene: &Scene) -> f64 {
    match scene.kind {
        SceneKind::Sliding { initial_height, .. } => initial_height,
        _ => panic!("not a sliding scene"),
    }
}

/// The y coordinates of the top body's particles, sorted (the list's rebuilds reorder
/// the particles; a rigid translation along y keeps the sorted order).
fn top_heights(scene: &Scene) -> Vec<f64> {
    let p = &scene.sim.particles;
    let mut ys: Vec<f64> = (0..p.len())
        .filter(|&i| p.body[i] == TOP as u8)
        .map(|i| p.position[i].y)
        .collect();
    ys.sort_by(f64::total_cmp);
    ys
}

#[test]
fn a_held_gap_keeps_the_top_body_at_its_height_exactly_and_p_n_is_measured() {
    let mut scene = build(&tiny(&["sliding.normal=\"gap\""]));
    let before = top_heights(&scene);
    let h0 = initial_height(&scene);
    for _ in 0..20 {
        scene.sim.run(100).unwrap();
        // The imposed y-displacement of a held gap is 0 at every step: the particles of
        // the top body do not move along y at all, not even by round-off.
        assert_eq!(scene.sim.bodies[TOP].displacement.y, 0.0);
        assert_eq!(top_heights(&scene), before);
        assert_eq!(scene.sim.bodies[TOP].velocity.y, 0.0);
        assert_eq!(scene.sim.bodies[TOP].velocity.x, 0.1);
    }
    let frame = Frame::capture(&mut scene.sim, &scene.kind, FrameContent::default());
    let s = frame.sliding.unwrap();
    assert_eq!(
        s.imposed_pressure, None,
        "nothing is imposed under gap control"
    );
    assert_eq!(s.height, h0);
    assert!(s.distance > 0.0);
    // The stacked halves just touch: the measured normal stress is whatever the contacts
    // carry, finite and well below the material's strength (0.1 E).
    assert!(s.p_n.is_finite() && s.p_n.abs() < 0.1, "p_N {}", s.p_n);
    assert!(s.p_n != 0.0, "the normal force on the top body is measured");
}

#[test]
fn a_ramped_gap_closes_by_gap_change_over_gap_ramp_then_holds() {
    let (change, ramp) = (0.004, 0.002);
    let mut scene = build(&tiny(&[
        "sliding.normal=\"gap\"",
        &format!("sliding.gap_change={change}"),
        &format!("sliding.gap_ramp={ramp}"),
    ]));
    let before = top_heights(&scene);
    let dt = scene.sim.settings.dt;
    let ramp_steps = (ramp / (0.1 * dt)).ceil() as u64;
    // Halfway along the ramp, the body has moved by half the change (to round-off of
    // the sum of per-step displacements).
    scene.sim.run(ramp_steps / 2).unwrap();
    let d = scene.sim.bodies[TOP].displacement;
    let expected = -change * (d.x / ramp);
    assert!((d.y - expected).abs() < 1e-14, "{} vs {expected}", d.y);
    scene.sim.run(ramp_steps / 2 + 10).unwrap();
    assert!(scene.sim.bodies[TOP].displacement.x > ramp);
    // Past the ramp: exactly H0 − gap_change, and then held.
    assert_eq!(scene.sim.bodies[TOP].displacement.y, -change);
    let at_end = top_heights(&scene);
    for (a, b) in at_end.iter().zip(&before) {
        assert!(
            (a - b + change).abs() < 1e-14,
            "moved by {} not −{change}",
            a - b
        );
    }
    scene.sim.run(500).unwrap();
    assert_eq!(top_heights(&scene), at_end);
    let frame = Frame::capture(&mut scene.sim, &scene.kind, FrameContent::default());
    let s = frame.sliding.unwrap();
    assert_eq!(s.height, initial_height(&scene) - change);
    // Compressed by 4 % of H: the halves push back on the top body.
    assert!(s.p_n > 0.0, "p_N {} after a compression", s.p_n);
}

/// Means of `(height, p_N)` over the frames, captured every `every` steps for `steps`
/// steps, from a sliding distance of `from` [L] on.
fn run_means(scene: &mut Scene, steps: u64, every: u64, from: f64) -> (f64, f64) {
    let mut rows = Vec::new();
    for _ in 0..steps / every {
        scene.sim.run(every).unwrap();
        let f = Frame::capture(&mut scene.sim, &scene.kind, FrameContent::default());
        let s = f.sliding.unwrap();
        if s.distance >= from {
            rows.push((s.height, s.p_n));
        }
    }
    let n = rows.len() as f64;
    assert!(n > 100.0, "{n} frames");
    (
        rows.iter().map(|r| r.0).sum::<f64>() / n,
        rows.iter().map(|r| r.1).sum::<f64>() / n,
    )
}

#[test]
fn the_gap_of_a_pressure_run_gives_back_its_pressure() {
    // 3 L of sliding (60 000 steps), a frame every 100 steps, means from 0.3 L on.
    let (steps, every, from) = (60_000, 100, 0.3);
    // Pressure control: the imposed p_N = 0.01 E compacts the system to a mean height.
    let mut pressure_run = build(&tiny(&[]));
    let h0 = initial_height(&pressure_run);
    let (height, p_n_pressure) = run_means(&mut pressure_run, steps, every, from);
    let compaction = h0 - height;
    // Gap control on the same system: close the gap by that compaction over the first
    // 0.1 L of sliding, then hold it; the measured p_N must come back to 0.01 E.
    let mut gap_run = build(&tiny(&[
        "sliding.normal=\"gap\"",
        &format!("sliding.gap_change={compaction}"),
        "sliding.gap_ramp=0.1",
    ]));
    let (held, p_n_gap) = run_means(&mut gap_run, steps, every, from);
    println!(
        "H0 {h0:.6} L; pressure run: mean height {height:.6} L (compaction {compaction:.6}), \
         mean p_N {p_n_pressure:.5} E; gap run: height {held:.6} L, mean p_N {p_n_gap:.5} E"
    );
    assert!(compaction > 0.0 && compaction < 0.5 * h0);
    assert!((held - height).abs() < 1e-12);
    // The pressure run's own time-averaged p_N is the imposed one (tests/sliding.rs).
    // The gap run's p_N, measured through the same contacts, fluctuates by about ±5 %
    // between means over 0.5 L at this size (seeds 5, 7, 11 measured with the CLI:
    // whole-window means +0.5 %, −2.6 %, −4.9 % off 0.01 E); 10 % is the issue's bound,
    // above 3 standard errors of the mean and the loading-path difference together.
    assert!((p_n_pressure - 0.01).abs() < 0.01 * 0.01, "{p_n_pressure}");
    assert!(
        (p_n_gap - 0.01).abs() < 0.1 * 0.01,
        "gap-controlled p_N {p_n_gap} E vs the imposed 0.01 E"
    );
}

#[test]
fn gap_keys_are_checked() {
    let parse = |sets: &[&str]| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        SceneConfig::parse(
            "version = 1\n[sliding]\nlength = 0.1\nheight = 0.1\n",
            "scene.toml",
            &sets,
        )
        .err()
        .map(|e| e.to_string())
    };
    let e = parse(&["sliding.gap_change=0.01", "sliding.gap_ramp=0.1"]).unwrap();
    assert!(
        e.contains("sliding.gap_change") && e.contains("sliding.normal"),
        "{e}"
    );
    let e = parse(&["sliding.normal=\"gap\"", "sliding.gap_change=0.01"]).unwrap();
    assert!(e.contains("sliding.gap_ramp"), "{e}");
    let e = parse(&[
        "sliding.normal=\"gap\"",
        "sliding.gap_change=0.06",
        "sliding.gap_ramp=0.1",
    ])
    .unwrap();
    assert!(
        e.contains("sliding.gap_change") && e.contains("0.06"),
        "{e}"
    );
    let e = parse(&["sliding.normal=\"gap\"", "sliding.gap_ramp=-1"]).unwrap();
    assert!(e.contains("sliding.gap_ramp"), "{e}");
    let e = parse(&["sliding.normal=\"fixed\""]).unwrap();
    assert!(e.contains("sliding.normal") || e.contains("normal"), "{e}");
    assert_eq!(parse(&["sliding.normal=\"gap\""]), None);
    assert_eq!(
        parse(&[
            "sliding.normal=\"gap\"",
            "sliding.gap_change=-0.01",
            "sliding.gap_ramp=0.5"
        ]),
        None,
        "opening the gap is allowed"
    );
}
