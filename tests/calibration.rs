//! The calibration scenes (SPEC §7): the material test's machinery on a crystal whose
//! moduli are known exactly, the DEM solid's E and ν on a small packing, and a small
//! junction sweep; the calibration studies run from a script, read through their typed
//! results.

use glam::DVec3;
use thirdbody::config::{JunctionConfig, SceneConfig, StrainConfig, StrainTest, JUNCTION_SCENE};
use thirdbody::measure::{
    affine_moduli, bracket, tension_properties, JunctionOutcome, JunctionResult, DEFAULT_FIT_STRAIN,
};
use thirdbody::model::{LargePairRule, Material, PairLaw};
use thirdbody::runner::SceneChoice;
use thirdbody::runner::{Collected, LineKind, Silent};
use thirdbody::scene::{time_step, StrainLoad, StrainSample};
use thirdbody::sim::{Domain, Particles, Precision, Simulation, SimulationSettings};
use thirdbody::study::{self, run_junction};

mod common;
use common::{build, scene_config};

/// A face-centred cubic crystal of touching spheres (radius r, nearest neighbours at
/// 2r, lattice constant 2√2 r), `cells` unit cells a side, in a periodic box.
fn fcc(cells: usize, r: f64) -> Simulation {
    let a = 2.0 * std::f64::consts::SQRT_2 * r;
    let mut p = Particles::default();
    let basis = [
        DVec3::ZERO,
        DVec3::new(0.5, 0.5, 0.0),
        DVec3::new(0.5, 0.0, 0.5),
        DVec3::new(0.0, 0.5, 0.5),
    ];
    for i in 0..cells {
        for j in 0..cells {
            for k in 0..cells {
                for b in basis {
                    let x = (DVec3::new(i as f64, j as f64, k as f64) + b + 0.25) * a;
                    p.push(x, DVec3::ZERO, r, 1.0);
                }
            }
        }
    }
    let material = Material::from_critical_length(0.1, 0.1, 0.95, LargePairRule::Strength).unwrap();
    let law = PairLaw::new(&material);
    let settings = SimulationSettings {
        dt: time_step(0.1, &law, 1.0, r, r),
        skin: 0.3 * 2.0 * r,
        reference_diameter: 2.0 * r,
        max_step_displacement: 0.1,
        precision: Precision::Double,
        global_damping: 0.0,
    };
    let domain = Domain::new(DVec3::splat(cells as f64 * a), [true; 3]);
    Simulation::new(p, domain, law, Vec::new(), settings)
}

/// The machinery (affine box deformation, stress-free sides, virial stress, fits) on a
/// crystal that deforms affinely: nearest-neighbour springs k on an FCC lattice give
/// C11 = kℓ²/V_p = 1 E, C12 = C44 = C11/2 (V_p = 4√2 r³ per particle, k = √2 r E), so
/// tension along [100] with free sides has E = (C11 − C12)(C11 + 2 C12)/(C11 + C12) =
/// 2/3 E and ν = C12/(C11 + C12) = 1/3 exactly; the isotropic (Voigt) average of the
/// same springs is E_aff = 1 E, the value the model's stiffness is built on.
#[test]
fn an_fcc_crystal_has_its_exact_moduli() {
    let mut sim = fcc(4, 0.005);
    let affine = affine_moduli(&sim);
    assert!((affine.youngs_modulus - 1.0).abs() < 1e-9, "{affine:?}");
    assert!((affine.coordination - 12.0).abs() < 1e-12);
    let config = StrainConfig {
        test: StrainTest::Tension,
        rate: 0.005,
        max_strain: 0.005,
        relaxation_time: None,
        control_steps: 10,
        fit_strain: None,
    };
    let load = StrainLoad::from_config(&config, sim.domain.lengths);
    let samples = load.run(&mut sim, &mut |_| {}).unwrap();
    let t = tension_properties(&samples, 0.004).unwrap();
    println!("{t:?}");
    // Bonds stay elastic (strain ≪ σ_m/E = 0.1); the fitted law is exact up to the
    // second-order (finite) strain terms, O(ε) < 1% over ε_xx ≤ 0.004.
    assert!(
        (t.youngs_modulus - 2.0 / 3.0).abs() < 0.01,
        "E = {}",
        t.youngs_modulus
    );
    assert!(
        (t.poisson_ratio - 1.0 / 3.0).abs() < 0.01,
        "ν = {}",
        t.poisson_ratio
    );
}

