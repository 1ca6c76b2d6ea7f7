//! The byte format of a cached packing (`Packing::to_bytes`, `Packing::from_bytes`):
//! little endian, a magic header and an FNV-1a checksum, bit-exact.

use super::packing::{Packing, PackingReport};
use crate::codec::fnv1a;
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

    /// Reads bytes written by [`Packing::to_bytes`]; None when corrupt: a wrong magic,
    /// checksum or length, or a box or particle that is not finite and positive.
    pub fn from_bytes(bytes: &[u8]) -> Option<Packing> {
        if bytes.len() < 16 + 8 || &bytes[..8] != b"TBPACK01" {
            return None;
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if fnv1a(body).to_le_bytes() != sum {
            return None;
        }
        let mut r = Reader { bytes: body, at: 8 };
        let n = usize::try_from(r.u64()?).ok()?;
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
        // The count is checked against the bytes left before anything is allocated.
        if n.checked_mul(32).and_then(|b| b.checked_add(r.at)) != Some(body.len()) {
            return None;
        }
        let mut positions = Vec::with_capacity(n);
        let mut radii = Vec::with_capacity(n);
        for _ in 0..n {
            positions.push(DVec3::new(r.f64()?, r.f64()?, r.f64()?));
            radii.push(r.f64()?);
        }
        // A packing the builder can use: a box and particles of finite, positive sizes.
        let positive = |x: f64| x.is_finite() && x > 0.0;
        if !(lengths.to_array().into_iter().all(positive)
            && radii.iter().all(|&r| positive(r))
            && positions.iter().all(|p| p.is_finite()))
        {
            return None;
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

#[cfg(test)]
mod props {
    //! Property tests of the cached-packing reader: random bytes, truncations and bit
    //! flips of a packing's bytes (with the checksum left as it is, and recomputed so
    //! that the damage reaches the decoder) give None or a usable packing, never a
    //! panic nor an allocation sized by an unchecked count.

    use super::super::packing::{Packing, PackingReport};
    use crate::codec::reseal;
    use glam::DVec3;
    use proptest::prelude::*;

    fn sample(n: usize) -> Vec<u8> {
        Packing {
            lengths: DVec3::new(0.1, 0.1, 0.03),
            positions: (0..n).map(|i| DVec3::splat(0.001 * i as f64)).collect(),
            radii: vec![0.005; n],
            report: PackingReport {
                stress: [[1e-6; 3]; 3],
                mean_stress: 1e-6,
                fraction: 0.64,
                coordination: 6.0,
                contact_coordination: 5.0,
                steps: 1000,
                converged: true,
            },
        }
        .to_bytes()
    }

    fn usable(p: &Packing) -> bool {
        p.positions.len() == p.radii.len() && p.radii.iter().all(|r| r.is_finite() && *r > 0.0)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

        #[test]
        fn random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..400), magic in any::<bool>()) {
            let mut bytes = bytes;
            if magic && bytes.len() >= 8 {
                bytes[..8].copy_from_slice(b"TBPACK01");
                reseal(&mut bytes);
            }
            if let Some(p) = Packing::from_bytes(&bytes) {
                prop_assert!(usable(&p));
            }
        }

        #[test]
        fn truncations(n in 0usize..8, at in any::<prop::sample::Index>(), seal in any::<bool>()) {
            let bytes = sample(n);
            let mut cut = bytes[..at.index(bytes.len())].to_vec();
            if seal {
                reseal(&mut cut);
            }
            prop_assert!(Packing::from_bytes(&cut).is_none());
        }

        #[test]
        fn bit_flips(
            n in 0usize..8,
            flips in prop::collection::vec((any::<prop::sample::Index>(), 0u8..8), 1..4),
            seal in any::<bool>(),
        ) {
            let original = sample(n);
            let mut bytes = original.clone();
            for (at, bit) in &flips {
                let k = at.index(bytes.len());
                bytes[k] ^= 1 << bit;
            }
            if seal {
                reseal(&mut bytes);
            }
            if let Some(p) = Packing::from_bytes(&bytes) {
                prop_assert!(usable(&p));
            }
            // Damage without a new checksum is always seen.
            if !seal && bytes != original {
                prop_assert!(Packing::from_bytes(&bytes).is_none());
            }
        }
    }

    #[test]
    fn a_count_beyond_the_bytes_is_refused() {
        let mut bytes = sample(2);
        bytes[8..16].copy_from_slice(&u64::MAX.to_le_bytes());
        reseal(&mut bytes);
        assert!(Packing::from_bytes(&bytes).is_none());
        bytes[8..16].copy_from_slice(&(u64::MAX / 32 + 1).to_le_bytes());
        reseal(&mut bytes);
        assert!(Packing::from_bytes(&bytes).is_none());
    }
}
