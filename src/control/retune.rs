//! Bringing a running simulation in line with a changed (and validated) configuration:
//! the pair law and everything derived from it, the time step, the loads.

use crate::config::SceneConfig;
use crate::model::{large_pair_fraction, PairLaw};
use crate::scene::{run_and_frame_steps, scene_time_step, SceneError, SceneKind, TOP};
use crate::sim::{BodyKind, Simulation};

/// What a retuning changed in the simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct Retuned {
    /// The pair law changed: the neighbour list (with the per-pair constants) was rebuilt
    /// for the new interaction range and the forces re-evaluated.
    pub law_changed: bool,
    /// Time step before and after [L/√(E/ρ)].
    pub dt: (f64, f64),
    /// Steps between frames before and after.
    pub frame_steps: (u64, u64),
    /// Largest interaction distance beyond contact δ_cut before and after \[L\].
    pub max_cutoff: (f64, f64),
    /// Fraction of size pairs beyond the validity limit d_m after the change [-].
    pub large_pair_fraction: f64,
    /// What to tell the user, one line each.
    pub notes: Vec<String>,
}

impl Retuned {
    /// True when the time step changed.
    pub fn dt_changed(&self) -> bool {
        self.dt.0.to_bits() != self.dt.1.to_bits()
    }
}

/// Applies `new` (already validated, same geometry as the scene was built from) to the
/// running simulation and its scene kind: the pair law (with the per-pair constants and
/// the interaction range), the time step dt = C_dt √(m_min/k_max) as the scene builder
/// derives it, the pressure and velocity of the driven body. Returns what changed and
/// the new frame interval. Nothing is touched unless something differs, so a
/// configuration equal to the current one leaves the simulation bit for bit as it was.
pub fn retune(
    sim: &mut Simulation,
    kind: &mut SceneKind,
    old_frame_steps: u64,
    new: &SceneConfig,
) -> Result<Retuned, SceneError> {
    let material = new.material()?;
    let law = PairLaw::new(&material);
    let mut notes = Vec::new();
    let cutoff_before = sim.max_cutoff();
    let old_law = sim.law;
    let law_changed = law != old_law;
    if law_changed {
        sim.set_law(law);
        notes.push(format!(
            "pair constants recomputed: σ_m = {} E, γ = {:.4e} E·L, d* = {:.4} L, η = {}; δ_f = {:.3e} L, d_m = {:.3e} L; neighbour list rebuilt (interaction range from {:.3e} to {:.3e} L)",
            material.strength,
            material.surface_energy,
            material.critical_length(),
            material.restitution,
            material.fracture_distance(),
            material.max_pair_diameter(),
            cutoff_before,
            sim.max_cutoff()
        ));
    }
    let cohesion_changed = law.strain_at_strength != old_law.strain_at_strength
        || law.fracture_distance != old_law.fracture_distance;
    if cohesion_changed {
        notes.push(
            "the packing was made stress-free for the previous material, not for this one: \
             expect it to contract or loosen (pairs now in or out of range); Reset builds a \
             stress-free packing for this material"
                .to_string(),
        );
    }
    let fraction = large_pair_fraction(&sim.particles.radius, material.max_pair_diameter());
    if law_changed && fraction > 0.0 {
        notes.push(format!(
            "{:.1}% of size pairs exceed d_m = {:.3e} L: large-pair rule `{}` applies",
            100.0 * fraction,
            material.max_pair_diameter(),
            material.large_pair_rule.as_str()
        ));
    }
    let dt_before = sim.settings.dt;
    let dt = scene_time_step(new)?;
    if dt.to_bits() != dt_before.to_bits() {
        sim.settings.dt = dt;
        notes.push(format!(
            "new time step: dt = {dt:.4e} (was {dt_before:.4e}; C_dt = {})",
            new.integration.dt_factor
        ));
    } else if law_changed {
        notes.push(format!(
            "time step unchanged (dt = {dt:.4e}): k_max = √2 r_max E and m_min do not depend on σ_m, γ or η"
        ));
    }
    if let SceneKind::Sliding {
        pressure, velocity, ..
    } = kind
    {
        if let Some(s) = &new.sliding {
            *pressure = s.pressure;
            *velocity = s.velocity;
            if let Some(top) = sim.bodies.get_mut(TOP) {
                match &mut top.kind {
                    BodyKind::Driven {
                        velocity_x,
                        pressure: p,
                    } => {
                        *velocity_x = s.velocity;
                        *p = s.pressure;
                    }
                    BodyKind::GapControlled { velocity_x, .. } => *velocity_x = s.velocity,
                    BodyKind::Fixed => {}
                }
            }
        }
    }
    let (_, frame_steps) = run_and_frame_steps(new, dt)?;
    if frame_steps != old_frame_steps {
        notes.push(format!(
            "a frame every {frame_steps} steps ({:.4} time units)",
            frame_steps as f64 * dt
        ));
    }
    Ok(Retuned {
        law_changed,
        dt: (dt_before, dt),
        frame_steps: (old_frame_steps, frame_steps),
        max_cutoff: (cutoff_before, sim.max_cutoff()),
        large_pair_fraction: fraction,
        notes,
    })
}
