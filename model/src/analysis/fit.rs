//! Fitting spring and damping constants to a measured frequency response.
//!
//! A measured frequency response `H_meas(f_k)` (complex, one value per frequency, read from a
//! CSV file by [`read_frf_csv`]) is matched by a model response `H(p; w)` by nonlinear least
//! squares (Levenberg-Marquardt, the `levenberg-marquardt` crate): the residuals are the real
//! and imaginary parts of `w_k (H(p; w_k) - H_meas(f_k))`, `2n` of them for `n` frequencies,
//! with optional per-frequency weights `w_k`.
//!
//! * [`fit_frequency_response`] is the generic core: any model given as a closure
//!   `model(params, omega) -> H`, any number of parameters, a finite-difference Jacobian.
//!
//! The thesis's 1-DOF fit built on it is `thesis::fit`.
//!
//! Uncertainties are the usual asymptotic standard errors: the covariance is
//! `s^2 (J^T J)^-1` at the solution, `J` the (weighted) Jacobian of the residuals and
//! `s^2 = RSS / (2n - p)`. They assume the model is right and the errors independent with
//! equal variance (after weighting); when the model is structurally wrong (fitting a 1-DOF
//! model to a multi-DOF system) they describe the scatter of the estimate, not its bias.
//!
//! Bad input and failures are typed errors ([`FitError`]): malformed CSV (naming the line),
//! non-convergence (with the optimizer's termination reason), parameters the data cannot
//! identify, and non-physical estimates (a spring below the gravitational stability threshold,
//! negative damping). Nothing here panics or returns NaN.

use std::cell::Cell;
use std::fmt;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};

use crate::ModelError;

/// A complex number of `f64` (nalgebra's re-export of `num_complex::Complex64`).
pub type Complex64 = nalgebra::Complex<f64>;

/// The CSV header [`read_frf_csv`] requires (case-insensitive, spaces around names allowed).
pub const CSV_HEADER: [&str; 3] = ["frequency_hz", "real", "imag"];

/// The fewest frequencies a measured response may have.
pub const MIN_POINTS: usize = 3;

