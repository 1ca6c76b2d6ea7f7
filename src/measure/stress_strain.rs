//! Properties of the DEM solid from a material test's stress–strain samples (SPEC §7):
//! Young's modulus, Poisson's ratio, tensile strength and work of fracture from uniaxial
//! tension; shear modulus and shear strength from pure shear.

use crate::scene::StrainSample;
use serde::Serialize;

/// Default end of the fitted initial range of ε_xx [-]. A random cohesive packing
/// rearranges in avalanches (kinetic-energy bursts, volume drops) from ε_xx ≈ 0.004 to
/// 0.006 on, for all five material sets of the paper (measured at d0 = 0.01 L, see
/// docs/calibration.md); the moduli are fitted before the first one, where they do not
/// depend on the window (E and ν change by < 1% between 0.002 and 0.004).
pub const DEFAULT_FIT_STRAIN: f64 = 0.003;

/// Default end of the fitted initial range of ε_xx in pure shear [-]: shear starts
/// rearranging earlier, from ε_xx ≈ 0.001 to 0.002 (γ ≈ 0.002–0.004), and the slope
/// fitted up to 0.001 agrees with E/(2(1 + ν)) of the tension test.
pub const DEFAULT_SHEAR_FIT_STRAIN: f64 = 0.001;

/// A test has localised (fractured) when its last stress is below this fraction of the
/// peak [-].
pub const LOCALISED_FRACTION: f64 = 0.1;

/// Least-squares straight line y = slope·x + intercept.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearFit {
    /// Slope.
    pub slope: f64,
    /// Intercept.
    pub intercept: f64,
    /// Points fitted.
    pub points: usize,
}

/// Fits a line to the points; None with fewer than 3 points or no spread in x.
pub fn fit_line(x: &[f64], y: &[f64]) -> Option<LinearFit> {
    let n = x.len().min(y.len());
    if n < 3 {
        return None;
    }
    let mx = x[..n].iter().sum::<f64>() / n as f64;
    let my = y[..n].iter().sum::<f64>() / n as f64;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for k in 0..n {
        sxx += (x[k] - mx) * (x[k] - mx);
        sxy += (x[k] - mx) * (y[k] - my);
    }
    if sxx <= 0.0 {
        return None;
    }
    let slope = sxy / sxx;
    Some(LinearFit {
        slope,
        intercept: my - slope * mx,
        points: n,
    })
}

/// What uniaxial tension along x gives.
///
/// E and ν come from the isotropic linear-elastic law fitted to all three axes over the
/// initial range, ε_a = (σ_a − ν(σ_b + σ_c))/E, so a residual lateral stress (the
/// stress-free sides follow with a lag) does not bias them; the apparent values from
/// σ_xx and the lateral strains alone are given too.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TensionProperties {
    /// Young's modulus of the isotropic fit \[E\].
    pub youngs_modulus: f64,
    /// Poisson's ratio of the isotropic fit [-].
    pub poisson_ratio: f64,
    /// Apparent modulus: initial slope of σ_xx against ε_xx \[E\].
    pub apparent_modulus: f64,
    /// Apparent Poisson ratio −dε_lat/dε_xx, mean of the y and z axes [-].
    pub apparent_poisson_ratio: f64,
    /// Apparent Poisson ratio from the y axis alone [-].
    pub apparent_poisson_ratio_y: f64,
    /// Apparent Poisson ratio from the z axis alone [-].
    pub apparent_poisson_ratio_z: f64,
    /// Largest σ_xx: the tensile strength of the DEM solid \[E\].
    pub peak_stress: f64,
    /// ε_xx at the peak [-].
    pub strain_at_peak: f64,
    /// End of the fitted initial range of ε_xx [-].
    pub fit_strain: f64,
    /// Samples in the fit.
    pub fit_points: usize,
    /// Largest |σ_yy|, |σ_zz| up to the peak: how well the sides were held stress-free \[E\].
    pub lateral_stress: f64,
    /// The stress fell below [`LOCALISED_FRACTION`] of the peak by the end: a crack
    /// crossed the box.
    pub localised: bool,
    /// Work done on the box up to the end per unit cross-section, ∫σ_xx A dL_x / A_end
    /// [E·L]; given when the test localised, to compare with the 2γ of the two new
    /// surfaces (the elastic energy released at fracture is part of it).
    pub work_of_fracture: Option<f64>,
}

