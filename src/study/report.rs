//! `thirdbody report SWEEP_DIR`: a results table (`results.csv`, `results.md`) and the
//! paper's figures (PNG and SVG) from the run folders of a sweep:
//!
//! - `fig4_h_tbl`: h_TBL/H over the sliding distance, raw (light) and moving average,
//!   for the runs at the highest p_N and d* = 0.1 L (Fig. 4);
//! - `fig5a_rho_vs_pressure_by_dstar`: ρ_TBL/ρ0 against p_N, one line per d*, at
//!   σ_m = 0.1 E (Fig. 5a);
//! - `fig5b_rho_vs_pressure_by_strength`: the same, one line per σ_m, at d* = 0.1 L
//!   (Fig. 5b);
//! - `fig_pt_vs_tau_rho`: p_T against τ_m ρ_TBL/ρ0 (τ_m = 0.22 σ_m) with the line of
//!   equality, points marked by regime.
//!
//! Values are the steady-state means of each run's `summary.json`; error bars are the
//! standard deviation of ρ_TBL/ρ0 over the same frames (from `series.csv`); a run's
//! regime is the most frequent label over those frames. Every folder of SWEEP_DIR
//! holding a `config.toml` and a `summary.json` is a member, so folders copied in from
//! other machines are included.

use super::analyze::read_series;
use super::options::ReportOptions;
use crate::config::SceneConfig;
use crate::output::{write_figure, Figure, Mark, Marker, Series};
use anyhow::{bail, Context};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The reference d* [L] and σ_m [E] of Fig. 5a/5b and Fig. 4 (the paper's).
const REFERENCE_DSTAR: f64 = 0.1;
const REFERENCE_STRENGTH: f64 = 0.1;

/// One member's row of the report: its parameters, state and steady-state means.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportRow {
    /// The member's label (its folder's name).
    pub label: String,
    /// The imposed normal pressure p_N \[E\].
    pub pressure: f64,
    /// The critical junction size d* = 32γE/σ_m² \[L\].
    pub d_star: f64,
    /// The junction strength σ_m \[E\].
    pub strength: f64,
    /// The run's status ("completed", "interrupted", "blew-up"; "running" without a
    /// `status.json`).
    pub status: String,
    /// The sliding distance of its last frame \[L\].
    pub distance: f64,
    /// Frames in the steady-state means [-].
    pub frames_used: u64,
    /// Steady-state h_TBL/H [-].
    pub h_tbl: Option<f64>,
    /// Steady-state ρ_TBL/ρ0 [-].
    pub rho: Option<f64>,
    /// Standard deviation of ρ_TBL/ρ0 over the steady-state frames [-].
    pub rho_std: Option<f64>,
    /// Steady-state friction stress p_T \[E\].
    pub p_t: Option<f64>,
    /// Steady-state normal stress p_N on the top body, as measured \[E\].
    pub p_n: Option<f64>,
    /// The most frequent regime over the steady-state frames ("n/a" without frames).
    pub regime: String,
    /// The first sliding distance labelled large-particles, if any \[L\].
    pub large_from: Option<f64>,
    /// (distance \[L\], h_TBL/H, its moving average) of every frame.
    pub thickness: Vec<(f64, f64, f64)>,
}

impl ReportRow {
    /// τ_m ρ_TBL/ρ0 with τ_m = 0.22 σ_m \[E\].
    pub fn tau_rho(&self) -> Option<f64> {
        self.rho.map(|r| 0.22 * self.strength * r)
    }
}

/// `x` rounded to 10 significant digits (0.04999999999999999 → 0.05), for labels.
fn tidy(x: f64) -> f64 {
    format!("{x:.9e}").parse().unwrap_or(x)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6 * a.abs().max(b.abs())
}

