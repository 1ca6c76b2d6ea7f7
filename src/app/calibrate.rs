//! `thirdbody calibrate tension|shear|junction`: the calibration scenes (SPEC §7). This
//! file runs the material tests; the junction sweep is in `calibrate_junction.rs`, the
//! charts and the measured-against-target table in `calibrate_report.rs`.

use super::calibrate_report::{
    print_comparison, shear_charts, tension_charts, Comparison, RunInfo,
};
use super::cli::{CalibrateArgs, CalibrateTest, MaterialTestArgs, SceneArgs};
use crate::config::{SceneConfig, StrainTest, SHEAR_SCENE, TENSION_SCENE};
use crate::measure::{
    affine_moduli, shear_properties, tension_properties, DEFAULT_FIT_STRAIN,
    DEFAULT_SHEAR_FIT_STRAIN,
};
use crate::output::{RunDir, SeriesWriter};
use crate::runner::{load_scene, set_threads, PackingCache};
use crate::scene::{build_scene, Scene, StrainLoad, StrainSample};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use std::time::Instant;

/// Runs the calibration test the command line names.
pub fn calibrate(args: &CalibrateArgs, command_line: &str) -> anyhow::Result<()> {
    match &args.test {
        CalibrateTest::Tension(a) => material_test(a, StrainTest::Tension, command_line),
        CalibrateTest::Shear(a) => material_test(a, StrainTest::Shear, command_line),
        CalibrateTest::Junction(a) => super::calibrate_junction::junction_sweep(a, command_line),
    }
}

/// Loads the scene file, or the embedded `(text, name)` when none is given, with the
/// command line's overrides and then `extra` ones.
pub(super) fn load_calibration_scene(
    args: &SceneArgs,
    embedded: (&str, &str),
    extra: &[String],
) -> anyhow::Result<(SceneConfig, String)> {
    let mut overrides = args.set.clone();
    overrides.extend_from_slice(extra);
    if args.scene.is_some() {
        return load_scene(args.scene.as_deref(), &overrides, args.seed);
    }
    if let Some(s) = args.seed {
        overrides.push(format!("seed={s}"));
    }
    let config = SceneConfig::parse(embedded.0, embedded.1, &overrides)?;
    crate::runner::check_scene_size(&config, embedded.1)?;
    Ok((config, embedded.1.to_string()))
}

/// A progress bar (hidden when quiet).
pub(super) fn progress_bar(quiet: bool, len: u64, unit: &str) -> ProgressBar {
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(len)
    };
    let template =
        format!("{{elapsed_precise}} [{{bar:30}}] {{pos}}/{{len}} {unit} · ETA {{eta}} {{msg}}");
    bar.set_style(
        ProgressStyle::with_template(&template)
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar
}

/// Builds a scene with cached packings, saying what the packing reached.
pub(super) fn build_calibration_scene(config: &SceneConfig, quiet: bool) -> anyhow::Result<Scene> {
    let mut cache = PackingCache::default_location();
    let spinner = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new_spinner()
    };
    let scene = build_scene(config, &mut cache, &mut |p| {
        spinner.set_message(format!(
            "generating packing: stage {} step {} mean stress {:+.2e} E",
            p.stage, p.steps, p.mean_stress
        ));
        spinner.tick();
    })?;
    spinner.finish_and_clear();
    for r in &scene.packings {
        if !quiet {
            eprintln!(
                "packing: {} steps{}, solid fraction {:.4}, coordination {:.2}, mean stress {:+.2e} E",
                r.steps,
                if cache.hits > 0 { " (cached)" } else { "" },
                r.fraction,
                r.coordination,
                r.mean_stress
            );
        }
        if !r.converged {
            eprintln!(
                "warning: the packing did not reach the stress tolerance {:.1e} E (mean stress {:+.2e} E)",
                config.packing.stress_tolerance, r.mean_stress
            );
        }
    }
    Ok(scene)
}

/// Runs a tension or shear test and writes its report.
fn material_test(
    args: &MaterialTestArgs,
    test: StrainTest,
    command_line: &str,
) -> anyhow::Result<()> {
    let threads = set_threads(args.scene.threads)?;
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
    let material = config.material()?;
    let mut scene = build_calibration_scene(&config, args.quiet)?;
    let affine = affine_moduli(&scene.sim);
    let load = StrainLoad::from_config(&strain, scene.sim.domain.lengths);
    let steps = load
        .steps(scene.sim.settings.dt)
        .with_context(|| format!("{source}: the test's step count does not fit"))?;
    if !args.quiet {
        eprintln!(
            "{} {}: {} particles, dt = {:.3e}, strain rate {:.3e}, {} steps to ε_xx = {}",
            test.as_str(),
            config.name,
            scene.sim.len(),
            scene.sim.settings.dt,
            strain.rate,
            steps,
            strain.max_strain
        );
    }
    let bar = progress_bar(args.quiet, steps, "steps");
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
    let wall = t0.elapsed().as_secs_f64();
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
    let (rows, measured, charts) = match test {
        StrainTest::Tension => {
            let t = tension_properties(&samples, fit_strain)?;
            let rows = Comparison::tension(&t, &material, &affine);
            let charts = tension_charts(&samples, &t, &material, &config.name);
            (rows, serde_json::to_value(t)?, charts)
        }
        StrainTest::Shear => {
            let s = shear_properties(&samples, fit_strain)?;
            let rows = Comparison::shear(&s, &material, &affine);
            let charts = shear_charts(&samples, &s, &material, &config.name);
            (rows, serde_json::to_value(s)?, charts)
        }
    };
    for (name, chart) in &charts {
        crate::output::draw_chart(&dir.file(name), chart, (1000, 700))?;
    }
    let json = serde_json::json!({
        "test": test.as_str(),
        "run": info.to_json(),
        "strain_rate": strain.rate,
        "relaxation_time": load.relaxation_time,
        "fit_strain": fit_strain,
        "affine": {
            "youngs_modulus": affine.youngs_modulus,
            "c_xxxx": affine.c_xxxx,
            "c_xxyy": affine.c_xxyy,
            "coordination": affine.coordination,
            "poisson_ratio": affine.poisson_ratio,
            "shear_modulus": affine.shear_modulus,
        },
        "measured": measured,
        "comparison": rows.iter().map(Comparison::to_json).collect::<Vec<_>>(),
        "samples": samples.len(),
        "charts": charts.iter().map(|c| c.0.clone()).collect::<Vec<_>>(),
    });
    dir.write("calibration.json", &serde_json::to_string_pretty(&json)?)?;
    print_comparison(
        &format!("{} test `{}` ({source})", test.as_str(), config.name),
        &rows,
    );
    println!("outputs in {}", dir.path.display());
    Ok(())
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
