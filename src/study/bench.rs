//! `thirdbody bench`: throughput of the simulation step on a scene.

use super::bench_scaling::BenchScaling;
use super::bench_stages::{BenchScene, StageTimes};
use super::options::BenchOptions;
use crate::config::SceneConfig;
use crate::output::process_cpu_seconds;
use crate::runner::{build_cached, check_time_step, restore_checkpoint};
use crate::runner::{particle_steps_per_second, set_threads, Progress};
use crate::sim::{Simulation, StepTimers};
use anyhow::bail;
use std::time::Instant;

/// What `bench` measured: the plain timing, or the speed-up over one thread.
#[derive(Debug, Clone, PartialEq)]
pub enum Bench {
    /// Stage times, rates and memory of `steps` steps on the pool's threads.
    Timing(BenchTiming),
    /// The speed-up from one thread to the pool's (`bench --scaling`).
    Scaling(BenchScaling),
}

impl std::fmt::Display for Bench {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Bench::Timing(t) => t.fmt(f),
            Bench::Scaling(s) => s.fmt(f),
        }
    }
}

/// Builds the scene (packings from the cache), or restores a run's checkpoint with
/// `from`, warms up 50 steps and times `steps` steps: the stage times, the CPU time, the
/// memory per particle and the throughput (with `scaling`, the speed-up over one thread
/// instead: `bench_scaling.rs`). Its `Display` prints them, ending with
/// `particle-steps/s: <number>` (or `speed-up: <number>`).
///
/// The packing cache's warnings (a corrupt file ignored) go to `progress`.
pub fn bench(options: &BenchOptions, progress: &dyn Progress) -> anyhow::Result<Bench> {
    let threads = set_threads(options.scene.threads)?;
    let (config, source, mut sim) = bench_state(options, progress)?;
    let sim = &mut sim;
    if options.energy_balance {
        sim.open_energy_ledger();
    }
    sim.run(50)?;
    let scene = BenchScene {
        source,
        name: config.name.clone(),
        particles: sim.len(),
    };
    if let Some(block) = options.scaling {
        let scaling = super::bench_scaling::scaling(sim, options.steps, block, threads, scene)?;
        return Ok(Bench::Scaling(scaling));
    }
    sim.timers = StepTimers::default();
    let builds0 = sim.neighbours.builds;
    let cpu0 = process_cpu_seconds();
    let t0 = Instant::now();
    sim.run(options.steps)?;
    let wall = t0.elapsed().as_secs_f64();
    let cpu_seconds = process_cpu_seconds().zip(cpu0).map(|(b, a)| b - a);
    Ok(Bench::Timing(BenchTiming {
        scene,
        threads,
        energy_ledger: options.energy_balance,
        steps: options.steps,
        wall_seconds: wall,
        cpu_seconds,
        list_builds: sim.neighbours.builds - builds0,
        entries_per_particle: sim.neighbours.stats().per_particle,
        interacting_fraction: sim.interacting_fraction(),
        stages: StageTimes::per_step(&sim.timers, options.steps),
        memory_bytes_per_particle: sim.memory_bytes() as f64 / sim.len().max(1) as f64,
        particle_steps_per_second: particle_steps_per_second(sim.len(), options.steps, wall),
    }))
}

/// The simulation to time: a run's checkpoint (`from`), or the scene as built.
fn bench_state(
    options: &BenchOptions,
    progress: &dyn Progress,
) -> anyhow::Result<(SceneConfig, String, Simulation)> {
    let scene = &options.scene;
    match &options.from {
        Some(dir) => {
            if scene.choice.selects_a_scene() {
                bail!("--from times a run's checkpoint as it was configured: a scene file, --set and --seed are not accepted");
            }
            let r = restore_checkpoint(dir)?;
            check_time_step(&r.sim, &r.config, &r.name)?;
            let name = format!("{} at step {}", dir.display(), r.sim.step);
            Ok((r.config, name, r.sim))
        }
        None => {
            let (config, name) = scene.choice.load()?;
            let (built, _) = build_cached(&config, &mut |_| {}, progress)?;
            Ok((config, name, built.sim))
        }
    }
}

/// The timed steps of `bench`: wall and CPU time, list builds, stage times, memory.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchTiming {
    /// The scene timed.
    pub scene: BenchScene,
    /// Threads of the pool.
    pub threads: usize,
    /// Whether the energy ledger was open (`--energy-balance`).
    pub energy_ledger: bool,
    /// Steps timed (after 50 warm-up steps).
    pub steps: u64,
    /// Wall time of the timed steps \[s\].
    pub wall_seconds: f64,
    /// CPU time of the process over all threads \[s\], where the platform tells it.
    pub cpu_seconds: Option<f64>,
    /// Neighbour-list builds among the timed steps.
    pub list_builds: u64,
    /// List entries per particle at the end.
    pub entries_per_particle: f64,
    /// Fraction of list entries within their pair's interaction range at the end.
    pub interacting_fraction: f64,
    /// Time per step of each stage \[ms\].
    pub stages: StageTimes,
    /// Memory of the simulation per particle \[bytes\].
    pub memory_bytes_per_particle: f64,
    /// Particles × steps per wall second.
    pub particle_steps_per_second: f64,
}

impl std::fmt::Display for BenchTiming {
    /// The scene, the steps' rates, stage times, CPU time, memory per particle and,
    /// last, `particle-steps/s: <number>`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (steps, wall, threads) = (self.steps, self.wall_seconds, self.threads);
        let s = &self.scene;
        let ledger = if self.energy_ledger {
            ", energy ledger open"
        } else {
            ""
        };
        writeln!(
            f,
            "scene: {} ({}), {} particles, {threads} threads{ledger}",
            s.source, s.name, s.particles
        )?;
        writeln!(
            f,
            "steps: {steps}, wall {wall:.3} s, {:.1} steps/s, list builds {} ({:.1} entries/particle)",
            steps as f64 / wall,
            self.list_builds,
            self.entries_per_particle
        )?;
        writeln!(
            f,
            "list entries within their pair's interaction range at the end: {:.1}%",
            100.0 * self.interacting_fraction
        )?;
        let t = &self.stages;
        writeln!(
            f,
            "per step: neighbours {:.3} ms (sort {:.3}, list {:.3}), forces {:.3} ms, integration {:.3} ms",
            t.neighbours, t.sort, t.list, t.forces, t.integration
        )?;
        if let Some(cpu) = self.cpu_seconds {
            // CPU time is what a loaded machine cannot inflate: compare builds by it.
            writeln!(
                f,
                "cpu: {:.3} ms per step over all threads ({:.0}% of wall × threads), {:.4e} particle-steps per cpu-second",
                cpu / steps as f64 * 1e3,
                100.0 * cpu / (wall * threads as f64),
                s.particles as f64 * steps as f64 / cpu
            )?;
        }
        writeln!(
            f,
            "memory: {:.0} bytes/particle",
            self.memory_bytes_per_particle
        )?;
        write!(
            f,
            "particle-steps/s: {:.4e}",
            self.particle_steps_per_second
        )
    }
}
