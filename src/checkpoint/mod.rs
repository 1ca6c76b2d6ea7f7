//! Checkpoints as bytes: a bit-exact encoding and the versioned, checksummed container
//! of a run's state. Reading and writing files is the application's business.

mod codec;
mod format;

pub use codec::{expect_len, DecodeError, Reader, Writer};
pub use format::{Checkpoint, CheckpointError, FORMAT_VERSION, MAGIC};

#[cfg(test)]
mod props;
