//! Pair forces, torques and tangential histories under the full 2022 law (ν < 1/4):
//! the normal force of [`super::forces`] plus the tangential spring, dashpot and cap of
//! [`crate::model::TangentialConstants::evaluate`], over the same half list and slabs.
//!
//! Each listed pair once: the force on i and its opposite on j, the spin force
//! G = n × F_t on both (see `model/tangential_law.rs`), and, when the step advances,
//! the pair's new history written in place (each entry belongs to its owner's row, so
//! to one slab). Slabs of one parity run in parallel, then the other; every particle's
//! sums run in list order, so the bits do not depend on the number of threads. The
//! arithmetic is f64 whatever the configured precision (`integration.precision =
//! "mixed"` is refused with this law).

use super::forces::pair_geometry;
use super::neighbours::partner;
use super::pair_block::{gather, BlockRows, Gathered, PairSources, Quad, SharedQuads};
use super::{has_avx512, Domain, NeighbourList};
use crate::model::{LawVisitor, NormalLaw, PairEntry, PairLaw};
use glam::DVec3;
use rayon::prelude::*;

/// Pairs per block (as the normal kernel's).
const BLOCK: usize = 256;

/// Per-entry histories or per-particle spin forces, written by one slab worker at a
/// time (see [`compute_tangential_forces`]).
#[derive(Clone, Copy)]
struct SharedHistory(*mut DVec3);
unsafe impl Send for SharedHistory {}
unsafe impl Sync for SharedHistory {}

/// What the kernel reads of the particles.
#[derive(Clone, Copy)]
pub struct TangentialSources<'a> {
    /// Positions [L].
    pub position: &'a [DVec3],
    /// Velocities [√(E/ρ)].
    pub velocity: &'a [DVec3],
    /// Spins u = r ω [√(E/ρ)].
    pub spin: &'a [DVec3],
    /// Radius and inverse damping mass of each particle [L, 1/(ρL³)].
    pub radius_mass: &'a [[f64; 2]],
}

/// What the kernel writes.
pub struct TangentialTargets<'a> {
    /// Force accumulator, one quad per particle [E·L²] (zero on entry).
    pub forces: &'a mut Vec<Quad>,
    /// Spin forces G = Σ n × F_t, one per particle [E·L²] (zero on entry).
    pub spin_forces: &'a mut [DVec3],
    /// Each list entry's history ξ [L]: read, and with `ADVANCE` replaced by the new one.
    pub history: &'a mut [DVec3],
}

/// A worker's block scratch beyond the normal kernel's [`Gathered`]: the pairs' spin
/// sums in, their spin forces out (the histories are read and written in place).
#[derive(Default)]
struct TangentialScratch {
    /// The normal kernel's gather (displacements, relative velocities, sums) and the
    /// forces on i.
    normal: Gathered,
    /// u_i + u_j of each pair [√(E/ρ)].
    spin_sum: Vec<DVec3>,
    /// n × F_t of each pair [E·L²].
    spin_force: Vec<DVec3>,
}

impl TangentialScratch {
    fn reserve(&mut self, n: usize) {
        if self.spin_sum.len() < n {
            self.spin_sum.resize(n, DVec3::ZERO);
            self.spin_force.resize(n, DVec3::ZERO);
        }
    }
}

thread_local! {
    /// Each worker thread's block scratch, kept between blocks and steps.
    static SCRATCH: std::cell::RefCell<TangentialScratch> =
        std::cell::RefCell::new(TangentialScratch::default());
}

