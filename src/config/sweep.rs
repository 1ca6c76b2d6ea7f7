//! Sweep files: a base scene and the members to run, each a list of `--set` overrides,
//! given as a grid (the product of axes) and/or an explicit list.
//!
//! ```toml
//! version = 1
//! name = "paper"
//! scene = "p0.01-dstar0.1-sigma0.1.toml"   # relative to the sweep file; default: the embedded scene
//! set = ["run.distance=50"]                 # overrides of every member
//! checkpoint_every = "1L"                   # as `run --checkpoint-every`
//! out = "runs/sweep-paper"                  # relative to the working directory; default sweeps/<name>
//!
//! [[axis]]                                  # members: every combination of the axes' values,
//! name = "p"                                # the first axis varying slowest
//! key = "sliding.pressure"
//! values = [0.01, 0.02, 0.04]               # member label part: p0.01, p0.02, p0.04
//!
//! [[axis]]
//! name = "material"
//! keys = ["material.strength", "material.surface_energy"]
//! values = [[0.1, 1.5625e-5], [0.1, 3.125e-5]]
//! labels = ["dstar0.05-sigma0.1", "dstar0.1-sigma0.1"]
//!
//! [[member]]                                # and/or explicit members, after the grid
//! name = "long-run"
//! set = ["sliding.pressure=0.01", "run.distance=100"]
//! ```
//!
//! A member's label (its folder name) joins its axis labels with `-`; labels must be
//! unique. This module parses text; reading files is the caller's business.

use super::ConfigError;
use serde::Deserialize;
use std::path::PathBuf;

/// Current sweep file format version.
pub const SWEEP_VERSION: u32 = 1;

/// Most members a sweep may have (grid and list together) [-].
pub const MAX_MEMBERS: usize = 10_000;

/// A sweep file as written.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Format version; must be 1.
    pub version: u32,
    /// Sweep name (default output folder `sweeps/<name>`).
    pub name: String,
    /// Base scene file, relative to the sweep file. Default: the embedded scene.
    #[serde(default)]
    pub scene: Option<PathBuf>,
    /// Overrides applied to every member, before the member's own.
    #[serde(default)]
    pub set: Vec<String>,
    /// Checkpoint interval of every member (`run --checkpoint-every` syntax).
    #[serde(default)]
    pub checkpoint_every: Option<String>,
    /// Output folder, relative to the working directory. Default `sweeps/<name>`.
    #[serde(default)]
    pub out: Option<PathBuf>,
    /// Grid axes.
    #[serde(default)]
    pub axis: Vec<Axis>,
    /// Explicit members.
    #[serde(default)]
    pub member: Vec<MemberSpec>,
}

/// One axis of the grid.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// Name, the prefix of the default labels.
    pub name: String,
    /// The key each value sets (give `key` or `keys`).
    #[serde(default)]
    pub key: Option<String>,
    /// Several keys set together: each value is an array of as many entries.
    #[serde(default)]
    pub keys: Option<Vec<String>>,
    /// The values.
    pub values: Vec<toml::Value>,
    /// Label of each value (default `<name><value>`).
    #[serde(default)]
    pub labels: Option<Vec<String>>,
}

/// An explicit member.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MemberSpec {
    /// Label (folder name).
    pub name: String,
    /// Its overrides.
    #[serde(default)]
    pub set: Vec<String>,
}

/// One run of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Member {
    /// Position in the sweep (0-based): `sweep --member K`.
    pub index: usize,
    /// Label, the name of its folder.
    pub label: String,
    /// All its overrides, in order (the sweep's, then its own).
    pub set: Vec<String>,
}

fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

impl SweepFile {
    /// Parses and checks a sweep file; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<SweepFile, ConfigError> {
        let s: SweepFile = toml::from_str(text).map_err(|e| ConfigError::Parse {
            file: file.to_string(),
            message: e.to_string().trim_end().to_string(),
        })?;
        if s.version != SWEEP_VERSION {
            return Err(ConfigError::Range {
                file: file.into(),
                key: "version".into(),
                value: s.version.to_string(),
                accepted: format!("{SWEEP_VERSION}"),
            });
        }
        let members = s.members(file)?;
        if members.is_empty() {
            return Err(ConfigError::Conflict {
                file: file.into(),
                message: "the sweep has no member: give [[axis]] entries or [[member]] entries"
                    .into(),
            });
        }
        Ok(s)
    }

    /// The members: the grid (first axis slowest), then the explicit ones.
    pub fn members(&self, file: &str) -> Result<Vec<Member>, ConfigError> {
        let conflict = |message: String| ConfigError::Conflict {
            file: file.into(),
            message,
        };
        // Per axis: (label, assignments) of each value.
        let axes = self
            .axis
            .iter()
            .enumerate()
            .map(|(a, axis)| axis.entries(a).map_err(conflict))
            .collect::<Result<Vec<_>, _>>()?;
        let mut members = self.grid(&axes).map_err(conflict)?;
        for m in &self.member {
            let mut set = self.set.clone();
            set.extend(m.set.iter().cloned());
            members.push(Member {
                index: members.len(),
                label: m.name.clone(),
                set,
            });
        }
        check_labels(&members).map_err(conflict)?;
        Ok(members)
    }

    /// The members of the grid of `axes` (each a list of (label, assignments)), the
    /// first axis slowest; a message when there are too many.
    fn grid(&self, axes: &[AxisEntries]) -> Result<Vec<Member>, String> {
        if axes.is_empty() {
            return Ok(Vec::new());
        }
        // Checked before the members are listed: 70 axes of two values overflow.
        let total = axes
            .iter()
            .try_fold(1usize, |n, a| n.checked_mul(a.len()))
            .filter(|&n| n + self.member.len() <= MAX_MEMBERS)
            .ok_or_else(|| {
                format!(
                    "the grid of {} axes ({} values) has more than {MAX_MEMBERS} members",
                    axes.len(),
                    axes.iter()
                        .map(|a| a.len().to_string())
                        .collect::<Vec<_>>()
                        .join(" × ")
                )
            })?;
        let mut members = Vec::new();
        for n in 0..total {
            let mut rest = n;
            let mut pick = vec![0; axes.len()];
            for a in (0..axes.len()).rev() {
                pick[a] = rest % axes[a].len();
                rest /= axes[a].len();
            }
            let mut set = self.set.clone();
            let mut labels = Vec::new();
            for (a, &k) in pick.iter().enumerate() {
                labels.push(axes[a][k].0.clone());
                set.extend(axes[a][k].1.iter().cloned());
            }
            members.push(Member {
                index: members.len(),
                label: labels.join("-"),
                set,
            });
        }
        Ok(members)
    }
}

