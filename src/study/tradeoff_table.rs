//! The results of `thirdbody tradeoff`: per variant, its cost (particle-steps, CPU and
//! wall time, speed-up against the default) and its errors against the reference
//! (steady-state p_T, ρ_TBL/ρ0, h_TBL/H with their noise, and the energy-balance
//! residual), as `tradeoff.csv` and the Markdown tables of `tradeoff.md`.

use super::tradeoff_trial::Trial;
use super::tradeoff_variants::{Role, Variant};
use crate::measure::{RelativeError, SteadyState, STEADY_STATE_BLOCKS};

/// The accuracy a `fast` preset must keep on every quantity [-].
pub const FAST_ERROR_BOUND: f64 = 0.05;
/// The CPU speed-up over the default a `fast` preset must reach [-].
pub const FAST_SPEEDUP: f64 = 3.0;
/// Share of the run left out of the steady-state averages [-]: the second half is
/// averaged.
pub const STEADY_FROM: f64 = 0.5;

/// Names of the three steady-state quantities, in table order.
pub const QUANTITIES: [&str; 3] = ["p_T", "ρ_TBL/ρ0", "h_TBL/H"];

/// One variant's row.
#[derive(Debug, Clone)]
pub struct Row {
    /// The variant.
    pub variant: Variant,
    /// Its run.
    pub trial: Trial,
    /// Its steady state.
    pub steady: SteadyState,
    /// Relative errors of p_T, ρ_TBL/ρ0, h_TBL/H against the reference.
    pub errors: [Option<RelativeError>; 3],
    /// CPU time of the default / this variant's (None without a CPU clock, or for a
    /// run that stopped early).
    pub speedup_cpu: Option<f64>,
    /// Particle-steps of the default / this variant's (None for a run that stopped
    /// early).
    pub speedup_steps: Option<f64>,
}

impl Row {
    /// |ΔE − W_in + D| / W_in at the end of the run.
    pub fn energy_residual(&self) -> Option<f64> {
        self.trial
            .energy
            .map(|e| e.relative_residual())
            .filter(|r| r.is_finite())
    }

    /// Does the variant qualify as a `fast` preset: every error ≤ 5% at two standard
    /// errors, energy residual ≤ 5%, CPU speed-up ≥ 3? Some(false) as soon as one
    /// condition fails for sure, None when the noise leaves an error undecided.
    pub fn qualifies_as_fast(&self) -> Option<bool> {
        if self.trial.failure.is_some()
            || self.speedup_cpu.is_some_and(|s| s < FAST_SPEEDUP)
            || self.energy_residual().is_none_or(|r| r > FAST_ERROR_BOUND)
        {
            return Some(false);
        }
        let mut verdict = Some(true);
        for e in &self.errors {
            match e.and_then(|e| e.within(FAST_ERROR_BOUND)) {
                Some(false) => return Some(false),
                None => verdict = None,
                Some(true) => {}
            }
        }
        verdict.filter(|_| self.speedup_cpu.is_some())
    }

    fn verdict_text(&self) -> &'static str {
        match self.qualifies_as_fast() {
            Some(true) => "yes",
            Some(false) => "no",
            None => "noise",
        }
    }
}

/// One scene's variants.
#[derive(Debug, Clone)]
pub struct SceneResult {
    /// Scene name.
    pub name: String,
    /// Where it came from and the command's overrides.
    pub source: String,
    /// The rows, in variant order.
    pub rows: Vec<Row>,
    /// Variants the scene refused (name, the configuration error).
    pub skipped: Vec<(String, String)>,
}

