//! `thirdbody bench --scaling BLOCK`: the speed-up of the step from one thread to the
//! pool's threads, measured in one process by alternating blocks of steps between a
//! one-thread pool and the global pool, so that the host's slow phases (which change
//! throughput by up to 2× between consecutive runs on a shared machine) fall on both
//! sides alike.
//!
//! A third side in the same alternation measures what the host itself allows: as many
//! independent copies of the simulation as the pool has threads, each stepping on a
//! thread of its own with nothing shared, at once. Their combined throughput over one
//! thread's is the host's ceiling for that many threads (shared caches, memory
//! bandwidth, clock), which no parallel step can beat.

use crate::runner::particle_steps_per_second;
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

    /// Stage times per step [ms]: neighbours, sort, list, forces, integration, and the
    /// whole step (wall).
    fn per_step(&self) -> [f64; 6] {
        let t = self.timers;
        let per = |d: Duration| d.as_secs_f64() / self.steps.max(1) as f64 * 1e3;
        [
            per(t.neighbours),
            per(t.neighbour_sort),
            per(t.list_build()),
            per(t.forces),
            per(t.integration),
            per(self.wall),
        ]
    }
}

/// `threads` copies of a simulation, each stepped by a one-thread pool of its own on a
/// thread of its own, all at once.
struct Copies {
    sims: Vec<Simulation>,
    pools: Vec<rayon::ThreadPool>,
    /// Wall time of the blocks, from the first copy's start to the last one's end.
    wall: Duration,
    /// Steps of each copy.
    steps: u64,
}

impl Copies {
    fn new(sim: &Simulation, threads: usize) -> anyhow::Result<Self> {
        let pools = (0..threads)
            .map(|_| rayon::ThreadPoolBuilder::new().num_threads(1).build())
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Copies {
            sims: vec![sim.clone(); threads],
            pools,
            wall: Duration::ZERO,
            steps: 0,
        })
    }

    /// Runs `block` steps of every copy at once.
    fn run(&mut self, block: u64) -> Result<(), BlowUp> {
        let t0 = Instant::now();
        let results: Vec<Result<(), BlowUp>> = std::thread::scope(|scope| {
            let handles: Vec<_> = self
                .sims
                .iter_mut()
                .zip(&self.pools)
                .map(|(sim, pool)| scope.spawn(move || pool.install(|| sim.run(block))))
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("a copy's thread panicked"))
                .collect()
        });
        self.wall += t0.elapsed();
        self.steps += block;
        results.into_iter().collect()
    }
}

/// Runs `steps` steps (rounded down to whole pairs of blocks) in blocks of `block`,
/// alternately on one thread and on the global pool's `threads`, with a block of the
/// independent copies (see the module's doc) after each pair; prints each stage's time
/// per step on both sides, the speed-up per stage, the host's ceiling and, last,
/// `speed-up: <number>`.
pub(super) fn scaling(
    sim: &mut Simulation,
    steps: u64,
    block: u64,
    threads: usize,
) -> anyhow::Result<()> {
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let pairs = (steps / (2 * block)).max(1);
    let (mut single, mut pool) = (Side::default(), Side::default());
    let mut copies = Copies::new(sim, threads)?;
    for _ in 0..pairs {
        one.install(|| single.run(sim, block))?;
        pool.run(sim, block)?;
        copies.run(block)?;
    }
    let n = sim.len();
    println!(
        "{} steps on each side in blocks of {block}, alternating 1 and {threads} threads; list builds {} and {}",
        single.steps, single.builds, pool.builds
    );
    print_stages(&single, &pool, threads);
    let rate = |s: &Side| particle_steps_per_second(n, s.steps, s.wall.as_secs_f64());
    println!(
        "particle-steps/s: {:.4e} on 1 thread, {:.4e} on {threads}",
        rate(&single),
        rate(&pool)
    );
    let speed_up = single.wall.as_secs_f64() / pool.wall.as_secs_f64().max(1e-9);
    let together =
        particle_steps_per_second(n, threads as u64 * copies.steps, copies.wall.as_secs_f64());
    let ceiling = together / rate(&single).max(1e-9);
    println!(
        "host ceiling: {threads} independent one-thread copies at once, {together:.4e} particle-steps/s in all: {ceiling:.2}× one thread"
    );
    println!(
        "speed-up over the ceiling: {:.0}%",
        100.0 * speed_up / ceiling.max(1e-9)
    );
    println!("speed-up: {speed_up:.3}");
    Ok(())
}

/// The table of each stage's time per step on one thread and on the pool, with the
/// speed-up.
fn print_stages(single: &Side, pool: &Side, threads: usize) {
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
}