/// The row of the member in `dir`; None when `dir` holds no `config.toml` and
/// `summary.json`, or not a sliding run.
fn read_member(dir: &Path) -> anyhow::Result<Option<ReportRow>> {
    let (Ok(config_text), Ok(summary_text)) = (
        std::fs::read_to_string(dir.join("config.toml")),
        std::fs::read_to_string(dir.join("summary.json")),
    ) else {
        return Ok(None);
    };
    let name = dir.join("config.toml").display().to_string();
    let config = SceneConfig::parse(&config_text, &name, &[])?;
    let Some(sliding) = &config.sliding else {
        return Ok(None);
    };
    let summary: serde_json::Value = serde_json::from_str(&summary_text)
        .with_context(|| format!("{}: not JSON", dir.join("summary.json").display()))?;
    let status = crate::runner::RunStatus::read(dir)
        .map(|s| s.status)
        .unwrap_or_else(|| "running".into());
    let range = [
        summary["distance_range"][0].as_f64().unwrap_or(0.0),
        summary["distance_range"][1]
            .as_f64()
            .unwrap_or(f64::INFINITY),
    ];
    let series = read_frames(dir, range)?;
    Ok(Some(ReportRow {
        label: dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
        pressure: tidy(sliding.pressure),
        d_star: tidy(config.material()?.critical_length()),
        strength: tidy(config.material.strength),
        status,
        distance: series.thickness.last().map_or(0.0, |t| t.0),
        frames_used: summary["frames_used"].as_u64().unwrap_or(0),
        h_tbl: summary["h_tbl_over_h"].as_f64(),
        rho: summary["rho_tbl_over_rho0"].as_f64(),
        rho_std: series.rho_std,
        p_t: summary["p_t"].as_f64(),
        p_n: summary["p_n"].as_f64(),
        regime: series.regime,
        large_from: summary["large_particles_from"].as_f64(),
        thickness: series.thickness,
    }))
}

/// What a member's `series.csv` adds to its summary.
struct Frames {
    /// (distance \[L\], h_TBL/H, its moving average) of every frame.
    thickness: Vec<(f64, f64, f64)>,
    /// Standard deviation of ρ_TBL/ρ0 over the steady-state frames.
    rho_std: Option<f64>,
    /// The most frequent regime over the steady-state frames.
    regime: String,
}

/// Reads the frames of the run in `dir`: the thickness of all, and the spread of
/// ρ_TBL/ρ0 and the regimes of those within the steady-state distances `range` \[L\].
fn read_frames(dir: &Path, range: [f64; 2]) -> anyhow::Result<Frames> {
    let (header, rows) = read_series(&dir.join("series.csv"))?;
    let col = |n: &str| header.iter().position(|h| h == n);
    let (Some(c_d), Some(c_h), Some(c_a), Some(c_rho), Some(c_reg)) = (
        col("distance"),
        col("h_tbl_over_h"),
        col("h_tbl_avg"),
        col("rho_tbl"),
        col("regime"),
    ) else {
        bail!(
            "{}: not a measured sliding run (columns missing)",
            dir.join("series.csv").display()
        );
    };
    let num = |s: &str| s.parse::<f64>().ok();
    let mut thickness = Vec::new();
    let mut rhos = Vec::new();
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    for r in &rows {
        let (Some(d), Some(h), Some(a)) = (num(&r[c_d]), num(&r[c_h]), num(&r[c_a])) else {
            continue;
        };
        thickness.push((d, h, a));
        if d >= range[0] && d <= range[1] {
            if let Some(x) = num(&r[c_rho]) {
                rhos.push(x);
            }
            *counts.entry(r[c_reg].clone()).or_default() += 1;
        }
    }
    let rho_std = (rhos.len() > 1).then(|| {
        let m = rhos.iter().sum::<f64>() / rhos.len() as f64;
        (rhos.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (rhos.len() - 1) as f64).sqrt()
    });
    let regime = counts
        .iter()
        .max_by_key(|(_, &n)| n)
        .map(|(r, _)| r.clone())
        .unwrap_or_else(|| "n/a".into());
    Ok(Frames {
        thickness,
        rho_std,
        regime,
    })
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map(|x| format!("{x:.digits$}")).unwrap_or_default()
}

