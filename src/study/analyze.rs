//! `thirdbody analyze RUN_DIR`: recompute the observations and the summary of a finished
//! run from its outputs (`config.toml`, `series.csv`, `profiles.csv`) with other
//! thresholds or windows, without re-running.

use super::options::AnalyzeOptions;
use crate::config::{MeasurementsConfig, SceneConfig};
use crate::measure::{Analyzer, AnalyzerSettings, RawMeasurement, Summary, SummaryPoint};
use anyhow::{bail, Context};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// One frame's profiles read back from `profiles.csv`, per bin: the sum of the
/// particles' x-velocities [√(E/ρ)], their count, the `density` column as written, and
/// the velocity fluctuation over v0 (None in an empty bin, or in a run written before
/// the column existed).
type StepProfiles = (Vec<f64>, Vec<u32>, Vec<f64>, Vec<Option<f64>>);

/// Reads a CSV file into its header and rows.
pub(super) fn read_csv(path: &std::path::Path) -> anyhow::Result<(Vec<String>, Vec<Vec<String>>)> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .with_context(|| format!("{} is empty", path.display()))?
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    Ok((header, rows))
}

/// Reads `series.csv` without its stop rows (`stop` = 1: where a run ended between two
/// frames, [`crate::output::series`]), which no average takes in. Runs written before
/// the column have no stop rows.
pub(super) fn read_series(
    path: &std::path::Path,
) -> anyhow::Result<(Vec<String>, Vec<Vec<String>>)> {
    let (header, mut rows) = read_csv(path)?;
    if let Some(c) = header.iter().position(|h| h == "stop") {
        rows.retain(|r| r.get(c).map(String::as_str) != Some("1"));
    }
    Ok((header, rows))
}

fn column(header: &[String], name: &str, file: &str) -> anyhow::Result<usize> {
    header
        .iter()
        .position(|h| h == name)
        .with_context(|| format!("{file} has no column `{name}`"))
}

/// What `analyze` recomputed: the run's measurement settings with the options'
/// changes, the points the summary averages, and the summary.
#[derive(Debug, Clone)]
pub struct Analysis {
    /// The measurement settings used.
    pub measurements: MeasurementsConfig,
    /// Every frame's summary scalars, in the order of `series.csv`.
    pub points: Vec<SummaryPoint>,
    /// The steady-state averages.
    pub summary: Summary,
    /// Where the summary was written.
    pub out: PathBuf,
    /// The file's text: the settings and the summary as pretty-printed JSON.
    pub json: String,
}

/// Re-analyses a run folder; writes the settings and the summary to `--out` (default
/// `RUN_DIR/summary-analyze.json`) and returns them.
pub fn analyze(args: &AnalyzeOptions) -> anyhow::Result<Analysis> {
    let dir = &args.run_dir;
    let config_path = dir.join("config.toml");
    let text = std::fs::read_to_string(&config_path)
        .with_context(|| format!("cannot read {}", config_path.display()))?;
    let config = SceneConfig::parse(
        &text,
        &config_path.display().to_string(),
        &measurement_overrides(args),
    )?;
    let Some(sliding) = &config.sliding else {
        bail!(
            "{}: not a sliding scene, nothing to analyse",
            config_path.display()
        );
    };
    let (sh, series) = read_series(&dir.join("series.csv"))?;
    let (ph, profiles) = read_csv(&dir.join("profiles.csv"))?;
    let sc = SeriesColumns::find(&sh)?;
    let pc = ProfileColumns::find(&ph)?;
    let bins = config.measurements.bins;
    let mut per_step = profiles_per_step(&profiles, &pc, bins, sliding.velocity)?;
    let d0 = config.particles.diameter;
    let rigid = sliding.rigid_layer * d0 + d0;
    let mut analyzer = Analyzer::new(AnalyzerSettings::from(&config.measurements));
    let mut points = Vec::new();
    for row in &series {
        let step: u64 = row[sc.step].parse()?;
        let Some(profiles) = per_step.remove(&step) else {
            continue;
        };
        let raw = raw_measurement(row, &sc, step, profiles, sliding.velocity, rigid)?;
        points.push(SummaryPoint::from(&analyzer.push(raw)));
    }
    if points.is_empty() {
        bail!("{}: no frame with profiles to analyse", dir.display());
    }
    let summary = Summary::of(
        &points,
        config.material.strength,
        config.measurements.transient_fraction,
    );
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| dir.join("summary-analyze.json"));
    let json = write_summary(&config.measurements, &summary, &out)?;
    Ok(Analysis {
        measurements: config.measurements,
        points,
        summary,
        out,
        json,
    })
}

/// The options' `--set measurements.KEY=VALUE` overrides.
fn measurement_overrides(args: &AnalyzeOptions) -> Vec<String> {
    let given: [(&str, Option<String>); 7] = [
        (
            "lower_threshold",
            args.lower_threshold.map(|v| v.to_string()),
        ),
        (
            "upper_threshold",
            args.upper_threshold.map(|v| v.to_string()),
        ),
        (
            "velocity_window",
            args.velocity_window.map(|v| v.to_string()),
        ),
        (
            "thickness_window",
            args.thickness_window.map(|v| v.to_string()),
        ),
        (
            "transient_fraction",
            args.transient_fraction.map(|v| v.to_string()),
        ),
        (
            "large_particle_fraction",
            args.large_particle_fraction.map(|v| v.to_string()),
        ),
        ("gap_density", args.gap_density.map(|v| v.to_string())),
    ];
    given
        .into_iter()
        .filter_map(|(k, v)| v.map(|v| format!("measurements.{k}={v}")))
        .collect()
}

