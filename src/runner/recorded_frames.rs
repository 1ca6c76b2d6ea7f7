//! The frame observer of a recorded run (`run`, a panel's scene): every frame goes to
//! the recorder, which measures it and writes its rows; a stop frame becomes a stop row.

use super::link::RecorderLink;
use super::recorder::Record;
use super::{next_multiple, Flow, FrameDue, FrameObserver, LineReceiver, Progress, Runner};
use indicatif::ProgressBar;
use std::time::Instant;

/// Frames at the multiples of `frame_steps` from step 0, sent to the recorder.
pub struct RecordedFrames<'a> {
    /// The recorder and whether an output failed.
    pub link: &'a RecorderLink<'a>,
    /// Steps between frames.
    pub frame_steps: u64,
    /// Shows the last frame's distance and p_T (sliding scenes).
    pub bar: ProgressBar,
    /// The recorder's lines, handed to `progress` at every frame.
    pub lines: &'a LineReceiver,
    /// Where the run's lines go.
    pub progress: &'a dyn Progress,
    /// Wall time spent capturing frames [s].
    pub capture_seconds: f64,
}

impl FrameObserver for RecordedFrames<'_> {
    fn next_frame(&self, step: u64) -> u64 {
        next_multiple(step, self.frame_steps)
    }

    fn frame(&mut self, runner: &mut Runner<'_>, due: FrameDue) -> anyhow::Result<Flow> {
        let t = Instant::now();
        let frame = match due {
            FrameDue::Regular => runner.capture_frame(),
            FrameDue::Stop => runner.capture_stop_frame(),
        };
        self.capture_seconds += t.elapsed().as_secs_f64();
        if let Some(f) = &frame.sliding {
            self.bar
                .set_message(format!("d = {:.3} L, p_T = {:.2e}", f.distance, f.p_t_top));
        }
        let record = match due {
            FrameDue::Regular => Record::Frame(Box::new(frame)),
            FrameDue::Stop => Record::Stop(Box::new(frame)),
        };
        let flow = self.link.send(record);
        self.lines.forward(self.progress);
        Ok(flow)
    }
}
