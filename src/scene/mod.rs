//! Scenes: particle sizes, packings, the sliding system and the builder that assembles a
//! scene from the parts its configuration declares.

mod builder;
mod derived;
mod packing;
mod sizes;
mod sliding;

pub use builder::*;
pub use derived::Derived;
pub use packing::*;
pub use sizes::SizeDistribution;
pub use sliding::{assemble_sliding, assemble_sliding_independent, SlidingSetup, BOTTOM, TOP};
