//! The junction sweep's charts: each test's outcome against its size, the shear stress
//! on the junction against travel, and (with several realisations) the fraction of
//! each size's tests that made a wear particle.

use super::calibrate_report::{BLUE, GREEN, GREY, ORANGE, PURPLE, RED};
use super::junction_run::JunctionRun;
use crate::measure::{DStarBracket, JunctionOutcome, SizeTally};
use crate::output::{Chart, ChartSeries as Series, Style};

/// junction.png: each test's largest detached cluster side / d against its size d,
/// marked by outcome, with the wear threshold, the target d* and the bracket.
pub(super) fn outcome_chart(
    results: &[JunctionRun],
    b: &DStarBracket,
    target: f64,
    wear_fraction: f64,
    realisations: usize,
    name: &str,
) -> Chart {
    let d_max = d_max(results.iter().map(|r| r.result.size), target);
    let y_max = results
        .iter()
        .map(|r| r.result.largest_debris_side / r.result.size)
        .fold(1.2, f64::max)
        * 1.05;
    let mut series = outcome_markers(results);
    series.push(Series {
        label: format!("wear threshold {wear_fraction} d"),
        colour: GREY,
        points: vec![(0.0, wear_fraction), (d_max, wear_fraction)],
        style: Style::Dashed,
    });
    series.extend(target_and_bracket_lines(b, target, y_max));
    Chart {
        title: format!("{name}: junction outcome against size"),
        x_label: "junction size d [L]".into(),
        y_label: "largest detached cluster side / d".into(),
        series,
        notes: outcome_notes(b, target, realisations),
        x_range: Some((0.0, d_max)),
        y_range: Some((0.0, y_max)),
    }
}

/// The tests as markers, (d, largest detached side / d), one series per outcome.
fn outcome_markers(results: &[JunctionRun]) -> Vec<Series> {
    let markers = |label: &str, colour, o: JunctionOutcome| Series {
        label: label.to_string(),
        colour,
        points: results
            .iter()
            .map(|r| &r.result)
            .filter(|r| r.outcome == o)
            .map(|r| (r.size, r.largest_debris_side / r.size))
            .collect(),
        style: Style::Markers,
    };
    vec![
        markers("plastic flow", BLUE, JunctionOutcome::PlasticFlow),
        markers("wear particle", RED, JunctionOutcome::WearParticle),
        markers(
            "separated (no wear particle)",
            PURPLE,
            JunctionOutcome::Separated,
        ),
    ]
}

/// The outcome chart's notes: the target, the bracket, the estimate and, with several
/// realisations, where their counts are.
fn outcome_notes(b: &DStarBracket, target: f64, realisations: usize) -> Vec<String> {
    let mut notes = vec![
        format!("target d* = {target:.4} L"),
        bracket_note(b),
        match b.estimate {
            Some(e) => format!("estimate {e:.4} L = {:.2} × target", e / target),
            None => "no two-sided bracket".into(),
        },
    ];
    if realisations > 1 {
        notes.push(format!(
            "{realisations} realisations per size: markers overlap (counts: junction_probability.png)"
        ));
    }
    notes
}

/// Dashed vertical lines from 0 to `y_max`: the target d* (green) and the bracket's
/// bounds (orange, one legend entry).
fn target_and_bracket_lines(b: &DStarBracket, target: f64, y_max: f64) -> Vec<Series> {
    let vertical = |label: &str, colour, x: f64| Series {
        label: label.to_string(),
        colour,
        points: vec![(x, 0.0), (x, y_max)],
        style: Style::Dashed,
    };
    let mut lines = vec![vertical("target d* = 32γE/σ_m²", GREEN, target)];
    for (k, x) in [b.lower, b.upper].into_iter().flatten().enumerate() {
        lines.push(vertical(if k == 0 { "bracket" } else { "" }, ORANGE, x));
    }
    lines
}

/// "bracket (lower, upper] L", an unknown bound as "?".
fn bracket_note(b: &DStarBracket) -> String {
    let fmt = |v: Option<f64>| v.map_or("?".into(), |x| format!("{x:.4}"));
    format!("bracket ({}, {}] L", fmt(b.lower), fmt(b.upper))
}

/// The chart's d axis: 10% beyond the largest size (or the target).
fn d_max(sizes: impl Iterator<Item = f64>, target: f64) -> f64 {
    sizes.fold(target, f64::max) * 1.1
}

/// Fraction of each size's realisations that made a wear particle, against d.
pub(super) fn probability_chart(
    tallies: &[SizeTally],
    b: &DStarBracket,
    target: f64,
    name: &str,
) -> Chart {
    let d_max = d_max(tallies.iter().map(|t| t.size), target);
    let runs = tallies.iter().map(|t| t.runs).max().unwrap_or(1);
    let mut series = vec![
        Series {
            label: "fraction with a wear particle".into(),
            colour: RED,
            points: tallies
                .iter()
                .map(|t| (t.size, t.wear_fraction()))
                .collect(),
            style: Style::Markers,
        },
        Series {
            label: "half".into(),
            colour: GREY,
            points: vec![(0.0, 0.5), (d_max, 0.5)],
            style: Style::Dashed,
        },
    ];
    series.extend(target_and_bracket_lines(b, target, 1.05));
    Chart {
        title: format!("{name}: detachment against junction size ({runs} realisations per size)"),
        x_label: "junction size d [L]".into(),
        y_label: "fraction of realisations with a wear particle".into(),
        series,
        notes: [format!("target d* = {target:.4} L"), bracket_note(b)]
            .into_iter()
            .chain(tallies.iter().map(|t| {
                format!(
                    "d = {:.4} L: wear particle {}/{}",
                    t.size, t.wear_particle, t.runs
                )
            }))
            .collect(),
        x_range: Some((0.0, d_max)),
        y_range: Some((0.0, 1.05)),
    }
}

/// junction_stress.png: the shear stress on each test's junction, shear force / (d B)
/// \[E\], against the top body's travel / d.
pub(super) fn stress_chart(results: &[JunctionRun], name: &str) -> Chart {
    let palette = [
        BLUE,
        ORANGE,
        GREEN,
        RED,
        (148, 103, 189),
        (140, 86, 75),
        (227, 119, 194),
        GREY,
    ];
    let series = results
        .iter()
        .enumerate()
        .map(|(k, run)| {
            let r = &run.result;
            let area = r.size * r.thickness;
            Series {
                label: format!(
                    "d = {:.4} at x = {:.2} L_x ({})",
                    r.size,
                    run.position,
                    r.outcome.as_str()
                ),
                colour: palette[k % palette.len()],
                points: r
                    .checks
                    .iter()
                    .map(|c| (c.travel / r.size, c.shear_force / area))
                    .collect(),
                style: Style::Line,
            }
        })
        .collect();
    Chart {
        title: format!("{name}: shear stress on the junction"),
        x_label: "top-body travel / d".into(),
        y_label: "shear force / (d B) [E]".into(),
        series,
        notes: Vec::new(),
        x_range: None,
        y_range: None,
    }
}
