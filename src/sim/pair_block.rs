//! One block of the force kernel's pairs, moved in and out of memory: the gather of each
//! listed pair's displacement, relative velocity and radius and mass sums, and the
//! scatter of its force.
//!
//! Each three-vector travels as one [`Quad`] (x, y, z and a pad, 32-byte aligned),
//! so that with AVX-512 a position, a velocity or a force is one vector load or store
//! instead of three scalar ones. Without AVX-512 the same IEEE operations run lane by
//! lane (no fused multiply-add anywhere), so both variants give the same bits.

use super::neighbours::{image, partner};
use glam::DVec3;
use std::ops::Range;

/// A three-vector with a pad lane (+0 unless its use says otherwise: the gather puts a
/// pair's radius and mass sums there), 32-byte aligned [any unit].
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

/// What the gather reads: the particles' positions [L] and velocities [√(E/ρ)], each
/// particle's radius [L] and inverse damping mass [1/(ρL³)] side by side (one load per
/// partner), and the 27 image shifts [L].
#[derive(Clone, Copy)]
pub struct PairSources<'a> {
    /// Positions.
    pub pos: &'a [DVec3],
    /// Velocities.
    pub vel: &'a [DVec3],
    /// Radius and inverse damping mass.
    pub radius_mass: &'a [[f64; 2]],
    /// Image shifts, by image code.
    pub shifts: &'a [Quad; 27],
}

/// A block's gathered pairs, entry k for the block's k-th list entry, and the forces
/// to scatter. Kept by each worker between blocks and steps; grows only.
#[derive(Default)]
pub struct Gathered {
    /// Displacements x_j − x_i + image shift [L], with the contact distance r_i + r_j
    /// [L] in the pad lane.
    pub d: Vec<Quad>,
    /// Relative velocities v_j − v_i [√(E/ρ)], with the sum of the inverse damping
    /// masses q_i + q_j [1/(ρL³)] in the pad lane.
    pub v: Vec<Quad>,
    /// Smaller radii min(r_i, r_j) [L].
    pub r_eff: Vec<f64>,
    /// The force on i of each pair [E·L²] (pad +0), filled by the kernel.
    pub f: Vec<Quad>,
}

impl Gathered {
    /// Makes room for `n` pairs. Grows only: a block uses the first n elements (each
    /// written before it is read), so shrinking and refilling would only cost time.
    pub fn reserve(&mut self, n: usize) {
        if self.d.len() >= n {
            return;
        }
        for v in [&mut self.d, &mut self.v, &mut self.f] {
            v.resize(n, Quad::default());
        }
        self.r_eff.resize(n, 0.0);
    }
}

