//! Per-frame regime label (SPEC §6): shear band, mixed, or large wear
//! particles, and a tracker of regime changes and time spent in each.

use super::clusters::ClusterReport;
use std::fmt;
use std::str::FromStr;

/// Sliding regime of the interface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Regime {
    /// No wear particle (or none that opens the layer), bodies connected: shear
    /// localised in a band.
    ShearBand,
    /// Wear particles / gaps in a granular third body.
    Mixed,
    /// A wear particle larger than a fraction of the system height.
    LargeParticles,
}

impl Regime {
    /// All regimes, in declaration order (index order of [`Regime::index`]).
    pub const ALL: [Regime; 3] = [Regime::ShearBand, Regime::Mixed, Regime::LargeParticles];

    /// Label: "shear-band", "mixed" or "large-particles".
    pub fn as_str(self) -> &'static str {
        match self {
            Regime::ShearBand => "shear-band",
            Regime::Mixed => "mixed",
            Regime::LargeParticles => "large-particles",
        }
    }

    /// Position in [`Regime::ALL`] (0, 1, 2).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The regime at position `k` of [`Regime::ALL`].
    pub fn from_index(k: u8) -> Option<Regime> {
        Regime::ALL.get(k as usize).copied()
    }
}

impl fmt::Display for Regime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Error of [`Regime::from_str`]: the unrecognised label.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseRegimeError(pub String);

impl fmt::Display for ParseRegimeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown regime {:?} (expected shear-band, mixed or large-particles)",
            self.0
        )
    }
}

impl std::error::Error for ParseRegimeError {}

impl FromStr for Regime {
    type Err = ParseRegimeError;

    /// Parses exactly the labels of [`Regime::as_str`] (surrounding
    /// whitespace ignored).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Regime::ALL
            .into_iter()
            .find(|r| r.as_str() == s.trim())
            .ok_or_else(|| ParseRegimeError(s.to_string()))
    }
}

/// Thresholds of [`classify`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegimeThresholds {
    /// Largest wear-particle equivalent diameter, as a fraction of H, above
    /// which the regime is LargeParticles (dimensionless, default 0.3).
    pub large_particle_fraction: f64,
    /// ρ_min/ρ0 below which there is a gap (dimensionless, default 0.9).
    pub gap_density: f64,
    /// Particles a cluster needs to count as a wear particle (default 2);
    /// applied when building a [`RegimeInput`] from clusters.
    pub min_wear_particles: u32,
}

impl Default for RegimeThresholds {
    fn default() -> Self {
        RegimeThresholds {
            large_particle_fraction: 0.3,
            gap_density: 0.9,
            min_wear_particles: 2,
        }
    }
}

/// Per-frame measurements the regime is decided from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegimeInput {
    /// A particle path joins the bottom and top bodies.
    pub bodies_connected: bool,
    /// Number of wear particles (by the run's wear rule, at least the minimum size).
    pub wear_particle_count: usize,
    /// Equivalent diameter of the largest wear particle (L), if any.
    pub largest_wear_diameter: Option<f64>,
    /// The largest in-plane size of a wear particle, 2√2 R_g (L), when known: what
    /// the large-particle test compares with H (the diameter otherwise).
    pub largest_wear_span: Option<f64>,
    /// Current system height H (L).
    pub height: f64,
    /// ρ_TBL/ρ0 from the Gaussian fit (dimensionless); `None` when the fit
    /// found no dip.
    pub density_ratio_min: Option<f64>,
}

impl RegimeInput {
    /// Input from a cluster report (the connectivity rule), counting only wear
    /// particles with at least `th.min_wear_particles` particles.
    pub fn from_clusters(
        report: &ClusterReport,
        th: &RegimeThresholds,
        height: f64,
        density_ratio_min: Option<f64>,
    ) -> Self {
        RegimeInput {
            bodies_connected: report.bodies_connected,
            wear_particle_count: report.wear_particle_count(th.min_wear_particles),
            largest_wear_diameter: report.largest_wear_diameter(th.min_wear_particles),
            largest_wear_span: None,
            height,
            density_ratio_min,
        }
    }
}

