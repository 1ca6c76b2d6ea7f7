//! A scene running on its own thread under a control channel: the simulation side of
//! the panel. It builds the scene (packings from the cache), steps it, applies the
//! control messages between two steps, and records frames exactly as `run` does (a run
//! folder with the same files, plus `controls.csv`, the changes made while it ran);
//! every frame also goes to the view sinks the caller makes (the panel, Rerun).
//!
//! This file is the handle the caller keeps (channels, status, the end); the thread is
//! `session_driver`. Nothing here knows of a window: a test drives a session through
//! its channels.

use super::session_driver::Driver;
use crate::config::SceneConfig;
use crate::control::{Control, Event, LiveParameters, Mode};
use crate::frame::Frame;
use crate::output::{FrameSink, RunDir};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::Duration;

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

/// A running session: its channels and its thread.
pub struct Session {
    controls: Sender<Control>,
    events: Receiver<Event>,
    status: Arc<Mutex<Status>>,
    /// Set by [`Session::note_interrupt`]: the session ends as an interruption.
    interrupted: Arc<AtomicBool>,
    handle: Option<JoinHandle<anyhow::Result<SessionReport>>>,
}

impl Session {
    /// Starts the session thread: it builds the scene, then steps it (unless paused).
    pub fn start(options: SessionOptions, sinks: SinkFactory, wake: Waker) -> anyhow::Result<Self> {
        let (controls, control_rx) = channel();
        let (event_tx, events) = channel();
        let status = Arc::new(Mutex::new(Status::default()));
        let shared = status.clone();
        let interrupted = Arc::new(AtomicBool::new(false));
        let interrupt_seen = interrupted.clone();
        let handle = std::thread::Builder::new()
            .name("simulation".into())
            .spawn(move || {
                let result = Driver::new(options, sinks, event_tx, shared.clone(), wake.clone())
                    .and_then(|mut d| d.run(control_rx, &interrupt_seen));
                if let Ok(mut s) = shared.lock() {
                    s.ended = true;
                    s.activity = match &result {
                        Ok(_) => "ended".into(),
                        Err(e) => format!("stopped: {e:#}"),
                    };
                }
                wake();
                result
            })?;
        Ok(Session {
            controls,
            events,
            status,
            interrupted,
            handle: Some(handle),
        })
    }

    /// Marks the end of the session as an interruption (SIGINT/SIGTERM): the last
    /// scene's `status.json` then says "interrupted", as `run`'s does, instead of
    /// "ended in the panel". Call it before [`Session::finish`].
    pub fn note_interrupt(&self) {
        self.interrupted.store(true, Ordering::SeqCst);
    }

    /// Sends a request (handled at the next step boundary). False once the session
    /// has ended.
    pub fn send(&self, control: Control) -> bool {
        self.controls.send(control).is_ok()
    }

    /// A clone of the request channel.
    pub fn sender(&self) -> Sender<Control> {
        self.controls.clone()
    }

    /// The events so far, oldest first.
    pub fn events(&self) -> Vec<Event> {
        self.events.try_iter().collect()
    }

    /// Waits up to `timeout` for the next event.
    pub fn next_event(&self, timeout: Duration) -> Option<Event> {
        self.events.recv_timeout(timeout).ok()
    }

    /// The current status.
    pub fn status(&self) -> Status {
        self.status.lock().map(|s| s.clone()).unwrap_or_default()
    }

    /// True once the session thread has ended (quit, `exit_at_end`, or an error).
    pub fn has_ended(&self) -> bool {
        self.handle.as_ref().is_none_or(|h| h.is_finished())
    }

    /// Asks the session to end, waits for it, and returns its report.
    pub fn finish(mut self) -> anyhow::Result<SessionReport> {
        let _ = self.controls.send(Control::Quit);
        match self.handle.take() {
            Some(h) => h
                .join()
                .map_err(|_| anyhow::anyhow!("the simulation thread panicked"))?,
            None => anyhow::bail!("the session was already finished"),
        }
    }
}
