//! One sample of a model: its natural frequencies, its stability margin, and optionally the
//! magnitudes of response curves on a frequency grid, written into the sample's row
//! ([`super::layout`]).
//!
//! **Natural frequencies** are those of [`crate::analysis::modal::undamped_modes`]
//! (`K0 phi = omega^2 M0 phi` reduced by the Cholesky factor of `M0`,
//! `L^-1 K0 L^-T v = omega^2 v`), computed allocation-free with
//! [`super::eigenvalues::symmetric_eigenvalues`].
//!
//! **The stability margin** is the signed frequency of the lowest undamped eigenvalue
//! `lambda_min = omega_min^2`: `sqrt(lambda_min) / 2 pi` Hz when it is positive (the lowest
//! natural frequency: how far the spring is from letting gravity buckle the posture), and
//! `-sqrt(-lambda_min) / 2 pi` Hz when it is negative (the divergence rate of the unstable
//! mode over `2 pi`). It is continuous through the stability boundary, where it is zero, and
//! is recorded for unstable samples too, so its bands show how much of a population is
//! unstable. A sample is unstable when `lambda_min <= 1e-12 max |lambda|`, the rule of
//! [`crate::analysis::stability::stability`].
//!
//! **Response curves** are the magnitudes of a coordinate's response to base acceleration,
//! rad/(m/s^2), or of an output's transmissibility, (m/s^2)/(m/s^2), from
//! [`crate::analysis::frf::frequency_response`] with the damping of a [`Damping`] choice.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, SVector};

use super::eigenvalues::symmetric_eigenvalues_in_place;
use super::outcome::{Failure, FailureReason};
use crate::analysis::frf::{frequency_response, frequency_response_dyn, Response};
use crate::analysis::modal::{damping_matrix, damping_matrix_dyn, Damping};
use crate::analysis::readable::readable;
use crate::dynamic::DynModel;
use crate::{Model, ParameterSet};

/// The response curves a sample computes.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseRequest {
    /// The frequency grid, Hz (positive, strictly increasing).
    pub grid_hz: Vec<f64>,
    /// The curves, in row order.
    pub curves: Vec<Response>,
}

/// The stability margin of a lowest undamped eigenvalue `lambda_min` (1/s^2), Hz (module
/// documentation).
pub fn stability_margin_hz(lambda_min: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    lambda_min.signum() * lambda_min.abs().sqrt() / two_pi
}

/// Evaluates model `M` with parameters `p` about `q0` into `row` (the natural frequencies,
/// the margin, then `response`'s curves with `damping`). `row` must hold
/// `N + 1 + curves * grid` numbers. On failure the margin is set when it was computed.
/// Allocation-free without response curves (the hot loop of a Monte Carlo of modes).
pub fn evaluate_sample<M, const N: usize, const C: usize, const K: usize>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
    response: Option<(&ResponseRequest, Damping)>,
    row: &mut [f64],
) -> Result<(), Failure>
where
    M: Model<N, C, K>,
{
    p.validate()
        .map_err(|e| Failure::new(FailureReason::NonPhysical, e))?;
    check_operating_point(q0.as_slice())?;
    let lin = M::linearize(p, q0);
    let mut a = [[0.0; N]; N];
    modes_into(&lin.m0, &lin.k0, a.as_flattened_mut(), row)?;
    let Some((request, damping)) = response else {
        return Ok(());
    };
    let failed = |e: crate::analysis::AnalysisError| Failure::new(FailureReason::AnalysisFailed, e);
    let c = damping_matrix(&lin.m0, &lin.c0, &lin.k0, damping).map_err(failed)?;
    let frf = frequency_response(&lin, &c, &request.grid_hz).map_err(failed)?;
    let t = needs_outputs(request).then(|| frf.transmissibility(&M::linearize_outputs(p, q0)));
    fill_curves(request, N, row, |curve, k| match (curve, &t) {
        (
            Response::Coordinate {
                coordinate,
                channel,
            },
            _,
        ) => frf.h[k][(coordinate, channel)].norm(),
        (Response::Transmissibility { output, channel }, Some(t)) => t[k][(output, channel)].norm(),
        (Response::Transmissibility { .. }, None) => f64::NAN,
    });
    Ok(())
}