/// Regime of one frame (SPEC §6). Rule, in order:
/// 1. if the largest wear particle's size (its in-plane span when known, else its
///    equivalent diameter) exceeds `large_particle_fraction · height` →
///    [`Regime::LargeParticles`];
/// 2. else if a wear particle is present (`wear_particle_count > 0`) and the layer
///    shows a density dip (`density_ratio_min < gap_density`) → [`Regime::Mixed`];
/// 3. else if the bodies are not connected (a gap all across the interface, with or
///    without debris) → [`Regime::Mixed`];
/// 4. else → [`Regime::ShearBand`]: no wear particle, or debris that leaves the layer
///    as dense as the bulk.
///
/// NaN comparisons are false: a NaN diameter never triggers rule 1 and a NaN density
/// ratio is no dip.
pub fn classify(input: &RegimeInput, th: &RegimeThresholds) -> Regime {
    let large = input
        .largest_wear_span
        .or(input.largest_wear_diameter)
        .is_some_and(|d| d > th.large_particle_fraction * input.height);
    let dip = input.density_ratio_min.is_some_and(|r| r < th.gap_density);
    if large {
        Regime::LargeParticles
    } else if (input.wear_particle_count > 0 && dip) || !input.bodies_connected {
        Regime::Mixed
    } else {
        Regime::ShearBand
    }
}

/// Follows the per-frame label: reports changes and accumulates the time
/// spent in each regime.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RegimeTracker {
    current: Option<Regime>,
    time: [f64; 3],
    frames: [u64; 3],
    changes: usize,
}

impl RegimeTracker {
    /// Tracker with no frame yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records a frame labelled `regime` representing a time `dt` (T; a
    /// negative or non-finite `dt` adds no time). Returns `Some((old,
    /// new))` when the label differs from the previous frame's (never on
    /// the first frame).
    pub fn push(&mut self, regime: Regime, dt: f64) -> Option<(Regime, Regime)> {
        let i = regime.index();
        if dt.is_finite() && dt > 0.0 {
            self.time[i] += dt;
        }
        self.frames[i] += 1;
        let prev = self.current.replace(regime);
        match prev {
            Some(old) if old != regime => {
                self.changes += 1;
                Some((old, regime))
            }
            _ => None,
        }
    }

    /// Label of the last frame.
    pub fn current(&self) -> Option<Regime> {
        self.current
    }

    /// Total time (T) spent in `regime`.
    pub fn time_in(&self, regime: Regime) -> f64 {
        self.time[regime.index()]
    }

    /// Frames labelled `regime`.
    pub fn frames_in(&self, regime: Regime) -> u64 {
        self.frames[regime.index()]
    }

    /// Total time (T) over all regimes.
    pub fn total_time(&self) -> f64 {
        self.time.iter().sum()
    }

    /// Fraction of the total time spent in `regime` (0 when no time).
    pub fn fraction_in(&self, regime: Regime) -> f64 {
        let t = self.total_time();
        if t > 0.0 {
            self.time_in(regime) / t
        } else {
            0.0
        }
    }

    /// Number of label changes so far.
    pub fn changes(&self) -> usize {
        self.changes
    }
}

impl RegimeTracker {
    /// Appends the exact state (current label, time and frames per regime, changes).
    pub fn encode_state(&self, w: &mut crate::codec::Writer) {
        w.u8(self.current.map_or(u8::MAX, |r| r.index() as u8));
        self.time.iter().for_each(|&t| w.f64(t));
        self.frames.iter().for_each(|&f| w.u64(f));
        w.usize(self.changes);
    }

