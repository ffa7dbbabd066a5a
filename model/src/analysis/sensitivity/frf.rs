//! Sensitivities of the frequency response of the coordinates to base acceleration.
//!
//! With `A(w) = K0 - w^2 M0 + j w C` and `H = -A^-1 B0` ([`crate::analysis::frf`]),
//! differentiating `A H = -B0` gives
//!
//! ```text
//! dH/dp = -A^-1 (dA/dp H + dB0/dp),    dA/dp = dK0/dp - w^2 dM0/dp + j w dC/dp
//! ```
//!
//! one factorization of `A` for all parameters. The transmissibility to the outputs'
//! absolute accelerations, `T = G H + A_base` with `G = A_q - w^2 A_qdd + j w A_qd`
//! ([`crate::analysis::frf::FrequencyResponse::transmissibility`]), has
//! `dT/dp = dG/dp H + G dH/dp + dA_base/dp`, the output linearization's derivatives coming from
//! [`crate::runtime::LinearSensitivity::linearize_outputs_with_sensitivities`]. `C` is the model's `C0` or Rayleigh's
//! `alpha M0 + beta K0` (`alpha`, `beta` fixed); the modal damping matrix
//! `M0 Phi diag(2 zeta omega) Phi^T M0` needs the derivatives of the mode shapes, so
//! [`response_sensitivity`] refuses [`Damping::Modal`] with [`SensitivityError::Analysis`];
//! [`super::modal_damping::damping_sensitivity`] computes them, and
//! [`response_sensitivity_with`] takes any damping matrix with its derivatives.

use nalgebra::{Complex, DMatrix, SMatrix};

use super::error::SensitivityError;
use super::sizes;
use crate::analysis::dense::dmatrix;
use crate::analysis::modal::Damping;
use crate::analysis::AnalysisError;
use crate::dynamic::{DynLinearization, DynOutputLinearization};
use crate::runtime::{Linearization, OutputLinearization};

/// `H(jw)` of `n` coordinates and `c` channels at one frequency and its derivative in each
/// of `p` parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseSensitivity {
    /// The frequency, Hz.
    pub frequency_hz: f64,
    /// `H(jw)`, coordinates per unit base acceleration, `n x c`.
    pub h: DMatrix<Complex<f64>>,
    /// `dH/dp_k`, `p` matrices of `n x c`, one per parameter in declaration order.
    pub d_h: Vec<DMatrix<Complex<f64>>>,
}

/// The damping matrix `C` and its derivatives `dC/dp_k` for [`Damping::Model`] (`C0`,
/// `dC0/dp_k`) and [`Damping::Rayleigh`] (`alpha M0 + beta K0`,
/// `alpha dM0/dp_k + beta dK0/dp_k`); sizes checked by the caller.
pub(crate) fn damping_and_derivatives_dyn(
    lin: &DynLinearization,
    d: &[DynLinearization],
    damping: Damping,
) -> Result<(DMatrix<f64>, Vec<DMatrix<f64>>), SensitivityError> {
    match damping {
        Damping::Model => Ok((lin.c0.clone(), d.iter().map(|x| x.c0.clone()).collect())),
        Damping::Rayleigh { alpha, beta } => Ok((
            &lin.m0 * alpha + &lin.k0 * beta,
            d.iter().map(|x| &x.m0 * alpha + &x.k0 * beta).collect(),
        )),
        Damping::Modal { .. } => Err(SensitivityError::Analysis(AnalysisError::Invalid(
            "frequency-response sensitivities need a damping matrix that is a closed form of \
             the model's matrices (the model's C0 or Rayleigh damping); modal damping depends \
             on the mode shapes"
                .into(),
        ))),
    }
}

/// A frequency in Hz, finite and `>= 0`, or the error naming it.
fn check_frequency(frequency_hz: f64) -> Result<(), SensitivityError> {
    if frequency_hz.is_finite() && frequency_hz >= 0.0 {
        Ok(())
    } else {
        Err(SensitivityError::Analysis(AnalysisError::Invalid(format!(
            "a frequency must be finite and >= 0 Hz, got {frequency_hz}"
        ))))
    }
}

/// `H(jw)` and `dH/dp_k` at `frequency_hz` for a linearization of `n` coordinates and `c`
/// channels and its derivatives in `p` parameters, with the damping of `damping` (model or
/// Rayleigh; see the module documentation for the formula).
pub fn response_sensitivity_dyn(
    lin: &DynLinearization,
    d: &[DynLinearization],
    damping: Damping,
    frequency_hz: f64,
) -> Result<ResponseSensitivity, SensitivityError> {
    check_frequency(frequency_hz)?;
    sizes::linearizations(lin, d)?;
    let (c, dc) = damping_and_derivatives_dyn(lin, d, damping)?;
    response_sensitivity_with_dyn(lin, d, &c, &dc, frequency_hz)
}

