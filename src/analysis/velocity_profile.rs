//! Horizontal-velocity profile along the vertical axis, time-averaged over a
//! sliding window of frames.
//!
//! Convention: a [`WindowedProfile`] bins in **normalised height y/H**
//! (dimensionless; typically [`Bins::normalised`], i.e. `[0, 1]` with
//! 0 = bottom of the bottom layer and 1 = top of the top layer). Because H
//! changes over time, averaging bin *indices* across frames is only
//! meaningful in normalised coordinates. Callers either pass y/H directly
//! ([`WindowedProfile::push_frame`]) or raw heights together with the
//! current bottom and height ([`WindowedProfile::push_frame_raw`]), which
//! normalises on the fly without allocating.
//!
//! The time average in a bin is particle-weighted: Σ vx / Σ count over all
//! particle samples that fell in the bin during the window (not the mean of
//! per-frame means).

use super::binning::Bins;

/// Adds each particle's x-velocity to the bin containing its height.
///
/// * `y`: particle heights, in the coordinate of `bins` (L or y/H).
/// * `vx`: particle x-velocities (L/T, reduced units); paired with `y` by
///   index, extra entries of the longer slice are ignored.
/// * `sum[k]` += Σ vx and `count[k]` += number of particles in bin `k`.
///
/// Particles outside `[bins.lo, bins.hi]`, with NaN height or non-finite
/// velocity are skipped, as are bins beyond the length of `sum`/`count`
/// (both should have length `bins.count`).
pub fn accumulate_velocity(y: &[f64], vx: &[f64], bins: &Bins, sum: &mut [f64], count: &mut [u32]) {
    accumulate_mapped(y, vx, bins, sum, count, |h| h);
}

/// Same as [`accumulate_velocity`], with `map` applied to each height first.
fn accumulate_mapped(
    y: &[f64],
    vx: &[f64],
    bins: &Bins,
    sum: &mut [f64],
    count: &mut [u32],
    map: impl Fn(f64) -> f64,
) {
    for (&yi, &vi) in y.iter().zip(vx) {
        if !vi.is_finite() {
            continue;
        }
        let Some(k) = bins.index_of(map(yi)) else {
            continue;
        };
        if let (Some(s), Some(c)) = (sum.get_mut(k), count.get_mut(k)) {
            *s += vi;
            *c = c.saturating_add(1);
        }
    }
}

/// Per-bin (Σ vx, count) of the last `window` frames in a ring buffer, with
/// the time-averaged mean per bin on demand.
///
/// Memory is `window × bins.count` sums and counts, allocated once in
/// [`WindowedProfile::new`]; pushing a frame never allocates.
#[derive(Clone, Debug)]
pub struct WindowedProfile {
    bins: Bins,
    window: usize,
    /// Frame-major ring: slot `f` holds bins `f*count .. (f+1)*count`.
    sums: Vec<f64>,
    counts: Vec<u32>,
    /// Slot the next frame is written to.
    next: usize,
    /// Number of frames currently held (≤ window).
    filled: usize,
}

impl WindowedProfile {
    /// Empty profile over `bins` (normally in y/H) averaging the last
    /// `window` frames; `window` is raised to 1 if zero.
    pub fn new(bins: Bins, window: usize) -> Self {
        let window = window.max(1);
        let n = window.saturating_mul(bins.count);
        WindowedProfile {
            bins,
            window,
            sums: vec![0.0; n],
            counts: vec![0; n],
            next: 0,
            filled: 0,
        }
    }

    /// The bins (coordinate: y/H by convention).
    pub fn bins(&self) -> &Bins {
        &self.bins
    }

    /// Window length in frames (≥ 1).
    pub fn window(&self) -> usize {
        self.window
    }

    /// Number of frames currently in the window (0 ..= window).
    pub fn frames(&self) -> usize {
        self.filled
    }

    /// Drops all frames (keeps the allocation).
    pub fn clear(&mut self) {
        self.sums.fill(0.0);
        self.counts.fill(0);
        self.next = 0;
        self.filled = 0;
    }

    /// Mutable (sum, count) slices of the slot for the next frame, zeroed,
    /// and advances the ring.
    fn next_slot(&mut self) -> (&mut [f64], &mut [u32]) {
        let nb = self.bins.count;
        let slot = self.next;
        self.next = (self.next + 1) % self.window;
        self.filled = (self.filled + 1).min(self.window);
        let s = &mut self.sums[slot * nb..(slot + 1) * nb];
        let c = &mut self.counts[slot * nb..(slot + 1) * nb];
        s.fill(0.0);
        c.fill(0);
        (s, c)
    }

