//! The checkpoint file of a run folder, `checkpoint.bin`: written atomically (a
//! temporary file, synced, then renamed over the old one), so a kill at any moment
//! leaves either the previous checkpoint or the new one, never half of one.

use crate::checkpoint::Checkpoint;
use crate::output::RunDir;
use anyhow::Context;
use std::io::Write;
use std::path::Path;

/// File name of a run's checkpoint.
pub const CHECKPOINT_FILE: &str = "checkpoint.bin";

/// Writes `c` as the run's checkpoint; returns its size in bytes.
pub fn write_checkpoint(dir: &RunDir, c: &Checkpoint) -> anyhow::Result<u64> {
    let path = dir.file(CHECKPOINT_FILE);
    let tmp = dir.file(&format!("{CHECKPOINT_FILE}.tmp"));
    let bytes = c.to_bytes();
    let write = || -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(&bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, &path)
    };
    if let Err(e) = write() {
        // The previous checkpoint is untouched (the rename did not happen); the partial
        // temporary file goes, to give back the room it took.
        let _ = std::fs::remove_file(&tmp);
        return Err(e).with_context(|| {
            format!(
                "cannot write the checkpoint {} (written to {CHECKPOINT_FILE}.tmp first; the \
                 previous checkpoint is kept)",
                path.display()
            )
        });
    }
    Ok(bytes.len() as u64)
}

/// Reads and checks the checkpoint of the run folder `dir`.
pub fn read_checkpoint(dir: &Path) -> anyhow::Result<Checkpoint> {
    let path = dir.join(CHECKPOINT_FILE);
    let bytes = std::fs::read(&path).with_context(|| {
        format!(
            "cannot read {} (a run writes it at its end, when interrupted, and every --checkpoint-every)",
            path.display()
        )
    })?;
    Checkpoint::from_bytes(&bytes).with_context(|| format!("{}: refused", path.display()))
}
