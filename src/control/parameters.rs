//! The parameters that can be changed while a scene runs, as they stand.

use crate::config::SceneConfig;

/// Which of γ and d* the scene gives (the other is derived: d* = 32 γE/σ_m²).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CohesionKey {
    /// `material.surface_energy` is given.
    SurfaceEnergy,
    /// `material.critical_length` is given (or neither: d* = 0.1 L by default).
    CriticalLength,
}

/// The changeable parameters of a scene with the quantities derived from them, in
/// reduced units (E = ρ = L = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveParameters {
    /// Normal pressure p_N \[E\] (sliding scenes under pressure control; `None` under gap
    /// control, where p_N is measured, not set).
    pub pressure: Option<f64>,
    /// Sliding velocity v [√(E/ρ)] (sliding scenes).
    pub velocity: Option<f64>,
    /// Tensile strength σ_m \[E\].
    pub strength: f64,
    /// Surface energy γ [E·L] (given or derived).
    pub surface_energy: f64,
    /// Critical length d* \[L\] (given or derived).
    pub critical_length: f64,
    /// Which of the two the scene gives.
    pub cohesion_key: CohesionKey,
    /// Restitution coefficient η [-].
    pub restitution: f64,
    /// C_dt [-].
    pub dt_factor: f64,
    /// Time step dt [L/√(E/ρ)].
    pub dt: f64,
    /// Steps between frames.
    pub frame_steps: u64,
}

impl LiveParameters {
    /// The parameters of a valid configuration, with its time step `dt` and frame
    /// interval `frame_steps` (as the running scene has them).
    pub fn of(config: &SceneConfig, dt: f64, frame_steps: u64) -> Self {
        let m = &config.material;
        let (surface_energy, critical_length) = match config.material() {
            Ok(mat) => (mat.surface_energy, mat.critical_length()),
            Err(_) => (f64::NAN, f64::NAN),
        };
        LiveParameters {
            pressure: config
                .sliding
                .as_ref()
                .filter(|s| s.normal == crate::config::NormalControl::Pressure)
                .map(|s| s.pressure),
            velocity: config.sliding.as_ref().map(|s| s.velocity),
            strength: m.strength,
            surface_energy,
            critical_length,
            cohesion_key: if m.surface_energy.is_some() {
                CohesionKey::SurfaceEnergy
            } else {
                CohesionKey::CriticalLength
            },
            restitution: m.restitution,
            dt_factor: config.integration.dt_factor,
            dt,
            frame_steps,
        }
    }

    /// Frame interval in simulated time [L/√(E/ρ)].
    pub fn frame_time(&self) -> f64 {
        self.frame_steps as f64 * self.dt
    }
}
