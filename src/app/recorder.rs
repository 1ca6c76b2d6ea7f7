//! The recorder: a thread that receives frames from the simulation, measures them and
//! writes `series.csv`, `profiles.csv`, `events.csv`, `wear_particles.csv` and the
//! particle dumps as the run goes, writes checkpoints, and hands each frame with its
//! observation to the view sinks (live viewer, `.rrd` file).
//!
//! A checkpoint request travels through the same channel as the frames, so when the
//! recorder handles it, every earlier frame is written and measured: the checkpoint
//! holds the simulation state of that step with the analyzer windows and the output
//! file lengths that belong to it.

use super::checkpoint_file::write_checkpoint;
use crate::checkpoint::{Checkpoint, DecodeError, Reader, Writer};
use crate::config::SceneConfig;
use crate::frame::{Frame, ParticleDump};
use crate::measure::{
    Analyzer, AnalyzerSettings, Observation, RawMeasurement, Summary, SummaryPoint,
};
use crate::output::{
    dump_file_name, profile_rows, series_columns, series_row, write_xyz, FrameSink, MeasuredFrame,
    RunDir, SeriesWriter, SinkReport, PROFILE_COLUMNS,
};
use crate::scene::SceneKind;
use anyhow::Context;
use indicatif::ProgressBar;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, SyncSender};
use std::sync::Arc;
use std::thread::JoinHandle;

/// Messages in flight between the simulation and the recorder. Files never drop
/// frames: when the recorder falls behind, the simulation waits.
const CHANNEL_FRAMES: usize = 8;

const WEAR_COLUMNS: [&str; 5] = [
    "step",
    "distance",
    "rank",
    "particles",
    "equivalent_diameter",
];
const EVENT_COLUMNS: [&str; 6] = ["step", "time", "distance", "event", "from", "to"];

/// What the recorder is sent.
pub enum Record {
    /// A frame: a row of every table.
    Frame(Box<Frame>),
    /// A particle dump.
    Dump(Box<ParticleDump>),
    /// Write a checkpoint with this simulation state (from `Simulation::encode_state`).
    Checkpoint(Vec<u8>),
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

/// What the recorder hands back at the end.
pub struct Recording {
    /// The summary's scalars of every frame since the run's start (sliding scenes).
    pub observations: Vec<SummaryPoint>,
    /// Frames written since the run's start.
    pub frames: u64,
    /// Wall time spent measuring (raw measurement and analysis) [s].
    pub measure_seconds: f64,
    /// Wall time spent writing files and handing frames to the view sinks [s].
    pub write_seconds: f64,
    /// Checkpoints written by this process, the size of the last [bytes] and the total
    /// time spent encoding and writing them [s].
    pub checkpoints: (u64, u64, f64),
    /// Particle dumps written by this process.
    pub dumps: u64,
    /// What each view sink did (frames written, dropped).
    pub sinks: Vec<SinkReport>,
}

/// The recorder's own state, all of it in the checkpoint.
struct State {
    series: SeriesWriter,
    profiles: Option<SeriesWriter>,
    wear: Option<SeriesWriter>,
    events: Option<SeriesWriter>,
    analyzer: Option<Analyzer>,
    observations: Vec<SummaryPoint>,
    frames: u64,
}

fn put_writer(w: &mut Writer, s: Option<&SeriesWriter>) {
    w.bool(s.is_some());
    if let Some(s) = s {
        w.usize(s.columns());
        w.u64(s.len());
    }
}

fn get_writer(r: &mut Reader, path: PathBuf) -> anyhow::Result<Option<SeriesWriter>> {
    if !r.bool("output file flag")? {
        return Ok(None);
    }
    let columns = r.usize("output columns")?;
    let len = r.u64("output length")?;
    let w = SeriesWriter::resume(&path, columns, len)
        .with_context(|| format!("cannot resume {}", path.display()))?;
    Ok(Some(w))
}

impl State {
    fn encode(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.u64(self.frames);
        w.seq(&self.observations, |w, o| o.encode(w));
        put_writer(&mut w, Some(&self.series));
        put_writer(&mut w, self.profiles.as_ref());
        put_writer(&mut w, self.wear.as_ref());
        put_writer(&mut w, self.events.as_ref());
        w.bool(self.analyzer.is_some());
        if let Some(a) = &self.analyzer {
            a.encode_state(&mut w);
        }
        w.bytes
    }

