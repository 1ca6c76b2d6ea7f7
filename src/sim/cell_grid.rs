//! The cell grid of the neighbour-list build: cells at least one list cutoff wide over
//! the particles, each a contiguous index range once the particles are sorted by cell,
//! and the slabs of whole x-columns that the force kernel processes in parallel (see
//! [`super::NeighbourList`]).

use super::candidates::bounding_box;
use super::Domain;
use glam::DVec3;
use rayon::prelude::*;

/// The grid of the last build.
#[derive(Debug, Clone, Default)]
pub(super) struct Grid {
    origin: DVec3,
    width: DVec3,
    /// Cells along x, y, z.
    pub(super) dims: [usize; 3],
    /// Start of each cell's index range (cells + 1 entries), particles sorted by cell.
    pub(super) start: Vec<u32>,
    /// Slab of each x-column.
    pub(super) slab_of_column: Vec<u32>,
    /// Number of slabs.
    pub(super) slabs: usize,
}

impl Grid {
    /// Lays out a grid of cells at least `min_width` wide covering the particles.
    pub(super) fn layout(&mut self, positions: &[DVec3], domain: &Domain, min_width: f64) {
        let n = positions.len().max(1);
        for a in 0..3 {
            let (lo, extent) = if domain.periodic[a] {
                (0.0, domain.lengths[a])
            } else {
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for p in positions {
                    lo = lo.min(p[a]);
                    hi = hi.max(p[a]);
                }
                if !(lo.is_finite() && hi.is_finite()) {
                    (lo, hi) = (0.0, 0.0);
                }
                (lo, (hi - lo).max(min_width))
            };
            let cap = (4 * n).max(8);
            let count = ((extent / min_width).floor() as usize).clamp(1, cap);
            self.dims[a] = count;
            self.origin[a] = lo;
            self.width[a] = extent / count as f64;
        }
        // Keep the number of cells proportional to the particles.
        while self.dims.iter().product::<usize>() > 8 * n + 64 {
            let a = (0..3).max_by_key(|&a| self.dims[a]).unwrap_or(0);
            if self.dims[a] == 1 {
                break;
            }
            let extent = self.width[a] * self.dims[a] as f64;
            self.dims[a] /= 2;
            self.width[a] = extent / self.dims[a] as f64;
        }
        // Slabs: whole x-columns; an even number ≥ 4 when periodic in x, or one.
        let nx = self.dims[0];
        self.slab_of_column.clear();
        if domain.periodic[0] && nx >= 4 {
            let slabs = nx - nx % 2;
            self.slabs = slabs;
            self.slab_of_column
                .extend((0..nx).map(|c| c.min(slabs - 1) as u32));
        } else {
            self.slabs = 1;
            self.slab_of_column.resize(nx, 0);
        }
    }

    #[inline]
    pub(super) fn coords(&self, p: DVec3) -> [usize; 3] {
        let mut c = [0usize; 3];
        for a in 0..3 {
            // Truncation equals floor for non-negative values; negatives and NaN go to
            // cell 0 (`as` saturates NaN to 0).
            let v = ((p[a] - self.origin[a]) / self.width[a]) as i64;
            c[a] = (v.max(0) as usize).min(self.dims[a] - 1);
        }
        c
    }

    /// Each cell's box around its members' `positions` (sorted by cell): the
    /// componentwise minimum and maximum [L]; an empty cell's is empty (+∞, −∞).
    pub(super) fn member_boxes(&self, positions: &[DVec3]) -> Vec<(DVec3, DVec3)> {
        let cells = self.start.len().saturating_sub(1);
        (0..cells)
            .into_par_iter()
            .with_min_len(256)
            .map(|c| bounding_box(&positions[self.start[c] as usize..self.start[c + 1] as usize]))
            .collect()
    }

    #[inline]
    pub(super) fn index(&self, c: [usize; 3]) -> usize {
        (c[0] * self.dims[1] + c[1]) * self.dims[2] + c[2]
    }

    /// The cells next to cell `c` along axis `a` (itself included), each with the
    /// number of box lengths k ∈ {−1, 0, 1} to add to a position found there to get the
    /// image next to `c`: one entry per offset −1, 0, +1 that exists (on a periodic axis
    /// of fewer than three cells a cell comes back with another k, i.e. another image).
    #[inline]
    pub(super) fn axis_offsets(
        &self,
        a: usize,
        c: usize,
        periodic: bool,
        out: &mut [(usize, i64); 3],
    ) -> usize {
        let n = self.dims[a] as i64;
        let mut k = 0;
        for d in [-1i64, 0, 1] {
            let v = c as i64 + d;
            if periodic {
                out[k] = (v.rem_euclid(n) as usize, v.div_euclid(n));
            } else if v < 0 || v >= n {
                continue;
            } else {
                out[k] = (v as usize, 0);
            }
            k += 1;
        }
        k
    }
}
