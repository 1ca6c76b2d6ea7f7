//! `thirdbody bench`: throughput of the simulation step on a scene.

use super::options::BenchOptions;
use crate::config::SceneConfig;
use crate::output::process_cpu_seconds;
use crate::runner::{check_time_step, restore_checkpoint};
use crate::runner::{particle_steps_per_second, set_threads, PackingCache};
use crate::scene::build_scene;
use crate::sim::{Simulation, StepTimers};
use anyhow::bail;
use std::time::{Duration, Instant};

/// Builds the scene (packings from the cache), or restores a run's checkpoint with
/// `from`, warms up, times `steps` steps, prints the stage times, the memory per
/// particle and, last, `particle-steps/s: <number>` (with `scaling`, the speed-up over
/// one thread instead: `bench_scaling.rs`).
pub fn bench(options: &BenchOptions) -> anyhow::Result<()> {
    let threads = set_threads(options.scene.threads)?;
    let (config, name, mut sim) = bench_state(options)?;
    let sim = &mut sim;
    if options.energy_balance {
        sim.open_energy_ledger();
    }
    sim.run(50)?;
    if let Some(block) = options.scaling {
        println!("scene: {name} ({}), {} particles", config.name, sim.len());
        return super::bench_scaling::scaling(sim, options.steps, block, threads);
    }
    sim.timers = StepTimers::default();
    let builds0 = sim.neighbours.builds;
    let cpu0 = process_cpu_seconds();
    let t0 = Instant::now();
    sim.run(options.steps)?;
    let timing = Timing {
        steps: options.steps,
        threads,
        wall: t0.elapsed().as_secs_f64(),
        cpu: process_cpu_seconds().zip(cpu0).map(|(b, a)| b - a),
        builds: sim.neighbours.builds - builds0,
    };
    println!(
        "scene: {name} ({}), {} particles, {threads} threads{}",
        config.name,
        sim.len(),
        if options.energy_balance {
            ", energy ledger open"
        } else {
            ""
        }
    );
    timing.print(sim);
    Ok(())
}

/// The simulation to time: a run's checkpoint (`from`), or the scene as built.
fn bench_state(options: &BenchOptions) -> anyhow::Result<(SceneConfig, String, Simulation)> {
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
            let mut cache = PackingCache::default_location();
            let built = build_scene(&config, &mut cache, &mut |_| {})?;
            Ok((config, name, built.sim))
        }
    }
}

/// The timed steps: their wall and CPU time, and the list builds among them.
struct Timing {
    steps: u64,
    threads: usize,
    /// Wall time \[s\].
    wall: f64,
    /// CPU time of the process over all threads \[s\], where the platform tells it.
    cpu: Option<f64>,
    builds: u64,
}

impl Timing {
    /// Prints the steps' rates, stage times, CPU time, memory per particle and, last,
    /// `particle-steps/s: <number>`.
    fn print(&self, sim: &Simulation) {
        let (steps, wall, threads, n) = (self.steps, self.wall, self.threads, sim.len());
        let t = sim.timers;
        let per = |d: Duration| d.as_secs_f64() / steps as f64 * 1e3;
        println!(
            "steps: {steps}, wall {wall:.3} s, {:.1} steps/s, list builds {} ({:.1} entries/particle)",
            steps as f64 / wall,
            self.builds,
            sim.neighbours.stats().per_particle
        );
        println!(
            "list entries within their pair's interaction range at the end: {:.1}%",
            100.0 * sim.interacting_fraction()
        );
        println!(
            "per step: neighbours {:.3} ms (sort {:.3}, list {:.3}), forces {:.3} ms, integration {:.3} ms",
            per(t.neighbours),
            per(t.neighbour_sort),
            per(t.list_build()),
            per(t.forces),
            per(t.integration)
        );
        if let Some(cpu) = self.cpu {
            // CPU time is what a loaded machine cannot inflate: compare builds by it.
            println!(
                "cpu: {:.3} ms per step over all threads ({:.0}% of wall × threads), {:.4e} particle-steps per cpu-second",
                cpu / steps as f64 * 1e3,
                100.0 * cpu / (wall * threads as f64),
                n as f64 * steps as f64 / cpu
            );
        }
        println!(
            "memory: {:.0} bytes/particle",
            sim.memory_bytes() as f64 / n.max(1) as f64
        );
        let rate = particle_steps_per_second(n, steps, wall);
        println!("particle-steps/s: {rate:.4e}");
    }
}
