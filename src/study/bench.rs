//! `thirdbody bench`: throughput of the simulation step on a scene.

use super::cli::BenchArgs;
use crate::output::process_cpu_seconds;
use crate::runner::{check_time_step, restore_checkpoint};
use crate::runner::{load_scene, set_threads, PackingCache};
use crate::scene::build_scene;
use crate::sim::StepTimers;
use anyhow::bail;
use std::time::Instant;

/// Builds the scene (packings from the cache), or restores a run's checkpoint with
/// `--from`, warms up, times `--steps` steps, prints the stage times, the memory per
/// particle and, last, `particle-steps/s: <number>`.
pub fn bench(args: &BenchArgs) -> anyhow::Result<()> {
    let threads = set_threads(args.scene.threads)?;
    let (config, name, mut sim) = match &args.from {
        Some(dir) => {
            if args.scene.selects_a_scene() {
                bail!("--from times a run's checkpoint as it was configured: a scene file, --set and --seed are not accepted");
            }
            let r = restore_checkpoint(dir)?;
            check_time_step(&r.sim, &r.config, &r.name)?;
            let name = format!("{} at step {}", dir.display(), r.sim.step);
            (r.config, name, r.sim)
        }
        None => {
            let (config, name) = load_scene(
                args.scene.scene.as_deref(),
                &args.scene.set,
                args.scene.seed,
            )?;
            let mut cache = PackingCache::default_location();
            let scene = build_scene(&config, &mut cache, &mut |_| {})?;
            (config, name, scene.sim)
        }
    };
    let sim = &mut sim;
    if args.energy_balance {
        sim.open_energy_ledger();
    }
    sim.run(50)?;
    if let Some(block) = args.scaling {
        println!("scene: {name} ({}), {} particles", config.name, sim.len());
        return super::bench_scaling::scaling(sim, args.steps, block, threads);
    }
    sim.timers = StepTimers::default();
    let builds0 = sim.neighbours.builds;
    let cpu0 = process_cpu_seconds();
    let t0 = Instant::now();
    sim.run(args.steps)?;
    let wall = t0.elapsed().as_secs_f64();
    let cpu = process_cpu_seconds().zip(cpu0).map(|(b, a)| b - a);
    let n = sim.len();
    let rate = crate::runner::particle_steps_per_second(n, args.steps, wall);
    let t = sim.timers;
    let per = |d: std::time::Duration| d.as_secs_f64() / args.steps as f64 * 1e3;
    println!(
        "scene: {name} ({}), {n} particles, {threads} threads{}",
        config.name,
        if args.energy_balance {
            ", energy ledger open"
        } else {
            ""
        }
    );
    println!(
        "steps: {}, wall {:.3} s, {:.1} steps/s, list builds {} ({:.1} entries/particle)",
        args.steps,
        wall,
        args.steps as f64 / wall,
        sim.neighbours.builds - builds0,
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
    if let Some(cpu) = cpu {
        // CPU time is what a loaded machine cannot inflate: compare builds by it.
        println!(
            "cpu: {:.3} ms per step over all threads ({:.0}% of wall × threads), {:.4e} particle-steps per cpu-second",
            cpu / args.steps as f64 * 1e3,
            100.0 * cpu / (wall * threads as f64),
            n as f64 * args.steps as f64 / cpu
        );
    }
    println!(
        "memory: {:.0} bytes/particle",
        sim.memory_bytes() as f64 / n.max(1) as f64
    );
    println!("particle-steps/s: {rate:.4e}");
    Ok(())
}
