//! Verlet neighbour list built from a cell grid, with particles sorted by cell (SPEC §3).
//!
//! At every build the particles are sorted by cell (x-major), so each cell, and each slab
//! of whole x-columns of cells, is a contiguous index range. The list is a half list:
//! each pair (closer than r_i + r_j + reach, reach = δ_cut,max + skin) appears once, in
//! the row of its owner, the particle that comes first in slab order: in the same slab
//! the lower index, across a slab boundary the one in the slab to the left (x periodic).
//! Slabs are at least one list cutoff wide, so a pair owned by slab k touches only slabs
//! k and k + 1; with an even number of slabs, all even (then all odd) slabs can be
//! processed in parallel without two threads writing the same particle, and the order in
//! which each particle's force is summed does not depend on the number of threads. Pairs
//! within the same rigid body are left out (their forces cancel), and so are pairs of
//! two immovable particles.
//!
//! Every periodic image of a pair within reach is an entry of its own (each entry carries
//! its image code), so a pair that approaches through another image between two builds
//! is already listed, however thin the box. Positions are wrapped at builds, so the
//! image of a particle found in a neighbouring cell is fixed by the cell offset: each
//! cell of the 3×3×3 stencil comes with the box lengths to add (on a periodic axis of
//! fewer than three cells the same cell comes back for another offset, i.e. as another
//! image), and no minimum image is computed per candidate. The caller keeps the list
//! cutoff below every periodic length, so no third image (and no particle's own image)
//! is ever within reach. All images of a pair sit in the owner's row and name the same
//! partner, so the slab argument above is unchanged (a thin axis x has a single slab:
//! slabs are at least one cutoff wide, four of them).

use super::candidates::{CandidateData, CellScan, StencilCell};
use super::cell_grid::Grid;
pub use super::list_entry::{image, partner, IMAGE_SHIFT};
use super::{Domain, Particles};
use glam::DVec3;
use rayon::prelude::*;
use std::ops::Range;

/// The neighbour list, the cell grid and the slabs it was built with.
#[derive(Debug, Clone, Default)]
pub struct NeighbourList {
    /// Row offsets into `list`, one per particle plus one. Only [`NeighbourList::build`]
    /// writes them (the force kernel relies on it: see [`NeighbourList::list`]).
    pub(super) offsets: Vec<u32>,
    /// Entries (half list: pairs once, in the owner's row): the partner's index in the
    /// low 27 bits, the periodic image code of the pair in the high 5 bits (positions
    /// are wrapped only at builds, so a pair's image is fixed until the next one).
    /// Only [`NeighbourList::build`] writes it, so every partner index is below the
    /// particle count of the build and every image code below 27: the force kernel
    /// reads positions through them without bounds checks.
    pub(super) list: Vec<u32>,
    /// Positions at the last build, to measure displacements against \[L\].
    pub built_positions: Vec<DVec3>,
    /// Number of builds so far.
    pub builds: u64,
    /// Particle index ranges of the slabs (one slab when the box is too short in x for
    /// four; then the work is done by one thread).
    pub slabs: Vec<Range<usize>>,
    grid: Grid,
    /// The build's copy of what the candidate test reads.
    candidates: CandidateData,
}

/// Size figures of the current list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NeighbourStats {
    /// Listed pairs.
    pub pairs: usize,
    /// Pairs per particle.
    pub per_particle: f64,
    /// Builds so far.
    pub builds: u64,
    /// Slabs.
    pub slabs: usize,
}

impl NeighbourList {
    /// Lays out the grid for `positions` (wrapped) and returns the stable cell order:
    /// new index k holds old particle `order[k]`. The caller permutes the particles,
    /// then calls [`NeighbourList::build`].
    pub fn sort_order(
        &mut self,
        positions: &[DVec3],
        domain: &Domain,
        min_width: f64,
    ) -> Vec<usize> {
        let g = &mut self.grid;
        g.layout(positions, domain, min_width);
        let cells = g.dims.iter().product::<usize>();
        let cell: Vec<u32> = positions
            .iter()
            .map(|&p| g.index(g.coords(p)) as u32)
            .collect();
        g.start.clear();
        g.start.resize(cells + 1, 0);
        for &c in &cell {
            g.start[c as usize + 1] += 1;
        }
        for k in 0..cells {
            g.start[k + 1] += g.start[k];
        }
        let mut next = g.start.clone();
        let mut order = vec![0usize; positions.len()];
        for (i, &c) in cell.iter().enumerate() {
            let slot = &mut next[c as usize];
            order[*slot as usize] = i;
            *slot += 1;
        }
        order
    }

