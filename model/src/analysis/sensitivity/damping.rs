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

use nalgebra::{Complex, DMatrix, DVector};

use super::error::SensitivityError;
use super::frequencies::{check_distinct, frequency_sensitivity_dyn};
use super::frf::damping_and_derivatives_dyn;
use super::sizes;
use crate::analysis::modal::{damped_modes_dyn, damping_matrix_dyn, DampedMode, Damping};
use crate::analysis::AnalysisError;
use crate::dynamic::DynLinearization;
use crate::runtime::Linearization;

/// The `n` damped modes (ascending natural frequency) and their derivatives in each of `p`
/// parameters; row `i` is mode `i`, column `k` parameter `k`.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedSensitivity {
    /// Eigenvalues `s_i = -zeta omega_n + j omega_d` (positive imaginary part), 1/s, `n`.
    pub eigenvalues: Vec<Complex<f64>>,
    /// Undamped natural frequencies `|s_i| / 2 pi`, Hz, `n`.
    pub natural_hz: Vec<f64>,
    /// Damping ratios `-Re(s_i) / |s_i|`, `n`.
    pub ratios: Vec<f64>,
    /// `d s_i / d p_k`, `n x p`.
    pub d_eigenvalues: DMatrix<Complex<f64>>,
    /// `d (|s_i| / 2 pi) / d p_k`, Hz per unit of the parameter, `n x p`.
    pub d_natural_hz: DMatrix<f64>,
    /// `d zeta_i / d p_k`, per unit of the parameter, `n x p`.
    pub d_ratios: DMatrix<f64>,
}

/// `scale m`, entrywise, as a complex matrix.
fn complex(m: &DMatrix<f64>, scale: Complex<f64>) -> DMatrix<Complex<f64>> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| scale * m[(i, j)])
}

/// Damped-mode sensitivities of a linearization of `n` coordinates and its derivatives in
/// `p` parameters, with the damping of `damping`: for a simple eigenvalue `s` of
/// `Q(s) = s^2 M0 + s C + K0` with right and left null vectors `x`, `y`,
///
/// ```text
/// ds/dp_k = - y^T (s^2 dM0/dp_k + s dC/dp_k + dK0/dp_k) x  /  y^T (2 s M0 + C) x
/// d omega_n/dp_k = Re(conj(s) ds/dp_k) / |s|,
/// d zeta/dp_k = -Re(ds/dp_k) / |s| + Re(s) (d omega_n/dp_k) / |s|^2
/// ```
///
/// (see the module documentation; modal damping holds every ratio fixed). Every mode must be
/// underdamped and simple; matrices of other shapes than `lin.m0` and `lin.b0` imply are an
/// error.
pub fn damped_sensitivity_dyn(
    lin: &DynLinearization,
    d: &[DynLinearization],
    damping: Damping,
) -> Result<DampedSensitivity, SensitivityError> {
    let (n, _) = sizes::linearizations(lin, d)?;
    let p = d.len();
    let two_pi = 2.0 * std::f64::consts::PI;
    if let Damping::Modal { ratio } = damping {
        let c = damping_matrix_dyn(&lin.m0, &lin.c0, &lin.k0, damping)?;
        let f = frequency_sensitivity_dyn(lin, d)?;
        let modes = damped_modes_dyn(&lin.m0, &c, &lin.k0)?;
        let eigenvalues = underdamped(&modes, n)?;
        let mut d_eigenvalues = DMatrix::<Complex<f64>>::zeros(n, p);
        // s = omega (-zeta + j sqrt(1 - zeta^2)) with zeta fixed: ds = d omega * s / omega.
        for i in 0..n {
            for k in 0..p {
                let domega = two_pi * f.d_frequencies_hz[(i, k)];
                d_eigenvalues[(i, k)] = eigenvalues[i] * (domega / eigenvalues[i].norm());
            }
        }
        return Ok(DampedSensitivity {
            eigenvalues,
            natural_hz: f.frequencies_hz.iter().copied().collect(),
            ratios: vec![ratio; n],
            d_eigenvalues,
            d_natural_hz: f.d_frequencies_hz,
            d_ratios: DMatrix::zeros(n, p),
        });
    }
    let (c, dc) = damping_and_derivatives_dyn(lin, d, damping)?;
    let modes = damped_modes_dyn(&lin.m0, &c, &lin.k0)?;
    let mut eigenvalues = underdamped(&modes, n)?;
    let magnitudes: Vec<f64> = eigenvalues.iter().map(|s| s.norm()).collect();
    check_distinct(&magnitudes)?;
    let mut d_eigenvalues = DMatrix::<Complex<f64>>::zeros(n, p);
    let mut d_natural_hz = DMatrix::<f64>::zeros(n, p);
    let mut d_ratios = DMatrix::<f64>::zeros(n, p);
    let one = Complex::new(1.0, 0.0);
    for (i, s) in eigenvalues.iter_mut().enumerate() {
        let (x, y) = refine(s, &lin.m0, &c, &lin.k0)?;
        let s = *s;
        let dq_ds = complex(&lin.m0, s * 2.0) + complex(&c, one);
        let denominator = (y.transpose() * &dq_ds * &x)[(0, 0)];
        let mag = s.norm();
        for (k, (dk, dck)) in d.iter().zip(&dc).enumerate() {
            let dq = complex(&dk.m0, s * s) + complex(dck, s) + complex(&dk.k0, one);
            let ds = -(y.transpose() * dq * &x)[(0, 0)] / denominator;
            let domega = (s.conj() * ds).re / mag;
            d_eigenvalues[(i, k)] = ds;
            d_natural_hz[(i, k)] = domega / two_pi;
            d_ratios[(i, k)] = -ds.re / mag + s.re * domega / (mag * mag);
        }
    }
    let magnitudes: Vec<f64> = eigenvalues.iter().map(|s| s.norm()).collect();
    Ok(DampedSensitivity {
        natural_hz: magnitudes.iter().map(|m| m / two_pi).collect(),
        ratios: eigenvalues
            .iter()
            .zip(&magnitudes)
            .map(|(s, m)| -s.re / m)
            .collect(),
        eigenvalues,
        d_eigenvalues,
        d_natural_hz,
        d_ratios,
    })
}

