//! Elasticities (relative sensitivities) for reporting: `e = (p / f) df/dp`, the percentage
//! change of `f` per percent change of `p`. Dimensionless, so parameters of different units
//! can be ranked side by side (a tornado chart).

use nalgebra::{SMatrix, SVector};

use super::error::SensitivityError;
use crate::ParameterSet;

/// The values of the `P` parameters of a set, in declaration order (the columns of every
/// sensitivity matrix).
pub fn parameter_values<S: ParameterSet, const P: usize>(p: &S) -> [f64; P] {
    std::array::from_fn(|k| p.value(k).unwrap_or(f64::NAN))
}

/// `e_ik = p_k / f_i * df_i/dp_k` for `R` outputs `f` with derivatives `df` (row: output,
/// column: parameter). An output equal to zero has no elasticity
/// ([`SensitivityError::ZeroValue`]); a parameter equal to zero gives elasticity zero.
pub fn elasticities<const R: usize, const P: usize>(
    values: &SVector<f64, R>,
    derivatives: &SMatrix<f64, R, P>,
    parameters: &[f64; P],
) -> Result<SMatrix<f64, R, P>, SensitivityError> {
    if values.iter().any(|&v| v == 0.0 || !v.is_finite()) {
        return Err(SensitivityError::ZeroValue("an output"));
    }
    Ok(SMatrix::<f64, R, P>::from_fn(|i, k| {
        parameters[k] / values[i] * derivatives[(i, k)]
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `f = sqrt(k / m) / 2 pi` has elasticity 1/2 in `k` and -1/2 in `m` whatever the values.
    #[test]
    fn a_square_root_has_elasticity_one_half() {
        let (k, m): (f64, f64) = (700.0, 3.0);
        let f = (k / m).sqrt() / (2.0 * std::f64::consts::PI);
        let df = SMatrix::<f64, 1, 2>::new(f / (2.0 * k), -f / (2.0 * m));
        let e = elasticities(&SVector::<f64, 1>::new(f), &df, &[k, m]).unwrap();
        assert!((e[(0, 0)] - 0.5).abs() < 1e-15);
        assert!((e[(0, 1)] + 0.5).abs() < 1e-15);
        assert!(elasticities(&SVector::<f64, 1>::new(0.0), &df, &[k, m]).is_err());
    }
}
