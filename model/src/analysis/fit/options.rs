//! Settings of a fit and the per-frequency weights `w_k` of its residuals.

use super::{FitError, MeasuredFrf};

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
