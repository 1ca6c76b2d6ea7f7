//! Pair forces over the neighbour list, and the quantities derived from the same sums
//! (pair potential energy, virial stress).

use super::pair_block::{gather, scatter, BlockRows, Gathered, PairSources, Quad, SharedQuads};
use super::{chunked_sum, has_avx512, Domain, NeighbourList, Particles};
use crate::model::{LawVisitor, NormalLaw, PairConstants, PairEntry, PairLaw, Real};
use glam::DMat3;
use rayon::prelude::*;

/// Pairs handled per block of the force kernel: enough for the arithmetic loop to run
/// at full vector width, small enough for the block's scratch to stay in L1.
const BLOCK: usize = 256;

/// Computes the total pair force on every particle into `accumulator` (one padded quad
/// per particle, [E·L²]; the caller copies it out): each listed pair once (Newton's
/// third law), slabs of one parity in parallel, then the other. Every particle's force
/// is summed in an order fixed by the list, so the result does not depend on the number
/// of threads (nor on the vector width of the machine: the arithmetic is IEEE-exact
/// operation by operation, without fused multiply-adds). Each pair's constants come
/// from `law` and the pair's radii and damping masses ([`PairEntry::from_sums`],
/// computed in f64 and rounded to T). The caller keeps
/// `accumulator` between calls (each call allocates only its per-slab power sums), and
/// sets `zeroed` when it holds only zeros (the caller's copy-out leaves it so, which
/// spares a pass over it here; resizing keeps it so); otherwise it is cleared first.
///
/// With `POWER` it also returns the power the pair dashpots dissipate, Σ_pairs c v_N²
/// [E·L²·√(E/ρ)] with the velocities the forces see (summed per slab in list order, the
/// slabs in index order: the same bits for any number of threads); without it, 0, and
/// the kernel is unchanged (the flag is a compile-time constant).
///
/// Each slab is done in blocks of whole rows: gather the pairs' displacements,
/// relative velocities and radius and mass sums ([`gather`]), compute every pair's
/// constants and force in loops the
/// compiler vectorises (no dependency between pairs, so the square roots and divisions
/// pipeline), then scatter the forces in list order ([`scatter`]).
pub fn compute_forces<T: Real, const POWER: bool>(
    particles: &Particles,
    accumulator: &mut Vec<Quad>,
    neighbours: &NeighbourList,
    radius_mass: &[[f64; 2]],
    law: &PairLaw,
    domain: &Domain,
    zeroed: bool,
) -> f64 {
    let pos = &particles.position;
    // The list's partner indices are below the particle count of its build (only
    // `NeighbourList::build` writes it) and its image codes below 27: the block
    // gather and scatter read through them unchecked.
    assert_eq!(
        neighbours.offsets.len(),
        pos.len() + 1,
        "neighbour list built for another particle count"
    );
    accumulator.resize(pos.len(), Quad::default());
    if !zeroed {
        accumulator
            .par_iter_mut()
            .for_each(|f| *f = Quad::default());
    }
    let out = SharedQuads(accumulator.as_mut_ptr());
    let slabs = &neighbours.slabs;
    let shifts = domain.image_shifts().map(Quad::from);
    let sources = PairSources {
        pos,
        vel: &particles.velocity,
        radius_mass,
        shifts: &shifts,
    };
    let (offsets, list) = (&neighbours.offsets[..], &neighbours.list[..]);
    let avx512 = has_avx512();
    let run_slab = |range: &std::ops::Range<usize>| -> f64 {
        SCRATCH.with_borrow_mut(|scratch| {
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
                // SAFETY: the list was built for these particles (checked above).
                unsafe { gather(block, sources, scratch, avx512) };
                block_forces::<T>(scratch, e1 - e0, law);
                if POWER {
                    power += damping_power::<T>(scratch, e1 - e0, law);
                }
                // SAFETY: as above; the block's rows lie in this slab and their partners in
                // this slab or the next one, and slabs processed concurrently are two apart,
                // so no other thread touches them.
                unsafe { scatter(block, &scratch.f, out, avx512) };
                i0 = i1;
            }
            power
        })
    };
    let power = if slabs.len() < 2 {
        slabs.iter().map(run_slab).sum()
    } else {
        let mut power = 0.0;
        for parity in 0..2 {
            let per_slab: Vec<f64> = slabs
                .par_iter()
                .skip(parity)
                .step_by(2)
                // One slab per task: rayon's adaptive split would otherwise hand each
                // thread runs of several slabs, whose end leaves one thread idle while
                // the other finishes its run (the scheduling only: the same bits).
                .with_max_len(1)
                .map(run_slab)
                .collect();
            power += per_slab.iter().sum::<f64>();
        }
        power
    };
    power
}

