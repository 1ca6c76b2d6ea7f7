//! Outputs written from frames: the run folder, its metadata and the time series.

mod run_dir;
mod series;

pub use run_dir::{timestamp, RunDir};
pub use series::{series_columns, series_row, SeriesWriter};
