//! `thirdbody calibrate junction`: sweeps the junction size d, classifies each test as
//! plastic flow, separated or wear particle, brackets d* and compares it with 32γE/σ_m².
//! With `--realisations N` every size is tested N times, the junction cut at N x
//! positions of the same packing, and the bracket uses each size's majority outcome.
//! The charts are in `junction_charts.rs`.

use super::calibrate_report::RunInfo;
use super::calibration_scene::{build_calibration_scene, load_calibration_scene};
use super::junction_charts::{outcome_chart, probability_chart, stress_chart};
pub use super::junction_run::JunctionRun;
use super::options::JunctionSweepOptions;
use crate::config::{SceneConfig, JUNCTION_SCENE};
use crate::measure::{
    bracket, tally, DStarBracket, JunctionCheck, JunctionOutcome, JunctionResult, SizeTally,
};
use crate::output::{draw_chart, RunDir, SeriesWriter};
use crate::runner::set_threads;
use crate::runner::Progress;
use crate::scene::Scene;
use crate::study::run_junction;
use anyhow::Context;
use std::path::PathBuf;
use std::time::Instant;

const EMBEDDED: (&str, &str) = (JUNCTION_SCENE, "<embedded junction scene>");

/// The columns of junction_checks.csv.
const CHECK_COLUMNS: [&str; 10] = [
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
];

/// What a junction sweep measured. Its `Display` is the terminal's summary: the
/// bracket against the target, each size's tally (with several realisations) and the
/// output folder.
#[derive(Debug, Clone, PartialEq)]
pub struct JunctionSweep {
    /// The scene's name.
    pub name: String,
    /// Where the scene came from (its file, or the embedded scene).
    pub source: String,
    /// The model's d* = 32γE/σ_m² \[L\].
    pub target: f64,
    /// Tests per size [-].
    pub realisations: usize,
    /// Every test, by size (a size's realisations in the order they ran).
    pub runs: Vec<JunctionRun>,
    /// Each size's outcomes, by size.
    pub tallies: Vec<SizeTally>,
    /// d* bracketed by the sizes' majority outcomes.
    pub bracket: DStarBracket,
    /// Whether the target lies in the bracket (unknown bounds count as open).
    pub target_inside_bracket: bool,
    /// The folder of the outputs.
    pub out: PathBuf,
}

/// Runs the sweep, writes config.toml, calibration.json, junction_checks.csv and the
/// charts, and returns what it measured. Says through `progress` what each test's
/// packing reached, with a bar over each test's steps, and gives each test's outcome
/// line as a partial result as soon as the test ends.
pub fn junction_sweep(
    args: &JunctionSweepOptions,
    command_line: &str,
    progress: &dyn Progress,
) -> anyhow::Result<JunctionSweep> {
    let threads = set_threads(args.scene.threads)?;
    let (base, source) = load_calibration_scene(&args.scene, EMBEDDED, &[])?;
    let wear_fraction = base
        .junction
        .as_ref()
        .with_context(|| format!("{source}: a junction sweep needs a [junction] scene"))?
        .wear_fraction;
    let plan = Plan::new(args, &base)?;
    let dir = RunDir::create(
        args.out.as_deref(),
        &format!("calibrate-junction-{}", base.name),
    )?;
    dir.write("config.toml", &base.to_toml())?;
    let mut tests = Tests {
        args,
        progress,
        source: &source,
        command_line,
        threads,
        target: plan.target,
        csv: SeriesWriter::create(&dir.file("junction_checks.csv"), &CHECK_COLUMNS)?,
        info: None,
    };
    let runs = tests.run_plan(&plan)?;
    let info = tests.info.take();
    let sweep = JunctionSweep::of(runs, &plan, &base.name, &source, dir.path.clone());
    let json = calibration_json(&sweep, info);
    dir.write("calibration.json", &serde_json::to_string_pretty(&json)?)?;
    draw_charts(&dir, &sweep, wear_fraction)?;
    Ok(sweep)
}

/// The sizes and junction positions a sweep tests.
struct Plan {
    /// The model's d* [L].
    target: f64,
    /// The sizes, ascending, without repeats [L].
    sizes: Vec<f64>,
    /// The junction centres of the realisations [× L_x].
    positions: Vec<f64>,
    /// Refinement rounds after the sizes.
    refine: u32,
}

