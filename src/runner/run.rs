//! `thirdbody run`: build the scene (or restore it from a checkpoint), step it with the
//! run loop ([`Runner`]), with frames, dumps and checkpoints as the run goes, and write
//! `status.json` at the end.

use super::bar_position::BarPosition;
use super::checkpoints::{checkpoint_record, CheckpointSchedule, Checkpoints};
use super::dumps::Dumps;
use super::link::RecorderLink;
use super::prepare_new::prepare_new;
use super::prepare_resume::prepare_resume;
use super::prepared::Prepared;
use super::recorded_frames::RecordedFrames;
use super::recorder::{write_summary, CheckpointContext, Kept, Record, Recorder, Recording};
use super::status::{RunStatus, StageSeconds, STATUS_FILE};
use super::{interrupt_flag, set_threads, AdvanceError, Every, Reached, RunOptions, Runner};
use super::{recorder_lines, LineReceiver, LineSender, Progress};
use crate::config::SceneConfig;
use crate::frame::ParticleDump;
use crate::output::human_duration;
use crate::output::{FrameSink, RunDir};
use crate::scene::{dump_steps, SceneKind};
use crate::sim::Simulation;
use crate::window_capture::{window_steps, WindowCapture};
use anyhow::Context;
use glam::DVec3;
use indicatif::ProgressBar;
use std::path::PathBuf;
use std::sync::atomic::Ordering;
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

/// Makes the view sinks of a run (a live viewer, a recording) from its configuration,
/// its folder and its cell (lengths and origin \[L\]); messages go through the last
/// argument. The command line makes Rerun's; a library caller may make none.
pub type ViewFactory<'a> = dyn FnMut(&SceneConfig, &RunDir, (DVec3, DVec3), &dyn Fn(String)) -> anyhow::Result<Vec<FrameSink>>
    + 'a;

/// Runs a scene as `options` ask, or resumes one (`options.resume`), saying what it does
/// through `progress` (the scene, the packings, regime changes, the steady state, the
/// outputs; warnings; a bar over the steps). A blow-up ends the run with an error after
/// the rows already written are flushed and `status.json` records what happened.
pub fn run(
    options: &RunOptions,
    views: &mut ViewFactory<'_>,
    progress: &dyn Progress,
) -> anyhow::Result<RunOutcome> {
    let threads = set_threads(None)?;
    if let Some(path) = &options.video {
        // Refuse an unsupported file type before the scene is built.
        crate::output::video::VideoTarget::from_path(path)?;
    }
    let prepared = match &options.resume {
        Some(dir) => match prepare_resume(options, dir, threads, progress)? {
            Some(p) => p,
            None => {
                return Ok(RunOutcome {
                    dir: dir.clone(),
                    status: "completed".into(),
                    steps: 0,
                })
            }
        },
        None => prepare_new(options, threads, progress)?,
    };
    drive(prepared, options, views, progress)
}

/// The progress bar of a run, from `step` to `run_steps`.
fn progress_bar(progress: &dyn Progress, run_steps: u64, step: u64) -> ProgressBar {
    let bar = progress.bar(run_steps, "steps");
    bar.set_position(step);
    bar.reset_eta();
    bar
}

/// The periodic checkpoints `every` asks for, at time step `dt`.
fn checkpoint_schedule(
    every: Option<Every>,
    dt: f64,
    kind: &SceneKind,
) -> anyhow::Result<CheckpointSchedule> {
    let velocity = match kind {
        SceneKind::Sliding { velocity, .. } => Some(*velocity),
        _ => None,
    };
    Ok(match every {
        None => CheckpointSchedule::Off,
        Some(Every::Wall(d)) => CheckpointSchedule::Wall(d),
        Some(e) => match e.steps(dt, velocity)? {
            Some(n) => CheckpointSchedule::Steps(n),
            None => CheckpointSchedule::Off,
        },
    })
}

/// A prepared run with its recorder started.
struct Started {
    recorder: Recorder,
    sim: Simulation,
    kind: SceneKind,
    window: WindowCapture,
    config: SceneConfig,
    dir: RunDir,
    run_steps: u64,
    frame_steps: u64,
}

