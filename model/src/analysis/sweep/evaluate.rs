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

use nalgebra::SVector;

use super::eigenvalues::symmetric_eigenvalues;
use super::outcome::{Failure, FailureReason};
use crate::analysis::frf::{frequency_response, Response};
use crate::analysis::modal::{damping_matrix, Damping};
use crate::analysis::readable::readable;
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
    if !q0.iter().all(|v| v.is_finite()) {
        return Err(Failure::new(
            FailureReason::NonPhysical,
            "the operating point contains NaN or infinity",
        ));
    }
    let lin = M::linearize(p, q0);
    if !lin.m0.iter().chain(lin.k0.iter()).all(|v| v.is_finite()) {
        return Err(Failure::new(
            FailureReason::AnalysisFailed,
            "the linear matrices contain NaN or infinity",
        ));
    }
    let m = (lin.m0 + lin.m0.transpose()) * 0.5;
    let k = (lin.k0 + lin.k0.transpose()) * 0.5;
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
    let mut a = [[0.0; N]; N];
    for (i, r) in a.iter_mut().enumerate() {
        for (j, v) in r.iter_mut().enumerate() {
            *v = 0.5 * (reduced[(i, j)] + reduced[(j, i)]);
        }
    }
    let lambda = symmetric_eigenvalues(a);
    let scale = lambda
        .iter()
        .map(|v| v.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    row[N] = stability_margin_hz(lambda[0]);
    if lambda[0] <= 1e-12 * scale {
        return Err(Failure::new(
            FailureReason::Unstable,
            format!(
                "the operating point is unstable: the lowest omega^2 is {} 1/s^2 (stability \
                 margin {} Hz)",
                readable(lambda[0]),
                readable(row[N])
            ),
        ));
    }
    let two_pi = 2.0 * std::f64::consts::PI;
    for (f, l) in row[..N].iter_mut().zip(lambda) {
        *f = l.sqrt() / two_pi;
    }
    let Some((request, damping)) = response else {
        return Ok(());
    };
    let failed = |e: crate::analysis::AnalysisError| Failure::new(FailureReason::AnalysisFailed, e);
    let c = damping_matrix(&lin.m0, &lin.c0, &lin.k0, damping).map_err(failed)?;
    let frf = frequency_response(&lin, &c, &request.grid_hz).map_err(failed)?;
    let needs_outputs = request
        .curves
        .iter()
        .any(|c| matches!(c, Response::Transmissibility { .. }));
    let t = needs_outputs.then(|| frf.transmissibility(&M::linearize_outputs(p, q0)));
    let g = request.grid_hz.len();
    for (ci, curve) in request.curves.iter().enumerate() {
        let out = &mut row[N + 1 + ci * g..N + 1 + (ci + 1) * g];
        for (k, o) in out.iter_mut().enumerate() {
            *o = match (*curve, &t) {
                (
                    Response::Coordinate {
                        coordinate,
                        channel,
                    },
                    _,
                ) => frf.h[k][(coordinate, channel)].norm(),
                (Response::Transmissibility { output, channel }, Some(t)) => {
                    t[k][(output, channel)].norm()
                }
                (Response::Transmissibility { .. }, None) => f64::NAN,
            };
        }
    }
    Ok(())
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