/// Why reading data or fitting failed.
#[derive(Debug, Clone, PartialEq)]
pub enum FitError {
    /// The CSV text has no header line (it is empty, or only comments and blank lines).
    MissingHeader,
    /// The first non-comment line is not `frequency_hz,real,imag`.
    BadHeader {
        /// 1-based line number.
        line: usize,
        /// The line as found.
        found: String,
    },
    /// A data row does not have three numeric fields.
    MalformedRow {
        /// 1-based line number.
        line: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// A value is NaN or infinite.
    NonFiniteValue {
        /// 1-based line number (for data built in code: the 0-based point index).
        line: usize,
        /// The column (`frequency_hz`, `real` or `imag`).
        column: &'static str,
    },
    /// A frequency is zero or negative.
    NonPositiveFrequency {
        /// 1-based line number (for data built in code: the 0-based point index).
        line: usize,
        /// The frequency, Hz.
        value: f64,
    },
    /// A frequency is not larger than the one before it.
    NonIncreasingFrequency {
        /// 1-based line number (for data built in code: the 0-based point index).
        line: usize,
        /// The previous frequency, Hz.
        previous: f64,
        /// This frequency, Hz.
        value: f64,
    },
    /// Fewer data points than a fit needs.
    TooFewPoints {
        /// Points found (with non-zero weight, for a fit).
        found: usize,
        /// Points needed.
        required: usize,
    },
    /// Inconsistent data built in code (e.g. different numbers of frequencies and values).
    InvalidData(String),
    /// An invalid argument: initial guess, weights, options, channel index.
    InvalidInput(String),
    /// The model parameters of the case are rejected by the model.
    Model(ModelError),
    /// The model returned NaN or infinity at the initial guess.
    ModelEvaluation {
        /// The parameters.
        params: Vec<f64>,
        /// The frequency, Hz.
        frequency_hz: f64,
    },
    /// Levenberg-Marquardt stopped without meeting its convergence criteria.
    NotConverged {
        /// The optimizer's termination reason.
        termination: String,
        /// Residual evaluations used.
        evaluations: usize,
        /// The parameters where it stopped.
        params: Vec<f64>,
    },
    /// The data do not determine the parameters (singular or near-singular `J^T J`).
    Unidentifiable(String),
    /// The estimate is outside the physical range.
    NonPhysical {
        /// Parameter name.
        parameter: &'static str,
        /// Its estimate.
        value: f64,
        /// The bound it violates.
        bound: f64,
        /// Why the bound matters.
        reason: String,
    },
}

impl fmt::Display for FitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FitError::MissingHeader => write!(
                f,
                "the CSV has no header line (expected `{}`)",
                CSV_HEADER.join(",")
            ),
            FitError::BadHeader { line, found } => write!(
                f,
                "line {line}: expected the header `{}`, found `{found}`",
                CSV_HEADER.join(",")
            ),
            FitError::MalformedRow { line, reason } => write!(f, "line {line}: {reason}"),
            FitError::NonFiniteValue { line, column } => {
                write!(f, "line {line}: `{column}` is NaN or infinite")
            }
            FitError::NonPositiveFrequency { line, value } => {
                write!(f, "line {line}: frequency {value} Hz is not positive")
            }
            FitError::NonIncreasingFrequency {
                line,
                previous,
                value,
            } => write!(
                f,
                "line {line}: frequency {value} Hz does not increase (previous {previous} Hz)"
            ),
            FitError::TooFewPoints { found, required } => {
                write!(f, "{found} data points, at least {required} are needed")
            }
            FitError::InvalidData(s) => write!(f, "invalid data: {s}"),
            FitError::InvalidInput(s) => write!(f, "invalid input: {s}"),
            FitError::Model(e) => write!(f, "{e}"),
            FitError::ModelEvaluation {
                params,
                frequency_hz,
            } => write!(
                f,
                "the model is NaN or infinite at the initial guess {params:?}, {frequency_hz} Hz"
            ),
            FitError::NotConverged {
                termination,
                evaluations,
                params,
            } => write!(
                f,
                "the fit did not converge: {termination} after {evaluations} evaluations \
                 (stopped at {params:?})"
            ),
            FitError::Unidentifiable(s) => write!(f, "the parameters are not identifiable: {s}"),
            FitError::NonPhysical {
                parameter,
                value,
                bound,
                reason,
            } => write!(
                f,
                "non-physical estimate `{parameter}` = {value:.6e} (bound {bound:.6e}): {reason}"
            ),
        }
    }
}

impl std::error::Error for FitError {}

impl From<ModelError> for FitError {
    fn from(e: ModelError) -> Self {
        FitError::Model(e)
    }
}

/// A measured frequency response: one complex value per frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredFrf {
    /// Frequencies, Hz (positive, strictly increasing).
    pub frequency_hz: Vec<f64>,
    /// The response at each frequency (e.g. rad per m/s² of base acceleration).
    pub value: Vec<Complex64>,
}

impl MeasuredFrf {
    /// Checked construction (see [`MeasuredFrf::validate`]).
    pub fn new(frequency_hz: Vec<f64>, value: Vec<Complex64>) -> Result<Self, FitError> {
        let d = MeasuredFrf {
            frequency_hz,
            value,
        };
        d.validate()?;
        Ok(d)
    }

    /// Number of frequencies.
    pub fn len(&self) -> usize {
        self.frequency_hz.len()
    }

    /// Whether there are no frequencies.
    pub fn is_empty(&self) -> bool {
        self.frequency_hz.is_empty()
    }

    /// Checks equal lengths, at least [`MIN_POINTS`] points, finite values and positive,
    /// strictly increasing frequencies. The `line` of an error is the 0-based point index.
    pub fn validate(&self) -> Result<(), FitError> {
        if self.frequency_hz.len() != self.value.len() {
            return Err(FitError::InvalidData(format!(
                "{} frequencies but {} values",
                self.frequency_hz.len(),
                self.value.len()
            )));
        }
        let mut previous: Option<f64> = None;
        for (k, (&f, v)) in self.frequency_hz.iter().zip(&self.value).enumerate() {
            check_point(k, f, v.re, v.im, previous)?;
            previous = Some(f);
        }
        if self.len() < MIN_POINTS {
            return Err(FitError::TooFewPoints {
                found: self.len(),
                required: MIN_POINTS,
            });
        }
        Ok(())
    }

