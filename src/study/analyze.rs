//! `thirdbody analyze RUN_DIR`: recompute the observations and the summary of a finished
//! run from its outputs (`config.toml`, `series.csv`, `profiles.csv`) with other
//! thresholds or windows, without re-running.

use super::options::AnalyzeOptions;
use crate::config::SceneConfig;
use crate::measure::{Analyzer, AnalyzerSettings, RawMeasurement, Summary, SummaryPoint};
use anyhow::{bail, Context};
use std::collections::HashMap;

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

/// Re-analyses a run folder; prints the summary and writes it to `--out` (default
/// `RUN_DIR/summary-analyze.json`).
pub fn analyze(args: &AnalyzeOptions) -> anyhow::Result<()> {
    let dir = &args.run_dir;
    let config_path = dir.join("config.toml");
    let text = std::fs::read_to_string(&config_path)
        .with_context(|| format!("cannot read {}", config_path.display()))?;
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
    let overrides: Vec<String> = given
        .into_iter()
        .filter_map(|(k, v)| v.map(|v| format!("measurements.{k}={v}")))
        .collect();
    let config = SceneConfig::parse(&text, &config_path.display().to_string(), &overrides)?;
    let Some(sliding) = &config.sliding else {
        bail!(
            "{}: not a sliding scene, nothing to analyse",
            config_path.display()
        );
    };
    let (sh, series) = read_series(&dir.join("series.csv"))?;
    let (ph, profiles) = read_csv(&dir.join("profiles.csv"))?;
    let sc = |n| column(&sh, n, "series.csv");
    let pc = |n| column(&ph, n, "profiles.csv");
    let (c_step, c_time, c_dist, c_h) = (sc("step")?, sc("time")?, sc("distance")?, sc("height")?);
    let (c_pt, c_ptb, c_pn, c_ke) = (
        sc("p_t_top")?,
        sc("p_t_bottom")?,
        sc("p_n")?,
        sc("kinetic_energy")?,
    );
    let (c_wear, c_lw, c_lwd, c_conn) = (
        sc("wear_particles")?,
        sc("largest_wear_particle")?,
        sc("largest_wear_diameter")?,
        sc("bodies_connected")?,
    );
    let (p_step, p_bin, p_count, p_v, p_rho) = (
        pc("step")?,
        pc("bin")?,
        pc("count")?,
        pc("v_frame_over_v0")?,
        pc("density")?,
    );
    // Optional: runs written before 047b78f (2026-12-15) have no fluctuation column.
    let p_fluct = column(&ph, "v_fluctuation_over_v0", "profiles.csv").ok();
    // Optional: runs written before the motion wear rule have no window columns.
    let c_window = column(&sh, "wear_window", "series.csv").ok();
    let c_flowing = column(&sh, "flowing_fraction", "series.csv").ok();
    let c_span = column(&sh, "largest_wear_span", "series.csv").ok();
    let bins = config.measurements.bins;
    let num = |s: &str| -> anyhow::Result<f64> {
        s.parse::<f64>()
            .with_context(|| format!("not a number: `{s}`"))
    };
    // Profiles per step.
    let mut per_step: HashMap<u64, StepProfiles> = HashMap::new();
    for row in &profiles {
        let step: u64 = row[p_step].parse()?;
        let bin: usize = row[p_bin].parse()?;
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
        let count: u32 = row[p_count].parse()?;
        entry.1[bin] = count;
        if !row[p_v].is_empty() {
            entry.0[bin] = num(&row[p_v])? * sliding.velocity * count as f64;
        }
        entry.2[bin] = num(&row[p_rho])?;
        if let Some(c) = p_fluct.filter(|&c| !row[c].is_empty()) {
            entry.3[bin] = Some(num(&row[c])?);
        }
    }
    let d0 = config.particles.diameter;
    let rigid = sliding.rigid_layer * d0 + d0;
    let mut analyzer = Analyzer::new(AnalyzerSettings::from(&config.measurements));
    let mut observations = Vec::new();
    let opt_num = |row: &[String], c: Option<usize>| -> anyhow::Result<Option<f64>> {
        match c.map(|c| row[c].as_str()) {
            None | Some("") => Ok(None),
            Some(v) => Ok(Some(num(v)?)),
        }
    };
    for row in &series {
        let step: u64 = row[c_step].parse()?;
        let Some((vsum, vcount, density, fluctuation)) = per_step.remove(&step) else {
            continue;
        };
        let height = num(&row[c_h])?;
        let raw = RawMeasurement {
            step,
            time: num(&row[c_time])?,
            distance: num(&row[c_dist])?,
            height,
            velocity: sliding.velocity,
            p_t_top: num(&row[c_pt])?,
            p_t_bottom: num(&row[c_ptb])?,
            p_n: num(&row[c_pn])?,
            kinetic_energy: num(&row[c_ke])?,
            velocity_sum: vsum,
            velocity_count: vcount,
            velocity_fluctuation: fluctuation,
            density,
            wear_particles: row[c_wear].parse()?,
            largest_wear_particles: row[c_lw].parse()?,
            largest_wear_diameter: if row[c_lwd].is_empty() {
                None
            } else {
                Some(num(&row[c_lwd])?)
            },
            bodies_connected: row[c_conn] == "1",
            wear_particle_list: Vec::new(),
            wear_particle_members: Vec::new(),
            wear_window: opt_num(row, c_window)?,
            flowing_fraction: opt_num(row, c_flowing)?,
            largest_wear_span: opt_num(row, c_span)?,
            rigid_fraction: rigid / height,
        };
        observations.push(SummaryPoint::from(&analyzer.push(raw)));
    }
    if observations.is_empty() {
        bail!("{}: no frame with profiles to analyse", dir.display());
    }
    let summary = Summary::of(
        &observations,
        config.material.strength,
        config.measurements.transient_fraction,
    );
    let json = serde_json::to_string_pretty(&serde_json::json!({
        "measurements": config.measurements,
        "summary": summary,
    }))?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| dir.join("summary-analyze.json"));
    std::fs::write(&out, &json).with_context(|| format!("cannot write {}", out.display()))?;
    println!("{json}");
    eprintln!("written to {}", out.display());
    Ok(())
}
