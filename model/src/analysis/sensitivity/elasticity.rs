//! Elasticities (relative sensitivities) for reporting: `e = (p / f) df/dp`, the percentage
//! change of `f` per percent change of `p`. Dimensionless, so parameters of different units
//! can be ranked side by side (a tornado chart).

use nalgebra::{DMatrix, DVector, SMatrix, SVector};

use super::error::SensitivityError;
use crate::analysis::AnalysisError;
use crate::ParameterSet;

/// The values of the `P` parameters of a set, in declaration order (the columns of every
/// sensitivity matrix).
pub fn parameter_values<S: ParameterSet, const P: usize>(p: &S) -> [f64; P] {
    std::array::from_fn(|k| p.value(k).unwrap_or(f64::NAN))
}

/// `e_ik = p_k / f_i * df_i/dp_k` for `r` outputs `f` with derivatives `df` (`r x p`; row:
/// output, column: parameter) and the `p` parameter values: an `r x p` matrix. An output
/// equal to zero has no elasticity ([`SensitivityError::ZeroValue`]); a parameter equal to
/// zero gives elasticity zero. Sizes that do not agree are an error.
pub fn elasticities_dyn(
    values: &DVector<f64>,
    derivatives: &DMatrix<f64>,
    parameters: &[f64],
) -> Result<DMatrix<f64>, SensitivityError> {
    let (r, p) = (values.len(), parameters.len());
    if derivatives.shape() != (r, p) {
        return Err(SensitivityError::Analysis(AnalysisError::Invalid(format!(
            "the derivatives are {}x{} for {r} outputs and {p} parameters",
            derivatives.nrows(),
            derivatives.ncols()
        ))));
    }
    if values.iter().any(|&v| v == 0.0 || !v.is_finite()) {
        return Err(SensitivityError::ZeroValue("an output"));
    }
    Ok(DMatrix::from_fn(r, p, |i, k| {
        parameters[k] / values[i] * derivatives[(i, k)]
    }))
}

/// [`elasticities_dyn`] of `R` outputs and `P` parameters held in fixed-size matrices.
pub fn elasticities<const R: usize, const P: usize>(
    values: &SVector<f64, R>,
    derivatives: &SMatrix<f64, R, P>,
    parameters: &[f64; P],
) -> Result<DMatrix<f64>, SensitivityError> {
    elasticities_dyn(
        &DVector::from_column_slice(values.as_slice()),
        &DMatrix::from_column_slice(R, P, derivatives.as_slice()),
        parameters,
    )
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

    /// The dynamic core gives the fixed-size entry point's bits, and refuses sizes that do
    /// not agree.
    #[test]
    fn the_dynamic_core_is_the_fixed_size_entry_point() {
        let f = SVector::<f64, 3>::new(1.7, 4.1, 9.3);
        let df = SMatrix::<f64, 3, 2>::new(0.01, -0.2, 0.3, 1.0 / 3.0, -0.05, 7.0);
        let p = [0.9, 210.0];
        let fixed = elasticities(&f, &df, &p).unwrap();
        let (fd, dfd) = (
            DVector::from_column_slice(f.as_slice()),
            DMatrix::from_column_slice(3, 2, df.as_slice()),
        );
        let dynamic = elasticities_dyn(&fd, &dfd, &p).unwrap();
        assert_eq!(format!("{dynamic:?}"), format!("{fixed:?}"));
        assert_eq!(dynamic.shape(), (3, 2));
        assert!(elasticities_dyn(&fd, &dfd, &p[..1]).is_err());
        assert!(elasticities_dyn(&fd.rows(0, 2).into_owned(), &dfd, &p).is_err());
    }
}
