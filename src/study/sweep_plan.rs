//! A sweep's plan: the sweep file read with every member's effective configuration and
//! folder, the state of each member on disk (done, failed, resumable, pending), and
//! the run of a member, in this process or as a child process's command line.

use super::options::SweepOptions;
use crate::config::{Member, RunConfig, SceneConfig, SweepFile};
use crate::runner::CHECKPOINT_FILE;
use crate::runner::{RunOptions, RunStatus, SceneChoice};
use crate::scene::{run_and_frame_steps, scene_time_step};
use anyhow::{bail, Context};
use std::path::{Path, PathBuf};
use std::process::Command;

/// A sweep read from its file, with every member's effective configuration.
pub(super) struct Sweep {
    pub(super) file: SweepFile,
    /// The sweep file's absolute path.
    pub(super) path: PathBuf,
    pub(super) scene: Option<PathBuf>,
    pub(super) out: PathBuf,
    pub(super) members: Vec<Planned>,
}

/// A member with its configuration and length.
pub(super) struct Planned {
    pub(super) member: Member,
    pub(super) config: SceneConfig,
    pub(super) run_steps: u64,
    pub(super) dir: PathBuf,
}

/// Where a sweep member stands, as its folder shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MemberState {
    /// Not started (or started and killed before its first checkpoint).
    Pending,
    /// Has a checkpoint short of its end, at this step (the last row of its
    /// `series.csv`) [-].
    Resumable(u64),
    /// Completed its run length.
    Done,
    /// Blew up; not retried.
    Failed,
}

impl MemberState {
    /// The state as `sweep --list` shows it ("pending", "resumable at step 1200",
    /// "done", "failed (…)").
    pub fn as_str(self) -> String {
        match self {
            MemberState::Pending => "pending".into(),
            MemberState::Resumable(s) => format!("resumable at step {s}"),
            MemberState::Done => "done".into(),
            MemberState::Failed => "failed (blew up; see its status.json)".into(),
        }
    }
}

pub(super) fn load(args: &SweepOptions) -> anyhow::Result<Sweep> {
    let path = std::fs::canonicalize(&args.file)
        .with_context(|| format!("cannot read sweep file {}", args.file.display()))?;
    let name = path.display().to_string();
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("cannot read sweep file {name}"))?;
    let file = SweepFile::parse(&text, &name)?;
    if let Some(c) = &file.checkpoint_every {
        c.parse::<crate::runner::Every>()
            .map_err(|e| anyhow::anyhow!("{name}: key `checkpoint_every`: {e}"))?;
    }
    let base = path.parent().unwrap_or(Path::new("."));
    let scene = file.scene.as_ref().map(|s| base.join(s));
    let out = args
        .out
        .clone()
        .or_else(|| file.out.clone())
        .unwrap_or_else(|| PathBuf::from("sweeps").join(&file.name));
    let mut members = Vec::new();
    for mut member in file.members(&name)? {
        member.set.extend(args.set.iter().cloned());
        let (config, _) = crate::runner::load_scene(scene.as_deref(), &member.set, None)
            .with_context(|| format!("sweep member {} `{}`", member.index, member.label))?;
        let dt = scene_time_step(&config)?;
        let (run_steps, _) = run_and_frame_steps(&config, dt)?;
        let dir = out.join(&member.label);
        members.push(Planned {
            member,
            config,
            run_steps,
            dir,
        });
    }
    Ok(Sweep {
        file,
        path,
        scene,
        out,
        members,
    })
}

/// Reads where a member's folder stands; fails when the folder holds a run of another
/// configuration (the sweep file changed under it).
pub(super) fn state_of(p: &Planned) -> anyhow::Result<MemberState> {
    let config_path = p.dir.join("config.toml");
    let Ok(text) = std::fs::read_to_string(&config_path) else {
        return Ok(MemberState::Pending);
    };
    let on_disk = SceneConfig::parse(&text, &config_path.display().to_string(), &[])?;
    let strip = |c: &SceneConfig| SceneConfig {
        run: RunConfig::default(),
        ..c.clone()
    };
    if strip(&on_disk) != strip(&p.config) {
        bail!(
            "{} holds a run of another configuration than member `{}` of the sweep file: move it away, or restore the sweep file",
            p.dir.display(),
            p.member.label
        );
    }
    let status = RunStatus::read(&p.dir);
    let step = status.as_ref().map(|s| s.step);
    match status.as_ref().map(|s| s.status.as_str()) {
        Some("completed") if step.is_some_and(|s| s >= p.run_steps) => {
            return Ok(MemberState::Done)
        }
        Some("blew-up") => return Ok(MemberState::Failed),
        _ => {}
    }
    if p.dir.join(CHECKPOINT_FILE).exists() {
        let step = last_series_step(&p.dir).unwrap_or(0);
        return Ok(MemberState::Resumable(step));
    }
    Ok(MemberState::Pending)
}

