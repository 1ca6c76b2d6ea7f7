//! A scene that runs under control: parameter changes, pause, single steps, applied
//! between two batches of steps, which the run loop ([`Runner`]) does as it does for
//! `run`: the same frames, wear windows and stop frames. The caller owns the thread
//! and the channels; this is the state machine and the simulation, with no files and
//! no window.

use super::{next_multiple, AdvanceError, Flow, FrameDue, FrameObserver, Runner};
use crate::config::SceneConfig;
use crate::control::{
    config_value, reason_of, retune, Change, ChangeRecord, Control, Event, LiveParameters, Mode,
    PANEL_SOURCE,
};
use crate::frame::Frame;
use crate::scene::{run_and_frame_steps, Scene, SceneKind};
use crate::sim::{BlowUp, Simulation};
use crate::window_capture::{window_steps, WindowCapture};

/// What one call of [`LiveRun::advance`] gave.
#[derive(Debug, Default)]
pub struct Advance {
    /// Steps done.
    pub stepped: u64,
    /// The frames due on the frame schedule (the multiples of the interval from step 0).
    pub frames: Vec<Frame>,
    /// The stop frame at the end of a batch of single steps or at the run length, when
    /// that is off the frame schedule: a stop row, left out of every average.
    pub stop_frame: Option<Frame>,
    /// Something the panel should know (the run length reached, a batch of steps done).
    pub event: Option<Event>,
    /// The blow-up that ended the batch: the scene then stays paused until a reset.
    pub blew_up: Option<BlowUp>,
}

/// The frames of a panel's scene: at the multiples of the interval, and a stop frame
/// where the advance asks for one.
struct LiveFrames<'a> {
    frame_steps: u64,
    out: &'a mut Advance,
}

impl FrameObserver for LiveFrames<'_> {
    fn next_frame(&self, step: u64) -> u64 {
        next_multiple(step, self.frame_steps.max(1))
    }

    fn frame(&mut self, runner: &mut Runner<'_>, due: FrameDue) -> anyhow::Result<Flow> {
        match due {
            FrameDue::Regular => self.out.frames.push(runner.capture_frame()),
            FrameDue::Stop => self.out.stop_frame = Some(runner.capture_stop_frame()),
        }
        Ok(Flow::Continue)
    }
}

/// A running scene and its current parameters.
pub struct LiveRun {
    config: SceneConfig,
    scene: Scene,
    mode: Mode,
    end_step: u64,
    finished: bool,
    blown: Option<String>,
    changes: Vec<ChangeRecord>,
    window: WindowCapture,
}

impl LiveRun {
    /// A running scene built from `config` (valid; `scene` built from it), stepping
    /// unless `paused`. Sliding scenes' frames carry particles and pairs (they are
    /// measured), as in `run`.
    pub fn new(config: SceneConfig, scene: Scene, paused: bool) -> Self {
        let mut window = WindowCapture::new(scene_window_steps(&config, &scene));
        let next = next_frame(&scene);
        window.prepare(&scene.sim, next);
        LiveRun {
            window,
            end_step: scene.run_steps,
            config,
            scene,
            mode: if paused { Mode::Paused } else { Mode::Running },
            finished: false,
            blown: None,
            changes: Vec::new(),
        }
    }

    /// The configuration in force (the scene file with every accepted change).
    pub fn config(&self) -> &SceneConfig {
        &self.config
    }

    /// The scene (its simulation, kind and frame interval).
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The simulation.
    pub fn simulation(&self) -> &Simulation {
        &self.scene.sim
    }

    /// The parameters in force.
    pub fn parameters(&self) -> LiveParameters {
        LiveParameters::of(
            &self.config,
            self.scene.sim.settings.dt,
            self.scene.frame_steps,
        )
    }

    /// Stepping or not.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The step at which the run length is reached (the scene then pauses once).
    pub fn end_step(&self) -> u64 {
        self.end_step
    }

    /// The changes accepted since the scene was built, in order.
    pub fn changes(&self) -> &[ChangeRecord] {
        &self.changes
    }

