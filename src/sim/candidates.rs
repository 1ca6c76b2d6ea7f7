//! The candidate test of the neighbour-list build: for one particle, every member of
//! the stencil's cells is a candidate, kept when it lies within reach and may interact.
//!
//! The build copies what the test reads into one array per quantity ([`CandidateData`]),
//! so that eight consecutive candidates (a cell is a contiguous index range) load as one
//! vector each. With AVX-512 the test runs eight candidates at a time and the kept
//! entries are written with one compress-store; otherwise one at a time. Both variants
//! perform the same IEEE operations in the same order (no fused multiply-add) and keep
//! the candidates in index order, so the list is the same on every machine.

use super::list_entry::IMAGE_SHIFT;
use super::{Particles, FREE};
use glam::DVec3;
use std::ops::Range;

/// Per-particle data the candidate test reads, one array per quantity, in particle
/// order.
#[derive(Debug, Clone, Default)]
pub(super) struct CandidateData {
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    /// Radius [L].
    radius: Vec<f64>,
    /// Rigid body index, or [`FREE`], widened for the vector compare.
    body: Vec<u32>,
    /// Inverse mass used by the damping, 0 for an immovable particle [1/(ρL³)].
    inv_mass: Vec<f64>,
}

/// The particle whose candidates are tested.
#[derive(Debug, Clone, Copy)]
pub(super) struct Query {
    /// Its position minus the image shift of the cell range [L]: a candidate at x_j is
    /// at displacement x_j − origin.
    pub origin: DVec3,
    /// Its radius plus the list's reach [L].
    pub reach_radius: f64,
    /// Its rigid body, or [`FREE`] (widened).
    pub body: u32,
    /// Its damping inverse mass.
    pub inv_mass: f64,
}

impl CandidateData {
    /// Copies the particles' positions, radii, bodies and inverse masses.
    pub fn fill(&mut self, p: &Particles) {
        self.x.clear();
        self.y.clear();
        self.z.clear();
        self.x.extend(p.position.iter().map(|q| q.x));
        self.y.extend(p.position.iter().map(|q| q.y));
        self.z.extend(p.position.iter().map(|q| q.z));
        self.radius.clear();
        self.radius.extend_from_slice(&p.radius);
        self.body.clear();
        self.body.extend(p.body.iter().map(|&b| b as u32));
        self.inv_mass.clear();
        self.inv_mass.extend_from_slice(&p.damping_inv_mass);
    }

    /// Bytes held.
    pub fn memory_bytes(&self) -> usize {
        8 * (self.x.capacity()
            + self.y.capacity()
            + self.z.capacity()
            + self.radius.capacity()
            + self.inv_mass.capacity())
            + 4 * self.body.capacity()
    }

