//! The recorder: a thread that receives frames from the simulation, measures them and
//! writes `series.csv`, `profiles.csv`, `events.csv`, `wear_particles.csv` and the
//! particle dumps as the run goes, writes checkpoints, and hands each frame with its
//! observation to the view sinks (live viewer, `.rrd` file).
//!
//! A checkpoint request travels through the same channel as the frames, so when the
//! recorder handles it, every earlier frame is written and measured: the checkpoint
//! holds the simulation state of that step with the analyzer windows and the output
//! file lengths that belong to it, and the run loop's own state (its pending wear-window
//! capture, [`crate::window_capture`]), which a resumed run gets back.

use super::checkpoint_file::write_checkpoint;
use super::recorder_state::State;
pub use super::recording::Recording;
use super::LineSender;
use crate::checkpoint::Checkpoint;
use crate::config::SceneConfig;
use crate::frame::{Frame, ParticleDump};
use crate::measure::{Summary, SummaryPoint};
use crate::output::{dump_file_name, write_xyz, DumpWear, FrameSink, MeasuredFrame, RunDir};
use crate::scene::SceneKind;
use anyhow::Context;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

/// Messages in flight between the simulation and the recorder. Files never drop
/// frames: when the recorder falls behind, the simulation waits.
const CHANNEL_FRAMES: usize = 8;

/// What the recorder is sent.
pub enum Record {
    /// A frame: a row of every table.
    Frame(Box<Frame>),
    /// The frame of a stop between two frames ([`Frame::capture_stop`]): a stop row of
    /// `series.csv` only, left out of every average ([`crate::output::series`]).
    Stop(Box<Frame>),
    /// A particle dump.
    Dump(Box<ParticleDump>),
    /// Write a checkpoint with this simulation state (from `Simulation::encode_state`)
    /// and the run loop's own state (its pending wear-window capture), which the
    /// recorder keeps with its own and hands back on resume.
    Checkpoint {
        /// The simulation's step.
        step: u64,
        /// Simulation state bytes.
        simulation: Vec<u8>,
        /// Run-loop state bytes ([`crate::window_capture::WindowCapture::encode_state`]).
        run: Vec<u8>,
    },
    /// The run's parameters changed (the panel): later checkpoints carry this context.
    Context(Box<CheckpointContext>),
}

/// The parts of a checkpoint that do not change during a run (unless the panel changes
/// the parameters: [`Record::Context`]).
#[derive(Debug, Clone)]
pub struct CheckpointContext {
    /// Effective configuration (TOML).
    pub config_toml: String,
    /// Scene kind.
    pub kind: SceneKind,
    /// Run length in steps, from step 0.
    pub run_steps: u64,
    /// Steps between frames.
    pub frame_steps: u64,
}

/// What the recorder thread has kept so far, and why it stopped if an output failed;
/// shared with the run loop, which stops stepping once an output failed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Kept {
    /// Step of the last frame whose rows were all written.
    pub frame_step: Option<u64>,
    /// Step of the checkpoint on disk (written by this process, or resumed from).
    pub checkpoint_step: Option<u64>,
    /// The failure that stopped the recorder: the file and the OS error.
    pub failure: Option<String>,
}

#[derive(Default)]
struct Shared {
    failed: AtomicBool,
    kept: Mutex<Kept>,
}

impl Shared {
    fn update(&self, f: impl FnOnce(&mut Kept)) {
        let mut k = self.kept.lock().unwrap_or_else(|e| e.into_inner());
        f(&mut k);
    }
}

/// A running recorder.
pub struct Recorder {
    sender: Option<SyncSender<Record>>,
    handle: Option<JoinHandle<anyhow::Result<Recording>>>,
    shared: Arc<Shared>,
}

impl Recorder {
    /// Starts the recorder of a new run: creates the tables (`first` fixes their
    /// columns) and records `first`. Every frame is also offered to `sinks` (each by its
    /// own delivery policy), after the files are written.
    pub fn start(
        config: &SceneConfig,
        dir: &RunDir,
        first: &Frame,
        context: CheckpointContext,
        lines: LineSender,
        sinks: Vec<FrameSink>,
    ) -> anyhow::Result<Self> {
        let state = State::create(config, dir, first)?;
        let recorder = Self::spawn(config, dir, state, context, lines, sinks)?;
        recorder.send(Record::Frame(Box::new(first.clone())))?;
        Ok(recorder)
    }