    fn decode(bytes: &[u8], config: &SceneConfig, dir: &RunDir) -> anyhow::Result<State> {
        let mut r = Reader::new(bytes);
        let frames = r.u64("frames")?;
        let observations = r.seq("observations", 8, SummaryPoint::decode)?;
        let series =
            get_writer(&mut r, dir.file("series.csv"))?.ok_or_else(|| DecodeError::Invalid {
                what: "recorder state",
                detail: "no series.csv".into(),
            })?;
        let profiles = get_writer(&mut r, dir.file("profiles.csv"))?;
        let wear = get_writer(&mut r, dir.file("wear_particles.csv"))?;
        let events = get_writer(&mut r, dir.file("events.csv"))?;
        let analyzer = if r.bool("analyzer flag")? {
            let mut a = Analyzer::new(AnalyzerSettings::from(&config.measurements));
            a.decode_state(&mut r)?;
            Some(a)
        } else {
            None
        };
        r.finish("recorder state")?;
        Ok(State {
            series,
            profiles,
            wear,
            events,
            analyzer,
            observations,
            frames,
        })
    }
}

/// A running recorder.
pub struct Recorder {
    sender: Option<SyncSender<Record>>,
    handle: Option<JoinHandle<anyhow::Result<Recording>>>,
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
        bar: ProgressBar,
        sinks: Vec<FrameSink>,
    ) -> anyhow::Result<Self> {
        let measured =
            first.sliding.is_some() && first.particles.is_some() && first.pairs.is_some();
        let table = |name: &str, columns: &[&str]| -> anyhow::Result<SeriesWriter> {
            let path = dir.file(name);
            SeriesWriter::create(&path, columns)
                .with_context(|| format!("cannot create {}", path.display()))
        };
        let state = State {
            series: table("series.csv", &series_columns(first, measured))?,
            profiles: (measured && config.measurements.profiles)
                .then(|| table("profiles.csv", &PROFILE_COLUMNS))
                .transpose()?,
            wear: measured
                .then(|| table("wear_particles.csv", &WEAR_COLUMNS))
                .transpose()?,
            events: measured
                .then(|| table("events.csv", &EVENT_COLUMNS))
                .transpose()?,
            analyzer: measured.then(|| Analyzer::new(AnalyzerSettings::from(&config.measurements))),
            observations: Vec::new(),
            frames: 0,
        };
        let recorder = Self::spawn(config, dir, state, context, bar, sinks)?;
        recorder.send(Record::Frame(Box::new(first.clone())))?;
        Ok(recorder)
    }

    /// Starts the recorder of a resumed run from the recorder state of its checkpoint:
    /// the tables are cut back to their length at the checkpoint and appended to.
    pub fn resume(
        config: &SceneConfig,
        dir: &RunDir,
        state: &[u8],
        context: CheckpointContext,
        bar: ProgressBar,
        sinks: Vec<FrameSink>,
    ) -> anyhow::Result<Self> {
        let state = State::decode(state, config, dir)?;
        Self::spawn(config, dir, state, context, bar, sinks)
    }

    fn spawn(
        config: &SceneConfig,
        dir: &RunDir,
        mut state: State,
        mut context: CheckpointContext,
        bar: ProgressBar,
        mut sinks: Vec<FrameSink>,
    ) -> anyhow::Result<Self> {
        let m = config.measurements.clone();
        let dir = RunDir {
            path: dir.path.clone(),
        };
        let (sender, receiver): (SyncSender<Record>, Receiver<Record>) =
            std::sync::mpsc::sync_channel(CHANNEL_FRAMES);
        let handle = std::thread::Builder::new().name("recorder".into()).spawn(
            move || -> anyhow::Result<Recording> {
                let mut out = Recording {
                    observations: Vec::new(),
                    frames: 0,
                    measure_seconds: 0.0,
                    write_seconds: 0.0,
                    checkpoints: (0, 0, 0.0),
                    dumps: 0,
                    sinks: Vec::new(),
                };
                for record in receiver {
                    match record {
                        Record::Frame(frame) => {
                            let observation = state.record(&frame, &m, &bar, &mut out)?;
                            if !sinks.is_empty() {
                                let t0 = std::time::Instant::now();
                                let measured = MeasuredFrame {
                                    frame: Arc::new(*frame),
                                    observation: observation.map(Arc::new),
                                };
                                for sink in &mut sinks {
                                    sink.offer(&measured);
                                }
                                out.write_seconds += t0.elapsed().as_secs_f64();
                            }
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
                            write_xyz(&mut w, &dump, m.min_wear_particles)
                                .and_then(|_| std::io::Write::flush(&mut w))
                                .with_context(|| format!("cannot write {}", path.display()))?;
                            out.dumps += 1;
                            out.write_seconds += t0.elapsed().as_secs_f64();
                        }
                        Record::Checkpoint(simulation) => {
                            let t0 = std::time::Instant::now();
                            let c = Checkpoint {
                                program_version: env!("CARGO_PKG_VERSION").to_string(),
                                config_toml: context.config_toml.clone(),
                                kind: context.kind,
                                run_steps: context.run_steps,
                                frame_steps: context.frame_steps,
                                simulation,
                                recorder: state.encode(),
                            };
                            let bytes = write_checkpoint(&dir, &c)?;
                            let (n, _, s) = out.checkpoints;
                            out.checkpoints = (n + 1, bytes, s + t0.elapsed().as_secs_f64());
                        }
                        Record::Context(c) => context = *c,
                    }
                }
                let t0 = std::time::Instant::now();
                out.sinks = sinks.into_iter().map(FrameSink::finish).collect();
                out.write_seconds += t0.elapsed().as_secs_f64();
                out.observations = std::mem::take(&mut state.observations);
                out.frames = state.frames;
                Ok(out)
            },
        )?;
        Ok(Recorder {
            sender: Some(sender),
            handle: Some(handle),
        })
    }