/// Σ c v_N² over the block's `n` pairs within range (gap ≤ δ_cut), from the gathered
/// geometry: c·vdot²/|d|² [E·L²·√(E/ρ)], summed in list order in f64.
fn damping_power<T: Real>(s: &Gathered, n: usize, law: &PairLaw) -> f64 {
    let mut sum = 0.0;
    for k in 0..n {
        let c: PairEntry<T> = gathered_constants(s, k, law);
        let (dist2, vdot): (T, T) = pair_geometry(s.d[k], s.v[k]);
        let gap = dist2.max(T::MIN_POSITIVE).sqrt() - c.contact;
        if gap <= c.cutoff {
            sum += (c.damping * vdot * vdot / dist2.max(T::MIN_POSITIVE)).to_f64();
        }
    }
    sum
}

/// The constants of the block's k-th pair, from its gathered radius and mass sums.
#[inline(always)]
fn gathered_constants<T: Real>(s: &Gathered, k: usize, law: &PairLaw) -> PairEntry<T> {
    PairEntry::from_sums(law, s.d[k].0[3], s.r_eff[k], s.v[k].0[3]).cast()
}

thread_local! {
    /// Each worker thread's block scratch, kept between blocks and steps.
    static SCRATCH: std::cell::RefCell<Gathered> = std::cell::RefCell::new(Gathered::default());
}

/// Fills `scratch.f`, the force on i of each of the block's `n` pairs, with the widest
/// vector instructions the machine has. Every variant performs the same IEEE
/// operations, so the results are identical.
fn block_forces<T: Real>(scratch: &mut Gathered, n: usize, law: &PairLaw) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the feature was just detected.
            return unsafe { block_forces_avx512::<T>(scratch, n, law) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the feature was just detected.
            return unsafe { block_forces_avx2::<T>(scratch, n, law) };
        }
    }
    block_forces_of_law::<T>(scratch, n, law)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn block_forces_avx512<T: Real>(s: &mut Gathered, n: usize, law: &PairLaw) {
    block_forces_of_law::<T>(s, n, law)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn block_forces_avx2<T: Real>(s: &mut Gathered, n: usize, law: &PairLaw) {
    block_forces_of_law::<T>(s, n, law)
}

/// The block's forces under the law `law.variant()` names (one branch-free loop per
/// law).
#[inline(always)]
fn block_forces_of_law<T: Real>(s: &mut Gathered, n: usize, law: &PairLaw) {
    /// [`block_forces_portable`] for the law the variant names.
    struct BlockForces<'a, T>(
        &'a mut Gathered,
        usize,
        &'a PairLaw,
        std::marker::PhantomData<T>,
    );
    impl<T: Real> LawVisitor for BlockForces<'_, T> {
        type Output = ();
        #[inline(always)]
        fn visit<L: NormalLaw>(self) {
            block_forces_portable::<T, L>(self.0, self.1, self.2)
        }
    }
    law.variant()
        .dispatch(BlockForces::<T>(s, n, law, std::marker::PhantomData))
}

#[inline(always)]
fn block_forces_portable<T: Real, L: NormalLaw>(s: &mut Gathered, n: usize, law: &PairLaw) {
    let df = T::from_f64(law.fracture_distance);
    let law = *law;
    let (d, v, r_eff, f) = (&s.d[..n], &s.v[..n], &s.r_eff[..n], &mut s.f[..n]);
    for k in 0..n {
        let (contact, inv_mass_sum) = (d[k].0[3], v[k].0[3]);
        let c = PairEntry::from_sums_for::<L>(&law, contact, r_eff[k], inv_mass_sum).cast::<T>();
        let (dist2, vdot) = pair_geometry(d[k], v[k]);
        let scale = c.force_scale(dist2, vdot, df);
        // The force on i, s·d, each component rounded to T as the arithmetic is.
        let [x, y, z, _] = d[k].0;
        let component = |x: f64| (scale * T::from_f64(x)).to_f64();
        f[k] = Quad([component(x), component(y), component(z), 0.0]);
    }
}

