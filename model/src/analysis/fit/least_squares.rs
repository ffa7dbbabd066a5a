//! The least-squares core: Levenberg-Marquardt on the weighted complex residuals
//! `w_k (H(p; w_k) - H_meas(f_k))` with a finite-difference Jacobian, and the asymptotic
//! standard errors from `s^2 (J^T J)^-1` at the solution.

use std::cell::Cell;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt, MinimizationReport};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};

use super::{check_options, Complex64, FitError, FitOptions, MeasuredFrf};

/// The result of [`fit_frequency_response`].
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyFit {
    /// The estimated parameters.
    pub params: Vec<f64>,
    /// Their standard errors, `sqrt(diag(covariance))`.
    pub std_errors: Vec<f64>,
    /// `s^2 (J^T J)^-1` at the solution (`p x p`).
    pub covariance: DMatrix<f64>,
    /// The correlation matrix of the estimates (unit diagonal).
    pub correlation: DMatrix<f64>,
    /// Weighted residual sum of squares at the solution.
    pub weighted_rss: f64,
    /// `s^2 = weighted_rss / dof`.
    pub residual_variance: f64,
    /// Degrees of freedom `2 n - p` (`n`: points with non-zero weight).
    pub dof: usize,
    /// RMS of the unweighted real and imaginary residuals over the points with non-zero
    /// weight, in the data's units.
    pub residual_rms: f64,
    /// `residual_rms` divided by the RMS of the data's real and imaginary parts (same points).
    pub relative_rms: f64,
    /// Outer Levenberg-Marquardt iterations (Jacobian evaluations).
    pub iterations: usize,
    /// Residual-vector evaluations counted by Levenberg-Marquardt (excluding the
    /// finite-difference Jacobian's).
    pub evaluations: usize,
    /// Levenberg-Marquardt's termination reason (a successful one).
    pub termination: String,
}

/// The least-squares problem handed to Levenberg-Marquardt.
struct FrfProblem<'a, F> {
    omega: Vec<f64>,
    data: &'a [Complex64],
    weights: &'a [f64],
    model: F,
    p: DVector<f64>,
    scale: Vec<f64>,
    fd_step: f64,
    jacobians: Cell<usize>,
}

impl<F: Fn(&[f64], f64) -> Complex64> FrfProblem<'_, F> {
    /// Weighted residuals at `p`; non-finite model values become `+inf` (LM then rejects the
    /// step and shrinks its trust region).
    fn residuals_at(&self, p: &[f64]) -> DVector<f64> {
        let mut r = DVector::zeros(2 * self.omega.len());
        for (k, (&w, &d)) in self.omega.iter().zip(self.data).enumerate() {
            let wk = self.weights[k];
            if wk == 0.0 {
                continue;
            }
            let e = ((self.model)(p, w) - d) * wk;
            r[2 * k] = if e.re.is_finite() {
                e.re
            } else {
                f64::INFINITY
            };
            r[2 * k + 1] = if e.im.is_finite() {
                e.im
            } else {
                f64::INFINITY
            };
        }
        r
    }

    /// Central-difference Jacobian (one-sided where a side is not finite); `None` if neither
    /// side is finite.
    fn jacobian_at(&self, p: &[f64]) -> Option<DMatrix<f64>> {
        let m = 2 * self.omega.len();
        let n = p.len();
        let base = self.residuals_at(p);
        if !base.iter().all(|v| v.is_finite()) {
            return None;
        }
        let mut j = DMatrix::zeros(m, n);
        let mut q = p.to_vec();
        for i in 0..n {
            let h = self.fd_step * p[i].abs().max(self.scale[i]);
            q[i] = p[i] + h;
            let plus = self.residuals_at(&q);
            q[i] = p[i] - h;
            let minus = self.residuals_at(&q);
            q[i] = p[i];
            let plus_ok = plus.iter().all(|v| v.is_finite());
            let minus_ok = minus.iter().all(|v| v.is_finite());
            let column = match (plus_ok, minus_ok) {
                (true, true) => (plus - minus) / (2.0 * h),
                (true, false) => (plus - &base) / h,
                (false, true) => (&base - minus) / h,
                (false, false) => return None,
            };
            j.set_column(i, &column);
        }
        Some(j)
    }
}

