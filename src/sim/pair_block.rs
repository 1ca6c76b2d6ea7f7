//! One block of the force kernel's pairs, moved in and out of memory: the gather of each
//! listed pair's displacement and relative velocity, and the scatter of its force.
//!
//! Each three-vector travels as one [`Quad`] (x, y, z and a zero pad, 32-byte aligned),
//! so that with AVX-512 a position, a velocity or a force is one vector load or store
//! instead of three scalar ones. Without AVX-512 the same IEEE operations run lane by
//! lane (no fused multiply-add anywhere), so both variants give the same bits.

use super::neighbours::{image, partner};
use glam::DVec3;
use std::ops::Range;

/// A three-vector with a pad lane (always +0 on input), 32-byte aligned [any unit].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C, align(32))]
pub struct Quad(pub [f64; 4]);

impl Quad {
    /// The vector's x, y, z.
    #[inline(always)]
    pub fn xyz(self) -> DVec3 {
        DVec3::new(self.0[0], self.0[1], self.0[2])
    }
}

impl From<DVec3> for Quad {
    #[inline(always)]
    fn from(v: DVec3) -> Self {
        Quad([v.x, v.y, v.z, 0.0])
    }
}

/// What a block reads: the rows `start..end` of the list (particles i), whose entries
/// are `list[offsets[i]..offsets[i + 1]]`; the block's first entry is `offsets[start]`.
#[derive(Clone, Copy)]
pub struct BlockRows<'a> {
    /// The first particle whose row is in the block.
    pub start: usize,
    /// One past the last.
    pub end: usize,
    /// The list's row offsets.
    pub offsets: &'a [u32],
    /// The list's entries (partner index and image code).
    pub list: &'a [u32],
}

/// The force accumulator shared by the slab workers; each index is written by one
/// worker at a time (the caller's contract, see `compute_forces`).
#[derive(Clone, Copy)]
pub struct SharedQuads(pub *mut Quad);
unsafe impl Send for SharedQuads {}
unsafe impl Sync for SharedQuads {}

impl BlockRows<'_> {
    /// The block's rows.
    #[inline(always)]
    fn rows(&self) -> Range<usize> {
        self.start..self.end
    }

    /// Number of entries in the block.
    #[inline(always)]
    fn len(&self) -> usize {
        (self.offsets[self.end] - self.offsets[self.start]) as usize
    }

    /// Row i's entries, each with its index k within the block.
    #[inline(always)]
    fn row(&self, i: usize) -> impl Iterator<Item = (usize, u32)> + '_ {
        let first = self.offsets[self.start] as usize;
        let (lo, hi) = (self.offsets[i] as usize, self.offsets[i + 1] as usize);
        (lo - first..).zip(self.list[lo..hi].iter().copied())
    }
}

/// Writes, for the block's k-th entry (partner j of row i, image code c),
/// `d[k] = (x_j − x_i) + shift_c` [L] and `v[k] = v_j − v_i` [√(E/ρ)]; `pos`, `vel` are
/// the particles' positions and velocities, `shifts` the 27 image shifts. `d` and `v`
/// hold at least the block's entries.
///
/// # Safety
/// Every partner index of the block is below `pos.len()` = `vel.len()` and every image
/// code below 27; `rows` lies within `offsets` (whose entries index `list`).
pub unsafe fn gather(
    block: BlockRows,
    pos: &[DVec3],
    vel: &[DVec3],
    shifts: &[Quad; 27],
    d: &mut [Quad],
    v: &mut [Quad],
    avx512: bool,
) {
    assert!(d.len() >= block.len() && v.len() >= block.len());
    assert!(pos.len() == vel.len());
    #[cfg(target_arch = "x86_64")]
    if avx512 {
        return gather_avx512(block, pos, vel, shifts, d, v);
    }
    let _ = avx512;
    for i in block.rows() {
        let (xi, vi) = (pos[i], vel[i]);
        for (k, e) in block.row(i) {
            let (j, code) = (partner(e), image(e));
            let (xj, vj, s) = (
                *pos.get_unchecked(j),
                *vel.get_unchecked(j),
                shifts.get_unchecked(code).0,
            );
            *d.get_unchecked_mut(k) = Quad([
                (xj.x - xi.x) + s[0],
                (xj.y - xi.y) + s[1],
                (xj.z - xi.z) + s[2],
                0.0,
            ]);
            *v.get_unchecked_mut(k) = Quad([vj.x - vi.x, vj.y - vi.y, vj.z - vi.z, 0.0]);
        }
    }
}

