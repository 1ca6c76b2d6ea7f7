//! The panel's parameter fields as text the user edits: parsing into changes, the
//! reason shown when a value is refused. No drawing here.

use crate::control::{Change, CohesionKey, LiveParameters};

/// One editable parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// p_N \[E\].
    Pressure,
    /// v [√(E/ρ)].
    Velocity,
    /// σ_m \[E\].
    Strength,
    /// γ [E·L].
    SurfaceEnergy,
    /// d* \[L\].
    CriticalLength,
    /// η [-].
    Restitution,
    /// C_dt [-].
    DtFactor,
    /// Steps between frames.
    FrameSteps,
}

impl Field {
    /// Every field, in the panel's order.
    pub const ALL: [Field; 8] = [
        Field::Pressure,
        Field::Velocity,
        Field::Strength,
        Field::SurfaceEnergy,
        Field::CriticalLength,
        Field::Restitution,
        Field::DtFactor,
        Field::FrameSteps,
    ];

    /// Symbol and unit, as shown.
    pub fn label(self) -> &'static str {
        match self {
            Field::Pressure => "p_N [E]",
            Field::Velocity => "v [√(E/ρ)]",
            Field::Strength => "σ_m [E]",
            Field::SurfaceEnergy => "γ [E·L]",
            Field::CriticalLength => "d* [L]",
            Field::Restitution => "η",
            Field::DtFactor => "C_dt",
            Field::FrameSteps => "frame every [steps]",
        }
    }

    /// What the field is, for its tooltip.
    pub fn help(self) -> &'static str {
        match self {
            Field::Pressure => "normal pressure on the top body (sliding.pressure)",
            Field::Velocity => "sliding velocity of the top body (sliding.velocity)",
            Field::Strength => {
                "tensile strength (material.strength); keeps γ or d*, whichever is given"
            }
            Field::SurfaceEnergy => {
                "surface energy (material.surface_energy); d* = 32 γE/σ_m² follows"
            }
            Field::CriticalLength => {
                "critical length (material.critical_length); γ = d* σ_m²/32E follows"
            }
            Field::Restitution => "restitution coefficient of a pair (material.restitution)",
            Field::DtFactor => "dt = C_dt √(m_min/k_max) (integration.dt_factor)",
            Field::FrameSteps => "steps between frames (output.frame_steps)",
        }
    }

    /// The field's change, when it applies to the scene's key of the same name.
    pub fn of_change(change: &Change) -> Field {
        match change {
            Change::Pressure(_) => Field::Pressure,
            Change::Velocity(_) => Field::Velocity,
            Change::Strength(_) => Field::Strength,
            Change::SurfaceEnergy(_) => Field::SurfaceEnergy,
            Change::CriticalLength(_) => Field::CriticalLength,
            Change::Restitution(_) => Field::Restitution,
            Change::DtFactor(_) => Field::DtFactor,
            Change::FrameTime(_) | Change::FrameSteps(_) => Field::FrameSteps,
        }
    }

    /// The value in force, as text (None: the scene has no such parameter).
    pub fn current(self, p: &LiveParameters) -> Option<String> {
        let g = |v: f64| Some(format!("{v}"));
        match self {
            Field::Pressure => p.pressure.and_then(g),
            Field::Velocity => p.velocity.and_then(g),
            Field::Strength => g(p.strength),
            Field::SurfaceEnergy => Some(format!("{:.6e}", p.surface_energy)),
            Field::CriticalLength => Some(format!("{:.6}", p.critical_length)),
            Field::Restitution => g(p.restitution),
            Field::DtFactor => g(p.dt_factor),
            Field::FrameSteps => Some(p.frame_steps.to_string()),
        }
    }

    /// True when the scene derives this field from the others (γ or d*).
    pub fn is_derived(self, p: &LiveParameters) -> bool {
        match self {
            Field::SurfaceEnergy => p.cohesion_key == CohesionKey::CriticalLength,
            Field::CriticalLength => p.cohesion_key == CohesionKey::SurfaceEnergy,
            _ => false,
        }
    }

    /// The change the text asks for, or why it is not a value.
    pub fn parse(self, text: &str) -> Result<Change, String> {
        let t = text.trim();
        if self == Field::FrameSteps {
            return t
                .parse::<u64>()
                .map(Change::FrameSteps)
                .map_err(|_| format!("`{t}` is not a whole number of steps"));
        }
        let v: f64 = t.parse().map_err(|_| format!("`{t}` is not a number"))?;
        Ok(match self {
            Field::Pressure => Change::Pressure(v),
            Field::Velocity => Change::Velocity(v),
            Field::Strength => Change::Strength(v),
            Field::SurfaceEnergy => Change::SurfaceEnergy(v),
            Field::CriticalLength => Change::CriticalLength(v),
            Field::Restitution => Change::Restitution(v),
            Field::DtFactor => Change::DtFactor(v),
            Field::FrameSteps => unreachable!("handled above"),
        })
    }
}

