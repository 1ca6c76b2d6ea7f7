//! Steady-state averages of a run (`summary.json`).

use super::Observation;
use crate::analysis::Regime;
use serde::Serialize;

/// The rule choosing the frames of the steady-state averages.
pub const SUMMARY_RULE: &str = "frames with sliding distance >= transient_fraction × the \
    run's final distance (start-up transient left out), up to the first frame labelled \
    large-particles (the paper drops the large-wear-particle phase); ρ_TBL averages \
    frames whose Gaussian fit succeeded";

/// Steady-state averages.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// The frame-selection rule.
    pub rule: &'static str,
    /// Frames averaged / frames in the run.
    pub frames_used: usize,
    /// Frames in the run.
    pub frames_total: usize,
    /// Sliding distance range averaged [L].
    pub distance_range: [f64; 2],
    /// Mean h_TBL/H.
    pub h_tbl_over_h: Option<f64>,
    /// Mean ρ_TBL/ρ0 over successful fits.
    pub rho_tbl_over_rho0: Option<f64>,
    /// Frames with a successful fit.
    pub fits: usize,
    /// Mean p_T on the top body [E].
    pub p_t: Option<f64>,
    /// Mean p_N on the top body [E].
    pub p_n: Option<f64>,
    /// p_T/(0.22 σ_m): 1 in full contact.
    pub p_t_over_tau_m: Option<f64>,
    /// p_T/(τ_m ρ_TBL/ρ0): 1 in the mixed regime (paper).
    pub p_t_over_tau_m_rho: Option<f64>,
    /// Simulated time in each regime over the whole run [L/√(E/ρ)].
    pub time_in_regime: std::collections::BTreeMap<String, f64>,
    /// First sliding distance labelled large-particles, if any [L].
    pub large_particles_from: Option<f64>,
}

impl Summary {
    /// Summarises observations; `strength` is σ_m [E].
    pub fn of(observations: &[Observation], strength: f64, transient_fraction: f64) -> Summary {
        let total = observations.len();
        let last = observations.last().map_or(0.0, |o| o.raw.distance);
        let start = transient_fraction * last;
        let large_from = observations
            .iter()
            .find(|o| o.regime == Regime::LargeParticles)
            .map(|o| o.raw.distance);
        let used: Vec<&Observation> = observations
            .iter()
            .filter(|o| o.raw.distance >= start && large_from.is_none_or(|d| o.raw.distance < d))
            .collect();
        let mean = |v: Vec<f64>| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let h = mean(used.iter().map(|o| o.tbl.thickness).collect());
        let rhos: Vec<f64> = used.iter().filter_map(|o| o.rho_tbl).collect();
        let fits = rhos.len();
        let rho = mean(rhos);
        let p_t = mean(used.iter().map(|o| o.raw.p_t_top).collect());
        let p_n = mean(used.iter().map(|o| o.raw.p_n).collect());
        let tau = 0.22 * strength;
        let mut time_in_regime = std::collections::BTreeMap::new();
        for r in [Regime::ShearBand, Regime::Mixed, Regime::LargeParticles] {
            time_in_regime.insert(r.as_str().to_string(), 0.0);
        }
        for w in observations.windows(2) {
            *time_in_regime
                .entry(w[1].regime.as_str().to_string())
                .or_insert(0.0) += w[1].raw.time - w[0].raw.time;
        }
        Summary {
            rule: SUMMARY_RULE,
            frames_used: used.len(),
            frames_total: total,
            distance_range: [
                used.first().map_or(0.0, |o| o.raw.distance),
                used.last().map_or(0.0, |o| o.raw.distance),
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
