//! The scene file: top level and the geometry parts a scene may declare.

use super::calibration::{JunctionConfig, StrainConfig};
use super::measurements::MeasurementsConfig;
use super::sections::*;
use serde::{Deserialize, Serialize};

/// Current scene file format version.
pub const SCENE_VERSION: u32 = 1;

/// A scene file. Exactly one geometry part is declared: `[sliding]` (the paper's
/// system), `[junction]` (two bodies joined by one junction, SPEC §7), `[bulk]` (a
/// periodic bulk packing, optionally loaded by `[strain]`) or `[box]` with
/// `[[particle]]` entries (explicit particles, for small test scenes). Nothing a scene
/// does not declare is built.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneConfig {
    /// Format version; must be 1.
    pub version: u32,
    /// Scene name (run folder prefix). Default "scene".
    #[serde(default = "default_name")]
    pub name: String,
    /// Free-text description.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Random seed of the packings and agitation. Default 1.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// Target material.
    #[serde(default)]
    pub material: MaterialConfig,
    /// Size distribution.
    #[serde(default)]
    pub particles: ParticlesConfig,
    /// Time step and neighbour search.
    #[serde(default)]
    pub integration: IntegrationConfig,
    /// Packing generation.
    #[serde(default)]
    pub packing: PackingConfig,
    /// Run length.
    #[serde(default)]
    pub run: RunConfig,
    /// Output cadence.
    #[serde(default)]
    pub output: OutputConfig,
    /// Measurements of sliding scenes.
    #[serde(default)]
    pub measurements: MeasurementsConfig,
    /// Video frames (`thirdbody video`, `run --video`).
    #[serde(default)]
    pub video: super::VideoConfig,
    /// Size limits checked before anything is built.
    #[serde(default, skip_serializing_if = "super::LimitsConfig::is_default")]
    pub limits: super::LimitsConfig,
    /// The paper's sliding system.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sliding: Option<SlidingConfig>,
    /// Two bodies joined by one square junction (the junction test for d*).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub junction: Option<JunctionConfig>,
    /// A periodic bulk packing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bulk: Option<BulkConfig>,
    /// The load of a material test: a homogeneous deformation of the `[bulk]` box.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strain: Option<StrainConfig>,
    /// The box of an explicit-particle scene.
    #[serde(default, rename = "box", skip_serializing_if = "Option::is_none")]
    pub domain: Option<BoxConfig>,
    /// Explicit particles.
    #[serde(default, rename = "particle", skip_serializing_if = "Vec::is_empty")]
    pub particle: Vec<ParticleConfig>,
}

fn default_name() -> String {
    "scene".to_string()
}
fn default_seed() -> u64 {
    1
}

/// `[sliding]`: two bodies, one fixed, one dragged at constant velocity under a normal
/// pressure (SPEC §5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SlidingConfig {
    /// Box length L_x (periodic, sliding direction) \[L\]. Default 1.
    pub length: f64,
    /// Initial height H of the two halves together \[L\]. Default 1.
    pub height: f64,
    /// Thickness B along z (periodic) \[L\]. Default 0.03 (3 d0).
    pub thickness: f64,
    /// Thickness of each rigid layer, relative to d0 [-]. Default 1.5.
    pub rigid_layer: f64,
    /// Amplitude a of a corrugation of the rigid layers, relative to d0 [-]: a layer
    /// holds the particles whose centres lie within `rigid_layer` + a(1 + sin 2πx/λ) of
    /// the system's outer edge (the top layer's profile shifted by λ/4), so its teeth
    /// reach `rigid_layer` + 2a. Default 0: flat layers, as in the paper. A flat rigid
    /// surface is a ready-made slip plane (docs/study.md, "Why at a rigid layer?").
    pub layer_roughness: f64,
    /// Wavelength λ of the corrugation, relative to d0 [-], rounded so that the box
    /// length holds a whole number of them (at least one). Default 10.
    pub layer_wavelength: f64,
    /// Normal pressure p_N on the top body \[E\], with `normal = "pressure"`. Default 0.01.
    /// Under gap control the normal stress is measured instead (`p_n` in series.csv).
    pub pressure: f64,
    /// How the top body is held along y: "pressure" (default: free under the imposed
    /// p_N, as in the paper) or "gap" (its height imposed: held at its initial value,
    /// or closed by `gap_change` over `gap_ramp` of sliding; p_N is then measured).
    pub normal: NormalControl,
    /// Under gap control, the total compression of the gap, positive closing it \[L\].
    /// Default 0 (the initial height held).
    pub gap_change: f64,
    /// Under gap control, the sliding distance over which `gap_change` is applied
    /// linearly \[L\]. Default 0; must be > 0 when `gap_change` ≠ 0.
    pub gap_ramp: f64,
    /// Sliding velocity v of the top body [√(E/ρ)]. Default 0.1.
    pub velocity: f64,
    /// How the interface is made: "cut" (default: one stress-free packing cut at
    /// mid-height, the top half shifted laterally) or "independent" (two packings
    /// generated separately, the top one's x and z scaled to the bottom one's box).
    pub interface: Interface,
}

/// How the top body is held normal to the interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum NormalControl {
    /// Free along y under the imposed normal pressure p_N (the paper's loading).
    #[default]
    Pressure,
    /// Its height imposed (gap-controlled sliding); p_N measured.
    Gap,
}

/// How the two halves of the sliding system are made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Interface {
    /// One packing cut at mid-height; the top half shifted along x.
    #[default]
    Cut,
    /// Two independent packings.
    Independent,
}

impl Default for SlidingConfig {
    fn default() -> Self {
        SlidingConfig {
            length: 1.0,
            height: 1.0,
            thickness: 0.03,
            rigid_layer: 1.5,
            layer_roughness: 0.0,
            layer_wavelength: 10.0,
            pressure: 0.01,
            normal: NormalControl::Pressure,
            gap_change: 0.0,
            gap_ramp: 0.0,
            velocity: 0.1,
            interface: Interface::Cut,
        }
    }
}

/// `[bulk]`: a periodic packing with no bodies and no loads, optionally agitated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BulkConfig {
    /// Box lengths [L_x, L_y, L_z] \[L\]. Default [0.1, 0.1, 0.1].
    pub size: [f64; 3],
    /// Standard deviation of random initial velocities per component [√(E/ρ)]; the net
    /// momentum is removed. Default 0.
    pub agitation: f64,
}

impl Default for BulkConfig {
    fn default() -> Self {
        BulkConfig {
            size: [0.1, 0.1, 0.1],
            agitation: 0.0,
        }
    }
}

/// `[box]`: the box of an explicit-particle scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxConfig {
    /// Box lengths \[L\].
    pub size: [f64; 3],
    /// Periodicity per axis. Default all false.
    #[serde(default)]
    pub periodic: [bool; 3],
}

/// `[[particle]]`: one explicit particle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParticleConfig {
    /// Centre \[L\].
    pub position: [f64; 3],
    /// Radius \[L\].
    pub radius: f64,
    /// Initial velocity [√(E/ρ)]. Default zero.
    #[serde(default)]
    pub velocity: [f64; 3],
}
