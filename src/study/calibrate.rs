//! `thirdbody calibrate tension|shear`: the material tests of the calibration (SPEC §7).
//! The scene loading they share with the junction sweep is in `calibration_scene.rs`,
//! the sweep in `calibrate_junction.rs`, the charts and the measured-against-target
//! table in `calibrate_report.rs`.

use super::calibrate_report::{
    print_comparison, shear_charts, tension_charts, Comparison, RunInfo,
};
use super::calibration_scene::{build_calibration_scene, load_calibration_scene, progress_bar};
use super::options::MaterialTestOptions;
use crate::config::{StrainTest, SHEAR_SCENE, TENSION_SCENE};
use crate::measure::{
    affine_moduli, shear_properties, tension_properties, DEFAULT_FIT_STRAIN,
    DEFAULT_SHEAR_FIT_STRAIN,
};
use crate::output::{RunDir, SeriesWriter};
use crate::runner::set_threads;
use crate::scene::{StrainLoad, StrainSample};
use anyhow::Context;
use std::time::Instant;

/// Runs a tension or shear test and writes its report.
pub fn material_test(
    args: &MaterialTestOptions,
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
