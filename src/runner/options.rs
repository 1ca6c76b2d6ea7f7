//! What a run is asked to do, as plain data: the command line fills it (`thirdbody
//! run`), so do `sweep` and library users.

use super::Every;
use std::path::PathBuf;

/// A scene file (or the embedded default scene) with overrides.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneChoice {
    /// Scene file (TOML); None: the embedded default scene.
    pub path: Option<PathBuf>,
    /// Overrides `KEY=VALUE`, applied in order (`material.strength=0.2`).
    pub set: Vec<String>,
    /// Random seed (overrides the scene's `seed`).
    pub seed: Option<u64>,
}

impl SceneChoice {
    /// Whether a scene file, an override or a seed was given (refused where a
    /// checkpoint fixes the scene).
    pub fn selects_a_scene(&self) -> bool {
        self.path.is_some() || !self.set.is_empty() || self.seed.is_some()
    }
}

/// A run to do: a new run of a scene, or the continuation of one (`resume`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunOptions {
    /// The scene (must be empty with `resume`: the checkpoint fixes it).
    pub scene: SceneChoice,
    /// Run folder (default `runs/<scene>-<time>`).
    pub out: Option<PathBuf>,
    /// Sliding distance to run \[L\] (overrides `run.*`; with `resume`, a new total).
    pub distance: Option<f64>,
    /// Steps to run (overrides `run.*`; with `resume`, a new total from step 0).
    pub steps: Option<u64>,
    /// Checkpoints every so often (one is always written at the end).
    pub checkpoint_every: Option<Every>,
    /// Continue the run in this folder from its checkpoint.
    pub resume: Option<PathBuf>,
    /// Render the run to this video file (or PNG folder) while it runs.
    pub video: Option<PathBuf>,
    /// The command line, for `run.json`.
    pub command_line: String,
}

/// `check`: the derived quantities of scene files.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CheckOptions {
    /// Scene files.
    pub scenes: Vec<PathBuf>,
    /// Overrides `KEY=VALUE` of every scene, applied in order.
    pub set: Vec<String>,
}

/// `export`: the particles of a scene as built, or of a run's checkpoint, to a file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ExportOptions {
    /// The scene to build (must be empty with `checkpoint`).
    pub scene: SceneChoice,
    /// Export the state in this run folder's checkpoint instead of a freshly built scene.
    pub checkpoint: Option<PathBuf>,
    /// Output file; `.xyz` writes extended XYZ, anything else a LAMMPS data file.
    pub out: PathBuf,
}
