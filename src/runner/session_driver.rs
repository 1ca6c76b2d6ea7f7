//! The thread behind a [`Session`](super::live_session::Session): it builds the scene (packings from the cache),
//! steps it in short batches, applies the control messages between two batches, and
//! opens one run folder per scene built (the first and every reset), with the files of
//! `run` plus `controls.csv`.

use super::checkpoint_file::CHECKPOINT_FILE;
use super::checkpoints::state_record;
use super::recorder::{write_summary, CheckpointContext, Record, Recorder};
use super::run_metadata::run_metadata;
use super::session_types::{SessionOptions, SessionReport, SinkFactory, Status, Waker};
use super::status::{RunStatus, STATUS_FILE};
use super::{in_pool, recorder_lines, LineKind, LineReceiver, LiveRun, PackingCache};
use crate::config::SceneConfig;
use crate::control::{scene_file_text, Control, Event};
use crate::output::{RunDir, SeriesWriter};
use crate::scene::{build_scene, PackingProgress, SceneKind};
use anyhow::Context;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Longest batch of steps between two looks at the control channel [s]: a request
/// waits at most this long (plus one step) before it is applied.
const BATCH_SECONDS: f64 = 0.05;

/// How often the status is refreshed and the panel woken while stepping [s]. A redraw
/// with software OpenGL costs about 50 ms of CPU (measured: 46 ms in llvmpipe, 5 ms in
/// the panel's code, 1440×900), so waking it 4 times a second took up to a fifth of a
/// 2-core machine from the simulation; once a second takes about 2.5%.
const STATUS_SECONDS: f64 = 1.0;

/// How long a paused session waits for a request before refreshing its status [s].
const PAUSED_POLL_SECONDS: f64 = 0.25;

/// Columns of `controls.csv`.
const CONTROL_COLUMNS: [&str; 6] = ["step", "time", "distance", "key", "old", "new"];

/// One scene with its outputs.
struct Segment {
    dir: RunDir,
    recorder: Recorder,
    controls_csv: SeriesWriter,
    recorded_changes: usize,
    started: Instant,
    first_step: u64,
    /// The session's stepping seconds when the segment started [s].
    stepping_at_start: f64,
    /// What its recorder says (regime changes, lost particles), for the panel's log.
    lines: LineReceiver,
}

/// The session thread's state.
pub(super) struct Driver {
    live: LiveRun,
    segment: Option<Segment>,
    options: SessionOptions,
    sinks: SinkFactory,
    events: Sender<Event>,
    status: Arc<Mutex<Status>>,
    wake: Waker,
    cache: PackingCache,
    report: SessionReport,
    /// Steps per advance of the run loop, from the pace of the last one.
    chunk: u64,
}

impl Driver {
    pub(super) fn new(
        options: SessionOptions,
        sinks: SinkFactory,
        events: Sender<Event>,
        status: Arc<Mutex<Status>>,
        wake: Waker,
    ) -> anyhow::Result<Self> {
        let mut cache = PackingCache::default_location();
        let config = options.config.clone();
        let scene = build_with_progress(&config, &mut cache, &events, &status, &wake)?;
        let live = LiveRun::new(config, scene, options.paused);
        let mut d = Driver {
            live,
            segment: None,
            options,
            sinks,
            events,
            status,
            wake,
            cache,
            report: SessionReport::default(),
            chunk: 1,
        };
        d.say(Vec::new());
        let out = d.options.out.clone();
        d.begin_segment(out)?;
        d.publish(0.0);
        Ok(d)
    }

    fn emit(&self, e: Event) {
        let _ = self.events.send(e);
    }

    /// The recorder's lines and the packing cache's warnings, to the panel's log.
    fn say(&mut self, lines: Vec<(LineKind, String)>) {
        for (_, line) in lines {
            self.emit(Event::Said(line));
        }
        for w in std::mem::take(&mut self.cache.warnings) {
            self.emit(Event::Said(w));
        }
    }

