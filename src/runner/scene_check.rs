//! `thirdbody check`: the derived quantities of scene files, what a run of each would
//! be (time step, steps, particles, memory, wall time) before it starts.

use super::load_scene;
use super::options::CheckOptions;
use crate::config::{SceneConfig, SlidingConfig};
use crate::output::human_duration;
use crate::scene::{Derived, LayerProfile};

/// Prints the derived quantities of each scene; fails at the first invalid one.
pub fn check_scenes(options: &CheckOptions) -> anyhow::Result<()> {
    for path in &options.scenes {
        let (config, name) = load_scene(Some(path), &options.set, None)?;
        print_derived(&config, &name)?;
    }
    Ok(())
}

/// The derived quantities of one scene.
fn print_derived(config: &SceneConfig, name: &str) -> anyhow::Result<()> {
    let d = Derived::of(config)?;
    println!("{name}: {}", config.name);
    println!("  d*                       {:.6e} L", d.critical_length);
    println!("  γ                        {:.6e} E·L", d.surface_energy);
    println!(
        "  d_m = 4γE/σ_m²           {:.6e} L ({:.3} d0)",
        d.max_pair_diameter,
        d.max_pair_diameter / config.particles.diameter
    );
    println!("  δ_e (two d0 particles)   {:.6e} L", d.elastic_limit_d0);
    println!("  δ_f = 4γ/σ_m             {:.6e} L", d.fracture_distance);
    print_pair_law(config)?;
    println!(
        "  pairs over d_m           {:.2}% (rule: {})",
        100.0 * d.large_pair_fraction,
        config.material.large_pair_rule.as_str()
    );
    println!("  dt                       {:.6e} L/√(E/ρ)", d.dt);
    println!("  particles                {}", d.particles);
    println!("  memory (estimated)       {:.1} MB", d.memory / 1e6);
    if let Some(s) = config.sliding.as_ref() {
        println!("  normal control           {}", normal_control(s));
    }
    if let Some(s) = config.sliding.as_ref().filter(|s| s.layer_roughness > 0.0) {
        print_rigid_layers(s, config.particles.diameter);
    }
    println!(
        "  steps                    {} (frame every {})",
        d.steps, d.frame_steps
    );
    println!(
        "  estimated wall time      {}",
        human_duration(d.estimated_seconds)
    );
    Ok(())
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
fn print_pair_law(config: &SceneConfig) -> anyhow::Result<()> {
    let m = config.material()?;
    if m.is_tangential() {
        let law = crate::model::PairLaw::new(&m);
        println!(
            "  pair law                 full 2022 law: ν = {}, A_n = {:.4} r_eff², A_t/A_n = {:.4}, σ_t,max = {} E",
            m.poisson_ratio, law.normal_area, law.tangential_ratio, m.shear_strength
        );
    } else {
        println!(
            "  pair law                 normal only (ν = 0.25: no tangential force, no rotation)"
        );
    }
    Ok(())
}

/// The rough rigid layers: their thickness, their teeth and the wavelength.
fn print_rigid_layers(s: &SlidingConfig, d0: f64) {
    let profile = LayerProfile::new(s.layer_roughness * d0, s.layer_wavelength * d0, s.length);
    println!(
        "  rigid layers             {} d0 + {} d0 (1 + sin 2πx/λ): teeth to {} d0, \
         {} per box length (λ = {:.3} d0)",
        s.rigid_layer,
        s.layer_roughness,
        s.rigid_layer + profile.crest() / d0,
        (s.length / profile.wavelength()).round(),
        profile.wavelength() / d0
    );
}
