//! The window-independent part of a frame's measurements.

use super::wear::{frame_wear, WearSettings};
use crate::analysis::{
    accumulate_velocity, fluctuation_profile, solid_fraction_profile, Bins, WearParticle,
};
use crate::frame::Frame;

/// What one frame gives, before any time averaging.
#[derive(Debug, Clone, PartialEq)]
pub struct RawMeasurement {
    /// Step.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Sliding distance \[L\].
    pub distance: f64,
    /// Current height H \[L\].
    pub height: f64,
    /// Imposed velocity v0 [√(E/ρ)].
    pub velocity: f64,
    /// Tangential stress on the top body, mean over the frame interval \[E\].
    pub p_t_top: f64,
    /// Tangential stress on the bottom body \[E\].
    pub p_t_bottom: f64,
    /// Normal stress on the top body \[E\].
    pub p_n: f64,
    /// Kinetic energy of the free particles [E·L³].
    pub kinetic_energy: f64,
    /// Per bin of y/H: Σ v_x of the particles whose centre is in the bin [√(E/ρ)].
    pub velocity_sum: Vec<f64>,
    /// Per bin: particle count.
    pub velocity_count: Vec<u32>,
    /// Per bin of y/H: rms speed of the particles about the bin's mean velocity over
    /// v0, this frame only (None: empty bin) [-].
    pub velocity_fluctuation: Vec<Option<f64>>,
    /// Per bin: solid fraction over ρ0 (exact sphere–slab volumes) [-].
    pub density: Vec<f64>,
    /// Wear particles, by the configured rule (`measurements.wear_rule`).
    pub wear_particles: usize,
    /// Particles in the largest wear particle (0 without one).
    pub largest_wear_particles: u32,
    /// Equivalent diameter of the largest wear particle \[L\].
    pub largest_wear_diameter: Option<f64>,
    /// The largest in-plane size 2√2 R_g of a wear particle \[L\] (the regime's
    /// large-particle test).
    pub largest_wear_span: Option<f64>,
    /// A path of interacting particles joins the two bodies.
    pub bodies_connected: bool,
    /// Every wear particle, largest first: particle count, equivalent diameter \[L\],
    /// angular velocity [√(E/ρ)/L].
    pub wear_particle_list: Vec<WearParticle>,
    /// Ids of the particles that make up the wear particles, ascending (what a view
    /// highlights).
    pub wear_particle_members: Vec<u32>,
    /// Duration of the frame's wear window [L/√(E/ρ)] (None: the frame has none).
    pub wear_window: Option<f64>,
    /// Fraction of the free particles whose neighbourhood does not move rigidly over
    /// the window (motion rule with a window) [-].
    pub flowing_fraction: Option<f64>,
    /// Height range of the rigid layers, in y/H from each end, excluded from the fit [-].
    pub rigid_fraction: f64,
}

impl RawMeasurement {
    /// Measures a sliding frame that carries particles and pairs (None otherwise), its
    /// wear particles by the rule of `wear`.
    pub fn from_frame(frame: &Frame, bins: usize, wear: &WearSettings) -> Option<Self> {
        let s = frame.sliding.as_ref()?;
        let p = frame.particles.as_ref()?;
        let h = s.height;
        let normalised = Bins::normalised(bins);
        let y_over_h: Vec<f64> = p.position.iter().map(|x| (x.y - s.bottom) / h).collect();
        let vx: Vec<f64> = p.velocity.iter().map(|v| v.x).collect();
        let mut velocity_sum = vec![0.0; bins];
        let mut velocity_count = vec![0u32; bins];
        accumulate_velocity(
            &y_over_h,
            &vx,
            &normalised,
            &mut velocity_sum,
            &mut velocity_count,
        );
        let velocities: Vec<[f64; 3]> = p.velocity.iter().map(|v| v.to_array()).collect();
        let velocity_fluctuation = fluctuation_profile(&y_over_h, &velocities, &normalised)
            .into_iter()
            .map(|u| u.map(|u| u / s.velocity))
            .collect();
        let absolute = Bins::new(s.bottom, s.bottom + h, bins)?;
        let y: Vec<f64> = p.position.iter().map(|x| x.y).collect();
        let area = frame.lengths.x * frame.lengths.z;
        let density: Vec<f64> = solid_fraction_profile(&y, &p.radius, &absolute, area)
            .into_iter()
            .map(|f| f / s.initial_density)
            .collect();
        let report = frame_wear(frame, wear)?;
        let largest = report.particles.first();
        let (largest_particles, largest_diameter) = (
            largest.map_or(0, |w| w.particles),
            largest.map(|w| w.equivalent_diameter),
        );
        Some(RawMeasurement {
            step: frame.step,
            time: frame.time,
            distance: s.distance,
            height: h,
            velocity: s.velocity,
            p_t_top: s.p_t_top,
            p_t_bottom: s.p_t_bottom,
            p_n: s.p_n,
            kinetic_energy: frame.kinetic_energy,
            velocity_sum,
            velocity_count,
            velocity_fluctuation,
            density,
            wear_particles: report.particles.len(),
            largest_wear_particles: largest_particles,
            largest_wear_diameter: largest_diameter,
            largest_wear_span: report.particles.iter().map(|w| w.span).reduce(f64::max),
            bodies_connected: report.bodies_connected,
            wear_window: frame.window.as_ref().map(|w| w.duration),
            flowing_fraction: report.flowing_fraction,
            wear_particle_members: report.members,
            wear_particle_list: report.particles,
            // The rigid layer plus one diameter of surface roughness.
            rigid_fraction: (s.rigid_layer + s.diameter) / h,
        })
    }
}
