//! The `thirdbody` binary's layer: the command line ([`cli`]), one short function per
//! subcommand that fills the library's typed options and prints, the viewers' flags
//! ([`viewer`]) and the panel's command. The library does the work: [`crate::runner`]
//! runs, [`crate::study`] studies.

pub mod cli;
mod cli_examples;
mod cli_options;
pub mod gui_command;
mod run_command;
mod scene_commands;
mod study_commands;
mod terminal_progress;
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
    let threads = threads_of(&cli);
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
            Some(cli::Command::Check(args)) => scene_commands::check(&args),
            Some(cli::Command::Bench(args)) => study_commands::bench(&args),
            Some(cli::Command::Analyze(args)) => study_commands::analyze(&args),
            Some(cli::Command::Calibrate(args)) => study_commands::calibrate(&args, &command_line),
            Some(cli::Command::Sweep(args)) => study_commands::sweep(&args, &command_line),
            Some(cli::Command::Report(args)) => study_commands::report(&args),
            Some(cli::Command::Tradeoff(args)) => study_commands::tradeoff(&args, &command_line),
            Some(cli::Command::Export(args)) => scene_commands::export(&args),
            Some(cli::Command::Video(args)) => study_commands::video(&args),
            Some(cli::Command::Gui(_)) => Ok(()),
        })
    });
    exit_code(result)
}

/// The threads the command line asks for (None: all cores, or a command that runs
/// nothing).
fn threads_of(cli: &cli::Cli) -> Option<usize> {
    use cli::{CalibrateTest, Command};
    match &cli.command {
        None => cli.run.target.scene.threads,
        Some(Command::Run(a)) => a.target.scene.threads,
        Some(Command::Bench(a)) => a.scene.threads,
        Some(Command::Calibrate(a)) => match &a.test {
            CalibrateTest::Tension(t) | CalibrateTest::Shear(t) => t.scene.threads,
            CalibrateTest::Junction(j) => j.scene.threads,
        },
        Some(Command::Export(a)) => a.scene.threads,
        Some(Command::Sweep(a)) => a.threads,
        Some(Command::Tradeoff(a)) => a.threads,
        Some(Command::Report(_) | Command::Check(_) | Command::Analyze(_) | Command::Video(_)) => {
            None
        }
        Some(Command::Gui(a)) => a.target.scene.threads,
    }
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