/// The isotropic linear-elastic law fitted to samples: per axis a,
/// ε_a − c_a = σ_a/E − (ν/E)(σ_b + σ_c) (one intercept c_a per axis), least squares over
/// the three axes. Returns (E, ν), None when degenerate.
pub fn isotropic_fit(samples: &[StrainSample]) -> Option<(f64, f64)> {
    let n = samples.len() as f64;
    if samples.len() < 3 {
        return None;
    }
    let (mut saa, mut sab, mut sbb, mut sya, mut syb) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for a in 0..3 {
        let (b, c) = ((a + 1) % 3, (a + 2) % 3);
        let mean = |f: &dyn Fn(&StrainSample) -> f64| samples.iter().map(f).sum::<f64>() / n;
        let m_own = mean(&|s| s.stress[a][a]);
        let m_other = mean(&|s| s.stress[b][b] + s.stress[c][c]);
        let m_strain = mean(&|s| s.strain[a]);
        for s in samples {
            let x1 = s.stress[a][a] - m_own;
            let x2 = -(s.stress[b][b] + s.stress[c][c] - m_other);
            let y = s.strain[a] - m_strain;
            saa += x1 * x1;
            sab += x1 * x2;
            sbb += x2 * x2;
            sya += y * x1;
            syb += y * x2;
        }
    }
    let det = saa * sbb - sab * sab;
    if det.abs() <= 1e-300 {
        return None;
    }
    let compliance = (sya * sbb - syb * sab) / det;
    let coupling = (syb * saa - sya * sab) / det;
    (compliance > 0.0).then(|| (1.0 / compliance, coupling / compliance))
}

/// What pure shear (ε_xx = −ε_yy) gives, with τ = (σ_xx − σ_yy)/2 and the engineering
/// shear strain γ = ε_xx − ε_yy of the 45° axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShearProperties {
    /// Shear modulus: initial slope of τ against γ \[E\].
    pub shear_modulus: f64,
    /// Largest τ: the shear strength τ_m \[E\].
    pub peak_shear_stress: f64,
    /// γ at the peak [-].
    pub strain_at_peak: f64,
    /// Mean τ over the last fifth of the test (after the peak: the flow stress) \[E\].
    pub residual_shear_stress: f64,
    /// Mean stress tr σ/3 at the peak (dilatancy under isochoric in-plane strain) \[E\].
    pub mean_stress_at_peak: f64,
    /// End of the fitted initial range of ε_xx [-] (γ ≤ 2 × this).
    pub fit_strain: f64,
    /// Samples in the fit.
    pub fit_points: usize,
}

/// Why a curve gave no properties.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CurveError {
    /// Too few samples in the fitted range.
    #[error(
        "only {0} samples with ε_xx ≤ {1:.3e}: lower the strain rate or \
         strain.control_steps, or raise strain.fit_strain"
    )]
    TooFewPoints(usize, f64),
    /// The stress never became positive.
    #[error("the stress never rose above zero")]
    NoLoad,
}

/// Index of the peak of `y` and the end of the fit window: the samples whose ε_xx is at
/// most `fit_strain`.
fn peak_and_window(
    y: &[f64],
    samples: &[StrainSample],
    fit_strain: f64,
) -> Result<(usize, usize), CurveError> {
    let (peak, &top) = y
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .ok_or(CurveError::NoLoad)?;
    if top <= 0.0 {
        return Err(CurveError::NoLoad);
    }
    let end = samples
        .iter()
        .position(|s| s.strain[0] > fit_strain)
        .unwrap_or(samples.len());
    if end < 3 {
        return Err(CurveError::TooFewPoints(end, fit_strain));
    }
    Ok((peak, end))
}