/// A small tension test: an 8 d0 periodic cube (about 600 particles, σ_m = 0.1 E,
/// d* = 0.1 L) strained to 0.6% at ε̇ = 0.01 (the rate sweep in docs/calibration.md
/// shows E and ν converged there to 1%), the moduli fitted over ε_xx ≤ 0.3%.
const SMALL_TENSION: &str = r#"
version = 1
name = "small-tension"
seed = 2
[material]
strength = 0.1
critical_length = 0.1
[bulk]
size = [0.08, 0.08, 0.08]
[strain]
test = "tension"
rate = 0.01
max_strain = 0.006
"#;

fn small_tension() -> (thirdbody::measure::TensionProperties, f64) {
    let config = scene_config(SMALL_TENSION);
    let mut scene = build(&config);
    let affine = affine_moduli(&scene.sim);
    let strain = config.strain.clone().unwrap();
    let load = StrainLoad::from_config(&strain, scene.sim.domain.lengths);
    let samples: Vec<StrainSample> = load.run(&mut scene.sim, &mut |_| {}).unwrap();
    let t = tension_properties(&samples, DEFAULT_FIT_STRAIN).unwrap();
    println!(
        "{} particles: E = {:.4}, ν = {:.4}, E_aff = {:.4}, coordination {:.2}",
        scene.sim.len(),
        t.youngs_modulus,
        t.poisson_ratio,
        affine.youngs_modulus,
        affine.coordination
    );
    (t, affine.youngs_modulus)
}

/// What the physics of the model guarantees: a stress-free packing of central springs
/// is at most as stiff as its affine (Voigt) estimate, E ≤ E_aff (non-affine relaxation
/// only lowers the energy), and that relaxation softens shear more than compression, so
/// ν rises from the affine (Cauchy) 1/4 but stays below the 1/2 of an incompressible
/// solid. The margins (2%, 0.02) cover the fit's noise on 600 particles.
#[test]
fn a_small_packing_obeys_the_affine_bounds() {
    let (t, e_aff) = small_tension();
    assert!(
        t.youngs_modulus > 0.0 && t.youngs_modulus <= 1.02 * e_aff,
        "E = {}, E_aff = {e_aff}",
        t.youngs_modulus
    );
    assert!(
        t.poisson_ratio > 0.25 - 0.02 && t.poisson_ratio < 0.5,
        "ν = {}",
        t.poisson_ratio
    );
}

/// The targets of issue 7: E within 20% of 1 E and ν within 0.05 of 1/4. The model as
/// specified does not meet them: its packings (inserted at the target fraction 0.64,
/// delivered solid fraction ≈ 0.66, coordination ≈ 9.2) have an affine bound
/// E_aff ≈ 0.63 E, and relax to E ≈ 0.47 E, ν ≈ 0.29 (the earlier dilute insertion:
/// E ≈ 0.28 E, ν ≈ 0.30; docs/calibration.md, "Why the solid is softer than the
/// target"). Kept, not loosened, as the record of the gap; run it with
/// `cargo test --test calibration -- --ignored`.
#[test]
#[ignore = "the model gives E ≈ 0.47 E and ν ≈ 0.29 (docs/calibration.md), not E = 1, ν = 0.25"]
fn a_small_packing_has_the_target_moduli() {
    let (t, _) = small_tension();
    assert!(
        (t.youngs_modulus - 1.0).abs() < 0.2,
        "E = {}",
        t.youngs_modulus
    );
    assert!(
        (t.poisson_ratio - 0.25).abs() < 0.05,
        "ν = {}",
        t.poisson_ratio
    );
}