/// Separator of the shared leading cells (replaced by each table's own).
const SEP: &str = "\u{1f}";

fn tables(results: &[ReportRow]) -> (String, String) {
    let mut csv = String::from(
        "member,p_n_imposed,d_star,sigma_m,status,distance,frames_used,h_tbl_over_h,rho_tbl_over_rho0,rho_tbl_std,p_t,p_n,tau_m_rho_tbl,p_t_over_tau_m_rho_tbl,regime,large_particles_from\n",
    );
    let mut md = String::from(
        "| member | p_N [E] | d* [L] | σ_m [E] | status | distance [L] | h_TBL/H | ρ_TBL/ρ0 | p_T [E] | τ_m ρ_TBL/ρ0 [E] | p_T/(τ_m ρ_TBL/ρ0) | regime |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in results {
        let ratio = match (r.p_t, r.tau_rho()) {
            (Some(p), Some(t)) if t > 0.0 => Some(p / t),
            _ => None,
        };
        let head = [
            r.label.clone(),
            r.pressure.to_string(),
            r.d_star.to_string(),
            r.strength.to_string(),
            r.status.clone(),
        ]
        .join(SEP);
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            head.replace(SEP, ","),
            r.distance,
            r.frames_used,
            opt(r.h_tbl, 6),
            opt(r.rho, 6),
            opt(r.rho_std, 6),
            opt(r.p_t, 8),
            opt(r.p_n, 8),
            opt(r.tau_rho(), 8),
            opt(ratio, 4),
            r.regime,
            opt(r.large_from, 4)
        );
        let rho = match (r.rho, r.rho_std) {
            (Some(m), Some(s)) => format!("{m:.3} ± {s:.3}"),
            (Some(m), None) => format!("{m:.3}"),
            _ => "fit failed".into(),
        };
        let _ = writeln!(
            md,
            "| {} | {:.2} | {} | {} | {} | {} | {} | {} |",
            head.replace(SEP, " | "),
            r.distance,
            opt(r.h_tbl, 3),
            rho,
            r.p_t.map(|p| format!("{p:.2e}")).unwrap_or_default(),
            r.tau_rho().map(|p| format!("{p:.2e}")).unwrap_or_default(),
            opt(ratio, 2),
            r.regime
        );
    }
    (csv, md)
}

/// The value of `key` closest to `reference` among the results.
fn nearest(results: &[ReportRow], key: impl Fn(&ReportRow) -> f64, reference: f64) -> Option<f64> {
    results
        .iter()
        .map(&key)
        .min_by(|a, b| (a - reference).abs().total_cmp(&(b - reference).abs()))
}

/// Lines of ρ_TBL/ρ0 against p_N, one per distinct value of `group`.
fn density_lines(
    results: &[&ReportRow],
    group: impl Fn(&ReportRow) -> f64,
    label: impl Fn(f64) -> String,
) -> Vec<Series> {
    let mut values: Vec<f64> = results.iter().map(|r| group(r)).collect();
    values.sort_by(f64::total_cmp);
    values.dedup_by(|a, b| close(*a, *b));
    values
        .iter()
        .enumerate()
        .map(|(k, &v)| {
            let mut rs: Vec<&&ReportRow> = results
                .iter()
                .filter(|r| close(group(r), v) && r.rho.is_some())
                .collect();
            rs.sort_by(|a, b| a.pressure.total_cmp(&b.pressure));
            Series {
                label: label(v),
                colour: k,
                opacity: 1.0,
                mark: Mark::LinePoints(Marker::Circle),
                points: rs
                    .iter()
                    .map(|r| (r.pressure, r.rho.unwrap_or(0.0)))
                    .collect(),
                errors: Some(rs.iter().map(|r| r.rho_std.unwrap_or(0.0)).collect()),
            }
        })
        .collect()
}

