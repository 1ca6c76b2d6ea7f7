//! Measurements written by a run, and `thirdbody analyze` recomputing them.

use std::process::Command;

fn thirdbody() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_thirdbody"));
    c.env(
        "THIRDBODY_CACHE",
        std::env::temp_dir().join("thirdbody-test-cache"),
    );
    c
}

fn json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn run_writes_measurements_and_analyze_reproduces_them() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let status = thirdbody()
        .args(["run", "--steps", "600", "-q", "--out"])
        .arg(&out)
        .args(["--set", "sliding.length=0.1", "--set", "sliding.height=0.1"])
        .args([
            "--set",
            "output.frame_steps=50",
            "--set",
            "measurements.bins=100",
        ])
        .status()
        .unwrap();
    assert!(status.success());
    let series = std::fs::read_to_string(out.join("series.csv")).unwrap();
    let header = series.lines().next().unwrap();
    for col in [
        "h_tbl",
        "h_tbl_over_h",
        "h_tbl_avg",
        "rho_tbl",
        "wear_particles",
        "largest_wear_particle",
        "regime",
    ] {
        assert!(header.split(',').any(|c| c == col), "missing {col}");
    }
    let profiles = std::fs::read_to_string(out.join("profiles.csv")).unwrap();
    // 13 frames (steps 0, 50, …, 600) × 100 bins + header.
    assert_eq!(profiles.lines().count(), 13 * 100 + 1);
    // The velocity fluctuation: a finite speed ≥ 0 in every bin with particles, none in
    // an empty one.
    let head: Vec<&str> = profiles.lines().next().unwrap().split(',').collect();
    let at = |name: &str| head.iter().position(|c| *c == name).unwrap();
    let (count, fluctuation) = (at("count"), at("v_fluctuation_over_v0"));
    let mut measured = 0;
    for line in profiles.lines().skip(1) {
        let row: Vec<&str> = line.split(',').collect();
        if row[count] == "0" {
            assert_eq!(row[fluctuation], "", "{line}");
        } else {
            let u: f64 = row[fluctuation].parse().unwrap();
            assert!(u.is_finite() && u >= 0.0, "{line}");
            measured += 1;
        }
    }
    assert!(measured > 0);
    let original = json(&out.join("summary.json"));
    let again = thirdbody().arg("analyze").arg(&out).output().unwrap();
    assert!(
        again.status.success(),
        "{}",
        String::from_utf8_lossy(&again.stderr)
    );
    let replay = json(&out.join("summary-analyze.json"));
    let a = original["h_tbl_over_h"].as_f64().unwrap();
    let b = replay["summary"]["h_tbl_over_h"].as_f64().unwrap();
    // profiles.csv keeps 7 significant digits: a crossing moves by at most ~1e-6 of a bin.
    assert!((a - b).abs() < 1e-4, "h_TBL/H {a} vs replayed {b}");
    // series.csv keeps 10 significant digits of p_T.
    let (pa, pb) = (
        original["p_t"].as_f64().unwrap(),
        replay["summary"]["p_t"].as_f64().unwrap(),
    );
    assert!((pa - pb).abs() <= 1e-8 * pa.abs(), "p_T {pa} vs {pb}");
    assert_eq!(original["frames_used"], replay["summary"]["frames_used"]);
    // Other thresholds, no re-run: a higher lower threshold can only thin the layer.
    let other = thirdbody()
        .arg("analyze")
        .arg(&out)
        .args(["--lower-threshold", "0.5", "--out"])
        .arg(dir.path().join("other.json"))
        .output()
        .unwrap();
    assert!(other.status.success());
    let c = json(&dir.path().join("other.json"))["summary"]["h_tbl_over_h"]
        .as_f64()
        .unwrap();
    assert!(c <= b + 1e-12, "thickness {c} with threshold 0.5 vs {b}");
}
