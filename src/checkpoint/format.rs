//! The checkpoint file format (version 1): everything a run needs to continue exactly
//! where it stopped.
//!
//! ```text
//! offset  size  content
//! 0       8     magic "TBCHKPT\0"
//! 8       4     format version (u32, little endian) = 1
//! 12      8     payload length P (u64)
//! 20      P     payload (fields below, encoded by `crate::codec`)
//! 20+P    8     FNV-1a 64 checksum of bytes 0 .. 20+P
//! ```
//!
//! Payload: program version, the effective scene configuration (TOML text), the scene
//! kind with its measurement constants, the run length and frame interval in steps,
//! the simulation state ([`crate::sim::Simulation::encode_state`]) and the recorder
//! state (analyzer windows, per-frame summary scalars, output file lengths), each
//! length-prefixed. Reading checks the magic, the version, the length and the checksum
//! before anything else, and names what failed.

use crate::codec::{fnv1a, DecodeError, Reader, Writer};
use crate::scene::SceneKind;
use thiserror::Error;

/// Magic bytes at the start of a checkpoint.
pub const MAGIC: &[u8; 8] = b"TBCHKPT\0";
/// The format version this program writes and reads.
pub const FORMAT_VERSION: u32 = 1;
const HEADER: usize = 8 + 4 + 8;

/// Why a checkpoint cannot be read.
#[derive(Debug, Error)]
pub enum CheckpointError {
    /// Not a checkpoint at all.
    #[error("not a thirdbody checkpoint (the file does not start with the checkpoint magic)")]
    NotACheckpoint,
    /// Written by a program with another format version.
    #[error("checkpoint format version {found}, this program reads version {supported} only")]
    Version {
        /// Version in the file.
        found: u32,
        /// Version this program reads.
        supported: u32,
    },
    /// Shorter or longer than its header says (an interrupted copy or write).
    #[error("checkpoint is {actual} bytes, its header announces {expected}: truncated or damaged")]
    Length {
        /// Bytes in the file.
        actual: usize,
        /// Bytes announced.
        expected: usize,
    },
    /// The content does not match its checksum.
    #[error("checkpoint checksum mismatch (stored {stored:016x}, computed {computed:016x}): the file is corrupt")]
    Checksum {
        /// Stored checksum.
        stored: u64,
        /// Checksum of the content.
        computed: u64,
    },
    /// The payload does not decode.
    #[error("checkpoint payload: {0}")]
    Decode(#[from] DecodeError),
}

/// The content of a checkpoint.
#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    /// Version of the program that wrote it.
    pub program_version: String,
    /// The run's effective scene configuration (TOML).
    pub config_toml: String,
    /// What the scene is, with the constants its measurements need.
    pub kind: SceneKind,
    /// Steps of the run (its total length, from step 0).
    pub run_steps: u64,
    /// Steps between frames.
    pub frame_steps: u64,
    /// Simulation state bytes.
    pub simulation: Vec<u8>,
    /// Recorder state bytes.
    pub recorder: Vec<u8>,
}

fn put_kind(w: &mut Writer, kind: &SceneKind) {
    match *kind {
        SceneKind::Sliding {
            pressure,
            velocity,
            initial_height,
            initial_density,
            bottom,
            rigid_layer,
            diameter,
        } => {
            w.u8(0);
            for v in [
                pressure,
                velocity,
                initial_height,
                initial_density,
                bottom,
                rigid_layer,
                diameter,
            ] {
                w.f64(v);
            }
        }
        SceneKind::Bulk => w.u8(1),
        SceneKind::Particles => w.u8(2),
        SceneKind::Junction {
            size,
            velocity,
            thickness,
            solid_fraction,
        } => {
            w.u8(3);
            for v in [size, velocity, thickness, solid_fraction] {
                w.f64(v);
            }
        }
    }
}

