//! A small bit-exact binary encoding: little-endian integers, IEEE-754 bit patterns for
//! floats, length-prefixed sequences and strings. Used by checkpoints, so that a resumed
//! run starts from exactly the bits it stopped at.

use glam::DVec3;
use thiserror::Error;

/// Why bytes could not be decoded.
#[derive(Debug, Error, PartialEq)]
pub enum DecodeError {
    /// The bytes end before the value does.
    #[error("truncated: {what} needs {needed} more bytes at offset {at}")]
    Truncated {
        /// What was being read.
        what: &'static str,
        /// Bytes missing.
        needed: usize,
        /// Offset of the read.
        at: usize,
    },
    /// A value that cannot occur in a valid encoding.
    #[error("invalid {what}: {detail}")]
    Invalid {
        /// What was being read.
        what: &'static str,
        /// What is wrong.
        detail: String,
    },
}

impl DecodeError {
    /// An unknown enum tag `tag` of `what`.
    pub fn tag(what: &'static str, tag: u8) -> Self {
        DecodeError::Invalid {
            what,
            detail: format!("unknown tag {tag}"),
        }
    }
}

/// Appends encoded values to a byte buffer.
#[derive(Debug, Default)]
pub struct Writer {
    /// The bytes so far.
    pub bytes: Vec<u8>,
}

impl Writer {
    /// An empty writer.
    pub fn new() -> Self {
        Self::default()
    }
    /// A `u8`.
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    /// A `u32`.
    pub fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    /// A `u64`.
    pub fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    /// A length or index (as `u64`).
    pub fn usize(&mut self, v: usize) {
        self.u64(v as u64);
    }
    /// An `f64`, bit for bit.
    pub fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    /// A bool as one byte.
    pub fn bool(&mut self, v: bool) {
        self.u8(v as u8);
    }
    /// A vector, bit for bit.
    pub fn dvec3(&mut self, v: DVec3) {
        self.f64(v.x);
        self.f64(v.y);
        self.f64(v.z);
    }
    /// A UTF-8 string, length first.
    pub fn str(&mut self, s: &str) {
        self.bytes_field(s.as_bytes());
    }
    /// Raw bytes, length first.
    pub fn bytes_field(&mut self, b: &[u8]) {
        self.usize(b.len());
        self.bytes.extend_from_slice(b);
    }
    /// An optional f64 (a presence byte, then the value).
    pub fn opt_f64(&mut self, v: Option<f64>) {
        self.bool(v.is_some());
        if let Some(x) = v {
            self.f64(x);
        }
    }
    /// A sequence, length first, each element with `each`.
    pub fn seq<T>(&mut self, items: &[T], mut each: impl FnMut(&mut Self, &T)) {
        self.usize(items.len());
        for x in items {
            each(self, x);
        }
    }
}

