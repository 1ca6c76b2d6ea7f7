//! Building a scene with packings from the cache in its default location: the one way
//! `run`, `export`, `bench` and the calibration tests build theirs, with the cache's
//! warnings handed to the caller's [`Progress`].

use super::{PackingCache, Progress};
use crate::config::SceneConfig;
use crate::scene::{build_scene, PackingProgress, Scene};

/// Builds `config`'s scene, its packings from the cache (generated and saved when
/// missing), `on_packing` called with each generation's progress; says whether a
/// packing came from the cache. The cache's warnings go to `progress`, also when the
/// build fails.
pub fn build_cached(
    config: &SceneConfig,
    on_packing: &mut dyn FnMut(PackingProgress),
    progress: &dyn Progress,
) -> anyhow::Result<(Scene, bool)> {
    let mut cache = PackingCache::default_location();
    let scene = build_scene(config, &mut cache, on_packing);
    cache.report_warnings(progress);
    Ok((scene?, cache.hits > 0))
}

/// [`build_cached`] with `progress`'s spinner showing each generation's progress
/// ([`PackingProgress::line`]); `also` sees every report too.
pub fn build_with_spinner(
    config: &SceneConfig,
    progress: &dyn Progress,
    also: &mut dyn FnMut(&PackingProgress),
) -> anyhow::Result<(Scene, bool)> {
    let spinner = progress.spinner();
    let mut on_packing = |p: PackingProgress| {
        also(&p);
        spinner.set_message(p.line());
        spinner.tick();
    };
    let built = build_cached(config, &mut on_packing, progress);
    spinner.finish_and_clear();
    built
}
