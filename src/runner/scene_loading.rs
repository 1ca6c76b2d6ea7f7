//! Reading a scene file (or the embedded default scene) with overrides, sized before
//! anything is built.

use super::memory::check_scene_size;
use super::SceneChoice;
use crate::config::SceneConfig;
use anyhow::Context;
use std::path::Path;

impl SceneChoice {
    /// Reads the scene with its overrides and seed ([`load_scene`]).
    pub fn load(&self) -> anyhow::Result<(SceneConfig, String)> {
        load_scene(self.path.as_deref(), &self.set, self.seed)
    }
}

/// Reads a scene file (or the embedded default scene, `path` None) with `overrides`
/// and `seed`; returns the configuration and a name for its source. An absurd size is
/// refused here, with the key that caused it.
pub fn load_scene(
    path: Option<&Path>,
    overrides: &[String],
    seed: Option<u64>,
) -> anyhow::Result<(SceneConfig, String)> {
    let mut all = overrides.to_vec();
    if let Some(s) = seed {
        all.push(format!("seed={s}"));
    }
    let (config, name) = match path {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read scene file {}", p.display()))?;
            let name = p.display().to_string();
            (SceneConfig::parse(&text, &name, &all)?, name)
        }
        None => (
            SceneConfig::default_scene(&all)?,
            "<embedded default scene>".to_string(),
        ),
    };
    check_scene_size(&config, &name)?;
    Ok((config, name))
}
