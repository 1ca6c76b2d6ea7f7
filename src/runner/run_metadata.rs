//! `run.json`: what produced a run folder (program, version, command line, scene source,
//! seed, threads, start time) and the derived quantities of its scene.

use crate::config::SceneConfig;
use crate::output::timestamp;
use crate::scene::Scene;

/// The fields of `run.json` every run folder has, `run` and the panel alike; callers
/// add their own (`setup_seconds`, `packings`, `panel`) to the returned object.
pub fn run_metadata(
    command_line: &str,
    source: &str,
    config: &SceneConfig,
    scene: &Scene,
    threads: usize,
) -> serde_json::Map<String, serde_json::Value> {
    let meta = serde_json::json!({
        "program": "thirdbody",
        "version": env!("CARGO_PKG_VERSION"),
        "command_line": command_line,
        "scene_source": source,
        "seed": config.seed,
        "threads": threads,
        "started": timestamp(),
        "particles": scene.sim.len(),
        "dt": scene.sim.settings.dt,
        "run_steps": scene.run_steps,
        "frame_steps": scene.frame_steps,
        "large_pair_fraction": scene.large_pair_fraction,
    });
    match meta {
        serde_json::Value::Object(map) => map,
        _ => unreachable!("a JSON object literal"),
    }
}
