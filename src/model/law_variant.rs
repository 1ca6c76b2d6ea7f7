//! What a normal pair law is: which law a [`PairLaw`] evaluates ([`LawVariant`], a
//! run-time choice), what each law provides ([`NormalLaw`]), and code generic over the
//! law ([`LawVisitor`]). The registry that maps the choice to the laws is
//! `law_registry.rs`.
//!
//! A law is one type implementing [`NormalLaw`] (the laws of SPEC §2 are in
//! `cohesive_law.rs`); adding one means that type, a variant here and its arms in
//! `law_registry.rs` ([`LawVariant::dispatch`], and [`PairLaw::variant`] if a material
//! selects it).

use super::{PairConstants, PairLaw};

/// The normal laws, as [`PairLaw::variant`] names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LawVariant {
    /// Cohesion off: repulsion only ([`super::RepulsiveLaw`]).
    NoCohesion,
    /// Cohesive, large pairs under [`super::LargePairRule::Strength`]
    /// ([`super::StrengthLaw`]).
    Strength,
    /// Cohesive, large pairs under [`super::LargePairRule::Energy`]
    /// ([`super::EnergyLaw`]).
    Energy,
    /// Cohesive, large pairs under [`super::LargePairRule::Range`] ([`super::RangeLaw`]).
    Range,
}

/// A normal pair law: the constants of a pair of radii under a [`PairLaw`]'s
/// parameters, which both the reference ([`PairConstants::force`]) and the force kernel
/// ([`super::PairEntry::force_terms`]) evaluate.
pub trait NormalLaw {
    /// The law's name in the registry.
    const VARIANT: LawVariant;

    /// The constants of a pair of radii whose sum is `sum` = r_i + r_j and whose smaller
    /// is `r_eff` = min(r_i, r_j) \[L\], without branches (the force kernel calls it for
    /// every pair at every step, in loops that must run at full vector width).
    fn constants(law: &PairLaw, sum: f64, r_eff: f64) -> PairConstants;
}

/// Code generic over the law, run for the law a [`LawVariant`] names
/// ([`LawVariant::dispatch`]): one monomorphised copy per law, chosen once per call
/// instead of once per pair.
pub trait LawVisitor {
    /// What the code returns.
    type Output;
    /// Runs the code for law `L`.
    fn visit<L: NormalLaw>(self) -> Self::Output;
}
