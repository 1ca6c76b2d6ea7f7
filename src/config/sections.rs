//! The sections of a scene file shared by every scene: material, particle sizes,
//! integration, packing, run length and output cadence. Every field documents its unit
//! (reduced units: E = ρ = L = 1) and its default.

use crate::model::LargePairRule;
use crate::sim::Precision;
use serde::{Deserialize, Serialize};

/// `[material]`: the target material (SPEC §2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MaterialConfig {
    /// Tensile strength σ_m \[E\]. Default 0.1.
    pub strength: f64,
    /// Surface energy γ [E·L]. Give this or `critical_length`, not both.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub surface_energy: Option<f64>,
    /// Critical length d* = 32γE/σ_m² \[L\]; γ is derived from it. Default 0.1 when neither
    /// it nor `surface_energy` is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_length: Option<f64>,
    /// Restitution coefficient η [-], in [0, 1]. Default 0.95.
    pub restitution: f64,
    /// Rule for pairs with r_i + r_j > d_m: "strength" (default), "energy" or "range".
    pub large_pair_rule: LargePairRule,
    /// Poisson ratio ν of the full 2022 law [-], in [0, 0.25]. 0.25 (default) is the
    /// 2023 paper's normal-only law; below it pairs also carry a tangential spring with
    /// history, capped at A_t σ_t,max, and the particles rotate (SPEC §2).
    pub poisson_ratio: f64,
    /// Largest tangential stress of a pair σ_t,max \[E\] (ν < 0.25). Default: σ_m
    /// (`strength`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shear_strength: Option<f64>,
}

impl Default for MaterialConfig {
    fn default() -> Self {
        MaterialConfig {
            strength: 0.1,
            surface_energy: None,
            critical_length: None,
            restitution: 0.95,
            large_pair_rule: LargePairRule::Strength,
            poisson_ratio: crate::model::NORMAL_ONLY_POISSON_RATIO,
            shear_strength: None,
        }
    }
}

/// `[particles]`: the size distribution (SPEC §4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ParticlesConfig {
    /// Mode d0 of the log-normal diameter distribution \[L\]. Default 0.01.
    pub diameter: f64,
    /// Standard deviation of the diameters, relative to d0 [-]; 0 = monodisperse.
    /// Default 0.1.
    pub size_std: f64,
    /// Lower truncation of the diameters, relative to d0 [-]. Default 0.75.
    pub size_min: f64,
    /// Upper truncation of the diameters, relative to d0 [-]. Default 1.25.
    pub size_max: f64,
    /// Particle material density \[ρ\]. Default 1.
    pub density: f64,
}

impl Default for ParticlesConfig {
    fn default() -> Self {
        ParticlesConfig {
            diameter: 0.01,
            size_std: 0.1,
            size_min: 0.75,
            size_max: 1.25,
            density: 1.0,
        }
    }
}

/// `[integration]`: time step and neighbour search (SPEC §3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntegrationConfig {
    /// C_dt in dt = C_dt·√(m_min/k_max) [-]. Default 0.1.
    pub dt_factor: f64,
    /// Verlet skin, relative to d0 [-]. Default 0.3.
    pub skin: f64,
    /// Blow-up threshold: largest displacement in one step, relative to d0 [-].
    /// Default 0.1.
    pub max_step_displacement: f64,
    /// Precision of the pair kernel: `"f64"` (default) or `"mixed"` (pair geometry,
    /// constants and forces in f32, positions and force sums in f64).
    pub precision: Precision,
}

impl Default for IntegrationConfig {
    fn default() -> Self {
        IntegrationConfig {
            dt_factor: 0.1,
            skin: 0.3,
            max_step_displacement: 0.1,
            precision: Precision::Double,
        }
    }
}

