//! `thirdbody calibrate tension|shear`: the material tests of the calibration (SPEC §7).
//! The scene loading they share with the junction sweep is in `calibration_scene.rs`,
//! the sweep in `calibrate_junction.rs`, the charts and the measured-against-target
//! table in `calibrate_report.rs`.

pub use super::calibrate_report::Comparison;
use super::calibrate_report::{shear_charts, tension_charts, write_comparison, RunInfo};
use super::calibration_scene::{build_calibration_scene, load_calibration_scene};
use super::options::MaterialTestOptions;
use crate::config::{SceneConfig, StrainConfig, StrainTest, SHEAR_SCENE, TENSION_SCENE};
use crate::measure::{
    affine_moduli, shear_properties, tension_properties, AffineModuli, ShearProperties,
    TensionProperties, DEFAULT_FIT_STRAIN, DEFAULT_SHEAR_FIT_STRAIN,
};
use crate::model::Material;
use crate::output::{Chart, RunDir, SeriesWriter};
use crate::runner::set_threads;
use crate::runner::Progress;
use crate::scene::{Scene, StrainLoad, StrainSample};
use anyhow::Context;
use std::path::PathBuf;
use std::time::Instant;

/// What a tension or shear test measured, next to the model's targets, and where its
/// report went. Its `Display` is the terminal's table (measured, target, ratio and
/// unit of each quantity) and the output folder.
#[derive(Debug, Clone, PartialEq)]
pub struct MaterialTest {
    /// Tension or shear.
    pub test: StrainTest,
    /// The scene's name.
    pub name: String,
    /// Where the scene came from (its file, or the embedded scene).
    pub source: String,
    /// Particles in the test [-].
    pub particles: usize,
    /// The properties fitted to the stress–strain curve.
    pub measured: MeasuredProperties,
    /// The affine (Voigt) moduli of the packing before the test.
    pub affine: AffineModuli,
    /// Each measured quantity next to its target (the rows of the table).
    pub comparisons: Vec<Comparison>,
    /// Logarithmic strain rate of the x axis [√(E/ρ)/L].
    pub strain_rate: f64,
    /// Relaxation time of the stress-free axes [L/√(E/ρ)].
    pub relaxation_time: f64,
    /// End of the range of ε_xx the moduli were fitted over [-].
    pub fit_strain: f64,
    /// Every sample of the test (stress_strain.csv).
    pub samples: Vec<StrainSample>,
    /// Wall time of the loading \[s\].
    pub wall: f64,
    /// The folder of the outputs.
    pub out: PathBuf,
}

/// The properties a material test measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeasuredProperties {
    /// Of a tension test: E, ν, the tensile strength, the work of fracture.
    Tension(TensionProperties),
    /// Of a shear test: G and the shear strength τ_m.
    Shear(ShearProperties),
}

impl MeasuredProperties {
    /// As JSON (calibration.json's `measured`).
    pub fn to_json(&self) -> serde_json::Result<serde_json::Value> {
        match self {
            MeasuredProperties::Tension(t) => serde_json::to_value(t),
            MeasuredProperties::Shear(s) => serde_json::to_value(s),
        }
    }
}

impl std::fmt::Display for MaterialTest {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let title = format!(
            "{} test `{}` ({})",
            self.test.as_str(),
            self.name,
            self.source
        );
        write_comparison(f, &title, &self.comparisons)?;
        write!(f, "\noutputs in {}", self.out.display())
    }
}

/// Runs a tension or shear test, writes its report (config.toml, stress_strain.csv,
/// calibration.json and the charts) and returns what it measured. Says through
/// `progress` what the packing reached and the test's size, with a bar over its steps.
pub fn material_test(
    args: &MaterialTestOptions,
    test: StrainTest,
    command_line: &str,
    progress: &dyn Progress,
) -> anyhow::Result<MaterialTest> {
    let threads = set_threads(args.scene.threads)?;
    let (config, source, strain) = load_test_scene(args, test)?;
    let material = config.material()?;
    let mut scene = build_calibration_scene(&config, progress)?;
    let affine = affine_moduli(&scene.sim);
    let load = StrainLoad::from_config(&strain, scene.sim.domain.lengths);
    let steps = load
        .steps(scene.sim.settings.dt)
        .with_context(|| format!("{source}: the test's step count does not fit"))?;
    progress.note(&format!(
        "{} {}: {} particles, dt = {:.3e}, strain rate {:.3e}, {} steps to ε_xx = {}",
        test.as_str(),
        config.name,
        scene.sim.len(),
        scene.sim.settings.dt,
        strain.rate,
        steps,
        strain.max_strain
    ));
    let (samples, wall) = run_load(&load, &mut scene, steps, progress)?;
    let dir = RunDir::create(
        args.out.as_deref(),
        &format!("calibrate-{}-{}", test.as_str(), config.name),
    )?;
    dir.write("config.toml", &config.to_toml())?;
    write_samples(&dir, &samples)?;
    let info = RunInfo::new(&config, &source, command_line, threads, &scene, wall);
    let fit_strain = strain.fit_strain.unwrap_or(match test {
        StrainTest::Tension => DEFAULT_FIT_STRAIN,
        StrainTest::Shear => DEFAULT_SHEAR_FIT_STRAIN,
    });
    let measure = Measure::of(test, &samples, fit_strain, &material, &affine, &config.name)?;
    for (name, chart) in &measure.charts {
        crate::output::draw_chart(&dir.file(name), chart, (1000, 700))?;
    }
    let result = MaterialTest {
        test,
        name: config.name.clone(),
        source,
        particles: scene.sim.len(),
        measured: measure.measured,
        affine,
        comparisons: measure.rows,
        strain_rate: strain.rate,
        relaxation_time: load.relaxation_time,
        fit_strain,
        samples,
        wall,
        out: dir.path.clone(),
    };
    let json = calibration_json(&result, &info, &measure.charts)?;
    dir.write("calibration.json", &serde_json::to_string_pretty(&json)?)?;
    Ok(result)
}

