//! The byte format of a cached packing (`Packing::to_bytes`, `Packing::from_bytes`):
//! little endian, a magic header and an FNV-1a checksum, bit-exact.

use super::packing::{fnv1a, Packing, PackingReport};
use glam::DVec3;

impl Packing {
    /// Serialises to bytes (little endian, with a magic header and an FNV-1a checksum),
    /// bit-exact.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(64 + 32 * self.radii.len());
        b.extend_from_slice(b"TBPACK01");
        b.extend_from_slice(&(self.radii.len() as u64).to_le_bytes());
        let put = |x: f64, b: &mut Vec<u8>| b.extend_from_slice(&x.to_le_bytes());
        for a in 0..3 {
            put(self.lengths[a], &mut b);
        }
        let r = &self.report;
        for row in &r.stress {
            for &v in row {
                put(v, &mut b);
            }
        }
        for v in [
            r.mean_stress,
            r.fraction,
            r.coordination,
            r.contact_coordination,
        ] {
            put(v, &mut b);
        }
        b.extend_from_slice(&r.steps.to_le_bytes());
        b.push(r.converged as u8);
        for (p, &rad) in self.positions.iter().zip(&self.radii) {
            put(p.x, &mut b);
            put(p.y, &mut b);
            put(p.z, &mut b);
            put(rad, &mut b);
        }
        let sum = fnv1a(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// Reads bytes written by [`Packing::to_bytes`]; None when corrupt.
    pub fn from_bytes(bytes: &[u8]) -> Option<Packing> {
        if bytes.len() < 16 + 8 || &bytes[..8] != b"TBPACK01" {
            return None;
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if fnv1a(body).to_le_bytes() != sum {
            return None;
        }
        let mut r = Reader { bytes: body, at: 8 };
        let n = r.u64()? as usize;
        let lengths = DVec3::new(r.f64()?, r.f64()?, r.f64()?);
        let mut stress = [[0.0; 3]; 3];
        for row in stress.iter_mut() {
            for v in row.iter_mut() {
                *v = r.f64()?;
            }
        }
        let mean_stress = r.f64()?;
        let fraction = r.f64()?;
        let coordination = r.f64()?;
        let contact_coordination = r.f64()?;
        let steps = r.u64()?;
        let converged = *body.get(r.at)? != 0;
        r.at += 1;
        if body.len() != r.at + 32 * n {
            return None;
        }
        let mut positions = Vec::with_capacity(n);
        let mut radii = Vec::with_capacity(n);
        for _ in 0..n {
            positions.push(DVec3::new(r.f64()?, r.f64()?, r.f64()?));
            radii.push(r.f64()?);
        }
        Some(Packing {
            lengths,
            positions,
            radii,
            report: PackingReport {
                stress,
                mean_stress,
                fraction,
                coordination,
                contact_coordination,
                steps,
                converged,
            },
        })
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn u64(&mut self) -> Option<u64> {
        let v = u64::from_le_bytes(self.bytes.get(self.at..self.at + 8)?.try_into().ok()?);
        self.at += 8;
        Some(v)
    }
    fn f64(&mut self) -> Option<f64> {
        self.u64().map(f64::from_bits)
    }
}
