//! `check` and `export`: the command line's arguments as the runner's options
//! ([`crate::runner`]).

use super::cli::{CheckArgs, ExportArgs};
use super::terminal_progress::TerminalProgress;
use crate::runner;

/// `thirdbody check SCENE...`.
pub fn check(args: &CheckArgs) -> anyhow::Result<()> {
    runner::check_scenes(&args.into(), &mut |scene| println!("{scene}")).map(|_| ())
}

/// `thirdbody export`.
pub fn export(args: &ExportArgs) -> anyhow::Result<()> {
    let exported = runner::export_particles(&args.into(), &TerminalProgress::new(false))?;
    eprintln!("{exported}");
    Ok(())
}
