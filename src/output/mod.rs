//! Outputs written from frames: the run folder, its metadata, the time series and the
//! profiles; PNG charts of the calibration results.

mod plot;
mod profiles;
mod run_dir;
mod series;

pub use plot::{draw_chart, Chart, Series, Style};
pub use profiles::{profile_rows, PROFILE_COLUMNS};
pub use run_dir::{timestamp, RunDir};
pub use series::{series_columns, series_row, SeriesWriter, MEASUREMENT_COLUMNS};
