//! `thirdbody run` on a scene (not a resume): load and check the scene, build it
//! (packings from the cache), report the packings, create the run folder with its
//! effective configuration and metadata.

use super::prepared::Prepared;
use super::run_metadata::run_metadata;
use super::{build_with_spinner, load_scene, Progress, RunOptions};
use crate::config::SceneConfig;
use crate::output::RunDir;
use crate::scene::Scene;
use std::time::Instant;

/// A new run of the scene the command line names, ready to step.
pub(super) fn prepare_new(
    args: &RunOptions,
    threads: usize,
    progress: &dyn Progress,
) -> anyhow::Result<Prepared> {
    let (config, source) = load_run_scene(args)?;
    let say = |s: String| progress.note(&s);
    say(format!(
        "thirdbody {}: scene `{}` from {source}, seed {}, {threads} threads",
        env!("CARGO_PKG_VERSION"),
        config.name,
        config.seed
    ));
    let t_build = Instant::now();
    let (scene, cached) = build_traced(&config, progress)?;
    report_packings(&scene, &config, cached, progress)?;
    let dir = create_run_dir(args, &config, &source, &scene, threads, t_build)?;
    say(format!(
        "{} particles, dt = {:.3e}, {} steps, frame every {} steps → {}",
        scene.sim.len(),
        scene.sim.settings.dt,
        scene.run_steps,
        scene.frame_steps,
        dir.path.display()
    ));
    Ok(Prepared {
        config,
        sim: scene.sim,
        kind: scene.kind,
        run_steps: scene.run_steps,
        frame_steps: scene.frame_steps,
        dir,
        recorder_state: None,
        checkpoint_every: args.checkpoint_every,
    })
}

/// The scene of a new run with the run length asked for; a material test is refused
/// (it has its own command).
fn load_run_scene(args: &RunOptions) -> anyhow::Result<(SceneConfig, String)> {
    let mut overrides = args.scene.set.clone();
    if let Some(d) = args.distance {
        overrides.push(format!("run = {{ distance = {d:?} }}"));
    }
    if let Some(s) = args.steps {
        overrides.push(format!("run = {{ steps = {s} }}"));
    }
    let (config, source) = load_scene(args.scene.path.as_deref(), &overrides, args.scene.seed)?;
    if let Some(s) = &config.strain {
        anyhow::bail!(
            "{source}: a material test ([strain]) deforms its box as it runs: use `thirdbody calibrate {}`",
            s.test.as_str()
        );
    }
    Ok((config, source))
}

/// Builds the scene (packings from the cache) with a spinner while packings are
/// generated; says whether they came from the cache.
fn build_traced(config: &SceneConfig, progress: &dyn Progress) -> anyhow::Result<(Scene, bool)> {
    let trace = std::env::var_os("THIRDBODY_TRACE_PACKING").is_some();
    build_with_spinner(config, progress, &mut |p| {
        if trace {
            progress.note(&format!(
                "packing stage {} step {} fraction {:.4} KE {:.3e} stress diag {:+.2e} {:+.2e} {:+.2e}",
                p.stage, p.steps, p.fraction, p.kinetic_energy,
                p.stress_diagonal[0], p.stress_diagonal[1], p.stress_diagonal[2]
            ));
        }
    })
}

/// Reports each packing (steps, fraction, coordination, stress) and warns of packings
/// that did not converge and of large pairs.
fn report_packings(
    scene: &Scene,
    config: &SceneConfig,
    cached: bool,
    progress: &dyn Progress,
) -> anyhow::Result<()> {
    let say = |s: String| progress.note(&s);
    for (k, r) in scene.packings.iter().enumerate() {
        say(format!(
            "packing {k}: {} steps{}, solid fraction {:.4}, coordination {:.2} (contacts {:.2}), mean stress {:+.2e} E",
            r.steps,
            if cached { " (cached)" } else { "" },
            r.fraction,
            r.coordination,
            r.contact_coordination,
            r.mean_stress
        ));
        say(format!(
            "  stress tensor [E]: [{:+.2e} {:+.2e} {:+.2e}; {:+.2e} {:+.2e} {:+.2e}; {:+.2e} {:+.2e} {:+.2e}]",
            r.stress[0][0], r.stress[0][1], r.stress[0][2],
            r.stress[1][0], r.stress[1][1], r.stress[1][2],
            r.stress[2][0], r.stress[2][1], r.stress[2][2]
        ));
        if !r.converged {
            progress.warning(&format!(
                "warning: packing {k} did not reach the stress tolerance {:.1e} E within {} steps (mean stress {:+.2e} E)",
                config.packing.stress_tolerance, config.packing.max_steps, r.mean_stress
            ));
        }
    }
    if scene.large_pair_fraction > 0.0 {
        progress.warning(&format!(
            "warning: {:.1}% of size pairs exceed d_m = {:.3e} L; large-pair rule `{}` applies",
            100.0 * scene.large_pair_fraction,
            config.material()?.max_pair_diameter(),
            config.material.large_pair_rule.as_str()
        ));
    }
    Ok(())
}

/// Creates the run folder with the effective configuration and `run.json`.
fn create_run_dir(
    args: &RunOptions,
    config: &SceneConfig,
    source: &str,
    scene: &Scene,
    threads: usize,
    t_build: Instant,
) -> anyhow::Result<RunDir> {
    let command_line = &args.command_line;
    let dir = RunDir::create(args.out.as_deref(), &config.name)?;
    dir.write("config.toml", &config.to_toml())?;
    let mut meta = run_metadata(command_line, source, config, scene, threads);
    meta.insert(
        "setup_seconds".into(),
        t_build.elapsed().as_secs_f64().into(),
    );
    meta.insert(
        "packings".into(),
        scene
            .packings
            .iter()
            .map(|r| {
                serde_json::json!({
                    "steps": r.steps, "fraction": r.fraction, "coordination": r.coordination,
                    "contact_coordination": r.contact_coordination, "mean_stress": r.mean_stress,
                    "stress": r.stress, "converged": r.converged,
                })
            })
            .collect::<Vec<_>>()
            .into(),
    );
    dir.write("run.json", &serde_json::to_string_pretty(&meta)?)?;
    // A folder reused for a new run: an old checkpoint must not be resumed by mistake.
    let _ = std::fs::remove_file(dir.file(super::checkpoint_file::CHECKPOINT_FILE));
    Ok(dir)
}
