//! The options of each study, as plain data: the command line fills them (`thirdbody
//! calibrate`, `sweep`, `tradeoff`, `report`, `analyze`), as a script may.

use crate::runner::SceneChoice;
use std::path::PathBuf;

/// A scene file (or the embedded scene of the study) with overrides, and the threads to run it on.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneOptions {
    /// The scene file (the study's embedded scene when it names none), its overrides and
    /// seed.
    pub choice: SceneChoice,
    /// Worker threads (default: all cores).
    pub threads: Option<usize>,
}

/// `calibrate tension|shear`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MaterialTestOptions {
    /// Scene and overrides (the scene must declare \[bulk\] and \[strain\]).
    pub scene: SceneOptions,
    /// Output folder (default `runs/calibrate-<test>-<scene>-<time>`).
    pub out: Option<PathBuf>,
}

/// `calibrate junction`: the junction sweep over the size d.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct JunctionSweepOptions {
    /// Scene and overrides (the scene must declare \[junction\]).
    pub scene: SceneOptions,
    /// Junction sizes d to test \[L\], comma separated (default: --factors × d*).
    pub sizes: Vec<f64>,
    /// Sizes as multiples of the target d* = 32γE/σ_m², when --sizes is not given.
    pub factors: Vec<f64>,
    /// Bisection steps (geometric mean of the bracket) after the sweep.
    pub refine: u32,
    /// Realisations per size: the junction cut at N x positions of the same packing,
    /// junction.position + k/N of L_x (k = 0…N−1). A size counts as making wear
    /// particles when at least half its realisations do. 1 to 64.
    pub realisations: u32,
    /// Output folder (default `runs/calibrate-junction-<scene>-<time>`).
    pub out: Option<PathBuf>,
}

/// `sweep`: the members of a sweep file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepOptions {
    /// The sweep file (TOML).
    pub file: PathBuf,
    /// Members run at once (each gets --threads / jobs threads).
    pub jobs: usize,
    /// Run only member K (0-based, in the order `--list` shows): one task of a
    /// scheduler's job array.
    pub member: Option<usize>,
    /// Print a Slurm array batch script running one member per task, and exit.
    pub emit_slurm: bool,
    /// List the members with their folders and state, and exit.
    pub list: bool,
    /// Output folder of the sweep (overrides the sweep file's `out`).
    pub out: Option<PathBuf>,
    /// Override a field of every member, after the sweep file's overrides (repeatable),
    /// e.g. `--set "run={ distance = 3.0 }"` for a shorter variant (use another --out).
    pub set: Vec<String>,
    /// Worker threads in all (default: all cores), split among the jobs.
    pub threads: Option<usize>,
    /// Wall-time limit per task in the Slurm script (HH:MM:SS).
    pub slurm_time: String,
}

/// `tradeoff`: the speed-for-accuracy study.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TradeoffOptions {
    /// Sliding scene files (default: the embedded default scene).
    pub scenes: Vec<PathBuf>,
    /// Override a field of every scene and variant, before the variants' own overrides
    /// (repeatable), e.g. `--set sliding.length=0.15`.
    pub set: Vec<String>,
    /// Random seed (overrides the scenes' `seed`).
    pub seed: Option<u64>,
    /// Sliding distance of every run \[L\] (overrides `run.*`).
    pub distance: Option<f64>,
    /// Steps of every run (overrides `run.*`; variants then slide different distances:
    /// for quick checks only).
    pub steps: Option<u64>,
    /// Run only these variants (comma separated; the reference and the default are
    /// always run), e.g. `--variants dt0.2,mixed`.
    pub variants: Vec<String>,
    /// Output folder (default `runs/tradeoff-<time>`).
    pub out: Option<PathBuf>,
    /// Redraw the charts of the comparison in this folder from its tradeoff.csv, and
    /// run nothing.
    pub replot: Option<PathBuf>,
    /// Worker threads (default: all cores; use 1 for comparable CPU times).
    pub threads: Option<usize>,
}

/// `report`: a sweep's table and figures.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReportOptions {
    /// The sweep's output folder.
    pub sweep_dir: PathBuf,
    /// Where to write the table and figures (default SWEEP_DIR/report).
    pub out: Option<PathBuf>,
}

/// `analyze`: a run's measurements recomputed with other thresholds or windows.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AnalyzeOptions {
    /// The run folder.
    pub run_dir: PathBuf,
    /// Lower TBL threshold (× v0) (default: the run's `measurements.lower_threshold`).
    pub lower_threshold: Option<f64>,
    /// Upper TBL threshold (× v0) (default: the run's `measurements.upper_threshold`).
    pub upper_threshold: Option<f64>,
    /// Frames of the velocity-profile average (default: the run's `measurements.velocity_window`).
    pub velocity_window: Option<usize>,
    /// Frames of the h_TBL/H moving average (default: the run's `measurements.thickness_window`).
    pub thickness_window: Option<usize>,
    /// Fraction of the distance left out as transient (default: the run's `measurements.transient_fraction`).
    pub transient_fraction: Option<f64>,
    /// Large-particle threshold (× H) (default: the run's `measurements.large_particle_fraction`).
    pub large_particle_fraction: Option<f64>,
    /// Gap density threshold (× ρ0) (default: the run's `measurements.gap_density`).
    pub gap_density: Option<f64>,
    /// Where to write the summary (default RUN_DIR/summary-analyze.json).
    pub out: Option<PathBuf>,
}

/// `bench`: throughput of the simulation step on a scene or a run's checkpoint.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BenchOptions {
    /// Scene, overrides and threads (only the threads with `from`).
    pub scene: SceneOptions,
    /// Steps to time (after 50 warm-up steps).
    pub steps: u64,
    /// Keep the energy ledger open (as `tradeoff` does), to measure what it costs.
    pub energy_balance: bool,
    /// Time the state of this run folder's last checkpoint instead of the scene's start.
    pub from: Option<PathBuf>,
    /// Measure the speed-up over one thread instead, in alternating blocks of this many
    /// steps (see `bench --scaling`).
    pub scaling: Option<u64>,
}

/// `video`: a finished run rendered from its particle dumps.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VideoOptions {
    /// The run folder (written with `output.dump_time` or `output.dump_steps`).
    pub run_dir: PathBuf,
    /// The video: FILE.mp4, or a folder for PNG frames (default RUN_DIR/video.mp4).
    pub out: Option<PathBuf>,
    /// Overrides of the run's config, e.g. `video.fps=60` (applied in order).
    pub set: Vec<String>,
}
