//! Random packings relaxed to zero mean stress (SPEC §4).
//!
//! Algorithm (seeded, reproducible):
//! 1. Draw diameters until the solid volume reaches `fraction`·V of the target box.
//! 2. Insert them at uniformly random positions in a box enlarged along the movable axes
//!    to the solid fraction `insertion_fraction` (overlaps allowed). With
//!    `insertion_fraction` = `fraction` (the scene default) the box is the target box and
//!    the relaxation starts from the overlaps, as the paper describes; stage A then only
//!    holds the box while the repulsion removes them.
//! 3. Stage A, cohesion off: a damped simulation (pair damping at η = 0 plus a global
//!    viscous drag of rate 2π c/L, c = √(E/ρ), which damps the box's fundamental
//!    mode critically) while the movable box axes shrink together (never grow), until
//!    the pressure reaches 0.8 of a small positive target P_A = max(10·tolerance, 1e-3 E)
//!    with the kinetic energy below the elastic energy at P_A: jammed and at rest.
//! 4. Stage B, the full cohesive law: each movable axis follows its own normal stress
//!    to zero; it ends when every movable σ_aa and the mean stress are below the
//!    tolerance and the kinetic energy is below the elastic energy of the tolerance
//!    stress (tolerance²/2E per unit volume).
//!
//! With a dilute insertion (e.g. 0.3) stage A is not a jamming protocol: the drag makes
//! the compressed packing overdamped, so its pressure reaches P_A while it still flows
//! (viscous stress at the compression rate, with a kinetic energy below the test) at
//! φ ≈ 0.55 for d0 = 0.01 L, well below frictionless jamming (≈ 0.64); held at that
//! volume its pressure decays (halving every ≈ 0.5 L/√(E/ρ) at φ = 0.60). Cohesion then
//! arrests a loose network (≈ 4 overlapping neighbours): φ ≈ 0.59, E ≈ 0.28 E in a
//! 10 d0 cube against φ ≈ 0.66, E ≈ 0.46 E from insertion at the target fraction
//! (docs/calibration.md, "Why the solid is softer than the target").
//!
//! Switching cohesion on puts the packing in tension (≈ 1e-2 E for σ_m = 0.1 E): it
//! contracts by about a percent. An axis held fixed keeps that tension (measured with
//! L_x, L_z fixed: σ_xx ≈ σ_zz ≈ +4.7e-3 E while σ_yy ≈ −8.8e-3 E at zero mean
//! stress), which is why the sliding system is cut from one packing with every axis
//! free rather than stacked from two boxes of imposed L_x.

use super::SizeDistribution;
use crate::codec::fnv1a;
use crate::model::{Material, PairLaw};
use crate::sim::{
    virial_stress, BlowUp, Domain, Particles, Precision, Simulation, SimulationSettings,
};
use glam::{DMat3, DVec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Version of the generation algorithm; part of the cache key. 7: the Verlet skin shrinks
/// in boxes too thin for it, and a periodic axis is held at the minimum-image limit.
/// 8: the list holds every periodic image within reach and keeps the full skin in thin
/// boxes (other rebuild steps and list order, so other round-off). 9: each periodic
/// image from the cell offset, not a minimum image per candidate (other list order, so
/// other round-off). 10: a movable axis is held at the pair reach plus half the skin
/// (it was held at twice the pair reach, which kept the B = 3 d0 packings of the
/// δ_f = 0.25 d0 materials, σ_m = 0.2 E or d* = 0.2 L, in tension along z).
pub const PACKING_ALGORITHM_VERSION: u32 = 10;

/// Everything that determines a packing.
#[derive(Debug, Clone, PartialEq)]
pub struct PackingSpec {
    /// Target box lengths \[L\].
    pub lengths: DVec3,
    /// Box axes allowed to move during relaxation.
    pub movable: [bool; 3],
    /// Diameter distribution.
    pub sizes: SizeDistribution,
    /// Particle density \[ρ\].
    pub density: f64,
    /// The material whose cohesive law the packing must be stress-free under.
    pub material: Material,
    /// Solid fraction choosing the particle count [-].
    pub fraction: f64,
    /// Solid fraction at insertion [-].
    pub insertion_fraction: f64,
    /// Accepted |mean stress| \[E\].
    pub stress_tolerance: f64,
    /// Step budget.
    pub max_steps: u64,
    /// Time step factor C_dt [-].
    pub dt_factor: f64,
    /// Verlet skin \[L\].
    pub skin: f64,
    /// Random seed.
    pub seed: u64,
    /// Random stream (independent packings from one seed, e.g. the two halves).
    pub stream: u64,
    /// Run stage B (zero stress under the full cohesive law); false delivers the jammed
    /// cohesion-free packing of stage A.
    pub relax_with_cohesion: bool,
}

/// What the relaxation reached.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PackingReport {
    /// Final contact stress tensor, tension positive \[E\] (rows).
    pub stress: [[f64; 3]; 3],
    /// Mean stress tr(σ)/3 \[E\].
    pub mean_stress: f64,
    /// Solid volume fraction [-].
    pub fraction: f64,
    /// Mean number of interacting neighbours per particle (gap ≤ δ_cut) [-].
    pub coordination: f64,
    /// Mean number of overlapping neighbours per particle (gap < 0) [-].
    pub contact_coordination: f64,
    /// Relaxation steps used.
    pub steps: u64,
    /// True when the tolerance was reached within the step budget.
    pub converged: bool,
}