    /// Reads a state written by [`RegimeTracker::encode_state`].
    pub fn decode_state(r: &mut crate::codec::Reader) -> Result<Self, crate::codec::DecodeError> {
        let current = match r.u8("regime")? {
            u8::MAX => None,
            k => Some(
                Regime::from_index(k).ok_or_else(|| crate::codec::DecodeError::tag("regime", k))?,
            ),
        };
        let mut t = RegimeTracker {
            current,
            ..Self::default()
        };
        for x in &mut t.time {
            *x = r.f64("time in regime")?;
        }
        for f in &mut t.frames {
            *f = r.u64("frames in regime")?;
        }
        t.changes = r.usize("regime changes")?;
        Ok(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::clusters::{find_clusters, BodyTag};

    fn input(connected: bool, diam: Option<f64>, rho: Option<f64>) -> RegimeInput {
        RegimeInput {
            bodies_connected: connected,
            wear_particle_count: usize::from(diam.is_some()),
            largest_wear_diameter: diam,
            largest_wear_span: None,
            height: 1.0,
            density_ratio_min: rho,
        }
    }

    #[test]
    fn labels_round_trip() {
        for r in Regime::ALL {
            assert_eq!(r.as_str().parse::<Regime>(), Ok(r));
            assert_eq!(r.to_string(), r.as_str());
        }
        assert_eq!(" mixed\n".parse::<Regime>(), Ok(Regime::Mixed));
        assert!("Mixed".parse::<Regime>().is_err());
    }

    #[test]
    fn each_branch() {
        let th = RegimeThresholds::default();
        // Rule 1 wins even when connected and dense.
        assert_eq!(
            classify(&input(true, Some(0.31), Some(1.0)), &th),
            Regime::LargeParticles
        );
        // Exactly at the threshold is not "larger than".
        assert_eq!(
            classify(&input(true, Some(0.3), None), &th),
            Regime::ShearBand
        );
        // Rule 2: wear particles in a layer less dense than the bulk.
        assert_eq!(
            classify(&input(true, Some(0.05), Some(0.89)), &th),
            Regime::Mixed
        );
        // Rule 3: no path between the bodies.
        assert_eq!(classify(&input(false, None, None), &th), Regime::Mixed);
        // Rule 4: no wear particle (dip or not), or wear particles in a dense layer.
        assert_eq!(
            classify(&input(true, Some(0.05), None), &th),
            Regime::ShearBand
        );
        assert_eq!(
            classify(&input(true, Some(0.05), Some(0.9)), &th),
            Regime::ShearBand
        );
        assert_eq!(
            classify(&input(true, None, Some(0.5)), &th),
            Regime::ShearBand
        );
        assert_eq!(
            classify(&input(true, Some(0.05), Some(f64::NAN)), &th),
            Regime::ShearBand
        );
    }

    #[test]
    fn input_from_clusters_filters_small_wear_particles() {
        // Bodies 0 (bottom) and 3 (top) unconnected; a lone free particle 1
        // and a 2-particle cluster {2, 4}.
        let body = [
            BodyTag::Bottom,
            BodyTag::Free,
            BodyTag::Free,
            BodyTag::Top,
            BodyTag::Free,
        ];
        let rep = find_clusters(5, &[(2, 4)], &body, &[0.1; 5]);
        let th = RegimeThresholds::default();
        let inp = RegimeInput::from_clusters(&rep, &th, 1.0, None);
        assert_eq!(inp.wear_particle_count, 1);
        // Diameter of two spheres of r = 0.1: 0.2·2^(1/3) ≈ 0.252 < 0.3.
        let d = inp.largest_wear_diameter.expect("one wear particle");
        assert!((d - 0.2 * 2f64.cbrt()).abs() < 1e-15);
        assert_eq!(classify(&inp, &th), Regime::Mixed);
    }

    #[test]
    fn tracker_reports_changes_and_times() {
        let mut t = RegimeTracker::new();
        assert_eq!(t.push(Regime::ShearBand, 0.5), None);
        assert_eq!(t.push(Regime::ShearBand, 0.5), None);
        assert_eq!(
            t.push(Regime::Mixed, 0.25),
            Some((Regime::ShearBand, Regime::Mixed))
        );
        assert_eq!(t.push(Regime::Mixed, f64::NAN), None);
        assert_eq!(
            t.push(Regime::LargeParticles, 0.25),
            Some((Regime::Mixed, Regime::LargeParticles))
        );
        // Dyadic times: sums are exact.
        assert_eq!(t.time_in(Regime::ShearBand), 1.0);
        assert_eq!(t.time_in(Regime::Mixed), 0.25);
        assert_eq!(t.frames_in(Regime::Mixed), 2);
        assert_eq!(t.total_time(), 1.5);
        assert_eq!(t.fraction_in(Regime::LargeParticles), 0.25 / 1.5);
        assert_eq!(t.changes(), 2);
        assert_eq!(t.current(), Some(Regime::LargeParticles));
        assert_eq!(RegimeTracker::new().fraction_in(Regime::Mixed), 0.0);
    }
}
