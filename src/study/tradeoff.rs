//! `thirdbody tradeoff`: the speed-for-accuracy trade of issue 9, measured. For each
//! sliding scene, run the reference (C_dt 0.025, f64) and the variants from the same
//! packing and seed over the same sliding distance; write `tradeoff.csv`,
//! `tradeoff.md` and one chart per scene (`tradeoff-<scene>.png`).

use super::options::TradeoffOptions;
use super::tradeoff_plot::{
    chart_files, chart_points_from_csv, write_scene_chart, write_tradeoff_chart,
};
use super::tradeoff_table::{csv, markdown, SceneResult};
use super::tradeoff_trial::run_trial;
use super::tradeoff_variants::{select, standard_variants};
use crate::output::RunDir;
use crate::runner::{load_scene, set_threads, PackingCache};

/// Runs every variant of every scene and writes the tables and charts.
pub fn tradeoff(args: &TradeoffOptions, command_line: &str) -> anyhow::Result<()> {
    if let Some(dir) = &args.replot {
        return replot(dir);
    }
    let threads = set_threads(args.threads)?;
    let mut common = args.set.clone();
    if let Some(d) = args.distance {
        common.push(format!("run = {{ distance = {d:?} }}"));
    }
    if let Some(s) = args.steps {
        common.push(format!("run = {{ steps = {s} }}"));
    }
    let say = |s: String| {
        if !args.quiet {
            eprintln!("{s}");
        }
    };
    let scenes: Vec<Option<&std::path::Path>> = if args.scenes.is_empty() {
        vec![None]
    } else {
        args.scenes.iter().map(|p| Some(p.as_path())).collect()
    };
    let mut cache = PackingCache::default_location();
    let dir = RunDir::create(args.out.as_deref(), "tradeoff")?;
    let mut results = Vec::new();
    for path in scenes {
        let (base, source) = load_scene(path, &common, args.seed)?;
        let variants = select(standard_variants(&base), &args.variants)?;
        let (mut runs, mut skipped) = (Vec::new(), Vec::new());
        for v in variants {
            let overrides = [common.clone(), v.overrides.clone()].concat();
            // A variant this scene cannot take (e.g. particles too coarse for its
            // height) is reported and left out; the others still run.
            let config = match load_scene(path, &overrides, args.seed) {
                Ok((c, _)) => c,
                Err(e) => {
                    eprintln!("warning: variant `{}` left out: {e:#}", v.name);
                    skipped.push((v.name.clone(), format!("{e:#}")));
                    continue;
                }
            };
            say(format!(
                "{}: {} ({})",
                base.name,
                v.name,
                v.overrides.join(" ")
            ));
            let trial = run_trial(&config, &source, &mut cache)?;
            say(format!(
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
            runs.push((v, trial));
        }
        let sets: Vec<String> = common.iter().map(|o| format!("--set '{o}'")).collect();
        let described = format!("{source} {}", sets.join(" "));
        let mut result = SceneResult::new(base.name.clone(), described.trim().to_string(), runs)?;
        result.skipped = skipped;
        results.push(result);
        // Written after every scene, so a long comparison keeps what it has measured.
        write_outputs(&dir, &results, command_line, threads)?;
    }
    say(format!(
        "tradeoff: {} scene(s) → {}",
        results.len(),
        dir.path.display()
    ));
    Ok(())
}

/// Writes `tradeoff.csv`, `tradeoff.md` and the charts of `results` into `dir`.
fn write_outputs(
    dir: &RunDir,
    results: &[SceneResult],
    command_line: &str,
    threads: usize,
) -> anyhow::Result<()> {
    dir.write("tradeoff.csv", &csv(results))?;
    let mut md = format!(
        "# Speed for accuracy, measured\n\n`{command_line}` (thirdbody {}, {threads} thread(s)). \
         CPU time is the process's CPU clock over the steps only (frame measurements \
         excluded, the same for every variant); wall time is shown too but is noisy on a \
         shared machine.\n\n",
        env!("CARGO_PKG_VERSION")
    );
    let names: Vec<String> = results.iter().map(|s| s.name.clone()).collect();
    for (s, png) in results.iter().zip(chart_files(&names)) {
        write_scene_chart(&dir.file(&png), s)?;
        md += &markdown(s);
        md += &format!("\n![{}: error against speed-up]({png})\n\n", s.name);
    }
    dir.write("tradeoff.md", &md)?;
    Ok(())
}

/// Redraws the charts of a finished comparison from its `tradeoff.csv`.
fn replot(dir: &std::path::Path) -> anyhow::Result<()> {
    let path = dir.join("tradeoff.csv");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", path.display()))?;
    let scenes =
        chart_points_from_csv(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    let names: Vec<String> = scenes.iter().map(|(n, _)| n.clone()).collect();
    for ((name, points), png) in scenes.iter().zip(chart_files(&names)) {
        write_tradeoff_chart(&dir.join(&png), name, points)?;
        eprintln!("{}", dir.join(&png).display());
    }
    Ok(())
}