/// [`response_sensitivity_dyn`] of a fixed-size linearization and its derivatives in `P`
/// parameters.
pub fn response_sensitivity<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
    damping: Damping,
    frequency_hz: f64,
) -> Result<ResponseSensitivity, SensitivityError> {
    response_sensitivity_dyn(
        &DynLinearization::from(lin),
        &sizes::dynamic(d),
        damping,
        frequency_hz,
    )
}

/// [`response_sensitivity_dyn`] with an `n x n` damping matrix `c` and its `p` derivatives
/// `dc` given, e.g. modal damping's from [`super::modal_damping::damping_sensitivity_dyn`]
/// (computed once for many frequencies):
///
/// ```text
/// A = K0 - w^2 M0 + j w C,   H = -A^-1 B0,
/// dH/dp_k = -A^-1 (dA/dp_k H + dB0/dp_k),   dA/dp_k = dK0/dp_k - w^2 dM0/dp_k + j w dC/dp_k
/// ```
pub fn response_sensitivity_with_dyn(
    lin: &DynLinearization,
    d: &[DynLinearization],
    c: &DMatrix<f64>,
    dc: &[DMatrix<f64>],
    frequency_hz: f64,
) -> Result<ResponseSensitivity, SensitivityError> {
    check_frequency(frequency_hz)?;
    let (n, nc) = sizes::linearizations(lin, d)?;
    sizes::shape(c, (n, n), || "the damping matrix".into())?;
    if dc.len() != d.len() {
        return Err(sizes::mismatch(format!(
            "{} damping-matrix derivatives for {} parameters",
            dc.len(),
            d.len()
        )));
    }
    for (k, x) in dc.iter().enumerate() {
        sizes::shape(x, (n, n), || format!("the damping matrix's derivative {k}"))?;
    }
    let w = 2.0 * std::f64::consts::PI * frequency_hz;
    let dynamic = |m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>| {
        DMatrix::<Complex<f64>>::from_fn(n, n, |i, j| {
            Complex::new(k[(i, j)] - w * w * m[(i, j)], w * c[(i, j)])
        })
    };
    let complex_b =
        |b: &DMatrix<f64>| DMatrix::<Complex<f64>>::from_fn(n, nc, |i, j| b[(i, j)].into());
    let lu = dynamic(&lin.m0, c, &lin.k0).lu();
    let singular = || {
        SensitivityError::Analysis(AnalysisError::Invalid(format!(
            "the dynamic stiffness is singular at {frequency_hz} Hz (an undamped resonance)"
        )))
    };
    let finite = |x: DMatrix<Complex<f64>>| -> Result<DMatrix<Complex<f64>>, SensitivityError> {
        if x.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
            Ok(x)
        } else {
            Err(singular())
        }
    };
    let h = lu.solve(&(-complex_b(&lin.b0))).ok_or_else(singular)?;
    let mut d_h = Vec::with_capacity(d.len());
    for (dk, dck) in d.iter().zip(dc) {
        let da = dynamic(&dk.m0, dck, &dk.k0);
        let rhs = -(da * &h + complex_b(&dk.b0));
        d_h.push(finite(lu.solve(&rhs).ok_or_else(singular)?)?);
    }
    let h = finite(h)?;
    Ok(ResponseSensitivity {
        frequency_hz,
        h,
        d_h,
    })
}

/// [`response_sensitivity_with_dyn`] of a fixed-size linearization, damping matrix and
/// their derivatives in `P` parameters.
pub fn response_sensitivity_with<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
    c: &SMatrix<f64, N, N>,
    dc: &[SMatrix<f64, N, N>; P],
    frequency_hz: f64,
) -> Result<ResponseSensitivity, SensitivityError> {
    response_sensitivity_with_dyn(
        &DynLinearization::from(lin),
        &sizes::dynamic(d),
        &dmatrix(c),
        &dc.iter().map(dmatrix).collect::<Vec<_>>(),
        frequency_hz,
    )
}

/// `T(jw)` (`k x c`) and its derivatives `dT/dp_k` (one per parameter), as
/// [`transmissibility_sensitivity_dyn`] returns them.
pub type TransmissibilitySensitivity = (DMatrix<Complex<f64>>, Vec<DMatrix<Complex<f64>>>);