impl SceneResult {
    /// Rows from the variants' runs; the reference and the default must be among them.
    pub fn new(name: String, source: String, runs: Vec<(Variant, Trial)>) -> anyhow::Result<Self> {
        let steady: Vec<SteadyState> = runs
            .iter()
            .map(|(_, t)| SteadyState::of(&t.points, STEADY_FROM, STEADY_STATE_BLOCKS))
            .collect();
        let find = |role| runs.iter().position(|(v, _)| v.role == role);
        let (Some(r), Some(d)) = (find(Role::Reference), find(Role::Default)) else {
            anyhow::bail!("{source}: the reference and the default variant are both needed");
        };
        let (reference, default) = (&steady[r], &runs[d].1);
        let rows = runs
            .iter()
            .zip(&steady)
            .map(|((variant, trial), s)| Row {
                variant: variant.clone(),
                trial: trial.clone(),
                steady: s.clone(),
                errors: [
                    RelativeError::of(s.p_t.as_ref(), reference.p_t.as_ref()),
                    RelativeError::of(s.rho_tbl.as_ref(), reference.rho_tbl.as_ref()),
                    RelativeError::of(s.h_tbl_over_h.as_ref(), reference.h_tbl_over_h.as_ref()),
                ],
                speedup_cpu: match (default.cpu_seconds, trial.cpu_seconds) {
                    (Some(a), Some(b)) if b > 0.0 && trial.failure.is_none() => Some(a / b),
                    _ => None,
                },
                speedup_steps: trial
                    .failure
                    .is_none()
                    .then(|| default.particle_steps() / trial.particle_steps().max(1.0)),
            })
            .collect();
        Ok(SceneResult {
            name,
            source,
            rows,
            skipped: Vec::new(),
        })
    }

    /// The reference's row.
    pub fn reference(&self) -> &Row {
        self.rows
            .iter()
            .find(|r| r.variant.role == Role::Reference)
            .unwrap_or(&self.rows[0])
    }
}

/// The CSV columns of `tradeoff.csv`.
pub const CSV_COLUMNS: [&str; 32] = [
    "scene",
    "variant",
    "overrides",
    "status",
    "regime",
    "regime_share",
    "particles",
    "steps",
    "dt",
    "skin_used",
    "list_builds",
    "particle_steps",
    "cpu_seconds",
    "wall_seconds",
    "speedup_cpu",
    "speedup_particle_steps",
    "frames_averaged",
    "p_t",
    "p_t_se",
    "rho_tbl",
    "rho_tbl_se",
    "h_tbl_over_h",
    "h_tbl_over_h_se",
    "err_p_t",
    "noise_p_t",
    "err_rho_tbl",
    "noise_rho_tbl",
    "err_h_tbl",
    "noise_h_tbl",
    "energy_residual",
    "work_input",
    "fast_criterion",
];

fn num(v: Option<f64>) -> String {
    v.filter(|x| x.is_finite())
        .map(|x| format!("{x:.6e}"))
        .unwrap_or_default()
}

/// `tradeoff.csv`: one line per scene and variant.
pub fn csv(results: &[SceneResult]) -> String {
    let mut out = CSV_COLUMNS.join(",") + "\n";
    for s in results {
        for r in &s.rows {
            let st = &r.steady;
            let mut cells = vec![
                s.name.clone(),
                r.variant.name.clone(),
                format!("\"{}\"", r.variant.overrides.join(" ").replace('"', "\"\"")),
                r.trial
                    .failure
                    .as_ref()
                    .map_or("completed".into(), |_| "blew-up".into()),
                st.regime.map_or(String::new(), |g| g.as_str().to_string()),
                format!("{:.3}", st.regime_share),
                r.trial.particles.to_string(),
                r.trial.steps.to_string(),
                num(Some(r.trial.dt)),
                num(Some(r.trial.skin)),
                r.trial.list_builds.to_string(),
                num(Some(r.trial.particle_steps())),
                num(r.trial.cpu_seconds),
                num(Some(r.trial.wall_seconds)),
                num(r.speedup_cpu),
                num(r.speedup_steps),
                st.frames.to_string(),
            ];
            for m in [&st.p_t, &st.rho_tbl, &st.h_tbl_over_h] {
                cells.push(num(m.map(|m| m.mean)));
                cells.push(num(m.map(|m| m.standard_error)));
            }
            for e in &r.errors {
                cells.push(num(e.map(|e| e.value)));
                cells.push(num(e.map(|e| e.noise)));
            }
            cells.push(num(r.energy_residual()));
            cells.push(num(r.trial.energy.map(|e| e.input_work())));
            cells.push(r.verdict_text().to_string());
            out += &(cells.join(",") + "\n");
        }
    }
    out
}

fn percent(e: Option<RelativeError>) -> String {
    match e {
        None => "–".into(),
        Some(e) => {
            let text = format!("{:+.1} ± {:.1}", 100.0 * e.value, 100.0 * e.noise);
            if e.is_resolved() {
                format!("**{text}**")
            } else {
                text
            }
        }
    }
}

/// Seconds with three significant digits at most.
fn seconds(s: f64) -> String {
    match s {
        s if s >= 100.0 => format!("{s:.0}"),
        s if s >= 10.0 => format!("{s:.1}"),
        s => format!("{s:.2}"),
    }
}

