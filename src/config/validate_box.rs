//! Range checks of an explicit scene: a `[box]` with its `[[particle]]` list.

use super::error::{Bounds, Checker};
use super::validate_reach::Reach;
use super::{BoxConfig, ConfigError, ParticleConfig, SceneConfig};

const INF: f64 = f64::INFINITY;

impl SceneConfig {
    /// Checks `[box]` and `[[particle]]`: both given, the box lengths positive, every
    /// particle finite, and each periodic length twice the largest pair's reach.
    pub(super) fn validate_box(&self, c: &Checker, reach: &Reach) -> Result<(), ConfigError> {
        let Some(bx) = &self.domain else {
            return Err(c.conflict("[[particle]] entries need a [box]"));
        };
        if self.particle.is_empty() {
            return Err(c.conflict("[box] needs at least one [[particle]]"));
        }
        for a in 0..3 {
            let key = format!("box.size.{a}");
            c.range(&key, bx.size[a], Bounds::POSITIVE, "L")?;
        }
        for (n, q) in self.particle.iter().enumerate() {
            validate_particle(c, n, q)?;
        }
        self.validate_box_reach(c, bx, reach)
    }

    /// Checks that each periodic axis of the box is at least twice the reach of the
    /// largest pair of the list.
    fn validate_box_reach(
        &self,
        c: &Checker,
        bx: &BoxConfig,
        reach: &Reach,
    ) -> Result<(), ConfigError> {
        let max_r = self.particle.iter().map(|q| q.radius).fold(0.0, f64::max);
        let min_r = self.particle.iter().map(|q| q.radius).fold(INF, f64::min);
        let reach = 2.0 * max_r + reach.law.max_cutoff(min_r, max_r);
        for a in 0..3 {
            if bx.periodic[a] && reach > 0.5 * bx.size[a] {
                return Err(ConfigError::Range {
                    file: c.file.to_string(),
                    key: format!("box.size.{a}"),
                    value: format!("{}", bx.size[a]),
                    accepted: format!("at least {:.4e} L on a periodic axis", 2.0 * reach),
                });
            }
        }
        Ok(())
    }
}

/// Checks the `n`-th `[[particle]]`: a positive radius, a finite position and velocity.
fn validate_particle(c: &Checker, n: usize, q: &ParticleConfig) -> Result<(), ConfigError> {
    c.range(
        &format!("particle.{n}.radius"),
        q.radius,
        Bounds::POSITIVE,
        "L",
    )?;
    let finite = Bounds::open(-INF, INF);
    for a in 0..3 {
        let position = format!("particle.{n}.position.{a}");
        c.range(&position, q.position[a], finite, "L")?;
        let velocity = format!("particle.{n}.velocity.{a}");
        c.range(&velocity, q.velocity[a], finite, "√(E/ρ)")?;
    }
    Ok(())
}
