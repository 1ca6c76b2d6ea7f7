//! Builds a runnable scene from its configuration: only the parts it declares.

use super::{
    assemble_junction, assemble_sliding, assemble_sliding_independent, generate_packing,
    run_and_frame_steps, time_step, JunctionSetup, LayerProfile, Packing, PackingProgress,
    PackingReport, PackingSpec, SizeDistribution, SlidingSetup,
};
use crate::config::{
    BulkConfig, Interface, JunctionConfig, NormalControl, SceneConfig, SlidingConfig,
};
use crate::model::{large_pair_fraction, PairLaw};
use crate::sim::{BlowUp, BodyKind, Domain, Particles, Simulation, SimulationSettings};
use glam::DVec3;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use thiserror::Error;

/// Where packings come from: generated, or from a cache the caller keeps.
pub trait PackingSource {
    /// The packing of `spec` (generated if not available).
    fn packing(
        &mut self,
        spec: &PackingSpec,
        progress: &mut dyn FnMut(PackingProgress),
    ) -> Result<Packing, BlowUp>;
}

/// Verlet skin of packing relaxations, relative to d0 (fixed, so the packing does not
/// depend on the run's skin).
pub const PACKING_SKIN: f64 = 0.3;

/// Generates every packing afresh.
pub struct GeneratePackings;

impl PackingSource for GeneratePackings {
    fn packing(
        &mut self,
        spec: &PackingSpec,
        progress: &mut dyn FnMut(PackingProgress),
    ) -> Result<Packing, BlowUp> {
        generate_packing(spec, progress)
    }
}

/// What kind of system a scene holds, with what its measurements need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SceneKind {
    /// The sliding system: bodies 0 (bottom, fixed) and 1 (top, driven).
    Sliding {
        /// Imposed normal pressure p_N \[E\].
        pressure: f64,
        /// Sliding velocity v [√(E/ρ)].
        velocity: f64,
        /// Initial height H0 \[L\].
        initial_height: f64,
        /// Initial bulk solid fraction ρ0/ρ of the packings [-].
        initial_density: f64,
        /// Height of the bottom of the system (bottom of the fixed layer) \[L\].
        bottom: f64,
        /// Thickness of each rigid layer \[L\].
        rigid_layer: f64,
        /// Reference diameter d0 \[L\].
        diameter: f64,
    },
    /// The junction test: bodies 0 (bottom, fixed) and 1 (top, dragged without normal
    /// load) joined by one square junction.
    Junction {
        /// Junction side d \[L\].
        size: f64,
        /// x-velocity of the top body [√(E/ρ)].
        velocity: f64,
        /// Thickness B \[L\].
        thickness: f64,
        /// Solid fraction φ0 of the packing the system was cut from [-].
        solid_fraction: f64,
    },
    /// A periodic bulk packing (loaded by `[strain]` in material tests).
    Bulk,
    /// Explicit particles.
    Particles,
}

/// A scene ready to run.
#[derive(Debug, Clone)]
pub struct Scene {
    /// Scene name.
    pub name: String,
    /// The simulation.
    pub sim: Simulation,
    /// What it is.
    pub kind: SceneKind,
    /// Steps of the run.
    pub run_steps: u64,
    /// Steps between frames.
    pub frame_steps: u64,
    /// Reports of the packings it was built from.
    pub packings: Vec<PackingReport>,
    /// Fraction of size pairs beyond the validity limit d_m.
    pub large_pair_fraction: f64,
}

