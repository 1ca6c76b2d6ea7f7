//! Periodic checkpoints of a run (`--checkpoint-every`), in steps, simulated time,
//! sliding distance or wall-clock time. The last one, at the run's end or on an
//! interruption, is the caller's.

use super::link::RecorderLink;
use super::recorder::Record;
use super::{Flow, Observer, Runner, Trigger};
use crate::sim::Simulation;
use crate::window_capture::WindowCapture;
use std::time::{Duration, Instant};

/// Steps between two looks at the clock for wall-clock checkpoints.
pub const WALL_CHECK_STEPS: u64 = 64;

/// When periodic checkpoints are written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CheckpointSchedule {
    /// None.
    Off,
    /// At the multiples of this many steps from step 0.
    Steps(u64),
    /// At the first multiple of [`WALL_CHECK_STEPS`] after this much wall time since
    /// the last one.
    Wall(Duration),
}

/// Writes a checkpoint on its schedule, before the run's end.
pub struct Checkpoints<'a> {
    /// The recorder, which writes them.
    pub link: &'a RecorderLink<'a>,
    /// The schedule.
    pub schedule: CheckpointSchedule,
    /// The run's length: none is written at it (the caller writes the last one).
    pub run_steps: u64,
    last: Instant,
}

impl<'a> Checkpoints<'a> {
    /// Checkpoints on `schedule` before `run_steps`.
    pub fn new(link: &'a RecorderLink<'a>, schedule: CheckpointSchedule, run_steps: u64) -> Self {
        Checkpoints {
            link,
            schedule,
            run_steps,
            last: Instant::now(),
        }
    }
}

/// The checkpoint record of `runner`'s state at its step.
pub fn checkpoint_record(runner: &Runner<'_>) -> Record {
    state_record(runner.sim, runner.window())
}

/// The checkpoint record of `sim` at its step with the run loop's wear-window state.
pub fn state_record(sim: &Simulation, window: &WindowCapture) -> Record {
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

impl Observer for Checkpoints<'_> {
    fn trigger(&self) -> Trigger {
        match self.schedule {
            CheckpointSchedule::Off => Trigger::Never,
            CheckpointSchedule::Steps(n) => Trigger::Periodic(n),
            CheckpointSchedule::Wall(_) => Trigger::Periodic(WALL_CHECK_STEPS),
        }
    }

    fn act(&mut self, runner: &Runner<'_>) -> anyhow::Result<Flow> {
        let due = match self.schedule {
            CheckpointSchedule::Off => false,
            CheckpointSchedule::Steps(_) => true,
            CheckpointSchedule::Wall(w) => self.last.elapsed() >= w,
        };
        if !due || runner.sim.step >= self.run_steps {
            return Ok(Flow::Continue);
        }
        let flow = self.link.send(checkpoint_record(runner));
        self.last = Instant::now();
        Ok(flow)
    }
}
