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
pub mod cli;
mod cli_examples;
mod export;
pub mod gui_command;
pub mod report;
mod run_command;
mod run_tables;
mod sweep;
mod tradeoff;
mod tradeoff_plot;
mod tradeoff_table;
mod tradeoff_trial;
mod tradeoff_variants;
mod video;
#[cfg(feature = "rerun")]
pub mod viewer;

pub use run_command::run;

use crate::runner::{in_pool, set_threads};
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

fn exit_code(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
