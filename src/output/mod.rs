//! Outputs written from frames: the run folder, its metadata, the time series and the
//! profiles.

mod profiles;
mod run_dir;
mod series;

pub use profiles::{profile_rows, PROFILE_COLUMNS};
pub use run_dir::{timestamp, RunDir};
pub use series::{series_columns, series_row, SeriesWriter, MEASUREMENT_COLUMNS};
