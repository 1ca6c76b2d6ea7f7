//! `thirdbody calibrate junction`: sweeps the junction size d, classifies each test as
//! plastic flow, separated or wear particle, brackets d* and compares it with 32γE/σ_m².
//! With `--realisations N` every size is tested N times, the junction cut at N x
//! positions of the same packing, and the bracket uses each size's majority outcome.

use super::calibrate_report::{RunInfo, BLUE, GREEN, GREY, ORANGE, PURPLE, RED};
use super::calibration_scene::{build_calibration_scene, load_calibration_scene, progress_bar};
use super::options::JunctionSweepOptions;
use crate::config::JUNCTION_SCENE;
use crate::measure::{
    bracket, tally, DStarBracket, JunctionCheck, JunctionOutcome, JunctionResult, SizeTally,
};
use crate::output::{draw_chart, Chart, ChartSeries as Series, RunDir, SeriesWriter, Style};
use crate::runner::set_threads;
use crate::study::run_junction;
use anyhow::Context;
use std::time::Instant;

const EMBEDDED: (&str, &str) = (JUNCTION_SCENE, "<embedded junction scene>");

/// One junction test of the sweep.
struct JunctionRun {
    result: JunctionResult,
    /// x of the junction's centre [× L_x].
    position: f64,
    /// Particles in the test [-].
    particles: usize,
    /// Wall time [s].
    wall: f64,
}

/// Runs the sweep and writes calibration.json, junction_checks.csv and the charts.
pub fn junction_sweep(args: &JunctionSweepOptions, command_line: &str) -> anyhow::Result<()> {
    let threads = set_threads(args.scene.threads)?;
    let (base, source) = load_calibration_scene(&args.scene, EMBEDDED, &[])?;
    base.junction
        .as_ref()
        .with_context(|| format!("{source}: a junction sweep needs a [junction] scene"))?;
    let target = base.material()?.critical_length();
    let realisations = args.realisations as usize; // ≥ 1 (the argument's range)
    let first_position = base.junction.as_ref().map_or(0.5, |j| j.position);
    // Realisation k's junction centre, a k/N turn of the periodic x axis on.
    let positions: Vec<f64> = (0..realisations)
        .map(|k| (first_position + k as f64 / realisations as f64).fract())
        .collect();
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
            "position",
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
    let mut results: Vec<JunctionRun> = Vec::new();
    let mut info = None;
    let mut run_one = |d: f64,
                       position: f64,
                       results: &mut Vec<JunctionRun>|
     -> anyhow::Result<()> {
        let (config, _) = load_calibration_scene(
            &args.scene,
            EMBEDDED,
            &[
                format!("junction.size={d:?}"),
                format!("junction.position={position:?}"),
            ],
        )?;
        let junction = config
            .junction
            .clone()
            .context("the scene lost its [junction]")?;
        let mut scene = build_calibration_scene(&config, args.quiet)?;
        let thickness = scene.sim.domain.lengths.z;
        let steps = crate::scene::run_and_frame_steps(&config, scene.sim.settings.dt)?.0;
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
                    "d = {d:.4} L at x = {position:.3} L_x, travel {:.2} d, detached side {:.2} d",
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
                    format!("{position:.6}"),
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
            "d = {d:.4} L ({:.2} d*, x = {position:.3} L_x): {}, largest detached cluster {} particles, side {:.2} d{}, peak junction stress {:.4} E, {} particles, {:.0} s",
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
        results.push(JunctionRun {
            result,
            position,
            particles: scene.sim.len(),
            wall,
        });
        Ok(())
    };
    for &d in &sizes {
        for &x in &positions {
            run_one(d, x, &mut results)?;
        }
    }
    for _ in 0..args.refine {
        let b = bracket(&counted_outcomes(&tally_of(&results)));
        let (Some(lo), Some(hi)) = (b.lower, b.upper) else {
            break;
        };
        for &x in &positions {
            run_one((lo * hi).sqrt(), x, &mut results)?;
        }
    }
    results.sort_by(|a, b| a.result.size.total_cmp(&b.result.size));
    let tallies = tally_of(&results);
    let b = bracket(&counted_outcomes(&tallies));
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
        "realisations": realisations,
        "tallies": tallies.iter().map(|t| serde_json::json!({
            "size": t.size,
            "size_over_target": t.size / target,
            "runs": t.runs,
            "wear_particle": t.wear_particle,
            "separated": t.separated,
            "plastic_flow": t.plastic_flow,
            "wear_fraction": t.wear_fraction(),
            "counted_as": t.outcome(),
        })).collect::<Vec<_>>(),
        "sizes": results.iter().map(|run| { let r = &run.result; serde_json::json!({
            "size": r.size,
            "size_over_target": r.size / target,
            "position": run.position,
            "outcome": r.outcome,
            "largest_debris_side": r.largest_debris_side,
            "largest_debris_particles": r.largest_debris_particles,
            "detached_at": r.detached_at,
            "separated_at": r.separated_at,
            "peak_shear_force": r.peak_shear_force,
            "peak_junction_stress": r.peak_junction_stress,
            "bodies_connected_at_end": r.bodies_connected_at_end,
            "particles": run.particles,
            "wall_seconds": run.wall,
        })}).collect::<Vec<_>>(),
    });
    dir.write("calibration.json", &serde_json::to_string_pretty(&json)?)?;
    let wear_fraction = base
        .junction
        .as_ref()
        .map(|j| j.wear_fraction)
        .unwrap_or(0.5);
    draw_chart(
        &dir.file("junction.png"),
        &outcome_chart(
            &results,
            &b,
            target,
            wear_fraction,
            realisations,
            &base.name,
        ),
        (1000, 700),
    )?;
    draw_chart(
        &dir.file("junction_stress.png"),
        &stress_chart(&results, &base.name),
        (1000, 700),
    )?;
    if realisations > 1 {
        draw_chart(
            &dir.file("junction_probability.png"),
            &probability_chart(&tallies, &b, target, &base.name),
            (1000, 700),
        )?;
    }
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
    if realisations > 1 {
        println!("  realisations per size: {realisations} (a size counts as making wear particles from half of them)");
        for t in &tallies {
            println!(
                "    d = {:.4} L ({:.2} d*): wear particle {}/{}, separated {}, plastic flow {}",
                t.size,
                t.size / target,
                t.wear_particle,
                t.runs,
                t.separated,
                t.plastic_flow
            );
        }
    }
    println!(
        "  target inside the bracket: {}; outcomes monotonic in d: {}",
        contains(&b, target),
        b.monotonic
    );
    println!("outputs in {}", dir.path.display());
    Ok(())
}

