//! Sensitivities of the damped modes: natural frequencies and modal damping ratios.
//!
//! A damped mode is an eigenvalue `s` of the quadratic problem `Q(s) x = 0`,
//! `Q(s) = s^2 M0 + s C + K0`, with right and left null vectors `x` and `y`
//! (`Q(s) x = 0`, `y^T Q(s) = 0`). Differentiating `y^T Q(s) x = 0` gives, for a simple `s`,
//!
//! ```text
//! ds/dp      = - y^T (s^2 dM0/dp + s dC/dp + dK0/dp) x  /  y^T (2 s M0 + C) x
//! omega_n    = |s|,       d omega_n / dp = Re(conj(s) ds/dp) / |s|
//! zeta       = -Re(s)/|s|, d zeta / dp   = -Re(ds/dp) / |s| + Re(s) (d omega_n/dp) / |s|^2
//! ```
//!
//! The left vector makes this hold for any `C` (a gyroscopic, non-symmetric part included),
//! not only for a symmetric one. `x` and `y` come from the singular value decomposition of
//! `Q(s)` at its smallest singular value. The damping matrix is the model's `C0`
//! ([`Damping::Model`], `dC = dC0/dp`) or Rayleigh's `alpha M0 + beta K0` (`dC = alpha dM0 +
//! beta dK0`, with `alpha`, `beta` held fixed). With [`Damping::Modal`] the ratio is a
//! constant by construction (`d zeta/dp = 0`) and `omega_n` is the undamped frequency, whose
//! derivative [`super::frequencies`] gives. Every mode must be underdamped (a complex pair);
//! repeated eigenvalues are refused as in [`super::frequencies`].

use nalgebra::{Complex, DMatrix, DVector, SMatrix};

use super::error::SensitivityError;
use super::frequencies::{check_distinct, frequency_sensitivity};
use crate::analysis::modal::{damped_modes, Damping};
use crate::runtime::Linearization;

/// The damped modes (ascending natural frequency) and their derivatives in each of `P`
/// parameters; row `i` is mode `i`, column `k` parameter `k`.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedSensitivity<const N: usize, const P: usize> {
    /// Eigenvalues `s_i = -zeta omega_n + j omega_d` (positive imaginary part), 1/s.
    pub eigenvalues: [Complex<f64>; N],
    /// Undamped natural frequencies `|s_i| / 2 pi`, Hz.
    pub natural_hz: [f64; N],
    /// Damping ratios `-Re(s_i) / |s_i|`.
    pub ratios: [f64; N],
    /// `d s_i / d p_k`.
    pub d_eigenvalues: SMatrix<Complex<f64>, N, P>,
    /// `d (|s_i| / 2 pi) / d p_k`, Hz per unit of the parameter.
    pub d_natural_hz: SMatrix<f64, N, P>,
    /// `d zeta_i / d p_k`, per unit of the parameter.
    pub d_ratios: SMatrix<f64, N, P>,
}

/// `a + b t` for complex `t`, entrywise, as a dynamic complex matrix.
fn complex<const N: usize>(m: &SMatrix<f64, N, N>, scale: Complex<f64>) -> DMatrix<Complex<f64>> {
    DMatrix::from_fn(N, N, |i, j| scale * m[(i, j)])
}