/// Tension properties from samples of a tension test (x loaded), the moduli fitted over
/// ε_xx ≤ `fit_strain`.
pub fn tension_properties(
    samples: &[StrainSample],
    fit_strain: f64,
) -> Result<TensionProperties, CurveError> {
    let ex: Vec<f64> = samples.iter().map(|s| s.strain[0]).collect();
    let sx: Vec<f64> = samples.iter().map(|s| s.stress[0][0]).collect();
    let (peak, end) = peak_and_window(&sx, samples, fit_strain)?;
    let few = CurveError::TooFewPoints(end, fit_strain);
    let e = fit_line(&ex[..end], &sx[..end]).ok_or(few.clone())?;
    let nu = |axis: usize| {
        let lat: Vec<f64> = samples[..end].iter().map(|s| s.strain[axis]).collect();
        fit_line(&ex[..end], &lat)
            .map(|f| -f.slope)
            .unwrap_or(f64::NAN)
    };
    let (nu_y, nu_z) = (nu(1), nu(2));
    let (youngs_modulus, poisson_ratio) = isotropic_fit(&samples[..end]).ok_or(few)?;
    let lateral_stress = samples[..=peak]
        .iter()
        .map(|s| s.stress[1][1].abs().max(s.stress[2][2].abs()))
        .fold(0.0, f64::max);
    let last = sx[sx.len() - 1];
    let localised = last < LOCALISED_FRACTION * sx[peak];
    let work_of_fracture = localised.then(|| {
        let area = |s: &StrainSample| s.lengths[1] * s.lengths[2];
        let work: f64 = samples
            .windows(2)
            .map(|w| {
                let mean_force =
                    0.5 * (w[0].stress[0][0] * area(&w[0]) + w[1].stress[0][0] * area(&w[1]));
                mean_force * (w[1].lengths[0] - w[0].lengths[0])
            })
            .sum();
        work / area(&samples[samples.len() - 1])
    });
    Ok(TensionProperties {
        youngs_modulus,
        poisson_ratio,
        apparent_modulus: e.slope,
        apparent_poisson_ratio: 0.5 * (nu_y + nu_z),
        apparent_poisson_ratio_y: nu_y,
        apparent_poisson_ratio_z: nu_z,
        peak_stress: sx[peak],
        strain_at_peak: ex[peak],
        fit_strain: ex[end - 1],
        fit_points: e.points,
        lateral_stress,
        localised,
        work_of_fracture,
    })
}

/// Shear stress τ = (σ_xx − σ_yy)/2 and engineering shear strain γ = ε_xx − ε_yy of a
/// sample.
pub fn shear_of(s: &StrainSample) -> (f64, f64) {
    (
        s.strain[0] - s.strain[1],
        0.5 * (s.stress[0][0] - s.stress[1][1]),
    )
}