/// |d|² and (v_j − v_i)·d of a gathered pair, computed in f64 in glam's order (x, then
/// y, then z) and rounded to T.
#[inline(always)]
pub(super) fn pair_geometry<T: Real>(d: Quad, v: Quad) -> (T, T) {
    let ([x, y, z, _], [vx, vy, vz, _]) = (d.0, v.0);
    (
        T::from_f64(x * x + y * y + z * z),
        T::from_f64(vx * x + vy * y + vz * z),
    )
}

/// Σ over every list entry of `f(gap, constants)`, the pair's current gap δ [L] and its
/// constants under `law`: each particle's row in list order, the rows in fixed chunks
/// (the same bits for any number of threads).
fn sum_over_entries<T>(
    particles: &Particles,
    neighbours: &NeighbourList,
    law: &PairLaw,
    domain: &Domain,
    zero: T,
    f: impl Fn(f64, PairConstants) -> T + Sync,
) -> T
where
    T: Copy + Send + Sync + std::ops::Add<Output = T>,
{
    let p = particles;
    let shifts = domain.image_shifts();
    chunked_sum(0..p.len(), zero, |i| {
        let mut acc = zero;
        for (j, d) in neighbours.partner_displacements(i, &p.position, &shifts) {
            let gap = d.length() - p.radius[i] - p.radius[j];
            acc = acc + f(gap, law.constants(p.radius[i], p.radius[j]));
        }
        acc
    })
}

/// Total pair potential energy Σ_pairs U(δ) [E·L³] (each listed image of a pair).
pub fn pair_potential_energy(
    particles: &Particles,
    neighbours: &NeighbourList,
    law: &PairLaw,
    domain: &Domain,
) -> f64 {
    sum_over_entries(particles, neighbours, law, domain, 0.0, |gap, c| {
        c.potential(gap)
    })
}

/// Fraction of the list's entries whose pair is within its interaction range now
/// (gap ≤ δ_cut) [-]; the rest are in the skin and cost the force kernel without
/// contributing.
pub fn interacting_fraction(
    particles: &Particles,
    neighbours: &NeighbourList,
    law: &PairLaw,
    domain: &Domain,
) -> f64 {
    let count = sum_over_entries(particles, neighbours, law, domain, 0usize, |gap, c| {
        (gap <= c.cutoff) as usize
    });
    count as f64 / neighbours.stats().pairs.max(1) as f64
}

/// Contact (virial) stress of the elastic pair forces over `volume`, tension positive \[E\]:
/// σ = −(1/V) Σ_pairs f_j ⊗ r_ij, with r_ij = x_j − x_i and f_j the force on j from i.
/// Damping and kinetic terms are left out: this is the quasi-static stress of a packing
/// at rest.
pub fn virial_stress(
    particles: &Particles,
    neighbours: &NeighbourList,
    law: &PairLaw,
    domain: &Domain,
    volume: f64,
) -> DMat3 {
    let p = particles;
    let shifts = domain.image_shifts();
    let sum = chunked_sum(0..p.len(), DMat3::ZERO, |i| {
        let mut s = DMat3::ZERO;
        for (j, d) in neighbours.partner_displacements(i, &p.position, &shifts) {
            let dist = d.length();
            let gap = dist - p.radius[i] - p.radius[j];
            let f_n = law.constants(p.radius[i], p.radius[j]).force(gap);
            if f_n != 0.0 {
                // Force on j from i is −F_N n (attraction pulls j towards i).
                let n = d / dist;
                let f_j = -f_n * n;
                s += DMat3::from_cols(f_j * d.x, f_j * d.y, f_j * d.z);
            }
        }
        s
    });
    // Each pair appears once. A repulsive contact pushes j along +r, so f_j ⊗ r is
    // positive and the (compressive) stress negative.
    sum * (-1.0 / volume)
}
