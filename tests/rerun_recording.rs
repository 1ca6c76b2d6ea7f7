//! Rerun recordings read back with the official tooling: `rerun::ChunkStore` (the SDK's
//! reader) and the `rerun` CLI (`rerun rrd verify`, from `pip install
//! rerun-sdk==0.36.3`; `.ci/run` installs it and sets `RERUN_CLI`).
#![cfg(feature = "rerun")]

mod common;

use common::{assert_success, thirdbody, TINY};
use rerun::ChunkStore;
use rerun::{components, Points3D, Scalars, StoreKind, TimelineName};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The recording and (if sent) the blueprint store of an `.rrd` file.
fn read_rrd(path: &Path) -> (ChunkStore, Option<ChunkStore>) {
    let mut file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let stores = ChunkStore::from_rrd_reader(&rerun::ChunkStoreConfig::DEFAULT, &mut file)
        .unwrap_or_else(|e| panic!("{}: {e:#}", path.display()));
    let mut recording = None;
    let mut blueprint = None;
    for (id, store) in stores {
        match id.kind() {
            StoreKind::Recording => recording = Some(store),
            StoreKind::Blueprint => blueprint = Some(store),
        }
    }
    (recording.expect("a recording store"), blueprint)
}

fn entities(store: &ChunkStore) -> BTreeSet<String> {
    store.all_entities().iter().map(|e| e.to_string()).collect()
}

/// `f` of each logged batch of component `C` of `entity`, by step.
fn per_step<C: rerun::Component, T>(
    store: &ChunkStore,
    entity: &str,
    component: rerun::ComponentIdentifier,
    f: impl Fn(&[C]) -> T,
) -> BTreeMap<i64, T> {
    let mut out = BTreeMap::new();
    for chunk in store.iter_physical_chunks() {
        if chunk.entity_path().to_string() != entity {
            continue;
        }
        let steps = chunk.iter_component_indices(TimelineName::from("step"), component);
        for ((t, _), batch) in steps.zip(chunk.iter_component::<C>(component)) {
            out.insert(t.as_i64(), f(&batch));
        }
    }
    out
}

/// Number of points of `entity` per step.
fn points_per_step(store: &ChunkStore, entity: &str) -> BTreeMap<i64, usize> {
    let c = Points3D::descriptor_positions().component;
    per_step(store, entity, c, |b: &[components::Position3D]| b.len())
}

/// The scalar of `entity` per step.
fn scalars_per_step(store: &ChunkStore, entity: &str) -> BTreeMap<i64, f64> {
    let c = Scalars::descriptor_scalars().component;
    per_step(store, entity, c, |b: &[components::Scalar]| b[0].0 .0)
}

/// A column of `series.csv` by step.
fn series_column(dir: &Path, column: &str) -> BTreeMap<i64, f64> {
    let text = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let k = header.iter().position(|c| *c == column).unwrap();
    let s = header.iter().position(|c| *c == "step").unwrap();
    lines
        .map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            (v[s].parse().unwrap(), v[k].parse().unwrap())
        })
        .collect()
}

fn particles_of(dir: &Path) -> usize {
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("run.json")).unwrap()).unwrap();
    meta["particles"].as_u64().unwrap() as usize
}

/// Runs the tiny scene for `steps` steps, saving to `<tmp>/run.rrd`, with `extra`
/// arguments; returns the temporary folder, the run folder and the recording.
fn record(steps: &str, extra: &[&str]) -> (tempfile::TempDir, PathBuf, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let rrd = dir.path().join("run.rrd");
    run_ok(
        thirdbody()
            .args(["run", "--steps", steps, "-q", "--out"])
            .arg(&out)
            .arg("--save")
            .arg(&rrd)
            .args(TINY)
            .args(extra),
    );
    (dir, out, rrd)
}

fn run_ok(cmd: &mut Command) -> std::process::Output {
    let out = cmd.output().unwrap();
    assert_success(&out);
    out
}

const PARTICLE_GROUPS: [&str; 4] = [
    "/world/particles/bottom_layer",
    "/world/particles/top_layer",
    "/world/particles/lower_body",
    "/world/particles/upper_body",
];

