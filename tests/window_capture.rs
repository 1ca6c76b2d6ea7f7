//! The wear window of a frame (src/window_capture.rs): displacements across the
//! periodic boundary are minimum images, and a run stopped and restored between a
//! capture and its frame measures that frame as an uninterrupted run does.

mod common;
use common::*;
use glam::DVec3;
use thirdbody::codec::{Reader, Writer};
use thirdbody::config::SceneConfig;
use thirdbody::frame::{Frame, FrameContent};
use thirdbody::measure::{RawMeasurement, WearSettings};
use thirdbody::model::PairLaw;
use thirdbody::runner::PackingCache;
use thirdbody::scene::{build_scene, Scene, SceneKind};
use thirdbody::sim::Simulation;
use thirdbody::window_capture::{WindowCapture, WindowDisplacements};

const CONTENT: FrameContent = FrameContent {
    particles: true,
    pairs: true,
};

fn cached(config: &SceneConfig) -> Scene {
    let mut cache = PackingCache {
        dir: Some(std::env::temp_dir().join("thirdbody-test-cache")),
        hits: 0,
        misses: 0,
        warnings: Vec::new(),
    };
    build_scene(config, &mut cache, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_displacement_across_the_periodic_boundary_is_its_minimum_image() {
    // One free particle 1e-3 L from the +x and +z faces of a periodic 0.05 L box,
    // moving at v = (0.1, 0, 0.05): over the window it leaves through both faces and
    // is wrapped to the far side. Free flight: its displacement is v·Δt to rounding.
    let v = DVec3::new(0.1, 0.0, 0.05);
    let text = format!(
        "version = 1\nname = \"crossing\"\nseed = 1\n[run]\nsteps = 100\n[box]\nsize = [0.05, 0.05, 0.05]\nperiodic = [true, false, true]\n[[particle]]\nposition = [0.049, 0.025, 0.049]\nradius = 0.005\nvelocity = [{}, {}, {}]\n",
        v.x, v.y, v.z
    );
    let mut scene = cached(&scene_config(&text));
    let sim = &mut scene.sim;
    let mut window = WindowCapture::new(100);
    assert_eq!(window.prepare(sim, 100), None, "captured at once (step 0)");
    assert_eq!(window.pending_step(), Some(0));
    sim.run(100).unwrap();
    let mut frame = Frame::capture(sim, &scene.kind, CONTENT);
    window.attach(&mut frame, sim);
    let x = frame.particles.as_ref().unwrap().position[0];
    assert!(x.x < 0.01 && x.z < 0.01, "wrapped: {x}");
    let w = frame.window.expect("a window");
    let expected = v * w.duration;
    assert!(w.duration > 0.0 && expected.x > 1e-3 && expected.z > 1e-3);
    // Unwrapped, it would be expected − 0.05 L along x and z.
    assert!(
        (w.displacement[0] - expected).length() < 1e-12,
        "{} vs {expected}",
        w.displacement[0]
    );
    assert_eq!((w.start_step, frame.step), (0, 100));
    assert!(window.pending_step().is_none(), "used by its frame");
}

#[test]
fn a_capture_serves_its_frame_and_the_frames_before_it() {
    // One particle in free flight; windows of 30 steps before frames at 100 and 110.
    let text = "version = 1\nname = \"flight\"\nseed = 1\n[run]\nsteps = 200\n[box]\nsize = [0.05, 0.05, 0.05]\nperiodic = [true, false, true]\n[[particle]]\nposition = [0.02, 0.025, 0.02]\nradius = 0.005\nvelocity = [0.1, 0.0, 0.0]\n";
    let mut scene = cached(&scene_config(text));
    let (sim, kind) = (&mut scene.sim, scene.kind);
    let mut window = WindowCapture::new(30);
    assert_eq!(window.prepare(sim, 100), Some(70), "due at 70");
    sim.run(70).unwrap();
    assert_eq!(window.prepare(sim, 100), None);
    assert_eq!(window.prepare(sim, 100), None, "taken once");
    assert_eq!(window.pending_step(), Some(70));
    // A frame at 85 (the panel's single steps) uses it and leaves it for the frame at 100.
    sim.run(15).unwrap();
    let mut early = Frame::capture(sim, &kind, CONTENT);
    window.attach(&mut early, sim);
    assert_eq!(early.window.as_ref().map(|w| w.start_step), Some(70));
    assert_eq!(window.pending_step(), Some(70));
    sim.run(15).unwrap();
    let mut frame = Frame::capture(sim, &kind, CONTENT);
    window.attach(&mut frame, sim);
    let w = frame.window.expect("the frame's window");
    assert_eq!((w.start_step, window.pending_step()), (70, None));
    assert!((w.duration - 30.0 * sim.settings.dt).abs() < 1e-12);
    // The last frame of a run 10 steps after this one: its capture step (80) has
    // passed, so it is taken at once and the window is 10 steps.
    assert_eq!(window.prepare(sim, 110), None);
    assert_eq!(window.pending_step(), Some(100));
    // A frame at the capture's own step has no window.
    let mut same = Frame::capture(sim, &kind, CONTENT);
    window.attach(&mut same, sim);
    assert!(same.window.is_none());
}

/// Steps `sim` from its step to `end` as `thirdbody run` does, with a frame every 50
/// steps and each frame's window captured `window` steps before it; returns each
/// frame's window and measurement.
type Measured = Vec<(Option<WindowDisplacements>, RawMeasurement)>;
fn advance(
    sim: &mut Simulation,
    kind: &SceneKind,
    window: &mut WindowCapture,
    end: u64,
) -> Measured {
    let wear = WearSettings::default();
    let mut out = Vec::new();
    while sim.step < end {
        let next_frame = (sim.step / 50 + 1) * 50;
        let stop = window
            .prepare(sim, next_frame)
            .unwrap_or(next_frame)
            .min(end);
        sim.run(stop - sim.step).unwrap();
        if sim.step.is_multiple_of(50) {
            let mut frame = Frame::capture(sim, kind, CONTENT);
            window.attach(&mut frame, sim);
            let raw = RawMeasurement::from_frame(&frame, 50, &wear).unwrap();
            out.push((frame.window, raw));
        }
    }
    window.prepare(sim, (sim.step / 50 + 1) * 50);
    out
}

/// What a checkpoint keeps of a run loop between a capture and its frame.
fn restore(sim: &Simulation, window: &WindowCapture, law: PairLaw) -> (Simulation, WindowCapture) {
    let (mut s, mut w) = (Writer::new(), Writer::new());
    sim.encode_state(&mut s);
    window.encode_state(&mut w);
    let sim = Simulation::decode_state(&mut Reader::new(&s.bytes), law).unwrap();
    let window = WindowCapture::decode_state(&mut Reader::new(&w.bytes), 30).unwrap();
    (sim, window)
}

#[test]
fn a_run_restored_between_a_capture_and_its_frame_measures_it_unchanged() {
    // L = H = 0.1 (about 370 particles), frames every 50 steps, windows of 30: captures
    // at 20, 70, 120. Stopped at 85, between the capture at 70 and the frame at 100.
    let text = SMALL_SLIDING
        .replace("length = 0.15", "length = 0.1")
        .replace("height = 0.15", "height = 0.1");
    let config = scene_config(&text);
    let law = PairLaw::new(&config.material().unwrap());
    let scene = cached(&config);
    let kind = scene.kind;
    let mut sim = scene.sim.clone();
    let mut window = WindowCapture::new(30);
    let whole = advance(&mut sim, &kind, &mut window, 150);
    assert_eq!(whole.len(), 3);
    assert!(whole
        .iter()
        .all(|(w, _)| w.as_ref().is_some_and(|w| w.start_step % 50 == 20)));
    // The displacements are not all zero: the comparison below can tell windows apart.
    assert!(whole[1]
        .0
        .as_ref()
        .unwrap()
        .displacement
        .iter()
        .any(|u| u.length() > 0.0));

    let mut sim = scene.sim.clone();
    let mut window = WindowCapture::new(30);
    let mut first = advance(&mut sim, &kind, &mut window, 85);
    assert_eq!(window.pending_step(), Some(70));
    let (mut sim_b, mut window_b) = restore(&sim, &window, law);
    first.extend(advance(&mut sim_b, &kind, &mut window_b, 150));
    assert!(first == whole, "the restored run measures otherwise");

    // Without the capture, the frame at 100 would start its window at 85: the test
    // sees the difference.
    let (mut sim_c, _) = restore(&sim, &window, law);
    let fresh = advance(&mut sim_c, &kind, &mut WindowCapture::new(30), 150);
    assert_eq!(fresh[0].0.as_ref().unwrap().start_step, 85);
    assert!(fresh[0] != whole[1]);
}
