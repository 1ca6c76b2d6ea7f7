//! The simulation side of the panel, without a window: control messages are validated
//! by the scene file's rules, applied between two steps, and visible in the next
//! frame; a run without them is bit for bit a plain run.

mod common;

use common::{scene_config, SMALL_SLIDING};
use std::sync::OnceLock;
use thirdbody::config::SceneConfig;
use thirdbody::control::{retune, Change, Control, Event, Mode};
use thirdbody::frame::Frame;
use thirdbody::model::PairLaw;
use thirdbody::runner::LiveRun;
use thirdbody::scene::{scene_time_step, Scene, SceneKind};
use thirdbody::sim::{BodyKind, Simulation};

/// The small sliding scene with a frame every 20 steps, built once (its packing takes
/// a few seconds).
fn small() -> &'static (SceneConfig, Scene) {
    static SCENE: OnceLock<(SceneConfig, Scene)> = OnceLock::new();
    SCENE.get_or_init(|| {
        let text = format!("{SMALL_SLIDING}\n[output]\nframe_steps = 20\n");
        let config = scene_config(&text);
        let scene = common::build(&config);
        (config, scene)
    })
}

fn live() -> LiveRun {
    let (c, s) = small();
    LiveRun::new(c.clone(), s.clone(), false)
}

/// Steps until step `step` is reached (or the scene pauses); returns the frames, the
/// stop frames included.
fn advance_to(run: &mut LiveRun, step: u64) -> Vec<Frame> {
    let mut frames = Vec::new();
    while run.simulation().step < step && run.wants_step() {
        let a = run.advance(step - run.simulation().step);
        assert!(a.blew_up.is_none(), "no blow-up");
        frames.extend(a.frames);
        frames.extend(a.stop_frame);
    }
    frames
}

fn same_state(a: &Simulation, b: &Simulation) -> bool {
    let bits = common::state_bits;
    bits(a) == bits(b) && a.step == b.step && a.particles.id == b.particles.id
}

/// The next frame after `step`.
fn next_frame(run: &mut LiveRun) -> Frame {
    loop {
        let a = run.advance(1);
        assert!(a.blew_up.is_none(), "no blow-up");
        if let Some(f) = a.frames.into_iter().next().or(a.stop_frame) {
            return f;
        }
    }
}