    /// Why the simulation cannot go on, after a blow-up.
    pub fn blown(&self) -> Option<&str> {
        self.blown.as_deref()
    }

    /// The pending wear-window capture (a checkpoint's run state).
    pub fn window(&self) -> &WindowCapture {
        &self.window
    }

    /// The frame of the current state (as at the start of a run), with its wear window
    /// when one was captured before it.
    pub fn capture(&mut self) -> Frame {
        Runner::new(&mut self.scene.sim, &self.scene.kind, &mut self.window).capture_frame()
    }

    /// True while steps are to be done.
    pub fn wants_step(&self) -> bool {
        self.blown.is_none() && matches!(self.mode, Mode::Running | Mode::Stepping(_))
    }

    /// Handles a request that concerns the simulation itself: a change of parameter,
    /// pause, resume, step. Call it between two steps. Reset, checkpoints, export and
    /// quit belong to the caller (they need files or a new scene); they give None here.
    pub fn handle(&mut self, control: &Control) -> Option<Event> {
        let step = self.scene.sim.step;
        match control {
            Control::Set(change) => Some(self.set(*change)),
            Control::Pause => Some(self.set_mode(Mode::Paused)),
            Control::Resume | Control::Step(_) if self.blown.is_some() => {
                Some(Event::Failed(format!(
                    "the simulation blew up ({}); reset to go on",
                    self.blown.as_deref().unwrap_or_default()
                )))
            }
            Control::Resume => Some(self.set_mode(Mode::Running)),
            Control::Step(0) => Some(Event::Mode {
                mode: self.mode,
                step,
            }),
            Control::Step(n) => Some(self.set_mode(Mode::Stepping(*n))),
            Control::Reset | Control::SaveCheckpoint | Control::ExportScene(_) | Control::Quit => {
                None
            }
        }
    }

    fn set_mode(&mut self, mode: Mode) -> Event {
        self.mode = mode;
        Event::Mode {
            mode,
            step: self.scene.sim.step,
        }
    }

    /// Validates a change with the scene file's rules and applies it (see
    /// [`retune`]); a refused change leaves everything as it was.
    pub fn set(&mut self, change: Change) -> Event {
        let refuse = |reason: String| Event::Refused { change, reason };
        if let Err(reason) = change.applies_to(&self.config) {
            return refuse(reason);
        }
        let mut new = self.config.clone();
        change.apply_to(&mut new);
        if let Err(e) = new.validate(PANEL_SOURCE) {
            return refuse(reason_of(&e));
        }
        let scene = &mut self.scene;
        let retuned = match retune(&mut scene.sim, &mut scene.kind, scene.frame_steps, &new) {
            Ok(r) => r,
            Err(e) => return refuse(e.to_string()),
        };
        let sim = &scene.sim;
        let distance = sliding_distance(sim, &scene.kind);
        let record = ChangeRecord {
            step: sim.step,
            time: sim.time,
            distance,
            key: change.key(),
            old: config_value(&self.config, change.key()),
            new: config_value(&new, change.key()),
        };
        scene.frame_steps = retuned.frame_steps.1;
        scene.large_pair_fraction = retuned.large_pair_fraction;
        if retuned.dt_changed() || matches!(change, Change::Velocity(_)) {
            self.end_step = remaining_end_step(&new, sim, &scene.kind, self.end_step);
        }
        self.config = new;
        self.changes.push(record);
        self.window
            .set_window_steps(scene_window_steps(&self.config, &self.scene));
        Event::Applied {
            change,
            step: self.scene.sim.step,
            distance,
            retuned,
            parameters: self.parameters(),
        }
    }

