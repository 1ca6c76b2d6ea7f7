//! The panel's session without a window: its thread, channels and files; the scene
//! file it exports is accepted by `run` and gives the same derived quantities.

mod common;

use std::sync::mpsc::{channel, Sender};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use thirdbody::config::SceneConfig;
use thirdbody::control::{scene_file_text, Change, Control, Event, Mode};
use thirdbody::output::{Delivery, FrameConsumer, FrameSink, MeasuredFrame};
use thirdbody::runner::{LiveRun, Session, SessionOptions, SinkFactory};
use thirdbody::scene::{scene_time_step, Derived};

/// A tiny sliding scene (about 370 particles), a frame every 25 steps.
fn tiny() -> SceneConfig {
    let text = format!(
        "{}\n[output]\nframe_steps = 25\n",
        common::SMALL_SLIDING
            .replace("length = 0.15", "length = 0.1")
            .replace("height = 0.15", "height = 0.1")
            .replace("steps = 2000", "steps = 400")
    );
    common::scene_config(&text)
}

/// Collects (step, σ_m/E in force, observation present) of every frame it is given.
struct Collect(Sender<(u64, f64, bool)>);

impl FrameConsumer for Collect {
    fn consume(&mut self, m: &MeasuredFrame) -> anyhow::Result<()> {
        let _ = self.0.send((
            m.frame.step,
            m.frame.law.strain_at_strength,
            m.observation.is_some(),
        ));
        Ok(())
    }
}

fn wait_for(session: &Session, what: &str, mut f: impl FnMut(&Event) -> bool) -> Event {
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(300) {
        if let Some(e) = session.next_event(Duration::from_millis(200)) {
            if f(&e) {
                return e;
            }
        }
    }
    panic!("no {what} within 300 s");
}

/// Starts a paused session on the tiny scene, writing to `out`, with the tests' shared
/// packing cache.
fn start_paused(out: &std::path::Path, sinks: SinkFactory) -> Session {
    std::env::set_var(
        "THIRDBODY_CACHE",
        std::env::temp_dir().join("thirdbody-test-cache"),
    );
    let options = SessionOptions {
        config: tiny(),
        source: "<test>".into(),
        out: Some(out.to_path_buf()),
        paused: true,
        exit_at_end: false,
        command_line: "test".into(),
    };
    Session::start(options, sinks, Arc::new(|| {})).unwrap()
}

/// Steps a paused session `steps` steps and waits until it is paused again there.
fn step_and_wait(session: &Session, steps: u64) {
    session.send(Control::Step(steps));
    wait_for(
        session,
        "end of the steps",
        |e| matches!(e, Event::Mode { mode: Mode::Paused, step } if *step == steps),
    );
}

#[test]
fn a_session_applies_requests_records_them_and_exports_a_scene_that_run_accepts() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("panel");
    let (tx, frames) = channel();
    let tx = Arc::new(Mutex::new(tx));
    let sinks: SinkFactory = Box::new(move |_, _, _| {
        let tx = tx.lock().unwrap().clone();
        Ok(vec![FrameSink::spawn(
            "test".into(),
            Delivery::Wait,
            4,
            Collect(tx),
        )?])
    });
    let session = start_paused(&out, sinks);
    // Paused: only the first frame comes.
    let first = frames.recv_timeout(Duration::from_secs(300)).unwrap();
    assert_eq!(first, (0, 0.1, true));
    step_and_wait(&session, 30);
    session.send(Control::Set(Change::Strength(0.2)));
    session.send(Control::Set(Change::Strength(7.0)));
    session.send(Control::Set(Change::Pressure(0.02)));
    let applied = wait_for(&session, "the change", |e| {
        matches!(e, Event::Applied { .. })
    });
    assert!(
        matches!(applied, Event::Applied { step: 30, change: Change::Strength(s), .. } if s == 0.2)
    );
    let refused = wait_for(&session, "the refusal", |e| {
        matches!(e, Event::Refused { .. })
    });
    let Event::Refused { reason, .. } = refused else {
        unreachable!()
    };
    assert!(
        reason.contains("`material.strength` = 7 is out of range"),
        "{reason}"
    );
    wait_for(&session, "the pressure", |e| {
        matches!(e, Event::Applied { .. })
    });
    let exported = dir.path().join("exported.toml");
    session.send(Control::ExportScene(exported.clone()));
    wait_for(&session, "the export", |e| {
        matches!(e, Event::Exported { .. })
    });
    session.send(Control::SaveCheckpoint);
    let saved = wait_for(&session, "the checkpoint", |e| {
        matches!(e, Event::CheckpointSaved { .. })
    });
    assert!(matches!(saved, Event::CheckpointSaved { step: 30, .. }));
    session.send(Control::Resume);
    // A frame at 25 (the interval) and at 30 (where the steps ended); frames after the
    // change carry the new strength, at the multiples of the interval as in `run`.
    let after: Vec<_> = (0..4)
        .map(|_| frames.recv_timeout(Duration::from_secs(300)).unwrap())
        .collect();
    assert_eq!(
        after,
        [
            (25, 0.1, true),
            (30, 0.1, true),
            (50, 0.2, true),
            (75, 0.2, true)
        ]
    );
    session.send(Control::Reset);
    let reset = wait_for(&session, "the reset", |e| {
        matches!(e, Event::ResetDone { .. })
    });
    let Event::ResetDone {
        run_dir,
        parameters,
    } = reset
    else {
        unreachable!()
    };
    assert_eq!(run_dir, dir.path().join("panel-reset1"));
    assert_eq!(
        (parameters.strength, parameters.pressure),
        (0.2, Some(0.02))
    );
    let report = session.finish().unwrap();
    assert_eq!(
        report.run_dirs,
        [out.clone(), dir.path().join("panel-reset1")]
    );
    // The run folder holds what `run` writes, and the changes.
    for f in [
        "config.toml",
        "run.json",
        "series.csv",
        "status.json",
        "controls.csv",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    // Like `run`'s, the status gives the stepping rate (pauses left out).
    let status: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("status.json")).unwrap()).unwrap();
    let steps = status["steps"].as_u64().unwrap();
    let stepping = status["stepping_seconds"].as_f64().unwrap();
    let rate = status["particle_steps_per_second"].as_f64().unwrap();
    assert!(steps > 0 && stepping > 0.0 && rate > 0.0, "{status}");
    assert!(
        stepping <= status["wall_seconds"].as_f64().unwrap(),
        "{status}"
    );
    let controls = std::fs::read_to_string(out.join("controls.csv")).unwrap();
    let rows: Vec<&str> = controls.lines().collect();
    assert_eq!(rows[0], "step,time,distance,key,old,new");
    assert!(
        rows[1].starts_with("30,") && rows[1].ends_with(",material.strength,0.1,0.2"),
        "{}",
        rows[1]
    );
    assert!(
        rows[2].ends_with(",sliding.pressure,0.01,0.02"),
        "{}",
        rows[2]
    );
    assert_eq!(rows.len(), 3, "the refused change is not recorded");
    // The exported scene: what `run` loads from it has the same derived quantities.
    let text = std::fs::read_to_string(&exported).unwrap();
    assert!(
        text.contains("material.strength: 0.1 → 0.2 at step 30"),
        "{text}"
    );
    let loaded = SceneConfig::parse(&text, "exported.toml", &[]).unwrap();
    let mut expected = tiny();
    Change::Strength(0.2).apply_to(&mut expected);
    Change::Pressure(0.02).apply_to(&mut expected);
    assert_eq!(loaded, expected);
    // The checkpoint taken at step 30 resumes with `run` and the parameters in force.
    let resumed = common::thirdbody()
        .args(["run", "--headless", "-q", "--steps", "60", "--resume"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    let status: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("status.json")).unwrap()).unwrap();
    assert_eq!(
        (
            status["resumed_from_step"].as_u64(),
            status["step"].as_u64()
        ),
        (Some(30), Some(60))
    );
    let config = std::fs::read_to_string(out.join("config.toml")).unwrap();
    let config = SceneConfig::parse(&config, "config.toml", &[]).unwrap();
    assert_eq!(config.material.strength, 0.2);
    let run_out = dir.path().join("rerun-of-export");
    let status = common::thirdbody()
        .args(["run", "--headless", "-q", "--steps", "5", "--out"])
        .arg(&run_out)
        .arg(&exported)
        .status()
        .unwrap();
    assert!(status.success());
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_out.join("run.json")).unwrap()).unwrap();
    let dt = scene_time_step(&expected).unwrap();
    assert_eq!(meta["dt"].as_f64().unwrap().to_bits(), dt.to_bits());
}

