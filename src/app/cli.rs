//! Command-line definitions (clap).
//!
//! The doc comments below are the `--help` text, read verbatim: their units and
//! sections in brackets (`[L]`, `[bulk]`) are not links.
#![allow(rustdoc::broken_intra_doc_links)]

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// thirdbody: coarse-grained DEM simulator of adhesive wear and third-body layers.
#[derive(Debug, Parser)]
#[command(
    name = "thirdbody",
    version,
    about,
    after_help = super::cli_examples::TOP,
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    /// What to do (default: `run` on the embedded default scene).
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Arguments of `run` when no subcommand is given.
    #[command(flatten)]
    pub run: RunArgs,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a scene (default: the embedded default scene).
    #[command(after_help = super::cli_examples::RUN)]
    Run(RunArgs),
    /// Print the quantities derived from scene files (d*, d_m, δ_e, δ_f, dt, counts, time).
    #[command(after_help = super::cli_examples::CHECK)]
    Check(CheckArgs),
    /// Time the simulation step of a scene; the last line is `particle-steps/s: <number>`.
    #[command(after_help = super::cli_examples::BENCH)]
    Bench(BenchArgs),
    /// Recompute the measurements and summary of a finished run with other thresholds
    /// or windows.
    #[command(after_help = super::cli_examples::ANALYZE)]
    Analyze(AnalyzeArgs),
    /// Calibration scenes: the DEM solid's properties (tension, shear) and the
    /// junction test for d*; writes calibration.json and PNG charts.
    #[command(after_help = super::cli_examples::CALIBRATE)]
    Calibrate(CalibrateArgs),
    /// Run the members of a sweep file (a base scene and a grid or list of overrides),
    /// skipping finished ones and resuming interrupted ones.
    #[command(after_help = super::cli_examples::SWEEP)]
    Sweep(SweepArgs),
    /// Tables and figures of a sweep (the paper's Fig. 4, 5a, 5b and p_T vs τ_m ρ_TBL/ρ0).
    #[command(after_help = super::cli_examples::REPORT)]
    Report(ReportArgs),
    /// Write the particles of a scene (as built, step 0) or of a run's checkpoint as a
    /// LAMMPS data file (atom_style sphere) or an extended XYZ file.
    #[command(after_help = super::cli_examples::EXPORT)]
    Export(ExportArgs),
    /// Measure the speed-for-accuracy trade: run a reference (fine dt, f64) and the
    /// variants (dt factor, precision, skin, coarser d0) of sliding scenes; write
    /// tradeoff.csv, tradeoff.md and a chart of error against speed-up per scene.
    #[command(after_help = super::cli_examples::TRADEOFF)]
    Tradeoff(TradeoffArgs),
    /// Render a finished run's particle dumps (dumps/*.xyz) to an H.264 MP4 (needs
    /// `ffmpeg` on PATH; PNG frames without it).
    #[command(after_help = super::cli_examples::VIDEO)]
    Video(VideoArgs),
    /// Open the panel: run a scene in a window and change its load and material while
    /// it runs (needs a build with `--features gui`).
    #[command(after_help = super::cli_examples::GUI)]
    Gui(GuiArgs),
}

/// `sweep` arguments.
#[derive(Debug, Args, Clone)]
pub struct SweepArgs {
    /// The sweep file (TOML).
    pub file: PathBuf,
    /// Members run at once (each gets --threads / jobs threads).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Run only member K (0-based, in the order `--list` shows): one task of a
    /// scheduler's job array.
    #[arg(long)]
    pub member: Option<usize>,
    /// Print a Slurm array batch script running one member per task, and exit.
    #[arg(long)]
    pub emit_slurm: bool,
    /// List the members with their folders and state, and exit.
    #[arg(long)]
    pub list: bool,
    /// Output folder of the sweep (overrides the sweep file's `out`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Override a field of every member, after the sweep file's overrides (repeatable),
    /// e.g. `--set "run={ distance = 3.0 }"` for a shorter variant (use another --out).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Worker threads in all (default: all cores), split among the jobs.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Wall-time limit per task in the Slurm script (HH:MM:SS).
    #[arg(long, default_value = "24:00:00")]
    pub slurm_time: String,
    /// Quiet: no progress line.
    #[arg(short, long)]
    pub quiet: bool,
}

