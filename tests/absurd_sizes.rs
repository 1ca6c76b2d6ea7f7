//! Absurd sizes are refused before anything is built (issue 31, point 1): every length
//! key of the scene files at 1e300, 1e30 and 1e6 L, given with `--set` to `check` and
//! to `run`, fails with a message that names the key; so do run lengths whose step
//! counts do not fit. Without the refusal these runs generate packings of up to 1e304
//! particles (or spin for minutes); with it they stop at once.

mod common;

use common::thirdbody;
use std::path::PathBuf;

fn config(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("configs")
        .join(name)
        .display()
        .to_string()
}

/// The length keys [L] of the scene files (src/config), each with the scene that
/// declares its part and how a value is written. Left out: `video.crop_x`/`crop_y`
/// (they only map the view onto the fixed `video.width` × `video.height` pixels),
/// `[box]` and `[[particle]]` (an explicit scene's particle count is its list, whatever
/// the lengths).
const KEYS: [(&str, &str, &str); 13] = [
    ("default.toml", "sliding.length", "{}"),
    ("default.toml", "sliding.height", "{}"),
    ("default.toml", "sliding.thickness", "{}"),
    ("default.toml", "particles.diameter", "{}"),
    ("default.toml", "material.critical_length", "{}"),
    ("default.toml", "run.distance", "{}"),
    ("calibration/junction.toml", "junction.length", "{}"),
    ("calibration/junction.toml", "junction.height", "{}"),
    ("calibration/junction.toml", "junction.thickness", "{}"),
    ("calibration/junction.toml", "junction.size", "{}"),
    ("calibration/tension.toml", "bulk.size", "[{}, 0.1, 0.1]"),
    ("calibration/tension.toml", "bulk.size", "[0.1, {}, 0.1]"),
    ("calibration/tension.toml", "bulk.size", "[0.1, 0.1, {}]"),
];

const MAGNITUDES: [&str; 3] = ["1e300", "1e30", "1e6"];

/// Runs `thirdbody <args>` and returns its stderr, asserting that it failed.
fn refused(args: &[String]) -> String {
    let out = thirdbody().args(args).output().expect("the binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        !out.status.success(),
        "thirdbody {} succeeded:\n{}{stderr}",
        args.join(" "),
        String::from_utf8_lossy(&out.stdout)
    );
    stderr
}

/// The refusal of `thirdbody check` on the default scene with `--set` of each of `sets`.
fn check_default_refused(sets: &[&str]) -> String {
    let mut args = vec!["check".to_string(), config("default.toml")];
    for set in sets {
        args.extend(["--set".to_string(), set.to_string()]);
    }
    refused(&args)
}

#[test]
fn every_length_key_at_an_absurd_size_is_refused_naming_it() {
    let out = tempfile::tempdir().unwrap();
    for (scene, key, form) in KEYS {
        for magnitude in MAGNITUDES {
            let set = format!("{key}={}", form.replace("{}", magnitude));
            let check = ["check", &config(scene), "--set", &set].map(String::from);
            let e = refused(&check);
            // The key is named where the refusal blames it: `key` or `key.N`.
            assert!(e.contains(&format!("`{key}")), "check --set {set}: {e}");
            let dir = out.path().join("run");
            let run = [
                "run",
                &config(scene),
                "-q",
                "--set",
                &set,
                "--out",
                &dir.display().to_string(),
            ]
            .map(String::from);
            let e = refused(&run);
            assert!(e.contains(&format!("`{key}")), "run --set {set}: {e}");
            assert!(!dir.exists(), "run --set {set} created its folder: {e}");
        }
    }
}

#[test]
fn run_lengths_whose_step_counts_do_not_fit_are_refused() {
    let scene = config("default.toml");
    for (flag, value, key) in [
        ("--distance", "1e300", "`run.distance` = 1e300"),
        ("--distance", "1e30", "`run.distance` = 1e30"),
        ("--distance", "1e6", "`run.distance` = 1e6"),
        (
            "--steps",
            "9223372036854775807",
            "`run.steps` = 9.223372036854776e18",
        ),
    ] {
        let args = ["run", &scene, "-q", flag, value].map(String::from);
        let e = refused(&args);
        assert!(e.contains(key), "run {flag} {value}: {e}");
    }
    // `run = {...}` replaces the scene's run length (default.toml gives a distance).
    for (set, key) in [
        ("run = { time = 1e300 }", "`run.time` = 1e300"),
        ("output.frame_time=1e300", "`output.frame_time` = 1e300"),
        ("output.dump_time=1e300", "`output.dump_time` = 1e300"),
    ] {
        let args = ["check", &scene, "--set", set].map(String::from);
        let e = refused(&args);
        assert!(e.contains(key), "check --set {set}: {e}");
    }
    // Beyond TOML's integers: refused as a number, not read as text.
    let args = ["check", &scene, "--set", "run.steps=18446744073709551615"].map(String::from);
    let e = refused(&args);
    assert!(
        e.contains("outside TOML's range"),
        "--set run.steps=2^64 - 1: {e}"
    );
    let args = ["run", &scene, "-q", "--steps", "18446744073709551615"].map(String::from);
    let e = refused(&args);
    assert!(e.contains("--steps"), "run --steps 2^64 - 1: {e}");
}

#[test]
fn the_cutoff_refusal_names_the_key_that_set_it() {
    let e = check_default_refused(&["material.critical_length=1e4"]);
    assert!(
        e.contains("`sliding.length`") && e.contains("set by `material.critical_length` = 10000"),
        "{e}"
    );
}

#[test]
fn a_memory_limit_below_the_estimate_is_refused_with_both() {
    let e = check_default_refused(&["limits.max_memory=1e6"]);
    assert!(
        e.contains("`limits.max_memory` = 1e6 is below an estimated") && e.contains(" MB"),
        "{e}"
    );
    // Grown past the machine's memory (1.25e8 particles, just under 2^27, need about
    // 300 GB): named by the key that grew it, with the estimate and the limit.
    let e = check_default_refused(&["sliding.height=9000"]);
    assert!(
        e.contains("`sliding.height` = 9000 gives an estimated")
            && e.contains("GB")
            && e.contains("of available memory"),
        "{e}"
    );
}

#[test]
fn a_diameter_window_that_rejects_every_draw_is_refused() {
    // One point of a 0.1 d0 spread: the rejection sampler of the packing never ends.
    let e = check_default_refused(&["particles.size_min=1", "particles.size_max=1"]);
    assert!(
        e.contains("`particles.size_max` = 1 is out of range")
            && e.contains("particles.size_std = 0"),
        "{e}"
    );
}