/// The test's scene (the file given or the embedded one, with `strain.test` set to
/// `test`), where it came from, and its `[strain]` section.
fn load_test_scene(
    args: &MaterialTestOptions,
    test: StrainTest,
) -> anyhow::Result<(SceneConfig, String, StrainConfig)> {
    let embedded = match test {
        StrainTest::Tension => (TENSION_SCENE, "<embedded tension scene>"),
        StrainTest::Shear => (SHEAR_SCENE, "<embedded shear scene>"),
    };
    let (config, source) = load_calibration_scene(
        &args.scene,
        embedded,
        &[format!("strain.test=\"{}\"", test.as_str())],
    )?;
    let strain = config.strain.clone().with_context(|| {
        format!("{source}: a material test needs a [bulk] scene with a [strain] section")
    })?;
    Ok((config, source, strain))
}

/// Loads the scene's box for `steps` steps with a bar over them; returns the samples
/// and the wall time \[s\].
fn run_load(
    load: &StrainLoad,
    scene: &mut Scene,
    steps: u64,
    progress: &dyn Progress,
) -> anyhow::Result<(Vec<StrainSample>, f64)> {
    let bar = progress.bar(steps, "steps");
    let start = scene.sim.step;
    let t0 = Instant::now();
    let samples = load.run(&mut scene.sim, &mut |s: &StrainSample| {
        bar.set_position(s.step - start);
        bar.set_message(format!(
            "ε_xx {:.4} σ_xx {:+.3e} E",
            s.strain[0], s.stress[0][0]
        ));
    })?;
    bar.finish_and_clear();
    Ok((samples, t0.elapsed().as_secs_f64()))
}

/// What a test's samples give: the properties, the rows of the table and the charts.
struct Measure {
    measured: MeasuredProperties,
    rows: Vec<Comparison>,
    /// Each chart with its file name.
    charts: Vec<(String, Chart)>,
}

impl Measure {
    /// Fits the properties of `test` over ε ≤ `fit_strain` and draws its charts (titled
    /// with the scene's `name`).
    fn of(
        test: StrainTest,
        samples: &[StrainSample],
        fit_strain: f64,
        material: &Material,
        affine: &AffineModuli,
        name: &str,
    ) -> anyhow::Result<Self> {
        Ok(match test {
            StrainTest::Tension => {
                let t = tension_properties(samples, fit_strain)?;
                Measure {
                    measured: MeasuredProperties::Tension(t),
                    rows: Comparison::tension(&t, material, affine),
                    charts: tension_charts(samples, &t, material, name),
                }
            }
            StrainTest::Shear => {
                let s = shear_properties(samples, fit_strain)?;
                Measure {
                    measured: MeasuredProperties::Shear(s),
                    rows: Comparison::shear(&s, material, affine),
                    charts: shear_charts(samples, &s, material, name),
                }
            }
        })
    }
}

/// calibration.json: the run's metadata (`info`), the load, the affine moduli, the
/// measured properties against their targets, and the charts' names.
fn calibration_json(
    r: &MaterialTest,
    info: &RunInfo,
    charts: &[(String, Chart)],
) -> anyhow::Result<serde_json::Value> {
    let affine = &r.affine;
    Ok(serde_json::json!({
        "test": r.test.as_str(),
        "run": info.to_json(),
        "strain_rate": r.strain_rate,
        "relaxation_time": r.relaxation_time,
        "fit_strain": r.fit_strain,
        "affine": {
            "youngs_modulus": affine.youngs_modulus,
            "c_xxxx": affine.c_xxxx,
            "c_xxyy": affine.c_xxyy,
            "coordination": affine.coordination,
            "poisson_ratio": affine.poisson_ratio,
            "shear_modulus": affine.shear_modulus,
        },
        "measured": r.measured.to_json()?,
        "comparison": r.comparisons.iter().map(Comparison::to_json).collect::<Vec<_>>(),
        "samples": r.samples.len(),
        "charts": charts.iter().map(|c| c.0.clone()).collect::<Vec<_>>(),
    }))
}

/// `stress_strain.csv`: every sample.
fn write_samples(dir: &RunDir, samples: &[StrainSample]) -> anyhow::Result<()> {
    let mut w = SeriesWriter::create(
        &dir.file("stress_strain.csv"),
        &[
            "step",
            "time",
            "l_x",
            "l_y",
            "l_z",
            "strain_xx",
            "strain_yy",
            "strain_zz",
            "stress_xx",
            "stress_yy",
            "stress_zz",
            "stress_xy",
            "stress_xz",
            "stress_yz",
            "kinetic_energy",
        ],
    )?;
    let rows: Vec<Vec<String>> = samples
        .iter()
        .map(|s| {
            let mut r = vec![s.step.to_string(), format!("{:.9e}", s.time)];
            let v = [
                s.lengths[0],
                s.lengths[1],
                s.lengths[2],
                s.strain[0],
                s.strain[1],
                s.strain[2],
                s.stress[0][0],
                s.stress[1][1],
                s.stress[2][2],
                s.stress[0][1],
                s.stress[0][2],
                s.stress[1][2],
                s.kinetic_energy,
            ];
            r.extend(v.iter().map(|x| format!("{x:.9e}")));
            r
        })
        .collect();
    w.write_many(&rows)?;
    Ok(())
}
