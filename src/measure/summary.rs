//! Steady-state averages of a run (`summary.json`).

use super::Observation;
use crate::analysis::Regime;
use serde::Serialize;

/// The rule choosing the frames of the steady-state averages.
pub const SUMMARY_RULE: &str = "frames with sliding distance >= transient_fraction × the \
    run's final distance (start-up transient left out), up to the first frame labelled \
    large-particles (the paper drops the large-wear-particle phase); ρ_TBL averages \
    frames whose Gaussian fit succeeded";

/// The scalars of one observation that the summary needs: a run keeps these for every
/// frame, not the whole observation with its profiles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SummaryPoint {
    /// Sliding distance \[L\].
    pub distance: f64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// h_TBL/H.
    pub h_tbl_over_h: f64,
    /// ρ_TBL/ρ0, None when the fit failed.
    pub rho_tbl: Option<f64>,
    /// p_T on the top body \[E\].
    pub p_t: f64,
    /// p_N on the top body \[E\].
    pub p_n: f64,
    /// Regime label.
    pub regime: Regime,
}

impl From<&Observation> for SummaryPoint {
    fn from(o: &Observation) -> Self {
        SummaryPoint {
            distance: o.raw.distance,
            time: o.raw.time,
            h_tbl_over_h: o.tbl.thickness,
            rho_tbl: o.rho_tbl,
            p_t: o.raw.p_t_top,
            p_n: o.raw.p_n,
            regime: o.regime,
        }
    }
}

/// Steady-state averages.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// The frame-selection rule.
    pub rule: &'static str,
    /// Frames averaged / frames in the run.
    pub frames_used: usize,
    /// Frames in the run.
    pub frames_total: usize,
    /// Sliding distance range averaged \[L\].
    pub distance_range: [f64; 2],
    /// Mean h_TBL/H.
    pub h_tbl_over_h: Option<f64>,
    /// Mean ρ_TBL/ρ0 over successful fits.
    pub rho_tbl_over_rho0: Option<f64>,
    /// Frames with a successful fit.
    pub fits: usize,
    /// Mean p_T on the top body \[E\].
    pub p_t: Option<f64>,
    /// Mean p_N on the top body \[E\].
    pub p_n: Option<f64>,
    /// p_T/(0.22 σ_m): 1 in full contact.
    pub p_t_over_tau_m: Option<f64>,
    /// p_T/(τ_m ρ_TBL/ρ0): 1 in the mixed regime (paper).
    pub p_t_over_tau_m_rho: Option<f64>,
    /// Simulated time in each regime over the whole run [L/√(E/ρ)].
    pub time_in_regime: std::collections::BTreeMap<String, f64>,
    /// First sliding distance labelled large-particles, if any \[L\].
    pub large_particles_from: Option<f64>,
}

impl Summary {
    /// Summarises the frames of a run; `strength` is σ_m \[E\].
    pub fn of(observations: &[SummaryPoint], strength: f64, transient_fraction: f64) -> Summary {
        let total = observations.len();
        let last = observations.last().map_or(0.0, |o| o.distance);
        let start = transient_fraction * last;
        let large_from = observations
            .iter()
            .find(|o| o.regime == Regime::LargeParticles)
            .map(|o| o.distance);
        let used: Vec<&SummaryPoint> = observations
            .iter()
            .filter(|o| o.distance >= start && large_from.is_none_or(|d| o.distance < d))
            .collect();
        let mean = |v: Vec<f64>| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let h = mean(used.iter().map(|o| o.h_tbl_over_h).collect());
        let rhos: Vec<f64> = used.iter().filter_map(|o| o.rho_tbl).collect();
        let fits = rhos.len();
        let rho = mean(rhos);
        let p_t = mean(used.iter().map(|o| o.p_t).collect());
        let p_n = mean(used.iter().map(|o| o.p_n).collect());
        let tau = 0.22 * strength;
        let mut time_in_regime = std::collections::BTreeMap::new();
        for r in [Regime::ShearBand, Regime::Mixed, Regime::LargeParticles] {
            time_in_regime.insert(r.as_str().to_string(), 0.0);
        }
        for w in observations.windows(2) {
            *time_in_regime
                .entry(w[1].regime.as_str().to_string())
                .or_insert(0.0) += w[1].time - w[0].time;
        }
        Summary {
            rule: SUMMARY_RULE,
            frames_used: used.len(),
            frames_total: total,
            distance_range: [
                used.first().map_or(0.0, |o| o.distance),
                used.last().map_or(0.0, |o| o.distance),
            ],
            h_tbl_over_h: h,
            rho_tbl_over_rho0: rho,
            fits,
            p_t,
            p_n,
            p_t_over_tau_m: p_t.map(|p| p / tau),
            p_t_over_tau_m_rho: match (p_t, rho) {
                (Some(p), Some(r)) if r > 0.0 => Some(p / (tau * r)),
                _ => None,
            },
            time_in_regime,
            large_particles_from: large_from,
        }
    }
}

impl SummaryPoint {
    /// Appends the point, bit for bit.
    pub fn encode(&self, w: &mut crate::codec::Writer) {
        for v in [self.distance, self.time, self.h_tbl_over_h] {
            w.f64(v);
        }
        w.opt_f64(self.rho_tbl);
        w.f64(self.p_t);
        w.f64(self.p_n);
        w.u8(self.regime.index() as u8);
    }

    /// Reads a point written by [`SummaryPoint::encode`].
    pub fn decode(r: &mut crate::codec::Reader) -> Result<Self, crate::codec::DecodeError> {
        Ok(SummaryPoint {
            distance: r.f64("summary distance")?,
            time: r.f64("summary time")?,
            h_tbl_over_h: r.f64("summary h_TBL/H")?,
            rho_tbl: r.opt_f64("summary ρ_TBL")?,
            p_t: r.f64("summary p_T")?,
            p_n: r.f64("summary p_N")?,
            regime: {
                let k = r.u8("summary regime")?;
                Regime::from_index(k)
                    .ok_or_else(|| crate::codec::DecodeError::tag("summary regime", k))?
            },
        })
    }
}
