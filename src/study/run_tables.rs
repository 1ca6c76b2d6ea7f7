//! What `thirdbody video` takes from a finished run's tables, by step: the sliding
//! distance, regime and TBL bounds (`series.csv`), and the time-averaged velocity
//! profile and the velocity fluctuation (`profiles.csv`, only when the profile panel is
//! drawn).

use super::analyze::read_csv;
use anyhow::Context;
use std::collections::BTreeMap;
use std::path::Path;

/// One row of `series.csv`, as far as a video frame needs it.
#[derive(Debug, Clone, PartialEq)]
pub struct SeriesPoint {
    /// Sliding distance \[L\].
    pub distance: Option<f64>,
    /// Regime name (empty cells: None).
    pub regime: Option<String>,
    /// TBL bounds, lower and upper [y/H].
    pub tbl: [Option<f64>; 2],
}

/// The run's tables by step.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunTables {
    /// `series.csv` rows by step.
    pub series: BTreeMap<u64, SeriesPoint>,
    /// `v_avg_over_v0` per bin by step.
    pub profiles: BTreeMap<u64, Vec<Option<f64>>>,
    /// `v_fluctuation_over_v0` per bin by step (empty for runs written without it).
    pub fluctuations: BTreeMap<u64, Vec<Option<f64>>>,
}

/// Sets `profile[bin]` to `value`, growing the profile with empty bins as needed.
fn set_bin(profile: &mut Vec<Option<f64>>, bin: usize, value: Option<f64>) {
    if profile.len() <= bin {
        profile.resize(bin + 1, None);
    }
    profile[bin] = value;
}

/// The profile at `step` in `by_step`, or the last one before it (empty: none).
fn at_or_before(by_step: &BTreeMap<u64, Vec<Option<f64>>>, step: u64) -> &[Option<f64>] {
    by_step
        .range(..=step)
        .next_back()
        .map_or(&[][..], |(_, p)| &p[..])
}

fn cell(row: &[String], k: Option<usize>) -> Option<f64> {
    k.and_then(|k| row.get(k)).and_then(|s| s.parse().ok())
}

impl RunTables {
    /// Reads `dir/series.csv` (required) and, with `profiles`, `dir/profiles.csv`
    /// (skipped when missing: the panel then shows no curve).
    pub fn read(dir: &Path, profiles: bool) -> anyhow::Result<Self> {
        let path = dir.join("series.csv");
        let (header, rows) = read_csv(&path)?;
        let col = |name: &str| header.iter().position(|h| h == name);
        let step =
            col("step").with_context(|| format!("{} has no column `step`", path.display()))?;
        let (distance, regime) = (col("distance"), col("regime"));
        let (lower, upper) = (col("tbl_lower"), col("tbl_upper"));
        let mut tables = RunTables::default();
        for row in &rows {
            let Some(s) = row.get(step).and_then(|s| s.parse().ok()) else {
                continue;
            };
            let regime = regime
                .and_then(|k| row.get(k))
                .filter(|r| !r.is_empty())
                .cloned();
            tables.series.insert(
                s,
                SeriesPoint {
                    distance: cell(row, distance),
                    regime,
                    tbl: [cell(row, lower), cell(row, upper)],
                },
            );
        }
        let path = dir.join("profiles.csv");
        if profiles && path.is_file() {
            let (header, rows) = read_csv(&path)?;
            let col = |name: &str| {
                header
                    .iter()
                    .position(|h| h == name)
                    .with_context(|| format!("{} has no column `{name}`", path.display()))
            };
            let (step, bin, v) = (col("step")?, col("bin")?, col("v_avg_over_v0")?);
            let u = col("v_fluctuation_over_v0").ok();
            for row in &rows {
                let (Some(s), Some(b)) = (
                    row.get(step).and_then(|s| s.parse::<u64>().ok()),
                    row.get(bin).and_then(|s| s.parse::<usize>().ok()),
                ) else {
                    continue;
                };
                set_bin(tables.profiles.entry(s).or_default(), b, cell(row, Some(v)));
                if u.is_some() {
                    set_bin(tables.fluctuations.entry(s).or_default(), b, cell(row, u));
                }
            }
        }
        Ok(tables)
    }

    /// The series row at `step`, or the last one before it (dumps and frames may be
    /// taken at different intervals).
    pub fn series_at(&self, step: u64) -> Option<&SeriesPoint> {
        self.series.range(..=step).next_back().map(|(_, p)| p)
    }

    /// The velocity profile at `step`, or the last one before it.
    pub fn profile_at(&self, step: u64) -> &[Option<f64>] {
        at_or_before(&self.profiles, step)
    }

    /// The velocity fluctuation at `step`, or the last one before it.
    pub fn fluctuation_at(&self, step: u64) -> &[Option<f64>] {
        at_or_before(&self.fluctuations, step)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_by_step_and_the_last_before() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("series.csv"),
            "step,time,distance,tbl_lower,tbl_upper,regime\n0,0,0,,,\n100,1,0.1,0.2,0.8,mixed\n",
        )
        .unwrap();
        std::fs::write(
            dir.path().join("profiles.csv"),
            "step,distance,bin,v_avg_over_v0,v_fluctuation_over_v0\n100,0.1,0,0.05,0.2\n100,0.1,1,,\n100,0.1,2,0.95,0.7\n",
        )
        .unwrap();
        let t = RunTables::read(dir.path(), true).unwrap();
        assert_eq!(t.series_at(0).unwrap().regime, None);
        let p = t.series_at(150).unwrap();
        assert_eq!(
            (p.distance, p.regime.as_deref(), p.tbl),
            (Some(0.1), Some("mixed"), [Some(0.2), Some(0.8)])
        );
        assert_eq!(t.profile_at(120), &[Some(0.05), None, Some(0.95)]);
        assert_eq!(t.fluctuation_at(120), &[Some(0.2), None, Some(0.7)]);
        assert!(t.profile_at(50).is_empty());
        assert!(t.fluctuation_at(50).is_empty());
    }
}