/// Writes the figures (Fig. 4, 5a, 5b and p_T against τ_m ρ_TBL/ρ0) into `out`;
/// returns their stems.
fn figures(results: &[ReportRow], out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let d_ref = nearest(results, |r| r.d_star, REFERENCE_DSTAR).unwrap_or(REFERENCE_DSTAR);
    let s_ref = nearest(results, |r| r.strength, REFERENCE_STRENGTH).unwrap_or(REFERENCE_STRENGTH);
    let at_d: Vec<&ReportRow> = results.iter().filter(|r| close(r.d_star, d_ref)).collect();
    let at_s: Vec<&ReportRow> = results
        .iter()
        .filter(|r| close(r.strength, s_ref))
        .collect();
    Ok(vec![
        fig4_thickness(&at_d, d_ref, out)?,
        density_figure(
            out,
            "fig5a_rho_vs_pressure_by_dstar",
            format!("TBL density against p_N, σ_m = {s_ref} E (cf. Fig. 5a)"),
            density_lines(&at_s, |r| r.d_star, |v| format!("d* = {v} L")),
        )?,
        density_figure(
            out,
            "fig5b_rho_vs_pressure_by_strength",
            format!("TBL density against p_N, d* = {d_ref} L (cf. Fig. 5b)"),
            density_lines(&at_d, |r| r.strength, |v| format!("σ_m = {v} E")),
        )?,
        friction_figure(results, out)?,
    ])
}

/// Fig. 4: h_TBL/H over the distance, raw and averaged, of the runs `at_d` (those at
/// d* = `d_ref`) at their highest p_N, by σ_m; returns the figure's stem.
fn fig4_thickness(at_d: &[&ReportRow], d_ref: f64, out: &Path) -> anyhow::Result<PathBuf> {
    let p_max = at_d
        .iter()
        .map(|r| r.pressure)
        .fold(f64::NEG_INFINITY, f64::max);
    let mut fig4: Vec<&ReportRow> = at_d
        .iter()
        .copied()
        .filter(|r| close(r.pressure, p_max))
        .collect();
    fig4.sort_by(|a, b| a.strength.total_cmp(&b.strength));
    let mut series = Vec::new();
    for (k, r) in fig4.iter().enumerate() {
        series.push(Series {
            label: String::new(),
            colour: k,
            opacity: 0.3,
            mark: Mark::Line,
            points: r.thickness.iter().map(|t| (t.0, t.1)).collect(),
            errors: None,
        });
        series.push(Series {
            label: format!("σ_m = {} E", r.strength),
            colour: k,
            opacity: 1.0,
            mark: Mark::Line,
            points: r.thickness.iter().map(|t| (t.0, t.2)).collect(),
            errors: None,
        });
    }
    let stem = out.join("fig4_h_tbl");
    write_figure(
        &stem,
        &Figure {
            title: format!("TBL thickness, p_N = {p_max} E, d* = {d_ref} L (cf. Fig. 4)"),
            x_label: "sliding distance [L]".into(),
            y_label: "h_TBL / H".into(),
            series,
            equality_line: false,
            y_range: Some((0.0, 1.05)),
        },
    )?;
    Ok(stem)
}

/// Fig. 5a or 5b, ρ_TBL/ρ0 against p_N, as `out/name`; returns its stem.
fn density_figure(
    out: &Path,
    name: &str,
    title: String,
    series: Vec<Series>,
) -> anyhow::Result<PathBuf> {
    let stem = out.join(name);
    let figure = Figure {
        title,
        x_label: "p_N [E]".into(),
        y_label: "ρ_TBL / ρ0".into(),
        series,
        equality_line: false,
        y_range: None,
    };
    write_figure(&stem, &figure)?;
    Ok(stem)
}