fn get_kind(r: &mut Reader) -> Result<SceneKind, DecodeError> {
    Ok(match r.u8("scene kind")? {
        0 => SceneKind::Sliding {
            pressure: r.f64("pressure")?,
            velocity: r.f64("velocity")?,
            initial_height: r.f64("initial height")?,
            initial_density: r.f64("initial density")?,
            bottom: r.f64("bottom")?,
            rigid_layer: r.f64("rigid layer")?,
            diameter: r.f64("diameter")?,
        },
        1 => SceneKind::Bulk,
        2 => SceneKind::Particles,
        3 => SceneKind::Junction {
            size: r.f64("junction size")?,
            velocity: r.f64("junction velocity")?,
            thickness: r.f64("junction thickness")?,
            solid_fraction: r.f64("junction solid fraction")?,
        },
        k => return Err(DecodeError::tag("scene kind", k)),
    })
}

impl Checkpoint {
    /// The file bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut p = Writer::new();
        p.str(&self.program_version);
        p.str(&self.config_toml);
        put_kind(&mut p, &self.kind);
        p.u64(self.run_steps);
        p.u64(self.frame_steps);
        p.bytes_field(&self.simulation);
        p.bytes_field(&self.recorder);
        let mut out = Vec::with_capacity(HEADER + p.bytes.len() + 8);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(p.bytes.len() as u64).to_le_bytes());
        out.extend_from_slice(&p.bytes);
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Reads file bytes, checking magic, version, length and checksum first.
    pub fn from_bytes(bytes: &[u8]) -> Result<Checkpoint, CheckpointError> {
        if bytes.len() < 8 || &bytes[..8] != MAGIC {
            return Err(CheckpointError::NotACheckpoint);
        }
        if bytes.len() < HEADER + 8 {
            return Err(CheckpointError::Length {
                actual: bytes.len(),
                expected: HEADER + 8,
            });
        }
        let mut h = Reader::new(&bytes[8..HEADER]);
        let version = h.u32("format version")?;
        if version != FORMAT_VERSION {
            return Err(CheckpointError::Version {
                found: version,
                supported: FORMAT_VERSION,
            });
        }
        let len = h.u64("payload length")?;
        let expected = (HEADER as u64).saturating_add(len).saturating_add(8);
        if expected != bytes.len() as u64 {
            return Err(CheckpointError::Length {
                actual: bytes.len(),
                expected: usize::try_from(expected).unwrap_or(usize::MAX),
            });
        }
        let (content, tail) = bytes.split_at(bytes.len() - 8);
        let mut stored = [0u8; 8];
        stored.copy_from_slice(tail);
        let stored = u64::from_le_bytes(stored);
        let computed = fnv1a(content);
        if stored != computed {
            return Err(CheckpointError::Checksum { stored, computed });
        }
        let mut r = Reader::new(&content[HEADER..]);
        let c = Checkpoint {
            program_version: r.str("program version")?,
            config_toml: r.str("configuration")?,
            kind: get_kind(&mut r)?,
            run_steps: r.u64("run steps")?,
            frame_steps: r.u64("frame steps")?,
            simulation: r.bytes_field("simulation state")?.to_vec(),
            recorder: r.bytes_field("recorder state")?.to_vec(),
        };
        r.finish("checkpoint payload")?;
        Ok(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Checkpoint {
        Checkpoint {
            program_version: "0.1.0".into(),
            config_toml: "version = 1\n".into(),
            kind: SceneKind::Bulk,
            run_steps: 100,
            frame_steps: 10,
            simulation: vec![1, 2, 3],
            recorder: vec![4, 5],
        }
    }

    #[test]
    fn round_trips_and_refuses_damage_with_the_reason() {
        let c = sample();
        let bytes = c.to_bytes();
        assert_eq!(Checkpoint::from_bytes(&bytes).unwrap(), c);
        let mut flipped = bytes.clone();
        flipped[HEADER + 3] ^= 1;
        assert!(matches!(
            Checkpoint::from_bytes(&flipped),
            Err(CheckpointError::Checksum { .. })
        ));
        assert!(matches!(
            Checkpoint::from_bytes(&bytes[..bytes.len() - 1]),
            Err(CheckpointError::Length { .. })
        ));
        let mut other = bytes.clone();
        other[8] = 9;
        let e = Checkpoint::from_bytes(&other).unwrap_err();
        assert!(e.to_string().contains("version 9"), "{e}");
        assert!(matches!(
            Checkpoint::from_bytes(b"version = 1"),
            Err(CheckpointError::NotACheckpoint)
        ));
    }
}