/// A relaxed packing in a periodic box.
#[derive(Debug, Clone, PartialEq)]
pub struct Packing {
    /// Box lengths \[L\].
    pub lengths: DVec3,
    /// Centres, wrapped into the box \[L\].
    pub positions: Vec<DVec3>,
    /// Radii \[L\].
    pub radii: Vec<f64>,
    /// Relaxation report.
    pub report: PackingReport,
}

/// Progress of a packing generation.
#[derive(Debug, Clone, Copy)]
pub struct PackingProgress {
    /// Steps so far.
    pub steps: u64,
    /// Stage: 'A' (jamming, no cohesion) or 'B' (cohesive, zero stress).
    pub stage: char,
    /// Current mean stress \[E\].
    pub mean_stress: f64,
    /// Current solid fraction [-].
    pub fraction: f64,
    /// Kinetic energy [E·L³].
    pub kinetic_energy: f64,
    /// Diagonal of the stress tensor \[E\].
    pub stress_diagonal: [f64; 3],
}

impl PackingProgress {
    /// One line for a spinner or a status: the stage, the steps and the mean stress.
    pub fn line(&self) -> String {
        format!(
            "generating packing: stage {} step {} mean stress {:+.2e} E",
            self.stage, self.steps, self.mean_stress
        )
    }
}

impl PackingSpec {
    /// A stable textual key of every parameter (floats by their bits) and the algorithm
    /// version, hashed with FNV-1a 64: the cache key.
    pub fn key(&self) -> String {
        let mut text = format!("v{PACKING_ALGORITHM_VERSION}");
        let mut f = |x: f64| text.push_str(&format!(":{:016x}", x.to_bits()));
        for a in 0..3 {
            f(self.lengths[a]);
        }
        f(self.sizes.mode);
        f(self.sizes.relative_std);
        f(self.sizes.min);
        f(self.sizes.max);
        f(self.density);
        f(self.material.youngs_modulus);
        f(self.material.strength);
        f(self.material.surface_energy);
        f(self.material.restitution);
        f(self.fraction);
        f(self.insertion_fraction);
        f(self.stress_tolerance);
        f(self.dt_factor);
        f(self.skin);
        text.push_str(&format!(
            ":{:?}:{}:{}:{}:{}",
            self.movable,
            self.material.large_pair_rule.as_str(),
            self.max_steps,
            self.seed,
            self.stream
        ));
        // Only the variant extends the key, so the default's cached packings stay valid.
        if !self.relax_with_cohesion {
            text.push_str(":stage-a-only");
        }
        format!("{:016x}", fnv1a(text.as_bytes()))
    }
}

/// Time step dt = C_dt·√(m_min/k_max) for radii in [r_min, r_max] [L/√(E/ρ)].
pub fn time_step(dt_factor: f64, law: &PairLaw, density: f64, r_min: f64, r_max: f64) -> f64 {
    let m_min = density * 4.0 / 3.0 * std::f64::consts::PI * r_min.powi(3);
    dt_factor * (m_min / law.max_stiffness(r_max)).sqrt()
}