/// Why a scene could not be built.
#[derive(Debug, Error)]
pub enum SceneError {
    /// The material is invalid.
    #[error("material: {0}")]
    Material(#[from] crate::model::MaterialError),
    /// A packing blew up while relaxing.
    #[error("packing generation: {0}")]
    Packing(#[from] BlowUp),
    /// The scene is too large, or one of its counts does not fit.
    #[error("scene size: {0}")]
    Size(#[from] super::SizeError),
}

/// The size distribution of a scene.
pub fn size_distribution(config: &SceneConfig) -> SizeDistribution {
    let p = &config.particles;
    SizeDistribution {
        mode: p.diameter,
        relative_std: p.size_std,
        min: p.size_min,
        max: p.size_max,
    }
}

/// The packing specifications a scene needs (none for explicit particles).
pub fn packing_specs(config: &SceneConfig) -> Result<Vec<PackingSpec>, SceneError> {
    // Relaxed under the normal-only law whatever ν: the same stress-free packing (see
    // `Material::normal_only`), so one cached packing serves every ν.
    let material = config.material()?.normal_only();
    let base = |lengths: DVec3, movable: [bool; 3], stream: u64| PackingSpec {
        lengths,
        movable,
        sizes: size_distribution(config),
        density: config.particles.density,
        material,
        fraction: config.packing.fraction,
        insertion_fraction: config.packing.insertion_fraction,
        relax_with_cohesion: config.packing.relax_with_cohesion,
        stress_tolerance: config.packing.stress_tolerance,
        max_steps: config.packing.max_steps,
        dt_factor: config.packing.dt_factor,
        skin: PACKING_SKIN * config.particles.diameter,
        seed: config.seed,
        stream,
    };
    if let Some(s) = &config.sliding {
        match s.interface {
            Interface::Cut => {
                let whole = DVec3::new(s.length, s.height, s.thickness);
                Ok(vec![base(whole, [true; 3], 1)])
            }
            Interface::Independent => {
                let half = DVec3::new(s.length, 0.5 * s.height, s.thickness);
                Ok(vec![base(half, [true; 3], 1), base(half, [true; 3], 2)])
            }
        }
    } else if let Some(j) = &config.junction {
        // The box does not depend on the junction size: a sweep shares one packing.
        Ok(vec![base(
            DVec3::new(j.length, j.height, j.thickness),
            [true; 3],
            5,
        )])
    } else if let Some(b) = &config.bulk {
        Ok(vec![base(DVec3::from_array(b.size), [true; 3], 3)])
    } else {
        Ok(Vec::new())
    }
}

/// The time step of a scene: dt = C_dt √(m_min/k_max) over the radii that can occur.
pub fn scene_time_step(config: &SceneConfig) -> Result<f64, SceneError> {
    let law = PairLaw::new(&config.material()?);
    let (r_min, r_max) = radius_bounds(config);
    Ok(time_step(
        config.integration.dt_factor,
        &law,
        config.particles.density,
        r_min,
        r_max,
    ))
}

/// Smallest and largest radius that can occur in the scene \[L\].
pub fn radius_bounds(config: &SceneConfig) -> (f64, f64) {
    if config.particle.is_empty() {
        size_distribution(config).radius_bounds()
    } else {
        let rs = config.particle.iter().map(|p| p.radius);
        (
            rs.clone().fold(f64::INFINITY, f64::min),
            rs.fold(0.0, f64::max),
        )
    }
}

/// Builds the scene.
pub fn build_scene(
    config: &SceneConfig,
    packings: &mut dyn PackingSource,
    progress: &mut dyn FnMut(PackingProgress),
) -> Result<Scene, SceneError> {
    let material = config.material()?;
    let law = PairLaw::new(&material);
    let dt = scene_time_step(config)?;
    let d0 = config.particles.diameter;
    let settings = SimulationSettings {
        dt,
        skin: config.integration.skin * d0,
        reference_diameter: d0,
        max_step_displacement: config.integration.max_step_displacement,
        precision: config.integration.precision,
        global_damping: 0.0,
    };
    // Nothing is allocated before the sizes are checked (the memory only against
    // `limits.max_memory` here: the caller knows the machine).
    super::Footprint::of(config)?.check(config, None)?;
    let specs = packing_specs(config)?;
    let mut made = Vec::new();
    for spec in &specs {
        made.push(packings.packing(spec, progress)?);
    }
    let reports = made.iter().map(|p| p.report).collect();
    let (sim, kind) = if let Some(s) = &config.sliding {
        sliding_scene(config, s, &made, law, settings)
    } else if let Some(j) = &config.junction {
        junction_scene(config, j, &made[0], law, settings)
    } else if let Some(b) = &config.bulk {
        bulk_scene(config, b, &made[0], law, settings)
    } else {
        listed_scene(config, law, settings)
    };
    let radii: Vec<f64> = sim.particles.radius.clone();
    let (run_steps, frame_steps) = run_and_frame_steps(config, dt)?;
    Ok(Scene {
        name: config.name.clone(),
        large_pair_fraction: large_pair_fraction(&radii, material.max_pair_diameter()),
        sim,
        kind,
        run_steps,
        frame_steps,
        packings: reports,
    })
}

/// The sliding system: two bodies cut from one packing (or two), rigid layers, the top
/// body dragged under the pressure or at a controlled gap.
fn sliding_scene(
    config: &SceneConfig,
    s: &SlidingConfig,
    made: &[Packing],
    law: PairLaw,
    settings: SimulationSettings,
) -> (Simulation, SceneKind) {
    let d0 = config.particles.diameter;
    let setup = SlidingSetup {
        rigid_layer: s.rigid_layer * d0,
        roughness: s.layer_roughness * d0,
        wavelength: s.layer_wavelength * d0,
        pressure: s.pressure,
        velocity: s.velocity,
        density: config.particles.density,
    };
    // The top half's lateral offset: a quarter to three quarters of L_x, seeded.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(config.seed);
    rng.set_stream(7);
    let offset = made[0].lengths.x * (0.25 + 0.5 * rand::Rng::random::<f64>(&mut rng));
    let (particles, mut bodies, height) = match s.interface {
        Interface::Cut => assemble_sliding(&made[0], offset, &setup),
        Interface::Independent => assemble_sliding_independent(&made[0], &made[1], &setup),
    };
    if s.normal == NormalControl::Gap {
        bodies[crate::scene::TOP].kind = BodyKind::GapControlled {
            velocity_x: s.velocity,
            gap_change: s.gap_change,
            gap_ramp: s.gap_ramp,
        };
    }
    let bottom = (0..particles.len())
        .filter(|&i| particles.body[i] == crate::scene::BOTTOM as u8)
        .map(|i| particles.position[i].y - particles.radius[i])
        .fold(f64::INFINITY, f64::min);
    let domain = Domain::new(
        DVec3::new(made[0].lengths.x, height, made[0].lengths.z),
        [true, false, true],
    );
    let initial_density = made.iter().map(|p| p.report.fraction).sum::<f64>() / made.len() as f64;
    let sim = Simulation::new(particles, domain, law, bodies, settings);
    (
        sim,
        SceneKind::Sliding {
            pressure: s.pressure,
            velocity: s.velocity,
            initial_height: height,
            initial_density,
            bottom,
            // To the teeth's tips: the measurements exclude the layers.
            rigid_layer: setup.rigid_layer
                + LayerProfile::new(setup.roughness, setup.wavelength, made[0].lengths.x).crest(),
            diameter: d0,
        },
    )
}

/// The junction test: a junction of size `j.size` between two rigid layers.
fn junction_scene(
    config: &SceneConfig,
    j: &JunctionConfig,
    packing: &Packing,
    law: PairLaw,
    settings: SimulationSettings,
) -> (Simulation, SceneKind) {
    let d0 = config.particles.diameter;
    let setup = JunctionSetup {
        size: j.size,
        centre: j.position * packing.lengths.x,
        rigid_layer: j.rigid_layer * d0,
        velocity: j.velocity,
        density: config.particles.density,
    };
    let (particles, bodies) = assemble_junction(packing, &setup);
    let domain = Domain::new(packing.lengths, [true, false, true]);
    (
        Simulation::new(particles, domain, law, bodies, settings),
        SceneKind::Junction {
            size: j.size,
            velocity: j.velocity,
            thickness: packing.lengths.z,
            solid_fraction: packing.report.fraction,
        },
    )
}

/// A periodic bulk sample of the packing, agitated with seeded random velocities.
fn bulk_scene(
    config: &SceneConfig,
    b: &BulkConfig,
    packing: &Packing,
    law: PairLaw,
    settings: SimulationSettings,
) -> (Simulation, SceneKind) {
    let mut particles = Particles::default();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(config.seed);
    rng.set_stream(4);
    let normal = Normal::new(0.0, b.agitation.max(0.0)).ok();
    for (p, &r) in packing.positions.iter().zip(&packing.radii) {
        let v = match (&normal, b.agitation > 0.0) {
            (Some(n), true) => {
                DVec3::new(n.sample(&mut rng), n.sample(&mut rng), n.sample(&mut rng))
            }
            _ => DVec3::ZERO,
        };
        particles.push(*p, v, r, config.particles.density);
    }
    remove_net_momentum(&mut particles);
    let domain = Domain::new(packing.lengths, [true; 3]);
    (
        Simulation::new(particles, domain, law, Vec::new(), settings),
        SceneKind::Bulk,
    )
}

/// The particles listed in the scene file, in its domain (a unit box by default).
fn listed_scene(
    config: &SceneConfig,
    law: PairLaw,
    settings: SimulationSettings,
) -> (Simulation, SceneKind) {
    let mut particles = Particles::default();
    for q in &config.particle {
        particles.push(
            DVec3::from_array(q.position),
            DVec3::from_array(q.velocity),
            q.radius,
            config.particles.density,
        );
    }
    let (bx, periodic) = match &config.domain {
        Some(b) => (DVec3::from_array(b.size), b.periodic),
        None => (DVec3::ONE, [false; 3]),
    };
    (
        Simulation::new(
            particles,
            Domain::new(bx, periodic),
            law,
            Vec::new(),
            settings,
        ),
        SceneKind::Particles,
    )
}

/// Subtracts the mass-weighted mean velocity.
fn remove_net_momentum(p: &mut Particles) {
    let m: f64 = p.mass.iter().sum();
    if m <= 0.0 {
        return;
    }
    let mom: DVec3 = p.mass.iter().zip(&p.velocity).map(|(m, v)| *m * *v).sum();
    let mean = mom / m;
    for v in &mut p.velocity {
        *v -= mean;
    }
}