/// A field's edit state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FieldState {
    /// The text being edited.
    pub text: String,
    /// Why the last value was refused (shown under the field until the next edit).
    pub refused: Option<String>,
    /// A value was sent and no answer came yet.
    pub pending: bool,
}

/// The fields of the panel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParameterForm {
    /// One state per [`Field::ALL`] entry.
    pub fields: [FieldState; 8],
}

impl ParameterForm {
    /// The state of a field.
    pub fn get_mut(&mut self, f: Field) -> &mut FieldState {
        let k = Field::ALL.iter().position(|&x| x == f).unwrap_or(0);
        &mut self.fields[k]
    }

    /// Sets every field not being edited to the value in force (after a change was
    /// applied elsewhere, or a reset); `all` overwrites every field.
    pub fn refresh(&mut self, p: &LiveParameters, all: bool) {
        for f in Field::ALL {
            let current = f.current(p).unwrap_or_default();
            let s = self.get_mut(f);
            if all || !s.pending {
                s.text = current;
            }
        }
    }

    /// The change to send for a field, or the reason to show; marks it pending.
    pub fn submit(&mut self, f: Field) -> Option<Change> {
        let s = self.get_mut(f);
        match f.parse(&s.text) {
            Ok(c) => {
                s.refused = None;
                s.pending = true;
                Some(c)
            }
            Err(reason) => {
                s.refused = Some(reason);
                None
            }
        }
    }

    /// An answer: applied (the field shows the value in force) or refused (the reason
    /// stays, and the field shows the value in force again).
    pub fn answer(&mut self, change: &Change, refused: Option<&str>, p: &LiveParameters) {
        let f = Field::of_change(change);
        let current = f.current(p).unwrap_or_default();
        let s = self.get_mut(f);
        s.pending = false;
        s.refused = refused.map(|r| format!("refused: {r}"));
        s.text = current;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::SceneConfig;
    use crate::control::PANEL_SOURCE;

    fn parameters() -> LiveParameters {
        let c = SceneConfig::default_scene(&[]).unwrap();
        LiveParameters::of(&c, 5e-4, 1000)
    }

    #[test]
    fn text_that_is_not_a_value_is_refused_before_it_is_sent() {
        let mut form = ParameterForm::default();
        form.get_mut(Field::Strength).text = "0.1x".into();
        assert_eq!(form.submit(Field::Strength), None);
        assert_eq!(
            form.get_mut(Field::Strength).refused.as_deref(),
            Some("`0.1x` is not a number")
        );
        form.get_mut(Field::FrameSteps).text = "2.5".into();
        assert_eq!(form.submit(Field::FrameSteps), None);
        form.get_mut(Field::Strength).text = " 0.2 ".into();
        assert_eq!(form.submit(Field::Strength), Some(Change::Strength(0.2)));
        assert!(form.get_mut(Field::Strength).pending);
    }

    #[test]
    fn a_refused_value_shows_the_configs_reason_and_the_value_in_force() {
        // The reason comes from the same validation as a scene file.
        let config = SceneConfig::default_scene(&[]).unwrap();
        let mut e = config.clone();
        crate::control::Change::Strength(1.5).apply_to(&mut e);
        let reason = crate::control::reason_of(&e.validate(PANEL_SOURCE).unwrap_err());
        assert_eq!(
            reason,
            "`material.strength` = 1.5 is out of range: accepted (0, 1) E"
        );
        let p = parameters();
        let mut form = ParameterForm::default();
        form.refresh(&p, true);
        form.get_mut(Field::Strength).text = "1.5".into();
        let change = form.submit(Field::Strength).unwrap();
        form.answer(&change, Some(&reason), &p);
        let s = form.get_mut(Field::Strength);
        assert_eq!(s.text, "0.1");
        assert!(s.refused.as_deref().unwrap().contains("accepted (0, 1) E"));
    }

    #[test]
    fn the_derived_one_of_gamma_and_d_star_is_marked() {
        let p = parameters();
        assert!(Field::SurfaceEnergy.is_derived(&p));
        assert!(!Field::CriticalLength.is_derived(&p));
        assert_eq!(
            Field::CriticalLength.current(&p).as_deref(),
            Some("0.100000")
        );
        assert_eq!(
            Field::SurfaceEnergy.current(&p).as_deref(),
            Some("3.125000e-5")
        );
    }
}
