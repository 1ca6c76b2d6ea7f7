//! The run loop: a simulation stepped to a target step in as few `Simulation::run`
//! calls as the observers allow, with frames, the wear-window captures and the
//! observers on triggers at their steps. `run`, `run --resume`, the panel, `tradeoff`
//! and the junction test all step through it.
//!
//! What the loop calls as it steps: one frame observer, which says when frames are due
//! and takes them, and any number of observers on triggers (dumps, checkpoints, a
//! progress bar), in the manner of HOOMD-blue's writers. At a step where several are
//! due, the order is fixed: the frame first, then the capture of the next frame's wear
//! window ([`crate::window_capture`]), then the observers in the order given, so a
//! checkpoint written at a frame step holds the window capture that belongs to it.

use crate::frame::{Frame, FrameContent};
use crate::scene::SceneKind;
use crate::sim::{BlowUp, Simulation};
use crate::window_capture::WindowCapture;

/// Whether to go on after an observer acted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    /// Go on stepping.
    Continue,
    /// Stop here: [`Runner::advance_to`] returns [`Reached::Stopped`].
    Stop,
}

/// Why a frame is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameDue {
    /// The step is on the observer's frame schedule ([`FrameObserver::next_frame`]).
    Regular,
    /// The advance ended off the schedule and asked for a frame there (the end of a run
    /// or of a panel's single steps): a stop frame, which feeds no average.
    Stop,
}

/// When an observer on a trigger acts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Trigger {
    /// At the multiples of this many steps, counted from step 0 (a resumed run acts
    /// where an uninterrupted one would).
    Periodic(u64),
    /// Never (an output that is off).
    Never,
}

/// The first multiple of `every` (> 0) after `step`: the next step of a schedule counted
/// from step 0.
pub fn next_multiple(step: u64, every: u64) -> u64 {
    (step / every + 1) * every
}

impl Trigger {
    /// The first step after `step` at which the trigger fires (None: never).
    pub fn next_after(self, step: u64) -> Option<u64> {
        match self {
            Trigger::Periodic(n) if n > 0 => Some(next_multiple(step, n)),
            _ => None,
        }
    }

    /// True when the trigger fires at `step`.
    pub fn fires_at(self, step: u64) -> bool {
        matches!(self, Trigger::Periodic(n) if n > 0 && step.is_multiple_of(n))
    }
}

/// Takes the frames of a run (records them, measures them, hands them to a panel).
pub trait FrameObserver {
    /// The first frame step after `step`. The runner stops there, and prepares the wear
    /// window of that frame ahead of it.
    fn next_frame(&self, step: u64) -> u64;

    /// A frame is due at `runner`'s step: capture it ([`Runner::capture_frame`] or
    /// [`Runner::capture_stop_frame`]) and do something with it.
    fn frame(&mut self, runner: &mut Runner<'_>, due: FrameDue) -> anyhow::Result<Flow>;
}

/// An output or a check acting on a trigger.
pub trait Observer {
    /// When it acts.
    fn trigger(&self) -> Trigger;

    /// Acts at `runner`'s step (one where [`Observer::trigger`] fires), after the frame
    /// of that step.
    fn act(&mut self, runner: &Runner<'_>) -> anyhow::Result<Flow>;
}

/// A simulation with its scene kind, the content of its frames and the pending capture
/// of the next frame's wear window, borrowed from their owner (a run, a panel's scene,
/// a trial) for the time of an advance.
pub struct Runner<'a> {
    /// The simulation.
    pub sim: &'a mut Simulation,
    /// What the scene is.
    pub kind: &'a SceneKind,
    /// What frames carry.
    pub content: FrameContent,
    window: &'a mut WindowCapture,
}

/// How [`Runner::advance_to`] ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reached {
    /// At the target step.
    Target,
    /// An observer (or the frame observer) asked to stop, at the runner's step.
    Stopped,
    /// `keep_going` said no before a batch of steps, at the runner's step.
    Interrupted,
}

