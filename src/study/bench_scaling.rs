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

use super::bench_stages::{BenchScene, StageTimes};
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

    /// Stage times per step \[ms\].
    fn stages(&self) -> StageTimes {
        StageTimes::per_step(&self.timers, self.steps)
    }

    /// Wall time per step \[ms\].
    fn wall_per_step(&self) -> f64 {
        self.wall.as_secs_f64() / self.steps.max(1) as f64 * 1e3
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

/// The speed-up of the step from one thread to the pool's threads, with the host's
/// ceiling (see the module's doc).
#[derive(Debug, Clone, PartialEq)]
pub struct BenchScaling {
    /// The scene timed.
    pub scene: BenchScene,
    /// Threads of the pool.
    pub threads: usize,
    /// Steps per block.
    pub block: u64,
    /// Steps on each side.
    pub steps: u64,
    /// Neighbour-list builds on one thread and on the pool.
    pub list_builds: [u64; 2],
    /// Stage times per step on one thread and on the pool \[ms\].
    pub stages: [StageTimes; 2],
    /// Wall time per step on one thread and on the pool \[ms\].
    pub step_wall_ms: [f64; 2],
    /// Particles × steps per wall second on one thread and on the pool.
    pub particle_steps_per_second: [f64; 2],
    /// The independent one-thread copies' combined particles × steps per wall second.
    pub copies_particle_steps_per_second: f64,
    /// The copies' throughput over one thread's: the host's ceiling for `threads`.
    pub ceiling: f64,
    /// Wall time on one thread over wall time on the pool.
    pub speed_up: f64,
}

/// Runs `steps` steps (rounded down to whole pairs of blocks) in blocks of `block`,
/// alternately on one thread and on the global pool's `threads`, with a block of the
/// independent copies (see the module's doc) after each pair.
pub(super) fn scaling(
    sim: &mut Simulation,
    steps: u64,
    block: u64,
    threads: usize,
    scene: BenchScene,
) -> anyhow::Result<BenchScaling> {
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
    let rate = |s: &Side| particle_steps_per_second(n, s.steps, s.wall.as_secs_f64());
    let together =
        particle_steps_per_second(n, threads as u64 * copies.steps, copies.wall.as_secs_f64());
    Ok(BenchScaling {
        scene,
        threads,
        block,
        steps: single.steps,
        list_builds: [single.builds, pool.builds],
        stages: [single.stages(), pool.stages()],
        step_wall_ms: [single.wall_per_step(), pool.wall_per_step()],
        particle_steps_per_second: [rate(&single), rate(&pool)],
        copies_particle_steps_per_second: together,
        ceiling: together / rate(&single).max(1e-9),
        speed_up: single.wall.as_secs_f64() / pool.wall.as_secs_f64().max(1e-9),
    })
}

impl std::fmt::Display for BenchScaling {
    /// The scene, each stage's time per step on both sides with the speed-up per stage,
    /// the rates, the host's ceiling and, last, `speed-up: <number>`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (threads, s) = (self.threads, &self.scene);
        writeln!(
            f,
            "scene: {} ({}), {} particles",
            s.source, s.name, s.particles
        )?;
        writeln!(
            f,
            "{} steps on each side in blocks of {}, alternating 1 and {threads} threads; list builds {} and {}",
            self.steps, self.block, self.list_builds[0], self.list_builds[1]
        )?;
        self.write_stages(f)?;
        let [one, all] = self.particle_steps_per_second;
        writeln!(
            f,
            "particle-steps/s: {one:.4e} on 1 thread, {all:.4e} on {threads}"
        )?;
        writeln!(
            f,
            "host ceiling: {threads} independent one-thread copies at once, {:.4e} particle-steps/s in all: {:.2}× one thread",
            self.copies_particle_steps_per_second, self.ceiling
        )?;
        writeln!(
            f,
            "speed-up over the ceiling: {:.0}%",
            100.0 * self.speed_up / self.ceiling.max(1e-9)
        )?;
        write!(f, "speed-up: {:.3}", self.speed_up)
    }
}

impl BenchScaling {
    /// The table of each stage's time per step on one thread and on the pool, with the
    /// speed-up.
    fn write_stages(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "{:<22}{:>12}{:>12}{:>10}",
            "per step [ms]",
            "1 thread",
            format!("{} threads", self.threads),
            "speed-up"
        )?;
        let names = [
            "neighbours",
            "  sort",
            "  list",
            "forces",
            "integration",
            "step (wall)",
        ];
        let column = |k: usize| {
            let t = &self.stages[k];
            [
                t.neighbours,
                t.sort,
                t.list,
                t.forces,
                t.integration,
                self.step_wall_ms[k],
            ]
        };
        let (a, b) = (column(0), column(1));
        for k in 0..names.len() {
            // A stage that did not run on one side (no list build in its blocks) has no
            // speed-up.
            let speed_up = match a[k] > 0.0 && b[k] > 0.0 {
                true => format!("{:.2}×", a[k] / b[k]),
                false => "-".to_string(),
            };
            writeln!(
                f,
                "{:<22}{:>12.3}{:>12.3}{speed_up:>10}",
                names[k], a[k], b[k]
            )?;
        }
        Ok(())
    }
}
