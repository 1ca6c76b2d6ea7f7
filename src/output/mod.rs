//! Outputs written from frames: the run folder, its metadata, the time series, the
//! profiles, particle dumps (extended XYZ) and reading them back, LAMMPS data files,
//! the sweep figures, the calibration charts, and the views (particle groups and
//! colours, frame sinks, Rerun, video).

pub mod colormap;
mod cpu_clock;
mod figures;
mod frame_sink;
mod human_duration;
mod lammps_data;
mod log_chart;
mod particle_view;
mod plot;
mod profiles;
pub mod raster;
#[cfg(feature = "rerun")]
pub mod rerun;
mod run_dir;
mod series;
pub mod video;
mod xyz_dump;
mod xyz_read;

pub use cpu_clock::{process_cpu_seconds, thread_cpu_seconds};
pub use figures::{write_figure, Figure, Mark, Marker, Series};
pub use frame_sink::{Delivery, FrameConsumer, FrameSink, MeasuredFrame, SinkReport};
pub use human_duration::human_duration;
pub use lammps_data::write_lammps_data;
pub use log_chart::{draw_log_chart, LogChart, LogSeries};
pub use particle_view::{
    stride, GroupKind, ParticleGroup, ParticleView, ViewSettings, RIGID_LAYER_SHADE, WEAR_COLOR,
    WEAR_RADIUS_SCALE,
};
pub use plot::{draw_chart, Chart, Series as ChartSeries, Style};
pub use profiles::{profile_rows, PROFILE_COLUMNS};
pub use run_dir::{timestamp, RunDir};
pub use series::{series_columns, series_row, SeriesWriter, MEASUREMENT_COLUMNS};
pub use xyz_dump::{dump_file_name, write_xyz, DumpWear, XYZ_COLUMNS, XYZ_PROPERTIES};
pub use xyz_read::{read_xyz, XyzFrame, XyzReadError};

#[cfg(test)]
mod xyz_read_props;
