//! The calibration reports: measured values next to their targets (the terminal's
//! table and calibration.json), the run's metadata, and the charts.

use crate::config::SceneConfig;
use crate::measure::{shear_of, AffineModuli, ShearProperties, TensionProperties};
use crate::model::Material;
use crate::output::{timestamp, Chart, ChartSeries as Series, Style};
use crate::scene::{Scene, StrainSample};

/// The paper's shear strength τ_m/σ_m [-].
pub const TARGET_SHEAR_RATIO: f64 = 0.22;

pub(super) const BLUE: (u8, u8, u8) = (31, 119, 180);
pub(super) const RED: (u8, u8, u8) = (214, 39, 40);
pub(super) const GREEN: (u8, u8, u8) = (44, 160, 44);
pub(super) const ORANGE: (u8, u8, u8) = (255, 127, 14);
pub(super) const GREY: (u8, u8, u8) = (127, 127, 127);
pub(super) const PURPLE: (u8, u8, u8) = (148, 103, 189);

/// One measured quantity and its target.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// What it is.
    pub quantity: String,
    /// Measured value.
    pub measured: Option<f64>,
    /// Target value, if the model has one.
    pub target: Option<f64>,
    /// Unit.
    pub unit: &'static str,
}

impl Comparison {
    fn row(quantity: &str, measured: Option<f64>, target: Option<f64>, unit: &'static str) -> Self {
        Comparison {
            quantity: quantity.to_string(),
            measured,
            target,
            unit,
        }
    }

    /// Rows of a tension test.
    pub fn tension(t: &TensionProperties, m: &Material, a: &AffineModuli) -> Vec<Comparison> {
        vec![
            Self::row(
                "Young's modulus E",
                Some(t.youngs_modulus),
                Some(m.youngs_modulus),
                "E",
            ),
            Self::row("affine (Voigt) E_aff", Some(a.youngs_modulus), None, "E"),
            Self::row(
                "Poisson's ratio ν",
                Some(t.poisson_ratio),
                Some(m.poisson_ratio),
                "",
            ),
            Self::row("affine (Voigt) ν_aff", Some(a.poisson_ratio), None, ""),
            Self::row(
                "apparent dσ_xx/dε_xx",
                Some(t.apparent_modulus),
                Some(m.youngs_modulus),
                "E",
            ),
            Self::row(
                "apparent −dε_lat/dε_xx",
                Some(t.apparent_poisson_ratio),
                Some(m.poisson_ratio),
                "",
            ),
            Self::row(
                "peak tensile stress",
                Some(t.peak_stress),
                Some(m.strength),
                "E",
            ),
            Self::row("strain at peak", Some(t.strain_at_peak), None, ""),
            Self::row(
                "work of fracture / area",
                t.work_of_fracture,
                Some(2.0 * m.surface_energy),
                "E·L",
            ),
            Self::row(
                "largest lateral |σ| to peak",
                Some(t.lateral_stress),
                Some(0.0),
                "E",
            ),
            Self::row("coordination", Some(a.coordination), None, ""),
        ]
    }

    /// Rows of a shear test.
    pub fn shear(s: &ShearProperties, m: &Material, a: &AffineModuli) -> Vec<Comparison> {
        let g_target = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
        vec![
            Self::row(
                "shear modulus G",
                Some(s.shear_modulus),
                Some(g_target),
                "E",
            ),
            Self::row("affine (Voigt) G_aff", Some(a.shear_modulus), None, "E"),
            Self::row(
                "shear strength τ_m (peak)",
                Some(s.peak_shear_stress),
                Some(TARGET_SHEAR_RATIO * m.strength),
                "E",
            ),
            Self::row(
                "τ_m / σ_m",
                Some(s.peak_shear_stress / m.strength),
                Some(TARGET_SHEAR_RATIO),
                "",
            ),
            Self::row(
                "flow stress (last fifth)",
                Some(s.residual_shear_stress),
                Some(TARGET_SHEAR_RATIO * m.strength),
                "E",
            ),
            Self::row("shear strain at peak", Some(s.strain_at_peak), None, ""),
            Self::row(
                "mean stress at peak",
                Some(s.mean_stress_at_peak),
                None,
                "E",
            ),
            Self::row("coordination", Some(a.coordination), None, ""),
        ]
    }

    /// As JSON.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "quantity": self.quantity,
            "measured": self.measured,
            "target": self.target,
            "ratio": self.ratio(),
            "unit": self.unit,
        })
    }

    /// Measured over target, when both are known and the target is not 0.
    pub fn ratio(&self) -> Option<f64> {
        match (self.measured, self.target) {
            (Some(m), Some(t)) if t != 0.0 => Some(m / t),
            _ => None,
        }
    }
}

