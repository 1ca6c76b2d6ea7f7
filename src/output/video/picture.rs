//! What one video frame shows, borrowed from a run's measured frame or from a particle
//! dump read back: the same picture either way.

use crate::frame::FrameParticles;
use crate::output::MeasuredFrame;

/// The content of one video frame.
#[derive(Debug, Clone, Copy)]
pub struct Picture<'a> {
    /// Positions, radii, initial heights and bodies, in id order.
    pub particles: &'a FrameParticles,
    /// Ids of the particles in wear particles (highlighted when the style asks).
    pub wear_particles: &'a [u32],
    /// Box length along x, the periodic sliding direction \[L\].
    pub box_length: f64,
    /// Box thickness along z, periodic \[L\] (wraps `video.slab`).
    pub box_thickness: f64,
    /// Bottom of the system \[L\].
    pub bottom: f64,
    /// Current height H of the system \[L\].
    pub height: f64,
    /// Sliding distance \[L\], when known.
    pub distance: Option<f64>,
    /// Regime (`shear-band`, `mixed`, `large-particles`), when measured.
    pub regime: Option<&'a str>,
    /// TBL bounds, lower and upper [y/H]; None where not found.
    pub tbl: [Option<f64>; 2],
    /// Time-averaged velocity profile v/v0 per bin of y/H, bottom first (empty: none).
    pub velocity_profile: &'a [Option<f64>],
    /// The frame's rms velocity fluctuation over v0 per bin of y/H (empty: none).
    pub velocity_fluctuation: &'a [Option<f64>],
}

impl<'a> Picture<'a> {
    /// The picture of a measured frame of a sliding scene; None when the frame carries
    /// no particles or is not of a sliding scene.
    pub fn of_frame(f: &'a MeasuredFrame) -> Option<Self> {
        let particles = f.frame.particles.as_ref()?;
        let sliding = f.frame.sliding.as_ref()?;
        let o = f.observation.as_deref();
        Some(Picture {
            particles,
            wear_particles: o.map_or(&[][..], |o| &o.raw.wear_particle_members[..]),
            box_length: f.frame.lengths.x,
            box_thickness: f.frame.lengths.z,
            bottom: sliding.bottom,
            height: sliding.height,
            distance: Some(sliding.distance),
            regime: o.map(|o| o.regime.as_str()),
            tbl: o.map_or([None, None], |o| [o.tbl.lower, o.tbl.upper]),
            velocity_profile: o.map_or(&[][..], |o| &o.velocity_profile[..]),
            velocity_fluctuation: o.map_or(&[][..], |o| &o.raw.velocity_fluctuation[..]),
        })
    }
}
