//! The scene of a calibration test: the scene file given, or the test's embedded one,
//! with the command line's overrides; built with its packing report.

use super::options::SceneOptions;
use crate::config::SceneConfig;
use crate::runner::{build_with_spinner, load_scene, Progress};
use crate::scene::Scene;

/// Loads the scene file, or the embedded `(text, name)` when none is given, with the
/// command line's overrides and then `extra` ones.
pub fn load_calibration_scene(
    args: &SceneOptions,
    embedded: (&str, &str),
    extra: &[String],
) -> anyhow::Result<(SceneConfig, String)> {
    let choice = &args.choice;
    let mut overrides = choice.set.clone();
    overrides.extend_from_slice(extra);
    if choice.path.is_some() {
        return load_scene(choice.path.as_deref(), &overrides, choice.seed);
    }
    if let Some(s) = choice.seed {
        overrides.push(format!("seed={s}"));
    }
    let config = SceneConfig::parse(embedded.0, embedded.1, &overrides)?;
    crate::runner::check_scene_size(&config, embedded.1)?;
    Ok((config, embedded.1.to_string()))
}

/// Builds a scene with cached packings. Says through `progress` what each packing
/// reached (a note) and when one stopped short of its stress tolerance (a warning),
/// with a spinner while a packing is generated.
pub fn build_calibration_scene(
    config: &SceneConfig,
    progress: &dyn Progress,
) -> anyhow::Result<Scene> {
    let (scene, cached) = build_with_spinner(config, progress, &mut |_| {})?;
    for r in &scene.packings {
        progress.note(&format!(
            "packing: {} steps{}, solid fraction {:.4}, coordination {:.2}, mean stress {:+.2e} E",
            r.steps,
            if cached { " (cached)" } else { "" },
            r.fraction,
            r.coordination,
            r.mean_stress
        ));
        if !r.converged {
            progress.warning(&format!(
                "warning: the packing did not reach the stress tolerance {:.1e} E (mean stress {:+.2e} E)",
                config.packing.stress_tolerance, r.mean_stress
            ));
        }
    }
    Ok(scene)
}
