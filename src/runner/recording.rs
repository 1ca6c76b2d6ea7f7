//! What a run's recorder hands back at its end: the observations of the summary and
//! the counts and times of what it wrote.

use crate::measure::SummaryPoint;
use crate::output::SinkReport;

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
    /// Stop rows written by this process (0 or 1).
    pub stops: u64,
    /// What each view sink did (frames written, dropped).
    pub sinks: Vec<SinkReport>,
}
