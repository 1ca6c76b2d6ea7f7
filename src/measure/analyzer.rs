//! From raw measurements to observations: windows, thresholds, fit and regime.

use super::RawMeasurement;
use crate::analysis::{
    classify, fit_gaussian_dip_binned, savitzky_golay, tbl_bounds, Bins, FitFailure, GaussianFit,
    GaussianFitOptions, MovingAverage, Regime, RegimeInput, RegimeThresholds, RegimeTracker,
    TblBounds, WindowedProfile,
};
use crate::config::MeasurementsConfig;

/// Settings of an analyzer (from `[measurements]`, or `thirdbody analyze` options).
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyzerSettings {
    /// Bins over H.
    pub bins: usize,
    /// Frames of the velocity profile average.
    pub velocity_window: usize,
    /// Lower TBL threshold (× v0).
    pub lower_threshold: f64,
    /// Upper TBL threshold (× v0).
    pub upper_threshold: f64,
    /// Frames of the moving average of h_TBL/H.
    pub thickness_window: usize,
    /// Regime thresholds.
    pub regime: RegimeThresholds,
}

impl From<&MeasurementsConfig> for AnalyzerSettings {
    fn from(m: &MeasurementsConfig) -> Self {
        AnalyzerSettings {
            bins: m.bins,
            velocity_window: m.velocity_window,
            lower_threshold: m.lower_threshold,
            upper_threshold: m.upper_threshold,
            thickness_window: m.thickness_window,
            regime: RegimeThresholds {
                large_particle_fraction: m.large_particle_fraction,
                gap_density: m.gap_density,
                min_wear_particles: m.min_wear_particles,
            },
        }
    }
}

/// Everything measured at one frame.
#[derive(Debug, Clone)]
pub struct Observation {
    /// The raw measurement it comes from.
    pub raw: RawMeasurement,
    /// Time-averaged velocity profile v/v0 per bin of y/H (None: empty bin).
    pub velocity_profile: Vec<Option<f64>>,
    /// Savitzky–Golay (3, 7) smoothed density profile ρ/ρ0 (display copy).
    pub density_smoothed: Vec<f64>,
    /// The fitted Gaussian ρ/ρ0 per bin (None where the fit failed or outside its range).
    pub density_fit: Vec<Option<f64>>,
    /// TBL bounds (y/H) and thickness (h_TBL/H).
    pub tbl: TblBounds,
    /// h_TBL \[L\].
    pub h_tbl: f64,
    /// Moving average of h_TBL/H.
    pub h_tbl_avg: f64,
    /// The Gaussian fit, or why it failed.
    pub fit: Result<GaussianFit, FitFailure>,
    /// ρ_TBL/ρ0: the fit's minimum, None when the fit failed.
    pub rho_tbl: Option<f64>,
    /// Regime label.
    pub regime: Regime,
    /// A change of label at this frame (old, new).
    pub regime_change: Option<(Regime, Regime)>,
}

/// Turns raw measurements into observations, frame after frame.
#[derive(Clone)]
pub struct Analyzer {
    settings: AnalyzerSettings,
    bins: Bins,
    profile: WindowedProfile,
    thickness: MovingAverage,
    tracker: RegimeTracker,
    last_time: Option<f64>,
}

impl Analyzer {
    /// A new analyzer.
    pub fn new(settings: AnalyzerSettings) -> Self {
        let bins = Bins::normalised(settings.bins);
        Analyzer {
            profile: WindowedProfile::new(bins, settings.velocity_window.max(1)),
            thickness: MovingAverage::new(settings.thickness_window.max(1)),
            tracker: RegimeTracker::new(),
            bins,
            settings,
            last_time: None,
        }
    }

    /// The regime tracker (time spent in each regime so far).
    pub fn tracker(&self) -> &RegimeTracker {
        &self.tracker
    }

    /// Observes a frame without keeping it: the observation [`Analyzer::push`] would
    /// return, with the windows, the moving averages and the regime tracker left as they
    /// were (a run's stop between two frames, which no later frame may average in).
    pub fn peek(&self, raw: RawMeasurement) -> Observation {
        self.clone().push(raw)
    }

    /// Observes one frame.
    pub fn push(&mut self, raw: RawMeasurement) -> Observation {
        let s = &self.settings;
        self.profile
            .push_accumulated(&raw.velocity_sum, &raw.velocity_count);
        let velocity_profile = self.profile.normalised(raw.velocity);
        let tbl = tbl_bounds(
            &velocity_profile,
            &self.bins,
            s.lower_threshold,
            s.upper_threshold,
        );
        let h_tbl_avg = self.thickness.push(tbl.thickness);
        let density_smoothed =
            savitzky_golay(&raw.density, 3, 7).unwrap_or_else(|_| raw.density.clone());
        let (lo, hi) = (raw.rigid_fraction, 1.0 - raw.rigid_fraction);
        let fit = fit_gaussian_dip_binned(
            &raw.density,
            &self.bins,
            lo,
            hi,
            &GaussianFitOptions::default(),
        );
        let density_fit = (0..self.bins.count)
            .map(|k| {
                let y = self.bins.centre(k);
                match &fit {
                    Ok(g) if (lo..=hi).contains(&y) => Some(g.evaluate(y)),
                    _ => None,
                }
            })
            .collect();
        let rho_tbl = fit.as_ref().ok().map(|g| g.minimum());
        let input = RegimeInput {
            bodies_connected: raw.bodies_connected,
            wear_particle_count: raw.wear_particles,
            largest_wear_diameter: raw.largest_wear_diameter,
            largest_wear_span: raw.largest_wear_span,
            height: raw.height,
            density_ratio_min: rho_tbl,
        };
        let regime = classify(&input, &s.regime);
        let dt = self.last_time.map_or(0.0, |t| raw.time - t);
        self.last_time = Some(raw.time);
        let regime_change = self.tracker.push(regime, dt);
        Observation {
            h_tbl: tbl.thickness * raw.height,
            raw,
            velocity_profile,
            density_smoothed,
            density_fit,
            tbl,
            h_tbl_avg,
            fit,
            rho_tbl,
            regime,
            regime_change,
        }
    }
}

impl Analyzer {
    /// Appends the exact state of the windows, the regime tracker and the last frame
    /// time, so that a resumed run observes its next frames as an uninterrupted run would.
    pub fn encode_state(&self, w: &mut crate::codec::Writer) {
        self.profile.encode_state(w);
        self.thickness.encode_state(w);
        self.tracker.encode_state(w);
        w.opt_f64(self.last_time);
    }

    /// Restores a state written by [`Analyzer::encode_state`] into an analyzer made with
    /// the same settings.
    pub fn decode_state(
        &mut self,
        r: &mut crate::codec::Reader,
    ) -> Result<(), crate::codec::DecodeError> {
        self.profile.decode_state(r)?;
        self.thickness.decode_state(r)?;
        self.tracker = RegimeTracker::decode_state(r)?;
        self.last_time = r.opt_f64("last frame time")?;
        Ok(())
    }
}
