//! What a scene will take before it is built: its particle count, the memory of the
//! particles and their neighbour list, and its step counts. Every count is checked to
//! be a finite number that fits, then against the scene's `[limits]` and a memory limit
//! the caller knows (the machine's), so an absurd size is refused, with the key that
//! made it, before anything is allocated.

use super::size_error::{count, main_cause, Cause, SizeError};
use super::step_counts::run_length;
use super::{
    dump_steps_checked, packing_specs, radius_bounds, run_and_frame_steps, scene_time_step,
    size_distribution, SceneError,
};
use crate::config::{number, SceneConfig};
use crate::model::PairLaw;
use rand::SeedableRng;

/// Memory of one particle besides its neighbour-list entries \[bytes\]: its state (109 B
/// in `Particles`), the list's offsets and built positions (28 B), the cell sort, the
/// frame copies on their way to the recorder and the measurements' per-particle
/// arrays, and a packing of the same size while the scene is built. Measured
/// (2026-12-22, `/usr/bin/time -v`, 2 threads, 2000 steps with the packing generated
/// and the .rrd recorded): the default scene at `sliding.length` = 0.4 and 1.6 (5510
/// and 22164 particles) peaked at 30.6 and 68.6 MB, 2.33 kB per added particle; this
/// constant and the 11.4 list entries of 28 B of the default scene's full 2022 law
/// estimate 2.37 kB.
pub const BYTES_PER_PARTICLE: f64 = 2048.0;

/// Memory of one neighbour-list entry \[bytes\]: the packed partner and image (u32); the
/// full 2022 law adds its tangential history (24 B more).
pub const BYTES_PER_LIST_ENTRY: f64 = 4.0;

/// Tangential history per list entry under the full 2022 law (ν < 0.25) [bytes].
const TANGENTIAL_BYTES_PER_ENTRY: f64 = 24.0;

/// Radii drawn to estimate the mean particle volume [-].
const VOLUME_SAMPLES: usize = 4000;

/// A memory limit and where it comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct MemoryLimit {
    /// The limit \[bytes\].
    pub bytes: f64,
    /// What it is, for messages ("the 12.3 GB of available memory (MemAvailable …)").
    pub source: String,
}

/// The estimated size of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Footprint {
    /// Particles (estimated from the target solid fraction for packings) [-].
    pub particles: u64,
    /// Neighbour-list entries per particle (a half list) [-].
    pub list_entries: f64,
    /// Estimated memory \[bytes\].
    pub bytes: f64,
    /// Steps of the run [-].
    pub run_steps: u64,
    /// Steps between frames [-].
    pub frame_steps: u64,
    /// Memory of one list entry [bytes].
    bytes_per_entry: f64,
    /// The key that sets the particle count furthest from its default.
    particle_cause: Option<Cause>,
    /// The key that sets the run length furthest from its default.
    step_cause: Cause,
    /// How the particle count follows from the keys, for messages.
    recipe: String,
}

/// Bytes as messages show them ("3.5 GB").
fn bytes_text(b: f64) -> String {
    if b >= 1e12 {
        format!("{} TB", number_short(b / 1e12))
    } else if b >= 1e9 {
        format!("{} GB", number_short(b / 1e9))
    } else {
        format!("{} MB", number_short(b / 1e6))
    }
}

fn number_short(x: f64) -> String {
    if x.is_finite() && x < 1e6 {
        format!("{x:.1}")
    } else {
        format!("{x:.2e}")
    }
}

impl Footprint {
    /// Estimates the sizes of `config` without building anything. Refused when a count
    /// (particles, steps) is not finite or above 2^53.
    pub fn of(config: &SceneConfig) -> Result<Footprint, SceneError> {
        let material = config.material()?;
        let law = PairLaw::new(&material);
        let dt = scene_time_step(config)?;
        let (run_steps, frame_steps) = run_and_frame_steps(config, dt)?;
        dump_steps_checked(config, dt)?;
        let step_cause = main_cause(&run_length(config, dt).1).clone();
        let d0 = config.particles.diameter;
        let (r_min, r_max) = radius_bounds(config);
        let cutoff = 2.0 * r_max + law.max_cutoff(r_min, r_max) + config.integration.skin * d0;
        let (particles, list_entries, particle_cause, recipe) = if config.particle.is_empty() {
            let sizes = size_distribution(config);
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(config.seed);
            let mean_volume = (0..VOLUME_SAMPLES)
                .map(|_| {
                    let r = 0.5 * sizes.sample(&mut rng);
                    4.0 / 3.0 * std::f64::consts::PI * r * r * r
                })
                .sum::<f64>()
                / VOLUME_SAMPLES as f64;
            let (causes, recipe) = particle_causes(config);
            let mut total: u64 = 0;
            for s in packing_specs(config)? {
                let n = s.fraction * s.lengths.x * s.lengths.y * s.lengths.z / mean_volume;
                let n = count(n.round(), "particles", &causes)?;
                total = total
                    .checked_add(n)
                    .ok_or_else(|| too_many(&causes, "particles"))?;
            }
            // Half list: the partners within the cutoff, over two.
            let density = config.packing.fraction / mean_volume;
            let entries = 0.5 * density * 4.0 / 3.0 * std::f64::consts::PI * cutoff.powi(3);
            let cause = main_cause(&causes).clone();
            (total, entries.min(total as f64), Some(cause), recipe)
        } else {
            let n = config.particle.len() as u64;
            (n, 0.5 * n as f64, None, format!("{n} [[particle]] entries"))
        };
        let per_entry = BYTES_PER_LIST_ENTRY
            + if material.is_tangential() {
                TANGENTIAL_BYTES_PER_ENTRY
            } else {
                0.0
            };
        let bytes = particles as f64 * (BYTES_PER_PARTICLE + list_entries * per_entry);
        Ok(Footprint {
            particles,
            list_entries,
            bytes,
            bytes_per_entry: per_entry,
            run_steps,
            frame_steps,
            particle_cause,
            step_cause,
            recipe,
        })
    }