    /// Adds one frame, heights already normalised (`y_over_h`, y/H,
    /// dimensionless) and x-velocities `vx` (L/T). The oldest frame is
    /// dropped once `window` frames are held.
    pub fn push_frame(&mut self, y_over_h: &[f64], vx: &[f64]) {
        let bins = self.bins;
        let (s, c) = self.next_slot();
        accumulate_mapped(y_over_h, vx, &bins, s, c, |h| h);
    }

    /// Adds one frame from raw heights `y` (L): each is normalised as
    /// `(y − bottom) / height` before binning (`bottom` and `height` in L,
    /// the current bottom of the bottom layer and H). A non-positive or
    /// non-finite `height` bins nothing (an empty frame is still pushed, so
    /// the window keeps its time meaning).
    pub fn push_frame_raw(&mut self, y: &[f64], vx: &[f64], bottom: f64, height: f64) {
        let bins = self.bins;
        let ok = height.is_finite() && height > 0.0 && bottom.is_finite();
        let (s, c) = self.next_slot();
        if ok {
            let inv = 1.0 / height;
            accumulate_mapped(y, vx, &bins, s, c, |h| (h - bottom) * inv);
        }
    }

    /// Adds one frame the caller already accumulated (e.g. with
    /// [`accumulate_velocity`]): `sum` (Σ vx, L/T) and `count` per bin.
    /// Entries beyond `bins.count` are ignored; missing ones count as empty.
    pub fn push_accumulated(&mut self, sum: &[f64], count: &[u32]) {
        let (s, c) = self.next_slot();
        for (d, &v) in s.iter_mut().zip(sum) {
            *d = v;
        }
        for (d, &v) in c.iter_mut().zip(count) {
            *d = v;
        }
    }

    /// Time-averaged mean x-velocity per bin (L/T) into `out` (resized to
    /// `bins.count`; no allocation once it has that capacity). `None` marks
    /// a bin with no particle over the whole window.
    ///
    /// The sums are recomputed from the ring (oldest slot first) on every
    /// call, O(window × count), so there is no drift from running
    /// subtraction and the result is deterministic.
    pub fn mean_into(&self, out: &mut Vec<Option<f64>>) {
        let nb = self.bins.count;
        out.clear();
        out.resize(nb, None);
        let start = (self.next + self.window - self.filled) % self.window;
        for (k, o) in out.iter_mut().enumerate() {
            let mut s = 0.0;
            let mut c: u64 = 0;
            for f in 0..self.filled {
                let slot = (start + f) % self.window;
                let i = slot * nb + k;
                s += self.sums[i];
                c += u64::from(self.counts[i]);
            }
            if c > 0 {
                *o = Some(s / c as f64);
            }
        }
    }

    /// Time-averaged mean x-velocity per bin (L/T); `None` = empty bin.
    pub fn mean(&self) -> Vec<Option<f64>> {
        let mut out = Vec::with_capacity(self.bins.count);
        self.mean_into(&mut out);
        out
    }

    /// Time-averaged profile divided by the imposed top velocity `v0`
    /// (L/T): v/v0 per bin, dimensionless; `None` = empty bin. When `v0` is
    /// zero or non-finite every bin is `None` (no meaningful ratio).
    pub fn normalised(&self, v0: f64) -> Vec<Option<f64>> {
        let mut out = self.mean();
        if v0 == 0.0 || !v0.is_finite() {
            out.fill(None);
        } else {
            let inv = 1.0 / v0;
            for v in out.iter_mut().flatten() {
                *v *= inv;
            }
        }
        out
    }

    /// Total particle samples per bin over the window.
    pub fn sample_counts(&self) -> Vec<u64> {
        let nb = self.bins.count;
        let mut out = vec![0u64; nb];
        for f in 0..self.filled {
            let slot = (self.next + self.window - self.filled + f) % self.window;
            for (o, &c) in out.iter_mut().zip(&self.counts[slot * nb..(slot + 1) * nb]) {
                *o += u64::from(c);
            }
        }
        out
    }
}

impl WindowedProfile {
    /// Appends the exact state (the ring of per-frame sums and counts).
    pub fn encode_state(&self, w: &mut crate::codec::Writer) {
        w.seq(&self.sums, |w, &x| w.f64(x));
        w.seq(&self.counts, |w, &c| w.u32(c));
        w.usize(self.next);
        w.usize(self.filled);
    }

