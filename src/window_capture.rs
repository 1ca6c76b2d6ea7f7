//! The positions a frame's window displacements start from (SPEC §6, wear particles):
//! a run loop captures every particle's position (by id) and the bodies'
//! displacements at the step `frame_step − window_steps` before each frame, and the
//! frame then carries each particle's displacement over the window.
//!
//! Every loop that produces measured frames uses one [`WindowCapture`]:
//!
//! ```text
//! let mut next = window.prepare(&sim, next_frame_step);   // after each frame (and at the start)
//! ... advance, never past `next` (it is a step at which prepare must be called again) ...
//! let mut frame = Frame::capture(...); window.attach(&mut frame, &sim);
//! ```
//!
//! A capture is for one frame: the frame at its target step uses and drops it; a frame
//! in between (the panel's single steps) uses it without dropping it, over a shorter
//! window. A frame with no capture before it (a run's first frame) has no window.
//! When the capture step of a frame has passed already (the last frame of a run, closer
//! to the previous frame than the window), the capture is taken at once and the window
//! is shorter: its duration is in the frame. The pending capture belongs to a
//! checkpoint's run state ([`WindowCapture::encode_state`]), so a run resumed between a
//! capture and its frame measures that frame as an uninterrupted run does.

use crate::codec::{DecodeError, Reader, Writer};
use crate::config::SceneConfig;
use crate::frame::Frame;
pub use crate::frame::WindowDisplacements;
use crate::scene::SceneKind;
use crate::sim::Simulation;
use glam::DVec3;

/// What a capture holds.
#[derive(Debug, Clone, PartialEq)]
struct Capture {
    step: u64,
    time: f64,
    /// The frame step it is for.
    target: u64,
    /// Positions by id, wrapped [L].
    position: Vec<DVec3>,
    /// Bodies' displacements since the start of the run [L].
    bodies: Vec<DVec3>,
}

/// The pending capture of a run loop (see the module documentation).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WindowCapture {
    /// Steps between the capture and its frame (0: never capture).
    window_steps: u64,
    pending: Option<Capture>,
}

/// The window in steps of a scene at time step `dt` with `frame_steps` between
/// frames: `measurements.wear_window` of sliding at v0, at least one step, cut to the
/// frame interval; the frame interval when v0 = 0. 0 (no window) for scenes that are
/// not sliding (they are not measured).
pub fn window_steps(config: &SceneConfig, kind: &SceneKind, dt: f64, frame_steps: u64) -> u64 {
    let SceneKind::Sliding { velocity, .. } = *kind else {
        return 0;
    };
    let frame_steps = frame_steps.max(1);
    if velocity <= 0.0 || dt <= 0.0 {
        return frame_steps;
    }
    let steps = (config.measurements.wear_window / (velocity * dt)).round();
    (steps.max(1.0) as u64).min(frame_steps)
}

impl WindowCapture {
    /// A loop with windows of `window_steps` steps (0: no windows).
    pub fn new(window_steps: u64) -> Self {
        WindowCapture {
            window_steps,
            pending: None,
        }
    }

    /// Steps between a capture and its frame.
    pub fn window_steps(&self) -> u64 {
        self.window_steps
    }

    /// Changes the window (the panel changed dt or the velocity); a pending capture is
    /// kept.
    pub fn set_window_steps(&mut self, steps: u64) {
        self.window_steps = steps;
    }

    /// The step of the pending capture, if any.
    pub fn pending_step(&self) -> Option<u64> {
        self.pending.as_ref().map(|c| c.step)
    }

    /// Call after each frame and whenever the loop stops: with the frame the loop will
    /// take next at `next_frame`, captures now if that frame's capture step is reached,
    /// and returns the step at which to call again (the capture step), or None when
    /// nothing is due before the frame.
    pub fn prepare(&mut self, sim: &Simulation, next_frame: u64) -> Option<u64> {
        if self.window_steps == 0 || next_frame <= sim.step {
            return None;
        }
        if self
            .pending
            .as_ref()
            .is_some_and(|c| c.target == next_frame)
        {
            return None;
        }
        let at = next_frame.saturating_sub(self.window_steps);
        if sim.step < at {
            return Some(at);
        }
        let n = sim.particles.len();
        let mut position = vec![DVec3::ZERO; n];
        for i in 0..n {
            position[sim.particles.id[i] as usize] = sim.domain.wrap(sim.particles.position[i]);
        }
        self.pending = Some(Capture {
            step: sim.step,
            time: sim.time,
            target: next_frame,
            position,
            bodies: sim.bodies.iter().map(|b| b.displacement).collect(),
        });
        None
    }

    /// Gives `frame` (taken from `sim` at this step) its window displacements, from the
    /// pending capture if there is one before it; the capture is dropped once its
    /// target frame is reached. Frames without particles get no window.
    pub fn attach(&mut self, frame: &mut Frame, sim: &Simulation) {
        let Some(c) = self.pending.as_ref() else {
            return;
        };
        if c.step >= frame.step {
            return;
        }
        if let Some(p) = frame
            .particles
            .as_ref()
            .filter(|p| p.position.len() == c.position.len())
        {
            let displacement = p
                .position
                .iter()
                .zip(&c.position)
                .map(|(now, then)| sim.domain.minimum_image(*now - *then))
                .collect();
            frame.window = Some(WindowDisplacements {
                start_step: c.step,
                duration: frame.time - c.time,
                displacement,
                body_displacement: sim
                    .bodies
                    .iter()
                    .zip(c.bodies.iter().chain(std::iter::repeat(&DVec3::ZERO)))
                    .map(|(b, then)| b.displacement - *then)
                    .collect(),
                lengths: sim.domain.lengths,
                periodic: sim.domain.periodic,
            });
        }
        if frame.step >= c.target {
            self.pending = None;
        }
    }

    /// Appends the pending capture (a checkpoint's run state).
    pub fn encode_state(&self, w: &mut Writer) {
        w.bool(self.pending.is_some());
        if let Some(c) = &self.pending {
            w.u64(c.step);
            w.f64(c.time);
            w.u64(c.target);
            w.seq(&c.position, |w, p| w.dvec3(*p));
            w.seq(&c.bodies, |w, p| w.dvec3(*p));
        }
    }

    /// Restores a pending capture written by [`WindowCapture::encode_state`] into a
    /// loop made with `window_steps`.
    pub fn decode_state(r: &mut Reader, window_steps: u64) -> Result<Self, DecodeError> {
        let pending = if r.bool("window capture flag")? {
            Some(Capture {
                step: r.u64("window capture step")?,
                time: r.f64("window capture time")?,
                target: r.u64("window capture frame")?,
                position: r.seq("window capture positions", 24, |r| {
                    r.dvec3("window capture position")
                })?,
                bodies: r.seq("window capture bodies", 24, |r| {
                    r.dvec3("window capture body")
                })?,
            })
        } else {
            None
        };
        Ok(WindowCapture {
            window_steps,
            pending,
        })
    }
}
