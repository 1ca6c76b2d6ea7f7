//! `thirdbody sweep FILE`: run the members of a sweep, each in its own folder
//! `<out>/<label>/` (a run folder), so results made on separate machines merge by
//! copying folders. Finished members are skipped, interrupted ones resumed from their
//! checkpoint, the others started. `--jobs N` runs N members at once as child
//! processes; `--member K` runs member K in this process (a scheduler's array task);
//! `--emit-slurm` prints a Slurm array script doing that. The child processes are run
//! by `sweep_jobs.rs`.

use super::options::SweepOptions;
use crate::config::{Member, RunConfig, SceneConfig, SweepFile};
use crate::runner::CHECKPOINT_FILE;
use crate::runner::{RunOptions, RunStatus, SceneChoice, ViewFactory};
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

/// Where a member stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum MemberState {
    /// Not started (or started and killed before its first checkpoint).
    Pending,
    /// Has a checkpoint short of its end.
    Resumable(u64),
    /// Completed its run length.
    Done,
    /// Blew up; not retried.
    Failed,
}

impl MemberState {
    pub(super) fn as_str(self) -> String {
        match self {
            MemberState::Pending => "pending".into(),
            MemberState::Resumable(s) => format!("resumable at step {s}"),
            MemberState::Done => "done".into(),
            MemberState::Failed => "failed (blew up; see its status.json)".into(),
        }
    }
}

fn load(args: &SweepOptions) -> anyhow::Result<Sweep> {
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
pub(super) fn run_options(sweep: &Sweep, p: &Planned, quiet: bool) -> anyhow::Result<RunOptions> {
    let resume = matches!(state_of(p)?, MemberState::Resumable(_));
    let checkpoint_every = match &sweep.file.checkpoint_every {
        Some(c) => Some(c.parse().map_err(|e: String| anyhow::anyhow!(e))?),
        None => None,
    };
    Ok(if resume {
        RunOptions {
            steps: Some(p.run_steps),
            quiet,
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
            quiet,
            checkpoint_every,
            ..RunOptions::default()
        }
    })
}

/// The same run as the command line of a child process on `threads` threads.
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
    if a.quiet {
        c.arg("-q");
    }
    c
}

fn write_index(sweep: &Sweep) -> anyhow::Result<()> {
    std::fs::create_dir_all(&sweep.out)
        .with_context(|| format!("cannot create {}", sweep.out.display()))?;
    let index = serde_json::json!({
        "name": sweep.file.name,
        "sweep_file": sweep.path,
        "scene": sweep.scene,
        "members": sweep.members.iter().map(|p| serde_json::json!({
            "index": p.member.index,
            "label": p.member.label,
            "set": p.member.set,
            "run_steps": p.run_steps,
        })).collect::<Vec<_>>(),
    });
    let path = sweep.out.join("sweep.json");
    std::fs::write(&path, serde_json::to_string_pretty(&index)?)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// Runs the sweep as `args` ask: every member in child processes, or member
/// `args.member` in this process (its views from `views`, as `run` makes them).
pub fn sweep(
    args: &SweepOptions,
    command_line: &str,
    views: &mut ViewFactory<'_>,
) -> anyhow::Result<()> {
    let sweep = load(args)?;
    if args.emit_slurm {
        print!("{}", slurm_script(&sweep, args)?);
        return Ok(());
    }
    if args.list {
        for p in &sweep.members {
            println!(
                "{:>3}  {:<32} {:>10} steps  {}  [{}]",
                p.member.index,
                p.member.label,
                p.run_steps,
                state_of(p)?.as_str(),
                p.member.set.join(" ")
            );
        }
        return Ok(());
    }
    write_index(&sweep)?;
    if let Some(k) = args.member {
        let Some(p) = sweep.members.get(k) else {
            bail!(
                "--member {k}: the sweep has members 0..{} (see `thirdbody sweep {} --list`)",
                sweep.members.len().saturating_sub(1),
                args.file.display()
            );
        };
        return match state_of(p)? {
            MemberState::Done => {
                eprintln!("member {k} `{}`: already done", p.member.label);
                Ok(())
            }
            MemberState::Failed => bail!(
                "member {k} `{}` blew up earlier; see {}",
                p.member.label,
                p.dir.display()
            ),
            _ => {
                let mut a = run_options(&sweep, p, args.quiet)?;
                a.command_line = command_line.to_string();
                crate::runner::run(&a, views).map(|_| ())
            }
        };
    }
    super::sweep_jobs::run_all(&sweep, args)
}

fn slurm_script(sweep: &Sweep, args: &SweepOptions) -> anyhow::Result<String> {
    let exe = std::env::current_exe().context("cannot find the thirdbody executable")?;
    let out = std::path::absolute(&sweep.out)?;
    let n = sweep.members.len();
    let cpus = args.threads.unwrap_or(4);
    let q = |p: &Path| format!("'{}'", p.display().to_string().replace('\'', "'\\''"));
    Ok(format!(
        r#"#!/bin/bash
# Slurm array job for the thirdbody sweep `{name}`: {n} members, one per task
# (task K runs `thirdbody sweep FILE --member K`, in its own folder {out_disp}/<label>).
# Submit: sbatch this-script.sh. A task near its time limit gets SIGTERM 5 minutes
# early, writes a checkpoint and exits; submitting the script again skips the
# finished members and resumes the interrupted ones from their checkpoints.
# Create the output folder first (Slurm opens the log files before the script runs):
#   mkdir -p {out}
#SBATCH --job-name=thirdbody-{name}
#SBATCH --array=0-{last}
#SBATCH --cpus-per-task={cpus}
#SBATCH --ntasks=1
#SBATCH --time={time}
#SBATCH --signal=B:TERM@300
#SBATCH --output={out_disp}/slurm-%A_%a.log
#SBATCH --open-mode=append
set -euo pipefail
mkdir -p {out}
export THIRDBODY_CACHE="${{THIRDBODY_CACHE:-{cache}}}"
exec {exe} sweep {file} --member "$SLURM_ARRAY_TASK_ID" --out {out} --threads "${{SLURM_CPUS_PER_TASK:-{cpus}}}" -q
"#,
        name = sweep.file.name,
        last = n.saturating_sub(1),
        time = args.slurm_time,
        out_disp = out.display(),
        out = q(&out),
        cache = out.join("packings").display(),
        exe = q(&exe),
        file = q(&sweep.path),
    ))
}