/// Damped-mode sensitivities of a linearization and its parameter derivatives, with the
/// damping of `damping` (see the module documentation).
pub fn damped_sensitivity<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
    damping: Damping,
) -> Result<DampedSensitivity<N, P>, SensitivityError> {
    let two_pi = 2.0 * std::f64::consts::PI;
    if let Damping::Modal { ratio } = damping {
        let c = crate::analysis::modal::damping_matrix(&lin.m0, &lin.c0, &lin.k0, damping)?;
        let f = frequency_sensitivity(lin, d)?;
        let modes = damped_modes(&lin.m0, &c, &lin.k0)?;
        let eigenvalues = underdamped(&modes)?;
        let mut d_eigenvalues = SMatrix::<Complex<f64>, N, P>::zeros();
        // s = omega (-zeta + j sqrt(1 - zeta^2)) with zeta fixed: ds = d omega * s / omega.
        for i in 0..N {
            for k in 0..P {
                let domega = two_pi * f.d_frequencies_hz[(i, k)];
                d_eigenvalues[(i, k)] = eigenvalues[i] * (domega / eigenvalues[i].norm());
            }
        }
        return Ok(DampedSensitivity {
            eigenvalues,
            natural_hz: std::array::from_fn(|i| f.frequencies_hz[i]),
            ratios: [ratio; N],
            d_eigenvalues,
            d_natural_hz: SMatrix::from_column_slice(f.d_frequencies_hz.as_slice()),
            d_ratios: SMatrix::zeros(),
        });
    }
    let (c, dc): (SMatrix<f64, N, N>, Vec<SMatrix<f64, N, N>>) = match damping {
        Damping::Model => (lin.c0, d.iter().map(|x| x.c0).collect()),
        Damping::Rayleigh { alpha, beta } => (
            lin.m0 * alpha + lin.k0 * beta,
            d.iter().map(|x| x.m0 * alpha + x.k0 * beta).collect(),
        ),
        Damping::Modal { .. } => unreachable!("handled above"),
    };
    let modes = damped_modes(&lin.m0, &c, &lin.k0)?;
    let eigenvalues = underdamped(&modes)?;
    let magnitudes: Vec<f64> = eigenvalues.iter().map(|s| s.norm()).collect();
    check_distinct(&magnitudes)?;
    let mut d_eigenvalues = SMatrix::<Complex<f64>, N, P>::zeros();
    let mut d_natural_hz = SMatrix::<f64, N, P>::zeros();
    let mut d_ratios = SMatrix::<f64, N, P>::zeros();
    let one = Complex::new(1.0, 0.0);
    let mut eigenvalues = eigenvalues;
    for (i, s) in eigenvalues.iter_mut().enumerate() {
        let (x, y) = refine(s, &lin.m0, &c, &lin.k0)?;
        let s = *s;
        let dq_ds = complex(&lin.m0, s * 2.0) + complex(&c, one);
        let denominator = (y.transpose() * &dq_ds * &x)[(0, 0)];
        let mag = s.norm();
        for k in 0..P {
            let dq = complex(&d[k].m0, s * s) + complex(&dc[k], s) + complex(&d[k].k0, one);
            let ds = -(y.transpose() * dq * &x)[(0, 0)] / denominator;
            let domega = (s.conj() * ds).re / mag;
            d_eigenvalues[(i, k)] = ds;
            d_natural_hz[(i, k)] = domega / two_pi;
            d_ratios[(i, k)] = -ds.re / mag + s.re * domega / (mag * mag);
        }
    }
    let magnitudes: Vec<f64> = eigenvalues.iter().map(|s| s.norm()).collect();
    Ok(DampedSensitivity {
        eigenvalues,
        natural_hz: std::array::from_fn(|i| magnitudes[i] / two_pi),
        ratios: std::array::from_fn(|i| -eigenvalues[i].re / magnitudes[i]),
        d_eigenvalues,
        d_natural_hz,
        d_ratios,
    })
}

/// The right and left null vectors `(x, y)` of `Q(s)`.
type NullVectors = (DVector<Complex<f64>>, DVector<Complex<f64>>);

