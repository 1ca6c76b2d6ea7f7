//! A run ready to step: built from a scene, or restored from a checkpoint.

use super::Every;
use crate::config::SceneConfig;
use crate::output::RunDir;
use crate::scene::SceneKind;
use crate::sim::Simulation;

/// A run ready to step.
pub struct Prepared {
    /// The effective configuration.
    pub config: SceneConfig,
    /// The simulation at its first step to do.
    pub sim: Simulation,
    /// What the scene is.
    pub kind: SceneKind,
    /// Total run length from step 0.
    pub run_steps: u64,
    /// Steps between frames.
    pub frame_steps: u64,
    /// The run folder.
    pub dir: RunDir,
    /// Recorder state of the checkpoint (None for a new run).
    pub recorder_state: Option<Vec<u8>>,
    /// Checkpoint interval.
    pub checkpoint_every: Option<Every>,
}
