//! The `thirdbody` command: run, check, bench, outputs and the blow-up error.

mod common;

use common::{assert_success, thirdbody, TINY};

#[test]
fn run_writes_config_metadata_and_series_as_it_goes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let status = thirdbody()
        .args(["run", "--steps", "200", "-q", "--out"])
        .arg(&out)
        .args(TINY)
        .status()
        .unwrap();
    assert!(status.success());
    let series = std::fs::read_to_string(out.join("series.csv")).unwrap();
    let mut lines = series.lines();
    let header = lines.next().unwrap();
    for col in [
        "step",
        "time",
        "distance",
        "height",
        "p_t_top",
        "p_t_bottom",
        "p_n",
        "kinetic_energy",
    ] {
        assert!(
            header.split(',').any(|c| c == col),
            "missing column {col}: {header}"
        );
    }
    // Frames at steps 0, 50, ..., 200.
    assert_eq!(lines.count(), 5);
    let config = std::fs::read_to_string(out.join("config.toml")).unwrap();
    assert!(config.contains("length = 0.1"), "{config}");
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(meta["seed"], 1);
    assert!(meta["command_line"]
        .as_str()
        .unwrap()
        .contains("--steps 200"));
    let status: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("status.json")).unwrap()).unwrap();
    assert_eq!(status["status"], "completed");
}

#[test]
fn a_blow_up_stops_with_a_clear_error_and_keeps_the_rows() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("blow");
    let result = thirdbody()
        .args(["run", "--steps", "3000", "-q", "--out"])
        .arg(&out)
        .args(TINY)
        .args(["--set", "integration.dt_factor=1.9"])
        .output()
        .unwrap();
    assert!(!result.status.success());
    let err = String::from_utf8_lossy(&result.stderr);
    assert!(
        err.contains("blew up at step") && err.contains("dt_factor"),
        "{err}"
    );
    let series = std::fs::read_to_string(out.join("series.csv")).unwrap();
    assert!(
        series.lines().count() >= 2,
        "the rows before the blow-up are kept"
    );
    assert!(
        !series.contains("NaN") && !series.contains("nan"),
        "no NaN written"
    );
    let status = std::fs::read_to_string(out.join("status.json")).unwrap();
    assert!(status.contains("blew-up"));
}

#[test]
fn check_prints_the_derived_quantities() {
    let paper = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/configs/paper/p0.01-dstar0.05-sigma0.1.toml"
    );
    let out = thirdbody().args(["check", paper]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for key in [
        "d*",
        "d_m",
        "δ_e",
        "δ_f",
        "pairs over d_m",
        "dt",
        "particles",
        "memory (estimated)",
        "steps",
        "estimated wall time",
    ] {
        assert!(text.contains(key), "missing {key}: {text}");
    }
    // d* = 0.05 L: d_m = 0.625 d0 < every pair, all pairs are large.
    assert!(text.contains("100.00%"), "{text}");
    assert!(!text.contains("teeth"), "flat layers by default: {text}");
    // Corrugated layers: L = 100 d0 holds 14 wavelengths of about 7 d0.
    let rough = thirdbody()
        .args(["check", paper, "--set", "sliding.layer_roughness=2"])
        .args(["--set", "sliding.layer_wavelength=7"])
        .output()
        .unwrap();
    assert!(rough.status.success());
    let text = String::from_utf8_lossy(&rough.stdout);
    assert!(
        text.contains("teeth to 5.5 d0, 14 per box length (λ = 7.143 d0)"),
        "{text}"
    );
    let bad = thirdbody()
        .args(["check", paper, "--set", "material.restitution=2"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("material.restitution"));
}

#[test]
fn bench_ends_with_the_throughput_line() {
    let out = thirdbody()
        .args(["bench", "--steps", "20", "--threads", "1"])
        .args(TINY)
        .output()
        .unwrap();
    assert_success(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    let last = text.lines().last().unwrap();
    let value: f64 = last
        .strip_prefix("particle-steps/s: ")
        .unwrap()
        .parse()
        .unwrap();
    assert!(value > 0.0);
}

#[test]
fn bench_scaling_compares_one_thread_with_the_pool_in_one_process() {
    let out = thirdbody()
        .args([
            "bench",
            "--steps",
            "40",
            "--threads",
            "2",
            "--scaling",
            "10",
        ])
        .args(TINY)
        .output()
        .unwrap();
    assert_success(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("20 steps on each side in blocks of 10, alternating 1 and 2 threads"),
        "{text}"
    );
    for stage in ["neighbours", "forces", "integration", "step (wall)"] {
        let row = text.lines().find(|l| l.starts_with(stage)).unwrap();
        let times: Vec<f64> = row[22..]
            .split_whitespace()
            .take(2)
            .map(|t| t.parse().unwrap())
            .collect();
        assert!(times.iter().all(|t| *t >= 0.0), "{row}");
    }
    let last = text.lines().last().unwrap();
    let speed_up: f64 = last.strip_prefix("speed-up: ").unwrap().parse().unwrap();
    assert!(speed_up > 0.0, "{last}");
    // The host's ceiling: two independent one-thread copies at once, against one.
    let ceiling_line = text
        .lines()
        .find(|l| l.starts_with("host ceiling: 2 independent one-thread copies at once, "))
        .unwrap_or_else(|| panic!("{text}"));
    let ceiling: f64 = ceiling_line
        .rsplit(": ")
        .next()
        .and_then(|t| t.strip_suffix("× one thread"))
        .unwrap()
        .parse()
        .unwrap();
    assert!(ceiling > 0.0, "{ceiling_line}");
    assert!(
        text.lines()
            .any(|l| l.starts_with("speed-up over the ceiling: ")),
        "{text}"
    );
    // A block must be at least one step.
    let refused = thirdbody()
        .args(["bench", "--steps", "40", "--scaling", "0"])
        .args(TINY)
        .output()
        .unwrap();
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--scaling"));
}

#[test]
fn bench_times_a_runs_checkpoint() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let status = thirdbody()
        .args(["run", "--steps", "100", "-q", "--headless", "--out"])
        .arg(&out)
        .args(TINY)
        .status()
        .unwrap();
    assert!(status.success());
    let bench = thirdbody()
        .args(["bench", "--steps", "20", "--threads", "1", "--from"])
        .arg(&out)
        .output()
        .unwrap();
    assert_success(&bench);
    let text = String::from_utf8_lossy(&bench.stdout);
    assert!(text.contains("at step 100"), "{text}");
    assert!(text
        .lines()
        .last()
        .unwrap()
        .starts_with("particle-steps/s: "));
    // The checkpoint is timed as it was configured.
    let refused = thirdbody()
        .args(["bench", "--set", "material.strength=0.2", "--from"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--from"));
}
