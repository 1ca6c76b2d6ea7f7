//! One variant of `thirdbody tradeoff`: build the scene, open the energy ledger, step
//! it to the end with a frame every `frame_steps`, measure every frame as `run` does,
//! and time the stepping alone (CPU and wall).

use crate::config::SceneConfig;
use crate::frame::{Frame, FrameContent};
use crate::measure::{Analyzer, AnalyzerSettings, RawMeasurement, SummaryPoint, WearSettings};
use crate::output::process_cpu_seconds;
use crate::runner::PackingCache;
use crate::scene::{build_scene, SceneKind};
use crate::sim::EnergyBalance;
use crate::window_capture::{window_steps, WindowCapture};
use std::time::Instant;

/// What a variant's run gave.
#[derive(Debug, Clone)]
pub struct Trial {
    /// Particles.
    pub particles: usize,
    /// Steps done.
    pub steps: u64,
    /// Time step [L/√(E/ρ)].
    pub dt: f64,
    /// The Verlet skin in use, relative to d0 [-]: the configured one, or less in a box
    /// too thin for it (B = 3 d0 leaves little room).
    pub skin: f64,
    /// Neighbour-list builds.
    pub list_builds: u64,
    /// CPU time of the steps, all threads [s] (None without a CPU clock).
    pub cpu_seconds: Option<f64>,
    /// Wall time of the steps [s].
    pub wall_seconds: f64,
    /// The summary scalars of every frame.
    pub points: Vec<SummaryPoint>,
    /// The energy balance at the end.
    pub energy: Option<EnergyBalance>,
    /// Why the run stopped early (a blow-up), if it did.
    pub failure: Option<String>,
}

impl Trial {
    /// Particle-steps done.
    pub fn particle_steps(&self) -> f64 {
        self.particles as f64 * self.steps as f64
    }
}

/// Runs the sliding scene `config` (`source` names it in errors). The measurement of
/// the frames is not timed: it is the same for every variant (frames at the same
/// simulated times) and not what the knobs trade.
pub fn run_trial(
    config: &SceneConfig,
    source: &str,
    cache: &mut PackingCache,
) -> anyhow::Result<Trial> {
    let scene = build_scene(config, cache, &mut |_| {})?;
    if !matches!(scene.kind, SceneKind::Sliding { .. }) {
        anyhow::bail!(
            "{source}: `tradeoff` compares sliding scenes; this one declares no [sliding]"
        );
    }
    let (kind, run_steps, frame_steps) = (scene.kind, scene.run_steps, scene.frame_steps.max(1));
    let mut sim = scene.sim;
    sim.open_energy_ledger();
    let mut analyzer = Analyzer::new(AnalyzerSettings::from(&config.measurements));
    let m = &config.measurements;
    let wear = WearSettings::from(m);
    let mut window = WindowCapture::new(window_steps(config, &kind, sim.settings.dt, frame_steps));
    let content = FrameContent {
        particles: true,
        pairs: true,
    };
    let mut points = Vec::new();
    let next_frame = |s: u64| ((s / frame_steps + 1) * frame_steps).min(run_steps);
    let mut measure = |sim: &mut crate::sim::Simulation, window: &mut WindowCapture| {
        let mut frame = Frame::capture(sim, &kind, content);
        window.attach(&mut frame, sim);
        if let Some(raw) = RawMeasurement::from_frame(&frame, m.bins, &wear) {
            points.push(SummaryPoint::from(&analyzer.push(raw)));
        }
    };
    measure(&mut sim, &mut window);
    let mut capture_at = window.prepare(&sim, next_frame(sim.step));
    let (mut cpu, mut wall) = (Some(0.0), 0.0);
    let mut failure = None;
    while sim.step < run_steps {
        // Up to the next frame, or to the capture of its wear window.
        let until = capture_at.unwrap_or(u64::MAX).min(next_frame(sim.step));
        let n = until - sim.step;
        let (c0, t0) = (process_cpu_seconds(), Instant::now());
        let result = sim.run(n);
        wall += t0.elapsed().as_secs_f64();
        cpu = match (cpu, c0, process_cpu_seconds()) {
            (Some(acc), Some(a), Some(b)) => Some(acc + b - a),
            _ => None,
        };
        if let Err(e) = result {
            failure = Some(e.to_string());
            break;
        }
        if sim.step == next_frame(sim.step - 1) {
            measure(&mut sim, &mut window);
        }
        capture_at = window.prepare(&sim, next_frame(sim.step));
    }
    Ok(Trial {
        particles: sim.len(),
        steps: sim.step,
        dt: sim.settings.dt,
        skin: sim.effective_skin() / config.particles.diameter,
        list_builds: sim.neighbours.builds,
        cpu_seconds: cpu,
        wall_seconds: wall,
        points,
        energy: sim.energy_balance(),
        failure,
    })
}
