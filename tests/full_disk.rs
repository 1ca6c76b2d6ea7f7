//! A run whose folder fills up (a 300 kB tmpfs) stops with the file and the OS error,
//! the step reached and what was kept; the simulation stops with it, and the checkpoint
//! on disk is whole and resumes (issue 31, point 2).
//!
//! Mounting needs root (CAP_SYS_ADMIN). As root, or in CI (`CI` set), a failed mount
//! fails the test; otherwise the test prints why it is skipped.
#![cfg(target_os = "linux")]

mod common;
use common::{thirdbody, TINY};
use std::path::{Path, PathBuf};

/// A tmpfs of `size` mounted on a fresh folder, unmounted when dropped.
struct Tmpfs {
    mount: PathBuf,
    _dir: tempfile::TempDir,
}

impl Tmpfs {
    /// None (with the reason printed) where mounting is impossible and allowed to be.
    fn mount(size: &str) -> Option<Tmpfs> {
        let dir = tempfile::tempdir().unwrap();
        let mount = dir.path().join("disk");
        std::fs::create_dir(&mount).unwrap();
        let out = std::process::Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(&mount)
            .output();
        let failure = match out {
            Ok(o) if o.status.success() => None,
            Ok(o) => Some(String::from_utf8_lossy(&o.stderr).trim().to_string()),
            Err(e) => Some(format!("mount: {e}")),
        };
        if let Some(why) = failure {
            // SAFETY: geteuid has no preconditions.
            let root = unsafe { libc::geteuid() } == 0;
            assert!(
                !root && std::env::var_os("CI").is_none(),
                "cannot mount a tmpfs (root: {root}, CI: {}): {why}",
                std::env::var_os("CI").is_some()
            );
            // Straight to stderr, past the harness's capture: the skip shows.
            let _ = std::io::Write::write_all(
                &mut std::io::stderr(),
                format!("skipped: mounting a tmpfs needs root ({why})\n").as_bytes(),
            );
            return None;
        }
        Some(Tmpfs { mount, _dir: dir })
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = std::process::Command::new("umount")
            .arg(&self.mount)
            .status();
    }
}

/// Runs a long tiny scene into `dir` (checkpoints every 100 steps), which cannot end
/// before the disk fills; returns its stderr after checking it failed.
fn run_until_full(dir: &Path, extra: &[&str]) -> String {
    let mut c = thirdbody();
    // --headless: no recording.rrd, whose writes (by the Rerun SDK's own thread, at
    // its own moments) would make which write meets the full disk first a race.
    c.args(["run", "--steps", "2000000", "-q", "--headless"])
        .args(["--threads", "1", "--checkpoint-every", "100", "--out"])
        .arg(dir)
        .args(TINY)
        .args(extra);
    let out = c.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1), "{err}");
    err
}

/// The step reached and the checkpoint's step, read from the message.
fn steps_of(err: &str) -> (u64, u64) {
    let after = |key: &str| -> u64 {
        let at = err
            .find(key)
            .unwrap_or_else(|| panic!("no `{key}` in: {err}"))
            + key.len();
        err[at..]
            .split(|c: char| !c.is_ascii_digit())
            .next()
            .unwrap()
            .parse()
            .unwrap_or_else(|_| panic!("no number after `{key}` in: {err}"))
    };
    (after("stopped at step "), after("the checkpoint of step "))
}

/// Copies the run folder off the full disk and resumes it a little further: the
/// checkpoint is whole, and the resumed run ends in the series and checkpoint of an
/// uninterrupted run with the same `extra` arguments.
fn resumes_identically(full_dir: &Path, checkpoint: u64, extra: &[&str]) {
    let tmp = tempfile::tempdir().unwrap();
    let copy = tmp.path().join("copy");
    std::fs::create_dir(&copy).unwrap();
    for e in std::fs::read_dir(full_dir).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_file() {
            std::fs::copy(e.path(), copy.join(e.file_name())).unwrap();
        }
    }
    let end = (checkpoint + 100).to_string();
    let out = thirdbody()
        .args(["run", "--resume"])
        .arg(&copy)
        .args(["--steps", &end, "-q", "--threads", "1"])
        .output()
        .unwrap();
    common::assert_success(&out);
    let reference = tmp.path().join("reference");
    let out = thirdbody()
        .args(["run", "--steps", &end, "-q", "--threads", "1", "--out"])
        .arg(&reference)
        .args(TINY)
        .args(extra)
        .output()
        .unwrap();
    common::assert_success(&out);
    for f in ["series.csv", "checkpoint.bin"] {
        assert!(
            std::fs::read(copy.join(f)).unwrap() == std::fs::read(reference.join(f)).unwrap(),
            "{f} of the run resumed from the kept checkpoint differs from an uninterrupted run's"
        );
    }
}

