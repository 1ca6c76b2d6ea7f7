//! Scenes: particle sizes, packings, the sliding system, the calibration scenes (the
//! junction test and the material tests' load) and the builder that assembles a scene
//! from the parts its configuration declares.

mod builder;
mod derived;
mod footprint;
mod junction;
mod packing;
mod packing_codec;
mod size_error;
mod sizes;
mod sliding;
mod step_counts;
mod strain;

pub use builder::*;
pub use derived::Derived;
pub use footprint::{Footprint, MemoryLimit, BYTES_PER_LIST_ENTRY, BYTES_PER_PARTICLE};
pub use junction::{assemble_junction, JunctionSetup};
pub use packing::*;
pub use size_error::{SizeError, MAX_COUNT};
pub use sizes::SizeDistribution;
pub use sliding::{
    assemble_sliding, assemble_sliding_independent, fixed_and_driven_bodies, LayerProfile,
    SlidingSetup, BOTTOM, TOP,
};
pub use step_counts::{dump_steps, dump_steps_checked, run_and_frame_steps, DEFAULT_STEPS};
pub use strain::{AxisControl, StrainLoad, StrainSample};
