//! The panel opens a real window (Xvfb, Mesa's software OpenGL), draws the frames of a
//! tiny scene to the end of its run length and closes by itself (`--exit-at-end`).
//! Needs `Xvfb` (apt `xvfb`, installed by `.ci/run`); without it the test fails, unless
//! `THIRDBODY_SKIP_VIEWER_TESTS=1` (outside CI), with which it says it is skipped.
#![cfg(all(feature = "gui", unix))]

mod common;

use std::process::{Command, Stdio};

/// Held by each test while its Xvfb runs, so that one server at a time starts and stops.
static ONE_DISPLAY_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// How long Xvfb may take to accept connections (a loaded 2-core CI machine is slow).
const XVFB_START: std::time::Duration = std::time::Duration::from_secs(60);

/// Starts Xvfb and returns it with its display name. Xvfb picks a free display itself
/// (`-displayfd`) and writes its number once it accepts connections, so a display taken
/// by another server (a socket file here, or an abstract socket of another process in
/// the same network namespace) is never chosen. `Ok(None)`: no Xvfb installed.
fn start_xvfb() -> Result<Option<(std::process::Child, String)>, String> {
    use std::io::BufRead;
    let log = tempfile::NamedTempFile::new().map_err(|e| e.to_string())?;
    let spawned = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "1440x900x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(log.reopen().map_err(|e| e.to_string())?)
        .spawn();
    let mut child = match spawned {
        Ok(child) => child,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(format!("Xvfb: {e}")),
    };
    let stdout = child.stdout.take().expect("piped stdout");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut line = String::new();
        let _ = std::io::BufReader::new(stdout).read_line(&mut line);
        let _ = tx.send(line);
    });
    match rx.recv_timeout(XVFB_START) {
        Ok(line) if line.trim().parse::<u32>().is_ok() => {
            Ok(Some((child, format!(":{}", line.trim()))))
        }
        outcome => {
            let _ = child.kill();
            let status = child.wait();
            let stderr = std::fs::read_to_string(log.path()).unwrap_or_default();
            Err(format!(
                "Xvfb did not start within {XVFB_START:?} ({outcome:?}, {status:?}): {stderr}"
            ))
        }
    }
}

/// A private X display for one test: holds the test's turn and stops its Xvfb when
/// dropped.
struct Display {
    xvfb: std::process::Child,
    name: String,
    _turn: std::sync::MutexGuard<'static, ()>,
}

impl Display {
    /// Waits for this test's turn and starts Xvfb; without Xvfb, fails, or with the
    /// opt-out ([`common::SKIP_VIEWER_TESTS`]) says the test is skipped and returns None. An Xvfb that is installed but
    /// does not start fails the test with its own messages.
    fn start() -> Option<Display> {
        let turn = ONE_DISPLAY_AT_A_TIME
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        let started = start_xvfb().unwrap_or_else(|e| panic!("{e}"));
        let Some((xvfb, name)) = started else {
            common::missing_viewer_tool(
                "Xvfb, which the panel's window test needs,",
                "apt-get install xvfb",
            );
            return None;
        };
        Some(Display {
            xvfb,
            name,
            _turn: turn,
        })
    }

    /// `thirdbody` with its window on this display, software OpenGL, no Wayland.
    fn panel(&self) -> Command {
        let mut c = common::thirdbody();
        c.env("DISPLAY", &self.name)
            .env("LIBGL_ALWAYS_SOFTWARE", "1")
            .env_remove("WAYLAND_DISPLAY");
        c
    }
}

impl Drop for Display {
    fn drop(&mut self) {
        // SIGTERM lets the server remove its socket and lock itself; SIGKILL only if it
        // has not gone within a few seconds.
        // SAFETY: kill(2) on the id of the child this Display started.
        unsafe {
            libc::kill(self.xvfb.id() as libc::pid_t, libc::SIGTERM);
        }
        let t0 = std::time::Instant::now();
        while matches!(self.xvfb.try_wait(), Ok(None)) && t0.elapsed().as_secs() < 5 {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let _ = self.xvfb.kill();
        let _ = self.xvfb.wait();
        // A killed server leaves its socket and lock behind: remove them.
        let n = self.name.trim_start_matches(':');
        let _ = std::fs::remove_file(format!("/tmp/.X11-unix/X{n}"));
        let _ = std::fs::remove_file(format!("/tmp/.X{n}-lock"));
    }
}

#[test]
fn the_panel_opens_draws_the_frames_and_closes_at_the_end() {
    let Some(display) = Display::start() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = display
        .panel()
        .args(["gui", "--steps", "300", "--exit-at-end", "--out"])
        .arg(dir.path().join("panel"))
        .args(common::TINY)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    // "panel: N redraws …; F frames drawn, R replaced before a redraw"
    let line = stderr
        .lines()
        .find(|l| l.starts_with("panel: "))
        .unwrap_or_else(|| panic!("no panel line: {stderr}"));
    let number_before = |word: &str| -> u64 {
        let head = &line[..line.find(word).unwrap_or_else(|| panic!("{word}: {line}"))];
        head.split_whitespace().last().unwrap().parse().unwrap()
    };
    assert!(number_before(" redraws") >= 1, "{line}");
    assert!(number_before(" frames drawn") >= 1, "{line}");
    // The session ran the scene to its end and wrote what `run` writes.
    let series = std::fs::read_to_string(dir.path().join("panel/series.csv")).unwrap();
    assert_eq!(series.lines().count(), 1 + 7, "frames at 0, 50, …, 300");
    assert!(stderr.contains("simulation: 300 steps"), "{stderr}");
}

/// Ctrl-C (SIGINT) on a paused panel: it saves a checkpoint, closes, and exits cleanly
/// with its outputs written and its status "interrupted" (a paused panel is otherwise
/// redrawn only on input).
#[test]
fn sigint_closes_a_paused_panel_with_a_checkpoint() {
    let Some(display) = Display::start() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let run_dir = dir.path().join("panel");
    let child = display
        .panel()
        .args(["gui", "--paused", "--out"])
        .arg(&run_dir)
        .args(common::TINY)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the first frame (the scene is built and its folder written).
    let t0 = std::time::Instant::now();
    while !run_dir.join("series.csv").exists() {
        assert!(t0.elapsed().as_secs() < 180, "the panel wrote no frame");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(500));
    // SAFETY: kill(2) on the id of the child started above.
    unsafe {
        libc::kill(child.id() as libc::pid_t, libc::SIGINT);
    }
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("panel: "), "{stderr}");
    for f in ["checkpoint.bin", "status.json", "series.csv"] {
        assert!(run_dir.join(f).exists(), "{f} missing: {stderr}");
    }
    // The status names the end as `run`'s does.
    let status: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("status.json")).unwrap())
            .unwrap();
    assert_eq!(status["status"], "interrupted", "{status}");
}