/// Step of the last row of a run's `series.csv` (its progress), if any.
pub(super) fn last_series_step(dir: &Path) -> Option<u64> {
    use std::io::{Read, Seek, SeekFrom};
    let mut f = std::fs::File::open(dir.join("series.csv")).ok()?;
    let len = f.metadata().ok()?.len();
    let from = len.saturating_sub(4096);
    f.seek(SeekFrom::Start(from)).ok()?;
    let mut tail = String::new();
    f.read_to_string(&mut tail).ok()?;
    tail.lines()
        .rev()
        .find_map(|l| l.split(',').next().and_then(|s| s.parse().ok()))
}

/// The run of a member: a new run, or a resume.
pub(super) fn run_options(sweep: &Sweep, p: &Planned) -> anyhow::Result<RunOptions> {
    let resume = matches!(state_of(p)?, MemberState::Resumable(_));
    let checkpoint_every = match &sweep.file.checkpoint_every {
        Some(c) => Some(c.parse().map_err(|e: String| anyhow::anyhow!(e))?),
        None => None,
    };
    Ok(if resume {
        RunOptions {
            steps: Some(p.run_steps),
            checkpoint_every,
            resume: Some(p.dir.clone()),
            ..RunOptions::default()
        }
    } else {
        RunOptions {
            scene: SceneChoice {
                path: sweep.scene.clone(),
                set: p.member.set.clone(),
                seed: None,
            },
            out: Some(p.dir.clone()),
            checkpoint_every,
            ..RunOptions::default()
        }
    })
}

/// The same run as the command line of a child process on `threads` threads, quiet
/// (its output goes to the member's log).
pub(super) fn command_for(exe: &Path, a: &RunOptions, threads: Option<usize>) -> Command {
    let mut c = Command::new(exe);
    c.arg("run");
    if let Some(s) = &a.scene.path {
        c.arg(s);
    }
    for s in &a.scene.set {
        c.arg("--set").arg(s);
    }
    if let Some(t) = threads {
        c.arg("--threads").arg(t.to_string());
    }
    if let Some(d) = &a.out {
        c.arg("--out").arg(d);
    }
    if let Some(r) = &a.resume {
        c.arg("--resume").arg(r);
    }
    if let Some(s) = a.steps {
        c.arg("--steps").arg(s.to_string());
    }
    if let Some(e) = &a.checkpoint_every {
        c.arg("--checkpoint-every").arg(e.to_string());
    }
    c.arg("-q");
    c
}

/// A member of a sweep and where it stands.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepMember {
    /// Its position in the sweep file's order, the K of `--member K` [-].
    pub index: usize,
    /// Its label, the name of its folder.
    pub label: String,
    /// Its overrides: the sweep file's, then the command's `--set`.
    pub set: Vec<String>,
    /// Its run length \[steps\].
    pub run_steps: u64,
    /// Its run folder, `<out>/<label>`.
    pub dir: PathBuf,
    /// Where it stands on disk.
    pub state: MemberState,
}

/// The member's line of `sweep --list`: index, label, run length, state, overrides.
impl std::fmt::Display for SweepMember {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{:>3}  {:<32} {:>10} steps  {}  [{}]",
            self.index,
            self.label,
            self.run_steps,
            self.state.as_str(),
            self.set.join(" ")
        )
    }
}

/// The member planned as `p`, with its state on disk.
pub(super) fn member_of(p: &Planned) -> anyhow::Result<SweepMember> {
    Ok(SweepMember {
        index: p.member.index,
        label: p.member.label.clone(),
        set: p.member.set.clone(),
        run_steps: p.run_steps,
        dir: p.dir.clone(),
        state: state_of(p)?,
    })
}