    /// Starts the recorder of a resumed run from the recorder state of its checkpoint:
    /// the tables are cut back to their length at the checkpoint and appended to.
    /// Returns it with the run loop's state of the checkpoint (empty for a checkpoint
    /// written without one). `resumed_step`: the checkpoint's step.
    pub fn resume(
        config: &SceneConfig,
        dir: &RunDir,
        state: &[u8],
        resumed_step: u64,
        context: CheckpointContext,
        lines: LineSender,
        sinks: Vec<FrameSink>,
    ) -> anyhow::Result<(Self, Vec<u8>)> {
        let state = State::decode(state, config, dir)?;
        let run_state = state.run_state.clone();
        let recorder = Self::spawn(config, dir, state, context, lines, sinks)?;
        recorder
            .shared
            .update(|k| k.checkpoint_step = Some(resumed_step));
        Ok((recorder, run_state))
    }

    fn spawn(
        config: &SceneConfig,
        dir: &RunDir,
        mut state: State,
        mut context: CheckpointContext,
        lines: LineSender,
        mut sinks: Vec<FrameSink>,
    ) -> anyhow::Result<Self> {
        let m = config.measurements.clone();
        let dir = RunDir {
            path: dir.path.clone(),
        };
        let (sender, receiver): (SyncSender<Record>, Receiver<Record>) =
            std::sync::mpsc::sync_channel(CHANNEL_FRAMES);
        let shared = Arc::new(Shared::default());
        let kept = shared.clone();
        let handle = std::thread::Builder::new().name("recorder".into()).spawn(
            move || -> anyhow::Result<Recording> {
                let mut out = Recording {
                    observations: Vec::new(),
                    frames: 0,
                    measure_seconds: 0.0,
                    write_seconds: 0.0,
                    checkpoints: (0, 0, 0.0),
                    dumps: 0,
                    stops: 0,
                    sinks: Vec::new(),
                };
                let mut handle_all = || -> anyhow::Result<()> {
                    for record in receiver.iter() {
                        handle(
                            record,
                            &mut state,
                            &mut context,
                            &mut out,
                            &mut sinks,
                            &m,
                            &dir,
                            &lines,
                            &kept,
                        )?;
                    }
                    Ok(())
                };
                if let Err(e) = handle_all() {
                    // The run loop reads this and stops stepping; the receiver is dropped
                    // on return, so a send waiting on a full channel returns at once.
                    kept.update(|k| k.failure = Some(format!("{e:#}")));
                    kept.failed.store(true, Ordering::SeqCst);
                    return Err(e);
                }
                let t0 = std::time::Instant::now();
                out.sinks = sinks.into_iter().map(FrameSink::finish).collect();
                out.write_seconds += t0.elapsed().as_secs_f64();
                out.observations = std::mem::take(&mut state.observations);
                out.frames = state.frames;
                out.stops = state.stops;
                Ok(out)
            },
        )?;
        Ok(Recorder {
            sender: Some(sender),
            handle: Some(handle),
            shared,
        })
    }

    /// True once an output failed: the recorder has stopped, and the run must stop
    /// stepping ([`Recorder::kept`] says why and what is on disk).
    pub fn failed(&self) -> bool {
        self.shared.failed.load(Ordering::SeqCst)
    }