    /// Restores a state written by [`WindowedProfile::encode_state`] from a profile of
    /// the same bins and window.
    pub fn decode_state(
        &mut self,
        r: &mut crate::codec::Reader,
    ) -> Result<(), crate::codec::DecodeError> {
        use crate::codec::expect_len;
        let sums = r.seq("velocity profile sums", 8, |r| r.f64("velocity sum"))?;
        expect_len("velocity profile sums", sums.len(), self.sums.len())?;
        let counts = r.seq("velocity profile counts", 4, |r| r.u32("velocity count"))?;
        expect_len("velocity profile counts", counts.len(), self.counts.len())?;
        let next = r.usize("velocity profile slot")?;
        let filled = r.usize("velocity profile frames")?;
        if next >= self.window || filled > self.window {
            return Err(crate::codec::DecodeError::Invalid {
                what: "velocity profile",
                detail: format!(
                    "slot {next}, {filled} frames for a window of {}",
                    self.window
                ),
            });
        }
        (self.sums, self.counts, self.next, self.filled) = (sums, counts, next, filled);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // All test velocities are dyadic rationals (k/4, k/8), so sums and the
    // divisions by small counts below are exact or within 1 ulp; 1e-14 is
    // a generous absolute bound for O(1) values.
    const EPS: f64 = 1e-14;

    #[test]
    fn accumulate_skips_outside_and_nonfinite() {
        let bins = Bins::normalised(4);
        let mut s = vec![0.0; 4];
        let mut c = vec![0u32; 4];
        let y = [0.1, 0.1, 0.3, 1.0, 1.5, -0.1, f64::NAN, 0.6];
        let v = [1.0, 3.0, 2.0, 4.0, 9.0, 9.0, 9.0, f64::NAN];
        accumulate_velocity(&y, &v, &bins, &mut s, &mut c);
        assert_eq!(c, vec![2, 1, 0, 1]);
        assert_eq!(s, vec![4.0, 2.0, 0.0, 4.0]);
    }

    #[test]
    fn window_drops_oldest_and_reports_empty() {
        let mut p = WindowedProfile::new(Bins::normalised(2), 2);
        p.push_frame(&[0.25], &[1.0]);
        p.push_frame(&[0.25, 0.25], &[0.5, 0.25]);
        // both frames: (1 + 0.5 + 0.25)/3
        let m = p.mean();
        assert!((m[0].expect("filled") - 1.75 / 3.0).abs() < EPS);
        assert_eq!(m[1], None);
        p.push_frame(&[0.75], &[2.0]); // first frame leaves the window
        let m = p.mean();
        assert!((m[0].expect("filled") - 0.375).abs() < EPS);
        assert!((m[1].expect("filled") - 2.0).abs() < EPS);
        assert_eq!(p.frames(), 2);
        assert_eq!(p.sample_counts(), vec![2, 1]);
    }

    #[test]
    fn raw_heights_are_normalised() {
        let mut a = WindowedProfile::new(Bins::normalised(4), 1);
        let mut b = WindowedProfile::new(Bins::normalised(4), 1);
        // H = 2, bottom = 0.5: raw 0.75 → 0.125, raw 2.25 → 0.875.
        a.push_frame_raw(&[0.75, 2.25], &[0.25, 0.5], 0.5, 2.0);
        b.push_frame(&[0.125, 0.875], &[0.25, 0.5]);
        assert_eq!(a.mean(), b.mean());
        let n = a.normalised(0.5);
        assert_eq!(n, vec![Some(0.5), None, None, Some(1.0)]);
        assert!(a.normalised(0.0).iter().all(Option::is_none));
        a.push_frame_raw(&[0.75], &[1.0], 0.0, 0.0);
        assert!(a.mean().iter().all(Option::is_none));
    }

    #[test]
    fn window_one_and_accumulated_and_clear() {
        let mut p = WindowedProfile::new(Bins::normalised(3), 0);
        assert_eq!(p.window(), 1);
        p.push_accumulated(&[3.0, 0.0, 1.0], &[2, 0, 4]);
        assert_eq!(p.mean(), vec![Some(1.5), None, Some(0.25)]);
        p.clear();
        assert_eq!(p.frames(), 0);
        assert!(p.mean().iter().all(Option::is_none));
    }

    #[test]
    fn long_run_matches_direct_average() {
        // 7 frames through a window of 3: the mean must equal the direct
        // average of the last 3 frames.
        let mut p = WindowedProfile::new(Bins::normalised(1), 3);
        for f in 0..7 {
            let v = f as f64 * 0.25;
            p.push_frame(&[0.5, 0.5], &[v, v + 0.125]);
        }
        let expect = (4.0 + 5.0 + 6.0) * 0.25 / 3.0 + 0.0625;
        assert!((p.mean()[0].expect("filled") - expect).abs() < EPS);
    }
}