fn mean_line(name: &str, unit: &str, m: Option<&crate::analysis::BlockMean>) -> String {
    match m {
        None => format!("{name}: no value"),
        Some(m) => format!(
            "{name} = {:.4}{unit} ± {:.4} (noise {:.1}%, {} frames)",
            m.mean,
            m.standard_error,
            100.0 * m.standard_error / m.mean.abs(),
            m.samples
        ),
    }
}

/// The Markdown section of one scene: what the reference measured with its noise, the
/// table of variants, and each variant's overrides with the ones left out or stopped.
pub fn markdown(s: &SceneResult) -> String {
    let mut out = format!("## {}\n\n`{}`\n\n", s.name, s.source);
    out += &reference_summary(s.reference());
    out += VARIANTS_LEGEND;
    out += "| variant | regime | N | skin used (d0) | steps per list build | particle-steps | \
        CPU s | wall s | speed-up (CPU) | speed-up (p-steps) | p_T % | ρ_TBL/ρ0 % | h_TBL/H % | \
        energy residual % | fast? |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for r in &s.rows {
        out += &variant_line(r);
    }
    out += &variant_notes(s);
    out
}

/// What the reference measured: the steady state's extent, the three quantities with
/// their standard errors, and its energy-balance residual.
fn reference_summary(reference: &Row) -> String {
    let st = &reference.steady;
    let mut out = format!(
        "Reference ({}), steady state = frames with sliding distance ≥ {:.2} L ({} frames, \
         standard errors from {STEADY_STATE_BLOCKS} block means):\n\n",
        reference.variant.overrides.join(" "),
        st.from,
        st.frames
    );
    for (name, unit, m) in [
        ("p_T", " E", &st.p_t),
        ("ρ_TBL/ρ0", "", &st.rho_tbl),
        ("h_TBL/H", "", &st.h_tbl_over_h),
    ] {
        out += &format!("- {}\n", mean_line(name, unit, m.as_ref()));
    }
    out += &format!(
        "- energy-balance residual |ΔE − W_in + D|/W_in = {}\n\n",
        reference
            .energy_residual()
            .map_or("n/a".into(), |r| format!("{:.2}%", 100.0 * r))
    );
    out
}

/// How to read the table of variants.
const VARIANTS_LEGEND: &str =
    "Errors are (variant − reference)/reference in % ± one standard error of the \
        difference (both runs' block noise); **bold** when larger than two standard errors \
        (a measured difference), plain when within the noise. Speed-ups are against the \
        default (CPU time of the steps, 1 thread; particle-steps). `fast?`: every error \
        within 5% at two standard errors, energy residual ≤ 5% and CPU speed-up ≥ 3 \
        (`noise`: the noise does not decide). `skin used`: the Verlet skin after the \
        thin-box cap (a listed pair keeps its periodic image, so B/2 ≥ 2 r_max + δ_cut + \
        skin).\n\n";

/// One variant's line of the table.
fn variant_line(r: &Row) -> String {
    let regime = match (r.steady.regime, &r.trial.failure) {
        (_, Some(_)) => format!(
            "blew up at {:.2} L",
            r.trial.points.last().map_or(0.0, |p| p.distance)
        ),
        (Some(g), None) => format!("{} ({:.0}%)", g.as_str(), 100.0 * r.steady.regime_share),
        (None, None) => "–".into(),
    };
    format!(
        "| {} | {regime} | {} | {:.3} | {:.1} | {:.2e} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        r.variant.name,
        r.trial.particles,
        r.trial.skin,
        r.trial.steps as f64 / r.trial.list_builds.max(1) as f64,
        r.trial.particle_steps(),
        r.trial.cpu_seconds.map_or("–".into(), seconds),
        seconds(r.trial.wall_seconds),
        r.speedup_cpu.map_or("–".into(), |v| format!("{v:.2}")),
        r.speedup_steps.map_or("–".into(), |v| format!("{v:.2}")),
        percent(r.errors[0]),
        percent(r.errors[1]),
        percent(r.errors[2]),
        r.energy_residual()
            .map_or("–".into(), |v| format!("{:.2}", 100.0 * v)),
        r.verdict_text()
    )
}