impl<F: Fn(&[f64], f64) -> Complex64> LeastSquaresProblem<f64, Dyn, Dyn> for FrfProblem<'_, F> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.p.copy_from(x);
    }

    fn params(&self) -> DVector<f64> {
        self.p.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        Some(self.residuals_at(self.p.as_slice()))
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobians.set(self.jacobians.get() + 1);
        self.jacobian_at(self.p.as_slice())
    }
}

impl<'a, F: Fn(&[f64], f64) -> Complex64> FrfProblem<'a, F> {
    /// The problem at the initial guess `p0`; the finite-difference scale of a parameter is
    /// `|p0_i|`, or 1 where `p0_i = 0`.
    fn new(data: &'a MeasuredFrf, weights: &'a [f64], model: F, p0: &[f64], fd_step: f64) -> Self {
        FrfProblem {
            omega: angular_frequencies(data),
            data: &data.value,
            weights,
            model,
            p: DVector::from_column_slice(p0),
            scale: p0
                .iter()
                .map(|v| if *v != 0.0 { v.abs() } else { 1.0 })
                .collect(),
            fd_step,
            jacobians: Cell::new(0),
        }
    }
}

/// `omega_k = 2 pi f_k` (rad/s).
fn angular_frequencies(data: &MeasuredFrf) -> Vec<f64> {
    data.frequency_hz
        .iter()
        .map(|f| 2.0 * std::f64::consts::PI * f)
        .collect()
}

/// Fits `model(params, omega)` (`omega` in rad/s) to `data` from the initial guess `p0` by
/// Levenberg-Marquardt, with a central-difference Jacobian, and returns the estimates with
/// their covariance.
///
/// The model may return NaN or infinity away from the solution (the step is rejected), but
/// not at `p0` ([`FitError::ModelEvaluation`]). Errors: invalid data or options, too few
/// points with non-zero weight ([`FitError::TooFewPoints`]: `2n - p >= 1` is needed for
/// `s^2`), non-convergence ([`FitError::NotConverged`], with LM's reason), and a singular or
/// near-singular `J^T J` at the solution ([`FitError::Unidentifiable`]: reciprocal condition
/// number of the column-scaled Jacobian below 1e-10, a parameter without effect, or a
/// solution that explains less than 1e-6 of the weighted data's sum of squares, e.g. a model
/// that ran away to a vanishing response).
pub fn fit_frequency_response<F>(
    data: &MeasuredFrf,
    model: F,
    p0: &[f64],
    options: &FitOptions,
) -> Result<FrequencyFit, FitError>
where
    F: Fn(&[f64], f64) -> Complex64,
{
    let (weights, used) = check_inputs(data, p0, options)?;
    let problem = FrfProblem::new(data, &weights, model, p0, options.fd_step);
    check_initial_guess(&problem, data, p0)?;
    let (problem, solution) = minimize(problem, options)?;
    let dof = 2 * used - p0.len();
    let weighted_rss = solution.residuals.norm_squared();
    let residual_variance = weighted_rss / dof as f64;
    let errors = standard_errors(&solution.jacobian, residual_variance, &solution.params)?;
    check_explains_data(data, &weights, weighted_rss, &solution.params)?;
    let (residual_rms, relative_rms) = unweighted_rms(&problem, &solution.params, used);
    let all_finite = errors
        .std_errors
        .iter()
        .chain(errors.covariance.iter())
        .chain([weighted_rss, residual_rms, relative_rms].iter())
        .all(|v| v.is_finite());
    if !all_finite {
        return Err(FitError::Unidentifiable(format!(
            "the covariance at {:?} is not finite",
            solution.params
        )));
    }
    Ok(FrequencyFit {
        params: solution.params,
        std_errors: errors.std_errors,
        covariance: errors.covariance,
        correlation: errors.correlation,
        weighted_rss,
        residual_variance,
        dof,
        residual_rms,
        relative_rms,
        iterations: solution.iterations,
        evaluations: solution.evaluations,
        termination: solution.termination,
    })
}