/// Writes the table of measured values and targets under `title`, a line each, the
/// last without its line break (the terminal's table of `calibrate tension|shear`).
pub fn write_comparison(
    f: &mut std::fmt::Formatter<'_>,
    title: &str,
    rows: &[Comparison],
) -> std::fmt::Result {
    let num = |v: Option<f64>| v.map(|x| format!("{x:.4e}")).unwrap_or_else(|| "—".into());
    writeln!(f, "{title}")?;
    write!(
        f,
        "  {:<30} {:>12} {:>12} {:>8}  unit",
        "quantity", "measured", "target", "ratio"
    )?;
    for r in rows {
        write!(
            f,
            "\n  {:<30} {:>12} {:>12} {:>8}  {}",
            r.quantity,
            num(r.measured),
            num(r.target),
            r.ratio()
                .map(|x| format!("{x:.3}"))
                .unwrap_or_else(|| "—".into()),
            r.unit
        )?;
    }
    Ok(())
}

/// What every calibration report records about its run.
pub struct RunInfo {
    json: serde_json::Value,
}

impl RunInfo {
    /// Collects the metadata of a run.
    pub fn new(
        config: &SceneConfig,
        source: &str,
        command_line: &str,
        threads: usize,
        scene: &Scene,
        wall_seconds: f64,
    ) -> Self {
        let m = config.material().ok();
        let json = serde_json::json!({
            "program": "thirdbody",
            "version": env!("CARGO_PKG_VERSION"),
            "command_line": command_line,
            "scene": config.name,
            "scene_source": source,
            "seed": config.seed,
            "threads": threads,
            "finished": timestamp(),
            "particles": scene.sim.len(),
            "dt": scene.sim.settings.dt,
            "box": scene.sim.domain.lengths.to_array(),
            "wall_seconds": wall_seconds,
            "material": {
                "strength": m.map(|m| m.strength),
                "surface_energy": m.map(|m| m.surface_energy),
                "critical_length": m.map(|m| m.critical_length()),
                "max_pair_diameter": m.map(|m| m.max_pair_diameter()),
                "restitution": config.material.restitution,
                "poisson_ratio": m.map(|m| m.poisson_ratio),
                "shear_strength": m.map(|m| m.shear_strength),
                "large_pair_rule": config.material.large_pair_rule.as_str(),
                "large_pair_fraction": scene.large_pair_fraction,
            },
            "diameter": config.particles.diameter,
            "packings": scene.packings.iter().map(|r| serde_json::json!({
                "steps": r.steps, "fraction": r.fraction, "coordination": r.coordination,
                "mean_stress": r.mean_stress, "stress": r.stress, "converged": r.converged,
            })).collect::<Vec<_>>(),
        });
        RunInfo { json }
    }

    /// As JSON.
    pub fn to_json(&self) -> serde_json::Value {
        self.json.clone()
    }
}

fn series(label: &str, colour: (u8, u8, u8), points: Vec<(f64, f64)>, style: Style) -> Series {
    Series {
        label: label.to_string(),
        colour,
        points,
        style,
    }
}

/// Charts of a tension test: stress–strain (`stress_strain.png`), and lateral against
/// axial strain (`lateral_strain.png`), each with its file name.
pub fn tension_charts(
    samples: &[StrainSample],
    t: &TensionProperties,
    m: &Material,
    name: &str,
) -> Vec<(String, Chart)> {
    let e_max = samples.last().map(|s| s.strain[0]).unwrap_or(0.0);
    let reach = (1.5 * t.strain_at_peak).min(e_max);
    vec![
        (
            "stress_strain.png".into(),
            tension_stress_chart(samples, t, m, name, (e_max, reach)),
        ),
        (
            "lateral_strain.png".into(),
            lateral_strain_chart(samples, t, m, name, reach),
        ),
    ]
}

/// `f` of every sample against its axial strain ε_xx.
fn against_axial_strain(
    samples: &[StrainSample],
    f: &dyn Fn(&StrainSample) -> f64,
) -> Vec<(f64, f64)> {
    samples.iter().map(|s| (s.strain[0], f(s))).collect()
}

/// The stresses against ε_xx, with the initial slope and the targets E and σ_m;
/// `(e_max, reach)`: the last strain and the slope lines' extent.
fn tension_stress_chart(
    samples: &[StrainSample],
    t: &TensionProperties,
    m: &Material,
    name: &str,
    (e_max, reach): (f64, f64),
) -> Chart {
    let curve = |f: &dyn Fn(&StrainSample) -> f64| against_axial_strain(samples, f);
    Chart {
        title: format!("{name}: uniaxial tension"),
        x_label: "axial strain ε_xx".into(),
        y_label: "stress [E]".into(),
        series: vec![
            series("σ_xx", BLUE, curve(&|s| s.stress[0][0]), Style::Line),
            series(
                "σ_yy, σ_zz (held at 0)",
                GREY,
                curve(&|s| s.stress[1][1]),
                Style::Line,
            ),
            series("", GREY, curve(&|s| s.stress[2][2]), Style::Line),
            series(
                &format!("initial slope {:.3} E", t.apparent_modulus),
                RED,
                vec![(0.0, 0.0), (reach, t.apparent_modulus * reach)],
                Style::Dashed,
            ),
            series(
                "target E = 1",
                GREEN,
                vec![(0.0, 0.0), (m.strength / m.youngs_modulus, m.strength)],
                Style::Dashed,
            ),
            series(
                "target σ_m",
                ORANGE,
                vec![(0.0, m.strength), (e_max, m.strength)],
                Style::Dashed,
            ),
        ],
        notes: vec![
            format!(
                "E = {:.3} E (target {:.3})",
                t.youngs_modulus, m.youngs_modulus
            ),
            format!("ν = {:.3} (target {})", t.poisson_ratio, m.poisson_ratio),
            format!("moduli fitted over ε_xx ≤ {:.4}", t.fit_strain),
            format!("peak = {:.4} E (σ_m = {:.4} E)", t.peak_stress, m.strength),
            match t.work_of_fracture {
                Some(w) => format!(
                    "work/area = {w:.3e} (2γ = {:.3e}) E·L",
                    2.0 * m.surface_energy
                ),
                None => "no localisation: no work of fracture".into(),
            },
        ],
        x_range: Some((0.0, e_max.max(1e-9))),
        y_range: None,
    }
}

