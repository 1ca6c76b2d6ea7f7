//! Studies built on runs: the material and junction tests that calibrate the model,
//! the speed-for-accuracy trade, sweeps, their reports and the re-analysis of a run.
//! Each is a function of typed options ([`options`]) that reports while it runs
//! through a [`Progress`](crate::runner::Progress) and returns what it found as a
//! typed result; the command line only fills the options and prints.

mod analyze;
mod calibrate;
mod calibrate_junction;
mod calibrate_report;
mod calibration_scene;
mod junction_charts;
mod junction_run;
mod junction_test;
pub mod options;
mod report;
mod run_tables;
mod sweep;
mod sweep_jobs;
mod sweep_plan;
mod tradeoff;
mod tradeoff_plot;
mod tradeoff_table;
mod tradeoff_trial;
mod tradeoff_variants;

pub use analyze::{analyze, Analysis};
pub use calibrate::{material_test, Comparison, MaterialTest, MeasuredProperties};
pub use calibrate_junction::{junction_sweep, JunctionRun, JunctionSweep};
pub use junction_test::run_junction;
pub use options::{
    AnalyzeOptions, JunctionSweepOptions, MaterialTestOptions, ReportOptions, SceneOptions,
    SweepOptions, TradeoffOptions,
};
pub use report::{report, Report, ReportRow};
pub use run_tables::{RunTables, SeriesPoint};
pub use sweep::{sweep, SweepOutcome};
pub use sweep_jobs::{MemberEnd, SweepRun};
pub use sweep_plan::{MemberState, SweepMember};
pub use tradeoff::{tradeoff, Tradeoff};
pub use tradeoff_table::{Row as TradeoffRow, SceneResult};
pub use tradeoff_trial::{run_trial, Trial};
pub use tradeoff_variants::{Role as VariantRole, Variant};

mod bench;
mod bench_scaling;
mod bench_stages;
mod video_from_dumps;

pub use bench::{bench, Bench, BenchTiming};
pub use bench_scaling::BenchScaling;
pub use bench_stages::{BenchScene, StageTimes};
pub use options::{BenchOptions, VideoOptions};
pub use video_from_dumps::{video_from_dumps, RenderedVideo};