/// Reads values written by [`Writer`], in the same order.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    /// A reader at the start of `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, at: 0 }
    }

    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.at
    }

    fn take(&mut self, n: usize, what: &'static str) -> Result<&'a [u8], DecodeError> {
        if self.remaining() < n {
            return Err(DecodeError::Truncated {
                what,
                needed: n - self.remaining(),
                at: self.at,
            });
        }
        let s = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }

    /// A `u8`.
    pub fn u8(&mut self, what: &'static str) -> Result<u8, DecodeError> {
        Ok(self.take(1, what)?[0])
    }
    /// A `u32`.
    pub fn u32(&mut self, what: &'static str) -> Result<u32, DecodeError> {
        let b = self.take(4, what)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    /// A `u64`.
    pub fn u64(&mut self, what: &'static str) -> Result<u64, DecodeError> {
        let b = self.take(8, what)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(u64::from_le_bytes(a))
    }
    /// A length or index; refused when larger than the bytes left could hold at
    /// `min_bytes_each` bytes per element (so corrupt lengths never allocate).
    pub fn len(&mut self, what: &'static str, min_bytes_each: usize) -> Result<usize, DecodeError> {
        let v = self.u64(what)?;
        let limit = self.remaining() / min_bytes_each.max(1);
        if v > limit as u64 {
            return Err(DecodeError::Invalid {
                what,
                detail: format!("length {v} exceeds the {} bytes left", self.remaining()),
            });
        }
        Ok(v as usize)
    }
    /// An index or count stored with [`Writer::usize`].
    pub fn usize(&mut self, what: &'static str) -> Result<usize, DecodeError> {
        let v = self.u64(what)?;
        usize::try_from(v).map_err(|_| DecodeError::Invalid {
            what,
            detail: format!("{v} does not fit this machine's usize"),
        })
    }
    /// An `f64`.
    pub fn f64(&mut self, what: &'static str) -> Result<f64, DecodeError> {
        Ok(f64::from_bits(self.u64(what)?))
    }
    /// A bool.
    pub fn bool(&mut self, what: &'static str) -> Result<bool, DecodeError> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(DecodeError::Invalid {
                what,
                detail: format!("byte {b} is not a bool"),
            }),
        }
    }
    /// A vector.
    pub fn dvec3(&mut self, what: &'static str) -> Result<DVec3, DecodeError> {
        Ok(DVec3::new(
            self.f64(what)?,
            self.f64(what)?,
            self.f64(what)?,
        ))
    }
    /// Raw bytes written by [`Writer::bytes_field`].
    pub fn bytes_field(&mut self, what: &'static str) -> Result<&'a [u8], DecodeError> {
        let n = self.len(what, 1)?;
        self.take(n, what)
    }
    /// A string.
    pub fn str(&mut self, what: &'static str) -> Result<String, DecodeError> {
        let b = self.bytes_field(what)?;
        String::from_utf8(b.to_vec()).map_err(|e| DecodeError::Invalid {
            what,
            detail: e.to_string(),
        })
    }
    /// An optional f64.
    pub fn opt_f64(&mut self, what: &'static str) -> Result<Option<f64>, DecodeError> {
        Ok(if self.bool(what)? {
            Some(self.f64(what)?)
        } else {
            None
        })
    }
    /// A sequence written by [`Writer::seq`]; `min_bytes_each` bounds the length.
    pub fn seq<T>(
        &mut self,
        what: &'static str,
        min_bytes_each: usize,
        mut each: impl FnMut(&mut Self) -> Result<T, DecodeError>,
    ) -> Result<Vec<T>, DecodeError> {
        let n = self.len(what, min_bytes_each)?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            out.push(each(self)?);
        }
        Ok(out)
    }
    /// Fails unless every byte was read.
    pub fn finish(&self, what: &'static str) -> Result<(), DecodeError> {
        if self.remaining() == 0 {
            Ok(())
        } else {
            Err(DecodeError::Invalid {
                what,
                detail: format!("{} unread bytes at the end", self.remaining()),
            })
        }
    }
}

/// Fails with [`DecodeError::Invalid`] when a decoded length differs from the expected.
pub fn expect_len(what: &'static str, got: usize, expected: usize) -> Result<(), DecodeError> {
    if got == expected {
        Ok(())
    } else {
        Err(DecodeError::Invalid {
            what,
            detail: format!("{got} entries, expected {expected}"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_bit_for_bit_and_refuses_truncation() {
        let mut w = Writer::new();
        w.f64(-0.0);
        w.f64(f64::from_bits(0x7ff8_dead_beef_0001));
        w.str("σ_m");
        w.seq(&[1u32, 2, 3], |w, &x| w.u32(x));
        w.opt_f64(None);
        w.dvec3(DVec3::new(1.0, 2.0, 3.0));
        let mut r = Reader::new(&w.bytes);
        assert_eq!(r.f64("a").unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(r.f64("b").unwrap().to_bits(), 0x7ff8_dead_beef_0001);
        assert_eq!(r.str("c").unwrap(), "σ_m");
        assert_eq!(r.seq("d", 4, |r| r.u32("e")).unwrap(), vec![1, 2, 3]);
        assert_eq!(r.opt_f64("f").unwrap(), None);
        assert_eq!(r.dvec3("g").unwrap(), DVec3::new(1.0, 2.0, 3.0));
        r.finish("end").unwrap();
        let cut = &w.bytes[..w.bytes.len() - 3];
        let mut r = Reader::new(cut);
        let _ = (
            r.f64("a"),
            r.f64("b"),
            r.str("c"),
            r.seq("d", 4, |r| r.u32("e")),
        );
        let _ = r.opt_f64("f");
        assert!(matches!(r.dvec3("g"), Err(DecodeError::Truncated { .. })));
    }
}
