//! Deterministic parallel reductions: fixed-size chunks summed in index order, so the
//! result is bit-identical for any number of threads.

use rayon::prelude::*;

/// Chunk length of every parallel loop over particles. Fixed (not derived from the
/// thread count) so that chunked reductions give the same bits for any pool size.
pub const CHUNK: usize = 512;

/// Sum of `f(i)` for i in `range`, computed per fixed chunk in parallel, then the chunk
/// sums added sequentially in order.
pub fn chunked_sum<T, F>(range: std::ops::Range<usize>, zero: T, f: F) -> T
where
    T: Copy + Send + Sync + std::ops::Add<Output = T>,
    F: Fn(usize) -> T + Sync,
{
    let start = range.start;
    let len = range.len();
    let chunks = len.div_ceil(CHUNK);
    let partial: Vec<T> = (0..chunks)
        .into_par_iter()
        .map(|c| {
            let lo = start + c * CHUNK;
            let hi = (lo + CHUNK).min(range.end);
            let mut acc = zero;
            for i in lo..hi {
                acc = acc + f(i);
            }
            acc
        })
        .collect();
    partial.into_iter().fold(zero, |a, b| a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_are_identical_across_pools() {
        let f = |i: usize| (i as f64).sin() * 1e-3 + 1.0 / (i as f64 + 1.0);
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let four = rayon::ThreadPoolBuilder::new()
            .num_threads(4)
            .build()
            .unwrap();
        let a = one.install(|| chunked_sum(3..100_003, 0.0, f));
        let b = four.install(|| chunked_sum(3..100_003, 0.0, f));
        assert_eq!(a.to_bits(), b.to_bits());
    }
}
