//! Bytes: the bit-exact encoding of values ([`Writer`], [`Reader`]) and the FNV-1a
//! checksum. A leaf of the crate: the checkpoint format, the packing cache, the
//! simulation state and the analysers' windows all encode through it.

mod bytes;
mod checksum;

pub use bytes::{expect_len, DecodeError, Reader, Writer};
pub use checksum::fnv1a;
#[cfg(test)]
pub(crate) use checksum::reseal;