#[test]
fn each_change_takes_effect_at_the_step_boundary_and_shows_in_the_next_frame() {
    let (config, scene) = small();
    let top = |f: &Frame| f.sliding.expect("sliding frame");
    let changes = [
        Change::Pressure(0.02),
        Change::Velocity(0.05),
        Change::Strength(0.14),
        Change::SurfaceEnergy(6.0e-5),
        Change::CriticalLength(0.2),
        Change::Restitution(0.5),
        Change::DtFactor(0.05),
        Change::FrameSteps(7),
    ];
    for change in changes {
        let mut run = live();
        advance_to(&mut run, 30);
        let event = run.handle(&Control::Set(change)).expect("an answer");
        let Event::Applied { step, retuned, .. } = &event else {
            panic!("{change:?} was not applied: {event:?}")
        };
        assert_eq!(*step, 30, "{change:?}: applied after the last step done");
        // The reference: the same scene stepped to 30, the same new configuration
        // applied by hand, then stepped on.
        let mut new = config.clone();
        change.apply_to(&mut new);
        let mut reference = scene.clone();
        reference.sim.run(30).unwrap();
        retune(&mut reference.sim, &mut reference.kind, 20, &new).unwrap();
        let frame = next_frame(&mut run);
        let steps = frame.step - 30;
        reference.sim.run(steps).unwrap();
        assert!(
            same_state(run.simulation(), &reference.sim),
            "{change:?}: not the reference trajectory"
        );
        // What the next frame shows.
        let law = PairLaw::new(&new.material().unwrap());
        assert_eq!(frame.law, law, "{change:?}: pair law in the frame");
        assert_eq!(frame.dt.to_bits(), scene_time_step(&new).unwrap().to_bits());
        match change {
            Change::Pressure(p) => {
                assert_eq!(top(&frame).imposed_pressure, Some(p));
                let SceneKind::Sliding { pressure, .. } = run.scene().kind else {
                    unreachable!()
                };
                assert_eq!(pressure, p);
                assert!(matches!(
                    run.simulation().bodies[1].kind,
                    BodyKind::Driven { pressure, .. } if pressure == p
                ));
            }
            Change::Velocity(v) => {
                assert_eq!(top(&frame).velocity, v);
                assert_eq!(
                    top(&frame).top_velocity_x,
                    v,
                    "the top body moves at the new v"
                );
            }
            Change::Strength(s) => {
                assert_eq!(frame.law.strain_at_strength, s);
                // d* is given by the scene: it stays, γ follows (γ = d* σ_m²/32).
                let m = run.config().material().unwrap();
                assert!((m.critical_length() - 0.1).abs() < 1e-12);
                assert!(retuned.law_changed && !retuned.dt_changed());
                assert!(retuned
                    .notes
                    .iter()
                    .any(|n| n.contains("time step unchanged")));
            }
            Change::SurfaceEnergy(g) => {
                assert!((frame.law.fracture_distance - 4.0 * g / 0.1).abs() < 1e-15);
            }
            Change::CriticalLength(d) => {
                let g = d * 0.1 * 0.1 / 32.0;
                assert!((frame.law.fracture_distance - 4.0 * g / 0.1).abs() < 1e-15);
                assert!(retuned.max_cutoff.1 > retuned.max_cutoff.0, "longer range");
            }
            Change::Restitution(e) => {
                let factor = 2.0 * (1.0 - e) / std::f64::consts::PI;
                assert!((frame.law.damping_factor - factor).abs() < 1e-15);
            }
            Change::DtFactor(c) => {
                // dt = C_dt √(m_min/k_max): halving C_dt halves dt.
                let old = scene.sim.settings.dt;
                assert!((frame.dt / old - c / 0.1).abs() < 1e-12);
                assert!(retuned.dt_changed());
                assert!(retuned.notes.iter().any(|n| n.starts_with("new time step")));
            }
            Change::FrameSteps(n) => {
                // Frames at the multiples of the new interval.
                assert_eq!((n, frame.step), (7, 35));
                assert_eq!(next_frame(&mut run).step, 42);
            }
            Change::FrameTime(_) => unreachable!(),
        }
        if !matches!(change, Change::FrameSteps(_)) {
            assert_eq!(frame.step, 40, "{change:?}: frames keep their interval");
        }
        assert_eq!(run.changes().len(), 1);
        assert_eq!(run.changes()[0].key, change.key());
    }
}

