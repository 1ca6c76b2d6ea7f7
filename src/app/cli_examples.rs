//! The examples at the end of each subcommand's `--help`. They agree with the README's
//! commands (`tests/cli_help.rs` checks that every subcommand has some, and that each
//! example names its subcommand).

/// `thirdbody --help`.
pub const TOP: &str = "\
Examples:
  thirdbody                                          # `run` on the embedded default scene (1 L)
  thirdbody run configs/regimes/mixed.toml --distance 1
  thirdbody help run                                 # every option of a subcommand

Units are the paper's (E = ρ = L = 1). The README has a five-minute tour; docs/ has the rest.";

/// `thirdbody run --help`.
pub const RUN: &str = "\
Examples:
  thirdbody run                                             # the embedded default scene, 1 L
  thirdbody run configs/regimes/mixed.toml --distance 1     # the paper's system, live in the viewer
  thirdbody run --set sliding.pressure=0.02 --headless --out runs/p0.02
  thirdbody run --video default.mp4                         # rendered to an MP4 as it runs
  thirdbody run --resume runs/mixed-<time> --distance 5     # continue bit-identically

Defaults: the scene's run length (`run.distance`, `run.steps` or `run.time`), all cores,
a viewer if one can be shown (else runs/<scene>-<time>/recording.rrd), a checkpoint at
the end and on Ctrl-C.";

/// `thirdbody check --help`.
pub const CHECK: &str = "\
Examples:
  thirdbody check configs/paper/p0.01-dstar0.1-sigma0.1.toml
  thirdbody check configs/regimes/*.toml --set material.poisson_ratio=0.2

Nothing runs: the quantities come from each scene's own values and the defaults of the
keys it leaves out (the wall time estimated at a nominal throughput).";

/// `thirdbody bench --help`.
pub const BENCH: &str = "\
Examples:
  thirdbody bench configs/paper/p0.01-dstar0.1-sigma0.1.toml --steps 2000 --threads 2
  thirdbody bench --from runs/mixed-<time> --steps 3000       # steady sliding from a checkpoint
  thirdbody bench configs/paper/p0.01-dstar0.1-sigma0.1.toml --scaling 100 --threads 2";

/// `thirdbody analyze --help`.
pub const ANALYZE: &str = "\
Examples:
  thirdbody analyze runs/mixed-<time>
  thirdbody analyze runs/mixed-<time> --large-particle-fraction 1 --out summary-all.json

Defaults: every threshold and window is the run's own `[measurements]` value.";

/// `thirdbody calibrate --help`.
pub const CALIBRATE: &str = "\
Examples:
  thirdbody calibrate tension                          # configs/calibration/tension.toml
  thirdbody calibrate shear --set material.poisson_ratio=0.2
  thirdbody calibrate junction --factors 1,2,3,4 --realisations 3";

/// `thirdbody sweep --help`.
pub const SWEEP: &str = "\
Examples:
  thirdbody sweep configs/paper/sweep-small.toml --jobs 2 --threads 2
  thirdbody sweep configs/paper/sweep-small.toml --list
  thirdbody sweep configs/paper/sweep.toml --emit-slurm --slurm-time 48:00:00 > sweep.sh";

/// `thirdbody report --help`.
pub const REPORT: &str = "\
Examples:
  thirdbody report runs/sweep-paper-small             # table and figures in runs/sweep-paper-small/report";

/// `thirdbody export --help`.
pub const EXPORT: &str = "\
Examples:
  thirdbody export configs/paper/p0.01-dstar0.1-sigma0.1.toml --out paper.data   # LAMMPS data
  thirdbody export --checkpoint runs/mixed-<time> --out state.xyz                  # extended XYZ";

/// `thirdbody tradeoff --help`.
pub const TRADEOFF: &str = "\
Examples:
  thirdbody tradeoff --set sliding.length=0.15 --set sliding.height=0.15 --distance 6 --threads 1
  thirdbody tradeoff --variants dt0.2,skin0.5 --distance 2
  thirdbody tradeoff --replot runs/tradeoff-<time>

Defaults: the embedded default scene, the scene's run length, all cores, every variant.";

/// `thirdbody video --help`.
pub const VIDEO: &str = "\
Examples:
  thirdbody video runs/mixed-<time>                                   # runs/mixed-<time>/video.mp4
  thirdbody video runs/mixed-<time> -o interface.mp4 --set 'video.crop_y=[0.4,0.6]'
  thirdbody video runs/mixed-<time> -o frames/ --set video.profile_panel=true   # PNG frames

The run must have written dumps: `thirdbody run ... --set output.dump_time=0.5`.";

/// `thirdbody gui --help`.
pub const GUI: &str = "\
Examples:
  thirdbody gui configs/regimes/mixed.toml --set output.frame_steps=200
  thirdbody gui --paused --spawn                    # also stream to the Rerun viewer

Needs a build with `--features gui`, an X11 display and OpenGL (Mesa's llvmpipe works).";