/// Starts the recorder of a prepared run (new: it records the first frame and dump;
/// resumed: from its checkpoint's recorder state) with the wear-window state of the
/// checkpoint.
fn start_recording(
    p: Prepared,
    sinks: Vec<FrameSink>,
    lines: LineSender,
) -> anyhow::Result<Started> {
    let Prepared {
        config,
        mut sim,
        kind,
        run_steps,
        frame_steps,
        dir,
        recorder_state,
        ..
    } = p;
    let context = CheckpointContext {
        config_toml: config.to_toml(),
        kind,
        run_steps,
        frame_steps,
    };
    // The wear window of each frame starts this many steps before it (sliding scenes).
    let steps = window_steps(&config, &kind, sim.settings.dt, frame_steps);
    let (recorder, window) = match recorder_state {
        None => {
            let mut window = WindowCapture::new(steps);
            let first = Runner::new(&mut sim, &kind, &mut window).capture_frame();
            let r = Recorder::start(&config, &dir, &first, context, lines, sinks)?;
            if dump_steps(&config, sim.settings.dt).is_some() {
                r.send(Record::Dump(Box::new(ParticleDump::capture(&sim, &kind))))?;
            }
            (r, window)
        }
        Some(state) => {
            // A damaged state is refused naming the checkpoint it came from.
            let ck = dir.file(super::checkpoint_file::CHECKPOINT_FILE);
            let refused = || format!("{}: refused", ck.display());
            let (r, run_state) =
                Recorder::resume(&config, &dir, &state, sim.step, context, lines, sinks)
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
    Ok(Started {
        recorder,
        sim,
        kind,
        window,
        config,
        dir,
        run_steps,
        frame_steps,
    })
}

/// Steps a prepared run to its end (or an interruption) with the run loop: frames every
/// `frame_steps`, dumps and checkpoints, all counted from step 0, so a resumed run
/// writes them where an uninterrupted one would. A last step off the frame grid gets a
/// stop row ([`crate::output::series`]), which changes no measurement of the frames
/// after it when the run is extended; an interruption (SIGINT, SIGTERM) writes a
/// checkpoint and no row. An output that fails stops the simulation within 64 steps,
/// and the error names the file, the OS error, the step reached and what is on disk.
fn drive(
    p: Prepared,
    options: &RunOptions,
    views: &mut ViewFactory<'_>,
    progress: &dyn Progress,
) -> anyhow::Result<RunOutcome> {
    let say = |s: String| progress.note(&s);
    let dt = p.sim.settings.dt;
    let schedule = checkpoint_schedule(p.checkpoint_every, dt, &p.kind)?;
    let dumps = dump_steps(&p.config, dt);
    let bar = progress_bar(progress, p.run_steps, p.sim.step);
    let resumed_from = p.recorder_state.as_ref().map(|_| p.sim.step);
    let mut sinks = views(&p.config, &p.dir, crate::frame::cell(&p.sim, &p.kind), &say)?;
    let video = super::video_sink::start_video_sink(options.video.as_deref(), &p.config, progress)?;
    let video_stats = video.map(|v| {
        sinks.push(v.sink);
        v.stats
    });
    let (sender, lines) = recorder_lines();
    let mut run = start_recording(p, sinks, sender)?;
    let t0 = Instant::now();
    let start_step = run.sim.step;
    let stepped = step_recorded(&mut run, schedule, dumps, &bar, &lines, progress)?;
    bar.finish_and_clear();
    let Started {
        recorder,
        sim,
        config,
        dir,
        run_steps,
        ..
    } = run;
    let (recording, kept) = recorder.finish_kept();
    lines.forward(progress);
    let recording = match recording {
        Ok(r) if !stepped.output_failed => r,
        Ok(_) => return Err(output_failure(None, kept, &dir, sim.step, run_steps)),
        Err(e) => return Err(output_failure(Some(e), kept, &dir, sim.step, run_steps)),
    };
    let wall = t0.elapsed().as_secs_f64();
    if !recording.observations.is_empty() {
        let s = write_summary(&dir, &config, &recording.observations)?;
        say(steady_state_line(&s));
    }
    let video = video_stats
        .and_then(|s| s.lock().ok().map(|s| s.clone()))
        .map(|s| super::video_sink::video_report(&s));
    let steps = sim.step - start_step;
    let rate = super::particle_steps_per_second(sim.len(), steps, wall);
    let mut status = RunStatus::new(stepped.status, sim.step);
    status.message = Some(stepped.failure.as_ref().map(|e| e.to_string()));
    status.steps = Some(steps);
    status.run_steps = Some(run_steps);
    status.resumed_from_step = Some(resumed_from);
    status.frame_capture_seconds = Some(stepped.capture_seconds);
    status.video = Some(video.as_ref().map(|(json, _)| json.clone()));
    status.wall_seconds = Some(wall);
    status.particle_steps_per_second = Some(rate);
    record_outputs(&mut status, &recording, &sim);
    dir.write(STATUS_FILE, &status.to_json())?;
    if let Some(e) = stepped.failure {
        anyhow::bail!("{e}\n(outputs so far are in {})", dir.path.display());
    }
    for s in &recording.sinks {
        report_sink(s, progress);
    }
    if let Some((_, line)) = &video {
        say(line.clone());
    }
    say(end_line(&status, wall, &dir));
    Ok(RunOutcome {
        dir: dir.path,
        status: stepped.status.into(),
        steps,
    })
}

/// How the stepping of a recorded run ended.
struct Stepped {
    /// "completed", "interrupted" or "blew-up".
    status: &'static str,
    /// The blow-up, if the run blew up.
    failure: Option<crate::sim::BlowUp>,
    /// An output failed: the recorder holds why.
    output_failed: bool,
    /// Wall time spent capturing frames [s].
    capture_seconds: f64,
}

/// Steps a started run to its length with its outputs as observers (frames, dumps,
/// periodic checkpoints, the progress bar), then sends its last checkpoint.
fn step_recorded(
    run: &mut Started,
    schedule: CheckpointSchedule,
    dumps: Option<u64>,
    bar: &ProgressBar,
    lines: &LineReceiver,
    progress: &dyn Progress,
) -> anyhow::Result<Stepped> {
    let interrupted = interrupt_flag();
    let link = RecorderLink::new(&run.recorder);
    let mut frames = RecordedFrames {
        link: &link,
        frame_steps: run.frame_steps,
        bar: bar.clone(),
        lines,
        progress,
        capture_seconds: 0.0,
    };
    let mut dump_observer = Dumps {
        link: &link,
        every: dumps,
    };
    let mut checkpoints = Checkpoints::new(&link, schedule, run.run_steps);
    let mut bar_position = BarPosition { bar: bar.clone() };
    let mut runner = Runner::new(&mut run.sim, &run.kind, &mut run.window);
    let reached = runner.advance_to(
        run.run_steps,
        true,
        &mut frames,
        &mut [&mut dump_observer, &mut checkpoints, &mut bar_position],
        &mut |_| !interrupted.load(Ordering::SeqCst) && !link.failed(),
    );
    let (status, failure) = match reached {
        Ok(Reached::Interrupted) if !link.failed() => ("interrupted", None),
        Ok(_) => ("completed", None),
        Err(AdvanceError::BlowUp(e)) => ("blew-up", Some(e)),
        Err(AdvanceError::Observer(e)) => return Err(e),
    };
    // The final checkpoint: the run can be resumed (interrupted) or extended (completed).
    if failure.is_none() {
        link.send(checkpoint_record(&runner));
    }
    Ok(Stepped {
        status,
        failure,
        output_failed: link.failed(),
        capture_seconds: frames.capture_seconds,
    })
}

/// What the recorder wrote and the stages' times, in the status.
fn record_outputs(status: &mut RunStatus, recording: &Recording, sim: &Simulation) {
    let (ck_count, ck_bytes, ck_seconds) = recording.checkpoints;
    status.frames = Some(recording.frames);
    status.stop_rows = Some(recording.stops);
    status.dumps = Some(recording.dumps);
    status.checkpoints = Some(ck_count);
    status.checkpoint_bytes = Some(ck_bytes);
    status.checkpoint_seconds = Some(ck_seconds);
    status.measurement_seconds = Some(recording.measure_seconds);
    status.write_seconds = Some(recording.write_seconds);
    status.set_views(&recording.sinks);
    status.time = Some(sim.time);
    let t = sim.timers;
    status.stage_seconds = Some(StageSeconds {
        neighbours: t.neighbours.as_secs_f64(),
        forces: t.forces.as_secs_f64(),
        integration: t.integration.as_secs_f64(),
    });
}

/// The steady state of the summary, in one line.
fn steady_state_line(s: &crate::measure::Summary) -> String {
    format!(
        "steady state ({} of {} frames): h_TBL/H {}, ρ_TBL/ρ0 {}, p_T {} E, p_T/(0.22 σ_m) {}",
        s.frames_used,
        s.frames_total,
        fmt_opt(s.h_tbl_over_h),
        fmt_opt(s.rho_tbl_over_rho0),
        fmt_opt(s.p_t),
        fmt_opt(s.p_t_over_tau_m)
    )
}

/// The last line of a run: how it ended, its pace, its folder, how to go on.
fn end_line(status: &RunStatus, wall: f64, dir: &RunDir) -> String {
    format!(
        "{} at step {} of {}: {} steps in {} ({:.3e} particle-steps/s); outputs in {}{}",
        status.status,
        status.step,
        status.run_steps.unwrap_or(status.step),
        status.steps.unwrap_or(0),
        human_duration(wall),
        status.particle_steps_per_second.unwrap_or(0.0),
        dir.path.display(),
        if status.status == "interrupted" {
            format!(
                "; continue with `thirdbody run --resume {}`",
                dir.path.display()
            )
        } else {
            String::new()
        }
    )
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
    let mut status = RunStatus::new("output-failed", step);
    status.message = Some(Some(cause.clone()));
    status.run_steps = Some(run_steps);
    status.last_frame_step = Some(kept.frame_step);
    status.checkpoint_step = Some(kept.checkpoint_step);
    let status_note = match dir.write(STATUS_FILE, &status.to_json()) {
        Ok(()) => String::new(),
        Err(e) => format!("\nstatus.json was not written either ({e})"),
    };
    anyhow::anyhow!(
        "{cause}\nthe run stopped at step {step} of {run_steps}; kept in {d}: {frames}, {checkpoint}{status_note}"
    )
}

/// One line per view sink: frames written and dropped, and any error (always shown).
fn report_sink(s: &crate::output::SinkReport, progress: &dyn Progress) {
    let dropped = if s.frames_dropped > 0 {
        format!(", {} dropped (viewer busy)", s.frames_dropped)
    } else {
        String::new()
    };
    progress.note(&format!("{}: {} frames{dropped}", s.name, s.frames_written));
    if let Some(e) = &s.error {
        progress.warning(&format!("warning: {} stopped early: {e}", s.name));
    }
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.4}")).unwrap_or_else(|| "n/a".into())
}