    /// True when this machine runs the vector variant.
    pub fn vector_available() -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            super::has_avx512() && std::arch::is_x86_feature_detected!("popcnt")
        }
        #[cfg(not(target_arch = "x86_64"))]
        false
    }

    /// Tests the candidates of every member i of `cell` against its stencil, appending
    /// each particle's kept entries (partner index | image code, in index order) to
    /// `out` and their number to `counts`. A stencil cell with `all` unset offers only
    /// the candidates above i. Candidates are kept when strictly closer than
    /// r_i + reach + r_j and able to interact (not both in the same rigid body, not both
    /// immovable). A stencil cell whose members' box is at least r_i + reach + r_max
    /// from i's image is skipped: it holds no candidate to keep (see
    /// [`StencilCell::lo`]), so the entries are those of a full scan.
    pub fn scan_cell(
        &self,
        cell: &CellScan,
        vector: bool,
        out: &mut Vec<u32>,
        counts: &mut Vec<u32>,
    ) {
        let n = self.x.len();
        assert!(
            cell.members.end <= n && cell.stencil.iter().all(|c| c.start <= c.end && c.end <= n),
            "candidate ranges out of bounds"
        );
        assert!(cell
            .stencil
            .iter()
            .all(|c| (c.code as usize) < cell.shifts.len()));
        #[cfg(target_arch = "x86_64")]
        if vector {
            // SAFETY: `vector` is only set when `vector_available` said so; every range
            // is within the arrays and every image code within `shifts` (asserted).
            return unsafe { self.scan_cell_avx512(cell, out, counts) };
        }
        let _ = vector;
        self.scan_cell_with(cell, out, counts, scan_scalar);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512vl,popcnt")]
    unsafe fn scan_cell_avx512(&self, cell: &CellScan, out: &mut Vec<u32>, counts: &mut Vec<u32>) {
        self.scan_cell_with(cell, out, counts, |d, q, r, t, o| {
            // SAFETY: this function runs only with AVX-512 F/VL (see `scan_cell`), and
            // `scan_cell_with` passes in-bounds ranges with room reserved in `o`.
            unsafe { scan_avx512(d, q, r, t, o) }
        });
    }

    /// The cell loop, with `scan` testing one particle against one cell's range.
    #[inline(always)]
    fn scan_cell_with(
        &self,
        cell: &CellScan,
        out: &mut Vec<u32>,
        counts: &mut Vec<u32>,
        scan: impl Fn(&Self, &Query, Range<usize>, u32, &mut Vec<u32>),
    ) {
        for i in cell.members.clone() {
            let before = out.len();
            let xi = DVec3::new(self.x[i], self.y[i], self.z[i]);
            let reach_radius = self.radius[i] + cell.reach;
            let farthest = reach_radius + cell.max_radius;
            let farthest2 = farthest * farthest;
            for c in cell.stencil {
                let s = if c.all { c.start } else { c.start.max(i + 1) };
                if s >= c.end {
                    continue;
                }
                let origin = xi - cell.shifts[c.code as usize];
                if box_distance2(origin, c.lo, c.hi) >= farthest2 {
                    continue;
                }
                let q = Query {
                    origin,
                    reach_radius,
                    body: self.body[i],
                    inv_mass: self.inv_mass[i],
                };
                out.reserve(c.end - s);
                scan(self, &q, s..c.end, c.code << IMAGE_SHIFT, out);
            }
            counts.push((out.len() - before) as u32);
        }
    }
}

/// One cell of the list build: its members (an index range), the cells next to it, the
/// box's image shifts [L], the list's reach δ_cut,max + skin [L] and the largest radius
/// of any candidate [L].
pub(super) struct CellScan<'a> {
    pub members: Range<usize>,
    pub stencil: &'a [StencilCell],
    pub shifts: &'a [DVec3; 27],
    pub reach: f64,
    pub max_radius: f64,
}

/// One cell of a particle's stencil: its index range, whether all its members are
/// candidates (or only those above the particle), and the image code of its members
/// next to the particle's cell.
#[derive(Debug, Clone, Copy)]
pub(super) struct StencilCell {
    pub start: usize,
    pub end: usize,
    pub all: bool,
    pub code: u32,
    /// Lower corner of a box holding every member's position, before the image shift
    /// [L]. Rounding is monotonic, so a member's distance to a query point computed as
    /// the scan computes it is at least [`box_distance2`] to this box: a box at
    /// distance ≥ r_i + reach + r_max holds no candidate closer than r_i + reach + r_j.
    pub lo: DVec3,
    /// Upper corner of that box [L].
    pub hi: DVec3,
}

/// The componentwise minimum and maximum of `points` [L]; (+∞, −∞) when empty.
pub(super) fn bounding_box(points: &[DVec3]) -> (DVec3, DVec3) {
    points
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        })
}

/// Squared distance from `p` to the box [`lo`, `hi`] [L²], 0 inside, computed per axis
/// as the scan computes a candidate's displacement (a difference of coordinates), so
/// that it never exceeds the squared distance the scan finds for a member.
#[inline(always)]
fn box_distance2(p: DVec3, lo: DVec3, hi: DVec3) -> f64 {
    let gap = |a: usize| {
        if p[a] < lo[a] {
            lo[a] - p[a]
        } else if p[a] > hi[a] {
            p[a] - hi[a]
        } else {
            0.0
        }
    };
    let (x, y, z) = (gap(0), gap(1), gap(2));
    x * x + y * y + z * z
}

