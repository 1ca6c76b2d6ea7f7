//! Frames: read-only snapshots of a running simulation, the only thing outputs, views and
//! measurements see of it.

use crate::model::PairLaw;
use crate::scene::{SceneKind, BOTTOM, TOP};
use crate::sim::Simulation;
use glam::DVec3;

/// What a frame carries beyond its scalars.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FrameContent {
    /// Per-particle arrays (positions, velocities, radii, initial heights, bodies).
    pub particles: bool,
    /// Interacting pairs (gap ≤ δ_cut), for cluster detection.
    pub pairs: bool,
}

/// Per-particle data of a frame, in stable id order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrameParticles {
    /// Centres \[L\] (wrapped into the periodic box).
    pub position: Vec<DVec3>,
    /// Velocities [√(E/ρ)].
    pub velocity: Vec<DVec3>,
    /// Radii \[L\].
    pub radius: Vec<f64>,
    /// Initial heights \[L\].
    pub initial_height: Vec<f64>,
    /// Body index (0 bottom, 1 top for sliding scenes) or [`crate::sim::FREE`].
    pub body: Vec<u8>,
}

impl FrameParticles {
    /// Each particle's rigid body as a cluster tag (sliding scenes: bottom, top, free).
    pub fn body_tags(&self) -> Vec<crate::analysis::BodyTag> {
        use crate::analysis::BodyTag;
        self.body
            .iter()
            .map(|&b| match b as usize {
                BOTTOM => BodyTag::Bottom,
                TOP => BodyTag::Top,
                _ => BodyTag::Free,
            })
            .collect()
    }
}

/// Quantities of the sliding system, averaged over the frame interval where stated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingState {
    /// Sliding distance: x-displacement of the top body \[L\].
    pub distance: f64,
    /// Current height H: bottom of the bottom layer to top of the top layer \[L\].
    pub height: f64,
    /// Imposed velocity v0 [√(E/ρ)].
    pub velocity: f64,
    /// Imposed pressure \[E\]; `None` under gap control, where p_N is only measured.
    pub imposed_pressure: Option<f64>,
    /// Top body x-velocity [√(E/ρ)].
    pub top_velocity_x: f64,
    /// Tangential stress on the top body −F_x/A, mean over the interval \[E\].
    pub p_t_top: f64,
    /// Tangential stress on the bottom body F_x/A, mean over the interval \[E\].
    pub p_t_bottom: f64,
    /// Normal stress on the top body F_y/A (particles pushing it up), mean \[E\].
    pub p_n: f64,
    /// Normal stress on the bottom body −F_y/A, mean \[E\].
    pub p_n_bottom: f64,
    /// Initial bulk solid fraction ρ0 [-].
    pub initial_density: f64,
    /// Height of the bottom of the system \[L\].
    pub bottom: f64,
    /// Thickness of each rigid layer \[L\].
    pub rigid_layer: f64,
    /// Reference diameter d0 \[L\].
    pub diameter: f64,
}

/// A snapshot.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Step number.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Time step [L/√(E/ρ)].
    pub dt: f64,
    /// The pair law in force (the material's σ_m, γ, η as the particles carry them).
    pub law: PairLaw,
    /// Box lengths \[L\] (y: current height for sliding scenes).
    pub lengths: DVec3,
    /// Kinetic energy of the free particles [E·L³].
    pub kinetic_energy: f64,
    /// Particles lost so far (left the system through a rigid layer; see
    /// [`crate::sim::LostParticle`]).
    pub lost_particles: usize,
    /// Those lost since the previous frame.
    pub newly_lost: Vec<crate::sim::LostParticle>,
    /// Steps the interval averages are taken over.
    pub averaged_steps: u64,
    /// Sliding quantities, for sliding scenes.
    pub sliding: Option<SlidingState>,
    /// Per-particle data, when requested.
    pub particles: Option<FrameParticles>,
    /// Interacting pairs by particle id, each once (i < j), when requested.
    pub pairs: Option<Vec<(u32, u32)>>,
    /// Each particle's displacement over the wear window before the frame, when the run
    /// loop captured its start ([`crate::window_capture::WindowCapture`]).
    pub window: Option<WindowDisplacements>,
}

impl Frame {
    /// Takes a snapshot at the end of a frame interval, consuming the simulation's
    /// interval averages of body forces and its newly lost particles.
    pub fn capture(sim: &mut Simulation, kind: &SceneKind, content: FrameContent) -> Frame {
        let means = sim.take_body_force_means();
        let newly_lost = sim.take_new_lost();
        Frame::snapshot(sim, kind, content, means, newly_lost)
    }

    /// Takes a snapshot where a run stops between two frames (the end of `--steps` off
    /// the frame grid): its interval means run from the last frame to here, but nothing
    /// is consumed, so the next regular frame averages its whole interval and reports
    /// the particles lost since the last regular frame, as if the run had not stopped.
    pub fn capture_stop(sim: &Simulation, kind: &SceneKind, content: FrameContent) -> Frame {
        Frame::snapshot(sim, kind, content, sim.body_force_means(), Vec::new())
    }

