//! `thirdbody tradeoff`: the speed-for-accuracy trade of issue 9, measured. For each
//! sliding scene, run the reference (C_dt 0.025, f64) and the variants from the same
//! packing and seed over the same sliding distance; write `tradeoff.csv`,
//! `tradeoff.md` and one chart per scene (`tradeoff-<scene>.png`).

use super::options::TradeoffOptions;
use super::tradeoff_plot::{
    chart_files, chart_points_from_csv, write_scene_chart, write_tradeoff_chart,
};
use super::tradeoff_table::{csv, markdown, SceneResult};
use super::tradeoff_trial::{run_trial, Trial};
use super::tradeoff_variants::{select, standard_variants, Variant};
use crate::config::SceneConfig;
use crate::output::RunDir;
use crate::runner::Progress;
use crate::runner::{load_scene, set_threads, PackingCache};
use std::path::{Path, PathBuf};

/// What `tradeoff` measured and wrote.
#[derive(Debug, Clone)]
pub struct Tradeoff {
    /// Each scene's variants, in the order of the scenes (empty for a replot).
    pub scenes: Vec<SceneResult>,
    /// The output folder (the replotted folder for a replot).
    pub out: PathBuf,
    /// `tradeoff.csv`, `tradeoff.md` (None for a replot, which reads the CSV).
    pub tables: Option<(PathBuf, PathBuf)>,
    /// The charts written, one per scene (`tradeoff-<scene>.png`).
    pub charts: Vec<PathBuf>,
    /// The charts were redrawn from a finished comparison's `tradeoff.csv`
    /// ([`TradeoffOptions::replot`]); nothing was run.
    pub replotted: bool,
}

impl Tradeoff {
    /// Every variant a scene refused: (scene, variant, the configuration error).
    pub fn skipped(&self) -> impl Iterator<Item = (&str, &str, &str)> {
        self.scenes.iter().flat_map(|s| {
            s.skipped
                .iter()
                .map(|(v, why)| (s.name.as_str(), v.as_str(), why.as_str()))
        })
    }
}

/// One line for the terminal: the scenes measured and the folder.
impl std::fmt::Display for Tradeoff {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "tradeoff: {} scene(s) → {}",
            self.scenes.len(),
            self.out.display()
        )
    }
}

/// Runs every variant of every scene and writes the tables and charts (or only redraws
/// the charts, with [`TradeoffOptions::replot`]). Says each variant and its cost
/// through `progress`, and warns of the variants a scene cannot take (left out).
/// `command_line` heads `tradeoff.md`.
pub fn tradeoff(
    args: &TradeoffOptions,
    command_line: &str,
    progress: &dyn Progress,
) -> anyhow::Result<Tradeoff> {
    if let Some(dir) = &args.replot {
        return replot(dir);
    }
    let threads = set_threads(args.threads)?;
    let common = common_overrides(args);
    let scenes: Vec<Option<&Path>> = if args.scenes.is_empty() {
        vec![None]
    } else {
        args.scenes.iter().map(|p| Some(p.as_path())).collect()
    };
    let mut cache = PackingCache::default_location();
    let dir = RunDir::create(args.out.as_deref(), "tradeoff")?;
    let mut results = Vec::new();
    let mut charts = Vec::new();
    for path in scenes {
        let scene = run_scene(path, &common, args, &mut cache, progress);
        cache.report_warnings(progress);
        results.push(scene?);
        // Written after every scene, so a long comparison keeps what it has measured.
        charts = write_outputs(&dir, &results, command_line, threads)?;
    }
    Ok(Tradeoff {
        scenes: results,
        tables: Some((dir.file("tradeoff.csv"), dir.file("tradeoff.md"))),
        out: dir.path,
        charts,
        replotted: false,
    })
}

/// The overrides of every scene and variant: `--set`, then the distance or steps.
fn common_overrides(args: &TradeoffOptions) -> Vec<String> {
    let mut common = args.set.clone();
    if let Some(d) = args.distance {
        common.push(format!("run = {{ distance = {d:?} }}"));
    }
    if let Some(s) = args.steps {
        common.push(format!("run = {{ steps = {s} }}"));
    }
    common
}

