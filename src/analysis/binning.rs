//! Uniform one-dimensional bins along the vertical axis.
//!
//! A [`Bins`] value describes `count` equal-width bins covering `[lo, hi]`.
//! Bins are half-open, `[edge(k), edge(k + 1))`, except that `y == hi` is
//! assigned to the last bin so that a closed range `[lo, hi]` is fully
//! covered. The unit of `lo`/`hi` is whatever the caller bins in: a height
//! in L, or a normalised height y/H (dimensionless, see
//! [`Bins::normalised`]).

/// `count` equal-width bins covering `[lo, hi]` (units of the binned
/// coordinate: L for raw heights, dimensionless for y/H).
///
/// The fields are public for convenience; a value is *valid* when `lo` and
/// `hi` are finite, `hi > lo` and `count >= 1` (see [`Bins::is_valid`]).
/// Every method is total: on invalid bins, [`Bins::index_of`] returns
/// `None` and the geometric accessors return non-finite or degenerate
/// values instead of panicking.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bins {
    /// Lower edge of the first bin (same unit as the binned coordinate).
    pub lo: f64,
    /// Upper edge of the last bin (same unit as the binned coordinate).
    pub hi: f64,
    /// Number of bins (≥ 1 for a valid value).
    pub count: usize,
}

impl Bins {
    /// Bins over `[lo, hi]`, or `None` when the range is not finite, empty
    /// or inverted, or when `count == 0`.
    pub fn new(lo: f64, hi: f64, count: usize) -> Option<Bins> {
        let b = Bins { lo, hi, count };
        b.is_valid().then_some(b)
    }

    /// `count` bins over the normalised height range `[0, 1]` (y/H,
    /// dimensionless). `count` is raised to 1 if zero.
    pub fn normalised(count: usize) -> Bins {
        Bins {
            lo: 0.0,
            hi: 1.0,
            count: count.max(1),
        }
    }

    /// `true` when `lo`, `hi` are finite, `hi > lo` and `count >= 1`.
    pub fn is_valid(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite() && self.hi > self.lo && self.count >= 1
    }

    /// Width of one bin, `(hi − lo) / count` (unit of the coordinate).
    /// Infinite when `count == 0`.
    pub fn width(&self) -> f64 {
        (self.hi - self.lo) / self.count as f64
    }

    /// Centre of bin `k`, `lo + (k + ½)·width` (unit of the coordinate).
    /// `k` is not range-checked: `k >= count` gives a point above `hi`.
    pub fn centre(&self, k: usize) -> f64 {
        self.lo + (self.hi - self.lo) * ((k as f64 + 0.5) / self.count as f64)
    }

    /// Edge `k` for `k` in `0..=count`: `edge(0) == lo`, `edge(count) == hi`
    /// exactly (unit of the coordinate). Values `k > count` extrapolate.
    pub fn edge(&self, k: usize) -> f64 {
        if k == self.count {
            self.hi
        } else {
            self.lo + (self.hi - self.lo) * (k as f64 / self.count as f64)
        }
    }

    /// Index of the bin containing `y`: bins are half-open `[edge(k),
    /// edge(k+1))`, and `y == hi` goes to the last bin. `None` when `y` is
    /// outside `[lo, hi]`, is NaN, or the bins are invalid.
    ///
    /// The index is `floor((y − lo)/(hi − lo) · count)`, clamped to
    /// `count − 1`; a `y` within round-off of an interior edge may land in
    /// either neighbour.
    pub fn index_of(&self, y: f64) -> Option<usize> {
        if !(self.is_valid() && y >= self.lo && y <= self.hi) {
            return None;
        }
        let t = (y - self.lo) / (self.hi - self.lo) * self.count as f64;
        // `t` is finite and ≥ 0 here; the cast saturates and the clamp
        // handles `y == hi` and round-off just below it.
        Some((t.floor() as usize).min(self.count - 1))
    }

    /// Range of bin indices `[first, last]` overlapped by the closed
    /// interval `[a, b]` (after clipping to `[lo, hi]`), or `None` when the
    /// interval misses the bins entirely, is inverted, or is NaN.
    pub fn index_range(&self, a: f64, b: f64) -> Option<(usize, usize)> {
        // Written positively so that NaN endpoints fail the test.
        let overlaps = self.is_valid() && a <= b && b >= self.lo && a <= self.hi;
        if !overlaps {
            return None;
        }
        let first = self.index_of(a.max(self.lo))?;
        let last = self.index_of(b.min(self.hi))?;
        Some((first, last))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Bin geometry is a handful of flops on values of order 1, so results are
    // exact to a few ulp: 1e-15 absolute is a safe bound.
    const EPS: f64 = 1e-15;

    #[test]
    fn geometry() {
        let b = Bins::new(0.0, 1.0, 4).expect("valid");
        assert!((b.width() - 0.25).abs() < EPS);
        assert!((b.centre(0) - 0.125).abs() < EPS);
        assert!((b.centre(3) - 0.875).abs() < EPS);
        assert_eq!(b.edge(0), 0.0);
        assert_eq!(b.edge(4), 1.0);
        assert!((b.edge(2) - 0.5).abs() < EPS);
    }

    #[test]
    fn index_half_open_and_top_edge() {
        let b = Bins::new(-1.0, 1.0, 4).expect("valid");
        assert_eq!(b.index_of(-1.0), Some(0));
        assert_eq!(b.index_of(-0.5), Some(1)); // lower edge belongs to the bin above
        assert_eq!(b.index_of(0.49), Some(2));
        assert_eq!(b.index_of(1.0), Some(3)); // y == hi goes to the last bin
        assert_eq!(b.index_of(1.0 + 1e-12), None);
        assert_eq!(b.index_of(-1.0 - 1e-12), None);
        assert_eq!(b.index_of(f64::NAN), None);
        assert_eq!(b.index_of(f64::INFINITY), None);
    }

    #[test]
    fn invalid_bins_never_index() {
        assert!(Bins::new(1.0, 1.0, 3).is_none());
        assert!(Bins::new(0.0, 1.0, 0).is_none());
        assert!(Bins::new(0.0, f64::NAN, 3).is_none());
        let bad = Bins {
            lo: 0.0,
            hi: 1.0,
            count: 0,
        };
        assert_eq!(bad.index_of(0.5), None);
        assert_eq!(Bins::normalised(0).count, 1);
    }

    #[test]
    fn index_range_clips() {
        let b = Bins::normalised(10);
        assert_eq!(b.index_range(-0.5, 0.05), Some((0, 0)));
        assert_eq!(b.index_range(0.15, 0.35), Some((1, 3)));
        assert_eq!(b.index_range(0.95, 2.0), Some((9, 9)));
        assert_eq!(b.index_range(1.5, 2.0), None);
        assert_eq!(b.index_range(0.5, 0.4), None);
    }
}
