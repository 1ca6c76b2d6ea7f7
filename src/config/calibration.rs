//! The parts of the calibration scenes (SPEC §7): the junction test's geometry and the
//! material test's load. Reduced units (E = ρ = L = 1); every field states its unit and
//! default.

use serde::{Deserialize, Serialize};

/// `[junction]`: two flat bodies, periodic in x and z (quasi-2D, thickness B), joined by
/// one square junction of side d (along x and y), the top one dragged along x at
/// constant velocity without normal load (its y free), the bottom one fixed. The
/// bodies and the junction are cut from one stress-free periodic packing of
/// L_x × H × B: each body is (H − d)/2 high, so every junction size of a sweep in the
/// same box uses the same packing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct JunctionConfig {
    /// Junction side d \[L\]. Default 0.1.
    pub size: f64,
    /// x of the junction's centre, as a fraction of L_x [-], in [0, 1). Default 0.5 (the
    /// box centre). The packing is periodic in x, so another position cuts the junction
    /// from another part of the same packing: an independent realisation of the test at
    /// no packing cost (`calibrate junction --realisations N` uses N positions).
    pub position: f64,
    /// Box length L_x (periodic, sliding direction) \[L\]. Default 0.6.
    pub length: f64,
    /// Box height H: bottom body, junction and top body \[L\]. Default 0.4.
    pub height: f64,
    /// Thickness B along z (periodic) \[L\]. Default 0.03 (3 d0).
    pub thickness: f64,
    /// Thickness of each rigid layer, relative to d0 [-]. Default 1.5.
    pub rigid_layer: f64,
    /// x-velocity of the top body [√(E/ρ)]. Default 0.05.
    pub velocity: f64,
    /// Displacement of the top body at the end of the test, relative to d [-].
    /// Default 3. A large junction may first separate from one body and detach from the
    /// other only later: at 6 d* (σ_m = 0.1 E, d* = 0.1 L) the bodies disconnected at
    /// 1.3 d and the wear particle appeared at 1.6 d (docs/calibration.md), so the
    /// earlier 1.5 d called it plastic flow.
    pub travel: f64,
    /// Travel the test runs on for once the bodies have parted, relative to d [-]:
    /// a separation first seen within `travel` moves the end to at least this far past
    /// it, and a wear particle torn free meanwhile still counts. Default 1 (the 6 d*
    /// junction above tore free 0.3 d after the separation).
    pub after_separation: f64,
    /// Junction outcomes are checked every this displacement, relative to d [-].
    /// Default 0.05.
    pub check_every: f64,
    /// A detached cluster counts as the junction's wear particle when its equivalent
    /// square side √(V_solid/(φ0 B)) is at least this fraction of d [-]. Default 0.5.
    pub wear_fraction: f64,
}

impl Default for JunctionConfig {
    fn default() -> Self {
        JunctionConfig {
            size: 0.1,
            position: 0.5,
            length: 0.6,
            height: 0.4,
            thickness: 0.03,
            rigid_layer: 1.5,
            velocity: 0.05,
            travel: 3.0,
            after_separation: 1.0,
            check_every: 0.05,
            wear_fraction: 0.5,
        }
    }
}

/// Which material test `[strain]` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum StrainTest {
    /// Uniaxial tension along x at the imposed rate; y and z stress-free.
    #[default]
    Tension,
    /// Pure shear in the x–y plane: ε_xx = −ε_yy (x stretched, y shortened at the
    /// imposed rate, in logarithmic strain); z stress-free.
    Shear,
}

impl StrainTest {
    /// The name used in scene files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            StrainTest::Tension => "tension",
            StrainTest::Shear => "shear",
        }
    }
}

/// `[strain]`: the load of a material test on a `[bulk]` periodic packing. The box is
/// deformed affinely (positions remapped with it); stress-free axes follow their normal
/// stress to zero like a barostat: ε̇_a = −σ_aa/(E τ) (σ tension positive), clamped to ±0.1 c/L_a.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StrainConfig {
    /// The test. Default "tension".
    pub test: StrainTest,
    /// Logarithmic strain rate of the x axis ε̇ = d ln L_x/dt [√(E/ρ)/L]. Default 0.01.
    pub rate: f64,
    /// Engineering strain ε_xx = L_x/L_x0 − 1 at which the test ends [-]. Default 0.2.
    pub max_strain: f64,
    /// Relaxation time τ of the stress-free axes [L/√(E/ρ)]; default (none): two
    /// wave transits of the longest box side, 2 L_max/c.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub relaxation_time: Option<f64>,
    /// Steps between box updates and stress samples [-]. Default 10.
    pub control_steps: u64,
    /// End of the initial range of ε_xx fitted for the moduli [-]; default (none):
    /// 0.003 in tension, 0.001 in shear, before the packing's first rearrangement
    /// avalanche.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fit_strain: Option<f64>,
}

impl Default for StrainConfig {
    fn default() -> Self {
        StrainConfig {
            test: StrainTest::Tension,
            rate: 0.01,
            max_strain: 0.2,
            relaxation_time: None,
            control_steps: 10,
            fit_strain: None,
        }
    }
}