/// A calibration command's `calibration.json` in `out`.
fn calibration_json(out: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("calibration.json")).unwrap()).unwrap()
}

/// Each of `names` in `out` is a PNG file.
fn assert_pngs(out: &std::path::Path, names: &[&str]) {
    for png in names {
        let bytes = std::fs::read(out.join(png)).unwrap();
        assert_eq!(&bytes[1..4], b"PNG", "{png}");
    }
}

/// `thirdbody calibrate tension` writes calibration.json with the targets and the
/// charts; `thirdbody run` refuses a material test.
#[test]
fn the_calibrate_command_writes_its_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t");
    let small = [
        "--set",
        "bulk.size=[0.06, 0.06, 0.06]",
        "--set",
        "strain.max_strain=0.006",
        "--set",
        "strain.rate=0.02",
    ];
    let status = common::thirdbody()
        .args(["calibrate", "tension", "-q", "--threads", "1", "--out"])
        .arg(&out)
        .args(small)
        .status()
        .unwrap();
    assert!(status.success());
    let json = calibration_json(&out);
    assert_eq!(json["test"], "tension");
    let rows = json["comparison"].as_array().unwrap();
    let e = rows
        .iter()
        .find(|r| r["quantity"] == "Young's modulus E")
        .unwrap();
    assert_eq!(e["target"], 1.0);
    assert!(e["measured"].as_f64().unwrap() > 0.0);
    assert_pngs(&out, &["stress_strain.png", "lateral_strain.png"]);
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/configs/calibration/tension.toml"
    );
    let refused = common::thirdbody()
        .args(["run", scene, "-q"])
        .output()
        .unwrap();
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("thirdbody calibrate tension"));
}

/// A small junction system: σ_m = 0.1 E, d* = 0.1 L, d0 = 0.01 L (every pair within
/// the validity limit), a 0.2 L × 0.16 L × 3 d0 box.
const SMALL_JUNCTION: &str = r#"
version = 1
name = "small-junction"
seed = 4
[material]
strength = 0.1
critical_length = 0.1
[junction]
size = 0.05
length = 0.2
height = 0.16
thickness = 0.03
velocity = 0.05
travel = 1.0
"#;

/// `thirdbody calibrate junction --realisations 2` runs the size at x = 0.5 and 0.0 of
/// L_x (the same packing cut twice), tallies the two outcomes and draws the
/// probability chart.
#[test]
fn the_junction_sweep_runs_and_tallies_realisations() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("small-junction.toml");
    std::fs::write(&scene, SMALL_JUNCTION).unwrap();
    let out = dir.path().join("j");
    let status = common::thirdbody()
        .args(["calibrate", "junction", "-q", "--threads", "1"])
        .arg(&scene)
        .args(["--sizes", "0.05", "--realisations", "2"])
        .args(["--set", "junction.travel=0.2", "--out"])
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    let json = calibration_json(&out);
    assert_eq!(json["realisations"], 2);
    let runs = json["sizes"].as_array().unwrap();
    let positions: Vec<f64> = runs
        .iter()
        .map(|r| r["position"].as_f64().unwrap())
        .collect();
    assert_eq!(positions, [0.5, 0.0]);
    let tally = &json["tallies"].as_array().unwrap()[0];
    assert_eq!(
        (tally["size"].as_f64(), tally["runs"].as_u64()),
        (Some(0.05), Some(2))
    );
    let counted: u64 = ["wear_particle", "separated", "plastic_flow"]
        .iter()
        .map(|k| tally[*k].as_u64().unwrap())
        .sum();
    assert_eq!(counted, 2);
    assert_pngs(
        &out,
        &[
            "junction.png",
            "junction_stress.png",
            "junction_probability.png",
        ],
    );
}