    /// Creates the run folder and recorder of the current scene and records its first
    /// frame.
    fn begin_segment(&mut self, out: Option<PathBuf>) -> anyhow::Result<()> {
        let config = self.live.config().clone();
        let dir = RunDir::create(out.as_deref(), &config.name)
            .with_context(|| format!("cannot create the run folder for `{}`", config.name))?;
        dir.write("config.toml", &config.to_toml())?;
        let scene = self.live.scene();
        let mut meta = run_metadata(
            &self.options.command_line,
            &self.options.source,
            &config,
            scene,
            rayon::current_num_threads(),
        );
        meta.insert("panel".into(), true.into());
        dir.write("run.json", &serde_json::to_string_pretty(&meta)?)?;
        // A folder reused for a new scene: an old checkpoint must not be resumed by mistake.
        let _ = std::fs::remove_file(dir.file(CHECKPOINT_FILE));
        let controls_csv = SeriesWriter::create(&dir.file("controls.csv"), &CONTROL_COLUMNS)?;
        let first = self.live.capture();
        let sinks = (self.sinks)(&config, &dir, &first)?;
        let context = self.checkpoint_context();
        let (sender, lines) = recorder_lines();
        let recorder = Recorder::start(&config, &dir, &first, context, sender, sinks)?;
        self.report.run_dirs.push(dir.path.clone());
        self.segment = Some(Segment {
            dir,
            recorder,
            controls_csv,
            recorded_changes: 0,
            started: Instant::now(),
            first_step: self.live.simulation().step,
            stepping_at_start: self.report.stepping_seconds,
            lines,
        });
        Ok(())
    }

    /// Finishes the current scene's outputs: the recorder, `summary.json`, `status.json`.
    fn end_segment(&mut self, status: &str) -> anyhow::Result<()> {
        let Some(seg) = self.segment.take() else {
            return Ok(());
        };
        let recording = seg.recorder.finish()?;
        self.say(seg.lines.take());
        let config = self.live.config();
        if !recording.observations.is_empty() {
            write_summary(&seg.dir, config, &recording.observations)?;
        }
        self.report.frames += recording.frames;
        let sim = self.live.simulation();
        // Time spent stepping (pauses left out), as `run` reports it.
        let stepping = self.report.stepping_seconds - seg.stepping_at_start;
        let steps = sim.step - seg.first_step;
        let rate = super::particle_steps_per_second(sim.len(), steps, stepping);
        let mut outcome = RunStatus::new(status, sim.step);
        outcome.steps = Some(steps);
        outcome.frames = Some(recording.frames);
        outcome.changes = Some(self.live.changes().len());
        outcome.time = Some(sim.time);
        outcome.wall_seconds = Some(seg.started.elapsed().as_secs_f64());
        outcome.stepping_seconds = Some(stepping);
        outcome.particle_steps_per_second = Some(rate);
        outcome.measurement_seconds = Some(recording.measure_seconds);
        outcome.write_seconds = Some(recording.write_seconds);
        outcome.set_views(&recording.sinks);
        seg.dir.write(STATUS_FILE, &outcome.to_json())?;
        Ok(())
    }

    /// What a checkpoint of the current state records besides the state: the parameters
    /// in force, so that `run --resume` continues with them.
    fn checkpoint_context(&self) -> CheckpointContext {
        let scene = self.live.scene();
        CheckpointContext {
            config_toml: self.live.config().to_toml(),
            kind: scene.kind,
            run_steps: self.live.end_step().max(scene.sim.step + 1),
            frame_steps: scene.frame_steps,
        }
    }

    /// Writes a checkpoint with main's checkpoint writer (through the recorder, after
    /// every frame sent before it): the state, the recorder's windows and file lengths,
    /// and the parameters in force, which `config.toml` is rewritten to hold (a resume
    /// checks that they agree).
    fn save_checkpoint(&mut self) -> anyhow::Result<()> {
        let context = self.checkpoint_context();
        let Some(seg) = self.segment.as_ref() else {
            return Ok(());
        };
        seg.dir.write("config.toml", &context.config_toml)?;
        seg.recorder.send(Record::Context(Box::new(context)))?;
        seg.recorder
            .send(state_record(self.live.simulation(), self.live.window()))?;
        self.emit(Event::CheckpointSaved {
            path: seg.dir.file(CHECKPOINT_FILE),
            step: self.live.simulation().step,
        });
        Ok(())
    }

    fn publish(&self, steps_per_second: f64) {
        let sim = self.live.simulation();
        let distance = match self.live.scene().kind {
            SceneKind::Sliding { .. } => {
                sim.bodies.get(crate::scene::TOP).map(|b| b.displacement.x)
            }
            _ => None,
        };
        if let Ok(mut s) = self.status.lock() {
            s.activity = match (self.live.blown(), self.live.mode()) {
                (Some(_), _) => "blew up (reset to go on)".into(),
                (None, m) => m.as_str().into(),
            };
            s.mode = self.live.mode();
            s.step = sim.step;
            s.time = sim.time;
            s.distance = distance;
            s.steps_per_second = steps_per_second;
            s.end_step = self.live.end_step();
            s.particles = sim.len();
            s.run_dir = self.segment.as_ref().map(|g| g.dir.path.clone());
            s.parameters = Some(self.live.parameters());
        }
        (self.wake)();
    }

