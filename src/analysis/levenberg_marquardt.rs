//! Small fixed-size Levenberg–Marquardt least-squares solver for 1-D curve
//! fits `ρ ≈ f(p; y)` with an analytic Jacobian. Used by the Gaussian dip
//! fit; not public API.
//!
//! Marquardt's variant: solve `(JᵀJ + λ·diag JᵀJ) δ = −Jᵀr` (diagonal
//! floored at 1e-12 × its maximum so a vanishing column stays solvable),
//! accept the step if the cost Σr² decreases (λ ÷ 10, floor 1e-15), else
//! λ × 10 and retry. Converged after an accepted step when every
//! `|δ_k| ≤ step_tolerance · scale_k`, or when the relative cost decrease
//! is ≤ `cost_tolerance`; also when no λ up to 1e16 lowers the cost (the
//! current point is a minimum to round-off).

use super::linalg::solve_in_place;

/// Stopping rules (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LmOptions {
    pub max_iterations: usize,
    pub step_tolerance: f64,
    pub cost_tolerance: f64,
}

/// Parameters at convergence, their cost Σr² and the number of accepted
/// steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LmSolution<const P: usize> {
    pub params: [f64; P],
    pub cost: f64,
    pub iterations: usize,
}

/// Σ (f(p; y) − ρ)² over the points.
pub(crate) fn sum_squares<const P: usize, F>(pts: &[(f64, f64)], p: &[f64; P], model: &F) -> f64
where
    F: Fn(&[f64; P], f64) -> (f64, [f64; P]),
{
    pts.iter()
        .map(|&(y, rho)| {
            let d = model(p, y).0 - rho;
            d * d
        })
        .sum()
}

/// JᵀJ (row-major P×P, written into `jtj`) and Jᵀr at `p`.
pub(crate) fn normal_equations<const P: usize, F>(
    pts: &[(f64, f64)],
    p: &[f64; P],
    model: &F,
    jtj: &mut [f64],
) -> [f64; P]
where
    F: Fn(&[f64; P], f64) -> (f64, [f64; P]),
{
    jtj.fill(0.0);
    let mut jtr = [0.0; P];
    for &(y, rho) in pts {
        let (f, j) = model(p, y);
        let r = f - rho;
        for k in 0..P {
            jtr[k] += j[k] * r;
            for l in 0..P {
                jtj[k * P + l] += j[k] * j[l];
            }
        }
    }
    jtr
}

/// Diagonal element `k` of (JᵀJ)⁻¹ at `p` (multiply by the residual
/// variance for the parameter variance); `None` if JᵀJ is singular.
pub(crate) fn inverse_diagonal<const P: usize, F>(
    pts: &[(f64, f64)],
    p: &[f64; P],
    model: &F,
    k: usize,
) -> Option<f64>
where
    F: Fn(&[f64; P], f64) -> (f64, [f64; P]),
{
    let mut jtj = vec![0.0; P * P];
    normal_equations(pts, p, model, &mut jtj);
    let mut e = [0.0; P];
    *e.get_mut(k)? = 1.0;
    solve_in_place(&mut jtj, &mut e, P).then_some(e[k])
}