fn check_message(err: &str, dir: &Path) -> (u64, u64) {
    assert!(
        err.contains("No space left on device") && !err.contains("recorder thread stopped"),
        "{err}"
    );
    let (stopped, checkpoint) = steps_of(err);
    assert!(err.contains(&format!("kept in {}", dir.display())), "{err}");
    assert!(
        err.contains(&format!("thirdbody run --resume {}", dir.display())),
        "{err}"
    );
    // The simulation stopped with the output: a frame is sent every 50 steps and the
    // loop looks at the recorder every 64 at most, so it stops within a few frames of
    // the failure (the channel holds 8 records), far from the 2 000 000 asked for.
    assert!(
        checkpoint <= stopped && stopped - checkpoint <= 100 + 8 * 50 + 64,
        "stopped at {stopped}, checkpoint {checkpoint}: {err}"
    );
    (stopped, checkpoint)
}

/// With the profiles on, a table fills the disk: the message names it.
#[test]
fn a_full_disk_stops_the_run_naming_the_table_and_keeping_the_checkpoint() {
    let Some(disk) = Tmpfs::mount("300k") else {
        return;
    };
    let dir = disk.mount.join("run");
    let err = run_until_full(&dir, &[]);
    eprintln!("{err}");
    let table = [
        "series.csv",
        "profiles.csv",
        "wear_particles.csv",
        "events.csv",
    ]
    .iter()
    .any(|f| {
        err.contains(&format!(
            "{}: No space left on device",
            dir.join(f).display()
        ))
    });
    let checkpoint_file = err.contains(&format!(
        "cannot write the checkpoint {}",
        dir.join("checkpoint.bin").display()
    ));
    assert!(table || checkpoint_file, "{err}");
    let (_, checkpoint) = check_message(&err, &dir);
    assert!(
        !dir.join("checkpoint.bin.tmp").exists(),
        "a partial checkpoint left behind"
    );
    resumes_identically(&dir, checkpoint, &[]);
}

/// Without profiles the tables grow slowly and the next checkpoint is the write that
/// finds the disk full: the previous checkpoint stays, whole.
#[test]
fn a_checkpoint_that_does_not_fit_leaves_the_previous_one() {
    let Some(disk) = Tmpfs::mount("300k") else {
        return;
    };
    let dir = disk.mount.join("run");
    let no_profiles = ["--set", "measurements.profiles=false"];
    let err = run_until_full(&dir, &no_profiles);
    eprintln!("{err}");
    assert!(
        err.contains(&format!(
            "cannot write the checkpoint {}",
            dir.join("checkpoint.bin").display()
        )) && err.contains("the previous checkpoint is kept"),
        "{err}"
    );
    let (_, checkpoint) = check_message(&err, &dir);
    assert!(
        !dir.join("checkpoint.bin.tmp").exists(),
        "a partial checkpoint left behind"
    );
    resumes_identically(&dir, checkpoint, &no_profiles);
}

/// A folder that cannot be written at all (read-only) is refused at once, naming it.
#[test]
fn a_read_only_folder_is_refused_naming_it() {
    let Some(disk) = Tmpfs::mount("64k") else {
        return;
    };
    let ok = std::process::Command::new("mount")
        .args(["-o", "remount,ro"])
        .arg(&disk.mount)
        .status()
        .unwrap();
    assert!(ok.success(), "remount read-only");
    let dir = disk.mount.join("run");
    let out = thirdbody()
        .args(["run", "--steps", "100", "-q", "--out"])
        .arg(&dir)
        .args(TINY)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(
        err.contains(&dir.display().to_string()) && err.contains("Read-only file system"),
        "{err}"
    );
}
