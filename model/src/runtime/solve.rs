//! The solve behind every generated `accelerations`: `M q'' = -rest` by a Cholesky
//! factorization that rejects a mass matrix which is singular, not positive definite, or too
//! ill-conditioned for its solution to carry any digits.

use nalgebra::allocator::Allocator;
use nalgebra::{
    Cholesky, DMatrix, DVector, DefaultAllocator, Dim, OMatrix, OVector, SMatrix, SVector,
};

use super::ModelError;

/// Smallest accepted ratio of the smallest Cholesky pivot of `M` to its largest diagonal
/// entry (see [`solve_accelerations`]).
///
/// Why `1e-12`: every pivot `L_kk^2` of a symmetric positive definite `M` is at least its
/// smallest eigenvalue, and every diagonal entry at most its largest, so the ratio is at
/// least `1 / cond(M)`. A ratio below `1e-12` therefore proves `cond(M) > 1e12`, and a
/// backward-stable solve in `f64` (unit roundoff `1.1e-16`) then guarantees a relative
/// error of the accelerations no better than `cond(M) * 1.1e-16 > 1e-4`: fewer than four
/// correct digits, and none at all near a coordinate singularity (the spherical joints of
/// HeadNeck4 at a tilt of `1e-12` rad give `8e-26`). What it admits: any matrix with a ratio
/// of at least `1e-12`, i.e. the spherical models down to a tilt of about `1e-6` rad, where
/// the accelerations keep roughly four digits. The test is one-sided: the ratio only bounds
/// `1 / cond(M)` from above, so an accepted matrix is not proven well-conditioned; and the
/// diagonal entries carry the coordinates' units, so a model mixing metres and radians is
/// measured in those units.
pub const MASS_PIVOT_RATIO_MIN: f64 = 1e-12;

/// Solves `M q'' = -rest` for the accelerations `q''`.
///
/// Errors: [`ModelError::SingularMassMatrix`] when the Cholesky factorization fails (a pivot
/// `<= 0`, or a diagonal entry that is not positive), [`ModelError::IllConditionedMass`] when
/// the smallest pivot relative to the largest diagonal entry is below
/// [`MASS_PIVOT_RATIO_MIN`], and [`ModelError::NonFinite`] when the solution is not finite.
/// Generated models call it; it is public so that its rule is one function, documented and
/// tested here.
pub fn solve_accelerations<const N: usize>(
    m: SMatrix<f64, N, N>,
    rest: SVector<f64, N>,
) -> Result<SVector<f64, N>, ModelError> {
    solve_any(m, rest)
}

/// [`solve_accelerations`] for a model whose size is known at run time: the same rule, the
/// same factorization, the same errors. `m` must be square and `rest` as long as it is
/// (else [`ModelError::Invalid`]).
pub fn solve_accelerations_dyn(
    m: DMatrix<f64>,
    rest: DVector<f64>,
) -> Result<DVector<f64>, ModelError> {
    if !m.is_square() || m.nrows() != rest.len() {
        return Err(ModelError::Invalid(format!(
            "a {}x{} mass matrix with a rest of length {}",
            m.nrows(),
            m.ncols(),
            rest.len()
        )));
    }
    solve_any(m, rest)
}