/// `tradeoff` arguments.
#[derive(Debug, Args, Clone)]
pub struct TradeoffArgs {
    /// Sliding scene files (default: the embedded default scene).
    pub scenes: Vec<PathBuf>,
    /// Override a field of every scene and variant, before the variants' own overrides
    /// (repeatable), e.g. `--set sliding.length=0.15`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Random seed (overrides the scenes' `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Sliding distance of every run [L] (overrides `run.*`).
    #[arg(long, conflicts_with = "steps")]
    pub distance: Option<f64>,
    /// Steps of every run (overrides `run.*`; variants then slide different distances:
    /// for quick checks only).
    #[arg(long, value_parser = clap::value_parser!(u64).range(..=i64::MAX as u64))]
    pub steps: Option<u64>,
    /// Run only these variants (comma separated; the reference and the default are
    /// always run), e.g. `--variants dt0.2,mixed`.
    #[arg(long, value_delimiter = ',')]
    pub variants: Vec<String>,
    /// Output folder (default `runs/tradeoff-<time>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Redraw the charts of the comparison in this folder from its tradeoff.csv, and
    /// run nothing.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["scenes", "out"])]
    pub replot: Option<PathBuf>,
    /// Worker threads (default: all cores; use 1 for comparable CPU times).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Quiet: no progress lines.
    #[arg(short, long)]
    pub quiet: bool,
}

/// `calibrate` arguments.
#[derive(Debug, Args, Clone)]
pub struct CalibrateArgs {
    /// Which test.
    #[command(subcommand)]
    pub test: CalibrateTest,
}

/// The calibration tests.
#[derive(Debug, Subcommand, Clone)]
pub enum CalibrateTest {
    /// Uniaxial tension of a periodic packing: E, ν, tensile strength, work of fracture
    /// (default scene: configs/calibration/tension.toml).
    Tension(MaterialTestArgs),
    /// Pure shear of a periodic packing: G and the shear strength τ_m (default scene:
    /// configs/calibration/shear.toml).
    Shear(MaterialTestArgs),
    /// Junction sweep over the size d: plastic flow or wear particle, bracketing d*
    /// (default scene: configs/calibration/junction.toml).
    Junction(JunctionSweepArgs),
}