impl Plan {
    fn new(args: &JunctionSweepOptions, base: &SceneConfig) -> anyhow::Result<Self> {
        let target = base.material()?.critical_length();
        if !(1..=64).contains(&args.realisations) {
            anyhow::bail!(
                "realisations = {}: a junction sweep tests each size 1 to 64 times",
                args.realisations
            );
        }
        let realisations = args.realisations as usize;
        let first_position = base.junction.as_ref().map_or(0.5, |j| j.position);
        // Realisation k's junction centre, a k/N turn of the periodic x axis on.
        let positions = (0..realisations)
            .map(|k| (first_position + k as f64 / realisations as f64).fract())
            .collect();
        let mut sizes: Vec<f64> = if args.sizes.is_empty() {
            args.factors.iter().map(|f| f * target).collect()
        } else {
            args.sizes.clone()
        };
        sizes.sort_by(f64::total_cmp);
        sizes.dedup();
        Ok(Plan {
            target,
            sizes,
            positions,
            refine: args.refine,
        })
    }
}

/// Runs the tests of a sweep, each written to junction_checks.csv and given to
/// `progress` as a partial result.
struct Tests<'a> {
    args: &'a JunctionSweepOptions,
    progress: &'a dyn Progress,
    source: &'a str,
    command_line: &'a str,
    threads: usize,
    target: f64,
    csv: SeriesWriter,
    /// The first test's metadata.
    info: Option<RunInfo>,
}

/// A test run: its scene, as the run left it, and what it measured.
struct Finished {
    config: SceneConfig,
    scene: Scene,
    /// The scene's thickness B [L].
    thickness: f64,
    result: JunctionResult,
    /// Wall time [s].
    wall: f64,
}

impl Tests<'_> {
    /// Every size at every position, then each refinement: every position at the
    /// geometric mean of the bracket so far, while it has two sides.
    fn run_plan(&mut self, plan: &Plan) -> anyhow::Result<Vec<JunctionRun>> {
        let mut runs = Vec::new();
        for &d in &plan.sizes {
            for &x in &plan.positions {
                runs.push(self.run(d, x)?);
            }
        }
        for _ in 0..plan.refine {
            let b = bracket(&counted_outcomes(&tally_of(&runs)));
            let (Some(lo), Some(hi)) = (b.lower, b.upper) else {
                break;
            };
            for &x in &plan.positions {
                runs.push(self.run((lo * hi).sqrt(), x)?);
            }
        }
        Ok(runs)
    }

    /// Tests size `d` at `position`, writes its checks and reports its outcome.
    fn run(&mut self, d: f64, position: f64) -> anyhow::Result<JunctionRun> {
        let f = self.run_test(d, position)?;
        self.csv
            .write_many(&check_rows(&f.result, d, position, f.thickness))?;
        self.progress
            .partial(&test_line(&f, d, position, self.target));
        self.info.get_or_insert_with(|| {
            RunInfo::new(
                &f.config,
                self.source,
                self.command_line,
                self.threads,
                &f.scene,
                f.wall,
            )
        });
        Ok(JunctionRun {
            particles: f.scene.sim.len(),
            result: f.result,
            position,
            wall: f.wall,
        })
    }

    /// Builds the scene with the junction of size `d` at `position` and runs its test.
    fn run_test(&self, d: f64, position: f64) -> anyhow::Result<Finished> {
        let (config, _) = load_calibration_scene(
            &self.args.scene,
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
        let mut scene = build_calibration_scene(&config, self.progress)?;
        let thickness = scene.sim.domain.lengths.z;
        let steps = crate::scene::run_and_frame_steps(&config, scene.sim.settings.dt)?.0;
        let bar = self.progress.bar(steps, "steps");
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
        Ok(Finished {
            config,
            scene,
            thickness,
            result,
            wall: t0.elapsed().as_secs_f64(),
        })
    }
}

/// The rows of junction_checks.csv for one test of size `d` at `position`.
fn check_rows(result: &JunctionResult, d: f64, position: f64, thickness: f64) -> Vec<Vec<String>> {
    result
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
        .collect()
}

/// One test's outcome line: its size against the target d*, its outcome, its largest
/// detached cluster, its peak stress, particles and wall time.
fn test_line(f: &Finished, d: f64, position: f64, target: f64) -> String {
    let result = &f.result;
    format!(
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
        f.scene.sim.len(),
        f.wall
    )
}

