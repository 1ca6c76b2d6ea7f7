//! `thirdbody run`: build the scene (or restore it from a checkpoint), step it, write
//! frames, dumps and checkpoints as the run goes.

use super::check::human_duration;
use super::cli::RunArgs;
use super::recorder::{write_summary, CheckpointContext, Kept, Record, Recorder};
use super::resume::prepare_resume;
use super::schedule::Every;
use super::set_threads;
use crate::config::SceneConfig;
use crate::frame::{Frame, FrameContent, ParticleDump};
use crate::output::{timestamp, RunDir};
use crate::scene::{dump_steps, SceneKind};
use crate::sim::Simulation;
use crate::window_capture::{window_steps, WindowCapture};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutcome {
    /// The run folder.
    pub dir: PathBuf,
    /// "completed", "interrupted" or "blew-up".
    pub status: String,
    /// Steps done by this invocation.
    pub steps: u64,
}

/// A run ready to step: built from a scene, or restored from a checkpoint.
pub(super) struct Prepared {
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

pub(crate) fn interrupt_flag() -> Arc<AtomicBool> {
    static FLAG: std::sync::OnceLock<Arc<AtomicBool>> = std::sync::OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let f = flag.clone();
        // SIGINT and SIGTERM: finish the current step, write a checkpoint (no row:
        // the frames of a resumed run are those of an uninterrupted one), flush, exit.
        let _ = ctrlc::set_handler(move || f.store(true, Ordering::SeqCst));
        flag
    })
    .clone()
}

/// Runs a scene as the command line asks, or resumes one (`--resume`). A blow-up ends
/// the run with an error after the rows already written are flushed and `status.json`
/// records what happened.
pub fn run(args: &RunArgs, command_line: &str) -> anyhow::Result<RunOutcome> {
    let threads = set_threads(args.scene.threads)?;
    if let Some(path) = &args.video {
        // Refuse an unsupported file type before the scene is built.
        crate::output::video::VideoTarget::from_path(path)?;
    }
    let prepared = match &args.resume {
        Some(dir) => match prepare_resume(args, dir, command_line, threads)? {
            Some(p) => p,
            None => {
                return Ok(RunOutcome {
                    dir: dir.clone(),
                    status: "completed".into(),
                    steps: 0,
                })
            }
        },
        None => super::run_new::prepare_new(args, command_line, threads)?,
    };
    drive(prepared, args)
}