/// Newton steps refining an eigenvalue of `Q(s) = s^2 M + s C + K` in place, returning its
/// right and left null vectors `x`, `y` (unit length, from the SVD of `Q(s)` at its smallest
/// singular value). The eigenvalues of the first-order state matrix carry absolute errors of
/// about `1e-16 |A|` times the eigenvector condition (~`|s|` for the unscaled companion
/// form), which is a relative error of up to ~1e-10 in a small `Re(s)`; two steps of
/// `s <- s - y^T Q(s) x / y^T Q'(s) x` (quadratically convergent) bring `s` to the rounding
/// level of `Q` itself.
fn refine<const N: usize>(
    s: &mut Complex<f64>,
    m: &SMatrix<f64, N, N>,
    c: &SMatrix<f64, N, N>,
    k: &SMatrix<f64, N, N>,
) -> Result<NullVectors, SensitivityError> {
    let one = Complex::new(1.0, 0.0);
    let vectors = |s: Complex<f64>| {
        let q = complex(m, s * s) + complex(c, s) + complex(k, one);
        let svd = q.clone().svd(true, true);
        let imin = svd.singular_values.imin();
        match (svd.u, svd.v_t) {
            (Some(u), Some(vt)) => {
                // Q = U S V^H: x = V e_min (right null vector); y^T = conj(u_min)^T (left).
                let x = vt.row(imin).adjoint();
                let y = u.column(imin).map(|z| z.conj());
                Ok((q, x, y))
            }
            _ => Err(SensitivityError::Analysis(
                crate::analysis::AnalysisError::Eigen(
                    "the SVD of the dynamic stiffness returned no vectors".into(),
                ),
            )),
        }
    };
    for _ in 0..2 {
        let (q, x, y) = vectors(*s)?;
        let dq = complex(m, *s * 2.0) + complex(c, one);
        let step = (y.transpose() * &q * &x)[(0, 0)] / (y.transpose() * dq * &x)[(0, 0)];
        if step.re.is_finite() && step.im.is_finite() {
            *s -= step;
        }
    }
    let (_, x, y) = vectors(*s)?;
    Ok((x, y))
}

/// The eigenvalues of `N` underdamped modes, or the first overdamped one as an error.
fn underdamped<const N: usize>(
    modes: &[crate::analysis::modal::DampedMode],
) -> Result<[Complex<f64>; N], SensitivityError> {
    if let Some(mode) = modes.iter().position(|m| m.damped_hz == 0.0) {
        return Err(SensitivityError::NotOscillatory {
            mode,
            eigenvalue: modes[mode].eigenvalue.re,
        });
    }
    if modes.len() != N {
        return Err(SensitivityError::Analysis(
            crate::analysis::AnalysisError::Eigen(format!(
                "expected {N} damped modes, found {}",
                modes.len()
            )),
        ));
    }
    Ok(std::array::from_fn(|i| modes[i].eigenvalue))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One degree of freedom: `s = -c/2m + j sqrt(k/m - (c/2m)^2)`, `zeta = c / (2 sqrt(k m))`;
    /// the derivatives in `m`, `c`, `k` against the closed form.
    #[test]
    fn one_dof_damping_ratio_derivatives_are_exact() {
        let (m, c, k) = (2.0, 3.0, 800.0);
        let mut lin = Linearization::<1, 0>::zeros();
        lin.m0[(0, 0)] = m;
        lin.c0[(0, 0)] = c;
        lin.k0[(0, 0)] = k;
        let mut d = [Linearization::<1, 0>::zeros(); 3];
        d[0].m0[(0, 0)] = 1.0;
        d[1].c0[(0, 0)] = 1.0;
        d[2].k0[(0, 0)] = 1.0;
        let s = damped_sensitivity(&lin, &d, Damping::Model).unwrap();
        let zeta = c / (2.0 * (k * m).sqrt());
        assert!((s.ratios[0] - zeta).abs() < 1e-12);
        // d zeta/dm = -zeta / 2m, d zeta/dc = zeta / c, d zeta/dk = -zeta / 2k.
        let want = [-zeta / (2.0 * m), zeta / c, -zeta / (2.0 * k)];
        for (kk, w) in want.iter().enumerate() {
            assert!(
                (s.d_ratios[(0, kk)] - w).abs() < 1e-12 * w.abs().max(1.0),
                "{kk}"
            );
        }
        // omega_n = sqrt(k/m): d/dm = -omega/2m, d/dc = 0, d/dk = omega/2k (in Hz).
        let f = (k / m).sqrt() / (2.0 * std::f64::consts::PI);
        let want = [-f / (2.0 * m), 0.0, f / (2.0 * k)];
        for (kk, w) in want.iter().enumerate() {
            assert!((s.d_natural_hz[(0, kk)] - w).abs() < 1e-10, "{kk}");
        }
    }
}
