//! `thirdbody bench --scaling BLOCK`: the speed-up of the step from one thread to the
//! pool's threads, measured in one process by alternating blocks of steps between a
//! one-thread pool and the global pool, so that the host's slow phases (which change
//! throughput by up to 2× between consecutive runs on a shared machine) fall on both
//! sides alike.

use crate::sim::{BlowUp, Simulation, StepTimers};
use std::time::{Duration, Instant};

/// Time and work of one side of the comparison.
#[derive(Default)]
struct Side {
    wall: Duration,
    timers: StepTimers,
    steps: u64,
    builds: u64,
}

impl Side {
    /// Runs `block` steps and adds their wall time, stage times and list builds.
    fn run(&mut self, sim: &mut Simulation, block: u64) -> Result<(), BlowUp> {
        let (timers, builds) = (sim.timers, sim.neighbours.builds);
        let t0 = Instant::now();
        sim.run(block)?;
        self.wall += t0.elapsed();
        self.timers += sim.timers - timers;
        self.steps += block;
        self.builds += sim.neighbours.builds - builds;
        Ok(())
    }

    /// Stage times per step [ms]: neighbours, sort, list, pair table, forces,
    /// integration, and the whole step (wall).
    fn per_step(&self) -> [f64; 7] {
        let t = self.timers;
        let per = |d: Duration| d.as_secs_f64() / self.steps.max(1) as f64 * 1e3;
        [
            per(t.neighbours),
            per(t.neighbour_sort),
            per(t.list_build()),
            per(t.pair_table),
            per(t.forces),
            per(t.integration),
            per(self.wall),
        ]
    }
}

/// Runs `steps` steps (rounded down to whole pairs of blocks) in blocks of `block`,
/// alternately on one thread and on the global pool's `threads`, and prints each stage's
/// time per step on both sides, the speed-up per stage and, last, `speed-up: <number>`.
pub fn scaling(sim: &mut Simulation, steps: u64, block: u64, threads: usize) -> anyhow::Result<()> {
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let pairs = (steps / (2 * block)).max(1);
    let (mut single, mut pool) = (Side::default(), Side::default());
    for _ in 0..pairs {
        one.install(|| single.run(sim, block))?;
        pool.run(sim, block)?;
    }
    let n = sim.len() as f64;
    println!(
        "{} steps on each side in blocks of {block}, alternating 1 and {threads} threads; list builds {} and {}",
        single.steps, single.builds, pool.builds
    );
    println!(
        "{:<22}{:>12}{:>12}{:>10}",
        "per step [ms]",
        "1 thread",
        format!("{threads} threads"),
        "speed-up"
    );
    let names = [
        "neighbours",
        "  sort",
        "  list",
        "  pair table",
        "forces",
        "integration",
        "step (wall)",
    ];
    let (a, b) = (single.per_step(), pool.per_step());
    for k in 0..names.len() {
        // A stage that did not run on one side (no list build in its blocks) has no
        // speed-up.
        let speed_up = match a[k] > 0.0 && b[k] > 0.0 {
            true => format!("{:.2}×", a[k] / b[k]),
            false => "-".to_string(),
        };
        println!("{:<22}{:>12.3}{:>12.3}{speed_up:>10}", names[k], a[k], b[k]);
    }
    let rate = |s: &Side| n * s.steps as f64 / s.wall.as_secs_f64().max(1e-9);
    println!(
        "particle-steps/s: {:.4e} on 1 thread, {:.4e} on {threads}",
        rate(&single),
        rate(&pool)
    );
    println!(
        "speed-up: {:.3}",
        single.wall.as_secs_f64() / pool.wall.as_secs_f64().max(1e-9)
    );
    Ok(())
}
