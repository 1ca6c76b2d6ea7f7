//! `check` and `export`: the command line's arguments as the runner's options
//! ([`crate::runner`]).

use super::cli::{CheckArgs, ExportArgs};
use crate::runner;

/// `thirdbody check SCENE...`.
pub fn check(args: &CheckArgs) -> anyhow::Result<()> {
    runner::check_scenes(&args.into())
}

/// `thirdbody export`.
pub fn export(args: &ExportArgs) -> anyhow::Result<()> {
    runner::export_particles(&args.into())
}