/// Generates a packing. `progress` is called every few hundred steps.
pub fn generate_packing(
    spec: &PackingSpec,
    progress: &mut dyn FnMut(PackingProgress),
) -> Result<Packing, BlowUp> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    rng.set_stream(spec.stream);
    let (radii, solid) = draw_radii(spec, &mut rng);
    let lengths = insertion_lengths(spec, solid);
    let particles = insert(spec, &radii, lengths, &mut rng);
    let (r_min, r_max) = spec.sizes.radius_bounds();
    let law_full = PairLaw::new(&spec.material).with_restitution(0.0);
    let dt = time_step(spec.dt_factor, &law_full, spec.density, r_min, r_max);
    let l_max = largest_movable_length(spec);
    let mut sim = relaxation_simulation(spec, particles, lengths, &law_full, dt, l_max);
    let control = BoxControl::new(spec, dt, l_max);
    let solid_volume = sim.particles.solid_volume();
    let converged = relax(&mut sim, spec, law_full, &control, solid_volume, progress)?;
    Ok(relaxed_packing(&mut sim, converged, solid_volume))
}

/// Step 1: diameters drawn until the solid volume reaches `fraction`·V (the last one
/// kept when it brings the volume closer); the radii and their solid volume.
fn draw_radii(spec: &PackingSpec, rng: &mut ChaCha8Rng) -> (Vec<f64>, f64) {
    let target_volume = spec.fraction * spec.lengths.x * spec.lengths.y * spec.lengths.z;
    let mut radii = Vec::new();
    let mut solid = 0.0;
    loop {
        let r = 0.5 * spec.sizes.sample(rng);
        let v = 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
        if solid + 0.5 * v > target_volume && !radii.is_empty() {
            break;
        }
        radii.push(r);
        solid += v;
    }
    (radii, solid)
}

/// Step 2: the box of the insertion, the target box with its movable axes grown
/// together to the solid fraction `insertion_fraction` of the `solid` volume.
fn insertion_lengths(spec: &PackingSpec, solid: f64) -> DVec3 {
    let movable = spec.movable.iter().filter(|&&m| m).count().max(1) as f64;
    let box_volume = spec.lengths.x * spec.lengths.y * spec.lengths.z;
    let grow = (solid / spec.insertion_fraction / box_volume).powf(1.0 / movable);
    let mut lengths = spec.lengths;
    for a in 0..3 {
        if spec.movable[a] {
            lengths[a] *= grow;
        }
    }
    lengths
}

/// Step 2: the particles at rest at uniformly random positions in the box `lengths`.
fn insert(spec: &PackingSpec, radii: &[f64], lengths: DVec3, rng: &mut ChaCha8Rng) -> Particles {
    let mut particles = Particles::default();
    for &r in radii {
        let p = DVec3::new(
            rng.random::<f64>() * lengths.x,
            rng.random::<f64>() * lengths.y,
            rng.random::<f64>() * lengths.z,
        );
        particles.push(p, DVec3::ZERO, r, spec.density);
    }
    particles
}

/// The longest movable target length, at least one diameter [L].
fn largest_movable_length(spec: &PackingSpec) -> f64 {
    (0..3)
        .filter(|&a| spec.movable[a])
        .map(|a| spec.lengths[a])
        .fold(0.0, f64::max)
        .max(spec.sizes.mode)
}

/// The simulation of the relaxation, periodic in every axis, starting under the law
/// without cohesion (stage A), with the global drag of rate 2π/`l_max`.
fn relaxation_simulation(
    spec: &PackingSpec,
    particles: Particles,
    lengths: DVec3,
    law_full: &PairLaw,
    dt: f64,
    l_max: f64,
) -> Simulation {
    let settings = SimulationSettings {
        dt,
        skin: spec.skin,
        reference_diameter: spec.sizes.mode,
        max_step_displacement: 0.5,
        // Packings are the reference state of every run: always f64.
        precision: Precision::Double,
        global_damping: 2.0 * std::f64::consts::PI / l_max,
    };
    let domain = Domain::new(lengths, [true; 3]);
    Simulation::new(
        particles,
        domain,
        law_full.without_cohesion(),
        Vec::new(),
        settings,
    )
}

