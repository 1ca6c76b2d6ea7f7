//! The perceptual colormap of the particle views: viridis, from a table, optionally cut
//! into discrete bands (SPEC §8: particles coloured by their initial height, bottom to
//! top).

/// sRGB colour, 8 bits per channel.
pub type Rgb = [u8; 3];

/// Viridis (matplotlib's, by van der Walt and Smith) at ten evenly spaced stops,
/// from t = 0 (dark purple) to t = 1 (yellow); in between, linear interpolation.
const VIRIDIS: [Rgb; 10] = [
    [0x44, 0x01, 0x54],
    [0x48, 0x28, 0x78],
    [0x3e, 0x4a, 0x89],
    [0x31, 0x68, 0x8e],
    [0x26, 0x82, 0x8e],
    [0x1f, 0x9e, 0x89],
    [0x35, 0xb7, 0x79],
    [0x6d, 0xcd, 0x59],
    [0xb4, 0xde, 0x2c],
    [0xfd, 0xe7, 0x25],
];

/// Viridis at `t` in [0, 1] (clamped; NaN gives the bottom colour).
pub fn viridis(t: f64) -> Rgb {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let k = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    std::array::from_fn(|c| (a[c] as f64 + f * (b[c] as f64 - a[c] as f64)).round() as u8)
}

/// Scales a colour towards black by `factor` in [0, 1] (1 = unchanged).
pub fn darken(c: Rgb, factor: f64) -> Rgb {
    c.map(|v| (v as f64 * factor.clamp(0.0, 1.0)).round() as u8)
}

/// Colours by height over a range [lo, hi], continuous or in `bands` equal bands (each
/// band drawn in the colour of its centre).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeightColors {
    /// Height drawn in the bottom colour \[L\].
    pub lo: f64,
    /// Height drawn in the top colour \[L\].
    pub hi: f64,
    /// Number of discrete bands; 0 = continuous.
    pub bands: u32,
}

impl HeightColors {
    /// The colour of height `y` \[L\].
    pub fn color(&self, y: f64) -> Rgb {
        let span = self.hi - self.lo;
        let t = if span > 0.0 {
            (y - self.lo) / span
        } else {
            0.5
        };
        if self.bands == 0 {
            return viridis(t);
        }
        let n = self.bands as f64;
        let band = (t.clamp(0.0, 1.0) * n).floor().min(n - 1.0);
        viridis((band + 0.5) / n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_hits_its_stops_and_clamps() {
        assert_eq!(viridis(0.0), VIRIDIS[0]);
        assert_eq!(viridis(1.0), VIRIDIS[9]);
        assert_eq!(viridis(-3.0), VIRIDIS[0]);
        assert_eq!(viridis(7.0), VIRIDIS[9]);
        assert_eq!(viridis(f64::NAN), VIRIDIS[0]);
        assert_eq!(viridis(5.0 / 9.0), VIRIDIS[5]);
    }

    #[test]
    fn viridis_gets_lighter_from_bottom_to_top() {
        // Perceptual: luma rises monotonically along the map.
        let luma = |c: Rgb| 0.2126 * c[0] as f64 + 0.7152 * c[1] as f64 + 0.0722 * c[2] as f64;
        let mut last = -1.0;
        for k in 0..=100 {
            let l = luma(viridis(k as f64 / 100.0));
            assert!(l > last, "luma not increasing at {k}");
            last = l;
        }
    }

    #[test]
    fn bands_are_constant_inside_and_differ_across() {
        let c = HeightColors {
            lo: 0.0,
            hi: 1.0,
            bands: 4,
        };
        assert_eq!(c.color(0.01), c.color(0.24));
        assert_ne!(c.color(0.24), c.color(0.26));
        assert_eq!(c.color(1.0), c.color(0.99));
        assert_eq!(c.color(0.1), viridis(0.125));
        let continuous = HeightColors { bands: 0, ..c };
        assert_eq!(continuous.color(0.3), viridis(0.3));
    }

    #[test]
    fn darken_scales_each_channel() {
        assert_eq!(darken([200, 100, 0], 0.5), [100, 50, 0]);
        assert_eq!(darken([200, 100, 0], 1.0), [200, 100, 0]);
    }
}