#[test]
fn refused_values_name_the_key_and_range_and_change_nothing() {
    let cases = [
        (
            Change::Strength(1.5),
            "`material.strength` = 1.5 is out of range: accepted (0, 1) E",
        ),
        (
            Change::Restitution(1.2),
            "`material.restitution` = 1.2 is out of range: accepted [0, 1]",
        ),
        (
            Change::DtFactor(0.0),
            "`integration.dt_factor` = 0 is out of range: accepted (0, 2]",
        ),
        (
            Change::Pressure(-0.01),
            "`sliding.pressure` = -0.01 is out of range: accepted [0, 1) E",
        ),
        (
            Change::FrameSteps(0),
            "`output.frame_steps` = 0 is out of range: accepted integers ≥ 1",
        ),
        (
            Change::SurfaceEnergy(f64::NAN),
            "`material.surface_energy` = NaN",
        ),
        // d* = 50 L gives δ_f = 4γ/σ_m = 0.625 L, beyond half the 0.15 L box.
        (
            Change::CriticalLength(50.0),
            "at least the neighbour list's cutoff",
        ),
    ];
    for (change, expected) in cases {
        let mut run = live();
        advance_to(&mut run, 25);
        match run.handle(&Control::Set(change)) {
            Some(Event::Refused { reason, .. }) => {
                assert!(reason.contains(expected), "{change:?}: {reason}")
            }
            other => panic!("{change:?} was not refused: {other:?}"),
        }
        assert_eq!(
            run.config(),
            &small().0,
            "{change:?}: configuration unchanged"
        );
        assert!(run.changes().is_empty());
        advance_to(&mut run, 60);
        let mut reference = live();
        advance_to(&mut reference, 60);
        assert!(
            same_state(run.simulation(), reference.simulation()),
            "{change:?}"
        );
    }
    // Loads exist only where there is a driven body.
    let bulk = scene_config(
        "version = 1\n[bulk]\nsize = [0.06, 0.06, 0.06]\n[material]\nstrength = 0.1\n[run]\nsteps = 10\n",
    );
    let scene = common::build(&bulk);
    let mut run = LiveRun::new(bulk, scene, false);
    match run.handle(&Control::Set(Change::Pressure(0.02))) {
        Some(Event::Refused { reason, .. }) => {
            assert!(reason.contains("no [sliding] part"), "{reason}")
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_run_without_changes_is_a_plain_run_bit_for_bit_and_frames_fall_where_run_puts_them() {
    let (_, scene) = small();
    let mut run = live();
    // Pause, single steps and resume move no bit of the physics.
    let mut frames = advance_to(&mut run, 13);
    run.handle(&Control::Pause);
    assert!(!run.wants_step());
    let paused = run.advance(10);
    assert_eq!(paused.stepped, 0);
    assert!(paused.frames.is_empty() && paused.stop_frame.is_none());
    run.handle(&Control::Step(3));
    frames.extend(advance_to(&mut run, 16));
    assert_eq!(run.mode(), Mode::Paused, "paused after the steps asked");
    run.handle(&Control::Resume);
    frames.extend(advance_to(&mut run, 100));
    let mut plain = scene.clone();
    plain.sim.run(100).unwrap();
    assert!(same_state(run.simulation(), &plain.sim));
    // A frame every 20 steps from step 0 (as `run` puts them), plus a stop frame where
    // the single steps ended.
    let steps: Vec<u64> = frames.iter().map(|f| f.step).collect();
    assert_eq!(steps, [16, 20, 40, 60, 80, 100]);
}

#[test]
fn the_run_length_pauses_once_and_resume_goes_on() {
    let (config, _) = small();
    let mut c = config.clone();
    c.run.steps = Some(45);
    // The run length is the scene's, derived from its config when it was built.
    let mut scene = small().1.clone();
    scene.run_steps = 45;
    let mut run = LiveRun::new(c, scene, false);
    let mut finished = None;
    while run.wants_step() {
        let a = run.advance(1000);
        assert!(a.blew_up.is_none());
        if let Some(Event::Finished { step }) = a.event {
            finished = Some((step, a.stop_frame.map(|f| f.step)));
        }
    }
    assert_eq!(
        finished,
        Some((45, Some(45))),
        "paused with a stop frame at the end (45 is off the 20-step schedule)"
    );
    run.handle(&Control::Resume);
    advance_to(&mut run, 60);
    assert_eq!(run.simulation().step, 60);
    assert_eq!(run.mode(), Mode::Running);
}

#[test]
fn changes_give_the_same_bits_for_any_thread_count() {
    let go = || {
        let mut run = live();
        advance_to(&mut run, 10);
        run.handle(&Control::Set(Change::Strength(0.2)));
        advance_to(&mut run, 30);
        run.handle(&Control::Set(Change::DtFactor(0.07)));
        run.handle(&Control::Set(Change::Pressure(0.03)));
        advance_to(&mut run, 60);
        run.simulation().clone()
    };
    let one = common::with_threads(1, go);
    let two = common::with_threads(2, go);
    assert!(same_state(&one, &two));
}

/// The end of single steps off the frame grid gives a stop frame, which takes no means:
/// the regular frames after it carry the means of a plain run's frames, bit for bit.
#[test]
fn a_stop_frame_leaves_the_next_frames_as_a_plain_runs() {
    let mut run = live();
    run.handle(&Control::Pause);
    run.handle(&Control::Step(16));
    let stop = advance_to(&mut run, 16);
    assert_eq!(stop.iter().map(|f| f.step).collect::<Vec<_>>(), [16]);
    assert_eq!(run.mode(), Mode::Paused);
    run.handle(&Control::Resume);
    let after = advance_to(&mut run, 40);
    let plain = advance_to(&mut live(), 40);
    let p_t = |frames: &[Frame]| -> Vec<(u64, u64)> {
        frames
            .iter()
            .map(|f| (f.step, f.sliding.expect("sliding").p_t_top.to_bits()))
            .collect()
    };
    assert_eq!(p_t(&after), p_t(&plain));
    assert_eq!(p_t(&after).len(), 2, "frames at 20 and 40");
}