/// Minimises Σ (f(p; y_i) − ρ_i)² from `p0`. `model(p, y)` returns the
/// value and the gradient ∂f/∂p; `scale` gives the magnitude each
/// parameter's step is compared with. `None` when the iteration limit is
/// reached or the parameters become non-finite.
pub(crate) fn levenberg_marquardt<const P: usize, F>(
    pts: &[(f64, f64)],
    p0: [f64; P],
    scale: [f64; P],
    model: F,
    opts: &LmOptions,
) -> Option<LmSolution<P>>
where
    F: Fn(&[f64; P], f64) -> (f64, [f64; P]),
{
    let mut p = p0;
    let mut c = sum_squares(pts, &p, &model);
    if !c.is_finite() {
        return None;
    }
    let mut lambda = 1e-3;
    let mut jtj = vec![0.0; P * P];
    let mut a = vec![0.0; P * P];
    for iterations in 0..opts.max_iterations {
        let jtr = normal_equations(pts, &p, &model, &mut jtj);
        let dmax = (0..P).fold(0.0_f64, |m, k| m.max(jtj[k * (P + 1)]));
        let (step, c_new) = loop {
            if lambda > 1e16 {
                return Some(LmSolution {
                    params: p,
                    cost: c,
                    iterations,
                });
            }
            a.copy_from_slice(&jtj);
            for k in 0..P {
                a[k * (P + 1)] += lambda * jtj[k * (P + 1)].max(1e-12 * dmax);
            }
            let mut d = jtr.map(|g| -g);
            if solve_in_place(&mut a, &mut d, P) {
                let mut trial = p;
                for (t, dk) in trial.iter_mut().zip(&d) {
                    *t += dk;
                }
                let ct = sum_squares(pts, &trial, &model);
                if ct.is_finite() && ct < c {
                    lambda = (lambda * 0.1).max(1e-15);
                    break (d, ct);
                }
            }
            lambda *= 10.0;
        };
        for (pk, dk) in p.iter_mut().zip(&step) {
            *pk += dk;
        }
        if !p.iter().all(|x| x.is_finite()) {
            return None;
        }
        let small_step = step
            .iter()
            .zip(&scale)
            .all(|(d, s)| d.abs() <= opts.step_tolerance * s);
        let small_gain = c - c_new <= opts.cost_tolerance * c;
        c = c_new;
        if small_step || small_gain {
            return Some(LmSolution {
                params: p,
                cost: c,
                iterations: iterations + 1,
            });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const OPTS: LmOptions = LmOptions {
        max_iterations: 100,
        step_tolerance: 1e-12,
        cost_tolerance: 1e-15,
    };

    #[test]
    fn fits_exponential_decay() {
        // Noise-free ρ = 2·exp(−3y): the minimum has zero cost, so the
        // parameters are recovered to the solver's relative step tolerance
        // amplified by conditioning; 1e-8 is comfortably loose.
        let pts: Vec<(f64, f64)> = (0..30)
            .map(|i| {
                let y = i as f64 / 29.0;
                (y, 2.0 * (-3.0 * y).exp())
            })
            .collect();
        let model = |p: &[f64; 2], y: f64| {
            let e = (-p[1] * y).exp();
            (p[0] * e, [e, -p[0] * y * e])
        };
        let sol = levenberg_marquardt(&pts, [1.0, 1.0], [1.0, 1.0], model, &OPTS).expect("fit");
        assert!((sol.params[0] - 2.0).abs() < 1e-8);
        assert!((sol.params[1] - 3.0).abs() < 1e-8);
        assert!(sol.cost < 1e-20);
    }

    #[test]
    fn linear_fit_covariance() {
        // ρ = a + b·y on y = 0..4: (JᵀJ)⁻¹_00 = Σy²/(nΣy² − (Σy)²) = 30/50.
        let pts: Vec<(f64, f64)> = (0..5).map(|i| (i as f64, 1.0 + 0.5 * i as f64)).collect();
        let model = |p: &[f64; 2], y: f64| (p[0] + p[1] * y, [1.0, y]);
        let sol = levenberg_marquardt(&pts, [0.0, 0.0], [1.0, 1.0], model, &OPTS).expect("fit");
        assert!((sol.params[0] - 1.0).abs() < 1e-10);
        let v = inverse_diagonal(&pts, &sol.params, &model, 0).expect("regular");
        assert!((v - 0.6).abs() < 1e-12);
        assert_eq!(inverse_diagonal(&pts, &sol.params, &model, 7), None);
    }

    #[test]
    fn iteration_limit_is_reported() {
        let pts: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, (i * i) as f64)).collect();
        let model = |p: &[f64; 1], y: f64| ((p[0] * y).sin(), [y * (p[0] * y).cos()]);
        let opts = LmOptions {
            max_iterations: 1,
            ..OPTS
        };
        assert!(levenberg_marquardt(&pts, [0.3], [1.0], model, &opts).is_none());
    }
}