impl JunctionSweep {
    /// The sweep of the tests `runs`, sorted by size, tallied and bracketed.
    fn of(mut runs: Vec<JunctionRun>, plan: &Plan, name: &str, source: &str, out: PathBuf) -> Self {
        runs.sort_by(|a, b| a.result.size.total_cmp(&b.result.size));
        let tallies = tally_of(&runs);
        let bracket = bracket(&counted_outcomes(&tallies));
        JunctionSweep {
            name: name.to_string(),
            source: source.to_string(),
            target: plan.target,
            realisations: plan.positions.len(),
            runs,
            tallies,
            target_inside_bracket: contains(&bracket, plan.target),
            bracket,
            out,
        }
    }
}

/// calibration.json: the run's metadata (`info`), the bracket, the tallies and every
/// test.
fn calibration_json(s: &JunctionSweep, info: Option<RunInfo>) -> serde_json::Value {
    let (b, target) = (&s.bracket, s.target);
    serde_json::json!({
        "test": "junction",
        "run": info.map(|i| i.to_json()),
        "target_critical_length": target,
        "bracket": b,
        "bracket_over_target": {
            "lower": b.lower.map(|x| x / target),
            "upper": b.upper.map(|x| x / target),
            "estimate": b.estimate.map(|x| x / target),
        },
        "target_inside_bracket": s.target_inside_bracket,
        "realisations": s.realisations,
        "tallies": s.tallies.iter().map(|t| tally_json(t, target)).collect::<Vec<_>>(),
        "sizes": s.runs.iter().map(|run| run_json(run, target)).collect::<Vec<_>>(),
    })
}

/// One size's tally in calibration.json.
fn tally_json(t: &SizeTally, target: f64) -> serde_json::Value {
    serde_json::json!({
        "size": t.size,
        "size_over_target": t.size / target,
        "runs": t.runs,
        "wear_particle": t.wear_particle,
        "separated": t.separated,
        "plastic_flow": t.plastic_flow,
        "wear_fraction": t.wear_fraction(),
        "counted_as": t.outcome(),
    })
}

/// One test in calibration.json.
fn run_json(run: &JunctionRun, target: f64) -> serde_json::Value {
    let r = &run.result;
    serde_json::json!({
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
    })
}

/// junction.png, junction_stress.png and, with several realisations,
/// junction_probability.png.
fn draw_charts(dir: &RunDir, s: &JunctionSweep, wear_fraction: f64) -> anyhow::Result<()> {
    draw_chart(
        &dir.file("junction.png"),
        &outcome_chart(
            &s.runs,
            &s.bracket,
            s.target,
            wear_fraction,
            s.realisations,
            &s.name,
        ),
        (1000, 700),
    )?;
    draw_chart(
        &dir.file("junction_stress.png"),
        &stress_chart(&s.runs, &s.name),
        (1000, 700),
    )?;
    if s.realisations > 1 {
        draw_chart(
            &dir.file("junction_probability.png"),
            &probability_chart(&s.tallies, &s.bracket, s.target, &s.name),
            (1000, 700),
        )?;
    }
    Ok(())
}

impl std::fmt::Display for JunctionSweep {
    /// The bracket against the target and, with several realisations, the tallies; the
    /// last line (the output folder) without its line break.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (b, target) = (&self.bracket, self.target);
        let size = |v: Option<f64>| {
            v.map(|x| format!("{x:.4} L ({:.2} d*)", x / target))
                .unwrap_or_else(|| "none".into())
        };
        writeln!(
            f,
            "junction sweep `{}` ({}), target d* = 32γE/σ_m² = {target:.4} L",
            self.name, self.source
        )?;
        writeln!(
            f,
            "  largest size without wear particle below the first: {}",
            size(b.lower)
        )?;
        writeln!(
            f,
            "  smallest size giving a wear particle:               {}",
            size(b.upper)
        )?;
        writeln!(
            f,
            "  estimate (geometric mean):                          {}",
            size(b.estimate)
        )?;
        if self.realisations > 1 {
            self.write_tallies(f)?;
        }
        writeln!(
            f,
            "  target inside the bracket: {}; outcomes monotonic in d: {}",
            self.target_inside_bracket, b.monotonic
        )?;
        write!(f, "outputs in {}", self.out.display())
    }
}

impl JunctionSweep {
    /// Each size's tally, a line each.
    fn write_tallies(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "  realisations per size: {} (a size counts as making wear particles from half of them)",
            self.realisations
        )?;
        for t in &self.tallies {
            writeln!(
                f,
                "    d = {:.4} L ({:.2} d*): wear particle {}/{}, separated {}, plastic flow {}",
                t.size,
                t.size / self.target,
                t.wear_particle,
                t.runs,
                t.separated,
                t.plastic_flow
            )?;
        }
        Ok(())
    }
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