/// Steps a prepared run to its end (or an interruption), with frames every
/// `frame_steps`, dumps and checkpoints. Frame, dump and checkpoint steps are counted
/// from step 0, so a resumed run writes them where an uninterrupted one would. A last
/// step off the frame grid gets a stop row ([`crate::output::series`]), which changes
/// no measurement of the frames after it when the run is extended; an interruption
/// (SIGINT, SIGTERM) writes a checkpoint and no row. An output that fails stops the
/// simulation within 64 steps, and the error names the file, the OS error, the step
/// reached and what is on disk.
fn drive(p: Prepared, args: &RunArgs) -> anyhow::Result<RunOutcome> {
    let quiet = args.quiet;
    #[cfg(feature = "rerun")]
    let viewer = &args.viewer;
    let Prepared {
        config,
        mut sim,
        kind,
        run_steps,
        frame_steps,
        dir,
        recorder_state,
        checkpoint_every,
    } = p;
    let say = |s: String| {
        if !quiet {
            eprintln!("{s}");
        }
    };
    let velocity = match kind {
        SceneKind::Sliding { velocity, .. } => Some(velocity),
        _ => None,
    };
    let dt = sim.settings.dt;
    let checkpoint_steps = match &checkpoint_every {
        Some(e) => e.steps(dt, velocity)?,
        None => None,
    };
    let checkpoint_wall = match checkpoint_every {
        Some(Every::Wall(d)) => Some(d),
        _ => None,
    };
    let dumps = dump_steps(&config, dt);
    let interrupted = interrupt_flag();
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(run_steps)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} steps · {per_sec} · ETA {eta} {msg}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_position(sim.step);
    bar.reset_eta();
    // Sliding scenes are measured: frames carry particles and interacting pairs.
    let sliding = matches!(kind, SceneKind::Sliding { .. });
    let content = FrameContent {
        particles: sliding,
        pairs: sliding,
    };
    let context = CheckpointContext {
        config_toml: config.to_toml(),
        kind,
        run_steps,
        frame_steps,
    };
    let resumed_from = recorder_state.as_ref().map(|_| sim.step);
    #[cfg(feature = "rerun")]
    let mut sinks =
        super::viewer::start_sinks(viewer, &config, &dir, crate::frame::cell(&sim, &kind), &say)?;
    #[cfg(not(feature = "rerun"))]
    let mut sinks = Vec::new();
    let video = super::video::start_video_sink(args.video.as_deref(), &config, &say)?;
    let video_stats = video.map(|v| {
        sinks.push(v.sink);
        v.stats
    });
    // The wear window of each frame starts this many steps before it (sliding scenes).
    let steps = window_steps(&config, &kind, dt, frame_steps);
    let (recorder, mut window) = match &recorder_state {
        None => {
            let first = Frame::capture(&mut sim, &kind, content);
            let r = Recorder::start(&config, &dir, &first, context, bar.clone(), sinks)?;
            if dumps.is_some() {
                r.send(Record::Dump(Box::new(ParticleDump::capture(&sim, &kind))))?;
            }
            (r, WindowCapture::new(steps))
        }
        Some(state) => {
            // A damaged state is refused naming the checkpoint it came from.
            let ck = dir.file(super::checkpoint_file::CHECKPOINT_FILE);
            let refused = || format!("{}: refused", ck.display());
            let (r, run_state) =
                Recorder::resume(&config, &dir, state, sim.step, context, bar.clone(), sinks)
                    .with_context(refused)?;
            let window = if run_state.is_empty() {
                WindowCapture::new(steps)
            } else {
                let mut reader = crate::codec::Reader::new(&run_state);
                let w = WindowCapture::decode_state(&mut reader, steps).with_context(refused)?;
                reader.finish("run state").with_context(refused)?;
                w
            };
            (r, window)
        }
    };
    drop(recorder_state);
    // Frames at the multiples of the interval; the wear window is always that of the
    // next regular frame, so a stop between two frames (the end of `--steps` off the
    // frame grid) leaves the capture an uninterrupted run would hold.
    let next_frame = |s: u64| (s / frame_steps + 1) * frame_steps;
    let mut capture_at = window.prepare(&sim, next_frame(sim.step));
    let t0 = Instant::now();
    let start_step = sim.step;
    let mut last_checkpoint = Instant::now();
    let mut status = "completed".to_string();
    let mut failure = None;
    let mut capture_seconds = 0.0;
    // Set once a record could not be handed over: an output failed, the recorder
    // stopped, and the simulation must not go on.
    let output_failed = std::cell::Cell::new(false);
    let send = |record: Record| {
        if !output_failed.get() && recorder.send(record).is_err() {
            output_failed.set(true);
        }
        !output_failed.get()
    };
    while sim.step < run_steps {
        if interrupted.load(Ordering::SeqCst) {
            status = "interrupted".into();
            break;
        }
        if recorder.failed() {
            output_failed.set(true);
            break;
        }
        // Up to the next step at which anything below is due (a frame, a dump, a
        // checkpoint, the progress bar and the wall-clock checkpoint test every 64
        // steps, the end), in one `run`, which spares a pass per step.
        let next_due = |every: u64| (sim.step / every + 1) * every;
        let mut until = next_due(64).min(next_due(frame_steps)).min(run_steps);
        for every in [dumps, checkpoint_steps].into_iter().flatten() {
            until = until.min(next_due(every));
        }
        if let Some(c) = capture_at {
            until = until.min(c);
        }
        if let Err(e) = sim.run(until - sim.step) {
            status = "blew-up".into();
            failure = Some(e);
            break;
        }
        let s = sim.step;
        let regular = s % frame_steps == 0;
        if regular || s == run_steps {
            let tc = Instant::now();
            let mut frame = if regular {
                Frame::capture(&mut sim, &kind, content)
            } else {
                Frame::capture_stop(&sim, &kind, content)
            };
            window.attach(&mut frame, &sim);
            capture_seconds += tc.elapsed().as_secs_f64();
            if let Some(f) = &frame.sliding {
                bar.set_message(format!("d = {:.3} L, p_T = {:.2e}", f.distance, f.p_t_top));
            }
            let record = if regular {
                Record::Frame(Box::new(frame))
            } else {
                Record::Stop(Box::new(frame))
            };
            if !send(record) {
                break;
            }
        }
        // After the frame, before a checkpoint of this step: a capture taken here is
        // in the checkpoint.
        capture_at = window.prepare(&sim, next_frame(s));
        if dumps.is_some_and(|d| s % d == 0)
            && !send(Record::Dump(Box::new(ParticleDump::capture(&sim, &kind))))
        {
            break;
        }
        let periodic = checkpoint_steps.is_some_and(|c| s % c == 0)
            || (s % 64 == 0 && checkpoint_wall.is_some_and(|w| last_checkpoint.elapsed() >= w));
        if periodic && s < run_steps {
            if !send(checkpoint_record(&sim, &window)) {
                break;
            }
            last_checkpoint = Instant::now();
        }
        if s % 64 == 0 {
            bar.set_position(s);
        }
    }
    // The final checkpoint: the run can be resumed (interrupted) or extended (completed).
    if failure.is_none() {
        send(checkpoint_record(&sim, &window));
    }
    bar.finish_and_clear();
    let (recording, kept) = recorder.finish_kept();
    let recording = match recording {
        Ok(r) if !output_failed.get() => r,
        Ok(_) => return Err(output_failure(None, kept, &dir, sim.step, run_steps)),
        Err(e) => return Err(output_failure(Some(e), kept, &dir, sim.step, run_steps)),
    };
    let wall = t0.elapsed().as_secs_f64();
    if !recording.observations.is_empty() {
        let s = write_summary(&dir, &config, &recording.observations)?;
        say(format!(
            "steady state ({} of {} frames): h_TBL/H {}, ρ_TBL/ρ0 {}, p_T {} E, p_T/(0.22 σ_m) {}",
            s.frames_used,
            s.frames_total,
            fmt_opt(s.h_tbl_over_h),
            fmt_opt(s.rho_tbl_over_rho0),
            fmt_opt(s.p_t),
            fmt_opt(s.p_t_over_tau_m)
        ));
    }
    let video = video_stats
        .and_then(|s| s.lock().ok().map(|s| s.clone()))
        .map(|s| super::video::video_report(&s));
    let steps = sim.step - start_step;
    let rate = super::particle_steps_per_second(sim.len(), steps, wall);
    let t = sim.timers;
    let (ck_count, ck_bytes, ck_seconds) = recording.checkpoints;
    let outcome = serde_json::json!({
        "status": status,
        "message": failure.as_ref().map(|e| e.to_string()),
        "steps": steps,
        "step": sim.step,
        "run_steps": run_steps,
        "resumed_from_step": resumed_from,
        "frames": recording.frames,
        "stop_rows": recording.stops,
        "dumps": recording.dumps,
        "checkpoints": ck_count,
        "checkpoint_bytes": ck_bytes,
        "checkpoint_seconds": ck_seconds,
        "frame_capture_seconds": capture_seconds,
        "measurement_seconds": recording.measure_seconds,
        "write_seconds": recording.write_seconds,
        "views": recording.sinks,
        "view_frames_dropped": recording.sinks.iter().map(|s| s.frames_dropped).sum::<u64>(),
        "video": video.as_ref().map(|(json, _)| json),
        "time": sim.time,
        "wall_seconds": wall,
        "particle_steps_per_second": rate,
        "stage_seconds": {
            "neighbours": t.neighbours.as_secs_f64(),
            "forces": t.forces.as_secs_f64(),
            "integration": t.integration.as_secs_f64(),
        },
        "finished": timestamp(),
    });
    dir.write("status.json", &serde_json::to_string_pretty(&outcome)?)?;
    if let Some(e) = failure {
        anyhow::bail!("{e}\n(outputs so far are in {})", dir.path.display());
    }
    for s in &recording.sinks {
        report_sink(s, &say);
    }
    if let Some((_, line)) = &video {
        say(line.clone());
    }
    say(format!(
        "{status} at step {} of {run_steps}: {steps} steps in {} ({:.3e} particle-steps/s); outputs in {}{}",
        sim.step,
        human_duration(wall),
        rate,
        dir.path.display(),
        if status == "interrupted" {
            format!("; continue with `thirdbody run --resume {}`", dir.path.display())
        } else {
            String::new()
        }
    ));
    Ok(RunOutcome {
        dir: dir.path,
        status,
        steps,
    })
}

