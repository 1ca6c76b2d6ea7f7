//! The material and the pair force law of the coarse-grained DEM model (SPEC §2).
//!
//! Units are the paper's reduced units: Young's modulus E = 1, particle density ρ = 1,
//! system size L = 1. Forces are in E·L², energies in E·L³, surface energy in E·L.

mod cohesive_law;
mod large_pair;
mod law_registry;
mod law_variant;
mod material;
mod pair_constants;
mod pair_law;
mod real;
mod tangential_law;

pub use cohesive_law::{EnergyLaw, PairEntry, RangeLaw, RepulsiveLaw, StrengthLaw};
pub use large_pair::{large_pair_fraction, LargePairRule};
pub use law_variant::{LawVariant, LawVisitor, NormalLaw};
pub use material::{Material, MaterialError, NORMAL_ONLY_POISSON_RATIO};
pub use pair_constants::PairConstants;
pub use pair_law::{normal_area, tangential_ratio, PairLaw};
pub use real::Real;
pub use tangential_law::{TangentialConstants, TangentialPair};