    /// Writes the changes accepted since the last call to `controls.csv`.
    fn log_changes(&mut self) -> anyhow::Result<()> {
        let Some(seg) = self.segment.as_mut() else {
            return Ok(());
        };
        for c in &self.live.changes()[seg.recorded_changes..] {
            seg.controls_csv.write(&[
                c.step.to_string(),
                format!("{:.9e}", c.time),
                c.distance.map(|d| format!("{d:.9e}")).unwrap_or_default(),
                c.key.to_string(),
                csv_field(&c.old),
                csv_field(&c.new),
            ])?;
        }
        seg.recorded_changes = self.live.changes().len();
        Ok(())
    }

    /// Handles one request. Returns false to end the session.
    fn handle(&mut self, control: Control) -> anyhow::Result<bool> {
        match control {
            Control::Quit => return Ok(false),
            Control::Reset => self.reset()?,
            Control::SaveCheckpoint => self.save_checkpoint()?,
            Control::ExportScene(path) => {
                let origin = match &self.segment {
                    Some(s) => format!(
                        "run {} at step {}",
                        s.dir.path.display(),
                        self.live.simulation().step
                    ),
                    None => format!("step {}", self.live.simulation().step),
                };
                let text = scene_file_text(self.live.config(), &origin, self.live.changes());
                match std::fs::write(&path, text) {
                    Ok(()) => self.emit(Event::Exported { path }),
                    Err(e) => self.emit(Event::Failed(format!(
                        "cannot write {}: {e}",
                        path.display()
                    ))),
                }
            }
            other => {
                if let Some(e) = self.live.handle(&other) {
                    self.emit(e);
                }
                self.log_changes()?;
            }
        }
        Ok(true)
    }

    /// Builds the scene anew from the parameters in force, in a new run folder.
    fn reset(&mut self) -> anyhow::Result<()> {
        self.end_segment("reset")?;
        self.emit(Event::Resetting);
        if let Ok(mut s) = self.status.lock() {
            s.activity = "building the scene".into();
        }
        (self.wake)();
        let config = self.live.config().clone();
        let scene = build_with_progress(
            &config,
            &mut self.cache,
            &self.events,
            &self.status,
            &self.wake,
        )?;
        self.live.restart(scene);
        let k = self.report.run_dirs.len();
        let out = self.options.out.as_ref().map(|o| {
            let mut name = o.as_os_str().to_owned();
            name.push(format!("-reset{k}"));
            PathBuf::from(name)
        });
        self.begin_segment(out)?;
        let run_dir = self
            .segment
            .as_ref()
            .map(|s| s.dir.path.clone())
            .unwrap_or_default();
        self.emit(Event::ResetDone {
            run_dir,
            parameters: self.live.parameters(),
        });
        self.publish(0.0);
        Ok(())
    }