/// [`damped_sensitivity_dyn`] of a fixed-size linearization and its derivatives in `P`
/// parameters.
pub fn damped_sensitivity<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
    damping: Damping,
) -> Result<DampedSensitivity, SensitivityError> {
    damped_sensitivity_dyn(&DynLinearization::from(lin), &sizes::dynamic(d), damping)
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
fn refine(
    s: &mut Complex<f64>,
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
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
            _ => Err(SensitivityError::Analysis(AnalysisError::Eigen(
                "the SVD of the dynamic stiffness returned no vectors".into(),
            ))),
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

/// The eigenvalues of `n` underdamped modes, or the first overdamped one as an error.
fn underdamped(modes: &[DampedMode], n: usize) -> Result<Vec<Complex<f64>>, SensitivityError> {
    if let Some(mode) = modes.iter().position(|m| m.damped_hz == 0.0) {
        return Err(SensitivityError::NotOscillatory {
            mode,
            eigenvalue: modes[mode].eigenvalue.re,
        });
    }
    if modes.len() != n {
        return Err(SensitivityError::Analysis(AnalysisError::Eigen(format!(
            "expected {n} damped modes, found {}",
            modes.len()
        ))));
    }
    Ok(modes.iter().map(|m| m.eigenvalue).collect())
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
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

    /// The dynamic core gives the fixed-size entry point's bits on HeadNeck4 and HeadNeck6
    /// under modal and Rayleigh damping.
    #[test]
    fn the_dynamic_core_is_the_fixed_size_entry_point() {
        fn check<const N: usize, const C: usize, const K: usize, const P: usize>(
            point: &Point<N, C, K, P>,
        ) {
            let dy = point.dynamic();
            let rayleigh = Damping::Rayleigh {
                alpha: 0.8,
                beta: 0.004,
            };
            for damping in [Damping::Modal { ratio: 0.19 }, rayleigh] {
                let fixed = damped_sensitivity(&point.lin, &point.d, damping).unwrap();
                let dynamic = damped_sensitivity_dyn(&dy.lin, &dy.d, damping).unwrap();
                assert_eq!(bits(&dynamic), bits(&fixed), "{damping:?}");
                assert_eq!((fixed.ratios.len(), fixed.d_ratios.shape()), (N, (N, P)));
            }
        }
        check(&head_neck4_point());
        check(&head_neck6_point());
    }

    /// Seven coordinates with non-proportional dampers (`C0 = 0.002 K + 0.1 I` with a
    /// non-uniform `M`), a size no generated model has: the natural-frequency and ratio
    /// derivatives in every spring and mass against central differences of the reported
    /// (refined) values, relative step `1e-5`. Truncation ~`1e-10`, rounding ~`1e-16 / 1e-5`
    /// relative; the tolerance `1e-6 (|f| / p + |df|)` is far above both.
    #[test]
    fn seven_masses_match_central_differences() {
        let p = chain7_parameters();
        let (lin, d) = chain7(&p);
        let s = damped_sensitivity_dyn(&lin, &d, Damping::Model).unwrap();
        assert_eq!(s.d_natural_hz.shape(), (CHAIN, 2 * CHAIN));
        let at = |p: &[f64]| {
            let (l, d) = chain7(p);
            damped_sensitivity_dyn(&l, &d, Damping::Model).unwrap()
        };
        for k in 0..p.len() {
            let h = 1e-5 * p[k];
            let (mut up, mut down) = (p.clone(), p.clone());
            up[k] += h;
            down[k] -= h;
            let (a, b) = (at(&up), at(&down));
            for i in 0..CHAIN {
                let fd = (a.natural_hz[i] - b.natural_hz[i]) / (2.0 * h);
                let exact = s.d_natural_hz[(i, k)];
                let tol = 1e-6 * (s.natural_hz[i] / p[k] + exact.abs());
                assert!((exact - fd).abs() <= tol, "dfn{i}/dp{k}: {exact} vs {fd}");
                let fd = (a.ratios[i] - b.ratios[i]) / (2.0 * h);
                let exact = s.d_ratios[(i, k)];
                let tol = 1e-6 * (s.ratios[i] / p[k] + exact.abs());
                assert!((exact - fd).abs() <= tol, "dzeta{i}/dp{k}: {exact} vs {fd}");
            }
        }
    }

    /// Sizes that do not agree are errors, never panics.
    #[test]
    fn mismatched_sizes_are_errors() {
        let (lin, mut d) = chain7(&chain7_parameters());
        d[2].c0 = DMatrix::zeros(3, 3);
        for damping in [Damping::Model, Damping::Modal { ratio: 0.19 }] {
            assert!(matches!(
                damped_sensitivity_dyn(&lin, &d, damping),
                Err(SensitivityError::Analysis(AnalysisError::Invalid(_)))
            ));
        }
    }
}
