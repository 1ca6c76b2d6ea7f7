//! Trailing moving averages of scalar time series (e.g. h_TBL/H over time,
//! SPEC §6 "raw and as a moving average") and a steady-state mean.
//!
//! Exactness: [`MovingAverage`] keeps the last `window` samples in a ring
//! and recomputes their sum (oldest to newest) on every push, O(window),
//! instead of maintaining a running sum by add/subtract. The result is
//! therefore bit-identical to the direct mean of the retained samples and
//! never drifts. A NaN sample makes the mean NaN until it leaves the
//! window. Units are those of the samples.

/// Mean of the last `window` pushed samples.
#[derive(Clone, Debug, PartialEq)]
pub struct MovingAverage {
    window: usize,
    ring: Vec<f64>,
    /// Slot of the oldest sample once the ring is full.
    next: usize,
}

impl MovingAverage {
    /// Empty average over the last `window` samples (raised to 1 if zero).
    /// Allocates the ring once.
    pub fn new(window: usize) -> Self {
        let window = window.max(1);
        MovingAverage {
            window,
            ring: Vec::with_capacity(window),
            next: 0,
        }
    }

    /// Window length in samples (≥ 1).
    pub fn window(&self) -> usize {
        self.window
    }

    /// Number of samples currently held (≤ window).
    pub fn len(&self) -> usize {
        self.ring.len()
    }

    /// `true` before the first push (or after [`MovingAverage::clear`]).
    pub fn is_empty(&self) -> bool {
        self.ring.is_empty()
    }

    /// Adds `x` (dropping the oldest sample when full) and returns the mean
    /// of the retained samples (never allocates after construction).
    pub fn push(&mut self, x: f64) -> f64 {
        if self.ring.len() < self.window {
            self.ring.push(x);
        } else {
            self.ring[self.next] = x;
            self.next = (self.next + 1) % self.window;
        }
        self.sum() / self.ring.len() as f64
    }

    /// Sum of the retained samples, oldest first.
    fn sum(&self) -> f64 {
        let (newer, older) = self.ring.split_at(self.next);
        older.iter().chain(newer).sum()
    }

    /// Mean of the retained samples, `None` when empty.
    pub fn mean(&self) -> Option<f64> {
        (!self.ring.is_empty()).then(|| self.sum() / self.ring.len() as f64)
    }

    /// Drops all samples (keeps the allocation).
    pub fn clear(&mut self) {
        self.ring.clear();
        self.next = 0;
    }
}

/// Trailing moving average of a whole series: element `i` is the mean of
/// `values[i+1−window ..= i]` (fewer samples at the start). Same length
/// and unit as `values`; `window` raised to 1 if zero.
pub fn moving_average_series(values: &[f64], window: usize) -> Vec<f64> {
    let mut ma = MovingAverage::new(window);
    values.iter().map(|&x| ma.push(x)).collect()
}

/// Mean of `values` after discarding the first `skip_fraction` of them
/// (transient), e.g. 0.2 keeps the last 80 %. `skip_fraction` is clamped to
/// [0, 1] (NaN counts as 0); the number skipped is
/// `floor(skip_fraction · len)`. `None` when nothing is left.
pub fn steady_mean(values: &[f64], skip_fraction: f64) -> Option<f64> {
    let f = if skip_fraction.is_nan() {
        0.0
    } else {
        skip_fraction.clamp(0.0, 1.0)
    };
    let skip = ((values.len() as f64 * f).floor() as usize).min(values.len());
    let rest = &values[skip..];
    (!rest.is_empty()).then(|| rest.iter().sum::<f64>() / rest.len() as f64)
}

impl MovingAverage {
    /// Appends the exact state (the retained samples and the ring position).
    pub fn encode_state(&self, w: &mut crate::codec::Writer) {
        w.seq(&self.ring, |w, &x| w.f64(x));
        w.usize(self.next);
    }

    /// Restores a state written by [`MovingAverage::encode_state`] from an average of
    /// the same window.
    pub fn decode_state(
        &mut self,
        r: &mut crate::codec::Reader,
    ) -> Result<(), crate::codec::DecodeError> {
        let ring = r.seq("moving average", 8, |r| r.f64("moving average sample"))?;
        let next = r.usize("moving average slot")?;
        if ring.len() > self.window || next >= self.window {
            return Err(crate::codec::DecodeError::Invalid {
                what: "moving average",
                detail: format!(
                    "{} samples at slot {next} for a window of {}",
                    ring.len(),
                    self.window
                ),
            });
        }
        self.ring = ring;
        self.next = next;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trailing_window_exact() {
        // Dyadic samples: sums and divisions by 1, 2, 4 are exact, so the
        // comparisons can be exact; the window of 3 divides by 3 (1 ulp).
        let mut m = MovingAverage::new(3);
        assert!(m.is_empty() && m.mean().is_none());
        assert_eq!(m.push(1.0), 1.0);
        assert_eq!(m.push(2.0), 1.5);
        assert_eq!(m.push(4.5), 2.5);
        assert_eq!(m.push(0.5), 7.0 / 3.0); // 2 + 4.5 + 0.5
        assert_eq!(m.push(1.0), 2.0); // 4.5 + 0.5 + 1
        assert_eq!(m.len(), 3);
        m.clear();
        assert_eq!(m.push(8.0), 8.0);
    }

    #[test]
    fn matches_direct_mean_bitwise_and_forgets_nan() {
        let vals: Vec<f64> = (0..50)
            .map(|i| ((i * 37 % 11) as f64).sqrt() * 0.1)
            .collect();
        let mut m = MovingAverage::new(7);
        for (i, &x) in vals.iter().enumerate() {
            let got = m.push(x);
            let w = &vals[i.saturating_sub(6)..=i];
            let direct = w.iter().sum::<f64>() / w.len() as f64;
            assert_eq!(got, direct); // same summation order: bit-identical
        }
        let mut m = MovingAverage::new(2);
        m.push(f64::NAN);
        assert!(m.push(1.0).is_nan());
        assert_eq!(m.push(3.0), 2.0);
        assert_eq!(MovingAverage::new(0).window(), 1);
    }

    #[test]
    fn series_and_steady_mean() {
        assert_eq!(
            moving_average_series(&[2.0, 4.0, 6.0, 8.0], 2),
            vec![2.0, 3.0, 5.0, 7.0]
        );
        let v = [10.0, 10.0, 1.0, 2.0, 3.0];
        assert_eq!(steady_mean(&v, 0.4), Some(2.0));
        assert_eq!(steady_mean(&v, 0.0), Some(5.2));
        assert_eq!(steady_mean(&v, f64::NAN), Some(5.2));
        assert_eq!(steady_mean(&v, 1.0), None);
        assert_eq!(steady_mean(&[], 0.5), None);
    }
}