/// The solve on a fixed or a dynamic dimension `D`: one body, so that both sizes follow the
/// one rule (and the fixed size computes exactly what it computed before).
fn solve_any<D: Dim>(
    m: OMatrix<f64, D, D>,
    rest: OVector<f64, D>,
) -> Result<OVector<f64, D>, ModelError>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let largest_diagonal = m.diagonal().max();
    if largest_diagonal.is_nan() || largest_diagonal <= 0.0 {
        return Err(ModelError::SingularMassMatrix);
    }
    let chol = Cholesky::new(m).ok_or(ModelError::SingularMassMatrix)?;
    let smallest_pivot = chol.l_dirty().diagonal().map(|l| l * l).min();
    let ratio = smallest_pivot / largest_diagonal;
    if ratio.is_nan() || ratio < MASS_PIVOT_RATIO_MIN {
        return Err(ModelError::IllConditionedMass {
            ratio,
            threshold: MASS_PIVOT_RATIO_MIN,
        });
    }
    let a = chol.solve(&(-rest));
    if !a.iter().all(|v| v.is_finite()) {
        return Err(ModelError::NonFinite("the accelerations"));
    }
    Ok(a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Vector2};

    /// `diag(1, eps)`: its pivots are its diagonal, so the ratio is `eps`.
    fn diagonal(eps: f64) -> Matrix2<f64> {
        Matrix2::new(1.0, 0.0, 0.0, eps)
    }

    /// The dynamic solve is the fixed-size one, bit for bit, errors included.
    #[test]
    fn the_dynamic_solve_is_the_fixed_one() {
        let m = nalgebra::Matrix3::new(4.0, 1.0, 0.5, 1.0, 3.0, 0.25, 0.5, 0.25, 2.0);
        let rest = nalgebra::Vector3::new(-1.0, 0.3, 2.0);
        let fixed = solve_accelerations(m, rest).unwrap();
        let dynamic = solve_accelerations_dyn(
            DMatrix::from_column_slice(3, 3, m.as_slice()),
            DVector::from_column_slice(rest.as_slice()),
        )
        .unwrap();
        assert_eq!(dynamic.as_slice(), fixed.as_slice());
        let e = solve_accelerations_dyn(DMatrix::from_element(2, 2, 0.0), DVector::zeros(2));
        assert_eq!(e, Err(ModelError::SingularMassMatrix));
        let e = solve_accelerations_dyn(DMatrix::identity(2, 2), DVector::zeros(3));
        assert!(matches!(e, Err(ModelError::Invalid(_))));
    }

    #[test]
    fn a_regular_matrix_is_solved() {
        let m = Matrix2::new(2.0, 1.0, 1.0, 2.0);
        let rest = Vector2::new(-3.0, -3.0);
        let a = solve_accelerations(m, rest).unwrap();
        assert!((m * a + rest).norm() < 1e-14, "{a}");
    }

    #[test]
    fn the_threshold_separates_ratios_either_side_of_it() {
        // Just above: admitted. Just below: rejected with the ratio.
        assert!(solve_accelerations(diagonal(2e-12), Vector2::new(1.0, 1.0)).is_ok());
        let e = solve_accelerations(diagonal(5e-13), Vector2::new(1.0, 1.0)).unwrap_err();
        match e {
            ModelError::IllConditionedMass { ratio, threshold } => {
                assert_eq!(threshold, MASS_PIVOT_RATIO_MIN);
                assert!((ratio - 5e-13).abs() < 1e-25, "{ratio}");
            }
            other => panic!("expected IllConditionedMass, got {other:?}"),
        }
    }

    #[test]
    fn the_ratio_is_relative_to_the_largest_diagonal_entry() {
        // Scaling M scales pivots and diagonal alike: the verdict does not change.
        let m = diagonal(5e-13) * 1e-20;
        assert!(matches!(
            solve_accelerations(m, Vector2::new(1.0, 1.0)),
            Err(ModelError::IllConditionedMass { .. })
        ));
        assert!(solve_accelerations(diagonal(2e-12) * 1e-20, Vector2::new(1.0, 1.0)).is_ok());
    }

    #[test]
    fn a_nearly_dependent_pair_is_caught_by_its_pivot_not_its_diagonal() {
        // Both diagonal entries are 1, the second pivot is 1 - (1 - d)^2 ~ 2d.
        let d = 1e-14;
        let m = Matrix2::new(1.0, 1.0 - d, 1.0 - d, 1.0);
        assert!(matches!(
            solve_accelerations(m, Vector2::new(1.0, 0.0)),
            Err(ModelError::IllConditionedMass { .. })
        ));
    }

    #[test]
    fn singular_indefinite_and_non_finite_matrices_are_singular() {
        let rest = Vector2::new(1.0, 1.0);
        for m in [
            Matrix2::zeros(),
            diagonal(0.0),
            diagonal(-1.0),
            Matrix2::new(1.0, 2.0, 2.0, 1.0),
            Matrix2::new(f64::NAN, 0.0, 0.0, 1.0),
        ] {
            assert_eq!(
                solve_accelerations(m, rest),
                Err(ModelError::SingularMassMatrix),
                "{m}"
            );
        }
    }

    #[test]
    fn a_non_finite_rest_gives_non_finite_accelerations() {
        let e = solve_accelerations(diagonal(1.0), Vector2::new(f64::INFINITY, 0.0));
        assert_eq!(e, Err(ModelError::NonFinite("the accelerations")));
    }
}