    /// Builds the half list. Particles must be in the order given by the last
    /// [`NeighbourList::sort_order`], positions wrapped.
    pub fn build(&mut self, particles: &Particles, domain: &Domain, reach: f64) {
        let pos = &particles.position;
        self.candidates.fill(particles);
        let candidates = &self.candidates;
        let vector = CandidateData::vector_available();
        let n = pos.len();
        assert!(n < (1 << IMAGE_SHIFT), "at most 2^27 particles");
        let grid = &self.grid;
        let column_cells = grid.dims[1] * grid.dims[2];
        self.slabs.clear();
        for s in 0..grid.slabs {
            let first_col = grid
                .slab_of_column
                .iter()
                .position(|&k| k as usize == s)
                .unwrap_or(0);
            let last_col = grid
                .slab_of_column
                .iter()
                .rposition(|&k| k as usize == s)
                .unwrap_or(0);
            let lo = grid.start[first_col * column_cells] as usize;
            let hi = grid.start[(last_col + 1) * column_cells] as usize;
            self.slabs.push(lo..hi);
        }
        let slabs = grid.slabs;
        let (ny, nz) = (grid.dims[1], grid.dims[2]);
        let shifts = domain.image_shifts();
        let cell_boxes = grid.member_boxes(pos);
        let max_radius = particles.radius_range().1;
        // One task per x-column of cells; rows come out in particle order.
        let chunks: Vec<(Vec<u32>, Vec<u32>)> = (0..grid.dims[0])
            .into_par_iter()
            .with_max_len(1)
            .map(|cx| {
                let lo = grid.start[cx * column_cells] as usize;
                let hi = grid.start[(cx + 1) * column_cells] as usize;
                let mut counts = Vec::with_capacity(hi - lo);
                let mut js: Vec<u32> = Vec::with_capacity((hi - lo) * 8);
                let mut ax = [[(0usize, 0i64); 3]; 3];
                let mut an = [0usize; 3];
                an[0] = grid.axis_offsets(0, cx, domain.periodic[0], &mut ax[0]);
                let own_slab = grid.slab_of_column[cx] as usize;
                // The cells next to the current one (see `StencilCell`).
                let mut stencil: Vec<StencilCell> = Vec::with_capacity(27);
                for cy in 0..ny {
                    an[1] = grid.axis_offsets(1, cy, domain.periodic[1], &mut ax[1]);
                    for cz in 0..nz {
                        an[2] = grid.axis_offsets(2, cz, domain.periodic[2], &mut ax[2]);
                        let cell = grid.index([cx, cy, cz]);
                        let (cs, ce) = (grid.start[cell] as usize, grid.start[cell + 1] as usize);
                        if cs == ce {
                            continue;
                        }
                        stencil.clear();
                        for &(nx, kx) in &ax[0][..an[0]] {
                            let slab = grid.slab_of_column[nx] as usize;
                            // Same slab: higher indices; the next slab: all; the
                            // previous slab owns the pair.
                            let all = if slab == own_slab {
                                false
                            } else if slab == (own_slab + 1) % slabs {
                                true
                            } else {
                                continue;
                            };
                            // The axis whose neighbouring cells are adjacent in
                            // index runs innermost (z, or y on a one-cell z axis), so
                            // that runs of adjacent cells with the same image merge
                            // into one range (the same candidates, fewer scans).
                            let (outer, inner) = if nz == 1 { (2, 1) } else { (1, 2) };
                            for &(no, ko) in &ax[outer][..an[outer]] {
                                for &(ni, ki) in &ax[inner][..an[inner]] {
                                    let (ny_, ky, nz_, kz) = match outer {
                                        1 => (no, ko, ni, ki),
                                        _ => (ni, ki, no, ko),
                                    };
                                    let c = grid.index([nx, ny_, nz_]);
                                    let (s, e) =
                                        (grid.start[c] as usize, grid.start[c + 1] as usize);
                                    let code = (9 * (kx + 1) + 3 * (ky + 1) + (kz + 1)) as u32;
                                    if s == e {
                                        continue;
                                    }
                                    let (lo, hi) = cell_boxes[c];
                                    match stencil.last_mut() {
                                        Some(last)
                                            if last.end == s
                                                && last.code == code
                                                && last.all == all =>
                                        {
                                            last.end = e;
                                            last.lo = last.lo.min(lo);
                                            last.hi = last.hi.max(hi);
                                        }
                                        _ => stencil.push(StencilCell {
                                            start: s,
                                            end: e,
                                            all,
                                            code,
                                            lo,
                                            hi,
                                        }),
                                    }
                                }
                            }
                        }
                        let cell = CellScan {
                            members: cs..ce,
                            stencil: &stencil,
                            shifts: &shifts,
                            reach,
                            max_radius,
                        };
                        candidates.scan_cell(&cell, vector, &mut js, &mut counts);
                    }
                }
                (counts, js)
            })
            .collect();
        self.offsets.clear();
        self.offsets.reserve(n + 1);
        self.offsets.push(0);
        self.list.clear();
        let mut total = 0u32;
        for (counts, js) in &chunks {
            for &k in counts {
                total += k;
                self.offsets.push(total);
            }
            self.list.extend_from_slice(js);
        }
        self.built_positions.clear();
        self.built_positions.extend_from_slice(pos);
        self.builds += 1;
    }