/// `calibrate tension|shear` arguments.
#[derive(Debug, Args, Clone)]
pub struct MaterialTestArgs {
    /// Scene and overrides (the scene must declare [bulk] and [strain]).
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output folder (default `runs/calibrate-<test>-<scene>-<time>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Quiet: no progress bar.
    #[arg(short, long)]
    pub quiet: bool,
}

/// `calibrate junction` arguments.
#[derive(Debug, Args, Clone)]
pub struct JunctionSweepArgs {
    /// Scene and overrides (the scene must declare [junction]).
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Junction sizes d to test [L], comma separated (default: --factors × d*).
    #[arg(long, value_delimiter = ',')]
    pub sizes: Vec<f64>,
    /// Sizes as multiples of the target d* = 32γE/σ_m², when --sizes is not given.
    #[arg(long, value_delimiter = ',', default_value = "0.5,0.71,1,1.41,2")]
    pub factors: Vec<f64>,
    /// Bisection steps (geometric mean of the bracket) after the sweep.
    #[arg(long, default_value_t = 0)]
    pub refine: u32,
    /// Realisations per size: the junction cut at N x positions of the same packing,
    /// junction.position + k/N of L_x (k = 0…N−1). A size counts as making wear
    /// particles when at least half its realisations do.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=64))]
    pub realisations: u32,
    /// Output folder (default `runs/calibrate-junction-<scene>-<time>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Quiet: no progress bar.
    #[arg(short, long)]
    pub quiet: bool,
}

/// `report` arguments.
#[derive(Debug, Args, Clone)]
pub struct ReportArgs {
    /// The sweep's output folder.
    pub sweep_dir: PathBuf,
    /// Where to write the table and figures (default SWEEP_DIR/report).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `export` arguments.
#[derive(Debug, Args, Clone)]
pub struct ExportArgs {
    /// Scene and overrides (ignored with --checkpoint).
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Export the state in this run folder's checkpoint instead of a freshly built scene.
    #[arg(long)]
    pub checkpoint: Option<PathBuf>,
    /// Output file; `.xyz` writes extended XYZ, anything else a LAMMPS data file.
    #[arg(long)]
    pub out: PathBuf,
}

/// `video` arguments.
#[derive(Debug, Args, Clone)]
pub struct VideoArgs {
    /// The run folder (written with `output.dump_time` or `output.dump_steps`).
    pub run_dir: PathBuf,
    /// The video: FILE.mp4, or a folder for PNG frames (default RUN_DIR/video.mp4).
    #[arg(short, long)]
    pub out: Option<PathBuf>,
    /// Override a field of the run's config, e.g. `--set 'video.crop_y=[0.3,0.7]'`,
    /// `--set video.profile_panel=true`, `--set video.fps=60` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Quiet: no progress bar, only warnings and errors.
    #[arg(short, long)]
    pub quiet: bool,
}

/// `gui` arguments.
#[derive(Debug, Args, Clone, Default)]
pub struct GuiArgs {
    /// The scene, its length, its folder and its Rerun views, as for `run`.
    #[command(flatten)]
    pub target: RunTargetArgs,
    /// Open paused.
    #[arg(long)]
    pub paused: bool,
    /// Close the panel when the run length is reached (for scripts and measurements).
    #[arg(long)]
    pub exit_at_end: bool,
    /// Redraw continuously instead of on new data (to measure the redraw rate).
    #[arg(long)]
    pub continuous_redraw: bool,
}

/// `analyze` arguments; each option overrides the run's `[measurements]` value.
#[derive(Debug, Args, Clone)]
pub struct AnalyzeArgs {
    /// The run folder.
    pub run_dir: PathBuf,
    /// Lower TBL threshold (× v0) (default: the run's `measurements.lower_threshold`).
    #[arg(long)]
    pub lower_threshold: Option<f64>,
    /// Upper TBL threshold (× v0) (default: the run's `measurements.upper_threshold`).
    #[arg(long)]
    pub upper_threshold: Option<f64>,
    /// Frames of the velocity-profile average (default: the run's `measurements.velocity_window`).
    #[arg(long)]
    pub velocity_window: Option<usize>,
    /// Frames of the h_TBL/H moving average (default: the run's `measurements.thickness_window`).
    #[arg(long)]
    pub thickness_window: Option<usize>,
    /// Fraction of the distance left out as transient (default: the run's `measurements.transient_fraction`).
    #[arg(long)]
    pub transient_fraction: Option<f64>,
    /// Large-particle threshold (× H) (default: the run's `measurements.large_particle_fraction`).
    #[arg(long)]
    pub large_particle_fraction: Option<f64>,
    /// Gap density threshold (× ρ0) (default: the run's `measurements.gap_density`).
    #[arg(long)]
    pub gap_density: Option<f64>,
    /// Where to write the summary (default RUN_DIR/summary-analyze.json).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Scene selection and overrides shared by the subcommands.
#[derive(Debug, Args, Clone, Default)]
pub struct SceneArgs {
    /// Scene file (TOML); the embedded default scene when omitted.
    pub scene: Option<PathBuf>,
    /// Override a scene field, e.g. `--set material.strength=0.2` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Random seed (overrides the scene's `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

impl SceneArgs {
    /// Whether a scene file, `--set` or `--seed` was given (refused where a checkpoint
    /// fixes the scene).
    pub fn selects_a_scene(&self) -> bool {
        self.scene.is_some() || !self.set.is_empty() || self.seed.is_some()
    }
}

/// What `run` and `gui` run and where: the scene, its length, its folder, its views.
#[derive(Debug, Args, Clone, Default)]
pub struct RunTargetArgs {
    /// Scene and overrides.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output folder (default `runs/<scene>-<time>`; in the panel, each reset starts a
    /// new one).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Sliding distance to run [L] (overrides `run.*`; the panel pauses there).
    #[arg(long, conflicts_with = "steps")]
    pub distance: Option<f64>,
    /// Number of steps to run (overrides `run.*`; the panel pauses there).
    #[arg(long, value_parser = clap::value_parser!(u64).range(..=i64::MAX as u64))]
    pub steps: Option<u64>,
    /// Live view and recording (Rerun). In the panel, only `--spawn`, `--connect`,
    /// `--save FILE.rrd` or `--stdout` add one; the panel is the only view otherwise.
    #[cfg(feature = "rerun")]
    #[command(flatten)]
    pub viewer: super::viewer::ViewerArgs,
}

/// `run` arguments.
#[derive(Debug, Args, Clone, Default)]
pub struct RunArgs {
    /// The scene, its length, its folder and its views.
    #[command(flatten)]
    pub target: RunTargetArgs,
    /// Quiet: no progress bar, only warnings and errors.
    #[arg(short, long)]
    pub quiet: bool,
    /// Write a checkpoint every so often: steps (`20000`), simulated time (`5t`),
    /// sliding distance (`2.5L`) or wall time (`10min`). A run always writes one when
    /// it ends or is interrupted (Ctrl-C, SIGTERM).
    #[arg(long, value_name = "INTERVAL")]
    pub checkpoint_every: Option<crate::runner::Every>,
    /// Continue the run in RUN_DIR from its checkpoint, bit-identically, appending to
    /// its outputs. `--steps`/`--distance` then set a new total length (from step 0).
    #[arg(long, value_name = "RUN_DIR", conflicts_with = "out")]
    pub resume: Option<PathBuf>,
    /// Render the run to a video while it runs: FILE.mp4 (H.264, needs `ffmpeg` on
    /// PATH; PNG frames beside it without), or a folder for PNG frames. Size, rate,
    /// crop and panels from `[video]` (`--set video.KEY=VALUE`).
    #[arg(long, value_name = "FILE.mp4")]
    pub video: Option<PathBuf>,
}

/// `check` arguments.
#[derive(Debug, Args, Clone)]
pub struct CheckArgs {
    /// Scene files.
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
    /// Override a field in every scene (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// `bench` arguments.
#[derive(Debug, Args, Clone)]
pub struct BenchArgs {
    /// Scene and overrides.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Steps to time (after 50 warm-up steps).
    #[arg(long, default_value_t = 1000)]
    pub steps: u64,
    /// Keep the energy ledger open (as `tradeoff` does), to measure what it costs.
    #[arg(long)]
    pub energy_balance: bool,
    /// Time the state of a run's last checkpoint (`RUN_DIR/checkpoint.bin`, e.g. steady
    /// sliding) instead of the scene's start (the start-up transient). No SCENE, --set or
    /// --seed then.
    #[arg(long, value_name = "RUN_DIR")]
    pub from: Option<std::path::PathBuf>,
    /// Measure the speed-up over one thread instead: alternate blocks of this many
    /// steps between one thread and the pool's threads in this one process, and print
    /// every stage's time per step for both. A shared machine's slow phases, which
    /// change throughput by 2× within minutes, then slow both sides alike. A third
    /// side in the same alternation runs as many independent one-thread copies of the
    /// simulation as there are threads, at once: the host's own ceiling.
    #[arg(long, value_name = "BLOCK", value_parser = clap::value_parser!(u64).range(1..))]
    pub scaling: Option<u64>,
}