/// `[packing]`: generation of stress-free random packings (SPEC §4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PackingConfig {
    /// Solid fraction used to choose the particle count: N = φ·V_box/⟨v⟩ [-].
    /// Default 0.64.
    pub fraction: f64,
    /// Solid fraction at insertion (random positions, overlaps allowed), at most
    /// `fraction` [-]. Default 0.64 (= the default `fraction`): the particles are inserted
    /// into the target box, with overlaps, and relaxed from there, as the paper describes
    /// ("inserting the particles at random positions into the system", then a damped
    /// relaxation that minimises the overlaps). A lower value inserts them in an enlarged
    /// box and compresses it without cohesion first (0.3, the earlier default); that
    /// compression stops on a rate-dependent pressure
    /// before the packing jams and delivers looser, softer packings (φ ≈ 0.59 against
    /// 0.66 in a 10 d0 cube, E ≈ 0.28 against 0.46 E; docs/calibration.md).
    pub insertion_fraction: f64,
    /// Accepted |mean stress| of the delivered packing \[E\]. Default 1e-5.
    pub stress_tolerance: f64,
    /// Largest number of relaxation steps before giving up [-]. Default 200000.
    pub max_steps: u64,
    /// C_dt of the relaxation [-], independent of `integration.dt_factor` so that runs
    /// at different time steps start from the same packing. Default 0.1.
    pub dt_factor: f64,
    /// Relax to zero stress under the full cohesive law (stage B, SPEC §4). Default
    /// true. `false` stops after the cohesion-free jamming stage (overlaps removed, a
    /// small pressure of max(10·tolerance, 1e-3 E)): cohesion then switches on when the
    /// run starts, so a box whose lengths are held (x and z of the sliding scene) starts
    /// in tension. A protocol variant for experiments (docs/calibration.md), not the
    /// SPEC's packing.
    pub relax_with_cohesion: bool,
}

impl Default for PackingConfig {
    fn default() -> Self {
        PackingConfig {
            fraction: 0.64,
            insertion_fraction: 0.64,
            stress_tolerance: 1e-5,
            max_steps: 200_000,
            dt_factor: 0.1,
            relax_with_cohesion: true,
        }
    }
}

/// `[run]`: how long to run. Give at most one of `distance`, `steps`, `time`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct RunConfig {
    /// Sliding distance \[L\] (sliding scenes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
    /// Number of steps.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<u64>,
    /// Simulated time [L/√(E/ρ)].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
}

/// `[output]`: what is written and how often.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutputConfig {
    /// Frame interval in simulated time [L/√(E/ρ)]; a frame is a row of `series.csv` and
    /// a snapshot for the measurements. Default 0.5 (a sliding distance of 0.05 L at
    /// v = 0.1). Ignored when `frame_steps` is given.
    pub frame_time: f64,
    /// Frame interval in steps (overrides `frame_time`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frame_steps: Option<u64>,
    /// Particle dump interval in simulated time [L/√(E/ρ)]: an extended XYZ file
    /// `dumps/frame_<step>.xyz` (OVITO, ParaView) every so often. Default: no dumps.
    /// Ignored when `dump_steps` is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dump_time: Option<f64>,
    /// Particle dump interval in steps (overrides `dump_time`). Default: no dumps.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dump_steps: Option<u64>,
    /// Most particles drawn per frame in the viewer and the `.rrd` recording [-]. Above
    /// it, every k-th particle by id is drawn, k = ⌈N / max_points⌉ (the same particles
    /// in every frame). Default 200000 (the paper's system, 3.5e4 particles, is drawn
    /// whole).
    pub max_points: u64,
    /// Draw the particles of wear particles again in a highlight colour, as the entity
    /// `particles/wear_particles` (they can be hidden in the viewer). Default true.
    pub highlight_wear_particles: bool,
    /// Discrete colour bands of the initial-height colormap (viridis) [-]; 0 = a
    /// continuous colormap. Default 10.
    pub color_bands: u32,
}

impl Default for OutputConfig {
    fn default() -> Self {
        OutputConfig {
            frame_time: 0.5,
            frame_steps: None,
            dump_time: None,
            dump_steps: None,
            max_points: 200_000,
            highlight_wear_particles: true,
            color_bands: 10,
        }
    }
}
