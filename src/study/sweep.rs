//! `thirdbody sweep FILE`: run the members of a sweep, each in its own folder
//! `<out>/<label>/` (a run folder), so results made on separate machines merge by
//! copying folders. Finished members are skipped, interrupted ones resumed from their
//! checkpoint, the others started. `--jobs N` runs N members at once as child
//! processes; `--member K` runs member K in this process (a scheduler's array task);
//! `--emit-slurm` prints a Slurm array script doing that. The child processes are run
//! by `sweep_jobs.rs`.

use super::options::SweepOptions;
use super::sweep_jobs::SweepRun;
use super::sweep_plan::{load, member_of, run_options, MemberState, Sweep, SweepMember};
use crate::runner::Progress;
use crate::runner::{RunOutcome, ViewFactory};
use anyhow::{bail, Context};
use std::path::Path;

/// What `sweep` did, as its options asked.
#[derive(Debug, Clone, PartialEq)]
pub enum SweepOutcome {
    /// [`SweepOptions::emit_slurm`]: the Slurm array script, to print as it is.
    SlurmScript(String),
    /// [`SweepOptions::list`]: every member and where it stands.
    Members(Vec<SweepMember>),
    /// [`SweepOptions::member`]: the member was done already; nothing ran.
    AlreadyDone(SweepMember),
    /// [`SweepOptions::member`]: the member ran (or resumed) in this process.
    MemberRan {
        /// The member, as it stood before the run.
        member: SweepMember,
        /// How its run ended.
        run: RunOutcome,
    },
    /// The unfinished members ran as child processes.
    Ran(SweepRun),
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

/// Runs the sweep as `args` ask: every unfinished member in child processes
/// (`args.jobs` at a time, saying through `progress` which start and end, and how far
/// the sweep is every 30 s), or member `args.member` in this process (its views from
/// `views`, as `run` makes them); or only lists the members or writes the Slurm
/// script. Fails when a member failed (unless interrupted) or has failed before
/// (`--member`).
pub fn sweep(
    args: &SweepOptions,
    command_line: &str,
    views: &mut ViewFactory<'_>,
    progress: &dyn Progress,
) -> anyhow::Result<SweepOutcome> {
    let sweep = load(args)?;
    if args.emit_slurm {
        return Ok(SweepOutcome::SlurmScript(slurm_script(&sweep, args)?));
    }
    // Only the member run reads its own folder: a scheduler's other tasks may be
    // writing theirs.
    let all =
        || -> anyhow::Result<Vec<SweepMember>> { sweep.members.iter().map(member_of).collect() };
    if args.list {
        return Ok(SweepOutcome::Members(all()?));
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
        let member = member_of(p)?;
        return match member.state {
            MemberState::Done => Ok(SweepOutcome::AlreadyDone(member)),
            MemberState::Failed => bail!(
                "member {k} `{}` blew up earlier; see {}",
                p.member.label,
                p.dir.display()
            ),
            _ => {
                let mut a = run_options(&sweep, p)?;
                a.command_line = command_line.to_string();
                let run = crate::runner::run(&a, views, progress)?;
                Ok(SweepOutcome::MemberRan { member, run })
            }
        };
    }
    super::sweep_jobs::run_all(&sweep, all()?, args, progress).map(SweepOutcome::Ran)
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
