//! The panel stays out of the default build: the default feature set's dependency graph
//! holds no window or GUI crate (`cargo tree`, offline: it only reads the lock file).

use std::process::Command;

/// Crates of the panel that must not be in a default build.
const PANEL_CRATES: [&str; 7] = [
    "eframe",
    "egui",
    "egui_plot",
    "egui-winit",
    "egui_glow",
    "winit",
    "glutin",
];

/// The packages of the normal and build dependency graph with `features`.
fn packages(features: &[&str]) -> Vec<String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args([
            "tree",
            "--offline",
            "-e",
            "normal,build",
            "--prefix",
            "none",
            "-f",
            "{p}",
        ])
        .args([
            "--manifest-path",
            concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"),
        ])
        .args(features)
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect()
}

#[test]
fn the_default_feature_set_has_no_gui_crate_and_the_gui_feature_has_them() {
    let default = packages(&[]);
    assert!(
        default.iter().any(|p| p == "rerun"),
        "rerun is a default feature"
    );
    for c in PANEL_CRATES {
        assert!(
            !default.iter().any(|p| p == c),
            "{c} is in the default build"
        );
    }
    let gui = packages(&["--features", "gui"]);
    for c in ["eframe", "egui", "egui_plot"] {
        assert!(gui.iter().any(|p| p == c), "{c} is not in the gui build");
    }
}
