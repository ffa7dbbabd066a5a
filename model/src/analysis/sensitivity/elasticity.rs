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
    use super::super::fixtures::*;
    use super::super::natural_frequency_sensitivities;
    use super::*;
    use crate::models::{HeadNeck4, HeadNeck6};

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

    /// The dynamic core gives the fixed-size entry point's bits on the natural frequencies of
    /// HeadNeck4 and HeadNeck6, and refuses sizes that do not agree.
    #[test]
    fn the_dynamic_core_is_the_fixed_size_entry_point() {
        fn check<M, const N: usize, const C: usize, const K: usize, const P: usize>(
            p: &M::Parameters,
            q0: &SVector<f64, N>,
        ) where
            M: crate::runtime::LinearSensitivity<N, C, K, P>,
        {
            let s = natural_frequency_sensitivities::<M, N, C, K, P>(p, q0).unwrap();
            let values: [f64; P] = parameter_values(p);
            let f = SVector::<f64, N>::from_column_slice(s.frequencies_hz.as_slice());
            let df = SMatrix::<f64, N, P>::from_column_slice(s.d_frequencies_hz.as_slice());
            let fixed = elasticities(&f, &df, &values).unwrap();
            let dynamic = elasticities_dyn(&s.frequencies_hz, &s.d_frequencies_hz, &values);
            assert_eq!(bits(&dynamic.unwrap()), bits(&fixed));
            assert_eq!(fixed.shape(), (N, P));
            let (f, df) = (&s.frequencies_hz, &s.d_frequencies_hz);
            assert!(elasticities_dyn(f, df, &values[1..]).is_err());
            assert!(elasticities_dyn(&f.rows(0, N - 1).into_owned(), df, &values).is_err());
        }
        let (p, q0) = head_neck4();
        check::<HeadNeck4, 4, 3, 6, P4>(&p, &q0);
        let (p, q0) = head_neck6();
        check::<HeadNeck6, 6, 3, 6, P6>(&p, &q0);
    }
}
