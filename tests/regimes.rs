//! Short real sliding runs of the regime scenes, measured as a run measures them.
//!
//! Shear band (σ_m = 0.2 E): once sliding is established the bodies are in full contact
//! and p_T ≈ τ_m = 0.22 σ_m (paper); the label is `shear-band`.
//! Mixed (σ_m = 0.1 E, the full 2022 law): wear particles appear, found by their
//! motion although they touch both bodies, and the TBL is less dense than the bulk.

mod common;
use common::*;
use thirdbody::analysis::Regime;
use thirdbody::config::SceneConfig;
use thirdbody::frame::{Frame, FrameContent};
use thirdbody::measure::{
    Analyzer, AnalyzerSettings, Observation, RawMeasurement, Summary, SummaryPoint, WearSettings,
};
use thirdbody::window_capture::{window_steps, WindowCapture};

fn regime_scene(name: &str, overrides: &[&str]) -> SceneConfig {
    let path = format!("{}/configs/regimes/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    SceneConfig::parse(&text, &path, &overrides).unwrap_or_else(|e| panic!("{e}"))
}

/// Runs the scene to its distance, measuring every frame as `run` does (each frame's
/// wear window captured before it).
fn measured_run(config: &SceneConfig) -> Vec<Observation> {
    let mut scene = build(config);
    let m = &config.measurements;
    let wear = WearSettings::from(m);
    let mut analyzer = Analyzer::new(AnalyzerSettings::from(m));
    let content = FrameContent {
        particles: true,
        pairs: true,
    };
    let steps = window_steps(
        config,
        &scene.kind,
        scene.sim.settings.dt,
        scene.frame_steps,
    );
    let mut window = WindowCapture::new(steps);
    let (every, end) = (scene.frame_steps, scene.run_steps);
    let next_frame = |s: u64| ((s / every + 1) * every).min(end);
    let mut observations = Vec::new();
    while scene.sim.step < end {
        let frame_step = next_frame(scene.sim.step);
        if let Some(c) = window.prepare(&scene.sim, frame_step) {
            scene.sim.run(c - scene.sim.step).unwrap();
            window.prepare(&scene.sim, frame_step);
        }
        scene.sim.run(frame_step - scene.sim.step).unwrap();
        let mut frame = Frame::capture(&mut scene.sim, &scene.kind, content);
        window.attach(&mut frame, &scene.sim);
        let raw = RawMeasurement::from_frame(&frame, m.bins, &wear).unwrap();
        observations.push(analyzer.push(raw));
    }
    observations
}

/// The regime scene `name` with `overrides`, run and measured: every frame's
/// observation and the run's summary, the first fifth of the run left out as the
/// start-up transient.
fn summarised_run(name: &str, overrides: &[&str]) -> (Vec<Observation>, Summary) {
    let config = regime_scene(name, overrides);
    let obs = measured_run(&config);
    let points: Vec<SummaryPoint> = obs.iter().map(SummaryPoint::from).collect();
    let s = Summary::of(&points, config.material.strength, 0.2);
    (obs, s)
}

#[test]
fn shear_band_carries_the_shear_strength() {
    // L = H = 0.2 (≈ 1400 particles), 1 L of sliding, a frame every 0.025 L.
    let (obs, s) = summarised_run(
        "shear-band",
        &[
            "sliding.length=0.2",
            "sliding.height=0.2",
            "run.distance=1.0",
            "output.frame_time=0.25",
        ],
    );
    let ratio = s.p_t_over_tau_m.unwrap();
    println!(
        "shear band: p_T = {:.4e} E = {ratio:.3} × 0.22 σ_m over {} frames",
        s.p_t.unwrap(),
        s.frames_used
    );
    assert!((0.7..=1.3).contains(&ratio), "p_T/(0.22 σ_m) = {ratio}");
    // Full contact: the steady frames are labelled shear-band.
    let steady: Vec<&Observation> = obs.iter().filter(|o| o.raw.distance >= 0.2).collect();
    let band = steady
        .iter()
        .filter(|o| o.regime == Regime::ShearBand)
        .count();
    assert!(
        band * 10 >= steady.len() * 9,
        "{band} of {} steady frames are shear-band",
        steady.len()
    );
    assert_eq!(obs.last().unwrap().regime, Regime::ShearBand);
    // A band carries the sliding: the motion rule finds no wear particle in it.
    let with_wear = obs.iter().filter(|o| o.raw.wear_particles > 0).count();
    assert_eq!(with_wear, 0, "{with_wear} frames with a wear particle");
}

/// The mixed regime of the paper's Fig. 2a (σ_m = 0.1 E, p_N = 0.01 E, d* = 0.1 L) under
/// the scene's full 2022 law (ν = 0.2, σ_t,max = σ_m), in a 0.3 L box over 3 L: the
/// band leaves the rigid layer for the interface, a gap opens between the bodies and
/// aggregates roll and bridge it. The motion rule sees them although they touch both
/// bodies, and the layer is loose. Measured (2026-12-22, the same realisation as
/// `thirdbody run`): 40 of 61 frames with a wear particle, ρ_TBL/ρ0 = 0.61 over the
/// 49 fits after the first fifth of the run. The normal-only law gives no wear particle
/// and ρ_TBL/ρ0 = 0.93 in this box (`docs/study.md`), which the bounds exclude. The
/// labels are printed, not asserted: aggregates of d* ≈ 0.1 L are a third of this box's
/// height, so the large-particle label (span > 0.3 H) takes 11 of the 31 late frames
/// here, and the run's summary, which stops at the first such frame, with it.
#[test]
fn mixed_regime_makes_wear_particles_and_a_loose_layer() {
    // L = H = 0.3 (≈ 3 100 particles), 3 L of sliding, a frame every 0.05 L.
    let (obs, s) = summarised_run(
        "mixed",
        &[
            "sliding.length=0.3",
            "sliding.height=0.3",
            "run.distance=3.0",
            "output.frame_time=0.5",
        ],
    );
    let with_wear = obs.iter().filter(|o| o.raw.wear_particles > 0).count();
    let second_half: Vec<&Observation> = obs.iter().filter(|o| o.raw.distance > 1.5).collect();
    let mixed = second_half
        .iter()
        .filter(|o| o.regime == Regime::Mixed)
        .count();
    println!(
        "mixed: {with_wear} of {} frames with a wear particle, ρ_TBL/ρ0 = {:?} ({} fits), {mixed} of {} late frames mixed",
        obs.len(),
        s.rho_tbl_over_rho0,
        s.fits,
        second_half.len()
    );
    // ρ_TBL over every converged fit after the start-up (not the summary's, which
    // stops at the first large-particle frame).
    let end = obs.last().unwrap().raw.distance;
    let fits: Vec<f64> = obs
        .iter()
        .filter(|o| o.raw.distance >= 0.2 * end)
        .filter_map(|o| o.rho_tbl)
        .collect();
    assert!(fits.len() * 2 >= obs.len(), "{} converged fits", fits.len());
    let rho = fits.iter().sum::<f64>() / fits.len() as f64;
    println!("ρ_TBL/ρ0 = {rho:.3} over {} fits", fits.len());
    assert!(rho < 0.8, "ρ_TBL/ρ0 = {rho}");
    assert!(
        with_wear * 4 >= obs.len(),
        "{with_wear} frames with a wear particle"
    );
}
