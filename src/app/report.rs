//! placeholder
use super::cli::ReportArgs;
pub fn report(_a: &ReportArgs) -> anyhow::Result<()> { anyhow::bail!("todo") }