/// Checks the data, the options and the initial guess; returns the weights and the number of
/// points with non-zero weight.
fn check_inputs(
    data: &MeasuredFrf,
    p0: &[f64],
    options: &FitOptions,
) -> Result<(Vec<f64>, usize), FitError> {
    data.validate()?;
    let weights = check_options(options, data.len())?;
    let p = p0.len();
    if p == 0 {
        return Err(FitError::InvalidInput("no parameters to fit".into()));
    }
    if let Some((i, v)) = p0.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(FitError::InvalidInput(format!(
            "initial parameter {i} is {v}"
        )));
    }
    let used = weights.iter().filter(|w| **w > 0.0).count();
    // 2n real residuals must exceed the p parameters for s^2 = RSS / (2n - p).
    let required = p / 2 + 1;
    if used < required.max(1) {
        return Err(FitError::TooFewPoints {
            found: used,
            required,
        });
    }
    Ok((weights, used))
}

/// The model must be finite at `p0` at every point that counts: LM cannot start elsewhere.
fn check_initial_guess<F: Fn(&[f64], f64) -> Complex64>(
    problem: &FrfProblem<'_, F>,
    data: &MeasuredFrf,
    p0: &[f64],
) -> Result<(), FitError> {
    for (k, &w) in problem.omega.iter().enumerate() {
        if problem.weights[k] > 0.0 {
            let v = (problem.model)(p0, w);
            if !(v.re.is_finite() && v.im.is_finite()) {
                return Err(FitError::ModelEvaluation {
                    params: p0.to_vec(),
                    frequency_hz: data.frequency_hz[k],
                });
            }
        }
    }
    Ok(())
}

/// Where Levenberg-Marquardt stopped, checked to be a finite solution.
struct Solution {
    params: Vec<f64>,
    residuals: DVector<f64>,
    jacobian: DMatrix<f64>,
    iterations: usize,
    evaluations: usize,
    termination: String,
}

/// Runs Levenberg-Marquardt and checks that it converged to finite parameters, residuals and
/// Jacobian ([`FitError::NotConverged`] otherwise, with LM's reason).
fn minimize<'a, F: Fn(&[f64], f64) -> Complex64>(
    problem: FrfProblem<'a, F>,
    options: &FitOptions,
) -> Result<(FrfProblem<'a, F>, Solution), FitError> {
    let lm = LevenbergMarquardt::new()
        .with_ftol(options.tolerance)
        .with_xtol(options.tolerance)
        .with_gtol(options.tolerance)
        .with_patience(options.patience);
    let (problem, report) = lm.minimize(problem);
    let termination = format!("{:?}", report.termination);
    let params: Vec<f64> = problem.p.iter().copied().collect();
    let fail = |why: &str| not_converged(&report, &termination, why, &params);
    if !report.termination.was_successful() {
        return Err(fail(""));
    }
    if !params.iter().all(|v| v.is_finite()) {
        return Err(fail(", at non-finite parameters"));
    }
    let residuals = problem.residuals_at(&params);
    if !residuals.iter().all(|v| v.is_finite()) {
        return Err(fail(", with non-finite residuals at the solution"));
    }
    let jacobian = problem
        .jacobian_at(&params)
        .ok_or_else(|| fail(", with a non-finite Jacobian at the solution"))?;
    let iterations = problem.jacobians.get();
    let solution = Solution {
        params,
        residuals,
        jacobian,
        iterations,
        evaluations: report.number_of_evaluations,
        termination,
    };
    Ok((problem, solution))
}

fn not_converged(
    report: &MinimizationReport<f64>,
    termination: &str,
    why: &str,
    params: &[f64],
) -> FitError {
    FitError::NotConverged {
        termination: format!("{termination}{why}"),
        evaluations: report.number_of_evaluations,
        params: params.to_vec(),
    }
}

/// The covariance of the estimates and what follows from it.
struct StandardErrors {
    covariance: DMatrix<f64>,
    std_errors: Vec<f64>,
    correlation: DMatrix<f64>,
}

