//! The wear particles of a frame by the configured rule (SPEC §6): the frame's
//! particles, pairs and window displacements handed to
//! [`crate::analysis::wear_particles`].

use crate::analysis::{
    connectivity_wear, motion_wear, LayerDensity, MotionRule, RigidThresholds, WearInput,
    WearReport, WindowMotion,
};
use crate::config::{MeasurementsConfig, WearRule};
use crate::frame::Frame;
use crate::scene::BOTTOM;
use glam::DVec3;

/// The wear rule and its thresholds (from `[measurements]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WearSettings {
    /// Which rule.
    pub rule: WearRule,
    /// Particles a detached cluster needs [-].
    pub min_detached: u32,
    /// The motion rule's thresholds.
    pub motion: MotionRule,
    /// A rigid cluster is debris only in a layer less dense than this fraction of ρ0
    /// (`measurements.gap_density`) [-].
    pub loose_below: f64,
}

impl From<&MeasurementsConfig> for WearSettings {
    fn from(m: &MeasurementsConfig) -> Self {
        WearSettings {
            rule: m.wear_rule,
            min_detached: m.min_wear_particles,
            motion: MotionRule {
                rigid: RigidThresholds {
                    residual: m.wear_residual,
                    agreement: m.wear_agreement,
                    rotation: m.wear_rotation_agreement,
                    min_particles: m.wear_rigid_min_particles,
                },
                body_tolerance: m.wear_body_tolerance,
            },
            loose_below: m.gap_density,
        }
    }
}

impl Default for WearSettings {
    fn default() -> Self {
        WearSettings::from(&MeasurementsConfig::default())
    }
}

/// The wear particles of a frame that carries particles and pairs (None otherwise).
/// The thresholds' scale is the sliding displacement v0·Δt of the frame's window; a
/// frame without a window (or not sliding) has only the detached clusters.
pub fn frame_wear(frame: &Frame, settings: &WearSettings) -> Option<WearReport> {
    let p = frame.particles.as_ref()?;
    let pairs = frame.pairs.as_ref()?;
    let body = p.body_tags();
    let velocity = frame.sliding.map_or(0.0, |s| s.velocity);
    let period = |w: &crate::window_capture::WindowDisplacements| {
        DVec3::from_array(std::array::from_fn(|a| {
            if w.periodic[a] {
                w.lengths[a]
            } else {
                0.0
            }
        }))
    };
    let window = frame.window.as_ref().map(|w| WindowMotion {
        position: &p.position,
        displacement: &w.displacement,
        body: &body,
        period: period(w),
        bottom: w
            .body_displacement
            .get(BOTTOM)
            .copied()
            .unwrap_or(DVec3::ZERO),
        top: w.top(),
        scale: velocity * w.duration,
        duration: w.duration,
    });
    let layer = frame.sliding.map(|s| LayerDensity {
        area: frame.lengths.x * frame.lengths.z,
        initial_density: s.initial_density,
        loose_below: settings.loose_below,
    });
    let input = WearInput {
        pairs,
        body: &body,
        radius: &p.radius,
        window,
        layer,
    };
    Some(match settings.rule {
        WearRule::Motion => motion_wear(&input, settings.min_detached, &settings.motion),
        WearRule::Connectivity => connectivity_wear(&input, settings.min_detached),
    })
}