/// p_T against τ_m ρ_TBL/ρ0, marked by regime, with the line of equality; returns the
/// figure's stem.
fn friction_figure(results: &[ReportRow], out: &Path) -> anyhow::Result<PathBuf> {
    let regimes = [
        ("mixed", Marker::Circle, 0),
        ("shear-band", Marker::Triangle, 1),
        ("large-particles", Marker::Cross, 2),
    ];
    let mut series = Vec::new();
    for (name, marker, colour) in regimes {
        let points: Vec<(f64, f64)> = results
            .iter()
            .filter(|r| r.regime == name)
            .filter_map(|r| Some((r.tau_rho()?, r.p_t?)))
            .collect();
        if !points.is_empty() {
            series.push(Series {
                label: name.into(),
                colour,
                opacity: 1.0,
                mark: Mark::Points(marker),
                points,
                errors: None,
            });
        }
    }
    let stem = out.join("fig_pt_vs_tau_rho");
    write_figure(
        &stem,
        &Figure {
            title: "Friction stress against τ_m ρ_TBL/ρ0 (τ_m = 0.22 σ_m)".into(),
            x_label: "τ_m ρ_TBL / ρ0 [E]".into(),
            y_label: "p_T [E]".into(),
            series,
            equality_line: true,
            y_range: None,
        },
    )?;
    Ok(stem)
}

/// A sweep's report: its members' rows and what was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    /// One row per member, sorted by p_N, d* and σ_m.
    pub rows: Vec<ReportRow>,
    /// The table as Markdown (the text of `results.md`).
    pub markdown: String,
    /// The folder written to.
    pub out: PathBuf,
    /// `results.csv` and `results.md`.
    pub tables: [PathBuf; 2],
    /// The figures' stems (each written as `.png` and `.svg`).
    pub figures: Vec<PathBuf>,
}

/// One line for the terminal: the members, the tables and the figures written.
impl std::fmt::Display for Report {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} members → {}/results.{{csv,md}} and {} figures (PNG + SVG): {}",
            self.rows.len(),
            self.out.display(),
            self.figures.len(),
            self.figures
                .iter()
                .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
                .collect::<Vec<_>>()
                .join(", ")
        )
    }
}

/// The rows of the members in the folders of `dir`, sorted by p_N, d* and σ_m; fails
/// when there is none.
fn read_members(dir: &Path) -> anyhow::Result<Vec<ReportRow>> {
    let entries =
        std::fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))?;
    let mut folders: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    folders.sort();
    let mut results = Vec::new();
    for f in &folders {
        if let Some(r) = read_member(f)? {
            results.push(r);
        }
    }
    if results.is_empty() {
        bail!(
            "{}: no member folder with config.toml and summary.json (run `thirdbody sweep` first)",
            dir.display()
        );
    }
    results.sort_by(|a, b| {
        (a.pressure, a.d_star, a.strength)
            .partial_cmp(&(b.pressure, b.d_star, b.strength))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(results)
}

/// Writes the report of a sweep folder: `results.csv`, `results.md` and the figures,
/// into `args.out` (default SWEEP_DIR/report).
pub fn report(args: &ReportOptions) -> anyhow::Result<Report> {
    let dir = &args.sweep_dir;
    let rows = read_members(dir)?;
    let out = args.out.clone().unwrap_or_else(|| dir.join("report"));
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    let (csv, markdown) = tables(&rows);
    let write = |name: &str, text: &str| {
        let p = out.join(name);
        std::fs::write(&p, text).with_context(|| format!("cannot write {}", p.display()))?;
        Ok::<_, anyhow::Error>(p)
    };
    let tables = [write("results.csv", &csv)?, write("results.md", &markdown)?];
    let figures = figures(&rows, &out)?;
    Ok(Report {
        rows,
        markdown,
        out,
        tables,
        figures,
    })
}
