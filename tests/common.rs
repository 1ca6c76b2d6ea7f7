//! Helpers shared by the integration tests.
#![allow(dead_code)]

use glam::DVec3;
use std::path::{Path, PathBuf};
use thirdbody::config::SceneConfig;
use thirdbody::scene::{build_scene, GeneratePackings, Scene};
use thirdbody::sim::Domain;

/// Parses a scene from TOML text (panics with the error on failure).
pub fn scene_config(text: &str) -> SceneConfig {
    SceneConfig::parse(text, "<test>", &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// Every position and velocity component of `sim`, as bits (for bit-for-bit
/// comparisons of two simulations).
pub fn state_bits(sim: &thirdbody::sim::Simulation) -> Vec<u64> {
    sim.particles
        .position
        .iter()
        .chain(&sim.particles.velocity)
        .flat_map(|v| v.to_array())
        .map(f64::to_bits)
        .collect()
}

/// Builds a scene, generating its packings (no cache).
pub fn build(config: &SceneConfig) -> Scene {
    build_scene(config, &mut GeneratePackings, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// Runs `f` in a rayon pool of `threads` threads.
pub fn with_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool")
        .install(f)
}

/// A small sliding system: L = H = 0.15, d0 = 0.01, B = 3 d0 (about 800 particles).
pub const SMALL_SLIDING: &str = r#"
version = 1
name = "small-sliding"
seed = 3
[material]
strength = 0.1
critical_length = 0.1
[sliding]
length = 0.15
height = 0.15
thickness = 0.03
pressure = 0.01
velocity = 0.1
[run]
steps = 2000
"#;

/// The `thirdbody` binary, with its packing cache in a temporary folder.
pub fn thirdbody() -> std::process::Command {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_thirdbody"));
    c.env(
        "THIRDBODY_CACHE",
        std::env::temp_dir().join("thirdbody-test-cache"),
    );
    c
}

/// `--set` arguments of a tiny sliding scene (L = H = 0.1, about 370 particles), one
/// frame every 50 steps, under the normal-only law (the default scene declares the full
/// 2022 law; a test of the full law adds its own `material.poisson_ratio` after these).
pub const TINY: [&str; 8] = [
    "--set",
    "sliding.length=0.1",
    "--set",
    "sliding.height=0.1",
    "--set",
    "output.frame_steps=50",
    "--set",
    "material.poisson_ratio=0.25",
];

/// Asserts that a finished command succeeded, showing its stderr when it did not.
pub fn assert_success(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// What ffprobe reports of the first video stream.
#[derive(Debug)]
pub struct Probe {
    pub codec: String,
    pub pix_fmt: String,
    pub width: u64,
    pub height: u64,
    pub frames: u64,
    pub duration: f64,
}

pub fn ffprobe(path: &std::path::Path) -> Probe {
    let out = std::process::Command::new("ffprobe")
        .args(["-v", "error", "-select_streams", "v:0", "-count_frames"])
        .args([
            "-show_entries",
            "stream=codec_name,pix_fmt,width,height,nb_read_frames",
        ])
        .args(["-show_entries", "format=duration", "-of", "json"])
        .arg(path)
        .output()
        .expect("ffprobe on PATH (.ci/run installs ffmpeg: apt-get install ffmpeg)");
    assert!(
        out.status.success(),
        "ffprobe: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let s = &v["streams"][0];
    let num = |x: &serde_json::Value| -> f64 {
        x.as_f64()
            .or_else(|| x.as_str().and_then(|t| t.parse().ok()))
            .unwrap_or_else(|| panic!("not a number: {x}"))
    };
    Probe {
        codec: s["codec_name"].as_str().unwrap_or_default().into(),
        pix_fmt: s["pix_fmt"].as_str().unwrap_or_default().into(),
        width: num(&s["width"]) as u64,
        height: num(&s["height"]) as u64,
        frames: num(&s["nb_read_frames"]) as u64,
        duration: num(&v["format"]["duration"]),
    }
}

/// The periodic images of a pair in `domain`: each image code of
/// [`Domain::image_shifts`] whose shift [L] is zero along every non-periodic axis, with
/// that shift.
pub fn periodic_images(domain: &Domain) -> Vec<(usize, DVec3)> {
    domain
        .image_shifts()
        .into_iter()
        .enumerate()
        .filter(|(_, shift)| (0..3).all(|a| domain.periodic[a] || shift[a] == 0.0))
        .collect()
}

/// The variable that lets the viewer tests (the panel's window under Xvfb, the `rerun`
/// CLI's checks) skip when their tools are missing: `THIRDBODY_SKIP_VIEWER_TESTS=1`.
pub const SKIP_VIEWER_TESTS: &str = "THIRDBODY_SKIP_VIEWER_TESTS";

/// A viewer test's tool is missing: fails with how to install it, unless
/// [`SKIP_VIEWER_TESTS`] is 1 outside CI, in which case it prints that the test is
/// skipped and returns.
pub fn missing_viewer_tool(what: &str, install: &str) {
    use std::io::Write;
    let opted_out = std::env::var(SKIP_VIEWER_TESTS).is_ok_and(|v| v == "1");
    let ci = std::env::var_os("CI").is_some();
    assert!(
        opted_out && !ci,
        "{what} is missing: {install} (or set {SKIP_VIEWER_TESTS}=1 to skip this test{})",
        if ci { "; not honoured in CI" } else { "" }
    );
    // Straight to stderr, past the test harness's capture: the skip shows in a plain
    // `cargo test` too.
    let _ = writeln!(
        std::io::stderr(),
        "skipped ({SKIP_VIEWER_TESTS}=1): {what} is missing ({install})"
    );
}

/// The Rerun CLI: `$RERUN_CLI` (what `.ci/run` sets), else `rerun` on PATH. When neither
/// is there, fails with how to install it ([`missing_viewer_tool`]), or returns None
/// under the explicit opt-out.
pub fn rerun_cli() -> Option<PathBuf> {
    let found = std::env::var_os("RERUN_CLI")
        .map(PathBuf::from)
        .filter(|p| p.is_file())
        .or_else(|| {
            std::env::split_paths(&std::env::var_os("PATH")?)
                .map(|d| d.join("rerun"))
                .find(|p| p.is_file())
        });
    if found.is_none() {
        missing_viewer_tool(
            "the rerun CLI",
            "pip install rerun-sdk==0.36.3, then put `rerun` on PATH or set RERUN_CLI",
        );
    }
    found
}

/// Asserts that `rerun rrd verify` accepts the recording `rrd` (where the CLI is
/// missing: fails, or skips under the opt-out, as [`rerun_cli`]).
pub fn assert_rrd_verifies(rrd: &Path) {
    if let Some(cli) = rerun_cli() {
        let verify = std::process::Command::new(cli)
            .args(["rrd", "verify"])
            .arg(rrd)
            .output()
            .unwrap();
        assert!(
            verify.status.success(),
            "rerun rrd verify {}: {}{}",
            rrd.display(),
            String::from_utf8_lossy(&verify.stdout),
            String::from_utf8_lossy(&verify.stderr)
        );
    }
}

/// The binary's subcommands, in the order of `thirdbody --help`.
pub const SUBCOMMANDS: [&str; 11] = [
    "run",
    "check",
    "bench",
    "analyze",
    "calibrate",
    "sweep",
    "report",
    "export",
    "tradeoff",
    "video",
    "gui",
];

/// Asserts that each of `files` has the same bytes in the run folders `a` and `b`.
pub fn assert_same_files(a: &Path, b: &Path, files: &[&str]) {
    for f in files {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(
            x == y,
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

/// The view sinks of a library run without a viewer: none (a `runner::ViewFactory`).
pub fn no_views(
    _: &SceneConfig,
    _: &thirdbody::output::RunDir,
    _: (DVec3, DVec3),
    _: &dyn Fn(String),
) -> anyhow::Result<Vec<thirdbody::output::FrameSink>> {
    Ok(Vec::new())
}

/// Two tiny members (p_N = 0.01 and 0.02 E) of the embedded scene, 150 steps each,
/// with a checkpoint every 100 steps: `tiny-sweep.toml` in `dir`.
pub fn write_tiny_sweep(dir: &Path) -> PathBuf {
    let file = dir.join("tiny-sweep.toml");
    std::fs::write(
        &file,
        r#"
version = 1
name = "tiny"
set = ["sliding.length=0.1", "sliding.height=0.1", "output.frame_steps=25", "run={ steps = 150 }"]
checkpoint_every = "100"

[[axis]]
name = "p"
key = "sliding.pressure"
values = [0.01, 0.02]
"#,
    )
    .unwrap();
    file
}