    /// What is on disk so far, and the failure if an output failed.
    pub fn kept(&self) -> Kept {
        self.shared
            .kept
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    /// Hands a record to the recorder (waits when it is behind).
    pub fn send(&self, record: Record) -> anyhow::Result<()> {
        match &self.sender {
            Some(s) => s.send(record).map_err(|_| match self.kept().failure {
                Some(f) => anyhow::anyhow!("an output failed: {f}"),
                None => anyhow::anyhow!("the recorder thread stopped"),
            }),
            None => Ok(()),
        }
    }

    /// [`Recorder::finish`], with what was kept (also when an output failed).
    pub fn finish_kept(self) -> (anyhow::Result<Recording>, Kept) {
        let shared = self.shared.clone();
        let result = self.finish();
        let kept = shared
            .kept
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone();
        (result, kept)
    }

    /// Waits for every record to be handled.
    pub fn finish(mut self) -> anyhow::Result<Recording> {
        self.sender = None;
        match self.handle.take() {
            Some(h) => h
                .join()
                .map_err(|_| anyhow::anyhow!("the recorder thread panicked"))?,
            None => anyhow::bail!("the recorder was already finished"),
        }
    }
}

/// Handles one record on the recorder thread; an error names the file that failed.
#[allow(clippy::too_many_arguments)]
fn handle(
    record: Record,
    state: &mut State,
    context: &mut CheckpointContext,
    out: &mut Recording,
    sinks: &mut [FrameSink],
    m: &crate::config::MeasurementsConfig,
    dir: &RunDir,
    lines: &LineSender,
    kept: &Shared,
) -> anyhow::Result<()> {
    match record {
        Record::Frame(frame) => {
            let observation = state.record(&frame, m, lines, out)?;
            kept.update(|k| k.frame_step = Some(frame.step));
            offer(sinks, frame, observation, out);
        }
        Record::Stop(frame) => {
            let observation = state.record_stop(&frame, m, out)?;
            offer(sinks, frame, observation, out);
        }
        Record::Dump(dump) => {
            let t0 = std::time::Instant::now();
            let folder = dir.file("dumps");
            std::fs::create_dir_all(&folder)
                .with_context(|| format!("cannot create {}", folder.display()))?;
            let path = folder.join(dump_file_name(dump.step));
            let file = std::fs::File::create(&path)
                .with_context(|| format!("cannot create {}", path.display()))?;
            let mut w = std::io::BufWriter::new(file);
            // A dump at a frame's step flags that frame's wear particles (the
            // configured rule); any other, the detached clusters.
            let wear = match &state.last_wear {
                Some((step, members)) if *step == dump.step => DumpWear::Frame {
                    rule: m.wear_rule.as_str(),
                    members,
                },
                _ => DumpWear::Connectivity {
                    min_particles: m.min_wear_particles,
                },
            };
            write_xyz(&mut w, &dump, wear)
                .and_then(|_| std::io::Write::flush(&mut w))
                .with_context(|| format!("cannot write {}", path.display()))?;
            out.dumps += 1;
            out.write_seconds += t0.elapsed().as_secs_f64();
        }
        Record::Checkpoint {
            step,
            simulation,
            run,
        } => {
            let t0 = std::time::Instant::now();
            state.run_state = run;
            let c = Checkpoint {
                program_version: env!("CARGO_PKG_VERSION").to_string(),
                config_toml: context.config_toml.clone(),
                kind: context.kind,
                run_steps: context.run_steps,
                frame_steps: context.frame_steps,
                simulation,
                recorder: state.encode(),
            };
            let bytes = write_checkpoint(dir, &c)?;
            kept.update(|k| k.checkpoint_step = Some(step));
            let (n, _, s) = out.checkpoints;
            out.checkpoints = (n + 1, bytes, s + t0.elapsed().as_secs_f64());
        }
        Record::Context(c) => *context = *c,
    }
    Ok(())
}

/// Offers a measured frame to the view sinks (each by its own delivery policy).
fn offer(
    sinks: &mut [FrameSink],
    frame: Box<Frame>,
    observation: Option<crate::measure::Observation>,
    out: &mut Recording,
) {
    if sinks.is_empty() {
        return;
    }
    let t0 = std::time::Instant::now();
    let measured = MeasuredFrame {
        frame: Arc::new(*frame),
        observation: observation.map(Arc::new),
    };
    for sink in sinks {
        sink.offer(&measured);
    }
    out.write_seconds += t0.elapsed().as_secs_f64();
}

/// Writes `summary.json` from the observations; returns the summary.
pub fn write_summary(
    dir: &RunDir,
    config: &SceneConfig,
    observations: &[SummaryPoint],
) -> anyhow::Result<Summary> {
    let summary = Summary::of(
        observations,
        config.material.strength,
        config.measurements.transient_fraction,
    );
    dir.write("summary.json", &serde_json::to_string_pretty(&summary)?)?;
    Ok(summary)
}
