//! The tangential history of every listed pair (SPEC §2, the full 2022 law), and its
//! transfer from one neighbour list to the next.
//!
//! The history ξ [L] of a pair is stored per list entry, in list order, so the force
//! kernel streams it beside the list. A rebuild sorts the particles anew, wraps their
//! positions into the box and lists the pairs again, possibly in the other particle's
//! row and through another image code; the transfer finds each new entry's old entry
//! exactly, without comparing positions:
//!
//! - particle k of the new order was particle `order[k]` of the old one;
//! - wrapping moved particle i by −w_i box lengths (w_i an integer per axis), so an
//!   old displacement x_j − x_i + s L (image s) is x'_j − x'_i + (s + w_j − w_i) L with
//!   the wrapped positions: the new image of the same pair is s + w_j − w_i;
//! - a pair owned by j in the old list is the old entry (j → i) with the opposite
//!   image and the opposite history (ξ is the displacement of the partner relative to
//!   the owner).
//!
//! Each new row is matched against at most two old rows, in parallel over rows; the
//! result does not depend on the number of threads.

use super::neighbours::{image, partner, IMAGE_SHIFT};
use glam::DVec3;
use rayon::prelude::*;

/// Rows per parallel task of the transfer.
const ROWS_PER_TASK: usize = 2048;

/// The old list's rows, histories and wraps, kept across a rebuild.
#[derive(Debug, Default)]
pub struct HistoryTransfer {
    /// Row offsets of the old list.
    pub offsets: Vec<u32>,
    /// Entries of the old list (partner and image code).
    pub list: Vec<u32>,
    /// Histories of the old list's entries [L].
    pub history: Vec<DVec3>,
    /// How many box lengths each old particle was moved back by the wrap, per axis.
    pub wraps: Vec<[i8; 3]>,
}

/// Image code of the offsets `k` (each in −1..=1), or None when one is outside.
#[inline(always)]
fn code_of(k: [i32; 3]) -> Option<u32> {
    if k.iter().all(|c| (-1..=1).contains(c)) {
        Some((9 * (k[0] + 1) + 3 * (k[1] + 1) + (k[2] + 1)) as u32)
    } else {
        None
    }
}

/// The offsets of an image code.
#[inline(always)]
fn offsets_of(code: usize) -> [i32; 3] {
    [
        (code / 9) as i32 - 1,
        ((code / 3) % 3) as i32 - 1,
        (code % 3) as i32 - 1,
    ]
}

impl HistoryTransfer {
    /// The history of row `i`'s entry with partner `j` and image `code` in the old list,
    /// if it is listed.
    #[inline(always)]
    fn find(&self, i: usize, j: usize, code: u32) -> Option<DVec3> {
        let (lo, hi) = (self.offsets[i] as usize, self.offsets[i + 1] as usize);
        let wanted = j as u32 | (code << IMAGE_SHIFT);
        (lo..hi)
            .find(|&e| self.list[e] == wanted)
            .map(|e| self.history[e])
    }

    /// The histories of the new list (`offsets`, `list`, for the particles in the new
    /// order `order`: new k = old `order[k]`), in its entry order; pairs that were not
    /// listed before start from zero.
    pub fn carry_over(&self, order: &[usize], offsets: &[u32], list: &[u32]) -> Vec<DVec3> {
        let rows = offsets.len().saturating_sub(1);
        let chunks: Vec<Vec<DVec3>> = (0..rows.div_ceil(ROWS_PER_TASK))
            .into_par_iter()
            .map(|c| {
                let (r0, r1) = (c * ROWS_PER_TASK, ((c + 1) * ROWS_PER_TASK).min(rows));
                let mut out = Vec::with_capacity((offsets[r1] - offsets[r0]) as usize);
                for k in r0..r1 {
                    let i = order[k];
                    for &e in &list[offsets[k] as usize..offsets[k + 1] as usize] {
                        out.push(self.old_history(i, order[partner(e)], image(e)));
                    }
                }
                out
            })
            .collect();
        chunks.concat()
    }

    /// The old history of the pair (old particles `i` → `j`) that the new list holds
    /// with image `code`.
    #[inline(always)]
    fn old_history(&self, i: usize, j: usize, code: usize) -> DVec3 {
        let new = offsets_of(code);
        let (wi, wj) = (self.wraps[i], self.wraps[j]);
        let old: [i32; 3] = std::array::from_fn(|a| new[a] - (wj[a] as i32 - wi[a] as i32));
        if let Some(h) = code_of(old).and_then(|c| self.find(i, j, c)) {
            return h;
        }
        let reversed = old.map(|k| -k);
        match code_of(reversed).and_then(|c| self.find(j, i, c)) {
            Some(h) => -h,
            None => DVec3::ZERO,
        }
    }
}

/// How many box lengths the wrap moved `before` to `after` on each axis (`lengths`:
/// the box lengths [L]), as `after = before − w L`.
#[inline]
pub fn wrap_count(before: DVec3, after: DVec3, lengths: DVec3) -> [i8; 3] {
    std::array::from_fn(|a| ((before[a] - after[a]) / lengths[a]).round() as i8)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(j: u32, k: [i32; 3]) -> u32 {
        j | (code_of(k).unwrap() << IMAGE_SHIFT)
    }

    /// Three old particles, 0 owning (0 → 1, image (0,0,0)) and (0 → 2, image
    /// (−1,0,0)). After the rebuild the order is reversed (new 0 = old 2, new 1 = old 1,
    /// new 2 = old 0), old particle 2 was wrapped by one length along x, and the pair
    /// (0, 2) is now owned by old 2: its history comes back negated with the image
    /// corrected for the wrap; (0, 1) keeps its own; a new pair starts at zero.
    #[test]
    fn histories_follow_their_pairs_through_reorder_wrap_and_ownership() {
        let h01 = DVec3::new(1.0, 2.0, 3.0);
        let h02 = DVec3::new(-4.0, 5.0, 0.5);
        let t = HistoryTransfer {
            offsets: vec![0, 2, 2, 2],
            list: vec![entry(1, [0, 0, 0]), entry(2, [-1, 0, 0])],
            history: vec![h01, h02],
            wraps: vec![[0, 0, 0], [0, 0, 0], [1, 0, 0]],
        };
        let order = [2, 1, 0];
        // New rows: new 0 (old 2) owns (→ new 2 = old 0) with the image the pair has
        // now: old d(0→2) = x2 − x0 − L; x2 = x2' + L, so d(0→2) = x2' − x0 and
        // d(2→0) = x0 − x2' (image 0). New 2 (old 0) owns (→ new 1 = old 1), and a new
        // pair (new 1 → new 0).
        let offsets = [0, 1, 2, 3];
        let list = [
            entry(2, [0, 0, 0]),
            entry(0, [0, 0, 1]),
            entry(1, [0, 0, 0]),
        ];
        let out = t.carry_over(&order, &offsets, &list);
        assert_eq!(out, vec![-h02, DVec3::ZERO, h01]);
    }

    /// The wrap count of a position moved back by whole box lengths.
    #[test]
    fn wrap_counts_are_whole_lengths() {
        let l = DVec3::new(1.0, 2.0, 0.03);
        let before = DVec3::new(1.2, 0.5, -0.01);
        let after = DVec3::new(0.2, 0.5, 0.02);
        assert_eq!(wrap_count(before, after, l), [1, 0, -1]);
    }
}
