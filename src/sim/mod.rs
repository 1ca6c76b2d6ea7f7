//! The simulation engine: particle state, neighbour search, forces, rigid bodies and the
//! velocity-Verlet step. Knows nothing of files, viewers or command lines.

mod blowup;
mod bodies;
mod candidates;
mod cell_grid;
mod domain;
mod energy;
mod energy_ledger;
mod forces;
mod list_entry;
mod lost;
mod lost_particle;
mod neighbours;
mod pair_block;
mod particles;
mod precision;
mod reduce;
mod simulation;
mod snapshot;
mod step;
mod tangential_forces;
mod tangential_history;

pub use blowup::BlowUp;
pub use bodies::{BodyKind, RigidBody};
pub use domain::Domain;
pub use energy::EnergyBalance;
pub use energy_ledger::EnergyLedger;
pub use forces::{interacting_fraction, pair_potential_energy, virial_stress};
pub use lost::LOSS_RANGES;
pub use lost_particle::LostParticle;
pub use neighbours::{NeighbourList, NeighbourStats};
pub use particles::{Particles, FREE};
pub use precision::Precision;
pub use reduce::{chunked_sum, CHUNK};
pub use simulation::{Simulation, SimulationSettings, StepTimers, MAX_BODIES};
pub use snapshot::{state_fingerprint, RestoreError};

/// Whether this machine has AVX-512 F and VL, which the vector variants of the list
/// build and the force kernel use (each also has a scalar variant with the same bits).
pub(crate) fn has_avx512() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