/// The checkpoint of a run at its current step: the simulation state and the run
/// loop's (the pending wear-window capture).
pub(super) fn checkpoint_record(sim: &Simulation, window: &WindowCapture) -> Record {
    let mut w = crate::codec::Writer::new();
    sim.encode_state(&mut w);
    let mut run = crate::codec::Writer::new();
    window.encode_state(&mut run);
    Record::Checkpoint {
        step: sim.step,
        simulation: w.bytes,
        run: run.bytes,
    }
}

/// The error of a run stopped by a failed output: the file and the OS error, the step
/// reached, and what is on disk (`status.json` records it too, if it can be written).
fn output_failure(
    error: Option<anyhow::Error>,
    kept: Kept,
    dir: &RunDir,
    step: u64,
    run_steps: u64,
) -> anyhow::Error {
    let cause = match error {
        Some(e) => format!("{e:#}"),
        None => kept
            .failure
            .clone()
            .unwrap_or_else(|| "the recorder stopped".into()),
    };
    let d = dir.path.display();
    let frames = match kept.frame_step {
        Some(f) => format!("the rows of every frame up to step {f}"),
        None => "no complete frame".into(),
    };
    let checkpoint = match kept.checkpoint_step {
        Some(c) => format!(
            "the checkpoint of step {c} (make room, then continue with `thirdbody run --resume {d}`)"
        ),
        None => "no checkpoint (the run must start again)".into(),
    };
    let status = serde_json::json!({
        "status": "output-failed",
        "message": cause,
        "step": step,
        "run_steps": run_steps,
        "last_frame_step": kept.frame_step,
        "checkpoint_step": kept.checkpoint_step,
        "finished": timestamp(),
    });
    let status_note = match serde_json::to_string_pretty(&status)
        .map_err(std::io::Error::other)
        .and_then(|t| dir.write("status.json", &t))
    {
        Ok(()) => String::new(),
        Err(e) => format!("\nstatus.json was not written either ({e})"),
    };
    anyhow::anyhow!(
        "{cause}\nthe run stopped at step {step} of {run_steps}; kept in {d}: {frames}, {checkpoint}{status_note}"
    )
}

/// One line per view sink: frames written and dropped, and any error (always shown).
fn report_sink(s: &crate::output::SinkReport, say: &dyn Fn(String)) {
    let dropped = if s.frames_dropped > 0 {
        format!(", {} dropped (viewer busy)", s.frames_dropped)
    } else {
        String::new()
    };
    say(format!("{}: {} frames{dropped}", s.name, s.frames_written));
    if let Some(e) = &s.error {
        eprintln!("warning: {} stopped early: {e}", s.name);
    }
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.4}")).unwrap_or_else(|| "n/a".into())
}
