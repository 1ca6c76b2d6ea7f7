//! Measurements of the sliding system (SPEC §6), computed from read-only frames.
//!
//! Two stages: [`RawMeasurement`] takes what does not depend on averaging windows or
//! thresholds from one frame (per-bin velocity sums and counts, the exact solid-fraction
//! profile, the clusters of interacting particles, the stresses); [`Analyzer`] turns a
//! sequence of raw measurements into observations (time-averaged velocity profile, TBL
//! bounds and thickness with their moving average, the Gaussian fit giving ρ_TBL, the
//! regime label). `thirdbody analyze` replays the raw measurements written by a run
//! through an analyzer with other settings; [`Summary`] gives the steady-state means.

mod analyzer;
mod raw;
mod summary;

pub use analyzer::{Analyzer, AnalyzerSettings, Observation};
pub use raw::RawMeasurement;
pub use summary::{Summary, SummaryPoint, SUMMARY_RULE};
