//! Range checks of a parsed scene.

use super::error::{Bounds, Checker};
use super::{ConfigError, SceneConfig, SCENE_VERSION};
use crate::model::{Material, PairLaw};

const INF: f64 = f64::INFINITY;

impl SceneConfig {
    /// Checks every value against its accepted range and the parts against each other.
    pub fn validate(&self, file: &str) -> Result<(), ConfigError> {
        let c = Checker { file };
        if self.version != SCENE_VERSION {
            return Err(ConfigError::Range {
                file: file.to_string(),
                key: "version".into(),
                value: self.version.to_string(),
                accepted: format!("{SCENE_VERSION}"),
            });
        }
        let m = &self.material;
        c.range("material.strength", m.strength, Bounds::open(0.0, 1.0), "E")?;
        if let Some(g) = m.surface_energy {
            c.range("material.surface_energy", g, Bounds::open(0.0, INF), "E·L")?;
        }
        if let Some(d) = m.critical_length {
            c.range("material.critical_length", d, Bounds::open(0.0, INF), "L")?;
        }
        if m.surface_energy.is_some() && m.critical_length.is_some() {
            return Err(c.conflict(
                "give either material.surface_energy or material.critical_length, not both",
            ));
        }
        c.range(
            "material.restitution",
            m.restitution,
            Bounds::closed(0.0, 1.0),
            "",
        )?;
        c.range(
            "material.poisson_ratio",
            m.poisson_ratio,
            Bounds::closed(0.0, crate::model::NORMAL_ONLY_POISSON_RATIO),
            "(0.25: the normal-only law)",
        )?;
        if let Some(t) = m.shear_strength {
            c.range("material.shear_strength", t, Bounds::open(0.0, INF), "E")?;
        }
        if m.poisson_ratio < crate::model::NORMAL_ONLY_POISSON_RATIO
            && self.integration.precision == crate::sim::Precision::Mixed
        {
            return Err(c.conflict(
                "integration.precision = \"mixed\" is not available with the tangential law (material.poisson_ratio < 0.25): its kernel runs in f64",
            ));
        }

        let p = &self.particles;
        c.range(
            "particles.diameter",
            p.diameter,
            Bounds::open(0.0, INF),
            "L",
        )?;
        c.range(
            "particles.size_std",
            p.size_std,
            Bounds::closed_open(0.0, 0.5),
            "× d0",
        )?;
        c.range(
            "particles.size_min",
            p.size_min,
            Bounds::open_closed(0.0, 1.0),
            "× d0",
        )?;
        c.range(
            "particles.size_max",
            p.size_max,
            Bounds::closed_open(1.0, INF),
            "× d0",
        )?;
        if p.size_std > 0.0 && p.size_max - p.size_min < 0.1 * p.size_std {
            // Diameters are drawn by rejection outside [size_min, size_max] d0: a window
            // much narrower than the spread rejects nearly every draw (none at all when
            // it is one point), and generating the packing never ends.
            return Err(ConfigError::Range {
                file: file.to_string(),
                key: "particles.size_max".into(),
                value: format!("{}", p.size_max),
                accepted: format!(
                    "at least particles.size_min + 0.1 × particles.size_std = {} × d0 \
                     (give particles.size_std = 0 for equal sizes)",
                    p.size_min + 0.1 * p.size_std
                ),
            });
        }
        c.range("particles.density", p.density, Bounds::open(0.0, INF), "ρ")?;

        let i = &self.integration;
        c.range(
            "integration.dt_factor",
            i.dt_factor,
            Bounds::open_closed(0.0, 2.0),
            "",
        )?;
        c.range(
            "integration.skin",
            i.skin,
            Bounds::open_closed(0.0, 5.0),
            "× d0",
        )?;
        c.range(
            "integration.max_step_displacement",
            i.max_step_displacement,
            Bounds::open_closed(0.0, 1.0),
            "× d0",
        )?;

        let k = &self.packing;
        c.range(
            "packing.fraction",
            k.fraction,
            Bounds::open_closed(0.0, 0.74),
            "",
        )?;
        c.range(
            "packing.insertion_fraction",
            k.insertion_fraction,
            Bounds::open_closed(0.0, k.fraction),
            "(up to packing.fraction)",
        )?;
        c.range(
            "packing.stress_tolerance",
            k.stress_tolerance,
            Bounds::open(0.0, INF),
            "E",
        )?;
        c.at_least("packing.max_steps", k.max_steps, 1)?;
        c.range(
            "packing.dt_factor",
            k.dt_factor,
            Bounds::open_closed(0.0, 0.5),
            "",
        )?;

        let r = &self.run;
        let given = [r.distance.is_some(), r.steps.is_some(), r.time.is_some()];
        if given.iter().filter(|&&g| g).count() > 1 {
            return Err(c.conflict("give at most one of run.distance, run.steps, run.time"));
        }
        if let Some(d) = r.distance {
            c.range("run.distance", d, Bounds::open(0.0, INF), "L")?;
            if self.sliding.is_none() {
                return Err(c.conflict("run.distance needs a [sliding] scene"));
            }
        }
        if let Some(t) = r.time {
            c.range("run.time", t, Bounds::open(0.0, INF), "L/√(E/ρ)")?;
        }
        if let Some(s) = r.steps {
            c.at_least("run.steps", s, 1)?;
        }
        c.range(
            "output.frame_time",
            self.output.frame_time,
            Bounds::open(0.0, INF),
            "L/√(E/ρ)",
        )?;
        if let Some(s) = self.output.frame_steps {
            c.at_least("output.frame_steps", s, 1)?;
        }
        if let Some(t) = self.output.dump_time {
            c.range("output.dump_time", t, Bounds::open(0.0, INF), "L/√(E/ρ)")?;
        }
        if let Some(s) = self.output.dump_steps {
            c.at_least("output.dump_steps", s, 1)?;
        }
        c.at_least("output.max_points", self.output.max_points, 1)?;
        c.range(
            "output.color_bands",
            self.output.color_bands as f64,
            Bounds::closed(0.0, 256.0),
            "(0 = continuous)",
        )?;

        self.video.validate(&c)?;
        self.limits.validate(&c)?;

        self.validate_measurements(&c)?;

        let parts = [
            self.sliding.is_some(),
            self.junction.is_some(),
            self.bulk.is_some(),
            self.domain.is_some() || !self.particle.is_empty(),
        ];
        match parts.iter().filter(|&&g| g).count() {
            1 => {}
            0 => {
                return Err(c.conflict(
                    "declare one geometry part: [sliding], [junction], [bulk], or [box] with [[particle]]",
                ))
            }
            _ => {
                return Err(c.conflict(
                    "declare only one geometry part: [sliding], [junction], [bulk], or [box] with [[particle]]",
                ))
            }
        }
        if self.strain.is_some() && self.bulk.is_none() {
            return Err(c.conflict("[strain] loads a periodic [bulk] packing: declare [bulk]"));
        }

        let d0 = p.diameter;
        // Largest interaction distance centre to centre. The neighbour list holds every
        // periodic image of a pair within reach, and needs only its cutoff (this reach
        // plus the Verlet skin) not to exceed a periodic length, so that the two nearest
        // images along an axis are all that can interact (src/sim/simulation.rs,
        // `list_reach`).
        let material = self.material().map_err(|e| ConfigError::Range {
            file: file.to_string(),
            key: "material".into(),
            value: format!("{m:?}"),
            accepted: e.to_string(),
        })?;
        let law = PairLaw::new(&material);
        let (r_min, r_max) = (0.5 * p.size_min * d0, 0.5 * p.size_max * d0);
        let cut = law.max_cutoff(r_min, r_max);
        let reach = 2.0 * r_max + cut;
        let list_cutoff = reach + self.integration.skin * d0;
        let cause = self.cutoff_cause(2.0 * r_max, cut, self.integration.skin * d0);
        let periodic_ok = |key: &str, len: f64| {
            if list_cutoff <= len + 1e-12 * len {
                Ok(())
            } else {
                Err(ConfigError::Range {
                    file: file.to_string(),
                    key: key.to_string(),
                    value: super::number(len),
                    accepted: format!(
                        "at least the neighbour list's cutoff {list_cutoff:.4e} L \
                         (2 r_max + δ_cut + integration.skin × d0), set by {cause}"
                    ),
                })
            }
        };
        if let Some(s) = &self.sliding {
            c.range("sliding.length", s.length, Bounds::open(0.0, INF), "L")?;
            c.range("sliding.height", s.height, Bounds::open(0.0, INF), "L")?;
            c.range(
                "sliding.thickness",
                s.thickness,
                Bounds::open(0.0, INF),
                "L",
            )?;
            // Before the layers (relative to d0): an absurd d0 is named as the cause of
            // the cutoff rather than found too large for a layer.
            periodic_ok("sliding.length", s.length)?;
            periodic_ok("sliding.thickness", s.thickness)?;
            periodic_ok("sliding.height", 0.5 * s.height)?;
            let half_layers = 0.25 * s.height / d0;
            c.range(
                "sliding.rigid_layer",
                s.rigid_layer,
                Bounds::open(0.0, half_layers),
                "× d0 (below a quarter of the height)",
            )?;
            c.range(
                "sliding.layer_roughness",
                s.layer_roughness,
                Bounds::closed_open(0.0, 0.5 * (half_layers - s.rigid_layer)),
                "× d0 (the teeth, rigid_layer + 2 × layer_roughness, below a quarter of the \
                 height)",
            )?;
            c.range(
                "sliding.layer_wavelength",
                s.layer_wavelength,
                Bounds::open(0.0, INF),
                "× d0",
            )?;
            c.range(
                "sliding.pressure",
                s.pressure,
                Bounds::closed_open(0.0, 1.0),
                "E",
            )?;
            c.range(
                "sliding.velocity",
                s.velocity,
                Bounds::closed_open(0.0, 1.0),
                "√(E/ρ)",
            )?;
            super::validate_gap::validate_gap(&c, s)?;
        }
        if let Some(j) = &self.junction {
            self.validate_junction(&c, j, &periodic_ok)?;
        }
        if let Some(st) = &self.strain {
            Self::validate_strain(&c, st)?;
        }
        if let Some(b) = &self.bulk {
            for (a, name) in ["bulk.size.0 (x)", "bulk.size.1 (y)", "bulk.size.2 (z)"]
                .iter()
                .enumerate()
            {
                c.range(name, b.size[a], Bounds::open(0.0, INF), "L")?;
                periodic_ok(name, b.size[a])?;
            }
            c.range(
                "bulk.agitation",
                b.agitation,
                Bounds::closed_open(0.0, INF),
                "√(E/ρ)",
            )?;
        }
        if !self.particle.is_empty() || self.domain.is_some() {
            let Some(bx) = &self.domain else {
                return Err(c.conflict("[[particle]] entries need a [box]"));
            };
            if self.particle.is_empty() {
                return Err(c.conflict("[box] needs at least one [[particle]]"));
            }
            for a in 0..3 {
                c.range(
                    &format!("box.size.{a}"),
                    bx.size[a],
                    Bounds::open(0.0, INF),
                    "L",
                )?;
            }
            for (n, q) in self.particle.iter().enumerate() {
                c.range(
                    &format!("particle.{n}.radius"),
                    q.radius,
                    Bounds::open(0.0, INF),
                    "L",
                )?;
                for a in 0..3 {
                    c.range(
                        &format!("particle.{n}.position.{a}"),
                        q.position[a],
                        Bounds::open(-INF, INF),
                        "L",
                    )?;
                    c.range(
                        &format!("particle.{n}.velocity.{a}"),
                        q.velocity[a],
                        Bounds::open(-INF, INF),
                        "√(E/ρ)",
                    )?;
                }
            }
            let max_r = self.particle.iter().map(|q| q.radius).fold(0.0, f64::max);
            let min_r = self.particle.iter().map(|q| q.radius).fold(INF, f64::min);
            let reach = 2.0 * max_r + law.max_cutoff(min_r, max_r);
            for a in 0..3 {
                if bx.periodic[a] && reach > 0.5 * bx.size[a] {
                    return Err(ConfigError::Range {
                        file: file.to_string(),
                        key: format!("box.size.{a}"),
                        value: format!("{}", bx.size[a]),
                        accepted: format!("at least {:.4e} L on a periodic axis", 2.0 * reach),
                    });
                }
            }
        }
        Ok(())
    }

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

    /// The material this scene describes (γ from d* if needed; d* = 0.1 when neither
    /// is given).
    pub fn material(&self) -> Result<Material, crate::model::MaterialError> {
        let m = &self.material;
        let normal = match (m.surface_energy, m.critical_length) {
            (Some(g), _) => Material::new(m.strength, g, m.restitution, m.large_pair_rule),
            (None, d) => Material::from_critical_length(
                m.strength,
                d.unwrap_or(0.1),
                m.restitution,
                m.large_pair_rule,
            ),
        }?;
        normal.with_tangential(m.poisson_ratio, m.shear_strength.unwrap_or(m.strength))
    }
}
