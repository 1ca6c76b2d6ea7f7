//! The command line's arguments as the library's typed options (the studies', and the
//! runner's for `check` and `export`): field by field, the flattened scene arguments
//! included.

use super::cli::*;
use super::run_command::scene_choice;
use crate::runner::{CheckOptions, ExportOptions};
use crate::study::*;

impl From<&SceneArgs> for SceneOptions {
    fn from(a: &SceneArgs) -> Self {
        SceneOptions {
            choice: super::run_command::scene_choice(a),
            threads: a.threads,
        }
    }
}

impl From<&MaterialTestArgs> for MaterialTestOptions {
    fn from(a: &MaterialTestArgs) -> Self {
        MaterialTestOptions {
            scene: SceneOptions::from(&a.scene),
            out: a.out.clone(),
        }
    }
}

impl From<&JunctionSweepArgs> for JunctionSweepOptions {
    fn from(a: &JunctionSweepArgs) -> Self {
        JunctionSweepOptions {
            scene: SceneOptions::from(&a.scene),
            sizes: a.sizes.clone(),
            factors: a.factors.clone(),
            refine: a.refine,
            realisations: a.realisations,
            out: a.out.clone(),
        }
    }
}

impl From<&SweepArgs> for SweepOptions {
    fn from(a: &SweepArgs) -> Self {
        SweepOptions {
            file: a.file.clone(),
            jobs: a.jobs,
            member: a.member,
            emit_slurm: a.emit_slurm,
            list: a.list,
            out: a.out.clone(),
            set: a.set.clone(),
            threads: a.threads,
            slurm_time: a.slurm_time.clone(),
        }
    }
}

impl From<&TradeoffArgs> for TradeoffOptions {
    fn from(a: &TradeoffArgs) -> Self {
        TradeoffOptions {
            scenes: a.scenes.clone(),
            set: a.set.clone(),
            seed: a.seed,
            distance: a.distance,
            steps: a.steps,
            variants: a.variants.clone(),
            out: a.out.clone(),
            replot: a.replot.clone(),
            threads: a.threads,
        }
    }
}

impl From<&ReportArgs> for ReportOptions {
    fn from(a: &ReportArgs) -> Self {
        ReportOptions {
            sweep_dir: a.sweep_dir.clone(),
            out: a.out.clone(),
        }
    }
}

impl From<&AnalyzeArgs> for AnalyzeOptions {
    fn from(a: &AnalyzeArgs) -> Self {
        AnalyzeOptions {
            run_dir: a.run_dir.clone(),
            lower_threshold: a.lower_threshold,
            upper_threshold: a.upper_threshold,
            velocity_window: a.velocity_window,
            thickness_window: a.thickness_window,
            transient_fraction: a.transient_fraction,
            large_particle_fraction: a.large_particle_fraction,
            gap_density: a.gap_density,
            out: a.out.clone(),
        }
    }
}

impl From<&BenchArgs> for BenchOptions {
    fn from(a: &BenchArgs) -> Self {
        BenchOptions {
            scene: SceneOptions::from(&a.scene),
            steps: a.steps,
            energy_balance: a.energy_balance,
            from: a.from.clone(),
            scaling: a.scaling,
        }
    }
}

impl From<&VideoArgs> for VideoOptions {
    fn from(a: &VideoArgs) -> Self {
        VideoOptions {
            run_dir: a.run_dir.clone(),
            out: a.out.clone(),
            set: a.set.clone(),
        }
    }
}

impl From<&CheckArgs> for CheckOptions {
    fn from(a: &CheckArgs) -> Self {
        CheckOptions {
            scenes: a.scenes.clone(),
            set: a.set.clone(),
        }
    }
}

impl From<&ExportArgs> for ExportOptions {
    fn from(a: &ExportArgs) -> Self {
        ExportOptions {
            scene: scene_choice(&a.scene),
            checkpoint: a.checkpoint.clone(),
            out: a.out.clone(),
        }
    }
}
