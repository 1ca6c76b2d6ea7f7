//! `thirdbody run --resume RUN_DIR`: restore a run from its checkpoint, after checking
//! that the checkpoint belongs to the folder and to this program.

use super::checkpoint_file::read_checkpoint;
use super::cli::RunArgs;
use super::run::Prepared;
use crate::checkpoint::Checkpoint;
use crate::codec::Reader;
use crate::config::{RunConfig, SceneConfig};
use crate::model::PairLaw;
use crate::output::{timestamp, RunDir};
use crate::scene::{run_and_frame_steps, scene_time_step, SceneKind};
use crate::sim::Simulation;
use anyhow::{bail, Context};
use std::path::Path;

/// The configuration without its run length (what must match for a resume).
fn without_run(c: &SceneConfig) -> SceneConfig {
    SceneConfig {
        run: RunConfig::default(),
        ..c.clone()
    }
}

/// The simulation state of a checkpoint of a run configured by `config` (`ck_name`
/// names the checkpoint in errors).
fn decode_simulation(
    checkpoint: &Checkpoint,
    config: &SceneConfig,
    ck_name: &str,
) -> anyhow::Result<Simulation> {
    let law = PairLaw::new(&config.material()?);
    let mut r = Reader::new(&checkpoint.simulation);
    let sim =
        Simulation::decode_state(&mut r, law).with_context(|| format!("{ck_name}: refused"))?;
    r.finish("simulation state")
        .with_context(|| format!("{ck_name}: refused"))?;
    Ok(sim)
}

/// Refuses a restored state whose time step is not the one this program derives from
/// its configuration (it would not continue as the run did).
pub(super) fn check_time_step(
    sim: &Simulation,
    config: &SceneConfig,
    ck_name: &str,
) -> anyhow::Result<()> {
    let dt = scene_time_step(config)?;
    if dt.to_bits() != sim.settings.dt.to_bits() {
        bail!(
            "{ck_name}: refused: its time step {:e} differs from the {:e} this program derives from the configuration",
            sim.settings.dt,
            dt
        );
    }
    Ok(())
}

/// A checkpoint of a run folder restored (for `bench --from` and `export
/// --checkpoint`): the configuration, the simulation state exactly as the run would
/// continue from it, and the scene's kind.
pub(super) struct RestoredCheckpoint {
    pub config: SceneConfig,
    pub sim: Simulation,
    pub kind: SceneKind,
    /// How errors name the checkpoint.
    pub name: String,
}

/// Reads and decodes the checkpoint in run folder `dir`.
pub(super) fn restore_checkpoint(dir: &Path) -> anyhow::Result<RestoredCheckpoint> {
    let checkpoint = read_checkpoint(dir)?;
    let name = format!("{} (checkpoint)", dir.display());
    let config = SceneConfig::parse(&checkpoint.config_toml, &name, &[])?;
    let sim = decode_simulation(&checkpoint, &config, &name)?;
    Ok(RestoredCheckpoint {
        config,
        sim,
        kind: checkpoint.kind,
        name,
    })
}

/// Restores the run in `dir`. None when it is already at its end (nothing to do).
pub(super) fn prepare_resume(
    args: &RunArgs,
    dir: &Path,
    command_line: &str,
    threads: usize,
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
    let config_path = dir.join("config.toml");
    let text = std::fs::read_to_string(&config_path)
        .with_context(|| format!("cannot read {}", config_path.display()))?;
    let on_disk = SceneConfig::parse(&text, &config_path.display().to_string(), &[])?;
    if without_run(&on_disk) != without_run(&config) {
        bail!(
            "{}: the checkpoint does not belong to this run: its configuration differs from {} (restore that file, or start a new run)",
            dir.join(super::checkpoint_file::CHECKPOINT_FILE).display(),
            config_path.display()
        );
    }
    if checkpoint.program_version != env!("CARGO_PKG_VERSION") {
        eprintln!(
            "warning: the checkpoint was written by thirdbody {}, this is {}; bit-identical continuation is only guaranteed with the same program",
            checkpoint.program_version,
            env!("CARGO_PKG_VERSION")
        );
    }
    let dt = sim.settings.dt;
    // A new total length, if asked (and different).
    let mut run_steps = checkpoint.run_steps;
    let mut changed = false;
    if args.steps.is_some() || args.distance.is_some() {
        let mut asked = config.clone();
        asked.run = RunConfig {
            steps: args.steps,
            distance: args.distance,
            time: None,
        };
        let (steps, frames) =
            run_and_frame_steps(&asked, dt).with_context(|| format!("{ck_name}: refused"))?;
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
        if steps != run_steps {
            config = asked;
            run_steps = steps;
            changed = true;
        }
    }
    if sim.step >= run_steps {
        if !args.quiet {
            eprintln!(
                "{}: already at step {} of {run_steps}, nothing to do",
                dir.display(),
                sim.step
            );
        }
        return Ok(None);
    }
    let run_dir = RunDir {
        path: dir.to_path_buf(),
    };
    if changed {
        run_dir.write("config.toml", &config.to_toml())?;
    }
    // Note the resume in run.json.
    let meta_path = dir.join("run.json");
    if let Ok(text) = std::fs::read_to_string(&meta_path) {
        if let Ok(mut meta) = serde_json::from_str::<serde_json::Value>(&text) {
            let entry = serde_json::json!({
                "at_step": sim.step,
                "command_line": command_line,
                "threads": threads,
                "started": timestamp(),
                "run_steps": run_steps,
            });
            match meta.get_mut("resumes").and_then(|v| v.as_array_mut()) {
                Some(list) => list.push(entry),
                None => meta["resumes"] = serde_json::json!([entry]),
            }
            run_dir.write("run.json", &serde_json::to_string_pretty(&meta)?)?;
        }
    }
    if !args.quiet {
        eprintln!(
            "thirdbody {}: resuming `{}` in {} at step {} of {run_steps} ({} particles, {threads} threads)",
            env!("CARGO_PKG_VERSION"),
            config.name,
            dir.display(),
            sim.step,
            sim.len()
        );
    }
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
