//! The chart of `thirdbody tradeoff`: per scene, each variant's errors against its
//! speed-up over the default, on log–log axes, with the `fast` preset's targets (5%
//! error, 3× speed) as guides. Drawn from [`ChartPoint`]s, which come from a finished
//! comparison or from its `tradeoff.csv` (`thirdbody tradeoff --replot DIR`).

use super::tradeoff_table::{Row, SceneResult, FAST_ERROR_BOUND, FAST_SPEEDUP, QUANTITIES};
use super::tradeoff_variants::Role;
use crate::measure::RelativeError;
use crate::output::{draw_log_chart, LogChart, LogSeries, Marker};
use std::path::Path;

/// Smallest error drawn [%]: smaller ones sit on the axis.
const FLOOR_PERCENT: f64 = 0.01;

/// What the chart shows of one variant.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartPoint {
    /// Variant name.
    pub name: String,
    /// The reference (its own errors are 0 by definition and not drawn).
    pub reference: bool,
    /// Speed-up over the default (None for a run that stopped early: not drawn).
    pub speedup: Option<f64>,
    /// Errors of p_T, ρ_TBL/ρ0, h_TBL/H against the reference.
    pub errors: [Option<RelativeError>; 3],
    /// |ΔE − W_in + D|/W_in.
    pub energy_residual: Option<f64>,
}

impl ChartPoint {
    /// The point of a table row: CPU speed-up, else particle-steps speed-up.
    pub fn of(r: &Row) -> Self {
        ChartPoint {
            name: r.variant.name.clone(),
            reference: r.variant.role == Role::Reference,
            speedup: r.speedup_cpu.or(r.speedup_steps),
            errors: r.errors,
            energy_residual: r.energy_residual(),
        }
    }
}

/// The chart file of each scene, in order: `tradeoff-<scene>.png`, numbered when a
/// name repeats.
pub fn chart_files(scenes: &[String]) -> Vec<String> {
    let mut stems: Vec<String> = Vec::new();
    for name in scenes {
        let mut stem = format!("tradeoff-{name}");
        if stems.contains(&stem) {
            stem = format!("{stem}-{}", stems.len());
        }
        stems.push(stem);
    }
    stems.into_iter().map(|s| s + ".png").collect()
}

/// Writes the chart of one scene.
pub fn write_scene_chart(path: &Path, s: &SceneResult) -> anyhow::Result<()> {
    let points: Vec<ChartPoint> = s.rows.iter().map(ChartPoint::of).collect();
    write_tradeoff_chart(path, &s.name, &points)
}

/// Writes the chart of scene `name` from its points as a PNG at `path`.
pub fn write_tradeoff_chart(path: &Path, name: &str, rows: &[ChartPoint]) -> anyhow::Result<()> {
    let x = |r: &ChartPoint| r.speedup.unwrap_or(f64::NAN);
    let markers = [Marker::Circle, Marker::Triangle, Marker::Square];
    let mut series: Vec<LogSeries> = QUANTITIES
        .iter()
        .enumerate()
        .map(|(q, label)| {
            let (points, errors) = rows
                .iter()
                .map(|r| {
                    let e = r.errors[q].filter(|_| !r.reference);
                    let value = e.map_or(f64::NAN, |e| (100.0 * e.value.abs()).max(FLOOR_PERCENT));
                    ((x(r), value), e.map_or(f64::NAN, |e| 100.0 * e.noise))
                })
                .unzip();
            LogSeries {
                label: format!("{label} (± 1 s.e.)"),
                colour: q,
                marker: markers[q],
                points,
                errors: Some(errors),
                point_labels: (q == 0).then(|| rows.iter().map(|r| r.name.clone()).collect()),
            }
        })
        .collect();
    series.push(LogSeries {
        label: "energy-balance residual".into(),
        colour: 3,
        marker: Marker::Cross,
        points: rows
            .iter()
            .map(|r| {
                let v = r.energy_residual.unwrap_or(f64::NAN);
                (x(r), (100.0 * v).max(FLOOR_PERCENT))
            })
            .collect(),
        errors: None,
        point_labels: None,
    });
    let finite = |v: &f64| v.is_finite() && *v > 0.0;
    let xs: Vec<f64> = rows.iter().map(x).filter(finite).collect();
    let ys: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().filter(|p| p.0.is_finite()).map(|p| p.1))
        .filter(finite)
        .collect();
    // `headroom` above the largest value keeps the legend (upper right) off the points.
    let range = |v: &[f64], must: f64, headroom: f64| {
        let lo = v.iter().copied().fold(must, f64::min);
        let hi = v.iter().copied().fold(must, f64::max);
        (lo / 1.6, hi * headroom)
    };
    let chart = LogChart {
        title: format!("{name}: error against speed-up (reference: fine dt, f64)"),
        x_label: "speed-up over the default (CPU time of the steps)".into(),
        y_label: "|relative error| [%]".into(),
        series,
        horizontal_guides: vec![(100.0 * FAST_ERROR_BOUND, "5% error".into())],
        vertical_guides: vec![(FAST_SPEEDUP, "3× speed".into())],
        x_range: range(&xs, FAST_SPEEDUP, 1.6),
        y_range: range(&ys, 100.0 * FAST_ERROR_BOUND, 12.0),
    };
    draw_log_chart(path, &chart, (1000, 680))
}