/// The transmissibility `T(jw)` (`k x c`) to the outputs' absolute accelerations and its
/// derivative in each of the `p` parameters, from a [`ResponseSensitivity`] and the output
/// linearization (`k` outputs) with its derivatives:
///
/// ```text
/// T = G H + A_base,   G = A_q - w^2 A_qdd + j w A_qd,
/// dT/dp_k = dG/dp_k H + G dH/dp_k + dA_base/dp_k
/// ```
///
/// Sizes that do not agree with the response's are an error.
pub fn transmissibility_sensitivity_dyn(
    response: &ResponseSensitivity,
    out: &DynOutputLinearization,
    d_out: &[DynOutputLinearization],
) -> Result<TransmissibilitySensitivity, SensitivityError> {
    let (n, c) = response.h.shape();
    for (k, x) in response.d_h.iter().enumerate() {
        if x.shape() != (n, c) {
            return Err(sizes::mismatch(format!(
                "the response's derivative {k} is {}x{}, expected {n}x{c}",
                x.nrows(),
                x.ncols()
            )));
        }
    }
    let k = sizes::outputs(out, d_out, (n, c, response.d_h.len()))?;
    let w = 2.0 * std::f64::consts::PI * response.frequency_hz;
    let g = |o: &DynOutputLinearization| {
        DMatrix::<Complex<f64>>::from_fn(k, n, |i, j| {
            Complex::new(o.a_q[(i, j)] - w * w * o.a_qdd[(i, j)], w * o.a_qd[(i, j)])
        })
    };
    let direct = |o: &DynOutputLinearization| o.a_base.map(|v| Complex::new(v, 0.0));
    let g0 = g(out);
    let t = &g0 * &response.h + direct(out);
    let d_t = d_out
        .iter()
        .zip(&response.d_h)
        .map(|(o, dh)| g(o) * &response.h + &g0 * dh + direct(o))
        .collect();
    Ok((t, d_t))
}

/// [`transmissibility_sensitivity_dyn`] with a fixed-size output linearization and its
/// derivatives in `P` parameters; a response of other sizes is an error.
pub fn transmissibility_sensitivity<
    const N: usize,
    const C: usize,
    const K: usize,
    const P: usize,