fn tally_of(results: &[JunctionRun]) -> Vec<SizeTally> {
    let pairs: Vec<(f64, JunctionOutcome)> = results
        .iter()
        .map(|r| (r.result.size, r.result.outcome))
        .collect();
    tally(&pairs)
}

/// Each size with the outcome it counts as (its realisations' majority).
fn counted_outcomes(tallies: &[SizeTally]) -> Vec<(f64, JunctionOutcome)> {
    tallies.iter().map(|t| (t.size, t.outcome())).collect()
}

/// Whether d* = `target` lies in (lower, upper]; unknown sides count as open.
fn contains(b: &DStarBracket, target: f64) -> bool {
    b.lower.is_none_or(|l| l < target) && b.upper.is_none_or(|u| target <= u)
}

fn outcome_chart(
    results: &[JunctionRun],
    b: &DStarBracket,
    target: f64,
    wear_fraction: f64,
    realisations: usize,
    name: &str,
) -> Chart {
    let pick = |o: JunctionOutcome| -> Vec<(f64, f64)> {
        results
            .iter()
            .map(|r| &r.result)
            .filter(|r| r.outcome == o)
            .map(|r| (r.size, r.largest_debris_side / r.size))
            .collect()
    };
    let d_max = d_max(results.iter().map(|r| r.result.size), target);
    let y_max = results
        .iter()
        .map(|r| r.result.largest_debris_side / r.result.size)
        .fold(1.2, f64::max)
        * 1.05;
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
    ];
    series.extend(target_and_bracket_lines(b, target, y_max));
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
    Chart {
        title: format!("{name}: junction outcome against size"),
        x_label: "junction size d [L]".into(),
        y_label: "largest detached cluster side / d".into(),
        series,
        notes,
        x_range: Some((0.0, d_max)),
        y_range: Some((0.0, y_max)),
    }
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
fn probability_chart(tallies: &[SizeTally], b: &DStarBracket, target: f64, name: &str) -> Chart {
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

fn stress_chart(results: &[JunctionRun], name: &str) -> Chart {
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