/// The chart points of every scene in a `tradeoff.csv`, scenes in order of first
/// appearance. A run that stopped early (status other than `completed`) gets no
/// speed-up.
pub fn chart_points_from_csv(text: &str) -> anyhow::Result<Vec<(String, Vec<ChartPoint>)>> {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header = split_csv_line(lines.next().unwrap_or(""));
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| anyhow::anyhow!("tradeoff.csv: no column `{name}`"))
    };
    let cols = (
        col("scene")?,
        col("variant")?,
        col("status")?,
        [col("speedup_cpu")?, col("speedup_particle_steps")?],
        [col("err_p_t")?, col("err_rho_tbl")?, col("err_h_tbl")?],
        [
            col("noise_p_t")?,
            col("noise_rho_tbl")?,
            col("noise_h_tbl")?,
        ],
        col("energy_residual")?,
    );
    let mut scenes: Vec<(String, Vec<ChartPoint>)> = Vec::new();
    for (k, line) in lines.enumerate() {
        let cells = split_csv_line(line);
        if cells.len() != header.len() {
            anyhow::bail!(
                "tradeoff.csv line {}: {} cells, the header has {}",
                k + 2,
                cells.len(),
                header.len()
            );
        }
        let number = |c: usize| cells[c].parse::<f64>().ok();
        let (scene, variant, status, speed, err, noise, energy) = &cols;
        let completed = cells[*status] == "completed";
        let point = ChartPoint {
            name: cells[*variant].clone(),
            reference: cells[*variant] == "reference",
            speedup: number(speed[0]).or(number(speed[1])).filter(|_| completed),
            errors: std::array::from_fn(|q| {
                Some(RelativeError {
                    value: number(err[q])?,
                    noise: number(noise[q]).unwrap_or(f64::NAN),
                })
            }),
            energy_residual: number(*energy),
        };
        match scenes.iter_mut().find(|(n, _)| *n == cells[*scene]) {
            Some((_, points)) => points.push(point),
            None => scenes.push((cells[*scene].clone(), vec![point])),
        }
    }
    Ok(scenes)
}

/// The cells of a CSV line: fields separated by commas, a field in double quotes may
/// hold commas and doubled quotes.
fn split_csv_line(line: &str) -> Vec<String> {
    let (mut cells, mut cell, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cell.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => cells.push(std::mem::take(&mut cell)),
            (c, _) => cell.push(c),
        }
    }
    cells.push(cell);
    cells
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_lines_split_with_quoted_fields() {
        let cells = split_csv_line(r#"a,"x=""mixed"", y=1",,3.5"#);
        assert_eq!(cells, ["a", "x=\"mixed\", y=1", "", "3.5"]);
    }

    #[test]
    fn chart_points_come_back_from_the_csv() {
        let csv = "scene,variant,status,speedup_cpu,speedup_particle_steps,err_p_t,noise_p_t,\
                   err_rho_tbl,noise_rho_tbl,err_h_tbl,noise_h_tbl,energy_residual\n\
                   s,reference,completed,0.25,0.25,0,0.01,0,0.01,0,0.03,1e-4\n\
                   s,dt0.3,blew-up,4.7,4.7,0.014,0.011,,,0.061,0.022,0.01\n\
                   t,default,completed,,1,0.01,0.02,0.0,0.01,0.05,0.03,0.001\n";
        let scenes = chart_points_from_csv(csv).unwrap();
        assert_eq!(scenes.len(), 2);
        let (name, points) = &scenes[0];
        assert_eq!((name.as_str(), points.len()), ("s", 2));
        assert!(points[0].reference && points[0].speedup == Some(0.25));
        // A blown-up run is not placed on the speed axis; a missing error stays missing.
        assert_eq!(points[1].speedup, None);
        assert!(points[1].errors[1].is_none());
        assert_eq!(points[1].errors[2].unwrap().value, 0.061);
        // No CPU clock: the particle-steps speed-up.
        assert_eq!(scenes[1].1[0].speedup, Some(1.0));
        assert!(chart_points_from_csv("scene,variant\n").is_err());
    }
}