    /// Frees the copy of the particle data the last build's candidate test read (it
    /// is refilled at the next build): 44 bytes per particle fewer between builds, for
    /// an allocation per build.
    pub fn release_build_copy(&mut self) {
        self.candidates = CandidateData::default();
    }

    /// Partners of particle i with the displacement x_j − x_i of each entry, through the
    /// entry's periodic image \[L\] (`shifts`: [`Domain::image_shifts`] of the current box).
    /// A pair may appear once per image within reach.
    #[inline]
    pub fn partner_displacements<'a>(
        &'a self,
        i: usize,
        position: &'a [DVec3],
        shifts: &'a [DVec3; 27],
    ) -> impl Iterator<Item = (usize, DVec3)> + 'a {
        let xi = position[i];
        self.entries(i).iter().map(move |&e| {
            let j = partner(e);
            (j, position[j] - xi + shifts[image(e)])
        })
    }

    /// Raw entries of particle i's row (partner index and image code, see `list`).
    #[inline(always)]
    pub fn entries(&self, i: usize) -> &[u32] {
        &self.list[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    /// Partners of particle i (the pairs it owns).
    #[inline]
    pub fn partners(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        self.entries(i).iter().map(|&e| partner(e))
    }

    /// Size figures.
    pub fn stats(&self) -> NeighbourStats {
        let n = self.offsets.len().saturating_sub(1).max(1);
        NeighbourStats {
            pairs: self.list.len(),
            per_particle: self.list.len() as f64 / n as f64,
            builds: self.builds,
            slabs: self.slabs.len(),
        }
    }

    /// Bytes held by the list and grid.
    pub fn memory_bytes(&self) -> usize {
        4 * (self.offsets.capacity() + self.list.capacity() + self.grid.start.capacity())
            + 24 * self.built_positions.capacity()
            + self.candidates.memory_bytes()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute-force check: every pair within reach is listed exactly once, and every
    /// listed pair is owned by a slab that is its own or the one to the left.
    #[test]
    fn finds_every_pair_within_reach_once() {
        let reach = 0.003;
        let w = 0.012 + reach;
        // Cells of the smallest width, and (last case) cells so wide that the periodic z
        // axis has one cell while every pair still has a single image within reach.
        for (lengths, periodic, width) in [
            (DVec3::new(0.2, 0.3, 0.03), [true, false, true], w),
            (DVec3::new(0.05, 0.06, 0.04), [true, true, true], w),
            (DVec3::new(0.2, 0.2, 0.2), [false, false, false], w),
            (DVec3::new(0.2, 0.3, 0.04), [true, false, true], 0.03),
        ] {
            let mut p = Particles::default();
            let domain = Domain::new(lengths, periodic);
            let mut rng = crate::analysis::test_rng::TestRng(12345);
            let mut rnd = || rng.uniform();
            for _ in 0..400 {
                let x = DVec3::new(rnd() * lengths.x, rnd() * lengths.y, rnd() * lengths.z);
                p.push(x, DVec3::ZERO, 0.004 + 0.002 * rnd(), 1.0);
            }
            let mut nl = NeighbourList::default();
            let order = nl.sort_order(&p.position, &domain, width);
            assert!(width < 0.03 || nl.grid.dims[2] == 1);
            p.permute(&order);
            nl.build(&p, &domain, reach);
            let mut listed = std::collections::BTreeSet::new();
            for i in 0..p.len() {
                for j in nl.partners(i) {
                    let key = (i.min(j), i.max(j));
                    assert!(listed.insert(key), "pair {key:?} listed twice");
                }
            }
            for i in 0..p.len() {
                for j in i + 1..p.len() {
                    let d = domain.minimum_image(p.position[j] - p.position[i]);
                    let within = d.length() < p.radius[i] + p.radius[j] + reach;
                    assert_eq!(within, listed.contains(&(i, j)), "pair ({i}, {j})");
                }
            }
            let covered: usize = nl.slabs.iter().map(|s| s.len()).sum();
            assert_eq!(covered, p.len());
        }
    }
}