/// Adds each entry's force `f[k]` (on i; its opposite on j) into `out`, in list order:
/// the row's forces are summed from zero, entry by entry, and the sum is added to row
/// i's total after the row's partners have been updated.
///
/// # Safety
/// As [`gather`], with `out` of `pos.len()` quads, and no other thread touching the rows
/// or partners of the block meanwhile.
pub unsafe fn scatter(block: BlockRows, f: &[Quad], out: SharedQuads, avx512: bool) {
    assert!(f.len() >= block.len());
    #[cfg(target_arch = "x86_64")]
    if avx512 {
        return scatter_avx512(block, f, out);
    }
    let _ = avx512;
    let out = out.0;
    for i in block.rows() {
        let mut fi = [0.0f64; 4];
        for (k, e) in block.row(i) {
            let fk = f.get_unchecked(k).0;
            let oj = &mut (*out.add(partner(e))).0;
            for c in 0..4 {
                fi[c] += fk[c];
                oj[c] -= fk[c];
            }
        }
        let oi = &mut (*out.add(i)).0;
        for c in 0..4 {
            oi[c] += fi[c];
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl")]
unsafe fn gather_avx512(
    block: BlockRows,
    pos: &[DVec3],
    vel: &[DVec3],
    shifts: &[Quad; 27],
    d: &mut [Quad],
    v: &mut [Quad],
) {
    use std::arch::x86_64::*;
    // Three lanes of a DVec3; the masked-off fourth is neither read (so the last
    // particle's load stays inside the array) nor faulted on, and comes back +0.
    const XYZ: __mmask8 = 0b0111;
    let (p, w) = (pos.as_ptr() as *const f64, vel.as_ptr() as *const f64);
    let (dp, vp) = (d.as_mut_ptr() as *mut f64, v.as_mut_ptr() as *mut f64);
    let sp = shifts.as_ptr() as *const f64;
    for i in block.rows() {
        let xi = _mm256_maskz_loadu_pd(XYZ, p.add(3 * i));
        let vi = _mm256_maskz_loadu_pd(XYZ, w.add(3 * i));
        for (k, e) in block.row(i) {
            let (j, code) = (partner(e), image(e));
            let xj = _mm256_maskz_loadu_pd(XYZ, p.add(3 * j));
            let vj = _mm256_maskz_loadu_pd(XYZ, w.add(3 * j));
            let s = _mm256_load_pd(sp.add(4 * code));
            _mm256_store_pd(dp.add(4 * k), _mm256_add_pd(_mm256_sub_pd(xj, xi), s));
            _mm256_store_pd(vp.add(4 * k), _mm256_sub_pd(vj, vi));
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl")]
unsafe fn scatter_avx512(block: BlockRows, f: &[Quad], out: SharedQuads) {
    use std::arch::x86_64::*;
    let (fp, op) = (f.as_ptr() as *const f64, out.0 as *mut f64);
    for i in block.rows() {
        let mut fi = _mm256_setzero_pd();
        for (k, e) in block.row(i) {
            let fk = _mm256_load_pd(fp.add(4 * k));
            fi = _mm256_add_pd(fi, fk);
            let oj = op.add(4 * partner(e));
            _mm256_store_pd(oj, _mm256_sub_pd(_mm256_load_pd(oj), fk));
        }
        let oi = op.add(4 * i);
        _mm256_store_pd(oi, _mm256_add_pd(_mm256_load_pd(oi), fi));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_rng::TestRng;

    /// A random block: 40 rows of 0–9 entries, partners and image codes at random.
    fn random_block(rng: &mut TestRng, n: usize) -> (Vec<u32>, Vec<u32>) {
        let mut offsets = vec![0u32];
        let mut list = Vec::new();
        for _ in 0..n {
            for _ in 0..(rng.uniform() * 10.0) as usize {
                let j = ((rng.uniform() * n as f64) as u32).min(n as u32 - 1);
                let code = ((rng.uniform() * 27.0) as u32).min(26);
                list.push(j | (code << super::super::neighbours::IMAGE_SHIFT));
            }
            offsets.push(list.len() as u32);
        }
        (offsets, list)
    }

    /// The AVX-512 gather and scatter give the scalar variants' bits (checked where the
    /// machine has AVX-512).
    #[test]
    fn vector_and_scalar_blocks_agree() {
        if !crate::sim::has_avx512() {
            return;
        }
        let mut rng = TestRng(7);
        let n = 40;
        let v3 = |rng: &mut TestRng| {
            DVec3::new(
                rng.uniform() - 0.5,
                rng.uniform() - 0.5,
                rng.uniform() - 0.5,
            )
        };
        let pos: Vec<DVec3> = (0..n).map(|_| v3(&mut rng)).collect();
        let vel: Vec<DVec3> = (0..n).map(|_| v3(&mut rng)).collect();
        let mut shifts = [Quad::default(); 27];
        for s in shifts.iter_mut() {
            *s = Quad::from(v3(&mut rng));
        }
        let (offsets, list) = random_block(&mut rng, n);
        let block = BlockRows {
            start: 3,
            end: n - 2,
            offsets: &offsets,
            list: &list,
        };
        let m = list.len();
        let run = |avx512: bool| {
            let (mut d, mut v) = (vec![Quad::default(); m], vec![Quad::default(); m]);
            let mut out: Vec<Quad> = pos.iter().map(|&p| Quad::from(p * 0.1)).collect();
            // SAFETY: the block was built for n particles and 27 codes.
            unsafe {
                gather(block, &pos, &vel, &shifts, &mut d, &mut v, avx512);
                let f: Vec<Quad> = d
                    .iter()
                    .zip(&v)
                    .map(|(a, b)| Quad([a.0[0] * b.0[1], a.0[1], -b.0[2], 0.0]))
                    .collect();
                scatter(block, &f, SharedQuads(out.as_mut_ptr()), avx512);
            }
            (d, v, out)
        };
        let (a, b) = (run(false), run(true));
        let bits =
            |q: &[Quad]| -> Vec<u64> { q.iter().flat_map(|q| q.0.map(f64::to_bits)).collect() };
        assert_eq!(bits(&a.0), bits(&b.0), "displacements");
        assert_eq!(bits(&a.1), bits(&b.1), "relative velocities");
        assert_eq!(bits(&a.2), bits(&b.2), "forces");
    }
}
