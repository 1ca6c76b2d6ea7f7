//! The library without the command line: a run, its status and its continuation
//! through `runner::run` and typed options, as a script would do them; the run loop
//! with observers of one's own.

mod common;

use common::no_views;
use thirdbody::config::SceneConfig;
use thirdbody::runner::{
    run, Flow, FrameDue, FrameObserver, Observer, Reached, RunOptions, RunStatus, Runner,
    SceneChoice, Silent, Trigger,
};
use thirdbody::window_capture::WindowCapture;

fn tiny(steps: u64, out: &std::path::Path) -> RunOptions {
    RunOptions {
        scene: SceneChoice {
            set: common::TINY
                .iter()
                .skip(1)
                .step_by(2)
                .map(|s| s.to_string())
                .collect(),
            seed: Some(7),
            ..SceneChoice::default()
        },
        out: Some(out.to_path_buf()),
        steps: Some(steps),
        ..RunOptions::default()
    }
}

/// A run of 120 steps and one of 70 continued to 120 end in the same tables and
/// checkpoint, and both say so in a `status.json` read back as a `RunStatus`.
#[test]
fn a_library_run_and_its_continuation_match_one_run() {
    let dir = tempfile::tempdir().unwrap();
    let (one, two) = (dir.path().join("one"), dir.path().join("two"));
    // No viewer: a library caller makes the view sinks it wants (here none).
    let views = &mut no_views;
    let a = run(&tiny(120, &one), views, &Silent).unwrap();
    assert_eq!((a.status.as_str(), a.steps), ("completed", 120));
    run(&tiny(70, &two), views, &Silent).unwrap();
    let resume = RunOptions {
        resume: Some(two.clone()),
        steps: Some(120),
        ..RunOptions::default()
    };
    let b = run(&resume, views, &Silent).unwrap();
    assert_eq!((b.status.as_str(), b.steps), ("completed", 50));
    for d in [&one, &two] {
        let s = RunStatus::read(d).expect("status.json");
        assert_eq!(
            (s.status.as_str(), s.step, s.run_steps),
            ("completed", 120, Some(120))
        );
    }
    assert_eq!(
        RunStatus::read(&two).unwrap().resumed_from_step,
        Some(Some(70))
    );
    common::assert_same_files(
        &one,
        &two,
        &[
            "series.csv",
            "profiles.csv",
            "summary.json",
            "checkpoint.bin",
        ],
    );
}

/// Records the steps at which it is called.
struct Calls {
    trigger: Trigger,
    steps: Vec<u64>,
}

impl Observer for Calls {
    fn trigger(&self) -> Trigger {
        self.trigger
    }
    fn act(&mut self, runner: &Runner<'_>) -> anyhow::Result<Flow> {
        self.steps.push(runner.sim.step);
        Ok(Flow::Continue)
    }
}

/// Frames every 10 steps, and whether each was a stop frame.
#[derive(Default)]
struct Frames(Vec<(u64, FrameDue)>);

impl FrameObserver for Frames {
    fn next_frame(&self, step: u64) -> u64 {
        (step / 10 + 1) * 10
    }
    fn frame(&mut self, runner: &mut Runner<'_>, due: FrameDue) -> anyhow::Result<Flow> {
        self.0.push((runner.sim.step, due));
        Ok(Flow::Continue)
    }
}

/// The run loop calls the frame observer on its schedule (and a stop frame at an end
/// off it), each observer at the multiples of its trigger from step 0, across two
/// advances, and steps the simulation bit for bit as one `Simulation::run` does.
#[test]
fn the_run_loop_calls_each_observer_on_its_trigger_and_moves_no_bit() {
    let config = SceneConfig::default_scene(
        &common::TINY
            .iter()
            .skip(1)
            .step_by(2)
            .map(|s| s.to_string())
            .collect::<Vec<_>>(),
    )
    .unwrap();
    let scene = common::build(&config);
    let mut plain = scene.sim.clone();
    plain.run(45).unwrap();
    let (mut sim, kind) = (scene.sim.clone(), scene.kind);
    let mut window = WindowCapture::new(0);
    let mut runner = Runner::new(&mut sim, &kind, &mut window);
    let (mut frames, mut sevens) = (
        Frames::default(),
        Calls {
            trigger: Trigger::Periodic(7),
            steps: Vec::new(),
        },
    );
    let mut keep = |_: &Runner<'_>| true;
    for target in [23, 45] {
        let reached = runner
            .advance_to(
                target,
                target == 45,
                &mut frames,
                &mut [&mut sevens],
                &mut keep,
            )
            .unwrap();
        assert_eq!(reached, Reached::Target);
    }
    assert_eq!(sevens.steps, [7, 14, 21, 28, 35, 42]);
    use FrameDue::{Regular, Stop};
    assert_eq!(
        frames.0,
        [
            (10, Regular),
            (20, Regular),
            (30, Regular),
            (40, Regular),
            (45, Stop)
        ]
    );
    assert_eq!(common::state_bits(&sim), common::state_bits(&plain));
}

/// The studies a script calls on a finished run return what they measured: `analyze`
/// the summary the run wrote (same frames, p_T to series.csv's 10 digits) and the file's
/// text; `video` one frame per dump; `bench` the steps it timed on the scene's
/// particles, its `Display` ending in the rate it returns.
#[test]
fn studies_called_from_a_script_return_what_they_measured() {
    use thirdbody::study::{self, Bench};
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let mut options = tiny(300, &out);
    options.scene.set.push("output.dump_steps=100".into());
    run(&options, &mut no_views, &Silent).unwrap();

    let analysis = study::analyze(&study::AnalyzeOptions {
        run_dir: out.clone(),
        ..Default::default()
    })
    .unwrap();
    let written = std::fs::read_to_string(&analysis.out).unwrap();
    assert_eq!(written, analysis.json);
    let original: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(
        original["frames_used"].as_u64(),
        Some(analysis.summary.frames_used as u64)
    );
    let (pa, pb) = (
        original["p_t"].as_f64().unwrap(),
        analysis.summary.p_t.unwrap(),
    );
    assert!((pa - pb).abs() <= 1e-8 * pa.abs(), "p_T {pa} vs {pb}");

    let frames = dir.path().join("frames");
    let video = study::video_from_dumps(
        &study::VideoOptions {
            run_dir: out.clone(),
            out: Some(frames.clone()),
            ..Default::default()
        },
        &Silent,
    )
    .unwrap();
    let dumps = std::fs::read_dir(out.join("dumps")).unwrap().count();
    assert!(dumps >= 3, "{dumps} dumps");
    assert_eq!(video.stats.frames, dumps as u64);
    let pngs = std::fs::read_dir(&frames).unwrap().count();
    assert_eq!(pngs, dumps);

    let bench = study::bench(
        &study::BenchOptions {
            scene: study::SceneOptions {
                choice: options.scene.clone(),
                threads: None,
            },
            steps: 20,
            ..Default::default()
        },
        &Silent,
    )
    .unwrap();
    let Bench::Timing(t) = &bench else {
        panic!("bench without --scaling gives a timing")
    };
    let sim = thirdbody::runner::restore_checkpoint(&out).unwrap().sim;
    assert_eq!((t.steps, t.scene.particles), (20, sim.len()));
    assert!((0.0..=1.0).contains(&t.interacting_fraction));
    let text = bench.to_string();
    let last = text.lines().last().unwrap();
    let rate: f64 = last
        .strip_prefix("particle-steps/s: ")
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        (rate - t.particle_steps_per_second).abs() <= 1e-4 * rate,
        "{last}"
    );
}
