//! Measurements of the sliding system (SPEC §6), computed from read-only frames.
//!
//! Two stages: [`RawMeasurement`] takes what does not depend on averaging windows or
//! thresholds from one frame (per-bin velocity sums and counts, the exact solid-fraction
//! profile, the wear particles by the configured rule, the stresses); [`Analyzer`] turns a
//! sequence of raw measurements into observations (time-averaged velocity profile, TBL
//! bounds and thickness with their moving average, the Gaussian fit giving ρ_TBL, the
//! regime label). [`SteadyState`] gives steady-state means with their block-average
//! noise, and [`RelativeError`] compares two runs' (`thirdbody tradeoff`). `thirdbody analyze` replays the raw measurements written by a run
//! through an analyzer with other settings; [`Summary`] gives the steady-state means.
//!
//! The calibration scenes (SPEC §7) are measured here too: the material tests'
//! stress–strain curves ([`tension_properties`], [`shear_properties`], against the
//! [`affine_moduli`] bound) and the junction test's outcome ([`JunctionResult`],
//! [`bracket`], over several realisations per size with [`tally`]).

mod affine;
mod analyzer;
mod junction_outcome;
mod junction_tally;
mod junction_watch;
mod raw;
mod steady_state;
mod stress_strain;
mod summary;
mod wear;

pub use affine::{affine_moduli, AffineModuli};
pub use analyzer::{Analyzer, AnalyzerSettings, Observation};
pub use junction_outcome::{
    bracket, check_frame, DStarBracket, JunctionCheck, JunctionOutcome, JunctionResult,
    CONFIRMING_CHECKS,
};
pub use junction_tally::{tally, SizeTally};
pub use junction_watch::JunctionWatch;
pub use raw::RawMeasurement;
pub use steady_state::{RelativeError, SteadyState, STEADY_STATE_BLOCKS};
pub use stress_strain::{
    fit_line, isotropic_fit, shear_of, shear_properties, tension_properties, CurveError, LinearFit,
    ShearProperties, TensionProperties, DEFAULT_FIT_STRAIN, DEFAULT_SHEAR_FIT_STRAIN,
    LOCALISED_FRACTION,
};
pub use summary::{Summary, SummaryPoint, SUMMARY_RULE};
pub use wear::{frame_wear, WearSettings};
