//! `profiles.csv`: the velocity and density profiles of every frame, one row per bin.

use crate::measure::Observation;

/// Columns of `profiles.csv`.
pub const PROFILE_COLUMNS: [&str; 11] = [
    "step",
    "distance",
    "bin",
    "y_over_h",
    "count",
    "v_frame_over_v0",
    "v_avg_over_v0",
    "v_fluctuation_over_v0",
    "density",
    "density_smoothed",
    "density_fit",
];

/// Rows of one observation: per bin, the frame's own mean v_x/v0 and particle count
/// (what `thirdbody analyze` re-averages), the time-averaged profile, the frame's rms
/// speed about the bin's mean velocity over v0, and the density profile ρ/ρ0 (raw,
/// Savitzky–Golay, fitted Gaussian).
pub fn profile_rows(o: &Observation) -> Vec<Vec<String>> {
    let n = o.raw.density.len();
    let f = |v: f64| format!("{v:.6e}");
    (0..n)
        .map(|k| {
            let count = o.raw.velocity_count[k];
            let v_frame = (count > 0)
                .then(|| o.raw.velocity_sum[k] / count as f64 / o.raw.velocity)
                .filter(|v| v.is_finite());
            vec![
                o.raw.step.to_string(),
                f(o.raw.distance),
                k.to_string(),
                f((k as f64 + 0.5) / n as f64),
                count.to_string(),
                v_frame.map(f).unwrap_or_default(),
                o.velocity_profile[k].map(f).unwrap_or_default(),
                o.raw.velocity_fluctuation[k].map(f).unwrap_or_default(),
                f(o.raw.density[k]),
                f(o.density_smoothed[k]),
                o.density_fit[k].map(f).unwrap_or_default(),
            ]
        })
        .collect()
}