/// The box control of the relaxation.
struct BoxControl {
    /// Accepted stress [E].
    tol: f64,
    /// Stage A's target pressure P_A [E].
    p_jam: f64,
    /// Relaxation time τ = 2 L/c of the strain rate (P − P*)/(K τ), K ≈ E.
    tau: f64,
    /// Largest strain rate, 0.1 c/L.
    rate_max: f64,
    /// Time step [L/√(E/ρ)].
    dt: f64,
    /// Steps between two box updates.
    every: u64,
}

impl BoxControl {
    fn new(spec: &PackingSpec, dt: f64, l_max: f64) -> Self {
        let tol = spec.stress_tolerance;
        BoxControl {
            tol,
            p_jam: (10.0 * tol).max(1e-3),
            // Box control: strain rate = (P − P*)/(K τ), K ≈ E, τ = 2 L/c, at most 0.1 c/L.
            tau: 2.0 * l_max,
            rate_max: 0.1 / l_max,
            dt,
            every: 10,
        }
    }
}

/// The state of the relaxation after a control period.
struct Sample {
    /// Contact stress tensor, tension positive [E].
    sigma: DMat3,
    /// tr(σ)/3 [E].
    mean_stress: f64,
    /// Box volume [L³].
    volume: f64,
    /// Kinetic energy [E·L³].
    ke: f64,
}

impl Sample {
    fn of(sim: &Simulation) -> Self {
        let (volume, sigma) = contact_stress(sim);
        Sample {
            sigma,
            mean_stress: (sigma.x_axis.x + sigma.y_axis.y + sigma.z_axis.z) / 3.0,
            volume,
            ke: sim.kinetic_energy(),
        }
    }

    /// σ_xx, σ_yy, σ_zz [E].
    fn diagonal(&self) -> [f64; 3] {
        [
            self.sigma.x_axis.x,
            self.sigma.y_axis.y,
            self.sigma.z_axis.z,
        ]
    }

    /// Quasi-static: kinetic energy below the elastic energy of the stress `p`.
    fn quiet(&self, p: f64) -> bool {
        self.ke < 0.5 * p * p * self.volume
    }
}

/// The box volume and the contact stress tensor of `sim`.
fn contact_stress(sim: &Simulation) -> (f64, DMat3) {
    let volume = sim.domain.volume();
    let sigma = virial_stress(
        &sim.particles,
        &sim.neighbours,
        &sim.law,
        &sim.domain,
        volume,
    );
    (volume, sigma)
}

/// Steps 3 and 4: stage A, then (when asked for) stage B, until converged (true) or
/// out of steps (false). The law is the full one when this returns converged.
fn relax(
    sim: &mut Simulation,
    spec: &PackingSpec,
    law_full: PairLaw,
    control: &BoxControl,
    solid_volume: f64,
    progress: &mut dyn FnMut(PackingProgress),
) -> Result<bool, BlowUp> {
    let mut stage = 'A';
    let mut stage_steps = 0u64;
    loop {
        sim.run(control.every)?;
        stage_steps += control.every;
        let now = Sample::of(sim);
        if sim.step.is_multiple_of(500) {
            progress(PackingProgress {
                steps: sim.step,
                stage,
                mean_stress: now.mean_stress,
                fraction: solid_volume / now.volume,
                kinetic_energy: now.ke,
                stress_diagonal: now.diagonal(),
            });
        }
        let pressure = -now.mean_stress;
        if stage == 'A' && pressure >= 0.8 * control.p_jam && now.quiet(control.p_jam) {
            // Without stage B: report the stress the run will start from, under the
            // full law.
            sim.set_law(law_full);
            if !spec.relax_with_cohesion {
                return Ok(true);
            }
            stage = 'B';
            stage_steps = 0;
            continue;
        }
        let worst = (0..3)
            .filter(|&a| spec.movable[a])
            .map(|a| now.diagonal()[a].abs())
            .fold(now.mean_stress.abs(), f64::max);
        let settled = stage_steps >= 20 * control.every && worst < control.tol;
        if stage == 'B' && settled && now.quiet(control.tol) {
            return Ok(true);
        }
        if sim.step >= spec.max_steps {
            return Ok(false);
        }
        let s = hold_at_reach(sim, spec, box_scaling(spec, control, stage, &now));
        rescale(sim, s);
    }
}

