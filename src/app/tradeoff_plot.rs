//! The chart of `thirdbody tradeoff`: per scene, each variant's errors against its
//! speed-up over the default, on log–log axes, with the `fast` preset's targets (5%
//! error, 3× speed) as guides.

use super::tradeoff_table::{SceneResult, FAST_ERROR_BOUND, FAST_SPEEDUP, QUANTITIES};
use super::tradeoff_variants::Role;
use crate::output::{draw_log_chart, LogChart, LogSeries, Marker};
use std::path::Path;

/// Smallest error drawn [%]: smaller ones sit on the axis.
const FLOOR_PERCENT: f64 = 0.01;

/// Writes the chart of one scene as a PNG at `path`.
pub fn write_tradeoff_chart(path: &Path, s: &SceneResult) -> anyhow::Result<()> {
    let speedup = |k: usize| {
        let r = &s.rows[k];
        r.speedup_cpu.unwrap_or(r.speedup_steps)
    };
    let rows = 0..s.rows.len();
    let markers = [Marker::Circle, Marker::Triangle, Marker::Square];
    let mut series: Vec<LogSeries> = QUANTITIES
        .iter()
        .enumerate()
        .map(|(q, name)| {
            let (points, errors) = rows
                .clone()
                .map(|k| {
                    // The reference's own error is 0 by definition: not drawn.
                    let e =
                        s.rows[k].errors[q].filter(|_| s.rows[k].variant.role != Role::Reference);
                    let value = e.map_or(f64::NAN, |e| (100.0 * e.value.abs()).max(FLOOR_PERCENT));
                    ((speedup(k), value), e.map_or(f64::NAN, |e| 100.0 * e.noise))
                })
                .unzip();
            LogSeries {
                label: format!("{name} (± 1 s.e.)"),
                colour: q,
                marker: markers[q],
                points,
                errors: Some(errors),
                point_labels: (q == 0)
                    .then(|| s.rows.iter().map(|r| r.variant.name.clone()).collect()),
            }
        })
        .collect();
    series.push(LogSeries {
        label: "energy-balance residual".into(),
        colour: 3,
        marker: Marker::Cross,
        points: rows
            .clone()
            .map(|k| {
                let v = s.rows[k].energy_residual().unwrap_or(f64::NAN);
                (speedup(k), (100.0 * v).max(FLOOR_PERCENT))
            })
            .collect(),
        errors: None,
        point_labels: None,
    });
    let finite = |v: &f64| v.is_finite() && *v > 0.0;
    let xs: Vec<f64> = series[0]
        .points
        .iter()
        .map(|p| p.0)
        .filter(finite)
        .collect();
    let ys: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(finite)
        .collect();
    let range = |v: &[f64], must: f64| {
        let lo = v.iter().copied().fold(must, f64::min);
        let hi = v.iter().copied().fold(must, f64::max);
        (lo / 1.6, hi * 1.6)
    };
    let chart = LogChart {
        title: format!(
            "{}: error against speed-up (reference: fine dt, f64)",
            s.name
        ),
        x_label: "speed-up over the default (CPU time of the steps)".into(),
        y_label: "|relative error| [%]".into(),
        series,
        horizontal_guides: vec![(100.0 * FAST_ERROR_BOUND, "5% error".into())],
        vertical_guides: vec![(FAST_SPEEDUP, "3× speed".into())],
        x_range: range(&xs, FAST_SPEEDUP),
        y_range: range(&ys, 100.0 * FAST_ERROR_BOUND),
    };
    draw_log_chart(path, &chart, (1000, 680))
}