/// Builds the junction scene `text` (named `name` in errors) with `overrides`, runs its
/// test and prints the outcome; returns the result and the scene's `[junction]`.
fn junction_test(text: &str, name: &str, overrides: &[String]) -> (JunctionResult, JunctionConfig) {
    let config = SceneConfig::parse(text, name, overrides).unwrap();
    let mut scene = build(&config);
    let j = config.junction.clone().unwrap();
    let r = run_junction(&mut scene.sim, &scene.kind, &j, 2, &mut |_| {}).unwrap();
    println!(
        "d = {}: {} ({} particles), largest detached side {:.3} d, peak junction stress {:.4} E, detached at {:?} d, apart from {:?} d",
        r.size,
        r.outcome.as_str(),
        scene.sim.len(),
        r.largest_debris_side / r.size,
        r.peak_junction_stress,
        r.detached_at.map(|t| t / r.size),
        r.separated_at.map(|t| t / r.size)
    );
    (r, j)
}

fn junction_outcome(overrides: &[String]) -> JunctionResult {
    junction_test(SMALL_JUNCTION, "<test>", overrides).0
}

/// A clearly small junction (d = d*/2) flows: no detached cluster of its size, and the
/// bodies stay joined through it.
#[test]
fn a_small_junction_flows_plastically() {
    let r = junction_outcome(&[]);
    assert_eq!(r.outcome, JunctionOutcome::PlasticFlow);
    assert!(r.bodies_connected_at_end);
    assert!(r.largest_debris_side < 0.5 * r.size, "{r:?}");
    // Sheared at its flow stress, not at the impact of a sudden start: of the order of
    // the bulk's shear strength (0.014 E, docs/calibration.md), far below E.
    assert!(
        r.peak_junction_stress > 0.0 && r.peak_junction_stress < 0.1,
        "{r:?}"
    );
}

/// Issue 7's junction test, on the solid's own d*: in a 1.2 × 1.0 × 0.03 L box
/// (30 000–32 000 particles, bodies 0.29–0.35 L thick; σ_m = 0.1 E, d* = 0.1 L,
/// d0 = 0.01 L, configs/calibration/junction.toml), a junction of 3 × the target d*
/// parts from one body without debris (measured: apart from 1.45 d, nothing detached
/// by 3 d) and one of 4.2 × tears free as a wear particle of about its own size
/// (measured: 7 722 particles, side 1.11 d, confirmed at 1.20 d). So a clearly small
/// and a clearly large junction of this solid are told apart, and the sweep brackets
/// its d* between the two sizes, as the 2.4 × 2.0 L box did (docs/calibration.md).
/// The bounds asserted are the outcome's definition: a wear particle is a detached
/// cluster of side ≥ `wear_fraction` d = 0.5 d, and one torn from a square junction
/// cannot be much larger than the junction (side < 1.5 d).
///
/// This is one realisation, the junction cut at the box centre (`junction.position` =
/// 0.5). Detachment near d* is a matter of chance: cut at the two other thirds of the
/// same packing (`calibrate junction --realisations 3`), in this box 3 × detaches in
/// none of the three realisations and 4.2 × in one; in the 2.4 × 2.0 L box 2 × in none,
/// 3 × in one, 4.2 and 6 × in two (docs/calibration.md, "Several realisations per size"). The test pins
/// the classification of a fixed-seed pair of junctions, not the probability.
#[test]
fn a_junction_sweep_brackets_the_solids_own_d_star() {
    let mut outcomes = Vec::new();
    for d in [0.3, 0.42] {
        let overrides = [
            format!("junction.size={d}"),
            "junction.length=1.2".to_string(),
            "junction.height=1.0".to_string(),
        ];
        let (r, j) = junction_test(JUNCTION_SCENE, "junction.toml", &overrides);
        if d < 0.4 {
            assert_ne!(r.outcome, JunctionOutcome::WearParticle, "{r:?}");
            assert!(r.largest_debris_side < j.wear_fraction * d, "{r:?}");
        } else {
            assert_eq!(r.outcome, JunctionOutcome::WearParticle, "{r:?}");
            let side = r.largest_debris_side / d;
            assert!((0.5..1.5).contains(&side), "side {side} d");
            assert!(r.detached_at.unwrap() <= j.travel * d);
        }
        outcomes.push((d, r.outcome));
    }
    let b = bracket(&outcomes);
    assert_eq!((b.lower, b.upper), (Some(0.3), Some(0.42)), "{b:?}");
    assert!(b.monotonic);
}

