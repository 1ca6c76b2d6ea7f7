//! Floating-point precision of the pair kernel (the number type it is generic over,
//! [`crate::model::Real`], is the pair laws').

use serde::{Deserialize, Serialize};

/// Precision of the pair geometry and forces. Positions, velocities and the summed
/// forces are always f64.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Precision {
    /// f64 everywhere (the reference).
    #[default]
    #[serde(rename = "f64")]
    Double,
    /// Pair displacements (taken in f64 from accurate positions), per-pair constants
    /// and pair forces in f32, summed into f64, as mixed-precision GPU MD codes do.
    #[serde(rename = "mixed")]
    Mixed,
}

impl Precision {
    /// The name used in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            Precision::Double => "f64",
            Precision::Mixed => "mixed",
        }
    }
}
