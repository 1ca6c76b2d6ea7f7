//! `thirdbody check`: the derived quantities of scene files, what a run of each would
//! be (time step, steps, particles, memory, wall time) before it starts.

use super::load_scene;
use super::options::CheckOptions;
use crate::config::{SceneConfig, SlidingConfig};
use crate::model::Material;
use crate::output::human_duration;
use crate::scene::{Derived, LayerProfile};

/// What `check` finds for one scene file: its config as loaded (with the overrides),
/// the derived quantities and the material.
#[derive(Debug, Clone)]
pub struct SceneCheck {
    /// The scene file, as named.
    pub source: String,
    /// The scene as loaded, with the overrides.
    pub config: SceneConfig,
    /// Its derived quantities (d*, γ, dt, particles, memory, wall time).
    pub derived: Derived,
    /// Its material, with the pair law's parameters.
    pub material: Material,
}

/// Checks each scene in turn, handing each to `on_each` as soon as it is checked (the
/// command line prints it), and returns them all; fails at the first invalid one, after
/// the ones before it were handed over.
pub fn check_scenes(
    options: &CheckOptions,
    on_each: &mut dyn FnMut(&SceneCheck),
) -> anyhow::Result<Vec<SceneCheck>> {
    let mut checked = Vec::new();
    for path in &options.scenes {
        let (config, source) = load_scene(Some(path), &options.set, None)?;
        let derived = Derived::of(&config)?;
        let material = config.material()?;
        let check = SceneCheck {
            source,
            config,
            derived,
            material,
        };
        on_each(&check);
        checked.push(check);
    }
    Ok(checked)
}

impl std::fmt::Display for SceneCheck {
    /// The derived quantities, a line each, under `SOURCE: NAME`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (config, d) = (&self.config, &self.derived);
        writeln!(f, "{}: {}", self.source, config.name)?;
        writeln!(f, "  d*                       {:.6e} L", d.critical_length)?;
        writeln!(f, "  γ                        {:.6e} E·L", d.surface_energy)?;
        writeln!(
            f,
            "  d_m = 4γE/σ_m²           {:.6e} L ({:.3} d0)",
            d.max_pair_diameter,
            d.max_pair_diameter / config.particles.diameter
        )?;
        writeln!(f, "  δ_e (two d0 particles)   {:.6e} L", d.elastic_limit_d0)?;
        writeln!(
            f,
            "  δ_f = 4γ/σ_m             {:.6e} L",
            d.fracture_distance
        )?;
        writeln!(f, "{}", pair_law(&self.material))?;
        writeln!(
            f,
            "  pairs over d_m           {:.2}% (rule: {})",
            100.0 * d.large_pair_fraction,
            config.material.large_pair_rule.as_str()
        )?;
        writeln!(f, "  dt                       {:.6e} L/√(E/ρ)", d.dt)?;
        writeln!(f, "  particles                {}", d.particles)?;
        writeln!(f, "  memory (estimated)       {:.1} MB", d.memory / 1e6)?;
        if let Some(s) = config.sliding.as_ref() {
            writeln!(f, "  normal control           {}", normal_control(s))?;
        }
        if let Some(s) = config.sliding.as_ref().filter(|s| s.layer_roughness > 0.0) {
            writeln!(f, "{}", rigid_layers(s, config.particles.diameter))?;
        }
        writeln!(
            f,
            "  steps                    {} (frame every {})",
            d.steps, d.frame_steps
        )?;
        write!(
            f,
            "  estimated wall time      {}",
            human_duration(d.estimated_seconds)
        )
    }
}

/// How the top body is held along y: the imposed p_N, or the imposed gap.
fn normal_control(s: &SlidingConfig) -> String {
    match s.normal {
        crate::config::NormalControl::Pressure => {
            format!(
                "pressure: p_N = {} E imposed, the height follows",
                s.pressure
            )
        }
        crate::config::NormalControl::Gap if s.gap_change == 0.0 => {
            "gap: the initial height held, p_N measured".to_string()
        }
        crate::config::NormalControl::Gap => format!(
            "gap: closed by {} L over the first {} L of sliding, then held; p_N measured",
            s.gap_change, s.gap_ramp
        ),
    }
}

/// The pair law of the scene's material: the 2022 law with its tangential part, or the
/// normal force only.
fn pair_law(m: &Material) -> String {
    if m.is_tangential() {
        let law = crate::model::PairLaw::new(m);
        format!(
            "  pair law                 full 2022 law: ν = {}, A_n = {:.4} r_eff², A_t/A_n = {:.4}, σ_t,max = {} E",
            m.poisson_ratio, law.normal_area, law.tangential_ratio, m.shear_strength
        )
    } else {
        "  pair law                 normal only (ν = 0.25: no tangential force, no rotation)"
            .to_string()
    }
}

/// The rough rigid layers: their thickness, their teeth and the wavelength.
fn rigid_layers(s: &SlidingConfig, d0: f64) -> String {
    let profile = LayerProfile::new(s.layer_roughness * d0, s.layer_wavelength * d0, s.length);
    format!(
        "  rigid layers             {} d0 + {} d0 (1 + sin 2πx/λ): teeth to {} d0, \
         {} per box length (λ = {:.3} d0)",
        s.rigid_layer,
        s.layer_roughness,
        s.rigid_layer + profile.crest() / d0,
        (s.length / profile.wavelength()).round(),
        profile.wavelength() / d0
    )
}
