//! `thirdbody run --resume RUN_DIR`: restore a run from its checkpoint, after checking
//! that the checkpoint belongs to the folder and to this program.

use super::checkpoint_file::read_checkpoint;
use super::prepared::Prepared;
use super::restore::{check_time_step, decode_simulation, without_run};
use super::{Progress, RunOptions};
use crate::checkpoint::Checkpoint;
use crate::config::{RunConfig, SceneConfig};
use crate::output::{timestamp, RunDir};
use crate::scene::run_and_frame_steps;
use crate::sim::Simulation;
use anyhow::{bail, Context};
use std::path::Path;

/// Restores the run in `dir`. None when it is already at its end (nothing to do).
pub(super) fn prepare_resume(
    args: &RunOptions,
    dir: &Path,
    threads: usize,
    progress: &dyn Progress,
) -> anyhow::Result<Option<Prepared>> {
    if args.scene.selects_a_scene() {
        bail!(
            "--resume continues the run as it was configured: a scene file, --set and --seed are not accepted (only --steps or --distance, to change its length, --threads and --checkpoint-every)"
        );
    }
    let checkpoint = read_checkpoint(dir)?;
    let ck_name = format!("{} (checkpoint)", dir.display());
    let mut config = SceneConfig::parse(&checkpoint.config_toml, &ck_name, &[])?;
    let sim = decode_simulation(&checkpoint, &config, &ck_name)?;
    check_time_step(&sim, &config, &ck_name)?;
    check_belongs(dir, &config)?;
    if checkpoint.program_version != env!("CARGO_PKG_VERSION") {
        progress.warning(&format!(
            "warning: the checkpoint was written by thirdbody {}, this is {}; bit-identical continuation is only guaranteed with the same program",
            checkpoint.program_version,
            env!("CARGO_PKG_VERSION")
        ));
    }
    // A new total length, if asked (and different).
    let mut run_steps = checkpoint.run_steps;
    let mut changed = false;
    if args.steps.is_some() || args.distance.is_some() {
        let (asked, steps) = asked_length(args, &config, &checkpoint, &sim, &ck_name)?;
        if steps != run_steps {
            config = asked;
            run_steps = steps;
            changed = true;
        }
    }
    if sim.step >= run_steps {
        progress.note(&format!(
            "{}: already at step {} of {run_steps}, nothing to do",
            dir.display(),
            sim.step
        ));
        return Ok(None);
    }
    let run_dir = RunDir {
        path: dir.to_path_buf(),
    };
    if changed {
        run_dir.write("config.toml", &config.to_toml())?;
    }
    note_resume(&run_dir, &args.command_line, threads, sim.step, run_steps)?;
    progress.note(&format!(
        "thirdbody {}: resuming `{}` in {} at step {} of {run_steps} ({} particles, {threads} threads)",
        env!("CARGO_PKG_VERSION"),
        config.name,
        dir.display(),
        sim.step,
        sim.len()
    ));
    Ok(Some(Prepared {
        config,
        sim,
        kind: checkpoint.kind,
        run_steps,
        frame_steps: checkpoint.frame_steps,
        dir: run_dir,
        recorder_state: Some(checkpoint.recorder),
        checkpoint_every: args.checkpoint_every,
    }))
}

/// Refuses a checkpoint whose configuration is not the folder's `config.toml` (apart
/// from the run length).
fn check_belongs(dir: &Path, config: &SceneConfig) -> anyhow::Result<()> {
    let config_path = dir.join("config.toml");
    let text = std::fs::read_to_string(&config_path)
        .with_context(|| format!("cannot read {}", config_path.display()))?;
    let on_disk = SceneConfig::parse(&text, &config_path.display().to_string(), &[])?;
    if without_run(&on_disk) != without_run(config) {
        bail!(
            "{}: the checkpoint does not belong to this run: its configuration differs from {} (restore that file, or start a new run)",
            dir.join(super::checkpoint_file::CHECKPOINT_FILE).display(),
            config_path.display()
        );
    }
    Ok(())
}

/// The configuration with the new total length `args` ask for, and that length in
/// steps: refused above the limits, with another frame interval, or behind the run.
fn asked_length(
    args: &RunOptions,
    config: &SceneConfig,
    checkpoint: &Checkpoint,
    sim: &Simulation,
    ck_name: &str,
) -> anyhow::Result<(SceneConfig, u64)> {
    let mut asked = config.clone();
    asked.run = RunConfig {
        steps: args.steps,
        distance: args.distance,
        time: None,
    };
    let (steps, frames) = run_and_frame_steps(&asked, sim.settings.dt)
        .with_context(|| format!("{ck_name}: refused"))?;
    if steps > asked.limits.max_steps {
        bail!(
            "{ck_name}: refused: a total length of {steps} steps is above limits.max_steps = {}",
            asked.limits.max_steps
        );
    }
    if frames != checkpoint.frame_steps {
        bail!(
            "{ck_name}: refused: frame interval {frames} differs from the run's {}",
            checkpoint.frame_steps
        );
    }
    if steps < sim.step {
        bail!(
            "the run is at step {}; a total length of {steps} steps is behind it",
            sim.step
        );
    }
    Ok((asked, steps))
}

/// Notes the resume in `run.json` (left as it is when it cannot be read).
fn note_resume(
    dir: &RunDir,
    command_line: &str,
    threads: usize,
    step: u64,
    run_steps: u64,
) -> anyhow::Result<()> {
    let meta_path = dir.file("run.json");
    let Ok(text) = std::fs::read_to_string(&meta_path) else {
        return Ok(());
    };
    let Ok(mut meta) = serde_json::from_str::<serde_json::Value>(&text) else {
        return Ok(());
    };
    let entry = serde_json::json!({
        "at_step": step,
        "command_line": command_line,
        "threads": threads,
        "started": timestamp(),
        "run_steps": run_steps,
    });
    match meta.get_mut("resumes").and_then(|v| v.as_array_mut()) {
        Some(list) => list.push(entry),
        None => meta["resumes"] = serde_json::json!([entry]),
    }
    dir.write("run.json", &serde_json::to_string_pretty(&meta)?)?;
    Ok(())
}
