//! The command-line application: scene loading, `run` (with checkpoints and resume),
//! `check`, `bench`, `analyze`, `calibrate`, `sweep`, `report`, `tradeoff`, `export`,
//! `video` and `gui` (the panel's simulation side is [`live_session`]). This layer owns
//! files, threads, signals and terminal output; the core stays free of them.

mod analyze;
mod bench;
mod bench_scaling;
mod calibrate;
mod calibrate_junction;
mod calibrate_report;
mod check;
mod checkpoint_file;
pub mod cli;
mod cli_examples;
mod export;
pub mod gui_command;
pub mod live_session;
mod packing_cache;
mod recorder;
mod recorder_state;
mod report;
mod resume;
mod run;
mod run_metadata;
mod run_new;
mod run_tables;
pub mod schedule;
mod session_driver;
mod sweep;
mod tradeoff;
mod tradeoff_plot;
mod tradeoff_table;
mod tradeoff_trial;
mod tradeoff_variants;
mod video;
#[cfg(feature = "rerun")]
pub mod viewer;

pub use packing_cache::PackingCache;
#[cfg(feature = "gui")]
pub(crate) use run::interrupt_flag;
pub use run::{run, RunOutcome};

use crate::config::SceneConfig;
use anyhow::Context;
use clap::Parser;
use std::process::ExitCode;

/// Entry point of the `thirdbody` binary.
pub fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    let command_line = std::env::args().collect::<Vec<_>>().join(" ");
    let threads = match &cli.command {
        None => cli.run.scene.threads,
        Some(cli::Command::Run(a)) => a.scene.threads,
        Some(cli::Command::Bench(a)) => a.scene.threads,
        Some(cli::Command::Calibrate(a)) => match &a.test {
            cli::CalibrateTest::Tension(t) | cli::CalibrateTest::Shear(t) => t.scene.threads,
            cli::CalibrateTest::Junction(j) => j.scene.threads,
        },
        Some(cli::Command::Export(a)) => a.scene.threads,
        Some(cli::Command::Sweep(a)) => a.threads,
        Some(cli::Command::Tradeoff(a)) => a.threads,
        Some(cli::Command::Report(_))
        | Some(cli::Command::Check(_))
        | Some(cli::Command::Analyze(_))
        | Some(cli::Command::Video(_)) => None,
        Some(cli::Command::Gui(a)) => a.scene.threads,
    };
    // The panel's window belongs to the main thread; its simulation runs in the pool.
    if let Some(cli::Command::Gui(args)) = &cli.command {
        return exit_code(set_threads(threads).and_then(|_| gui_command::gui(args, &command_line)));
    }
    let result = set_threads(threads).and_then(|_| {
        // Work inside the pool, so every parallel loop starts on a worker thread
        // instead of waking the pool from outside (measured: 2× faster steps).
        in_pool(|| match cli.command {
            None => run(&cli.run, &command_line).map(|_| ()),
            Some(cli::Command::Run(args)) => run(&args, &command_line).map(|_| ()),
            Some(cli::Command::Check(args)) => check::check(&args),
            Some(cli::Command::Bench(args)) => bench::bench(&args),
            Some(cli::Command::Analyze(args)) => analyze::analyze(&args),
            Some(cli::Command::Calibrate(args)) => calibrate::calibrate(&args, &command_line),
            Some(cli::Command::Sweep(args)) => sweep::sweep(&args, &command_line),
            Some(cli::Command::Report(args)) => report::report(&args),
            Some(cli::Command::Tradeoff(args)) => tradeoff::tradeoff(&args, &command_line),
            Some(cli::Command::Export(args)) => export::export(&args),
            Some(cli::Command::Video(args)) => video::video(&args),
            Some(cli::Command::Gui(_)) => Ok(()),
        })
    });
    exit_code(result)
}

/// Throughput of `steps` steps of `particles` particles in `seconds` [1/s] (0 s counts
/// as 1 ns, so an empty run gives 0, not NaN).
pub(crate) fn particle_steps_per_second(particles: usize, steps: u64, seconds: f64) -> f64 {
    particles as f64 * steps as f64 / seconds.max(1e-9)
}

fn exit_code(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// Reads a scene file (or the embedded default) with overrides; returns the config and
/// a name for its source.
pub fn load_scene(
    path: Option<&std::path::Path>,
    overrides: &[String],
    seed: Option<u64>,
) -> anyhow::Result<(SceneConfig, String)> {
    let mut all = overrides.to_vec();
    if let Some(s) = seed {
        all.push(format!("seed={s}"));
    }
    match path {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read scene file {}", p.display()))?;
            let name = p.display().to_string();
            Ok((SceneConfig::parse(&text, &name, &all)?, name))
        }
        None => Ok((
            SceneConfig::default_scene(&all)?,
            "<embedded default scene>".to_string(),
        )),
    }
}

/// Runs `f` on a worker thread of rayon's global pool and returns its result.
pub fn in_pool<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    let mut out = None;
    rayon::scope(|_| out = Some(f()));
    out.expect("the scope ran the closure")
}

/// Sets the size of rayon's global pool (once per process).
pub fn set_threads(threads: Option<usize>) -> anyhow::Result<usize> {
    if let Some(n) = threads {
        if n == 0 {
            anyhow::bail!("--threads must be at least 1");
        }
        // A second call in the same process (tests) keeps the first pool.
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global();
    }
    Ok(rayon::current_num_threads())
}