    /// The session loop: requests at step boundaries, batches of steps in the pool,
    /// until the session ends; `interrupted` (set by [`Session::note_interrupt`]) names
    /// the end in the last scene's status.
    pub(super) fn run(
        &mut self,
        controls: Receiver<Control>,
        interrupted: &AtomicBool,
    ) -> anyhow::Result<SessionReport> {
        let mut since_status = Instant::now();
        let mut steps_since_status = 0u64;
        let mut open = true;
        'session: while open {
            // Requests: all pending ones; wait for one while not stepping.
            let mut handled = false;
            loop {
                let next = if self.live.wants_step() {
                    match controls.try_recv() {
                        Ok(c) => Some(c),
                        Err(TryRecvError::Empty) => None,
                        Err(TryRecvError::Disconnected) => break 'session,
                    }
                } else {
                    match controls.recv_timeout(Duration::from_secs_f64(PAUSED_POLL_SECONDS)) {
                        Ok(c) => Some(c),
                        Err(RecvTimeoutError::Timeout) => None,
                        Err(RecvTimeoutError::Disconnected) => break 'session,
                    }
                };
                match next {
                    Some(c) => {
                        handled = true;
                        if !self.handle(c)? {
                            break 'session;
                        }
                    }
                    None => break,
                }
            }
            if !self.live.wants_step() {
                // Paused: the panel is woken only when something changed.
                if handled {
                    self.publish(0.0);
                }
                since_status = Instant::now();
                steps_since_status = 0;
                continue;
            }
            let batch = self.step_batch()?;
            steps_since_status += batch.steps;
            self.report.steps += batch.steps;
            self.report.stepping_seconds += batch.seconds;
            for e in batch.events {
                let finished = matches!(e, Event::Finished { .. });
                self.emit(e);
                if finished && self.options.exit_at_end {
                    open = false;
                }
            }
            let said = self.segment.as_ref().map(|g| g.lines.take());
            self.say(said.unwrap_or_default());
            let elapsed = since_status.elapsed().as_secs_f64();
            if elapsed >= STATUS_SECONDS || !self.live.wants_step() {
                self.publish(steps_since_status as f64 / elapsed.max(1e-9));
                since_status = Instant::now();
                steps_since_status = 0;
            }
        }
        let status = if interrupted.load(Ordering::SeqCst) {
            "interrupted"
        } else {
            "ended in the panel"
        };
        self.end_segment(status)?;
        self.report.particle_steps_per_second = super::particle_steps_per_second(
            self.live.simulation().len(),
            self.report.steps,
            self.report.stepping_seconds,
        );
        self.publish(0.0);
        Ok(self.report.clone())
    }

    /// Steps for up to [`BATCH_SECONDS`] inside the thread pool, in advances of the run
    /// loop sized from the last one's pace, sending the frames they give.
    fn step_batch(&mut self) -> anyhow::Result<Batch> {
        let Some(seg) = self.segment.as_ref() else {
            anyhow::bail!("no scene to step");
        };
        let live = &mut self.live;
        let recorder = &seg.recorder;
        let chunk = &mut self.chunk;
        in_pool(move || -> anyhow::Result<Batch> {
            let t0 = Instant::now();
            let mut batch = Batch::default();
            while live.wants_step() && t0.elapsed().as_secs_f64() < BATCH_SECONDS {
                let t = Instant::now();
                let a = live.advance(*chunk);
                let seconds = t.elapsed().as_secs_f64();
                batch.steps += a.stepped;
                for f in a.frames {
                    recorder.send(Record::Frame(Box::new(f)))?;
                }
                if let Some(f) = a.stop_frame {
                    recorder.send(Record::Stop(Box::new(f)))?;
                }
                batch.events.extend(a.event);
                if let Some(e) = a.blew_up {
                    // The state before the failed step is gone; keep what was
                    // recorded and say so.
                    batch.events.push(Event::BlewUp(e.to_string()));
                    break;
                }
                // About a quarter of a batch per advance, so a request waits little.
                if a.stepped > 0 {
                    let per_step = seconds / a.stepped as f64;
                    *chunk = ((0.25 * BATCH_SECONDS / per_step.max(1e-9)) as u64).clamp(1, 1 << 20);
                }
            }
            batch.seconds = t0.elapsed().as_secs_f64();
            Ok(batch)
        })
    }
}

/// Steps done in one batch and what happened.
#[derive(Default)]
struct Batch {
    steps: u64,
    seconds: f64,
    events: Vec<Event>,
}

/// Builds a scene, reporting packing progress as events and in the status.
fn build_with_progress(
    config: &SceneConfig,
    cache: &mut PackingCache,
    events: &Sender<Event>,
    status: &Arc<Mutex<Status>>,
    wake: &Waker,
) -> anyhow::Result<crate::scene::Scene> {
    let mut last = Instant::now();
    let mut on_packing = |p: PackingProgress| {
        if last.elapsed().as_secs_f64() < STATUS_SECONDS {
            return;
        }
        last = Instant::now();
        let text = p.line();
        if let Ok(mut s) = status.lock() {
            s.activity = text.clone();
        }
        let _ = events.send(Event::Progress(text));
        wake();
    };
    if let Ok(mut s) = status.lock() {
        s.activity = "building the scene".into();
    }
    wake();
    let scene = in_pool(|| build_scene(config, cache, &mut on_packing))?;
    Ok(scene)
}

/// A CSV field: quoted when it holds a comma or a quote.
fn csv_field(s: &str) -> String {
    if s.contains(',') || s.contains('"') {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}