/// Covariance `s^2 (J^T J)^-1`, computed through the SVD `J D^-1 = U S V^T` of the
/// column-scaled Jacobian (`D = diag(|J_i|)`, so that parameters of different magnitude do
/// not spoil the conditioning): `(J^T J)^-1 = D^-1 V S^-2 V^T D^-1`. Standard errors are the
/// square roots of its diagonal; the correlation is `V S^-2 V^T` normalized to a unit
/// diagonal (the scaling cancels).
fn standard_errors(
    j: &DMatrix<f64>,
    residual_variance: f64,
    params: &[f64],
) -> Result<StandardErrors, FitError> {
    let p = j.ncols();
    let norms: Vec<f64> = (0..p).map(|i| j.column(i).norm()).collect();
    if let Some(i) = norms.iter().position(|n| *n <= 0.0 || n.is_nan()) {
        return Err(FitError::Unidentifiable(format!(
            "parameter {i} has no effect on the residuals at {params:?}"
        )));
    }
    let inv_scaled = inverse_scaled_normal_matrix(j, &norms, params)?;
    let covariance = DMatrix::from_fn(p, p, |a, b| {
        residual_variance * inv_scaled[(a, b)] / (norms[a] * norms[b])
    });
    let std_errors = (0..p).map(|i| covariance[(i, i)].max(0.0).sqrt()).collect();
    let correlation = DMatrix::from_fn(p, p, |a, b| {
        let d = (inv_scaled[(a, a)] * inv_scaled[(b, b)]).sqrt();
        if a == b {
            1.0
        } else if d > 0.0 {
            inv_scaled[(a, b)] / d
        } else {
            0.0
        }
    });
    Ok(StandardErrors {
        covariance,
        std_errors,
        correlation,
    })
}

/// `V S^-2 V^T = (D^-1 J^T J D^-1)^-1` from the SVD of `J D^-1`; [`FitError::Unidentifiable`]
/// when its reciprocal condition number `s_min / s_max` is at most 1e-10.
fn inverse_scaled_normal_matrix(
    j: &DMatrix<f64>,
    norms: &[f64],
    params: &[f64],
) -> Result<DMatrix<f64>, FitError> {
    let p = j.ncols();
    let mut js = j.clone();
    for (i, n) in norms.iter().enumerate() {
        js.column_mut(i).scale_mut(1.0 / n);
    }
    let svd = js.svd(false, true);
    let v_t = svd
        .v_t
        .ok_or_else(|| FitError::Unidentifiable("the SVD of the Jacobian failed".into()))?;
    let s = &svd.singular_values;
    let (smax, smin) = (s.max(), s.min());
    if smin.is_nan() || smin <= 1e-10 * smax {
        return Err(FitError::Unidentifiable(format!(
            "J^T J is singular to working precision at {params:?} (reciprocal condition \
             number of the scaled Jacobian {:.3e})",
            smin / smax
        )));
    }
    let mut inv_scaled = DMatrix::zeros(p, p);
    for k in 0..p {
        let vk = v_t.row(k).transpose();
        inv_scaled += &vk * vk.transpose() / (s[k] * s[k]);
    }
    Ok(inv_scaled)
}

/// A solution whose weighted residual sum of squares is not below `(1 - 1e-6)` times that of
/// a zero response explains nothing: the model ran away to a vanishing response.
fn check_explains_data(
    data: &MeasuredFrf,
    weights: &[f64],
    weighted_rss: f64,
    params: &[f64],
) -> Result<(), FitError> {
    let weighted_data_ss: f64 = data
        .value
        .iter()
        .zip(weights)
        .map(|(d, w)| d.norm_sqr() * w * w)
        .sum();
    if weighted_rss >= (1.0 - 1e-6) * weighted_data_ss {
        return Err(FitError::Unidentifiable(format!(
            "the fitted model explains none of the data (residual sum of squares {:.6e} vs \
             {:.6e} for a zero response) at {params:?}: it has run away to a vanishing response",
            weighted_rss, weighted_data_ss
        )));
    }
    Ok(())
}

/// RMS of the unweighted real and imaginary residuals over the `used` points with non-zero
/// weight, and that RMS relative to the data's (0 for all-zero data).
fn unweighted_rms<F: Fn(&[f64], f64) -> Complex64>(
    problem: &FrfProblem<'_, F>,
    params: &[f64],
    used: usize,
) -> (f64, f64) {
    let mut rss = 0.0;
    let mut data_ss = 0.0;
    for (k, &w) in problem.omega.iter().enumerate() {
        if problem.weights[k] > 0.0 {
            let d = problem.data[k];
            rss += ((problem.model)(params, w) - d).norm_sqr();
            data_ss += d.norm_sqr();
        }
    }
    let residual_rms = (rss / (2 * used) as f64).sqrt();
    let data_rms = (data_ss / (2 * used) as f64).sqrt();
    let relative_rms = if data_rms > 0.0 {
        residual_rms / data_rms
    } else {
        0.0
    };
    (residual_rms, relative_rms)
}