    /// The data as CSV in the format [`read_frf_csv`] reads: each line of `comment` as a `# `
    /// comment, the header, then one row per frequency (shortest round-trip number format).
    pub fn to_csv(&self, comment: &str) -> String {
        let mut s = String::new();
        for line in comment.lines() {
            if line.is_empty() {
                s.push_str("#\n");
            } else {
                s.push_str("# ");
                s.push_str(line);
                s.push('\n');
            }
        }
        s.push_str(&CSV_HEADER.join(","));
        s.push('\n');
        for (f, v) in self.frequency_hz.iter().zip(&self.value) {
            s.push_str(&format!("{f},{:e},{:e}\n", v.re, v.im));
        }
        s
    }
}

/// The checks shared by the CSV reader and [`MeasuredFrf::validate`].
fn check_point(
    line: usize,
    f: f64,
    re: f64,
    im: f64,
    previous: Option<f64>,
) -> Result<(), FitError> {
    for (value, column) in [(f, CSV_HEADER[0]), (re, CSV_HEADER[1]), (im, CSV_HEADER[2])] {
        if !value.is_finite() {
            return Err(FitError::NonFiniteValue { line, column });
        }
    }
    if f <= 0.0 {
        return Err(FitError::NonPositiveFrequency { line, value: f });
    }
    if let Some(previous) = previous {
        if f <= previous {
            return Err(FitError::NonIncreasingFrequency {
                line,
                previous,
                value: f,
            });
        }
    }
    Ok(())
}

/// Reads a measured frequency response from CSV text with the columns
/// `frequency_hz,real,imag`.
///
/// Format: a header line `frequency_hz,real,imag` (case-insensitive, spaces around the names
/// allowed) before the first data row; lines whose first non-blank character is `#` are
/// comments and blank lines are skipped, anywhere; each data row has exactly three
/// comma-separated numbers (Rust's `f64` syntax, e.g. `1.5`, `-2e-3`; spaces around them
/// allowed); `\r\n` line endings are accepted. Frequencies must be positive and strictly
/// increasing, every value finite, and there must be at least [`MIN_POINTS`] rows. Errors name
/// the 1-based line.
pub fn read_frf_csv(text: &str) -> Result<MeasuredFrf, FitError> {
    let mut header_seen = false;
    let mut frequency_hz = Vec::new();
    let mut value = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let content = raw.trim();
        if content.is_empty() || content.starts_with('#') {
            continue;
        }
        if !header_seen {
            let names: Vec<String> = content
                .split(',')
                .map(|s| s.trim().to_ascii_lowercase())
                .collect();
            if names != CSV_HEADER {
                return Err(FitError::BadHeader {
                    line,
                    found: content.to_string(),
                });
            }
            header_seen = true;
            continue;
        }
        let fields: Vec<&str> = content.split(',').map(str::trim).collect();
        if fields.len() != CSV_HEADER.len() {
            return Err(FitError::MalformedRow {
                line,
                reason: format!(
                    "expected {} comma-separated fields ({}), found {}",
                    CSV_HEADER.len(),
                    CSV_HEADER.join(","),
                    fields.len()
                ),
            });
        }
        let mut numbers = [0.0; 3];
        for (i, field) in fields.iter().enumerate() {
            numbers[i] = field.parse::<f64>().map_err(|_| FitError::MalformedRow {
                line,
                reason: format!("`{}`: cannot read `{field}` as a number", CSV_HEADER[i]),
            })?;
        }
        let [f, re, im] = numbers;
        check_point(line, f, re, im, frequency_hz.last().copied())?;
        frequency_hz.push(f);
        value.push(Complex64::new(re, im));
    }
    if !header_seen {
        return Err(FitError::MissingHeader);
    }
    if frequency_hz.len() < MIN_POINTS {
        return Err(FitError::TooFewPoints {
            found: frequency_hz.len(),
            required: MIN_POINTS,
        });
    }
    Ok(MeasuredFrf {
        frequency_hz,
        value,
    })
}