    /// Hands a record to the recorder (waits when it is behind).
    pub fn send(&self, record: Record) -> anyhow::Result<()> {
        match &self.sender {
            Some(s) => s
                .send(record)
                .map_err(|_| anyhow::anyhow!("the recorder thread stopped")),
            None => Ok(()),
        }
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

impl State {
    /// Measures one frame and writes its rows; returns the observation (sliding scenes).
    fn record(
        &mut self,
        frame: &Frame,
        m: &crate::config::MeasurementsConfig,
        bar: &ProgressBar,
        out: &mut Recording,
    ) -> anyhow::Result<Option<Observation>> {
        let t0 = std::time::Instant::now();
        let observation = self.analyzer.as_mut().and_then(|a| {
            RawMeasurement::from_frame(frame, m.bins, m.min_wear_particles).map(|raw| a.push(raw))
        });
        let t1 = std::time::Instant::now();
        out.measure_seconds += (t1 - t0).as_secs_f64();
        self.series
            .write(&series_row(frame, observation.as_ref()))?;
        for l in &frame.newly_lost {
            let distance = frame.sliding.map_or(0.0, |s| s.distance);
            if let Some(e) = self.events.as_mut() {
                e.write(&[
                    l.step.to_string(),
                    format!("{:.9e}", l.time),
                    format!("{distance:.9e}"),
                    "lost particle".into(),
                    format!("id {}", l.id),
                    format!(
                        "frozen at y = {:.6e} L; v = ({:.3e} {:.3e} {:.3e})",
                        l.position.y, l.velocity.x, l.velocity.y, l.velocity.z
                    ),
                ])?;
            }
            let warning = format!(
                "warning: particle {} left the system through a rigid layer at step {} (y = {:.4} L, v_y = {:.3e} √(E/ρ)); frozen there and counted in `lost_particles`",
                l.id, l.step, l.position.y, l.velocity.y
            );
            // A warning is printed even without a progress bar (-q, or no terminal).
            if bar.is_hidden() {
                eprintln!("{warning}");
            } else {
                bar.println(warning);
            }
        }
        if let Some(o) = &observation {
            if let Some(w) = self.wear.as_mut() {
                let rows: Vec<Vec<String>> = o
                    .raw
                    .wear_particle_sizes
                    .iter()
                    .enumerate()
                    .map(|(k, (n, d))| {
                        vec![
                            o.raw.step.to_string(),
                            format!("{:.9e}", o.raw.distance),
                            k.to_string(),
                            n.to_string(),
                            format!("{d:.6e}"),
                        ]
                    })
                    .collect();
                w.write_many(&rows)?;
            }
            if let Some(p) = self.profiles.as_mut() {
                p.write_many(&profile_rows(o))?;
            }
            if let (Some((from, to)), Some(e)) = (o.regime_change, self.events.as_mut()) {
                e.write(&[
                    o.raw.step.to_string(),
                    format!("{:.9e}", o.raw.time),
                    format!("{:.9e}", o.raw.distance),
                    "regime".into(),
                    from.as_str().into(),
                    to.as_str().into(),
                ])?;
                bar.println(format!(
                    "regime: {} → {} at step {} (distance {:.3} L)",
                    from.as_str(),
                    to.as_str(),
                    o.raw.step,
                    o.raw.distance
                ));
            }
            self.observations.push(SummaryPoint::from(o));
        }
        out.write_seconds += t1.elapsed().as_secs_f64();
        self.frames += 1;
        Ok(observation)
    }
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