/// Runs the variants of the scene at `path` (the embedded one when None) with the
/// `common` overrides.
fn run_scene(
    path: Option<&Path>,
    common: &[String],
    args: &TradeoffOptions,
    cache: &mut PackingCache,
    progress: &dyn Progress,
) -> anyhow::Result<SceneResult> {
    let (base, source) = load_scene(path, common, args.seed)?;
    let variants = select(standard_variants(&base), &args.variants)?;
    let (mut runs, mut skipped) = (Vec::new(), Vec::new());
    for v in variants {
        let overrides = [common.to_vec(), v.overrides.clone()].concat();
        // A variant this scene cannot take (e.g. particles too coarse for its
        // height) is reported and left out; the others still run.
        let config = match load_scene(path, &overrides, args.seed) {
            Ok((c, _)) => c,
            Err(e) => {
                progress.warning(&format!("warning: variant `{}` left out: {e:#}", v.name));
                skipped.push((v.name.clone(), format!("{e:#}")));
                continue;
            }
        };
        let trial = run_variant(&base, &v, &config, &source, cache, progress)?;
        runs.push((v, trial));
    }
    let sets: Vec<String> = common.iter().map(|o| format!("--set '{o}'")).collect();
    let described = format!("{source} {}", sets.join(" "));
    let mut result = SceneResult::new(base.name.clone(), described.trim().to_string(), runs)?;
    result.skipped = skipped;
    Ok(result)
}

/// Runs variant `v` of scene `base` (its configuration `config`), saying what it runs
/// and what it cost.
fn run_variant(
    base: &SceneConfig,
    v: &Variant,
    config: &SceneConfig,
    source: &str,
    cache: &mut PackingCache,
    progress: &dyn Progress,
) -> anyhow::Result<Trial> {
    progress.note(&format!(
        "{}: {} ({})",
        base.name,
        v.name,
        v.overrides.join(" ")
    ));
    let trial = run_trial(config, source, cache)?;
    progress.note(&format!(
        "  {} particles, {} steps, {:.1} s CPU, {:.1} s wall{}",
        trial.particles,
        trial.steps,
        trial.cpu_seconds.unwrap_or(f64::NAN),
        trial.wall_seconds,
        trial
            .failure
            .as_ref()
            .map_or(String::new(), |f| format!(": {f}"))
    ));
    Ok(trial)
}

/// Writes `tradeoff.csv`, `tradeoff.md` and the charts of `results` into `dir`;
/// returns the charts' paths.
fn write_outputs(
    dir: &RunDir,
    results: &[SceneResult],
    command_line: &str,
    threads: usize,
) -> anyhow::Result<Vec<PathBuf>> {
    dir.write("tradeoff.csv", &csv(results))?;
    let mut md = format!(
        "# Speed for accuracy, measured\n\n`{command_line}` (thirdbody {}, {threads} thread(s)). \
         CPU time is the process's CPU clock over the steps only (frame measurements \
         excluded, the same for every variant); wall time is shown too but is noisy on a \
         shared machine.\n\n",
        env!("CARGO_PKG_VERSION")
    );
    let names: Vec<String> = results.iter().map(|s| s.name.clone()).collect();
    let mut charts = Vec::new();
    for (s, png) in results.iter().zip(chart_files(&names)) {
        write_scene_chart(&dir.file(&png), s)?;
        charts.push(dir.file(&png));
        md += &markdown(s);
        md += &format!("\n![{}: error against speed-up]({png})\n\n", s.name);
    }
    dir.write("tradeoff.md", &md)?;
    Ok(charts)
}

/// Redraws the charts of a finished comparison from its `tradeoff.csv`.
fn replot(dir: &Path) -> anyhow::Result<Tradeoff> {
    let path = dir.join("tradeoff.csv");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", path.display()))?;
    let scenes =
        chart_points_from_csv(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    let names: Vec<String> = scenes.iter().map(|(n, _)| n.clone()).collect();
    let mut charts = Vec::new();
    for ((name, points), png) in scenes.iter().zip(chart_files(&names)) {
        write_tradeoff_chart(&dir.join(&png), name, points)?;
        charts.push(dir.join(&png));
    }
    Ok(Tradeoff {
        scenes: Vec::new(),
        out: dir.to_path_buf(),
        tables: None,
        charts,
        replotted: true,
    })
}
