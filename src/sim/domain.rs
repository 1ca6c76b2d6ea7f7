//! The simulation box: lengths and periodicity per axis, minimum-image displacements.

use glam::DVec3;

/// An axis-aligned box with per-axis periodicity. Non-periodic axes are open (their
/// length is only used for reporting). Lengths in L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Domain {
    /// Box lengths along x, y, z \[L\].
    pub lengths: DVec3,
    /// Periodicity along x, y, z.
    pub periodic: [bool; 3],
    /// Half the length on periodic axes, infinity on open ones (minimum-image test).
    half_periodic: DVec3,
}

impl Domain {
    /// A box of the given lengths and periodicity.
    pub fn new(lengths: DVec3, periodic: [bool; 3]) -> Self {
        let mut d = Domain {
            lengths,
            periodic,
            half_periodic: DVec3::ZERO,
        };
        d.set_lengths(lengths);
        d
    }

    /// Changes the box lengths \[L\].
    pub fn set_lengths(&mut self, lengths: DVec3) {
        self.lengths = lengths;
        for a in 0..3 {
            self.half_periodic[a] = if self.periodic[a] {
                0.5 * lengths[a]
            } else {
                f64::INFINITY
            };
        }
    }

    /// Applies the minimum-image convention to a displacement on periodic axes,
    /// branch-free. Valid for displacements smaller than 1.5 box lengths (positions are
    /// wrapped at every neighbour rebuild and move less than a skin between rebuilds).
    #[inline(always)]
    pub fn minimum_image(&self, d: DVec3) -> DVec3 {
        let l = self.lengths;
        let h = self.half_periodic;
        // Comparisons cast to numbers, so the compiler emits no branch: pairs across a
        // periodic boundary are common (B = 3 d0) and a branch would mispredict often.
        let shift = |x: f64, l: f64, h: f64| {
            let up = (x > h) as i64 as f64;
            let down = (x < -h) as i64 as f64;
            x - l * (up - down)
        };
        DVec3::new(
            shift(d.x, l.x, h.x),
            shift(d.y, l.y, h.y),
            shift(d.z, l.z, h.z),
        )
    }

    /// The minimum image of `d` and the code of the periodic image used: per axis a
    /// digit k = 1 + (shift in box lengths) ∈ {0, 1, 2}, code = 9 k_x + 3 k_y + k_z.
    /// [`Domain::image_shifts`] turns a code back into the shift vector.
    #[inline(always)]
    pub fn minimum_image_code(&self, d: DVec3) -> (DVec3, u32) {
        let l = self.lengths;
        let h = self.half_periodic;
        let digit = |x: f64, h: f64| 1 + (x < -h) as i64 - (x > h) as i64;
        let k = [digit(d.x, h.x), digit(d.y, h.y), digit(d.z, h.z)];
        let shift = DVec3::new(
            (k[0] - 1) as f64 * l.x,
            (k[1] - 1) as f64 * l.y,
            (k[2] - 1) as f64 * l.z,
        );
        (d + shift, (9 * k[0] + 3 * k[1] + k[2]) as u32)
    }

    /// Shift vectors of the 27 image codes of [`Domain::minimum_image_code`] \[L\].
    pub fn image_shifts(&self) -> [DVec3; 27] {
        let mut out = [DVec3::ZERO; 27];
        for (c, s) in out.iter_mut().enumerate() {
            let k = [
                (c / 9) as f64 - 1.0,
                ((c / 3) % 3) as f64 - 1.0,
                (c % 3) as f64 - 1.0,
            ];
            *s = DVec3::new(
                k[0] * self.lengths.x,
                k[1] * self.lengths.y,
                k[2] * self.lengths.z,
            );
        }
        out
    }

    /// Wraps a position into [0, L) on periodic axes.
    #[inline]
    pub fn wrap(&self, mut p: DVec3) -> DVec3 {
        for a in 0..3 {
            if self.periodic[a] {
                let l = self.lengths[a];
                let mut v = p[a] - l * (p[a] / l).floor();
                if v >= l {
                    v -= l;
                }
                p[a] = v;
            }
        }
        p
    }

    /// Area of the x–z cross-section L_x·L_z \[L²\] (the area the sliding loads act on).
    pub fn area_xz(&self) -> f64 {
        self.lengths.x * self.lengths.z
    }

    /// Volume L_x L_y L_z \[L³\].
    pub fn volume(&self) -> f64 {
        self.lengths.x * self.lengths.y * self.lengths.z
    }

    /// Smallest periodic length \[L\], or infinity when no axis is periodic.
    pub fn min_periodic_length(&self) -> f64 {
        (0..3)
            .filter(|&a| self.periodic[a])
            .map(|a| self.lengths[a])
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimum_image_and_wrap() {
        let d = Domain::new(DVec3::new(1.0, 2.0, 0.03), [true, false, true]);
        let m = d.minimum_image(DVec3::new(0.9, 1.9, -0.02));
        assert!((m.x + 0.1).abs() < 1e-15 && m.y == 1.9 && (m.z - 0.01).abs() < 1e-15);
        let w = d.wrap(DVec3::new(-0.25, -3.0, 0.061));
        assert!((w.x - 0.75).abs() < 1e-15 && w.y == -3.0 && (w.z - 0.001).abs() < 1e-12);
    }
}
