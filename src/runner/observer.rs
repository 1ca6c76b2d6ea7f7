//! What a [`Runner`](super::Runner) calls as it steps: one frame observer, which says
//! when frames are due and takes them, and any number of observers on triggers
//! (dumps, checkpoints, a progress bar), in the manner of HOOMD-blue's writers.
//!
//! At a step where several are due, the order is fixed: the frame first, then the
//! capture of the next frame's wear window ([`crate::window_capture`]), then the
//! observers in the order given, so a checkpoint written at a frame step holds the
//! window capture that belongs to it.

use super::Runner;

/// Whether to go on after an observer acted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    /// Go on stepping.
    Continue,
    /// Stop here: [`Runner::advance_to`] returns [`Reached::Stopped`](super::Reached).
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

impl Trigger {
    /// The first step after `step` at which the trigger fires (None: never).
    pub fn next_after(self, step: u64) -> Option<u64> {
        match self {
            Trigger::Periodic(n) if n > 0 => Some((step / n + 1) * n),
            _ => None,
        }
    }

    /// True when the trigger fires at `step`.
    pub fn fires_at(self, step: u64) -> bool {
        matches!(self, Trigger::Periodic(n) if n > 0 && step % n == 0)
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
