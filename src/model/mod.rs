//! The material and the pair force law of the coarse-grained DEM model (SPEC §2).
//!
//! Units are the paper's reduced units: Young's modulus E = 1, particle density ρ = 1,
//! system size L = 1. Forces are in E·L², energies in E·L³, surface energy in E·L.

mod large_pair;
mod material;
mod pair_law;

pub use large_pair::{large_pair_fraction, LargePairRule};
pub use material::{Material, MaterialError};
pub use pair_law::{LawVariant, PairConstants, PairLaw};