/// The factor of each box length over the next control period. Stage A: every movable
/// axis at the same rate, relative pressure error, so the box compresses at the full
/// rate until the pressure approaches P_A. Stage B: each movable axis on its own normal
/// stress (σ_aa → 0), rate −σ_aa/(K τ) with K ≈ E (the packing's uniaxial stiffness is
/// of order E).
fn box_scaling(spec: &PackingSpec, control: &BoxControl, stage: char, now: &Sample) -> DVec3 {
    let pressure = -now.mean_stress;
    let target = if stage == 'A' { control.p_jam } else { 0.0 };
    let diagonal = now.diagonal();
    let rate_max = control.rate_max;
    let mut s = DVec3::ONE;
    for a in 0..3 {
        if spec.movable[a] {
            let rate = if stage == 'A' {
                // Compress while below P_A, never expand: a packing that has
                // jammed stays jammed while the damping quiets it.
                -rate_max * (1.0 - pressure / target).clamp(0.0, 1.0)
            } else {
                (-diagonal[a] / control.tau).clamp(-rate_max, rate_max)
            };
            s[a] = (rate * control.dt * control.every as f64).exp();
        }
    }
    s
}

/// The scaling `s` with each movable axis held at the pair reach plus half the skin.
///
/// The neighbour list lists every periodic image of a pair within reach, as long as its
/// cutoff (2 r_max + δ_cut + skin) does not exceed a periodic length; it shrinks the
/// skin where a box is thinner. A movable axis that would shrink below the pair reach
/// plus half the skin is held there (its stress then stays above the tolerance, and the
/// report says the packing did not converge).
fn hold_at_reach(sim: &Simulation, spec: &PackingSpec, mut s: DVec3) -> DVec3 {
    let limit = sim.pair_reach() + 0.5 * spec.skin;
    for a in 0..3 {
        let l = sim.domain.lengths[a];
        if spec.movable[a] && l * s[a] < limit {
            s[a] = (limit / l).max(1.0);
        }
    }
    s
}

/// Scales the box and the positions by `s`.
fn rescale(sim: &mut Simulation, s: DVec3) {
    let scaled = sim.domain.lengths * s;
    sim.domain.set_lengths(scaled);
    for x in sim.particles.position.iter_mut() {
        *x *= s;
    }
}

/// The packing `sim` holds, with its report, its forces evaluated afresh.
fn relaxed_packing(sim: &mut Simulation, converged: bool, solid_volume: f64) -> Packing {
    sim.rebuild();
    sim.evaluate_forces();
    let (volume, sigma) = contact_stress(sim);
    let stress = [
        [sigma.x_axis.x, sigma.y_axis.x, sigma.z_axis.x],
        [sigma.x_axis.y, sigma.y_axis.y, sigma.z_axis.y],
        [sigma.x_axis.z, sigma.y_axis.z, sigma.z_axis.z],
    ];
    let (coordination, contact_coordination) = coordination(sim);
    Packing {
        lengths: sim.domain.lengths,
        positions: sim.particles.position.clone(),
        radii: sim.particles.radius.clone(),
        report: PackingReport {
            stress,
            mean_stress: (stress[0][0] + stress[1][1] + stress[2][2]) / 3.0,
            fraction: solid_volume / volume,
            coordination,
            contact_coordination,
            steps: sim.step,
            converged,
        },
    }
}

/// Mean interacting and overlapping neighbours per particle.
fn coordination(sim: &Simulation) -> (f64, f64) {
    let p = &sim.particles;
    let (mut interacting, mut overlapping) = (0usize, 0usize);
    let shifts = sim.domain.image_shifts();
    for i in 0..p.len() {
        for (j, d) in sim
            .neighbours
            .partner_displacements(i, &p.position, &shifts)
        {
            let gap = d.length() - p.radius[i] - p.radius[j];
            if gap <= sim.law.constants(p.radius[i], p.radius[j]).cutoff {
                interacting += 1;
            }
            if gap < 0.0 {
                overlapping += 1;
            }
        }
    }
    // Each pair is listed once and counts for both particles.
    let n = p.len().max(1) as f64;
    (2.0 * interacting as f64 / n, 2.0 * overlapping as f64 / n)
}