#[test]
fn an_exported_scene_round_trips_to_identical_derived_quantities() {
    // Every changeable parameter changed, γ given in place of d*, frame interval in
    // time units: what `run` loads back derives exactly the same quantities.
    let mut config = tiny();
    config.run.steps = None;
    config.run.distance = Some(0.37);
    let scene = common::build(&config);
    let mut live = LiveRun::new(config, scene, false);
    for c in [
        Change::Pressure(0.037),
        Change::Velocity(0.0731),
        Change::Strength(0.137),
        Change::SurfaceEnergy(4.321e-5),
        Change::Restitution(0.913),
        Change::DtFactor(0.0789),
        Change::FrameTime(0.123),
    ] {
        assert!(
            matches!(live.handle(&Control::Set(c)), Some(Event::Applied { .. })),
            "{c:?}"
        );
    }
    let text = scene_file_text(live.config(), "a test", live.changes());
    let loaded = SceneConfig::parse(&text, "exported.toml", &[]).unwrap();
    assert_eq!(&loaded, live.config());
    let (a, b) = (
        Derived::of(&loaded).unwrap(),
        Derived::of(live.config()).unwrap(),
    );
    assert_eq!(a, b);
    // Bit for bit: floating values are written in their shortest round-trip form.
    for (x, y) in [
        (a.critical_length, b.critical_length),
        (a.surface_energy, b.surface_energy),
        (a.max_pair_diameter, b.max_pair_diameter),
        (a.fracture_distance, b.fracture_distance),
        (a.dt, b.dt),
    ] {
        assert_eq!(x.to_bits(), y.to_bits());
    }
    assert_eq!(a.dt.to_bits(), live.simulation().settings.dt.to_bits());
    assert_eq!(a.frame_steps, live.scene().frame_steps);
    assert_eq!(
        thirdbody::model::PairLaw::new(&loaded.material().unwrap()),
        live.simulation().law
    );
}

/// A session ended by an interrupt (what the panel does on SIGINT/SIGTERM) says so in
/// its scene's `status.json`, as `run` does; one ended otherwise says it ended in the
/// panel.
#[test]
fn an_interrupted_session_says_so_in_its_status() {
    let dir = tempfile::tempdir().unwrap();
    for interrupt in [true, false] {
        let out = dir.path().join(format!("panel-{interrupt}"));
        let session = start_paused(&out, Box::new(|_, _, _| Ok(Vec::new())));
        step_and_wait(&session, 10);
        if interrupt {
            session.note_interrupt();
        }
        session.finish().unwrap();
        let status: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("status.json")).unwrap())
                .unwrap();
        let want = if interrupt {
            "interrupted"
        } else {
            "ended in the panel"
        };
        assert_eq!(status["status"], want, "{status}");
    }
}