/// The lateral strains against ε_xx up to `reach`, with the fitted and the target
/// ratio.
fn lateral_strain_chart(
    samples: &[StrainSample],
    t: &TensionProperties,
    m: &Material,
    name: &str,
    reach: f64,
) -> Chart {
    let curve = |f: &dyn Fn(&StrainSample) -> f64| against_axial_strain(samples, f);
    Chart {
        title: format!("{name}: lateral strain"),
        x_label: "axial strain ε_xx".into(),
        y_label: "lateral strain −ε".into(),
        series: vec![
            series("−ε_yy", BLUE, curve(&|s| -s.strain[1]), Style::Line),
            series("−ε_zz", GREY, curve(&|s| -s.strain[2]), Style::Line),
            series(
                &format!("apparent ratio {:.3} (fit range)", t.apparent_poisson_ratio),
                RED,
                vec![
                    (0.0, 0.0),
                    (t.fit_strain, t.apparent_poisson_ratio * t.fit_strain),
                ],
                Style::Dashed,
            ),
            series(
                &format!("target ν = {}", m.poisson_ratio),
                GREEN,
                vec![(0.0, 0.0), (reach, m.poisson_ratio * reach)],
                Style::Dashed,
            ),
        ],
        notes: vec![
            format!(
                "isotropic fit ν = {:.3} over ε_xx ≤ {:.4}",
                t.poisson_ratio, t.fit_strain
            ),
            format!(
                "apparent −ε_lat/ε_xx: y {:.3}, z {:.3} (biased by the",
                t.apparent_poisson_ratio_y, t.apparent_poisson_ratio_z
            ),
            "lateral stress left by the stress-free sides' lag)".into(),
        ],
        x_range: Some((0.0, reach.max(1e-9))),
        y_range: None,
    }
}

/// The chart of a shear test, τ against γ (`stress_strain.png`, with its file name).
pub fn shear_charts(
    samples: &[StrainSample],
    s: &ShearProperties,
    m: &Material,
    name: &str,
) -> Vec<(String, Chart)> {
    let tau: Vec<(f64, f64)> = samples.iter().map(shear_of).collect();
    let g_max = tau.last().map(|p| p.0).unwrap_or(0.0);
    let mean: Vec<(f64, f64)> = samples
        .iter()
        .map(|x| {
            (
                shear_of(x).0,
                (x.stress[0][0] + x.stress[1][1] + x.stress[2][2]) / 3.0,
            )
        })
        .collect();
    let target_tau = TARGET_SHEAR_RATIO * m.strength;
    let g_target = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
    let reach = (1.5 * s.strain_at_peak).min(g_max);
    let chart = Chart {
        title: format!("{name}: pure shear (ε_xx = −ε_yy)"),
        x_label: "shear strain γ = ε_xx − ε_yy".into(),
        y_label: "stress [E]".into(),
        series: vec![
            series("τ = (σ_xx − σ_yy)/2", BLUE, tau, Style::Line),
            series("mean stress", GREY, mean, Style::Line),
            series(
                &format!("fit: G = {:.3} E", s.shear_modulus),
                RED,
                vec![(0.0, 0.0), (reach, s.shear_modulus * reach)],
                Style::Dashed,
            ),
            series(
                "target G = E/2(1+ν) = 0.4 E",
                GREEN,
                vec![(0.0, 0.0), (target_tau / g_target, target_tau)],
                Style::Dashed,
            ),
            series(
                "τ_m = 0.22 σ_m (paper)",
                ORANGE,
                vec![(0.0, target_tau), (g_max, target_tau)],
                Style::Dashed,
            ),
        ],
        notes: vec![
            format!("G = {:.3} E (target {g_target:.3})", s.shear_modulus),
            format!(
                "τ_m = {:.4} E = {:.3} σ_m (paper 0.22 σ_m)",
                s.peak_shear_stress,
                s.peak_shear_stress / m.strength
            ),
            format!(
                "flow stress = {:.4} E = {:.3} σ_m",
                s.residual_shear_stress,
                s.residual_shear_stress / m.strength
            ),
        ],
        x_range: Some((0.0, g_max.max(1e-9))),
        y_range: None,
    };
    vec![("stress_strain.png".into(), chart)]
}