/// Why [`Runner::advance_to`] failed.
#[derive(Debug)]
pub enum AdvanceError {
    /// The simulation blew up: its state is that of the failed step.
    BlowUp(BlowUp),
    /// An observer failed (an output could not be written).
    Observer(anyhow::Error),
}

impl std::fmt::Display for AdvanceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AdvanceError::BlowUp(e) => write!(f, "{e}"),
            AdvanceError::Observer(e) => write!(f, "{e:#}"),
        }
    }
}

impl std::error::Error for AdvanceError {}

impl<'a> Runner<'a> {
    /// A runner of `sim` (a scene of `kind`) with the wear-window state `window` (new,
    /// or restored from a checkpoint). Sliding scenes' frames carry particles and
    /// interacting pairs (they are measured); others carry neither.
    pub fn new(
        sim: &'a mut Simulation,
        kind: &'a SceneKind,
        window: &'a mut WindowCapture,
    ) -> Self {
        let sliding = matches!(kind, SceneKind::Sliding { .. });
        Runner {
            sim,
            kind,
            content: FrameContent {
                particles: sliding,
                pairs: sliding,
            },
            window,
        }
    }

    /// The pending wear-window capture (a checkpoint's run state).
    pub fn window(&self) -> &WindowCapture {
        self.window
    }

    /// The frame of this step, with its wear window: it takes the body-force means
    /// accumulated since the previous frame.
    pub fn capture_frame(&mut self) -> Frame {
        let mut frame = Frame::capture(self.sim, self.kind, self.content);
        self.window.attach(&mut frame, self.sim);
        frame
    }

    /// The frame of a stop between two frames: the means so far, left accumulating for
    /// the next regular frame.
    pub fn capture_stop_frame(&mut self) -> Frame {
        let mut frame = Frame::capture_stop(self.sim, self.kind, self.content);
        self.window.attach(&mut frame, self.sim);
        frame
    }

    /// Steps to `target` (or until an observer stops the run, or `keep_going` says no
    /// before a batch). Each batch ends at the next step where something is due: the
    /// next frame, the capture of its wear window, an observer's trigger, the target.
    /// At each batch's end: the frame (when due, or a stop frame at the target when
    /// `stop_frame` is set and the target is off the frame schedule), then the capture
    /// of the next frame's window, then the observers due, in order.
    pub fn advance_to(
        &mut self,
        target: u64,
        stop_frame: bool,
        frames: &mut dyn FrameObserver,
        observers: &mut [&mut dyn Observer],
        keep_going: &mut dyn FnMut(&Runner<'_>) -> bool,
    ) -> Result<Reached, AdvanceError> {
        let mut capture_at = self
            .window
            .prepare(self.sim, frames.next_frame(self.sim.step));
        while self.sim.step < target {
            if !keep_going(self) {
                return Ok(Reached::Interrupted);
            }
            let step = self.sim.step;
            let mut until = frames.next_frame(step).min(target);
            for o in observers.iter() {
                if let Some(s) = o.trigger().next_after(step) {
                    until = until.min(s);
                }
            }
            if let Some(c) = capture_at {
                until = until.min(c);
            }
            self.sim.run(until - step).map_err(AdvanceError::BlowUp)?;
            let s = self.sim.step;
            let regular = frames.next_frame(step) == s;
            let due = if regular {
                Some(FrameDue::Regular)
            } else if stop_frame && s == target {
                Some(FrameDue::Stop)
            } else {
                None
            };
            if let Some(due) = due {
                if frames.frame(self, due).map_err(AdvanceError::Observer)? == Flow::Stop {
                    return Ok(Reached::Stopped);
                }
            }
            // After the frame, before the observers: a checkpoint of this step holds
            // the capture taken here.
            capture_at = self.window.prepare(self.sim, frames.next_frame(s));
            for o in observers.iter_mut() {
                if o.trigger().fires_at(s)
                    && o.act(self).map_err(AdvanceError::Observer)? == Flow::Stop
                {
                    return Ok(Reached::Stopped);
                }
            }
        }
        Ok(Reached::Target)
    }
}
