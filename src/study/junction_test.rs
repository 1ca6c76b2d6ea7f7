//! The junction test (SPEC §7) stepped by the run loop: the top body travels
//! `travel`·d, checked every `check_every`·d, with the end moved on to
//! `after_separation`·d past a lasting separation; the test stops early once a wear
//! particle is confirmed ([`JunctionWatch`]).

use crate::config::JunctionConfig;
use crate::measure::{check_frame, JunctionCheck, JunctionResult, JunctionWatch};
use crate::runner::{AdvanceError, Flow, FrameDue, FrameObserver, Reached, Runner};
use crate::scene::{SceneKind, TOP};
use crate::sim::{BlowUp, Simulation};
use crate::window_capture::WindowCapture;

/// The checks of a junction test as the run loop's frames: every `every` steps from the
/// start, and at the (moving) end.
struct Checks<'p> {
    watch: JunctionWatch,
    every: u64,
    start: u64,
    last: u64,
    thickness: f64,
    solid_fraction: f64,
    min_particles: u32,
    progress: &'p mut dyn FnMut(&JunctionCheck),
}

impl FrameObserver for Checks<'_> {
    fn next_frame(&self, _step: u64) -> u64 {
        (self.last + self.every).min(self.start + self.watch.end_step())
    }

    fn frame(&mut self, runner: &mut Runner<'_>, _due: FrameDue) -> anyhow::Result<Flow> {
        let (means, _) = runner.sim.take_body_force_means();
        let frame = runner.capture_frame();
        let (bodies_connected, debris_particles, debris_side) = check_frame(
            &frame,
            self.thickness,
            self.solid_fraction,
            self.min_particles,
        )
        .expect("the frame carries particles and pairs");
        let check = JunctionCheck {
            step: runner.sim.step,
            travel: runner.sim.bodies[TOP].displacement.x,
            shear_force: -means[TOP].x,
            bodies_connected,
            debris_particles,
            debris_side,
        };
        (self.progress)(&check);
        self.watch.record(check);
        self.last = runner.sim.step;
        Ok(if self.watch.finished(self.last - self.start) {
            Flow::Stop
        } else {
            Flow::Continue
        })
    }
}

/// Runs a junction test on a built junction scene; `progress` sees every check.
pub fn run_junction(
    sim: &mut Simulation,
    kind: &SceneKind,
    config: &JunctionConfig,
    min_particles: u32,
    progress: &mut dyn FnMut(&JunctionCheck),
) -> Result<JunctionResult, BlowUp> {
    let SceneKind::Junction {
        size,
        velocity,
        thickness,
        solid_fraction,
    } = *kind
    else {
        panic!("run_junction needs a junction scene");
    };
    let dt = sim.settings.dt;
    let every = ((config.check_every * size / (velocity * dt)).ceil() as u64).max(1);
    let start = sim.step;
    sim.take_body_force_means();
    let mut checks = Checks {
        watch: JunctionWatch::new(config, size, velocity * dt),
        every,
        start,
        last: start,
        thickness,
        solid_fraction,
        min_particles,
        progress,
    };
    let mut window = WindowCapture::new(0);
    let mut runner = Runner::new(sim, kind, &mut window);
    runner.content.particles = true;
    runner.content.pairs = true;
    while !checks.watch.finished(runner.sim.step - start) {
        let target = start + checks.watch.end_step();
        match runner.advance_to(target, false, &mut checks, &mut [], &mut |_| true) {
            Ok(Reached::Stopped) => break,
            Ok(_) => {}
            Err(AdvanceError::BlowUp(e)) => return Err(e),
            Err(AdvanceError::Observer(e)) => unreachable!("the checks do not fail: {e}"),
        }
    }
    Ok(checks.watch.into_result(size, thickness))
}