#[test]
fn a_headless_recording_reads_back_with_the_official_reader() {
    let (_dir, out, rrd) = record("200", &[]);
    let (store, blueprint) = read_rrd(&rrd);
    let found = entities(&store);
    for e in PARTICLE_GROUPS.iter().copied().chain([
        "/world/particles/wear_particles",
        "/world/tbl/bounds",
        "/world/domain",
        "/profiles/velocity/average",
        "/profiles/density/raw",
        "/profiles/density/filtered",
        "/profiles/density/fit",
        "/series/h_tbl/raw",
        "/series/h_tbl/average",
        "/series/p_t/top",
        "/series/p_n/measured",
        "/series/kinetic_energy",
        "/series/wear_particles",
        "/events/regime",
    ]) {
        assert!(found.contains(e), "missing {e} in {found:?}");
    }
    // Frames at steps 0, 50, ..., 200: the cadence.
    let moving = points_per_step(&store, "/world/particles/upper_body");
    assert_eq!(
        moving.keys().copied().collect::<Vec<_>>(),
        [0, 50, 100, 150, 200]
    );
    // One batch per group; together they hold every particle (no decimation here).
    let fixed = points_per_step(&store, "/world/particles/bottom_layer");
    assert_eq!(fixed.len(), 1, "the fixed layer is logged once, static");
    let per_frame: usize = PARTICLE_GROUPS[1..]
        .iter()
        .map(|g| points_per_step(&store, g)[&100])
        .sum::<usize>()
        + fixed.values().sum::<usize>();
    assert_eq!(per_frame, particles_of(&out));
    // The logged p_N is series.csv's.
    let logged = scalars_per_step(&store, "/series/p_n/measured");
    let written = series_column(&out, "p_n");
    assert_eq!(logged.len(), written.len());
    for (step, v) in &written {
        let l = logged[step];
        assert!(
            (l - v).abs() <= 1e-8 * v.abs() + 1e-15,
            "step {step}: {l} vs {v}"
        );
    }
    // The blueprint was sent, with the eye along z.
    let blueprint = blueprint.expect("a blueprint store");
    assert!(
        entities(&blueprint)
            .iter()
            .any(|e| e.ends_with("/EyeControls3D")),
        "{:?}",
        entities(&blueprint)
    );
    let status: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("status.json")).unwrap()).unwrap();
    assert_eq!(status["views"][0]["frames_written"], 5);
    assert_eq!(status["view_frames_dropped"], 0);

    common::assert_rrd_verifies(&rrd);
}

#[test]
fn the_point_cap_decimates_and_no_blueprint_sends_none() {
    let (_dir, out, rrd) = record("50", &["--no-blueprint", "--set", "output.max_points=100"]);
    let (store, blueprint) = read_rrd(&rrd);
    assert!(blueprint.is_none(), "--no-blueprint sent a blueprint");
    let n = particles_of(&out);
    let stride = n.div_ceil(100);
    let drawn: usize = PARTICLE_GROUPS
        .iter()
        .map(|g| {
            points_per_step(&store, g)
                .values()
                .next()
                .copied()
                .unwrap_or(0)
        })
        .sum();
    assert_eq!(drawn, (n - 1) / stride + 1);
    assert!(drawn <= 100);
}

#[test]
fn with_no_viewer_and_no_flag_a_run_records_a_file_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    // PATH without any `rerun`.
    let path: Vec<PathBuf> = std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())
        .filter(|d| !d.join("rerun").exists())
        .collect();
    let result = run_ok(
        thirdbody()
            .env("PATH", std::env::join_paths(path).unwrap())
            .args(["run", "--steps", "50", "--out"])
            .arg(&out)
            .args(TINY),
    );
    let err = String::from_utf8_lossy(&result.stderr);
    let rrd = out.join("recording.rrd");
    assert!(err.contains("no Rerun viewer"), "{err}");
    assert!(err.contains(&format!("rerun {}", rrd.display())), "{err}");
    assert!(err.contains("pip install rerun-sdk==0.36.3"), "{err}");
    let (store, _) = read_rrd(&rrd);
    assert_eq!(
        points_per_step(&store, "/world/particles/upper_body").len(),
        2
    );
}

#[test]
fn a_killed_recording_opens_up_to_its_last_flushed_frame() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let rrd = dir.path().join("killed.rrd");
    let mut child = thirdbody()
        .args(["run", "--steps", "1000000", "-q", "--out"])
        .arg(&out)
        .arg("--save")
        .arg(&rrd)
        .args(&TINY[..4])
        .args(["--set", "output.frame_steps=1000"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let rows = |out: &Path| {
        std::fs::read_to_string(out.join("series.csv"))
            .map(|t| t.lines().count().saturating_sub(1))
            .unwrap_or(0)
    };
    let t0 = Instant::now();
    while rows(&out) < 4 {
        assert!(
            t0.elapsed() < Duration::from_secs(120),
            "the run made no frames"
        );
        assert!(child.try_wait().unwrap().is_none(), "the run ended early");
        std::thread::sleep(Duration::from_millis(50));
    }
    child.kill().unwrap(); // SIGKILL: no footer, no final flush
    child.wait().unwrap();
    let written = rows(&out);
    let (store, _) = read_rrd(&rrd);
    let frames = points_per_step(&store, "/world/particles/upper_body");
    // Every frame in the file is whole, in order from the start, and it holds all the
    // frames written to series.csv but those still queued for the file (≤ 4 + 1).
    let steps: Vec<i64> = frames.keys().copied().collect();
    assert_eq!(
        steps,
        (0..steps.len() as i64)
            .map(|k| 1000 * k)
            .collect::<Vec<_>>()
    );
    assert!(
        frames.len() <= written,
        "{} frames > {written} rows",
        frames.len()
    );
    assert!(
        frames.len() + 5 >= written,
        "{} frames, {written} rows",
        frames.len()
    );
    assert!(!frames.is_empty());
    let sizes: BTreeSet<usize> = frames.values().copied().collect();
    assert_eq!(sizes.len(), 1, "a torn batch: {sizes:?}");
}
