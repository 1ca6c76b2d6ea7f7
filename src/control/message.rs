//! The messages of the control channel: what a panel asks of a running scene, and what
//! the simulation side answers.

use super::{Change, LiveParameters, Retuned};
use std::path::PathBuf;

/// A request to the running scene. Every request is handled between two steps (at a
/// step boundary), in the order sent.
#[derive(Debug, Clone, PartialEq)]
pub enum Control {
    /// Change one parameter (validated with the scene file's rules first).
    Set(Change),
    /// Stop stepping (frames already sent are still shown).
    Pause,
    /// Step again.
    Resume,
    /// Do this many steps, then pause; a frame is sent after the last one.
    Step(u64),
    /// Build the scene anew from the current parameters (packings from the cache, or
    /// generated when the material changed) and start over at step 0.
    Reset,
    /// Write a checkpoint of the current state (resumable with `run --resume`).
    SaveCheckpoint,
    /// Write the current parameter set as a scene file that `run` accepts.
    ExportScene(PathBuf),
    /// End the session (the outputs are finished as at the end of a run).
    Quit,
}

/// Whether the scene is stepping.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Stepping until the run length is reached (then paused).
    Running,
    /// Not stepping.
    Paused,
    /// Doing the given number of steps more, then paused.
    Stepping(u64),
}

impl Mode {
    /// Name for a status line.
    pub fn as_str(self) -> &'static str {
        match self {
            Mode::Running => "running",
            Mode::Paused => "paused",
            Mode::Stepping(_) => "stepping",
        }
    }
}

/// What the simulation side tells the panel, in the order things happened.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// A change was applied at step `step`; `parameters` are now in force.
    Applied {
        /// The change.
        change: Change,
        /// Step boundary at which it took effect.
        step: u64,
        /// Sliding distance then \[L\] (sliding scenes).
        distance: Option<f64>,
        /// What it changed in the simulation (pair constants, dt, frame interval).
        retuned: Retuned,
        /// The parameters now in force.
        parameters: LiveParameters,
    },
    /// A change was refused; nothing changed.
    Refused {
        /// The change.
        change: Change,
        /// Why (the key and the accepted range, as the scene file's validation says).
        reason: String,
    },
    /// The mode changed (pause, resume, step, end of the run length).
    Mode {
        /// The new mode.
        mode: Mode,
        /// At step.
        step: u64,
    },
    /// The run length was reached: the scene paused. Resume goes on beyond it.
    Finished {
        /// At step.
        step: u64,
    },
    /// Building the scene anew (a reset) started; packing progress follows as text.
    Resetting,
    /// Packing generation progress during a reset.
    Progress(String),
    /// A line the scene's run says: a regime change, a particle lost through a rigid
    /// layer, a packing-cache warning (these start with `warning:`).
    Said(String),
    /// The scene was built anew; its outputs go to `run_dir`.
    ResetDone {
        /// The new run folder.
        run_dir: PathBuf,
        /// The parameters in force.
        parameters: LiveParameters,
    },
    /// A checkpoint was written.
    CheckpointSaved {
        /// The checkpoint file.
        path: PathBuf,
        /// At step.
        step: u64,
    },
    /// The scene file was written.
    Exported {
        /// The file.
        path: PathBuf,
    },
    /// The simulation blew up (it is paused; reset to go on).
    BlewUp(String),
    /// A request could not be carried out (e.g. a file could not be written).
    Failed(String),
}
