//! A stop between two frames (the end of `--steps` off the frame grid) changes no
//! measurement: its row of `series.csv` is marked `stop` = 1 and feeds no average, a
//! resumed run removes it, and the regular rows, `summary.json`, the other tables and
//! the final checkpoint are the bytes of an uninterrupted run's (issue 31, point 6).

mod common;
use common::{assert_same_files, thirdbody, TINY};
use std::path::Path;

/// Every file a measured run writes that a resumed run must reproduce.
const OUTPUTS: [&str; 6] = [
    "series.csv",
    "profiles.csv",
    "events.csv",
    "wear_particles.csv",
    "summary.json",
    "checkpoint.bin",
];

fn run(args: &[&str]) {
    let out = thirdbody().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "thirdbody {args:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A new run of `steps` steps into `dir` (one frame every 50 steps, one thread).
fn fresh(dir: &Path, steps: u64, extra: &[&str]) {
    let (d, s) = (dir.to_str().unwrap().to_string(), steps.to_string());
    let mut a = vec!["run", "--steps", &s, "-q", "--threads", "1", "--out", &d];
    a.extend(TINY);
    a.extend(extra);
    run(&a);
}

fn resume(dir: &Path, steps: u64, threads: &str) {
    let (d, s) = (dir.to_str().unwrap().to_string(), steps.to_string());
    run(&[
        "run",
        "--resume",
        &d,
        "--steps",
        &s,
        "-q",
        "--threads",
        threads,
    ]);
}

/// The rows of `series.csv` as (step, stop flag), checking the `stop` column is last.
fn rows(dir: &Path) -> Vec<(u64, String)> {
    let text = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap().rsplit(',').next(), Some("stop"));
    lines
        .map(|l| {
            let step = l.split(',').next().unwrap().parse().unwrap();
            (step, l.rsplit(',').next().unwrap().to_string())
        })
        .collect()
}

fn summary_frames(dir: &Path) -> u64 {
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    s["frames_total"].as_u64().expect("frames_total")
}

/// Stops at 130 (off the grid), 200 (on it) and 275 (off it, resumed on two threads),
/// with a periodic checkpoint off the grid: the run that stopped three times ends in
/// the files of one that did not, and each stop's folder holds the files of an
/// uninterrupted run of that length, stop row included.
#[test]
fn stops_on_and_off_the_frame_grid_change_no_measurement() {
    let tmp = tempfile::tempdir().unwrap();
    let chain = tmp.path().join("chain");
    fresh(&chain, 130, &["--checkpoint-every", "70"]);
    // The stop row: the last, marked; the frames at 0, 50, 100 regular; the summary
    // counts the regular frames only.
    assert_eq!(
        rows(&chain),
        [(0, "0"), (50, "0"), (100, "0"), (130, "1")].map(|(s, f)| (s, f.to_string()))
    );
    assert_eq!(summary_frames(&chain), 3);
    let status: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(chain.join("status.json")).unwrap()).unwrap();
    assert_eq!(
        (status["frames"].as_u64(), status["stop_rows"].as_u64()),
        (Some(3), Some(1))
    );
    let alone = |steps: u64| {
        let d = tmp.path().join(format!("alone-{steps}"));
        fresh(&d, steps, &[]);
        d
    };
    assert_same_files(&alone(130), &chain, &OUTPUTS);
    resume(&chain, 200, "1");
    // On the grid: no stop row, and the row at 50-step intervals only.
    assert!(rows(&chain).iter().all(|(s, f)| f == "0" && s % 50 == 0));
    assert_eq!(rows(&chain).last().unwrap().0, 200);
    assert_same_files(&alone(200), &chain, &OUTPUTS);
    resume(&chain, 275, "2");
    assert_eq!(rows(&chain).last().unwrap(), &(275, "1".to_string()));
    assert_same_files(&alone(275), &chain, &OUTPUTS);
    resume(&chain, 400, "1");
    let full = alone(400);
    assert!(rows(&full).iter().all(|(_, f)| f == "0"));
    assert_same_files(&full, &chain, &OUTPUTS);
}

/// A stop shortly before a frame, closer to it than the wear window: the capture of
/// that frame's window was taken before the stop, and the resumed run measures the
/// frame over the whole window, as the uninterrupted one does.
#[test]
fn a_stop_inside_a_wear_window_measures_the_next_frame_unchanged() {
    let tmp = tempfile::tempdir().unwrap();
    // A window of about 30 of the 50 steps (0.02 L at v0 = 0.1 is 0.2 time units).
    let window = ["--set", "measurements.wear_window=0.0002"];
    let chain = tmp.path().join("chain");
    fresh(&chain, 190, &window);
    assert_eq!(rows(&chain).last().unwrap(), &(190, "1".to_string()));
    resume(&chain, 300, "1");
    let full = tmp.path().join("full");
    fresh(&full, 300, &window);
    assert_same_files(&full, &chain, &OUTPUTS);
}