    fn snapshot(
        sim: &Simulation,
        kind: &SceneKind,
        content: FrameContent,
        (means, averaged_steps): (Vec<DVec3>, u64),
        newly_lost: Vec<crate::sim::LostParticle>,
    ) -> Frame {
        let area = sim.domain.area_xz();
        let sliding = match *kind {
            SceneKind::Sliding {
                pressure,
                velocity,
                initial_height,
                initial_density,
                bottom,
                rigid_layer,
                diameter,
            } => {
                let top = &sim.bodies[TOP];
                Some(SlidingState {
                    distance: top.displacement.x,
                    height: initial_height + top.displacement.y,
                    velocity,
                    imposed_pressure: match top.kind {
                        crate::sim::BodyKind::GapControlled { .. } => None,
                        _ => Some(pressure),
                    },
                    top_velocity_x: top.velocity.x,
                    p_t_top: -means[TOP].x / area,
                    p_t_bottom: means[BOTTOM].x / area,
                    p_n: means[TOP].y / area,
                    p_n_bottom: -means[BOTTOM].y / area,
                    initial_density,
                    bottom,
                    rigid_layer,
                    diameter,
                })
            }
            _ => None,
        };
        let mut lengths = sim.domain.lengths;
        if let Some(s) = &sliding {
            lengths.y = s.height;
        }
        let particles = content.particles.then(|| snapshot_particles(sim));
        let pairs = content.pairs.then(|| interacting_pairs(sim));
        Frame {
            step: sim.step,
            time: sim.time,
            dt: sim.settings.dt,
            law: sim.law,
            lengths,
            kinetic_energy: sim.kinetic_energy(),
            lost_particles: sim.lost_particles().len(),
            newly_lost,
            averaged_steps,
            sliding,
            particles,
            pairs,
            window: None,
        }
    }
}

/// A particle snapshot for dump files, taken without touching the simulation (the
/// interval averages of the frames are left alone, so dumping changes no result).
#[derive(Debug, Clone, PartialEq)]
pub struct ParticleDump {
    /// Step number.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Cell lengths \[L\] (y: current height H for sliding scenes).
    pub lengths: DVec3,
    /// Lower corner of the cell \[L\] (y: bottom of the system for sliding scenes).
    pub origin: DVec3,
    /// Periodicity per axis.
    pub periodic: [bool; 3],
    /// Per-particle data, in id order.
    pub particles: FrameParticles,
    /// Interacting pairs by id (gap ≤ δ_cut), each once.
    pub pairs: Vec<(u32, u32)>,
}

/// The cell the particles fill, read without touching the simulation: its lengths \[L\]
/// (y: the current height H for sliding scenes) and its lower corner \[L\] (y: the bottom
/// of the system for sliding scenes).
pub fn cell(sim: &Simulation, kind: &SceneKind) -> (DVec3, DVec3) {
    let mut lengths = sim.domain.lengths;
    let mut origin = DVec3::ZERO;
    if let SceneKind::Sliding {
        initial_height,
        bottom,
        ..
    } = *kind
    {
        lengths.y = initial_height + sim.bodies[TOP].displacement.y;
        origin.y = bottom;
    }
    (lengths, origin)
}

impl ParticleDump {
    /// Takes a snapshot of `sim`.
    pub fn capture(sim: &Simulation, kind: &SceneKind) -> ParticleDump {
        let (lengths, origin) = cell(sim, kind);
        ParticleDump {
            step: sim.step,
            time: sim.time,
            lengths,
            origin,
            periodic: sim.domain.periodic,
            particles: snapshot_particles(sim),
            pairs: interacting_pairs(sim),
        }
    }
}

fn snapshot_particles(sim: &Simulation) -> FrameParticles {
    let p = &sim.particles;
    let n = p.len();
    let mut out = FrameParticles {
        position: vec![DVec3::ZERO; n],
        velocity: vec![DVec3::ZERO; n],
        radius: vec![0.0; n],
        initial_height: vec![0.0; n],
        body: vec![0; n],
    };
    for i in 0..n {
        let k = p.id[i] as usize;
        out.position[k] = sim.domain.wrap(p.position[i]);
        out.velocity[k] = p.velocity[i];
        out.radius[k] = p.radius[i];
        out.initial_height[k] = p.initial_height[i];
        out.body[k] = p.body[i];
    }
    out
}

/// Pairs within interaction range (gap ≤ δ_cut), by id, each once, sorted.
fn interacting_pairs(sim: &Simulation) -> Vec<(u32, u32)> {
    let p = &sim.particles;
    let mut pairs = Vec::new();
    let shifts = sim.domain.image_shifts();
    for i in 0..p.len() {
        for (j, d) in sim
            .neighbours
            .partner_displacements(i, &p.position, &shifts)
        {
            let (a, b) = (p.id[i].min(p.id[j]), p.id[i].max(p.id[j]));
            let gap = d.length() - p.radius[i] - p.radius[j];
            if gap <= sim.law.constants(p.radius[i], p.radius[j]).cutoff {
                pairs.push((a, b));
            }
        }
    }
    pairs.sort_unstable();
    // One entry per listed image: a pair is counted once.
    pairs.dedup();
    pairs
}

/// A frame's motion over its window, by particle id.
#[derive(Debug, Clone, PartialEq)]
pub struct WindowDisplacements {
    /// Step at the start of the window.
    pub start_step: u64,
    /// Duration Δt of the window [L/√(E/ρ)].
    pub duration: f64,
    /// Each particle's displacement, the minimum image in the periodic axes \[L\].
    pub displacement: Vec<DVec3>,
    /// Each rigid body's displacement over the window \[L\] (sliding scenes: bottom, top).
    pub body_displacement: Vec<DVec3>,
    /// Box lengths \[L\] and periodicity per axis (for minimum images of separations).
    pub lengths: DVec3,
    /// Periodic axes.
    pub periodic: [bool; 3],
}

impl WindowDisplacements {
    /// The top body's displacement over the window \[L\] (zero without one).
    pub fn top(&self) -> DVec3 {
        self.body_displacement
            .get(crate::scene::TOP)
            .copied()
            .unwrap_or(DVec3::ZERO)
    }
}