/// Settings of a fit.
#[derive(Debug, Clone, PartialEq)]
pub struct FitOptions {
    /// Per-frequency weights (`>= 0`, finite, one per data point), applied to the real and the
    /// imaginary residual alike; `None` weighs every point equally. A zero weight drops a
    /// point (e.g. to fit a frequency band). [`inverse_magnitude_weights`] gives a relative
    /// (log-like) fit.
    pub weights: Option<Vec<f64>>,
    /// Levenberg-Marquardt's budget: at most `patience * (p + 1)` residual evaluations.
    pub patience: usize,
    /// Relative tolerance for the change in the objective (`ftol`), in the parameters
    /// (`xtol`) and for the gradient's orthogonality (`gtol`).
    pub tolerance: f64,
    /// Relative step of the central-difference Jacobian: parameter `i` is stepped by
    /// `fd_step * max(|p_i|, |p0_i|)` (or `fd_step` where both are zero).
    pub fd_step: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            weights: None,
            patience: 200,
            tolerance: 1e-12,
            fd_step: f64::EPSILON.cbrt(),
        }
    }
}

/// Weights `1 / |H_meas|`, so that every frequency counts by its relative error (the response
/// spans decades; unweighted, the largest values dominate). Points with `|H_meas| = 0` get
/// the weight of the smallest non-zero magnitude.
pub fn inverse_magnitude_weights(data: &MeasuredFrf) -> Vec<f64> {
    let smallest = data
        .value
        .iter()
        .map(|v| v.norm())
        .filter(|m| *m > 0.0)
        .fold(f64::INFINITY, f64::min);
    data.value
        .iter()
        .map(|v| {
            let m = v.norm();
            if m > 0.0 {
                1.0 / m
            } else if smallest.is_finite() {
                1.0 / smallest
            } else {
                1.0
            }
        })
        .collect()
}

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