    /// Checks the estimate against `[limits]`, and the memory against
    /// `limits.max_memory` or else `memory` (the machine's; None: unchecked).
    pub fn check(
        &self,
        config: &SceneConfig,
        memory: Option<&MemoryLimit>,
    ) -> Result<(), SizeError> {
        let limits = &config.limits;
        // The key that grew the count past its default; a limit lowered below a scene
        // of default sizes is named itself (`limit` = its key and value).
        let blame = |limit: Option<(&str, String)>, gives: String, above: String| match (
            &self.particle_cause,
            limit,
        ) {
            (Some(c), Some((key, value))) if c.ratio <= 1.0 => {
                SizeError::new(key, value, format!("is below {gives}"))
            }
            (Some(c), _) => SizeError::new(
                c.key,
                number(c.value),
                format!("gives {gives}, above {above}"),
            ),
            (None, _) => SizeError::new(
                "[[particle]]",
                format!("{} entries", self.particles),
                format!("give {gives}, above {above}"),
            ),
        };
        if self.particles > limits.max_particles {
            let value = limits.max_particles.to_string();
            return Err(blame(
                Some(("limits.max_particles", value.clone())),
                format!(
                    "an estimated {} particles ({}, needing {})",
                    self.particles,
                    self.recipe,
                    bytes_text(self.bytes)
                ),
                format!("limits.max_particles = {value}"),
            ));
        }
        let configured = limits.max_memory.map(|b| MemoryLimit {
            bytes: b,
            source: format!("limits.max_memory = {}", number(b)),
        });
        if let Some(limit) = configured.as_ref().or(memory) {
            if self.bytes > limit.bytes {
                let key = limits.max_memory.map(|b| ("limits.max_memory", number(b)));
                return Err(blame(
                    key,
                    format!(
                        "an estimated {} particles ({}) needing {} ({} B each and {:.1} \
                         neighbour-list entries of {} B)",
                        self.particles,
                        self.recipe,
                        bytes_text(self.bytes),
                        BYTES_PER_PARTICLE,
                        self.list_entries,
                        self.bytes_per_entry
                    ),
                    limit.source.clone(),
                ));
            }
        }
        if self.run_steps > limits.max_steps {
            let c = &self.step_cause;
            let gives = format!("{} steps of the run", self.run_steps);
            return Err(if c.ratio <= 1.0 {
                SizeError::new(
                    "limits.max_steps",
                    limits.max_steps,
                    format!("is below the run's {gives}"),
                )
            } else {
                SizeError::new(
                    c.key,
                    number(c.value),
                    format!(
                        "gives {gives}, above limits.max_steps = {}",
                        limits.max_steps
                    ),
                )
            });
        }
        Ok(())
    }
}

/// The error of a total that overflows.
fn too_many(causes: &[Cause], what: &str) -> SizeError {
    let c = main_cause(causes);
    SizeError::new(
        c.key,
        number(c.value),
        format!("gives more {what} than 2^64"),
    )
}