/// Writes, for the block's k-th entry (partner j of row i, image code c),
/// `d[k] = ((x_j − x_i) + shift_c, r_i + r_j)` [L], `v[k] = (v_j − v_i, q_i + q_j)`
/// [√(E/ρ), 1/(ρL³)] and `r_eff[k] = min(r_i, r_j)` [L]: the sums and the minimum in
/// the bits of [`crate::model::PairEntry::new`]'s (IEEE addition and min commute).
///
/// # Safety
/// Every partner index of the block is below the length of every array of `src`
/// (which are equal) and every image code below 27; `rows` lies within `offsets`
/// (whose entries index `list`).
pub unsafe fn gather(block: BlockRows, src: PairSources, out: &mut Gathered, avx512: bool) {
    out.reserve(block.len());
    let n = src.pos.len();
    assert!(src.vel.len() == n && src.radius_mass.len() == n);
    #[cfg(target_arch = "x86_64")]
    if avx512 {
        return gather_avx512(block, src, out);
    }
    let _ = avx512;
    let PairSources {
        pos,
        vel,
        radius_mass,
        shifts,
    } = src;
    for i in block.rows() {
        let (xi, vi, [ri, qi]) = (pos[i], vel[i], radius_mass[i]);
        for (k, e) in block.row(i) {
            let (j, code) = (partner(e), image(e));
            let (xj, vj, [rj, qj], s) = (
                *pos.get_unchecked(j),
                *vel.get_unchecked(j),
                *radius_mass.get_unchecked(j),
                shifts.get_unchecked(code).0,
            );
            *out.d.get_unchecked_mut(k) = Quad([
                (xj.x - xi.x) + s[0],
                (xj.y - xi.y) + s[1],
                (xj.z - xi.z) + s[2],
                ri + rj,
            ]);
            *out.v.get_unchecked_mut(k) = Quad([vj.x - vi.x, vj.y - vi.y, vj.z - vi.z, qi + qj]);
            *out.r_eff.get_unchecked_mut(k) = ri.min(rj);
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
unsafe fn gather_avx512(block: BlockRows, src: PairSources, out: &mut Gathered) {
    use std::arch::x86_64::*;
    // Three lanes of a DVec3; the masked-off fourth is neither read (so the last
    // particle's load stays inside the array) nor faulted on, and comes back +0.
    const XYZ: __mmask8 = 0b0111;
    // The pad lane.
    const W: __mmask8 = 0b1000;
    let (p, w) = (
        src.pos.as_ptr() as *const f64,
        src.vel.as_ptr() as *const f64,
    );
    let rq = src.radius_mass.as_ptr() as *const f64;
    let (dp, vp) = (
        out.d.as_mut_ptr() as *mut f64,
        out.v.as_mut_ptr() as *mut f64,
    );
    let ep = out.r_eff.as_mut_ptr();
    let sp = src.shifts.as_ptr() as *const f64;
    for i in block.rows() {
        // Row i's position and velocity with −r_i and −q_i in the pad lane: the pad of
        // a difference is then r_j − (−r_i) = r_i + r_j (and + 0 from the shift's pad),
        // the same bits as the sum.
        let rqi = _mm_loadu_pd(rq.add(2 * i));
        let minus = _mm_sub_pd(_mm_setzero_pd(), rqi);
        let xi = _mm256_mask_broadcastsd_pd(_mm256_maskz_loadu_pd(XYZ, p.add(3 * i)), W, minus);
        let vi = _mm256_mask_permutex_pd(
            _mm256_maskz_loadu_pd(XYZ, w.add(3 * i)),
            W,
            _mm256_castpd128_pd256(minus),
            0b01_00_00_00,
        );
        for (k, e) in block.row(i) {
            let (j, code) = (partner(e), image(e));
            let rqj = _mm_loadu_pd(rq.add(2 * j));
            let xj = _mm256_mask_broadcastsd_pd(_mm256_maskz_loadu_pd(XYZ, p.add(3 * j)), W, rqj);
            let vj = _mm256_mask_permutex_pd(
                _mm256_maskz_loadu_pd(XYZ, w.add(3 * j)),
                W,
                _mm256_castpd128_pd256(rqj),
                0b01_00_00_00,
            );
            let s = _mm256_load_pd(sp.add(4 * code));
            _mm256_store_pd(dp.add(4 * k), _mm256_add_pd(_mm256_sub_pd(xj, xi), s));
            _mm256_store_pd(vp.add(4 * k), _mm256_sub_pd(vj, vi));
            // min(r_i, r_j): r_i when r_i < r_j, else r_j (radii are never NaN, so this
            // is f64::min's value).
            _mm_store_sd(ep.add(k), _mm_min_sd(rqi, rqj));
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
    /// machine has AVX-512), and the gathered sums are those of `PairEntry::new`: r_i +
    /// r_j, q_i + q_j (some q are 0: fixed bodies) and min(r_i, r_j), bit for bit.
    #[test]
    fn vector_and_scalar_blocks_agree() {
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
        let radius_mass: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let r = 0.004 + 0.002 * rng.uniform();
                let q = if k % 5 == 0 { 0.0 } else { 1e5 * rng.uniform() };
                [r, q]
            })
            .collect();
        let (offsets, list) = random_block(&mut rng, n);
        let block = BlockRows {
            start: 3,
            end: n - 2,
            offsets: &offsets,
            list: &list,
        };
        let sources = PairSources {
            pos: &pos,
            vel: &vel,
            radius_mass: &radius_mass,
            shifts: &shifts,
        };
        let run = |avx512: bool| {
            let mut g = Gathered::default();
            let mut out: Vec<Quad> = pos.iter().map(|&p| Quad::from(p * 0.1)).collect();
            // SAFETY: the block was built for n particles and 27 codes.
            unsafe {
                gather(block, sources, &mut g, avx512);
                let m = block.len();
                let f: Vec<Quad> = g.d[..m]
                    .iter()
                    .zip(&g.v[..m])
                    .map(|(a, b)| Quad([a.0[0] * b.0[1], a.0[1], -b.0[2], 0.0]))
                    .collect();
                scatter(block, &f, SharedQuads(out.as_mut_ptr()), avx512);
            }
            g.d.truncate(block.len());
            g.v.truncate(block.len());
            g.r_eff.truncate(block.len());
            (g, out)
        };
        let bits =
            |q: &[Quad]| -> Vec<u64> { q.iter().flat_map(|q| q.0.map(f64::to_bits)).collect() };
        let (a, fa) = run(false);
        for i in block.rows() {
            let [ri, qi] = radius_mass[i];
            for (k, e) in block.row(i) {
                let [rj, qj] = radius_mass[partner(e)];
                assert_eq!(a.d[k].0[3].to_bits(), (ri + rj).to_bits(), "contact");
                assert_eq!(a.v[k].0[3].to_bits(), (qi + qj).to_bits(), "mass sum");
                assert_eq!(a.r_eff[k].to_bits(), ri.min(rj).to_bits(), "r_eff");
            }
        }
        if !crate::sim::has_avx512() {
            return;
        }
        let (b, fb) = run(true);
        assert_eq!(bits(&a.d), bits(&b.d), "displacements");
        assert_eq!(bits(&a.v), bits(&b.v), "relative velocities");
        let r_eff = |g: &Gathered| -> Vec<u64> { g.r_eff.iter().map(|x| x.to_bits()).collect() };
        assert_eq!(r_eff(&a), r_eff(&b), "smaller radii");
        assert_eq!(bits(&fa), bits(&fb), "forces");
    }
}