/// One candidate at a time. `out` must have room for every candidate of `range`.
#[inline(always)]
fn scan_scalar(d: &CandidateData, q: &Query, range: Range<usize>, tag: u32, out: &mut Vec<u32>) {
    let free = q.body == FREE as u32;
    for j in range {
        let (dx, dy, dz) = (
            d.x[j] - q.origin.x,
            d.y[j] - q.origin.y,
            d.z[j] - q.origin.z,
        );
        let d2 = dx * dx + dy * dy + dz * dz;
        let cut = q.reach_radius + d.radius[j];
        let pair = (free | (d.body[j] != q.body)) & (q.inv_mass + d.inv_mass[j] > 0.0);
        let keep = (d2 < cut * cut) & pair;
        // Branch-free append: the slot is written either way, kept when `keep`.
        let len = out.len();
        assert!(len < out.capacity());
        // SAFETY: capacity checked just above.
        unsafe {
            out.as_mut_ptr().add(len).write(j as u32 | tag);
            out.set_len(len + keep as usize);
        }
    }
}

/// Eight candidates at a time, kept entries written by one compress-store.
///
/// # Safety
/// AVX-512 F and VL must be available, `range.end` at most the particle count, and
/// `out` must have spare capacity for `range.len()` entries.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,popcnt")]
unsafe fn scan_avx512(
    d: &CandidateData,
    q: &Query,
    range: Range<usize>,
    tag: u32,
    out: &mut Vec<u32>,
) {
    use std::arch::x86_64::*;
    let (ox, oy, oz) = (
        _mm512_set1_pd(q.origin.x),
        _mm512_set1_pd(q.origin.y),
        _mm512_set1_pd(q.origin.z),
    );
    let reach = _mm512_set1_pd(q.reach_radius);
    let qi = _mm512_set1_pd(q.inv_mass);
    let zero = _mm512_setzero_pd();
    let bi = _mm256_set1_epi32(q.body as i32);
    let free: __mmask8 = if q.body == FREE as u32 { 0xff } else { 0 };
    let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let mut j = range.start;
    let mut len = out.len();
    while j < range.end {
        let left = range.end - j;
        let live: __mmask8 = if left >= 8 { 0xff } else { (1u8 << left) - 1 };
        let px = _mm512_maskz_loadu_pd(live, d.x.as_ptr().add(j));
        let py = _mm512_maskz_loadu_pd(live, d.y.as_ptr().add(j));
        let pz = _mm512_maskz_loadu_pd(live, d.z.as_ptr().add(j));
        let rj = _mm512_maskz_loadu_pd(live, d.radius.as_ptr().add(j));
        let qj = _mm512_maskz_loadu_pd(live, d.inv_mass.as_ptr().add(j));
        let bj = _mm256_maskz_loadu_epi32(live, d.body.as_ptr().add(j) as *const i32);
        let dx = _mm512_sub_pd(px, ox);
        let dy = _mm512_sub_pd(py, oy);
        let dz = _mm512_sub_pd(pz, oz);
        // (dx·dx + dy·dy) + dz·dz, as the scalar variant.
        let d2 = _mm512_add_pd(
            _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
            _mm512_mul_pd(dz, dz),
        );
        let cut = _mm512_add_pd(reach, rj);
        let near = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(d2, _mm512_mul_pd(cut, cut));
        let movable = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(_mm512_add_pd(qi, qj), zero);
        let other_body = _mm256_cmpneq_epi32_mask(bj, bi) | free;
        let keep = near & movable & other_body & live;
        let entries = _mm256_add_epi32(_mm256_set1_epi32((j as u32 | tag) as i32), lanes);
        _mm256_mask_compressstoreu_epi32(out.as_mut_ptr().add(len) as *mut i32, keep, entries);
        len += keep.count_ones() as usize;
        j += 8;
    }
    out.set_len(len);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` free particles at random in a cube of side `side` [L], radii 0.004–0.006 L.
    fn random_particles(seed: u64, n: usize, side: f64) -> Particles {
        let mut p = Particles::default();
        let mut rng = crate::analysis::test_rng::TestRng(seed);
        let mut rnd = || rng.uniform();
        for _ in 0..n {
            let x = DVec3::new(rnd(), rnd(), rnd()) * side;
            p.push(x, DVec3::ZERO, 0.004 + 0.002 * rnd(), 1.0);
        }
        p
    }

    /// Scanning with each range's true member box keeps exactly the entries of a scan
    /// with unbounded boxes (which tests every candidate), in both variants, while
    /// some of the ranges are far enough from some queries to be skipped.
    #[test]
    fn skipping_far_boxes_keeps_every_entry() {
        let p = random_particles(11, 300, 0.06);
        let mut data = CandidateData::default();
        data.fill(&p);
        let max_radius = p.radius.iter().copied().fold(0.0, f64::max);
        let mut shifts = [DVec3::ZERO; 27];
        for (k, s) in shifts.iter_mut().enumerate() {
            let k = k as f64 - 13.0;
            *s = DVec3::new(0.004 * k, -0.003 * k, 0.0025 * k);
        }
        let bounds = |r: Range<usize>| bounding_box(&p.position[r]);
        let ranges = [
            (0, 37, 3u32),
            (37, 80, 13),
            (80, 81, 20),
            (81, 150, 26),
            (150, 300, 0),
        ];
        let mut skippable = 0;
        for vector in [false, true] {
            if vector && !CandidateData::vector_available() {
                continue;
            }
            let scan = |bounded: bool| {
                let stencil: Vec<StencilCell> = ranges
                    .iter()
                    .map(|&(start, end, code)| {
                        let (lo, hi) = match bounded {
                            true => bounds(start..end),
                            false => (DVec3::NEG_INFINITY, DVec3::INFINITY),
                        };
                        StencilCell {
                            start,
                            end,
                            all: code % 2 == 0,
                            code,
                            lo,
                            hi,
                        }
                    })
                    .collect();
                let cell = CellScan {
                    members: 0..300,
                    stencil: &stencil,
                    shifts: &shifts,
                    reach: 0.004,
                    max_radius,
                };
                let (mut out, mut counts) = (Vec::new(), Vec::new());
                data.scan_cell(&cell, vector, &mut out, &mut counts);
                (out, counts)
            };
            let (bounded, full) = (scan(true), scan(false));
            assert!(!full.0.is_empty());
            assert_eq!(bounded, full, "vector {vector}");
        }
        for i in 0..300 {
            let farthest = p.radius[i] + 0.004 + max_radius;
            for &(start, end, code) in &ranges {
                let (lo, hi) = bounds(start..end);
                let origin = p.position[i] - shifts[code as usize];
                skippable += (box_distance2(origin, lo, hi) >= farthest * farthest) as usize;
            }
        }
        assert!(skippable > 100, "{skippable} skippable ranges");
    }

    /// The vector and scalar variants keep the same entries, in the same order, for
    /// every range length (the tail mask), free and rigid-body particles, immovable
    /// ones, and partial ("above i") cells.
    #[test]
    fn vector_and_scalar_scans_agree() {
        if !CandidateData::vector_available() {
            return;
        }
        let mut p = random_particles(7, 200, 0.05);
        for k in 0..200 {
            p.body[k] = [FREE, 0, 1][k % 3];
            if k % 7 == 0 {
                p.damping_inv_mass[k] = 0.0;
            }
        }
        let mut data = CandidateData::default();
        data.fill(&p);
        let mut shifts = [DVec3::ZERO; 27];
        for (k, s) in shifts.iter_mut().enumerate() {
            *s = DVec3::new(k as f64 * 1e-3, -(k as f64) * 2e-3, 0.5e-3);
        }
        for start in [0, 3, 17] {
            for len in 0..40 {
                let stencil = [
                    StencilCell {
                        start,
                        end: start + len,
                        all: true,
                        code: 13,
                        lo: DVec3::NEG_INFINITY,
                        hi: DVec3::INFINITY,
                    },
                    StencilCell {
                        start: 40,
                        end: 40 + len,
                        all: false,
                        code: 4,
                        lo: DVec3::NEG_INFINITY,
                        hi: DVec3::INFINITY,
                    },
                    StencilCell {
                        start: 100,
                        end: 100 + len / 2,
                        all: true,
                        code: 22,
                        lo: DVec3::NEG_INFINITY,
                        hi: DVec3::INFINITY,
                    },
                ];
                let cell = CellScan {
                    members: 30..60,
                    stencil: &stencil,
                    shifts: &shifts,
                    reach: 0.01,
                    max_radius: 0.006,
                };
                let (mut a, mut b, mut ca, mut cb) =
                    (Vec::new(), Vec::new(), Vec::new(), Vec::new());
                data.scan_cell(&cell, true, &mut a, &mut ca);
                data.scan_cell(&cell, false, &mut b, &mut cb);
                assert_eq!((&a, &ca), (&b, &cb), "start {start}, len {len}");
                assert!(!a.is_empty() || len == 0);
            }
        }
    }
}
