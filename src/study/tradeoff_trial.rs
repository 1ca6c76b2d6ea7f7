//! One variant of `thirdbody tradeoff`: build the scene, open the energy ledger, step
//! it to the end with a frame every `frame_steps`, measure every frame as `run` does,
//! and time the stepping alone (CPU and wall).

use crate::config::SceneConfig;
use crate::measure::{Analyzer, AnalyzerSettings, RawMeasurement, SummaryPoint, WearSettings};
use crate::output::process_cpu_seconds;
use crate::runner::{
    next_multiple, AdvanceError, Flow, FrameDue, FrameObserver, PackingCache, Runner,
};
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
    /// CPU time of the steps, all threads \[s\] (None without a CPU clock).
    pub cpu_seconds: Option<f64>,
    /// Wall time of the steps \[s\].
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
    let mut window = WindowCapture::new(window_steps(config, &kind, sim.settings.dt, frame_steps));
    let mut frames = MeasuredFrames {
        analyzer: Analyzer::new(AnalyzerSettings::from(&config.measurements)),
        bins: config.measurements.bins,
        wear: WearSettings::from(&config.measurements),
        frame_steps,
        run_steps,
        points: Vec::new(),
        measured: Measured {
            cpu: Some(0.0),
            wall: 0.0,
        },
    };
    // A sliding scene: its frames carry particles and pairs, as `run`'s do.
    let mut runner = Runner::new(&mut sim, &kind, &mut window);
    frames.measure(&mut runner);
    // The stepping is timed: the whole advance less the frames' measurement.
    let (c0, t0) = (process_cpu_seconds(), Instant::now());
    let reached = runner.advance_to(run_steps, false, &mut frames, &mut [], &mut |_| true);
    let wall = t0.elapsed().as_secs_f64() - frames.measured.wall;
    let cpu = match (c0, process_cpu_seconds(), frames.measured.cpu) {
        (Some(a), Some(b), Some(m)) => Some(b - a - m),
        _ => None,
    };
    let failure = match reached {
        Err(AdvanceError::BlowUp(e)) => Some(e.to_string()),
        Err(AdvanceError::Observer(e)) => return Err(e),
        Ok(_) => None,
    };
    let points = frames.points;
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

/// The frames of a trial, measured as `run` measures them: at the multiples of the
/// frame interval and at the run's end.
struct MeasuredFrames {
    analyzer: Analyzer,
    bins: usize,
    wear: WearSettings,
    frame_steps: u64,
    run_steps: u64,
    points: Vec<SummaryPoint>,
    /// Time spent measuring frames during the advance.
    measured: Measured,
}

/// CPU (all threads; None without a CPU clock) and wall time [s].
struct Measured {
    cpu: Option<f64>,
    wall: f64,
}

impl MeasuredFrames {
    fn measure(&mut self, runner: &mut Runner<'_>) {
        let frame = runner.capture_frame();
        if let Some(raw) = RawMeasurement::from_frame(&frame, self.bins, &self.wear) {
            self.points
                .push(SummaryPoint::from(&self.analyzer.push(raw)));
        }
    }
}

impl FrameObserver for MeasuredFrames {
    fn next_frame(&self, step: u64) -> u64 {
        next_multiple(step, self.frame_steps).min(self.run_steps)
    }

    fn frame(&mut self, runner: &mut Runner<'_>, _due: FrameDue) -> anyhow::Result<Flow> {
        let (c0, t0) = (process_cpu_seconds(), Instant::now());
        self.measure(runner);
        self.measured.wall += t0.elapsed().as_secs_f64();
        self.measured.cpu = match (self.measured.cpu, c0, process_cpu_seconds()) {
            (Some(acc), Some(a), Some(b)) => Some(acc + b - a),
            _ => None,
        };
        Ok(Flow::Continue)
    }
}