>(
    response: &ResponseSensitivity,
    out: &OutputLinearization<N, C, K>,
    d_out: &[OutputLinearization<N, C, K>; P],
) -> Result<TransmissibilitySensitivity, SensitivityError> {
    transmissibility_sensitivity_dyn(
        response,
        &DynOutputLinearization::from(out),
        &sizes::dynamic_outputs(d_out),
    )
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
    use super::*;

    /// The dynamic cores give the fixed-size entry points' bits on HeadNeck4 and HeadNeck6,
    /// under the model's and Rayleigh damping, below, near and above the first resonance.
    #[test]
    fn the_dynamic_cores_are_the_fixed_size_entry_points() {
        fn check<const N: usize, const C: usize, const K: usize, const P: usize>(
            point: &Point<N, C, K, P>,
        ) {
            let dy = point.dynamic();
            let rayleigh = Damping::Rayleigh {
                alpha: 0.8,
                beta: 0.004,
            };
            for damping in [Damping::Model, rayleigh] {
                let (c, dc) = damping_and_derivatives_dyn(&dy.lin, &dy.d, damping).unwrap();
                let c_fixed = SMatrix::<f64, N, N>::from_column_slice(c.as_slice());
                let dc_fixed: [SMatrix<f64, N, N>; P] =
                    std::array::from_fn(|k| SMatrix::from_column_slice(dc[k].as_slice()));
                for hz in [0.7, 3.0, 9.5] {
                    let fixed = response_sensitivity(&point.lin, &point.d, damping, hz);
                    let dynamic = response_sensitivity_dyn(&dy.lin, &dy.d, damping, hz);
                    assert_eq!(bits(&dynamic), bits(&fixed));
                    let with =
                        response_sensitivity_with(&point.lin, &point.d, &c_fixed, &dc_fixed, hz);
                    let with_dyn = response_sensitivity_with_dyn(&dy.lin, &dy.d, &c, &dc, hz);
                    assert_eq!(bits(&with_dyn), bits(&with));
                    assert_eq!(bits(&with_dyn), bits(&dynamic));
                    let r = dynamic.unwrap();
                    assert_eq!(r.h.shape(), (N, C));
                    assert_eq!(r.d_h.len(), P);
                    let t = transmissibility_sensitivity(&r, &point.out, &point.d_out).unwrap();
                    let t_dyn = transmissibility_sensitivity_dyn(&r, &dy.out, &dy.d_out).unwrap();
                    assert_eq!(bits(&t_dyn), bits(&t));
                    assert_eq!(t.0.shape(), (K, C));
                }
            }
        }
        check(&head_neck4_point());
        check(&head_neck6_point());
    }

    /// Seven coordinates, a size no generated model has: `dH/dp` and `dT/dp` in every spring
    /// and mass against central differences of `H` and `T`, relative step `1e-5`, near the
    /// first resonance (where `H` varies fastest). Truncation ~`(1e-5 / zeta)^2`, rounding
    /// ~`1e-16 cond(A) / 1e-5`, both below `1e-6` relative for these light dampers
    /// (`zeta ~ 0.01`); the tolerance `1e-5 (|H| / p + |dH|)` is above both and below a wrong
    /// term.
    #[test]
    fn seven_masses_match_central_differences() {
        let p = chain7_parameters();
        let (lin, d) = chain7(&p);
        let (out, d_out) = chain7_outputs();
        let f1 = crate::analysis::modal::undamped_modes_dyn(&lin.m0, &lin.k0)
            .unwrap()
            .frequencies_hz[0];
        let hz = 0.97 * f1;
        let s = response_sensitivity_dyn(&lin, &d, Damping::Model, hz).unwrap();
        let (t, d_t) = transmissibility_sensitivity_dyn(&s, &out, &d_out).unwrap();
        let norm = |m: &DMatrix<Complex<f64>>| m.iter().fold(0.0f64, |a, z| a.max(z.norm()));
        let at = |p: &[f64]| {
            let (l, d) = chain7(p);
            let r = response_sensitivity_dyn(&l, &d, Damping::Model, hz).unwrap();
            let t = transmissibility_sensitivity_dyn(&r, &out, &d_out)
                .unwrap()
                .0;
            (r.h, t)
        };
        for k in 0..p.len() {
            let h = 1e-5 * p[k];
            let (mut up, mut down) = (p.clone(), p.clone());
            up[k] += h;
            down[k] -= h;
            let ((h_up, t_up), (h_down, t_down)) = (at(&up), at(&down));
            let scale = Complex::new(1.0 / (2.0 * h), 0.0);
            let fd = (h_up - h_down) * scale;
            let err = norm(&(&fd - &s.d_h[k]));
            assert!(
                err <= 1e-5 * (norm(&s.h) / p[k] + norm(&s.d_h[k])),
                "dH/dp{k}: error {err:e}"
            );
            let fd = (t_up - t_down) * scale;
            let err = norm(&(&fd - &d_t[k]));
            assert!(
                err <= 1e-5 * (norm(&t) / p[k] + norm(&d_t[k])),
                "dT/dp{k}: error {err:e}"
            );
        }
    }

    /// Sizes that do not agree are errors, never panics.
    #[test]
    fn mismatched_sizes_are_errors() {
        let (lin, d) = chain7(&chain7_parameters());
        let (out, d_out) = chain7_outputs();
        let (c, dc) = damping_and_derivatives_dyn(&lin, &d, Damping::Model).unwrap();
        let invalid = |r: Result<ResponseSensitivity, SensitivityError>| {
            matches!(
                r,
                Err(SensitivityError::Analysis(AnalysisError::Invalid(_)))
            )
        };
        assert!(invalid(response_sensitivity_with_dyn(
            &lin,
            &d,
            &c,
            &dc[1..],
            2.0
        )));
        let small = DMatrix::zeros(6, 6);
        assert!(invalid(response_sensitivity_with_dyn(
            &lin, &d, &small, &dc, 2.0
        )));
        let mut bad = dc.clone();
        bad[4] = DMatrix::zeros(7, 3);
        assert!(invalid(response_sensitivity_with_dyn(
            &lin, &d, &c, &bad, 2.0
        )));
        assert!(invalid(response_sensitivity_dyn(
            &lin,
            &d[..1],
            Damping::Model,
            f64::NAN
        )));
        let r = response_sensitivity_dyn(&lin, &d, Damping::Model, 2.0).unwrap();
        assert!(transmissibility_sensitivity_dyn(&r, &out, &d_out[1..]).is_err());
        let mut bad = out.clone();
        bad.a_q = DMatrix::zeros(7, 6);
        assert!(transmissibility_sensitivity_dyn(&r, &bad, &d_out).is_err());
        let mut bad = r.clone();
        bad.d_h[2] = DMatrix::zeros(7, 2);
        assert!(transmissibility_sensitivity_dyn(&bad, &out, &d_out).is_err());
        // A fixed-size output linearization of other sizes than the response's.
        let point = head_neck4_point();
        assert!(transmissibility_sensitivity(&r, &point.out, &point.d_out).is_err());
    }
}
