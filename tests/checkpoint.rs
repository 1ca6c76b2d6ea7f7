//! Checkpoints: a resumed run is bit-identical to an uninterrupted one, outputs
//! included; SIGINT leaves a checkpoint and complete outputs that resume; damaged or
//! foreign checkpoints are refused with the reason.

mod common;
use common::{thirdbody, TINY};
use std::path::Path;
const OUTPUTS: [&str; 5] = [
    "series.csv",
    "profiles.csv",
    "events.csv",
    "wear_particles.csv",
    "summary.json",
];

fn run(args: &[&str]) -> std::process::Output {
    let out = thirdbody().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "thirdbody {args:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn assert_same_outputs(a: &Path, b: &Path) {
    common::assert_same_files(a, b, &OUTPUTS);
}

fn status(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("status.json")).unwrap()).unwrap()
}

#[test]
fn resume_is_bit_identical_to_an_uninterrupted_run() {
    let tmp = tempfile::tempdir().unwrap();
    let (full, half) = (tmp.path().join("full"), tmp.path().join("half"));
    let p = |d: &Path| d.to_str().unwrap().to_string();
    let mut a = vec!["run", "--steps", "400", "-q", "--threads", "1", "--out"];
    let fp = p(&full);
    a.push(&fp);
    a.extend(TINY);
    run(&a);
    // Half the run on another thread count, with periodic checkpoints off the frame grid.
    let hp = p(&half);
    let mut b = vec![
        "run",
        "--steps",
        "200",
        "-q",
        "--threads",
        "2",
        "--checkpoint-every",
        "70",
        "--out",
        &hp,
    ];
    b.extend(TINY);
    run(&b);
    assert_eq!(status(&half)["status"], "completed");
    run(&[
        "run",
        "--resume",
        &hp,
        "--steps",
        "400",
        "-q",
        "--threads",
        "1",
    ]);
    assert_same_outputs(&full, &half);
    // The final states, and everything else in the checkpoints, are the same bytes.
    let ck = |d: &Path| std::fs::read(d.join("checkpoint.bin")).unwrap();
    assert!(ck(&full) == ck(&half), "final checkpoints differ");
    let s = status(&half);
    assert_eq!(
        (s["step"].as_u64(), s["resumed_from_step"].as_u64()),
        (Some(400), Some(200))
    );
    // Nothing left to do: a second resume changes nothing.
    run(&["run", "--resume", &hp, "-q"]);
    assert_same_outputs(&full, &half);

    // A damaged checkpoint is refused, naming the file and the reason.
    let bytes = ck(&half);
    let mut bad = bytes.clone();
    let k = bad.len() / 2;
    bad[k] ^= 0x10;
    std::fs::write(half.join("checkpoint.bin"), &bad).unwrap();
    let out = thirdbody()
        .args(["run", "--resume", &hp, "--steps", "450", "-q"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("checkpoint.bin") && err.contains("checksum"),
        "{err}"
    );
    std::fs::write(half.join("checkpoint.bin"), &bytes[..bytes.len() - 5]).unwrap();
    let out = thirdbody()
        .args(["run", "--resume", &hp, "-q"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains("truncated"));
    // A checkpoint that belongs to another run is refused.
    std::fs::write(half.join("checkpoint.bin"), &bytes).unwrap();
    let config = std::fs::read_to_string(half.join("config.toml")).unwrap();
    std::fs::write(
        half.join("config.toml"),
        config.replace("pressure = 0.01", "pressure = 0.02"),
    )
    .unwrap();
    let out = thirdbody()
        .args(["run", "--resume", &hp, "--steps", "450", "-q"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("does not belong"),
        "{err}"
    );
}

/// Under the full 2022 law the state also holds the spins, their forces and every
/// pair's tangential history: a run stopped at step 200 on two threads (with a periodic
/// checkpoint off the frame grid) and resumed on one ends in the bytes of an
/// uninterrupted one-thread run.
#[test]
fn resume_with_tangential_histories_is_bit_identical() {
    let tmp = tempfile::tempdir().unwrap();
    let (full, half) = (tmp.path().join("full"), tmp.path().join("half"));
    let (fp, hp) = (
        full.to_str().unwrap().to_string(),
        half.to_str().unwrap().to_string(),
    );
    let law = ["--set", "material.poisson_ratio=0.2"];
    let mut a = vec![
        "run",
        "--steps",
        "400",
        "-q",
        "--threads",
        "1",
        "--out",
        &fp,
    ];
    a.extend(TINY);
    a.extend(law);
    run(&a);
    let mut b = vec![
        "run",
        "--steps",
        "200",
        "-q",
        "--threads",
        "2",
        "--checkpoint-every",
        "70",
        "--out",
        &hp,
    ];
    b.extend(TINY);
    b.extend(law);
    run(&b);
    run(&[
        "run",
        "--resume",
        &hp,
        "--steps",
        "400",
        "-q",
        "--threads",
        "1",
    ]);
    assert_same_outputs(&full, &half);
    let ck = |d: &Path| std::fs::read(d.join("checkpoint.bin")).unwrap();
    assert!(ck(&full) == ck(&half), "final checkpoints differ");
    // The rotation is there: the checkpoint is larger than the normal-only law's by
    // the spins, spin forces and histories.
    let normal = tmp.path().join("normal");
    let np = normal.to_str().unwrap().to_string();
    let mut c = vec!["run", "--steps", "50", "-q", "--threads", "1", "--out", &np];
    c.extend(TINY);
    run(&c);
    assert!(
        ck(&full).len() > ck(&normal).len() + 370 * 48,
        "no rotation state stored"
    );
}

#[cfg(unix)]
#[test]
fn sigint_leaves_a_checkpoint_and_complete_outputs_that_resume() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("interrupted");
    let mut child = thirdbody()
        .args(["run", "--steps", "1000000", "-q", "--threads", "1", "--out"])
        .arg(&dir)
        .args(TINY)
        .spawn()
        .unwrap();
    // Wait for a few frames, then interrupt.
    let t0 = std::time::Instant::now();
    loop {
        let rows = std::fs::read_to_string(dir.join("series.csv"))
            .map(|s| s.lines().count())
            .unwrap_or(0);
        if rows >= 4 {
            break;
        }
        assert!(t0.elapsed().as_secs() < 120, "the run wrote no frames");
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    // SAFETY: kill(2) on the id of the child started above.
    unsafe {
        libc::kill(child.id() as libc::pid_t, libc::SIGINT);
    }
    let code = child.wait().unwrap();
    assert!(code.success(), "an interrupted run exits cleanly");
    let s = status(&dir);
    assert_eq!(s["status"], "interrupted");
    let stop = s["step"].as_u64().unwrap();
    assert!(dir.join("checkpoint.bin").exists() && dir.join("summary.json").exists());
    // Complete outputs: every row whole, no frame beyond the stop.
    let series = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    assert!(series.ends_with('\n'));
    let width = series.lines().next().unwrap().split(',').count();
    let steps: Vec<u64> = series
        .lines()
        .skip(1)
        .map(|l| {
            assert_eq!(l.split(',').count(), width, "a whole row: {l}");
            l.split(',').next().unwrap().parse().unwrap()
        })
        .collect();
    assert!(steps.iter().all(|&k| k <= stop && k % 50 == 0));
    // Resume to a length past the stop, and compare with an uninterrupted run of it.
    let end = (stop / 50 + 2) * 50;
    let ends = end.to_string();
    let dp = dir.to_str().unwrap();
    run(&[
        "run",
        "--resume",
        dp,
        "--steps",
        &ends,
        "-q",
        "--threads",
        "1",
    ]);
    let reference = tmp.path().join("reference");
    let rp = reference.to_str().unwrap();
    let mut a = vec!["run", "--steps", &ends, "-q", "--threads", "1", "--out", rp];
    a.extend(TINY);
    run(&a);
    assert_same_outputs(&reference, &dir);
}
