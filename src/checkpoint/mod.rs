//! Checkpoints as bytes: the versioned, checksummed container of a run's state (the
//! values inside are encoded with [`crate::codec`]). Reading and writing files is the
//! application's business.

mod format;

pub use format::{Checkpoint, CheckpointError, FORMAT_VERSION, MAGIC};

#[cfg(test)]
mod props;