/// Each variant's overrides, then the variants left out and those that stopped early.
fn variant_notes(s: &SceneResult) -> String {
    let mut out = String::from("\nOverrides of each variant: ");
    let list: Vec<String> = s
        .rows
        .iter()
        .map(|r| {
            let o = if r.variant.overrides.is_empty() {
                "(none)".to_string()
            } else {
                r.variant.overrides.join(" ")
            };
            format!("`{}`: `{o}`", r.variant.name)
        })
        .collect();
    out += &(list.join("; ") + ".\n");
    for (name, why) in &s.skipped {
        out += &format!("\n`{name}` not run: {why}\n");
    }
    for r in s.rows.iter().filter(|r| r.trial.failure.is_some()) {
        out += &format!(
            "\n`{}` stopped: {}\n",
            r.variant.name,
            r.trial.failure.as_deref().unwrap_or("")
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::Regime;
    use crate::measure::SummaryPoint;
    use crate::sim::EnergyBalance;

    /// A run of 40 frames over 2 L whose p_T scatters around `p_t` by up to ±`spread`
    /// (a fixed pseudo-random pattern, so block means differ).
    fn trial(p_t: f64, spread: f64, cpu: f64, residual: f64) -> Trial {
        let points = (1..=40)
            .map(|k| SummaryPoint {
                distance: 0.05 * k as f64,
                time: 0.5 * k as f64,
                h_tbl_over_h: 0.4,
                rho_tbl: Some(0.8),
                p_t: p_t + spread * ((k * 7919 % 13) as f64 / 6.0 - 1.0),
                p_n: 0.01,
                regime: Regime::ShearBand,
            })
            .collect();
        Trial {
            particles: 100,
            steps: 1000,
            dt: 1e-3,
            skin: 0.125,
            list_builds: 100,
            cpu_seconds: Some(cpu),
            wall_seconds: cpu,
            points,
            energy: Some(EnergyBalance {
                kinetic: 0.0,
                rotational: 0.0,
                body_kinetic: 0.0,
                potential: 0.0,
                energy_change: residual,
                drive_work: 1.0,
                load_work: 0.0,
                dissipated: 1.0,
            }),
            failure: None,
        }
    }

    fn variant(name: &str, role: Role) -> Variant {
        Variant {
            name: name.into(),
            overrides: vec![format!("integration.dt_factor=0.1 # {name}")],
            role,
        }
    }

    #[test]
    fn errors_speedups_and_the_fast_verdict() {
        let runs = vec![
            (
                variant("reference", Role::Reference),
                trial(0.02, 0.0, 40.0, 0.0),
            ),
            (
                variant("default", Role::Default),
                trial(0.0202, 0.0, 10.0, 0.001),
            ),
            // 4× faster, 2% off, no noise: qualifies.
            (
                variant("good", Role::Candidate),
                trial(0.0204, 0.0, 2.5, 0.01),
            ),
            // 4× faster but 10% off: fails.
            (
                variant("biased", Role::Candidate),
                trial(0.022, 0.0, 2.5, 0.01),
            ),
            // 2% off, but so noisy that 5% cannot be told apart: undecided.
            (
                variant("noisy", Role::Candidate),
                trial(0.0204, 0.004, 2.5, 0.01),
            ),
            // Accurate but only 2× faster.
            (variant("slow", Role::Candidate), trial(0.02, 0.0, 5.0, 0.0)),
        ];
        let s = SceneResult::new("s".into(), "test".into(), runs).unwrap();
        let verdicts: Vec<Option<bool>> = s.rows.iter().map(Row::qualifies_as_fast).collect();
        assert_eq!(
            verdicts,
            [
                Some(false),
                Some(false),
                Some(true),
                Some(false),
                None,
                Some(false)
            ]
        );
        let good = &s.rows[2];
        assert!((good.errors[0].unwrap().value - 0.02).abs() < 1e-12);
        assert_eq!(good.speedup_cpu, Some(4.0));
        assert_eq!(good.speedup_steps, Some(1.0));
        assert!((good.energy_residual().unwrap() - 0.01).abs() < 1e-15);
        // Every CSV line has every column, and the numbers are finite.
        let text = csv(std::slice::from_ref(&s));
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 1 + s.rows.len());
        for l in &lines[1..] {
            // The overrides cell is quoted and holds no comma.
            assert_eq!(l.split(',').count(), CSV_COLUMNS.len(), "{l}");
            assert!(!l.contains("NaN") && !l.contains("inf"), "{l}");
        }
        let md = markdown(&s);
        assert!(
            md.contains("| good |") && md.contains("**+10.0 ± 0.0**"),
            "{md}"
        );
    }
}
