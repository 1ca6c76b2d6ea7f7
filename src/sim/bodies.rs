//! Rigid bodies: groups of particles that move together (SPEC §5).

use glam::DVec3;

/// How a rigid body moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BodyKind {
    /// Immovable: its particles count with infinite mass in the damping.
    Fixed,
    /// Translates only: x-velocity imposed, z fixed, y free under the particle forces and
    /// a compressive pressure on its x–z area: M a_y = F_y − p·L_x·L_z.
    Driven {
        /// Imposed x-velocity v [√(E/ρ)].
        velocity_x: f64,
        /// Imposed normal pressure p_N, pushing the body towards −y \[E\].
        pressure: f64,
    },
    /// Translates only, its motion imposed (gap control): x-velocity v, z fixed, and y
    /// following the imposed gap, y(d) = −gap_change·min(1, d/gap_ramp) after a sliding
    /// distance d (held at its initial value when gap_change = 0). The normal force on
    /// it is measured, not imposed.
    GapControlled {
        /// Imposed x-velocity v [√(E/ρ)].
        velocity_x: f64,
        /// Total compression of the gap, positive closing it \[L\].
        gap_change: f64,
        /// Sliding distance over which the compression is applied linearly \[L\] (> 0
        /// when gap_change ≠ 0).
        gap_ramp: f64,
    },
}

impl BodyKind {
    /// The imposed y-displacement of a gap-controlled body after sliding `distance` \[L\]
    /// (0 for the other kinds).
    pub fn imposed_y(&self, distance: f64) -> f64 {
        match *self {
            BodyKind::GapControlled {
                gap_change,
                gap_ramp,
                ..
            } if gap_change != 0.0 => -gap_change * (distance / gap_ramp).clamp(0.0, 1.0),
            _ => 0.0,
        }
    }
}

/// A rigid body: the particles whose `body` index is this body's index.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBody {
    /// Name used in outputs ("bottom", "top").
    pub name: String,
    /// How it moves.
    pub kind: BodyKind,
    /// Total mass M \[ρL³\].
    pub mass: f64,
    /// Current velocity [√(E/ρ)].
    pub velocity: DVec3,
    /// Displacement since the start of the run \[L\].
    pub displacement: DVec3,
    /// Total force of the other particles on the body at the last evaluation [E·L²].
    pub force: DVec3,
}

impl RigidBody {
    /// An immovable body named `name` (its mass is set by [`crate::sim::Simulation::new`]).
    pub fn fixed(name: &str) -> Self {
        RigidBody {
            name: name.into(),
            kind: BodyKind::Fixed,
            mass: 0.0,
            velocity: DVec3::ZERO,
            displacement: DVec3::ZERO,
            force: DVec3::ZERO,
        }
    }

    /// True when the body never moves.
    pub fn is_fixed(&self) -> bool {
        matches!(self.kind, BodyKind::Fixed)
    }
}