/// The columns of `series.csv` the analysis reads.
struct SeriesColumns {
    step: usize,
    time: usize,
    distance: usize,
    height: usize,
    p_t_top: usize,
    p_t_bottom: usize,
    p_n: usize,
    kinetic_energy: usize,
    wear: usize,
    largest_wear: usize,
    largest_wear_diameter: usize,
    connected: usize,
    /// Optional: runs written before the motion wear rule have no window columns.
    window: Option<usize>,
    flowing: Option<usize>,
    span: Option<usize>,
}

impl SeriesColumns {
    fn find(header: &[String]) -> anyhow::Result<Self> {
        let c = |n| column(header, n, "series.csv");
        Ok(SeriesColumns {
            step: c("step")?,
            time: c("time")?,
            distance: c("distance")?,
            height: c("height")?,
            p_t_top: c("p_t_top")?,
            p_t_bottom: c("p_t_bottom")?,
            p_n: c("p_n")?,
            kinetic_energy: c("kinetic_energy")?,
            wear: c("wear_particles")?,
            largest_wear: c("largest_wear_particle")?,
            largest_wear_diameter: c("largest_wear_diameter")?,
            connected: c("bodies_connected")?,
            window: c("wear_window").ok(),
            flowing: c("flowing_fraction").ok(),
            span: c("largest_wear_span").ok(),
        })
    }
}

/// The columns of `profiles.csv` the analysis reads.
struct ProfileColumns {
    step: usize,
    bin: usize,
    count: usize,
    velocity: usize,
    density: usize,
    /// Optional: runs written before 047b78f (2026-12-15) have no fluctuation column.
    fluctuation: Option<usize>,
}

impl ProfileColumns {
    fn find(header: &[String]) -> anyhow::Result<Self> {
        let c = |n| column(header, n, "profiles.csv");
        Ok(ProfileColumns {
            step: c("step")?,
            bin: c("bin")?,
            count: c("count")?,
            velocity: c("v_frame_over_v0")?,
            density: c("density")?,
            fluctuation: c("v_fluctuation_over_v0").ok(),
        })
    }
}

fn num(s: &str) -> anyhow::Result<f64> {
    s.parse::<f64>()
        .with_context(|| format!("not a number: `{s}`"))
}

/// An optional column's number (None without the column or in an empty cell).
fn opt_num(row: &[String], c: Option<usize>) -> anyhow::Result<Option<f64>> {
    match c.map(|c| row[c].as_str()) {
        None | Some("") => Ok(None),
        Some(v) => Ok(Some(num(v)?)),
    }
}

/// The profiles of `profiles.csv` by step, for a run of `bins` bins sliding at
/// `velocity` [√(E/ρ)].
fn profiles_per_step(
    profiles: &[Vec<String>],
    c: &ProfileColumns,
    bins: usize,
    velocity: f64,
) -> anyhow::Result<HashMap<u64, StepProfiles>> {
    let mut per_step: HashMap<u64, StepProfiles> = HashMap::new();
    for row in profiles {
        let step: u64 = row[c.step].parse()?;
        let bin: usize = row[c.bin].parse()?;
        if bin >= bins {
            bail!("profiles.csv: bin {bin} beyond the run's {bins} bins");
        }
        let entry = per_step.entry(step).or_insert_with(|| {
            (
                vec![0.0; bins],
                vec![0; bins],
                vec![0.0; bins],
                vec![None; bins],
            )
        });
        let count: u32 = row[c.count].parse()?;
        entry.1[bin] = count;
        if !row[c.velocity].is_empty() {
            entry.0[bin] = num(&row[c.velocity])? * velocity * count as f64;
        }
        entry.2[bin] = num(&row[c.density])?;
        if let Some(c) = c.fluctuation.filter(|&c| !row[c].is_empty()) {
            entry.3[bin] = Some(num(&row[c])?);
        }
    }
    Ok(per_step)
}

/// The measurement of the `series.csv` row `row` at `step`, with that step's
/// `profiles`; `rigid` is the height of the rigid layers [L].
fn raw_measurement(
    row: &[String],
    c: &SeriesColumns,
    step: u64,
    profiles: StepProfiles,
    velocity: f64,
    rigid: f64,
) -> anyhow::Result<RawMeasurement> {
    let (velocity_sum, velocity_count, density, velocity_fluctuation) = profiles;
    let height = num(&row[c.height])?;
    Ok(RawMeasurement {
        step,
        time: num(&row[c.time])?,
        distance: num(&row[c.distance])?,
        height,
        velocity,
        p_t_top: num(&row[c.p_t_top])?,
        p_t_bottom: num(&row[c.p_t_bottom])?,
        p_n: num(&row[c.p_n])?,
        kinetic_energy: num(&row[c.kinetic_energy])?,
        velocity_sum,
        velocity_count,
        velocity_fluctuation,
        density,
        wear_particles: row[c.wear].parse()?,
        largest_wear_particles: row[c.largest_wear].parse()?,
        largest_wear_diameter: opt_num(row, Some(c.largest_wear_diameter))?,
        bodies_connected: row[c.connected] == "1",
        wear_particle_list: Vec::new(),
        wear_particle_members: Vec::new(),
        wear_window: opt_num(row, c.window)?,
        flowing_fraction: opt_num(row, c.flowing)?,
        largest_wear_span: opt_num(row, c.span)?,
        rigid_fraction: rigid / height,
    })
}

/// Writes the settings and the summary to `out` as JSON, and returns the text.
fn write_summary(
    measurements: &MeasurementsConfig,
    summary: &Summary,
    out: &Path,
) -> anyhow::Result<String> {
    let json = serde_json::to_string_pretty(&serde_json::json!({
        "measurements": measurements,
        "summary": summary,
    }))?;
    std::fs::write(out, &json).with_context(|| format!("cannot write {}", out.display()))?;
    Ok(json)
}
