//! Scenes: particle sizes, packings, the sliding system, the calibration scenes (the
//! junction test and the material tests' load) and the builder that assembles a scene
//! from the parts its configuration declares.

mod builder;
mod derived;
mod junction;
mod packing;
mod packing_codec;
mod sizes;
mod sliding;
mod strain;

pub use builder::*;
pub use derived::Derived;
pub use junction::{assemble_junction, JunctionSetup};
pub use packing::*;
pub use sizes::SizeDistribution;
pub use sliding::{
    assemble_sliding, assemble_sliding_independent, fixed_and_driven_bodies, LayerProfile,
    SlidingSetup, BOTTOM, TOP,
};
pub use strain::{AxisControl, StrainLoad, StrainSample};
