//! `thirdbody calibrate junction`: sweeps the junction size d, classifies each test as
//! plastic flow, separated or wear particle, brackets d* and compares it with 32γE/σ_m².

use super::calibrate::{build_calibration_scene, load_calibration_scene, progress_bar};
use super::calibrate_report::{RunInfo, BLUE, GREEN, GREY, ORANGE, PURPLE, RED};
use super::cli::JunctionSweepArgs;
use super::set_threads;
use crate::config::JUNCTION_SCENE;
use crate::measure::{
    bracket, run_junction, DStarBracket, JunctionCheck, JunctionOutcome, JunctionResult,
};
use crate::output::{draw_chart, Chart, ChartSeries as Series, RunDir, SeriesWriter, Style};
use anyhow::Context;
use std::time::Instant;

const EMBEDDED: (&str, &str) = (JUNCTION_SCENE, "<embedded junction scene>");

/// Runs the sweep and writes calibration.json, junction_checks.csv and the charts.
pub fn junction_sweep(args: &JunctionSweepArgs, command_line: &str) -> anyhow::Result<()> {
    let threads = set_threads(args.scene.threads)?;
    let (base, source) = load_calibration_scene(&args.scene, EMBEDDED, &[])?;
    base.junction
        .as_ref()
        .with_context(|| format!("{source}: a junction sweep needs a [junction] scene"))?;
    let target = base.material()?.critical_length();
    let mut sizes: Vec<f64> = if args.sizes.is_empty() {
        args.factors.iter().map(|f| f * target).collect()
    } else {
        args.sizes.clone()
    };
    sizes.sort_by(f64::total_cmp);
    sizes.dedup();
    let dir = RunDir::create(
        args.out.as_deref(),
        &format!("calibrate-junction-{}", base.name),
    )?;
    dir.write("config.toml", &base.to_toml())?;
    let mut csv = SeriesWriter::create(
        &dir.file("junction_checks.csv"),
        &[
            "size",
            "step",
            "travel",
            "travel_over_size",
            "shear_force",
            "junction_stress",
            "bodies_connected",
            "debris_particles",
            "debris_side",
        ],
    )?;
    let mut results: Vec<(JunctionResult, usize, f64)> = Vec::new();
    let mut info = None;
    let mut run_one = |d: f64,
                       results: &mut Vec<(JunctionResult, usize, f64)>|
     -> anyhow::Result<()> {
        let (config, _) =
            load_calibration_scene(&args.scene, EMBEDDED, &[format!("junction.size={d:?}")])?;
        let junction = config
            .junction
            .clone()
            .context("the scene lost its [junction]")?;
        let mut scene = build_calibration_scene(&config, args.quiet)?;
        let thickness = scene.sim.domain.lengths.z;
        let steps = crate::scene::run_and_frame_steps(&config, scene.sim.settings.dt).0;
        let bar = progress_bar(args.quiet, steps, "steps");
        let start = scene.sim.step;
        let t0 = Instant::now();
        let result = run_junction(
            &mut scene.sim,
            &scene.kind,
            &junction,
            config.measurements.min_wear_particles,
            &mut |c: &JunctionCheck| {
                // A separation moves the end on (junction.after_separation).
                if bar.length().is_some_and(|n| c.step - start > n) {
                    bar.set_length(c.step - start);
                }
                bar.set_position(c.step - start);
                bar.set_message(format!(
                    "d = {d:.4} L, travel {:.2} d, detached side {:.2} d",
                    c.travel / d,
                    c.debris_side / d
                ));
            },
        )?;
        bar.finish_and_clear();
        let wall = t0.elapsed().as_secs_f64();
        let rows: Vec<Vec<String>> = result
            .checks
            .iter()
            .map(|c| {
                vec![
                    format!("{d:.6e}"),
                    c.step.to_string(),
                    format!("{:.6e}", c.travel),
                    format!("{:.6e}", c.travel / d),
                    format!("{:.6e}", c.shear_force),
                    format!("{:.6e}", c.shear_force / (d * thickness)),
                    c.bodies_connected.to_string(),
                    c.debris_particles.to_string(),
                    format!("{:.6e}", c.debris_side),
                ]
            })
            .collect();
        csv.write_many(&rows)?;
        println!(
            "d = {d:.4} L ({:.2} d*): {}, largest detached cluster {} particles, side {:.2} d{}, peak junction stress {:.4} E, {} particles, {:.0} s",
            d / target,
            result.outcome.as_str(),
            result.largest_debris_particles,
            result.largest_debris_side / d,
            match (result.detached_at, result.separated_at) {
                (Some(t), _) => format!(" (seen at travel {:.2} d)", t / d),
                (None, Some(t)) => format!(" (bodies apart from travel {:.2} d)", t / d),
                (None, None) => String::new(),
            },
            result.peak_junction_stress,
            scene.sim.len(),
            wall
        );
        info.get_or_insert_with(|| {
            RunInfo::new(&config, &source, command_line, threads, &scene, wall)
        });
        results.push((result, scene.sim.len(), wall));
        Ok(())
    };
    for &d in &sizes {
        run_one(d, &mut results)?;
    }
    for _ in 0..args.refine {
        let b = bracket_of(&results);
        let (Some(lo), Some(hi)) = (b.lower, b.upper) else {
            break;
        };
        run_one((lo * hi).sqrt(), &mut results)?;
    }
    results.sort_by(|a, b| a.0.size.total_cmp(&b.0.size));
    let b = bracket_of(&results);
    let json = serde_json::json!({
        "test": "junction",
        "run": info.map(|i| i.to_json()),
        "target_critical_length": target,
        "bracket": b,
        "bracket_over_target": {
            "lower": b.lower.map(|x| x / target),
            "upper": b.upper.map(|x| x / target),
            "estimate": b.estimate.map(|x| x / target),
        },
        "target_inside_bracket": contains(&b, target),
        "sizes": results.iter().map(|(r, n, wall)| serde_json::json!({
            "size": r.size,
            "size_over_target": r.size / target,
            "outcome": r.outcome,
            "largest_debris_side": r.largest_debris_side,
            "largest_debris_particles": r.largest_debris_particles,
            "detached_at": r.detached_at,
            "separated_at": r.separated_at,
            "peak_shear_force": r.peak_shear_force,
            "peak_junction_stress": r.peak_junction_stress,
            "bodies_connected_at_end": r.bodies_connected_at_end,
            "particles": n,
            "wall_seconds": wall,
        })).collect::<Vec<_>>(),
    });
    dir.write("calibration.json", &serde_json::to_string_pretty(&json)?)?;
    let wear_fraction = base
        .junction
        .as_ref()
        .map(|j| j.wear_fraction)
        .unwrap_or(0.5);
    draw_chart(
        &dir.file("junction.png"),
        &outcome_chart(&results, &b, target, wear_fraction, &base.name),
        (1000, 700),
    )?;
    draw_chart(
        &dir.file("junction_stress.png"),
        &stress_chart(&results, &base.name),
        (1000, 700),
    )?;
    let fmt = |v: Option<f64>| {
        v.map(|x| format!("{x:.4} L ({:.2} d*)", x / target))
            .unwrap_or_else(|| "none".into())
    };
    println!(
        "junction sweep `{}` ({source}), target d* = 32γE/σ_m² = {target:.4} L",
        base.name
    );
    println!(
        "  largest size without wear particle below the first: {}",
        fmt(b.lower)
    );
    println!(
        "  smallest size giving a wear particle:               {}",
        fmt(b.upper)
    );
    println!(
        "  estimate (geometric mean):                          {}",
        fmt(b.estimate)
    );
    println!(
        "  target inside the bracket: {}; outcomes monotonic in d: {}",
        contains(&b, target),
        b.monotonic
    );
    println!("outputs in {}", dir.path.display());
    Ok(())
}

