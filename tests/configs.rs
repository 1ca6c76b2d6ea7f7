//! Every scene file in `configs/` parses and passes `check`; bad input gets an error
//! naming the file, the key, the value and the accepted range.

use thirdbody::config::{SceneConfig, SweepFile};
use thirdbody::scene::Derived;

fn scene_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            scene_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "toml") {
            out.push(path);
        }
    }
}

#[test]
fn every_shipped_scene_parses_and_checks() {
    let mut files = Vec::new();
    scene_files(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs"),
        &mut files,
    );
    files.sort();
    assert!(
        files.len() >= 19,
        "expected the default, 15 paper runs and 3 regimes: {files:?}"
    );
    let (sweeps, files): (Vec<_>, Vec<_>) = files.into_iter().partition(|f| {
        f.file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with("sweep"))
    });
    // Sweep files: every member is a valid scene.
    assert!(sweeps.len() >= 2, "the paper's sweeps: {sweeps:?}");
    for f in &sweeps {
        let name = f.display().to_string();
        let sweep = SweepFile::parse(&std::fs::read_to_string(f).unwrap(), &name)
            .unwrap_or_else(|e| panic!("{e}"));
        let base = sweep
            .scene
            .as_ref()
            .expect("the paper sweeps name their base scene");
        let text = std::fs::read_to_string(f.parent().unwrap().join(base)).unwrap();
        let members = sweep.members(&name).unwrap();
        assert_eq!(members.len(), 15, "{name}");
        for m in members {
            let config = SceneConfig::parse(&text, &name, &m.set).unwrap_or_else(|e| panic!("{e}"));
            Derived::of(&config).unwrap_or_else(|e| panic!("{name} member {}: {e}", m.label));
        }
    }
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let config = SceneConfig::parse(&text, &f.display().to_string(), &[])
            .unwrap_or_else(|e| panic!("{e}"));
        let d = Derived::of(&config).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        assert!(
            d.dt > 0.0 && d.steps > 0 && d.particles > 0,
            "{}",
            f.display()
        );
    }
    let paper: Vec<_> = files
        .iter()
        .filter(|f| f.to_string_lossy().contains("/paper/p0"))
        .collect();
    assert_eq!(paper.len(), 15);
}

#[test]
fn the_embedded_default_is_the_shipped_default() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/configs/default.toml"))
            .unwrap();
    assert_eq!(text, thirdbody::config::DEFAULT_SCENE);
    SceneConfig::default_scene(&[]).unwrap();
}

/// The error the embedded default scene gives with the override `set`.
fn default_scene_error(set: &str) -> String {
    SceneConfig::default_scene(&[set.into()])
        .unwrap_err()
        .to_string()
}

/// The error of the shipped junction scene, named `junction.toml`, with one override.
fn junction_scene_error(set: &str) -> String {
    SceneConfig::parse(
        thirdbody::config::JUNCTION_SCENE,
        "junction.toml",
        &[set.into()],
    )
    .unwrap_err()
    .to_string()
}

#[test]
fn errors_name_file_key_value_and_range() {
    let e = default_scene_error("material.strength=1.5");
    assert!(
        e.contains("<embedded default scene>")
            && e.contains("material.strength")
            && e.contains("1.5")
            && e.contains("(0, 1) E"),
        "{e}"
    );
    let e = default_scene_error("sliding.pressure=-0.1");
    assert!(
        e.contains("sliding.pressure") && e.contains("[0, 1) E"),
        "{e}"
    );
    let e = SceneConfig::parse("version = 1\n[sliding]\nlenght = 1.0\n", "x.toml", &[])
        .unwrap_err()
        .to_string();
    assert!(e.contains("x.toml") && e.contains("lenght"), "{e}");
    let e = SceneConfig::parse("version = 2\n[sliding]\n", "v.toml", &[])
        .unwrap_err()
        .to_string();
    assert!(e.contains("version"), "{e}");
    let e = default_scene_error("material.surface_energy=1e-5");
    assert!(e.contains("not both"), "{e}");
    let e = default_scene_error("integration.dt_factor=abc");
    assert!(e.contains("dt_factor"), "{e}");
    // The list's cutoff in the default scene: 2 r_max + δ_cut + skin = 0.0125 +
    // 0.00125 + 0.003 = 0.01675 L.
    let e = default_scene_error("sliding.thickness=0.016");
    assert!(
        e.contains("sliding.thickness") && e.contains("neighbour list's cutoff 1.6750e-2"),
        "{e}"
    );
    // The corrugation's teeth must stay below a quarter of the height (default scene:
    // H = 0.4 L = 40 d0, rigid_layer 1.5 d0: a < (10 − 1.5)/2 = 4.25 d0).
    let e = default_scene_error("sliding.layer_roughness=5");
    assert!(
        e.contains("sliding.layer_roughness") && e.contains("[0, 4.25)"),
        "{e}"
    );
    let e = default_scene_error("sliding.layer_wavelength=0");
    assert!(e.contains("sliding.layer_wavelength"), "{e}");
    SceneConfig::default_scene(&["sliding.layer_roughness=2".into()]).unwrap();
    // The junction scene's keys, in its own file's name.
    let e = junction_scene_error("junction.after_separation=-1");
    assert!(
        e.contains("junction.toml")
            && e.contains("junction.after_separation")
            && e.contains("[0, ∞) × d"),
        "{e}"
    );
    let e = junction_scene_error("junction.position=1");
    assert!(
        e.contains("junction.toml") && e.contains("junction.position") && e.contains("[0, 1)"),
        "{e}"
    );
    // Overrides reach every level.
    let c = SceneConfig::default_scene(&["material.strength=0.2".into(), "seed=9".into()]).unwrap();
    assert_eq!((c.material.strength, c.seed), (0.2, 9));
}