/// [`evaluate_sample`] of any [`DynModel`]: parameters in declaration order, `q0` one value
/// per coordinate, `row` of `n + 1 + curves * grid` numbers. A curve naming a coordinate,
/// output or channel the model does not have is NaN.
pub fn evaluate_sample_dyn(
    model: &dyn DynModel,
    p: &[f64],
    q0: &[f64],
    response: Option<(&ResponseRequest, Damping)>,
    row: &mut [f64],
) -> Result<(), Failure> {
    model
        .validate(p)
        .map_err(|e| Failure::new(FailureReason::NonPhysical, e))?;
    check_operating_point(q0)?;
    let n = model.dof();
    let lin = model
        .linearize(p, q0)
        .map_err(|e| Failure::new(FailureReason::NonPhysical, e))?;
    let mut a = vec![0.0; n * n];
    modes_into(&lin.m0, &lin.k0, &mut a, row)?;
    let Some((request, damping)) = response else {
        return Ok(());
    };
    let failed = |e: crate::analysis::AnalysisError| Failure::new(FailureReason::AnalysisFailed, e);
    let c = damping_matrix_dyn(&lin.m0, &lin.c0, &lin.k0, damping).map_err(failed)?;
    let frf = frequency_response_dyn(&lin, &c, &request.grid_hz).map_err(failed)?;
    let t = if needs_outputs(request) {
        let out = model
            .linearize_outputs(p, q0)
            .map_err(|e| Failure::new(FailureReason::AnalysisFailed, e))?;
        frf.transmissibility(&out)
    } else {
        None
    };
    fill_curves(request, n, row, |curve, k| {
        let entry = match (curve, &t) {
            (
                Response::Coordinate {
                    coordinate,
                    channel,
                },
                _,
            ) => frf.h[k].get((coordinate, channel)),
            (Response::Transmissibility { output, channel }, Some(t)) => {
                t[k].get((output, channel))
            }
            (Response::Transmissibility { .. }, None) => None,
        };
        entry.map_or(f64::NAN, |z| z.norm())
    });
    Ok(())
}

fn check_operating_point(q0: &[f64]) -> Result<(), Failure> {
    if q0.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Failure::new(
            FailureReason::NonPhysical,
            "the operating point contains NaN or infinity",
        ))
    }
}

fn needs_outputs(request: &ResponseRequest) -> bool {
    request
        .curves
        .iter()
        .any(|c| matches!(c, Response::Transmissibility { .. }))
}

