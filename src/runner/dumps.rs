//! Particle dumps of a run (`dumps/frame_<step>.xyz`), on a trigger.

use super::link::RecorderLink;
use super::recorder::Record;
use super::{Flow, Observer, Runner, Trigger};
use crate::frame::ParticleDump;

/// Dumps every `every` steps from step 0 (`output.dump_steps` or `dump_time`).
pub struct Dumps<'a> {
    /// The recorder, which writes them.
    pub link: &'a RecorderLink<'a>,
    /// Steps between dumps (None: no dumps).
    pub every: Option<u64>,
}

impl Observer for Dumps<'_> {
    fn trigger(&self) -> Trigger {
        self.every.map_or(Trigger::Never, Trigger::Periodic)
    }

    fn act(&mut self, runner: &Runner<'_>) -> anyhow::Result<Flow> {
        let dump = ParticleDump::capture(runner.sim, runner.kind);
        Ok(self.link.send(Record::Dump(Box::new(dump))))
    }
}