/// An axis's values, each as its label and its assignments.
type AxisEntries = Vec<(String, Vec<String>)>;

impl Axis {
    /// The label and assignments of each value of this axis, the `a`-th of the sweep; a
    /// message when the axis is malformed.
    fn entries(&self, a: usize) -> Result<AxisEntries, String> {
        let keys: Vec<String> = match (&self.key, &self.keys) {
            (Some(k), None) => vec![k.clone()],
            (None, Some(ks)) if !ks.is_empty() => ks.clone(),
            _ => {
                return Err(format!(
                    "axis {a} (`{}`): give exactly one of `key` or `keys`",
                    self.name
                ))
            }
        };
        if self.values.is_empty() {
            return Err(format!("axis `{}` has no values", self.name));
        }
        if let Some(l) = &self.labels {
            if l.len() != self.values.len() {
                return Err(format!(
                    "axis `{}`: {} labels for {} values",
                    self.name,
                    l.len(),
                    self.values.len()
                ));
            }
        }
        let mut entries = Vec::new();
        for (k, v) in self.values.iter().enumerate() {
            let parts = self.parts(k, v, keys.len())?;
            let set = keys
                .iter()
                .zip(&parts)
                .map(|(key, p)| format!("{key}={p}"))
                .collect();
            let label = match &self.labels {
                Some(l) => l[k].clone(),
                None => format!(
                    "{}{}",
                    self.name,
                    parts
                        .iter()
                        .map(|p| value_text(p))
                        .collect::<Vec<_>>()
                        .join("_")
                ),
            };
            entries.push((label, set));
        }
        Ok(entries)
    }

    /// The `k`-th value `v` split into one value per key (of `n`): itself under `key`,
    /// its entries under `keys`.
    fn parts<'v>(
        &self,
        k: usize,
        v: &'v toml::Value,
        n: usize,
    ) -> Result<Vec<&'v toml::Value>, String> {
        if self.key.is_some() {
            return Ok(vec![v]);
        }
        match v.as_array() {
            Some(arr) if arr.len() == n => Ok(arr.iter().collect()),
            _ => Err(format!(
                "axis `{}`: value {k} must be an array of {n} entries, one per key",
                self.name
            )),
        }
    }
}

/// Checks that every label is a plain folder name and names one member.
fn check_labels(members: &[Member]) -> Result<(), String> {
    let mut seen = std::collections::BTreeSet::new();
    for m in members {
        let safe = !m.label.is_empty()
            && m.label
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_.+".contains(c));
        if !safe {
            return Err(format!(
                "member label `{}` is not a plain folder name (letters, digits, - _ . +)",
                m.label
            ));
        }
        if !seen.insert(m.label.clone()) {
            return Err(format!("two members are labelled `{}`", m.label));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_then_list_with_labels() {
        let text = r#"
version = 1
name = "t"
set = ["run.steps=10"]
[[axis]]
name = "p"
key = "sliding.pressure"
values = [0.01, 0.02]
[[axis]]
name = "m"
keys = ["material.strength", "material.critical_length"]
values = [[0.1, 0.05], [0.2, 0.1]]
labels = ["soft", "hard"]
[[member]]
name = "extra"
set = ["seed=2"]
"#;
        let s = SweepFile::parse(text, "t.toml").unwrap();
        let m = s.members("t.toml").unwrap();
        let labels: Vec<&str> = m.iter().map(|m| m.label.as_str()).collect();
        assert_eq!(
            labels,
            [
                "p0.01-soft",
                "p0.01-hard",
                "p0.02-soft",
                "p0.02-hard",
                "extra"
            ]
        );
        assert_eq!(
            m[1].set,
            [
                "run.steps=10",
                "sliding.pressure=0.01",
                "material.strength=0.2",
                "material.critical_length=0.1"
            ]
        );
        assert_eq!(m[4].set, ["run.steps=10", "seed=2"]);
        let dup = "version = 1\nname = \"t\"\n[[member]]\nname = \"a\"\n[[member]]\nname = \"a\"\n";
        assert!(SweepFile::parse(dup, "d.toml")
            .unwrap_err()
            .to_string()
            .contains("`a`"));
        assert!(SweepFile::parse("version = 1\nname = \"t\"\n", "e.toml").is_err());
    }
}