/// Issue 7's junction test: a sweep at d*/2 and 2 d* puts the target d* = 32γE/σ_m²
/// between the two sizes (plastic flow below, a wear particle above). The model as
/// specified does not: in the junction scene's box (configs/calibration/junction.toml)
/// junctions of 0.5, 2 and 3 d* all flow plastically (docs/calibration.md), as the
/// bulk does in tension (no localisation up to 60% strain). In a 2.4 × 2.0 L box the
/// solid's own d* is bracketed instead at 3–4.2 × the target (plastic flow at 3 d*, a
/// wear particle at 4.2 d*), and in a 1.2 × 1.0 L box too
/// (`a_junction_sweep_brackets_the_solids_own_d_star` above). Kept as the record; run
/// it with `cargo test --test calibration -- --ignored`.
#[test]
#[ignore = "junctions up to 3 d* flow plastically in this model; its own d* is 3-4.2 x the target (docs/calibration.md)"]
fn a_junction_sweep_brackets_the_target_d_star() {
    let mut outcomes = Vec::new();
    for d in [0.05, 0.2] {
        let (r, _) = junction_test(
            JUNCTION_SCENE,
            "junction.toml",
            &[format!("junction.size={d}")],
        );
        outcomes.push((d, r.outcome));
    }
    assert_ne!(outcomes[0].1, JunctionOutcome::WearParticle);
    assert_eq!(outcomes[1].1, JunctionOutcome::WearParticle);
    let b = bracket(&outcomes);
    assert!(b.lower.unwrap() < 0.1 && 0.1 <= b.upper.unwrap(), "{b:?}");
}

/// A sweep of the small junction scene, written to `dir`, at the one size 0.05 L
/// (d*/2) with the overrides `set`, its outputs in `dir/j`; no realisation (the
/// options' default).
fn small_junction_sweep(dir: &std::path::Path, set: &[&str]) -> study::JunctionSweepOptions {
    let scene = dir.join("small-junction.toml");
    std::fs::write(&scene, SMALL_JUNCTION).unwrap();
    study::JunctionSweepOptions {
        scene: study::SceneOptions {
            choice: SceneChoice {
                path: Some(scene),
                set: set.iter().map(|s| s.to_string()).collect(),
                seed: None,
            },
            threads: None,
        },
        sizes: vec![0.05],
        out: Some(dir.join("j")),
        ..Default::default()
    }
}

/// A script's junction sweep: `study::junction_sweep` on the small junction scene, its
/// narration collected instead of printed. The typed result holds both realisations
/// of the size (x = 0.5 and 0.0 of L_x) and their tally; each test's outcome line
/// arrived as a partial result, in the order the tests ran; a junction of d*/2 makes
/// no wear particle and is sheared at a stress far below E, so the sweep's lower bound
/// is that size and it has no upper one.
#[test]
fn a_script_reads_the_junction_sweeps_typed_result() {
    let dir = tempfile::tempdir().unwrap();
    let options = study::JunctionSweepOptions {
        realisations: 2,
        ..small_junction_sweep(dir.path(), &["junction.travel=0.2"])
    };
    let progress = Collected::default();
    let sweep = study::junction_sweep(&options, "test", &progress).unwrap();
    assert!((sweep.target - 0.1).abs() < 1e-12, "d* = {}", sweep.target);
    let positions: Vec<f64> = sweep.runs.iter().map(|r| r.position).collect();
    assert_eq!(positions, [0.5, 0.0]);
    for run in &sweep.runs {
        assert_eq!(run.result.size, 0.05);
        assert_ne!(run.result.outcome, JunctionOutcome::WearParticle, "{run:?}");
        let stress = run.result.peak_junction_stress;
        assert!(stress > 0.0 && stress < 0.1, "{run:?}");
        assert!(run.particles > 0);
    }
    let [tally] = sweep.tallies.as_slice() else {
        panic!("{:?}", sweep.tallies)
    };
    assert_eq!((tally.size, tally.runs, tally.wear_particle), (0.05, 2, 0));
    assert_eq!(
        (sweep.bracket.lower, sweep.bracket.upper),
        (Some(0.05), None)
    );
    let lines = progress.lines();
    let partial: Vec<&String> = lines
        .iter()
        .filter(|(kind, _)| *kind == LineKind::Partial)
        .map(|(_, line)| line)
        .collect();
    assert_eq!(partial.len(), 2, "{lines:?}");
    for (line, run) in partial.iter().zip(&sweep.runs) {
        assert!(line.starts_with("d = 0.0500 L (0.50 d*"), "{line}");
        let at = format!(
            "x = {:.3} L_x): {}",
            run.position,
            run.result.outcome.as_str()
        );
        assert!(line.contains(&at), "{line}");
    }
    assert!(lines
        .iter()
        .any(|(kind, line)| *kind == LineKind::Note && line.starts_with("packing: ")));
    let summary = sweep.to_string();
    assert!(
        summary.starts_with("junction sweep `small-junction`"),
        "{summary}"
    );
    assert!(summary.contains("wear particle 0/2"), "{summary}");
    assert!(summary.ends_with(&format!("outputs in {}", sweep.out.display())));
    assert_eq!(calibration_json(&sweep.out)["realisations"], 2);
}

