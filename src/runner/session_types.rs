//! What a panel's session is started with and what it reports: shared by the handle
//! ([`super::Session`]) and its thread (`session_driver`).

use crate::config::SceneConfig;
use crate::control::{LiveParameters, Mode};
use crate::frame::Frame;
use crate::output::{FrameSink, RunDir};
use std::path::PathBuf;
use std::sync::Arc;

/// Makes the view sinks of each recorder (one per scene built: the first and every
/// reset), from the configuration, the run folder and the first frame.
pub type SinkFactory =
    Box<dyn FnMut(&SceneConfig, &RunDir, &Frame) -> anyhow::Result<Vec<FrameSink>> + Send>;

/// Called when the panel should look again (new status, new events).
pub type Waker = Arc<dyn Fn() + Send + Sync>;

/// How to start a session.
pub struct SessionOptions {
    /// The scene (valid).
    pub config: SceneConfig,
    /// Where it came from (for `run.json`).
    pub source: String,
    /// Run folder of the first scene (default `runs/<name>-<time>`). Each reset starts
    /// a new folder: `<out>-reset<k>` when given, else a new default one.
    pub out: Option<PathBuf>,
    /// Start paused.
    pub paused: bool,
    /// End the session when the run length is reached (scripts, measurements).
    pub exit_at_end: bool,
    /// The command line (for `run.json`).
    pub command_line: String,
}

/// What the panel sees of the running scene between frames.
#[derive(Debug, Clone, PartialEq)]
pub struct Status {
    /// What the session is doing: "building the scene", "running", "paused", …
    pub activity: String,
    /// Stepping or not.
    pub mode: Mode,
    /// Steps done.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Sliding distance \[L\] (sliding scenes).
    pub distance: Option<f64>,
    /// Steps per second over the last refresh interval (0 when not stepping).
    pub steps_per_second: f64,
    /// Step at which the run length is reached.
    pub end_step: u64,
    /// Particles.
    pub particles: usize,
    /// The run folder of the current scene.
    pub run_dir: Option<PathBuf>,
    /// The parameters in force (None until the scene is built).
    pub parameters: Option<LiveParameters>,
    /// The session has ended.
    pub ended: bool,
}

impl Default for Status {
    fn default() -> Self {
        Status {
            activity: "starting".into(),
            mode: Mode::Paused,
            step: 0,
            time: 0.0,
            distance: None,
            steps_per_second: 0.0,
            end_step: 0,
            particles: 0,
            run_dir: None,
            parameters: None,
            ended: false,
        }
    }
}

/// What a session did, at its end.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SessionReport {
    /// Steps done over all scenes.
    pub steps: u64,
    /// Frames recorded over all scenes.
    pub frames: u64,
    /// Wall time spent stepping (batches of steps, frame capture included) \[s\].
    pub stepping_seconds: f64,
    /// Particle-steps per second while stepping.
    pub particle_steps_per_second: f64,
    /// Run folders written, in order.
    pub run_dirs: Vec<PathBuf>,
}
