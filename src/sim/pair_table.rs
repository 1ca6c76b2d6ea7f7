//! Per-pair constants of the neighbour list, computed once per list build.
//!
//! A listed pair keeps its two radii and damping masses for the whole life of the list,
//! so its stiffness, elastic limit, softening slope, cutoff and damping coefficient are
//! computed at the build (three square roots and divisions per pair) instead of at every
//! step. The force kernel then needs one square root and one division per pair.

use super::{NeighbourList, Particles, Real};
use crate::model::PairLaw;
use rayon::prelude::*;

/// Rows of the list filled by one parallel task.
const ROWS_PER_TASK: usize = 512;

/// The constants of one listed pair, in the order the force kernel reads them.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PairEntry<T: Real = f64> {
    /// Contact distance r_i + r_j [L].
    pub contact: T,
    /// Stiffness k [E·L].
    pub stiffness: T,
    /// Elastic limit δ_e [L].
    pub elastic_limit: T,
    /// Softening slope k δ_e/(δ_f − δ_e) [E·L]; 0 when the law has no softening branch
    /// for this pair (large pairs, cohesion off).
    pub softening_slope: T,
    /// End of the interaction δ_cut [L] (0 without cohesion).
    pub cutoff: T,
    /// Damping coefficient c [√(Eρ)·L²].
    pub damping: T,
}

impl PairEntry<f64> {
    /// The constants of the pair of radii (`ri`, `rj`) [L] with inverse damping masses
    /// `qi`, `qj` [1/(ρL³)] under `law`.
    pub fn new(law: &PairLaw, ri: f64, rj: f64, qi: f64, qj: f64) -> Self {
        let c = law.constants(ri, rj);
        PairEntry {
            contact: ri + rj,
            stiffness: c.stiffness,
            elastic_limit: c.elastic_limit,
            softening_slope: c.softening_slope,
            cutoff: c.cutoff,
            damping: law.damping(c.stiffness, qi, qj),
        }
    }

    /// The same constants rounded to `U`.
    pub fn cast<U: Real>(&self) -> PairEntry<U> {
        PairEntry {
            contact: U::from_f64(self.contact),
            stiffness: U::from_f64(self.stiffness),
            elastic_limit: U::from_f64(self.elastic_limit),
            softening_slope: U::from_f64(self.softening_slope),
            cutoff: U::from_f64(self.cutoff),
            damping: U::from_f64(self.damping),
        }
    }
}

/// The constants of every entry of a neighbour list, in list order, one array per
/// field (the force kernel streams them with vector loads).
#[derive(Debug, Clone, Default)]
pub struct PairTable<T: Real = f64> {
    /// r_i + r_j [L].
    pub contact: Vec<T>,
    /// k [E·L].
    pub stiffness: Vec<T>,
    /// δ_e [L].
    pub elastic_limit: Vec<T>,
    /// k δ_e/(δ_f − δ_e) [E·L] (0 without a softening branch).
    pub softening_slope: Vec<T>,
    /// δ_cut [L].
    pub cutoff: Vec<T>,
    /// c [√(Eρ)·L²].
    pub damping: Vec<T>,
}

impl<T: Real> PairTable<T> {
    /// Number of entries.
    pub fn len(&self) -> usize {
        self.contact.len()
    }

    /// True without entries.
    pub fn is_empty(&self) -> bool {
        self.contact.is_empty()
    }

    /// The constants of entry `k`.
    pub fn get(&self, k: usize) -> PairEntry<T> {
        PairEntry {
            contact: self.contact[k],
            stiffness: self.stiffness[k],
            elastic_limit: self.elastic_limit[k],
            softening_slope: self.softening_slope[k],
            cutoff: self.cutoff[k],
            damping: self.damping[k],
        }
    }

    fn columns_mut(&mut self) -> [&mut Vec<T>; 6] {
        [
            &mut self.contact,
            &mut self.stiffness,
            &mut self.elastic_limit,
            &mut self.softening_slope,
            &mut self.cutoff,
            &mut self.damping,
        ]
    }

    /// Recomputes the table for `list` (just built for `particles`) under `law`.
    pub fn fill(&mut self, list: &NeighbourList, particles: &Particles, law: &PairLaw) {
        let (r, q) = (&particles.radius, &particles.damping_inv_mass);
        let n = particles.len();
        let len = list.list.len();
        // Every element is overwritten below: resizing in place writes only a grown
        // tail. A growing list gets 1/8 of headroom, which spares a reallocation at every
        // build whose list is a little longer than the last, without the doubling of
        // amortised growth.
        for c in self.columns_mut() {
            if len > c.capacity() {
                c.reserve_exact(len + len / 8 - c.len());
            }
            c.resize(len, T::ZERO);
        }
        // Blocks of whole rows, each filled by one task.
        let mut blocks = Vec::with_capacity(n.div_ceil(ROWS_PER_TASK));
        let [mut c0, mut c1, mut c2, mut c3, mut c4, mut c5] =
            self.columns_mut().map(|c| c.as_mut_slice());
        for lo in (0..n).step_by(ROWS_PER_TASK) {
            let hi = (lo + ROWS_PER_TASK).min(n);
            let k = (list.offsets[hi] - list.offsets[lo]) as usize;
            let block = [
                take_front(&mut c0, k),
                take_front(&mut c1, k),
                take_front(&mut c2, k),
                take_front(&mut c3, k),
                take_front(&mut c4, k),
                take_front(&mut c5, k),
            ];
            blocks.push((lo..hi, block));
        }
        blocks.into_par_iter().for_each(|(rows, block)| {
            let [contact, stiffness, elastic_limit, softening_slope, cutoff, damping] = block;
            let mut k = 0;
            for i in rows {
                for j in list.partners(i) {
                    let e = PairEntry::new(law, r[i], r[j], q[i], q[j]).cast::<T>();
                    contact[k] = e.contact;
                    stiffness[k] = e.stiffness;
                    elastic_limit[k] = e.elastic_limit;
                    softening_slope[k] = e.softening_slope;
                    cutoff[k] = e.cutoff;
                    damping[k] = e.damping;
                    k += 1;
                }
            }
        });
    }

    /// Bytes held.
    pub fn memory_bytes(&self) -> usize {
        std::mem::size_of::<T>()
            * (self.contact.capacity()
                + self.stiffness.capacity()
                + self.elastic_limit.capacity()
                + self.softening_slope.capacity()
                + self.cutoff.capacity()
                + self.damping.capacity())
    }
}

/// Splits the first `k` elements off `slice`.
fn take_front<'a, T>(slice: &mut &'a mut [T], k: usize) -> &'a mut [T] {
    let (head, tail) = std::mem::take(slice).split_at_mut(k);
    *slice = tail;
    head
}
