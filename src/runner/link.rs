//! The run loop's side of the recorder: records handed over until an output fails,
//! after which the run must stop stepping.

use super::recorder::{Record, Recorder};
use super::Flow;
use std::cell::Cell;

/// A recorder and whether a record could not be handed over.
pub struct RecorderLink<'a> {
    /// The recorder.
    pub recorder: &'a Recorder,
    failed: Cell<bool>,
}

impl<'a> RecorderLink<'a> {
    /// A link to `recorder`.
    pub fn new(recorder: &'a Recorder) -> Self {
        RecorderLink {
            recorder,
            failed: Cell::new(false),
        }
    }

    /// Hands `record` over: [`Flow::Stop`] once an output failed (now or before).
    pub fn send(&self, record: Record) -> Flow {
        if !self.failed.get() && self.recorder.send(record).is_err() {
            self.failed.set(true);
        }
        if self.failed.get() {
            Flow::Stop
        } else {
            Flow::Continue
        }
    }

    /// True once an output failed: a record was refused, or the recorder stopped.
    pub fn failed(&self) -> bool {
        if self.recorder.failed() {
            self.failed.set(true);
        }
        self.failed.get()
    }
}
