//! The window-independent part of a frame's measurements.

use crate::analysis::{
    accumulate_velocity, find_clusters, fluctuation_profile, solid_fraction_profile, Bins,
};
use crate::frame::Frame;

/// What one frame gives, before any time averaging.
#[derive(Debug, Clone, PartialEq)]
pub struct RawMeasurement {
    /// Step.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Sliding distance [L].
    pub distance: f64,
    /// Current height H [L].
    pub height: f64,
    /// Imposed velocity v0 [√(E/ρ)].
    pub velocity: f64,
    /// Tangential stress on the top body, mean over the frame interval [E].
    pub p_t_top: f64,
    /// Tangential stress on the bottom body [E].
    pub p_t_bottom: f64,
    /// Normal stress on the top body [E].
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
    /// Wear particles (detached clusters of at least `min_wear_particles`).
    pub wear_particles: usize,
    /// Particles in the largest wear particle (0 without one).
    pub largest_wear_particles: u32,
    /// Equivalent diameter of the largest wear particle [L].
    pub largest_wear_diameter: Option<f64>,
    /// A path of interacting particles joins the two bodies.
    pub bodies_connected: bool,
    /// Every wear particle, largest first: (particle count, equivalent diameter [L]).
    pub wear_particle_sizes: Vec<(u32, f64)>,
    /// Ids of the particles that make up the wear particles, ascending (what a view
    /// highlights).
    pub wear_particle_members: Vec<u32>,
    /// Height range of the rigid layers, in y/H from each end, excluded from the fit [-].
    pub rigid_fraction: f64,
}

impl RawMeasurement {
    /// Measures a sliding frame that carries particles and pairs; None otherwise.
    pub fn from_frame(frame: &Frame, bins: usize, min_wear_particles: u32) -> Option<Self> {
        let s = frame.sliding.as_ref()?;
        let p = frame.particles.as_ref()?;
        let pairs = frame.pairs.as_ref()?;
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
        let clusters = find_clusters(p.radius.len(), pairs, &p.body_tags(), &p.radius);
        let wear = clusters.wear_particles_min(min_wear_particles);
        let largest = wear.first().map(|&k| clusters.clusters[k]);
        let mut is_wear = vec![false; clusters.clusters.len()];
        for &k in &wear {
            is_wear[k] = true;
        }
        let wear_particle_members = (0..clusters.cluster_of.len() as u32)
            .filter(|&i| is_wear[clusters.cluster_of[i as usize] as usize])
            .collect();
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
            wear_particles: wear.len(),
            largest_wear_particles: largest.map_or(0, |c| c.particles),
            largest_wear_diameter: largest.map(|c| c.equivalent_diameter),
            bodies_connected: clusters.bodies_connected,
            wear_particle_sizes: wear
                .iter()
                .map(|&k| {
                    (
                        clusters.clusters[k].particles,
                        clusters.clusters[k].equivalent_diameter,
                    )
                })
                .collect(),
            wear_particle_members,
            // The rigid layer plus one diameter of surface roughness.
            rigid_fraction: (s.rigid_layer + s.diameter) / h,
        })
    }
}