    /// Steps up to `max_steps` steps if stepping (fewer at the end of a batch of single
    /// steps or at the run length, where the scene pauses), through the run loop;
    /// returns the frames due and the stop frame of such an end when it is off the frame
    /// schedule. A blow-up pauses the scene for good (until a reset); the frames before
    /// it are returned with it.
    pub fn advance(&mut self, max_steps: u64) -> Advance {
        let mut out = Advance::default();
        if !self.wants_step() || max_steps == 0 {
            return out;
        }
        let start = self.scene.sim.step;
        let mut target = start.saturating_add(max_steps);
        let mut ends_singles = false;
        if let Mode::Stepping(n) = self.mode {
            if start.saturating_add(n) <= target {
                target = start.saturating_add(n);
                ends_singles = true;
            }
        }
        let at_end = !self.finished && self.end_step > start && self.end_step <= target;
        if at_end {
            target = self.end_step;
        }
        let frame_steps = self.scene.frame_steps;
        let mut frames = LiveFrames {
            frame_steps,
            out: &mut out,
        };
        let scene = &mut self.scene;
        let mut runner = Runner::new(&mut scene.sim, &scene.kind, &mut self.window);
        let reached = runner.advance_to(
            target,
            at_end || ends_singles,
            &mut frames,
            &mut [],
            &mut |_| true,
        );
        let step = self.scene.sim.step;
        out.stepped = step - start;
        if let Err(AdvanceError::BlowUp(b)) = reached {
            self.blown = Some(b.to_string());
            self.mode = Mode::Paused;
            out.blew_up = Some(b);
            return out;
        }
        if let Mode::Stepping(n) = self.mode {
            if out.stepped >= n {
                out.event = Some(self.set_mode(Mode::Paused));
            } else {
                self.mode = Mode::Stepping(n - out.stepped);
            }
        }
        if at_end && step >= self.end_step {
            self.finished = true;
            self.mode = Mode::Paused;
            out.event = Some(Event::Finished { step });
        }
        out
    }

    /// Replaces the scene by one built anew from [`LiveRun::config`] (a reset): step 0,
    /// no change recorded, the mode kept.
    pub fn restart(&mut self, scene: Scene) {
        self.end_step = scene.run_steps;
        self.window = WindowCapture::new(scene_window_steps(&self.config, &scene));
        let next = next_frame(&scene);
        self.window.prepare(&scene.sim, next);
        self.scene = scene;
        self.finished = false;
        self.blown = None;
        self.changes.clear();
        if matches!(self.mode, Mode::Stepping(_)) {
            self.mode = Mode::Paused;
        }
    }
}

/// The wear window in steps of `scene` configured by `config` (0: not measured).
fn scene_window_steps(config: &SceneConfig, scene: &Scene) -> u64 {
    window_steps(
        config,
        &scene.kind,
        scene.sim.settings.dt,
        scene.frame_steps,
    )
}

/// The next regular frame of `scene` (the multiples of the interval from step 0).
fn next_frame(scene: &Scene) -> u64 {
    next_multiple(scene.sim.step, scene.frame_steps.max(1))
}

/// The sliding distance of a sliding scene [L].
fn sliding_distance(sim: &Simulation, kind: &SceneKind) -> Option<f64> {
    match kind {
        SceneKind::Sliding { .. } => sim.bodies.get(crate::scene::TOP).map(|b| b.displacement.x),
        _ => None,
    }
}

/// The step at which the run length of `config` is reached from the current state,
/// after a change of dt or velocity: a run given in steps keeps its count; a run given
/// in time or distance covers what is left at the new dt and velocity.
fn remaining_end_step(config: &SceneConfig, sim: &Simulation, kind: &SceneKind, old: u64) -> u64 {
    let dt = sim.settings.dt;
    let r = &config.run;
    if r.steps.is_some() {
        // A count that no longer fits at the new dt keeps the end where it was.
        return run_and_frame_steps(config, dt).map_or(old, |s| s.0);
    }
    let left = if let Some(t) = r.time {
        (t - sim.time) / dt
    } else if let (Some(d), SceneKind::Sliding { velocity, .. }) =
        (r.distance.or(config.sliding.as_ref().map(|_| 1.0)), kind)
    {
        match sliding_distance(sim, kind) {
            Some(done) if *velocity > 0.0 => (d - done) / (velocity * dt),
            _ => return old,
        }
    } else {
        return old;
    };
    // Both terms are at most 2^53: the sum fits.
    let left = left.max(0.0).ceil();
    if left.is_finite() && left <= crate::scene::MAX_COUNT && sim.step <= 1 << 53 {
        sim.step + left as u64
    } else {
        old
    }
}