/// Shear properties from samples of a pure shear test, the modulus fitted over
/// ε_xx ≤ `fit_strain`.
pub fn shear_properties(
    samples: &[StrainSample],
    fit_strain: f64,
) -> Result<ShearProperties, CurveError> {
    let (g, tau): (Vec<f64>, Vec<f64>) = samples.iter().map(shear_of).unzip();
    let (peak, end) = peak_and_window(&tau, samples, fit_strain)?;
    let fit = fit_line(&g[..end], &tau[..end]).ok_or(CurveError::TooFewPoints(end, fit_strain))?;
    let tail = &tau[(tau.len() * 4 / 5).min(tau.len() - 1)..];
    let p = &samples[peak].stress;
    Ok(ShearProperties {
        shear_modulus: fit.slope,
        peak_shear_stress: tau[peak],
        strain_at_peak: g[peak],
        residual_shear_stress: tail.iter().sum::<f64>() / tail.len() as f64,
        mean_stress_at_peak: (p[0][0] + p[1][1] + p[2][2]) / 3.0,
        fit_strain: samples[end - 1].strain[0],
        fit_points: fit.points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic linear-softening material: E = 0.9, ν = 0.3, peak 0.06 at ε = 0.0667,
    /// then a linear drop to zero at ε = 0.1.
    fn synthetic() -> Vec<StrainSample> {
        (0..=150)
            .map(|k| {
                let e = k as f64 * 1e-3;
                let s = if e <= 0.06 / 0.9 {
                    0.9 * e
                } else {
                    (0.06 * (0.1 - e) / (0.1 - 0.06 / 0.9)).max(0.0)
                };
                let lat = -0.3 * e.min(0.06 / 0.9);
                StrainSample {
                    step: k,
                    time: k as f64,
                    lengths: [1.0 + e, 1.0 + lat, 1.0 + lat],
                    strain: [e, lat, lat],
                    stress: [[s, 0.0, 0.0], [0.0, 1e-5, 0.0], [0.0, 0.0, -2e-5]],
                    kinetic_energy: 0.0,
                }
            })
            .collect()
    }

    #[test]
    fn tension_of_a_synthetic_curve() {
        let t = tension_properties(&synthetic(), 0.0265).unwrap();
        assert!((t.apparent_modulus - 0.9).abs() < 1e-9, "{t:?}");
        assert!((t.apparent_poisson_ratio - 0.3).abs() < 1e-9);
        // The lateral stresses are not elastic here (constant): the isotropic fit sees
        // the same law to within their 2e-5 E.
        assert!((t.youngs_modulus - 0.9).abs() < 1e-3, "{t:?}");
        assert!((t.poisson_ratio - 0.3).abs() < 1e-3);
        assert!((t.peak_stress - 0.06).abs() < 1e-3);
        assert!((t.lateral_stress - 2e-5).abs() < 1e-12);
        assert!(t.localised);
        // Work = area under the curve (× A/A_end): ½·0.06·0.1 = 3e-3, scaled by the
        // cross-section ratio, which lies within 10% of 1 here.
        let w = t.work_of_fracture.unwrap();
        assert!((w - 3e-3).abs() < 4e-4, "{w}");
    }

    #[test]
    fn isotropic_fit_sees_through_a_lateral_stress() {
        // E = 0.5, ν = 0.3 with a lateral stress that lags: σ_yy = σ_zz = 0.2 σ_xx.
        let (e, nu) = (0.5, 0.3);
        let samples: Vec<StrainSample> = (0..50)
            .map(|k| {
                let sx = 1e-3 * k as f64;
                let sl = 0.2 * sx;
                let ex = (sx - nu * 2.0 * sl) / e;
                let el = (sl - nu * (sx + sl)) / e;
                StrainSample {
                    step: k,
                    time: 0.0,
                    lengths: [1.0; 3],
                    strain: [ex, el, el],
                    stress: [[sx, 0.0, 0.0], [0.0, sl, 0.0], [0.0, 0.0, sl]],
                    kinetic_energy: 0.0,
                }
            })
            .collect();
        let (fe, fnu) = isotropic_fit(&samples).unwrap();
        assert!(
            (fe - e).abs() < 1e-9 && (fnu - nu).abs() < 1e-9,
            "{fe} {fnu}"
        );
        // The apparent ratio −ε_lat/ε_xx is biased by the lateral stress.
        let apparent = -samples[49].strain[1] / samples[49].strain[0];
        assert!((apparent - nu).abs() > 0.1, "{apparent}");
    }

    #[test]
    fn shear_of_a_synthetic_curve() {
        // τ = G γ with G = 0.35 up to γ = 0.2, then flat at 0.07.
        let samples: Vec<StrainSample> = (0..=200)
            .map(|k| {
                let e = k as f64 * 1e-3;
                let tau = (0.35 * 2.0 * e).min(0.07);
                StrainSample {
                    step: k,
                    time: k as f64,
                    lengths: [1.0; 3],
                    strain: [e, -e, 0.0],
                    stress: [[tau, 0.0, 0.0], [0.0, -tau, 0.0], [0.0, 0.0, 0.0]],
                    kinetic_energy: 0.0,
                }
            })
            .collect();
        let s = shear_properties(&samples, 0.05).unwrap();
        assert!((s.shear_modulus - 0.35).abs() < 1e-9, "{s:?}");
        assert!((s.peak_shear_stress - 0.07).abs() < 1e-12);
        assert!((s.residual_shear_stress - 0.07).abs() < 1e-12);
        assert!(s.mean_stress_at_peak.abs() < 1e-12);
    }

    #[test]
    fn no_load_is_an_error() {
        let mut flat = synthetic();
        for s in &mut flat {
            s.stress[0][0] = -1.0;
        }
        assert_eq!(tension_properties(&flat, 0.01), Err(CurveError::NoLoad));
    }
}