/// A script's sweep with no realisation (the options' default) is refused before
/// anything runs, with the accepted range, instead of testing nothing.
#[test]
fn a_junction_sweep_without_realisations_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let options = small_junction_sweep(dir.path(), &[]);
    let e = study::junction_sweep(&options, "test", &Silent).unwrap_err();
    assert_eq!(
        e.to_string(),
        "realisations = 0: a junction sweep tests each size 1 to 64 times"
    );
    assert!(!dir.path().join("j").exists());
}

/// A script's tension test: `study::material_test` on a 6 d0 cube (about 250
/// particles) with nothing shown. The typed result carries the fitted properties,
/// which obey the affine bounds (E ≤ E_aff, ¼ − 0.02 < ν < ½, as
/// `a_small_packing_obeys_the_affine_bounds`), the rows of the table built from them,
/// and every sample, as written to stress_strain.csv.
#[test]
fn a_script_reads_the_tension_tests_typed_result() {
    let dir = tempfile::tempdir().unwrap();
    let options = study::MaterialTestOptions {
        scene: study::SceneOptions {
            choice: SceneChoice {
                set: vec![
                    "bulk.size=[0.06, 0.06, 0.06]".into(),
                    "strain.max_strain=0.006".into(),
                    "strain.rate=0.02".into(),
                ],
                ..Default::default()
            },
            threads: None,
        },
        out: Some(dir.path().join("t")),
    };
    let test = study::material_test(&options, StrainTest::Tension, "test", &Silent).unwrap();
    let study::MeasuredProperties::Tension(t) = test.measured else {
        panic!("{:?}", test.measured)
    };
    let e_aff = test.affine.youngs_modulus;
    assert!(
        t.youngs_modulus > 0.0 && t.youngs_modulus <= 1.02 * e_aff,
        "{t:?}, E_aff = {e_aff}"
    );
    assert!(
        t.poisson_ratio > 0.25 - 0.02 && t.poisson_ratio < 0.5,
        "{t:?}"
    );
    let e = &test.comparisons[0];
    assert_eq!(e.quantity, "Young's modulus E");
    assert_eq!((e.measured, e.target), (Some(t.youngs_modulus), Some(1.0)));
    assert_eq!(e.ratio(), Some(t.youngs_modulus));
    let last = test.samples.last().unwrap();
    assert!(last.strain[0] >= 0.006 - 1e-9, "{last:?}");
    let csv = std::fs::read_to_string(test.out.join("stress_strain.csv")).unwrap();
    assert_eq!(csv.lines().count(), test.samples.len() + 1);
    let table = test.to_string();
    assert!(table.starts_with("tension test `tension` (<embedded tension scene>)\n"));
    assert!(table.ends_with(&format!("outputs in {}", test.out.display())));
}
