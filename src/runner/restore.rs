//! A run folder's checkpoint restored: the configuration and the simulation state
//! exactly as the run would continue from it, after checking that this program derives
//! the same time step (`run --resume`, `bench --from`, `export --checkpoint`).

use super::checkpoint_file::read_checkpoint;
use crate::checkpoint::Checkpoint;
use crate::codec::Reader;
use crate::config::{RunConfig, SceneConfig};
use crate::model::PairLaw;
use crate::scene::{scene_time_step, SceneKind};
use crate::sim::Simulation;
use anyhow::{bail, Context};
use std::path::Path;

/// The configuration without its run length (what must match for a resume).
pub(super) fn without_run(c: &SceneConfig) -> SceneConfig {
    SceneConfig {
        run: RunConfig::default(),
        ..c.clone()
    }
}

/// The simulation state of a checkpoint of a run configured by `config` (`ck_name`
/// names the checkpoint in errors).
pub(super) fn decode_simulation(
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
pub fn check_time_step(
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
pub struct RestoredCheckpoint {
    /// The run's configuration, as the checkpoint holds it.
    pub config: SceneConfig,
    /// The simulation state at the checkpoint's step.
    pub sim: Simulation,
    /// What the scene is.
    pub kind: SceneKind,
    /// How errors name the checkpoint.
    pub name: String,
}

/// Reads and decodes the checkpoint in run folder `dir`.
pub fn restore_checkpoint(dir: &Path) -> anyhow::Result<RestoredCheckpoint> {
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