fn bracket_of(results: &[(JunctionResult, usize, f64)]) -> DStarBracket {
    let pairs: Vec<(f64, JunctionOutcome)> =
        results.iter().map(|r| (r.0.size, r.0.outcome)).collect();
    bracket(&pairs)
}

/// Whether d* = `target` lies in (lower, upper]; unknown sides count as open.
fn contains(b: &DStarBracket, target: f64) -> bool {
    b.lower.is_none_or(|l| l < target) && b.upper.is_none_or(|u| target <= u)
}

fn outcome_chart(
    results: &[(JunctionResult, usize, f64)],
    b: &DStarBracket,
    target: f64,
    wear_fraction: f64,
    name: &str,
) -> Chart {
    let pick = |o: JunctionOutcome| -> Vec<(f64, f64)> {
        results
            .iter()
            .filter(|r| r.0.outcome == o)
            .map(|r| (r.0.size, r.0.largest_debris_side / r.0.size))
            .collect()
    };
    let d_max = results.iter().map(|r| r.0.size).fold(target, f64::max) * 1.1;
    let y_max = results
        .iter()
        .map(|r| r.0.largest_debris_side / r.0.size)
        .fold(1.2, f64::max)
        * 1.05;
    let vertical = |label: &str, colour, x: f64| Series {
        label: label.to_string(),
        colour,
        points: vec![(x, 0.0), (x, y_max)],
        style: Style::Dashed,
    };
    let mut series = vec![
        Series {
            label: "plastic flow".into(),
            colour: BLUE,
            points: pick(JunctionOutcome::PlasticFlow),
            style: Style::Markers,
        },
        Series {
            label: "wear particle".into(),
            colour: RED,
            points: pick(JunctionOutcome::WearParticle),
            style: Style::Markers,
        },
        Series {
            label: "separated (no wear particle)".into(),
            colour: PURPLE,
            points: pick(JunctionOutcome::Separated),
            style: Style::Markers,
        },
        Series {
            label: format!("wear threshold {wear_fraction} d"),
            colour: GREY,
            points: vec![(0.0, wear_fraction), (d_max, wear_fraction)],
            style: Style::Dashed,
        },
        vertical("target d* = 32γE/σ_m²", GREEN, target),
    ];
    if let Some(l) = b.lower {
        series.push(vertical("bracket", ORANGE, l));
    }
    if let Some(u) = b.upper {
        series.push(vertical(
            if b.lower.is_some() { "" } else { "bracket" },
            ORANGE,
            u,
        ));
    }
    let fmt = |v: Option<f64>| v.map(|x| format!("{x:.4}")).unwrap_or_else(|| "?".into());
    Chart {
        title: format!("{name}: junction outcome against size"),
        x_label: "junction size d [L]".into(),
        y_label: "largest detached cluster side / d".into(),
        series,
        notes: vec![
            format!("target d* = {target:.4} L"),
            format!("bracket ({}, {}] L", fmt(b.lower), fmt(b.upper)),
            match b.estimate {
                Some(e) => format!("estimate {e:.4} L = {:.2} × target", e / target),
                None => "no two-sided bracket".into(),
            },
        ],
        x_range: Some((0.0, d_max)),
        y_range: Some((0.0, y_max)),
    }
}

fn stress_chart(results: &[(JunctionResult, usize, f64)], name: &str) -> Chart {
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
        .map(|(k, (r, _, _))| {
            let area = r.size * r.thickness;
            Series {
                label: format!("d = {:.4} ({})", r.size, r.outcome.as_str()),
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