/// Adds every listed pair's force and spin force into the targets (both zero on entry)
/// and, with `ADVANCE`, advances every pair's history by the time step `dt`
/// [L/√(E/ρ)] (without it the histories are read only: the evaluation at the start of a
/// run or after a change of law). With `POWER` it returns the power the pairs take out
/// of the particles' motion that they do not store: Σ c_n v_N² + the tangential part of
/// [`crate::model::TangentialPair::dissipated_power`] [E·L²·√(E/ρ)]; else 0.
///
/// Each slab is done in blocks of whole rows, as the normal kernel: the normal gather
/// plus the pairs' spin sums and histories, every pair's forces in one branch-free loop,
/// then the scatters in list order (forces opposite on j, spin forces the same on both).
pub fn compute_tangential_forces<const POWER: bool, const ADVANCE: bool>(
    particles: TangentialSources,
    targets: TangentialTargets,
    neighbours: &NeighbourList,
    law: &PairLaw,
    domain: &Domain,
    dt: f64,
) -> f64 {
    let p = particles;
    let n = p.position.len();
    assert_eq!(
        neighbours.offsets.len(),
        n + 1,
        "neighbour list built for another particle count"
    );
    assert_eq!(
        targets.history.len(),
        neighbours.list.len(),
        "one history per entry"
    );
    assert!(
        p.spin.len() == n && targets.spin_forces.len() == n,
        "one spin per particle"
    );
    targets.forces.resize(n, Quad::default());
    let out_f = SharedQuads(targets.forces.as_mut_ptr());
    let out_g = SharedHistory(targets.spin_forces.as_mut_ptr());
    let hist = SharedHistory(targets.history.as_mut_ptr());
    let shifts = domain.image_shifts().map(Quad::from);
    let sources = PairSources {
        pos: p.position,
        vel: p.velocity,
        radius_mass: p.radius_mass,
        shifts: &shifts,
    };
    let (offsets, list, spin) = (&neighbours.offsets[..], &neighbours.list[..], p.spin);
    let step = if ADVANCE { dt } else { 0.0 };
    let avx512 = has_avx512();
    let run_slab = |range: &std::ops::Range<usize>| -> f64 {
        let (out_f, out_g, hist) = (out_f, out_g, hist);
        SCRATCH.with_borrow_mut(|s| {
            let mut power = 0.0;
            let mut i0 = range.start;
            while i0 < range.end {
                let e0 = offsets[i0] as usize;
                let mut i1 = i0 + 1;
                while i1 < range.end && offsets[i1 + 1] as usize - e0 <= BLOCK {
                    i1 += 1;
                }
                let e1 = offsets[i1] as usize;
                let block = BlockRows {
                    start: i0,
                    end: i1,
                    offsets,
                    list,
                };
                let m = e1 - e0;
                s.reserve(m);
                // SAFETY: the list was built for these particles (checked above); the
                // block's entries e0..e1 belong to rows of this slab, whose histories no
                // other worker touches meanwhile.
                unsafe {
                    gather(block, sources, &mut s.normal, avx512);
                    for r in block.start..block.end {
                        let (lo, hi) = (offsets[r] as usize, offsets[r + 1] as usize);
                        for (k, &entry) in (lo - e0..).zip(&list[lo..hi]) {
                            *s.spin_sum.get_unchecked_mut(k) =
                                spin[r] + *spin.get_unchecked(partner(entry));
                        }
                    }
                }
                // SAFETY: as above.
                let history = unsafe { std::slice::from_raw_parts_mut(hist.0.add(e0), m) };
                power += block_tangential::<POWER, ADVANCE>(s, history, law, step);
                // SAFETY: as the normal kernel's scatter: the block's rows lie in this
                // slab and their partners in this slab or the next, and slabs processed
                // concurrently are two apart.
                unsafe { scatter_both(block, &s.normal.f, &s.spin_force, out_f, out_g) };
                i0 = i1;
            }
            power
        })
    };
    let slabs = &neighbours.slabs;
    if slabs.len() < 2 {
        return slabs.iter().map(run_slab).sum();
    }
    let mut power = 0.0;
    for parity in 0..2 {
        let per_slab: Vec<f64> = slabs
            .par_iter()
            .skip(parity)
            .step_by(2)
            .with_max_len(1)
            .map(run_slab)
            .collect();
        power += per_slab.iter().sum::<f64>();
    }
    power
}

/// Every pair of the block (one per entry of `history`, the block's histories, read
/// and, with `ADVANCE`, replaced): the force on i into `s.normal.f`, n × F_t into
/// `s.spin_force`; returns the block's dissipated power with `POWER` (0 otherwise).
/// The widest vector instructions the machine has; every variant performs the same
/// IEEE operations.
fn block_tangential<const POWER: bool, const ADVANCE: bool>(
    s: &mut TangentialScratch,
    history: &mut [DVec3],
    law: &PairLaw,
    dt: f64,
) -> f64 {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the feature was just detected.
            return unsafe { block_tangential_avx512::<POWER, ADVANCE>(s, history, law, dt) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the feature was just detected.
            return unsafe { block_tangential_avx2::<POWER, ADVANCE>(s, history, law, dt) };
        }
    }
    block_tangential_of_law::<POWER, ADVANCE>(s, history, law, dt)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn block_tangential_avx512<const POWER: bool, const ADVANCE: bool>(
    s: &mut TangentialScratch,
    history: &mut [DVec3],
    law: &PairLaw,
    dt: f64,
) -> f64 {
    block_tangential_of_law::<POWER, ADVANCE>(s, history, law, dt)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn block_tangential_avx2<const POWER: bool, const ADVANCE: bool>(
    s: &mut TangentialScratch,
    history: &mut [DVec3],
    law: &PairLaw,
    dt: f64,
) -> f64 {
    block_tangential_of_law::<POWER, ADVANCE>(s, history, law, dt)
}

/// The block under the law `law.variant()` names (one branch-free loop per law).
#[inline(always)]
fn block_tangential_of_law<const POWER: bool, const ADVANCE: bool>(
    s: &mut TangentialScratch,
    history: &mut [DVec3],
    law: &PairLaw,
    dt: f64,
) -> f64 {
    /// [`block_tangential_portable`] for the law the variant names.
    struct Block<'a, const POWER: bool, const ADVANCE: bool> {
        s: &'a mut TangentialScratch,
        history: &'a mut [DVec3],
        law: &'a PairLaw,
        dt: f64,
    }
    impl<const POWER: bool, const ADVANCE: bool> LawVisitor for Block<'_, POWER, ADVANCE> {
        type Output = f64;
        #[inline(always)]
        fn visit<L: NormalLaw>(self) -> f64 {
            block_tangential_portable::<POWER, ADVANCE, L>(self.s, self.history, self.law, self.dt)
        }
    }
    law.variant().dispatch(Block::<POWER, ADVANCE> {
        s,
        history,
        law,
        dt,
    })
}