/// Checks fit options against `n` data points and returns the weights (uniform when none
/// are given).
pub fn check_options(options: &FitOptions, n: usize) -> Result<Vec<f64>, FitError> {
    if options.patience == 0 {
        return Err(FitError::InvalidInput("patience must be at least 1".into()));
    }
    if !(options.tolerance.is_finite() && options.tolerance > 0.0) {
        return Err(FitError::InvalidInput(format!(
            "the tolerance must be positive and finite, got {}",
            options.tolerance
        )));
    }
    if !(options.fd_step.is_finite() && options.fd_step > 0.0 && options.fd_step < 0.1) {
        return Err(FitError::InvalidInput(format!(
            "the finite-difference step must be in (0, 0.1), got {}",
            options.fd_step
        )));
    }
    match &options.weights {
        None => Ok(vec![1.0; n]),
        Some(w) => {
            if w.len() != n {
                return Err(FitError::InvalidInput(format!(
                    "{} weights for {n} data points",
                    w.len()
                )));
            }
            if let Some((k, v)) = w
                .iter()
                .enumerate()
                .find(|(_, v)| !(v.is_finite() && **v >= 0.0))
            {
                return Err(FitError::InvalidInput(format!(
                    "weight {k} is {v}; weights must be finite and >= 0"
                )));
            }
            Ok(w.clone())
        }
    }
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
    let omega: Vec<f64> = data
        .frequency_hz
        .iter()
        .map(|f| 2.0 * std::f64::consts::PI * f)
        .collect();
    for (k, &w) in omega.iter().enumerate() {
        if weights[k] > 0.0 {
            let v = model(p0, w);
            if !(v.re.is_finite() && v.im.is_finite()) {
                return Err(FitError::ModelEvaluation {
                    params: p0.to_vec(),
                    frequency_hz: data.frequency_hz[k],
                });
            }
        }
    }
    let problem = FrfProblem {
        omega,
        data: &data.value,
        weights: &weights,
        model,
        p: DVector::from_column_slice(p0),
        scale: p0
            .iter()
            .map(|v| if *v != 0.0 { v.abs() } else { 1.0 })
            .collect(),
        fd_step: options.fd_step,
        jacobians: Cell::new(0),
    };
    let lm = LevenbergMarquardt::new()
        .with_ftol(options.tolerance)
        .with_xtol(options.tolerance)
        .with_gtol(options.tolerance)
        .with_patience(options.patience);
    let (problem, report) = lm.minimize(problem);
    let termination = format!("{:?}", report.termination);
    let params: Vec<f64> = problem.p.iter().copied().collect();
    let not_converged = |termination: String| FitError::NotConverged {
        termination,
        evaluations: report.number_of_evaluations,
        params: params.clone(),
    };
    if !report.termination.was_successful() {
        return Err(not_converged(termination));
    }
    if !params.iter().all(|v| v.is_finite()) {
        return Err(not_converged(format!(
            "{termination}, at non-finite parameters"
        )));
    }
    let r = problem.residuals_at(&params);
    if !r.iter().all(|v| v.is_finite()) {
        return Err(not_converged(format!(
            "{termination}, with non-finite residuals at the solution"
        )));
    }
    let j = problem.jacobian_at(&params).ok_or_else(|| {
        not_converged(format!(
            "{termination}, with a non-finite Jacobian at the solution"
        ))
    })?;
    let iterations = problem.jacobians.get();

    // Covariance s^2 (J^T J)^-1 through the SVD of the column-scaled Jacobian.
    let dof = 2 * used - p;
    let weighted_rss = r.norm_squared();
    let residual_variance = weighted_rss / dof as f64;
    let norms: Vec<f64> = (0..p).map(|i| j.column(i).norm()).collect();
    if let Some(i) = norms.iter().position(|n| *n <= 0.0 || n.is_nan()) {
        return Err(FitError::Unidentifiable(format!(
            "parameter {i} has no effect on the residuals at {params:?}"
        )));
    }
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
    let covariance = DMatrix::from_fn(p, p, |a, b| {
        residual_variance * inv_scaled[(a, b)] / (norms[a] * norms[b])
    });
    let std_errors: Vec<f64> = (0..p).map(|i| covariance[(i, i)].max(0.0).sqrt()).collect();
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

    let weighted_data_ss: f64 = data
        .value
        .iter()
        .zip(&weights)
        .map(|(d, w)| d.norm_sqr() * w * w)
        .sum();
    if weighted_rss >= (1.0 - 1e-6) * weighted_data_ss {
        return Err(FitError::Unidentifiable(format!(
            "the fitted model explains none of the data (residual sum of squares {:.6e} vs \
             {:.6e} for a zero response) at {params:?}: it has run away to a vanishing response",
            weighted_rss, weighted_data_ss
        )));
    }

    // Unweighted residual statistics over the points used.
    let mut rss = 0.0;
    let mut data_ss = 0.0;
    for (k, &w) in problem.omega.iter().enumerate() {
        if weights[k] > 0.0 {
            let d = data.value[k];
            rss += ((problem.model)(&params, w) - d).norm_sqr();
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
    let all_finite = std_errors
        .iter()
        .chain(covariance.iter())
        .chain([weighted_rss, residual_rms, relative_rms].iter())
        .all(|v| v.is_finite());
    if !all_finite {
        return Err(FitError::Unidentifiable(format!(
            "the covariance at {params:?} is not finite"
        )));
    }
    Ok(FrequencyFit {
        params,
        std_errors,
        covariance,
        correlation,
        weighted_rss,
        residual_variance,
        dof,
        residual_rms,
        relative_rms,
        iterations,
        evaluations: report.number_of_evaluations,
        termination,
    })
}

/// Weights selecting the band `lo_hz <= f <= hi_hz` (1 inside, 0 outside).
pub fn band_weights(data: &MeasuredFrf, lo_hz: f64, hi_hz: f64) -> Vec<f64> {
    data.frequency_hz
        .iter()
        .map(|f| {
            if (lo_hz..=hi_hz).contains(f) {
                1.0
            } else {
                0.0
            }
        })
        .collect()
}