/// The modal part of a sample, on a fixed or a dynamic dimension `D` (one body for both): the
/// undamped eigenvalues of `(M0, K0)` by the Cholesky reduction and [`symmetric_eigenvalues_in_place`]
/// on the work space `a` (`n x n`), the margin into `row[n]` and the frequencies into
/// `row[..n]`.
fn modes_into<D: Dim>(
    m0: &OMatrix<f64, D, D>,
    k0: &OMatrix<f64, D, D>,
    a: &mut [f64],
    row: &mut [f64],
) -> Result<(), Failure>
where
    DefaultAllocator: Allocator<D, D>,
{
    let n = m0.nrows();
    if !m0.iter().chain(k0.iter()).all(|v| v.is_finite()) {
        return Err(Failure::new(
            FailureReason::AnalysisFailed,
            "the linear matrices contain NaN or infinity",
        ));
    }
    let m = (m0 + m0.transpose()) * 0.5;
    let k = (k0 + k0.transpose()) * 0.5;
    let chol = m.cholesky().ok_or_else(|| {
        Failure::new(
            FailureReason::MassNotPositiveDefinite,
            "the mass matrix is not positive definite",
        )
    })?;
    let l = chol.l();
    let reduced = l
        .solve_lower_triangular(&k)
        .and_then(|y| l.solve_lower_triangular(&y.transpose()))
        .ok_or_else(|| {
            Failure::new(
                FailureReason::MassNotPositiveDefinite,
                "the mass matrix's Cholesky factor is singular",
            )
        })?;
    for i in 0..n {
        for j in 0..n {
            a[i * n + j] = 0.5 * (reduced[(i, j)] + reduced[(j, i)]);
        }
    }
    let (lambda, rest) = row.split_at_mut(n);
    symmetric_eigenvalues_in_place(a, lambda);
    let scale = lambda
        .iter()
        .map(|v| v.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let lowest = lambda.first().copied().unwrap_or(f64::NAN);
    rest[0] = stability_margin_hz(lowest);
    if lowest <= 1e-12 * scale {
        let margin = rest[0];
        lambda.fill(f64::NAN);
        return Err(Failure::new(
            FailureReason::Unstable,
            format!(
                "the operating point is unstable: the lowest omega^2 is {} 1/s^2 (stability \
                 margin {} Hz)",
                readable(lowest),
                readable(margin)
            ),
        ));
    }
    let two_pi = 2.0 * std::f64::consts::PI;
    for f in lambda.iter_mut() {
        *f = f.sqrt() / two_pi;
    }
    Ok(())
}

/// Writes each curve's values on the grid after the `n` frequencies and the margin.
fn fill_curves(
    request: &ResponseRequest,
    n: usize,
    row: &mut [f64],
    value: impl Fn(Response, usize) -> f64,
) {
    let g = request.grid_hz.len();
    for (ci, curve) in request.curves.iter().enumerate() {
        let out = &mut row[n + 1 + ci * g..n + 1 + (ci + 1) * g];
        for (k, o) in out.iter_mut().enumerate() {
            *o = value(*curve, k);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::frf::{frequency_response, Response};
    use crate::analysis::stability::stability;
    use crate::models::{ThetaH1, ThetaH1Parameters};

    fn one_dof(beta: f64) -> ThetaH1Parameters {
        ThetaH1Parameters {
            m_h: 6.3,
            len_h: 0.04,
            i_yy_p: 0.03,
            beta_theta_h: beta,
            g: 9.81,
        }
    }

    #[test]
    fn frequencies_margin_and_curves_match_the_general_analyses() {
        let p = one_dof(40.0);
        let q0 = SVector::<f64, 1>::new(0.1);
        let request = ResponseRequest {
            grid_hz: vec![1.0, 3.0, 6.0],
            curves: vec![
                Response::Coordinate {
                    coordinate: 0,
                    channel: 0,
                },
                Response::Transmissibility {
                    output: 0,
                    channel: 0,
                },
            ],
        };
        let damping = Damping::Modal { ratio: 0.19 };
        let mut row = vec![f64::NAN; 1 + 1 + 2 * 3];
        evaluate_sample::<ThetaH1, 1, 2, 3>(&p, &q0, Some((&request, damping)), &mut row).unwrap();
        let lin = ThetaH1::linearize(&p, &q0);
        let s = stability(&lin, &ThetaH1::COORDINATES).unwrap();
        let f = s.modes.frequencies_hz[0];
        assert!((row[0] - f).abs() < 1e-12 * f, "{row:?} {f}");
        assert!(
            (row[1] - f).abs() < 1e-12 * f,
            "a stable margin is the lowest frequency"
        );
        let c = damping_matrix(&lin.m0, &lin.c0, &lin.k0, damping).unwrap();
        let frf = frequency_response(&lin, &c, &request.grid_hz).unwrap();
        let t = frf.transmissibility(&ThetaH1::linearize_outputs(&p, &q0));
        for k in 0..3 {
            assert_eq!(row[2 + k], frf.h[k][(0, 0)].norm());
            assert_eq!(row[5 + k], t[k][(0, 0)].norm());
        }
    }

    #[test]
    fn unstable_and_non_physical_samples_fail_with_their_reason() {
        let q0 = SVector::<f64, 1>::new(0.0);
        // Below the gravity stiffness m g L = 2.47 N*m/rad the upright head falls over.
        let mut row = vec![f64::NAN; 2];
        let e =
            evaluate_sample::<ThetaH1, 1, 2, 3>(&one_dof(1.0), &q0, None, &mut row).unwrap_err();
        assert_eq!(e.reason, FailureReason::Unstable);
        let lin = ThetaH1::linearize(&one_dof(1.0), &q0);
        let lambda = lin.k0[(0, 0)] / lin.m0[(0, 0)];
        assert!(lambda < 0.0);
        assert!((row[1] - stability_margin_hz(lambda)).abs() < 1e-12);
        assert!(row[1] < 0.0 && row[0].is_nan());
        let mut bad = one_dof(40.0);
        bad.m_h = -1.0;
        let e = evaluate_sample::<ThetaH1, 1, 2, 3>(&bad, &q0, None, &mut row).unwrap_err();
        assert_eq!(e.reason, FailureReason::NonPhysical);
        assert!(e.message.contains("m_h"), "{e}");
    }

    #[test]
    fn the_margin_is_continuous_and_signed() {
        assert_eq!(stability_margin_hz(0.0), 0.0);
        let two_pi = 2.0 * std::f64::consts::PI;
        assert!((stability_margin_hz(4.0) - 2.0 / two_pi).abs() < 1e-15);
        assert!((stability_margin_hz(-4.0) + 2.0 / two_pi).abs() < 1e-15);
    }
}