#[inline(always)]
fn block_tangential_portable<const POWER: bool, const ADVANCE: bool, L: NormalLaw>(
    s: &mut TangentialScratch,
    h: &mut [DVec3],
    law: &PairLaw,
    dt: f64,
) -> f64 {
    let n = h.len();
    let law = *law;
    let df = law.fracture_distance;
    let g = &mut s.normal;
    let (d, v, r_eff, f) = (&g.d[..n], &g.v[..n], &g.r_eff[..n], &mut g.f[..n]);
    let (w, gf) = (&s.spin_sum[..n], &mut s.spin_force[..n]);
    let mut power = 0.0;
    for k in 0..n {
        let (contact, inv_mass_sum) = (d[k].0[3], v[k].0[3]);
        let c = PairEntry::from_sums_for::<L>(&law, contact, r_eff[k], inv_mass_sum);
        let (dist2, vdot): (f64, f64) = pair_geometry(d[k], v[k]);
        let (scale, inv_dist, gap) = c.force_terms(dist2, vdot, df);
        let dk = d[k].xyz();
        let t = law.tangential_of(c.stiffness, c.damping, contact);
        let pair = t.evaluate(dk * inv_dist, gap, c.cutoff, v[k].xyz(), w[k], h[k], dt);
        let force = scale * dk + pair.force;
        f[k] = Quad([force.x, force.y, force.z, 0.0]);
        gf[k] = pair.spin_force;
        if POWER {
            if gap <= c.cutoff {
                power += c.damping * vdot * vdot / dist2;
            }
            power += pair.dissipated_power(t.stiffness, h[k], dt);
        }
        if ADVANCE {
            h[k] = pair.history;
        }
    }
    power
}

/// Adds each entry's force `f[k]` (on i; its opposite on j) into `forces` and its spin
/// force `g[k]` (the same on both) into `spin_forces`, in list order: the row's sums
/// start from zero, entry by entry, and are added to row i's totals after the row's
/// partners have been updated (the order of the normal kernel's `scatter`, whose
/// bits the forces keep).
///
/// # Safety
/// As the normal kernel's `scatter`: `forces` and `spin_forces` have an element per particle, no other
/// thread touches the block's rows or partners meanwhile.
unsafe fn scatter_both(
    block: BlockRows,
    f: &[Quad],
    g: &[DVec3],
    forces: SharedQuads,
    spin_forces: SharedHistory,
) {
    let (out_f, out_g) = (forces.0, spin_forces.0);
    let first = block.offsets[block.start] as usize;
    for i in block.start..block.end {
        let mut fi = [0.0f64; 4];
        let mut gi = DVec3::ZERO;
        for e in block.offsets[i] as usize..block.offsets[i + 1] as usize {
            let k = e - first;
            let j = partner(block.list[e]);
            let fk = f.get_unchecked(k).0;
            let oj = &mut (*out_f.add(j)).0;
            for c in 0..4 {
                fi[c] += fk[c];
                oj[c] -= fk[c];
            }
            let gk = *g.get_unchecked(k);
            gi += gk;
            *out_g.add(j) += gk;
        }
        let oi = &mut (*out_f.add(i)).0;
        for c in 0..4 {
            oi[c] += fi[c];
        }
        *out_g.add(i) += gi;
    }
}

/// Σ over the listed pairs of the tangential springs' energy ½ k_t |ξ|² [E·L³], rows in
/// fixed chunks (the same bits for any number of threads).
pub fn tangential_energy(
    neighbours: &NeighbourList,
    history: &[DVec3],
    radius_mass: &[[f64; 2]],
    law: &PairLaw,
) -> f64 {
    super::chunked_sum(0..neighbours.offsets.len().saturating_sub(1), 0.0, |i| {
        let [ri, qi] = radius_mass[i];
        let mut sum = 0.0;
        for e in neighbours.offsets[i] as usize..neighbours.offsets[i + 1] as usize {
            let [rj, qj] = radius_mass[partner(neighbours.list[e])];
            let t = law.tangential_constants(ri + rj, ri.min(rj), qi + qj);
            sum += t.energy(history[e]);
        }
        sum
    })
}