/// The keys that set the particle count of a generated scene (each against its
/// default), and the recipe of the count for messages.
fn particle_causes(config: &SceneConfig) -> (Vec<Cause>, String) {
    let d0 = config.particles.diameter;
    let mut causes = vec![Cause::shrinks(
        "particles.diameter",
        d0,
        crate::config::ParticlesConfig::default().diameter,
        3,
    )];
    let mut box_keys: Vec<(&'static str, f64, f64)> = Vec::new();
    if let Some(s) = &config.sliding {
        box_keys = vec![
            ("sliding.length", s.length, 1.0),
            ("sliding.height", s.height, 1.0),
            ("sliding.thickness", s.thickness, 0.03),
        ];
    } else if let Some(j) = &config.junction {
        box_keys = vec![
            ("junction.length", j.length, 0.6),
            ("junction.height", j.height, 0.4),
            ("junction.thickness", j.thickness, 0.03),
        ];
    } else if let Some(b) = &config.bulk {
        box_keys = vec![
            ("bulk.size.0", b.size[0], 0.1),
            ("bulk.size.1", b.size[1], 0.1),
            ("bulk.size.2", b.size[2], 0.1),
        ];
    }
    for &(key, value, default) in &box_keys {
        causes.insert(causes.len() - 1, Cause::grows(key, value, default));
    }
    let volume = box_keys
        .iter()
        .map(|(k, v, _)| format!("{k} {}", number(*v)))
        .collect::<Vec<_>>()
        .join(" × ");
    let recipe = format!(
        "{volume} L³ at solid fraction {} of particles of d0 = {} L",
        config.packing.fraction,
        number(d0)
    );
    (causes, recipe)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn footprint(set: &[&str]) -> Result<Footprint, SceneError> {
        let sets: Vec<String> = set.iter().map(|s| s.to_string()).collect();
        Footprint::of(&SceneConfig::default_scene(&sets).expect("valid scene"))
    }

    #[test]
    fn the_default_scene_fits_and_its_count_scales_with_the_box() {
        let f = footprint(&[]).unwrap();
        // 0.64 × 0.4 × 0.4 × 0.03 L³ over ⟨v⟩ = (π/6) d0³ e^(7.5 σ²) of the untruncated
        // log-normal (mode d0, σ = 0.09832 of ln d for a 0.1 d0 spread) ≈ 5.63e-7 L³.
        // Within 3%: the cut at 1.25 d0 drops the largest 1.5% of the draws (−1.4% of
        // the mean volume) and 4000 draws leave 0.5% of noise.
        let sigma: f64 = 0.09832;
        let mean_volume = std::f64::consts::PI / 6.0 * 1e-6 * (7.5 * sigma * sigma).exp();
        let expected = 0.64 * 0.4 * 0.4 * 0.03 / mean_volume;
        assert!(
            (f.particles as f64 / expected - 1.0).abs() < 0.03,
            "{expected} {f:?}"
        );
        f.check(&SceneConfig::default_scene(&[]).unwrap(), None)
            .unwrap();
        let twice = footprint(&["sliding.height=0.8"]).unwrap();
        let ratio = twice.particles as f64 / f.particles as f64;
        assert!((ratio - 2.0).abs() < 1e-3, "{ratio}");
    }

    #[test]
    fn absurd_sizes_are_refused_with_their_key() {
        for (key, value) in [
            ("sliding.height", "1e300"),
            ("sliding.thickness", "1e30"),
            ("sliding.length", "1e6"),
            ("particles.diameter", "1e-5"),
        ] {
            let set = format!("{key}={value}");
            let config = SceneConfig::default_scene(std::slice::from_ref(&set)).unwrap();
            let refused = match Footprint::of(&config) {
                Err(e) => e.to_string(),
                Ok(f) => f.check(&config, None).unwrap_err().to_string(),
            };
            assert!(
                refused.contains(&format!("`{key}` = {value}")),
                "{set}: {refused}"
            );
        }
        let e = footprint(&["run.distance=1e300"]).unwrap_err().to_string();
        assert!(e.contains("`run.distance` = 1e300"), "{e}");
    }

    #[test]
    fn memory_beyond_the_limit_is_refused() {
        let config = SceneConfig::default_scene(&[]).unwrap();
        let f = Footprint::of(&config).unwrap();
        let small = MemoryLimit {
            bytes: 0.5 * f.bytes,
            source: "half of it".into(),
        };
        let e = f.check(&config, Some(&small)).unwrap_err().to_string();
        assert!(e.contains("above half of it"), "{e}");
        f.check(
            &config,
            Some(&MemoryLimit {
                bytes: 2.0 * f.bytes,
                ..small
            }),
        )
        .unwrap();
        let set = ["limits.max_memory=1e3".to_string()];
        let capped = SceneConfig::default_scene(&set).unwrap();
        let e = f.check(&capped, None).unwrap_err().to_string();
        assert!(
            e.starts_with("`limits.max_memory` = 1000 is below an estimated"),
            "{e}"
        );
        // A scene grown past its default names the key that grew it.
        let set = ["limits.max_memory=1e9", "sliding.height=200"].map(String::from);
        let grown = SceneConfig::default_scene(&set).unwrap();
        let e = Footprint::of(&grown)
            .unwrap()
            .check(&grown, None)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("`sliding.height` = 200 gives an estimated")
                && e.ends_with("above limits.max_memory = 1e9"),
            "{e}"
        );
    }
}
