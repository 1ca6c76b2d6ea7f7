//! The interaction reach a scene's material and sizes give, against which its periodic
//! lengths are checked, and the key named as the cause when one is too short.

use super::error::Checker;
use super::{ConfigError, SceneConfig};
use crate::model::PairLaw;

/// The pair law of a scene and its neighbour list's cutoff.
pub(super) struct Reach {
    /// The scene's pair law.
    pub(super) law: PairLaw,
    /// Largest interaction distance centre to centre plus the Verlet skin [L].
    list_cutoff: f64,
    /// The key that sets the cutoff, as `cutoff_cause` words it.
    cause: String,
}

impl Reach {
    /// The scene's reach; fails when its `[material]` makes no material.
    pub(super) fn new(scene: &SceneConfig, c: &Checker) -> Result<Self, ConfigError> {
        let (p, m) = (&scene.particles, &scene.material);
        let d0 = p.diameter;
        // Largest interaction distance centre to centre. The neighbour list holds every
        // periodic image of a pair within reach, and needs only its cutoff (this reach
        // plus the Verlet skin) not to exceed a periodic length, so that the two nearest
        // images along an axis are all that can interact (src/sim/simulation.rs,
        // `list_reach`).
        let material = scene.material().map_err(|e| ConfigError::Range {
            file: c.file.to_string(),
            key: "material".into(),
            value: format!("{m:?}"),
            accepted: e.to_string(),
        })?;
        let law = PairLaw::new(&material);
        let (r_min, r_max) = (0.5 * p.size_min * d0, 0.5 * p.size_max * d0);
        let cut = law.max_cutoff(r_min, r_max);
        let reach = 2.0 * r_max + cut;
        let list_cutoff = reach + scene.integration.skin * d0;
        let cause = scene.cutoff_cause(2.0 * r_max, cut, scene.integration.skin * d0);
        Ok(Reach {
            law,
            list_cutoff,
            cause,
        })
    }

    /// Fails unless the periodic length `len` [L] (of `key`) holds the list's cutoff.
    pub(super) fn periodic_ok(&self, c: &Checker, key: &str, len: f64) -> Result<(), ConfigError> {
        let list_cutoff = self.list_cutoff;
        if list_cutoff <= len + 1e-12 * len {
            return Ok(());
        }
        Err(ConfigError::Range {
            file: c.file.to_string(),
            key: key.to_string(),
            value: super::number(len),
            accepted: format!(
                "at least the neighbour list's cutoff {list_cutoff:.4e} L \
                 (2 r_max + δ_cut + integration.skin × d0), set by {}",
                self.cause
            ),
        })
    }
}

impl SceneConfig {
    /// The key that makes the neighbour list's cutoff what it is, with its value and
    /// the term it sets: the largest of 2 r_max (`particles.diameter` or
    /// `particles.size_max`), δ_cut (the material) and the skin [L].
    fn cutoff_cause(&self, size: f64, cut: f64, skin: f64) -> String {
        let (m, p) = (&self.material, &self.particles);
        if cut >= size && cut >= skin {
            let (key, value) = match (m.critical_length, m.surface_energy) {
                (Some(d), _) => ("material.critical_length", super::number(d)),
                (None, Some(g)) => ("material.surface_energy", super::number(g)),
                (None, None) => ("material.strength", super::number(m.strength)),
            };
            format!("`{key}` = {value} (δ_cut = {cut:.4e} L)", value = value)
        } else if size >= skin {
            let defaults = super::ParticlesConfig::default();
            if p.size_max / defaults.size_max > p.diameter / defaults.diameter {
                format!(
                    "`particles.size_max` = {} (2 r_max = {size:.4e} L)",
                    super::number(p.size_max)
                )
            } else {
                format!(
                    "`particles.diameter` = {} (2 r_max = {size:.4e} L)",
                    super::number(p.diameter)
                )
            }
        } else {
            format!(
                "`integration.skin` = {} (skin = {skin:.4e} L)",
                self.integration.skin
            )
        }
    }
}
