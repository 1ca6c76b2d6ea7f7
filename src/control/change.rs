//! One change of one parameter of a running scene, named by its scene-file key.

use crate::config::SceneConfig;

/// A new value for one of the parameters that can be changed while a scene runs. Each
/// variant is one key of the scene file, with that key's unit (reduced units: E = ρ =
/// L = 1); it is checked by the scene file's own rules ([`SceneConfig::validate`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Change {
    /// Normal pressure p_N on the top body \[E\] (`sliding.pressure`).
    Pressure(f64),
    /// Sliding velocity v of the top body [√(E/ρ)] (`sliding.velocity`).
    Velocity(f64),
    /// Tensile strength σ_m \[E\] (`material.strength`). Whichever of γ and d* the scene
    /// gives is kept; the other follows from d* = 32 γE/σ_m².
    Strength(f64),
    /// Surface energy γ [E·L] (`material.surface_energy`); d* follows.
    SurfaceEnergy(f64),
    /// Critical length d* \[L\] (`material.critical_length`); γ = d* σ_m²/(32 E) follows.
    CriticalLength(f64),
    /// Restitution coefficient η [-] (`material.restitution`).
    Restitution(f64),
    /// C_dt in dt = C_dt √(m_min/k_max) [-] (`integration.dt_factor`).
    DtFactor(f64),
    /// Frame interval in simulated time [L/√(E/ρ)] (`output.frame_time`; clears
    /// `output.frame_steps`).
    FrameTime(f64),
    /// Frame interval in steps (`output.frame_steps`).
    FrameSteps(u64),
}

impl Change {
    /// The scene-file key the change sets.
    pub fn key(&self) -> &'static str {
        match self {
            Change::Pressure(_) => "sliding.pressure",
            Change::Velocity(_) => "sliding.velocity",
            Change::Strength(_) => "material.strength",
            Change::SurfaceEnergy(_) => "material.surface_energy",
            Change::CriticalLength(_) => "material.critical_length",
            Change::Restitution(_) => "material.restitution",
            Change::DtFactor(_) => "integration.dt_factor",
            Change::FrameTime(_) => "output.frame_time",
            Change::FrameSteps(_) => "output.frame_steps",
        }
    }

    /// The new value as text.
    pub fn value_text(&self) -> String {
        match *self {
            Change::Pressure(v)
            | Change::Velocity(v)
            | Change::Strength(v)
            | Change::SurfaceEnergy(v)
            | Change::CriticalLength(v)
            | Change::Restitution(v)
            | Change::DtFactor(v)
            | Change::FrameTime(v) => format!("{v}"),
            Change::FrameSteps(n) => n.to_string(),
        }
    }

    /// True for a change of the material (the pair constants must be recomputed).
    pub fn is_material(&self) -> bool {
        matches!(
            self,
            Change::Strength(_)
                | Change::SurfaceEnergy(_)
                | Change::CriticalLength(_)
                | Change::Restitution(_)
        )
    }

    /// Writes the new value into a scene configuration (not validated here). The loads
    /// of a scene without `[sliding]` have no key: the change is refused by
    /// [`Change::applies_to`] before it gets here.
    pub fn apply_to(&self, config: &mut SceneConfig) {
        match *self {
            Change::Pressure(v) => {
                if let Some(s) = config.sliding.as_mut() {
                    s.pressure = v;
                }
            }
            Change::Velocity(v) => {
                if let Some(s) = config.sliding.as_mut() {
                    s.velocity = v;
                }
            }
            Change::Strength(v) => config.material.strength = v,
            Change::SurfaceEnergy(v) => {
                config.material.surface_energy = Some(v);
                config.material.critical_length = None;
            }
            Change::CriticalLength(v) => {
                config.material.critical_length = Some(v);
                config.material.surface_energy = None;
            }
            Change::Restitution(v) => config.material.restitution = v,
            Change::DtFactor(v) => config.integration.dt_factor = v,
            Change::FrameTime(v) => {
                config.output.frame_time = v;
                config.output.frame_steps = None;
            }
            Change::FrameSteps(n) => config.output.frame_steps = Some(n),
        }
    }

    /// Why the change has no meaning for this scene, if it has none (the loads exist only
    /// in sliding scenes).
    pub fn applies_to(&self, config: &SceneConfig) -> Result<(), String> {
        match self {
            Change::Pressure(_) | Change::Velocity(_) if config.sliding.is_none() => Err(format!(
                "`{}`: this scene has no [sliding] part (no driven body to load)",
                self.key()
            )),
            Change::Pressure(_)
                if config
                    .sliding
                    .as_ref()
                    .is_some_and(|s| s.normal == crate::config::NormalControl::Gap) =>
            {
                Err(format!(
                    "`{}`: this scene holds the gap (`sliding.normal = \"gap\"`): p_N is \
                     measured, not imposed",
                    self.key()
                ))
            }
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pressure_change_is_refused_under_gap_control() {
        let gap = SceneConfig::default_scene(&["sliding.normal=\"gap\"".into()]).unwrap();
        let e = Change::Pressure(0.02).applies_to(&gap).unwrap_err();
        assert!(e.contains("sliding.pressure") && e.contains("gap"), "{e}");
        assert!(Change::Velocity(0.2).applies_to(&gap).is_ok());
        let pressure = SceneConfig::default_scene(&[]).unwrap();
        assert!(Change::Pressure(0.02).applies_to(&pressure).is_ok());
    }

    #[test]
    fn material_changes_keep_exactly_one_of_gamma_and_d_star() {
        let mut c = SceneConfig::default_scene(&[]).unwrap();
        assert_eq!(c.material.critical_length, Some(0.1));
        Change::SurfaceEnergy(5e-5).apply_to(&mut c);
        assert_eq!(
            (c.material.surface_energy, c.material.critical_length),
            (Some(5e-5), None)
        );
        Change::CriticalLength(0.2).apply_to(&mut c);
        assert_eq!(
            (c.material.surface_energy, c.material.critical_length),
            (None, Some(0.2))
        );
        c.validate("t").unwrap();
    }

    #[test]
    fn a_frame_time_clears_the_step_interval() {
        let mut c = SceneConfig::default_scene(&[]).unwrap();
        Change::FrameSteps(40).apply_to(&mut c);
        assert_eq!(c.output.frame_steps, Some(40));
        Change::FrameTime(0.25).apply_to(&mut c);
        assert_eq!((c.output.frame_steps, c.output.frame_time), (None, 0.25));
    }
}
