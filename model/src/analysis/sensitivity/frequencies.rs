//! Sensitivities of the undamped natural frequencies, by the eigenvalue-derivative formula.
//!
//! For the symmetric-definite generalized problem `K0 phi_i = lambda_i M0 phi_i` with
//! mass-normalised shapes (`phi_i^T M0 phi_i = 1`), differentiating and pre-multiplying by
//! `phi_i^T` gives, for a simple eigenvalue,
//!
//! ```text
//! d lambda_i / dp = phi_i^T (dK0/dp - lambda_i dM0/dp) phi_i
//! d f_i / dp      = (d lambda_i / dp) / (8 pi^2 f_i)        (f_i = sqrt(lambda_i) / 2 pi)
//! ```
//!
//! **Repeated eigenvalues.** A repeated eigenvalue is not a differentiable function of the
//! parameters (it splits in directions set by the perturbation, and its eigenvectors are
//! arbitrary within the eigenspace), so the derivative of one of them alone does not exist.
//! When two eigenvalues are closer than [`REPEATED_EIGENVALUE_GAP`] (relative), the analysis
//! returns [`SensitivityError::RepeatedEigenvalue`] naming both modes rather than a number that
//! depends on rounding. (The derivative of the cluster's mean, `trace(Phi_c^T (dK0 - lambda
//! dM0) Phi_c) / m`, would exist; no caller needs it yet.)
//!
//! The derivatives are partial derivatives at a fixed operating point `q0`. At a static
//! equilibrium that moves with the parameters, add the effect of `dq0/dp`
//! ([`super::statics`]) if the matrices depend on `q0` there.

use nalgebra::{DMatrix, DVector, SVector};

use super::error::SensitivityError;
use super::sizes;
use crate::analysis::dense::dmatrix;
use crate::analysis::modal::{undamped_modes_dyn, Modes};
use crate::dynamic::DynLinearization;
use crate::runtime::{LinearSensitivity, Linearization};

/// Two eigenvalues closer than this, relative to the larger magnitude, are treated as
/// repeated. Why 1e-6: the mass-normalised eigenvectors of a pair with relative gap `g` carry
/// errors of about `1e-16 / g` from rounding alone, and a relative change of the parameters
/// of about `g` can swap the pair; below `1e-6` the derivative of either would be governed by
/// rounding or by which side of the crossing the point lies, not by the model.
pub const REPEATED_EIGENVALUE_GAP: f64 = 1e-6;

/// The undamped modes of `n` coordinates and the derivatives of their eigenvalues and
/// frequencies in each of `p` parameters. Row `i` is mode `i` (ascending frequency, as
/// [`crate::analysis::modal::undamped_modes`]); column `k` is parameter `k` (declaration
/// order).
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencySensitivity {
    /// Eigenvalues `lambda_i = omega_i^2`, 1/s², `n`.
    pub eigenvalues: DVector<f64>,
    /// Natural frequencies `f_i`, Hz, `n`.
    pub frequencies_hz: DVector<f64>,
    /// Mass-normalised mode shapes, one per column, `n x n`.
    pub shapes: DMatrix<f64>,
    /// `d lambda_i / d p_k`, (1/s²) per unit of the parameter, `n x p`.
    pub d_eigenvalues: DMatrix<f64>,
    /// `d f_i / d p_k`, Hz per unit of the parameter, `n x p`.
    pub d_frequencies_hz: DMatrix<f64>,
}

/// The first pair of consecutive (sorted) eigenvalues closer than
/// [`REPEATED_EIGENVALUE_GAP`], as an error.
pub(crate) fn check_distinct(eigenvalues: &[f64]) -> Result<(), SensitivityError> {
    for i in 1..eigenvalues.len() {
        let (a, b) = (eigenvalues[i - 1], eigenvalues[i]);
        let scale = a.abs().max(b.abs());
        let relative_gap = if scale > 0.0 {
            (b - a).abs() / scale
        } else {
            0.0
        };
        if relative_gap < REPEATED_EIGENVALUE_GAP {
            return Err(SensitivityError::RepeatedEigenvalue {
                mode: i,
                other: i - 1,
                relative_gap,
            });
        }
    }
    Ok(())
}

/// The undamped modes of `(M0, K0)` (sizes checked by the caller), every one oscillatory
/// (`lambda_i > 0`, else [`SensitivityError::NotOscillatory`]) and simple (else
/// [`SensitivityError::RepeatedEigenvalue`]): the modes an eigenvalue derivative is defined
/// for.
pub(super) fn oscillatory_modes(
    m0: &DMatrix<f64>,
    k0: &DMatrix<f64>,
) -> Result<Modes, SensitivityError> {
    let modes = undamped_modes_dyn(m0, k0)?;
    check_distinct(&modes.eigenvalues)?;
    if let Some(mode) = modes.eigenvalues.iter().position(|&l| l <= 0.0) {
        return Err(SensitivityError::NotOscillatory {
            mode,
            eigenvalue: modes.eigenvalues[mode],
        });
    }
    Ok(modes)
}

/// `phi^T (K - lambda M) phi` for `n` entries of `phi` and column-major `n x n` slices `k`,
/// `m`, without forming a matrix, summed as nalgebra sums the product
/// `(phi^T (K - lambda M)) phi` of fixed-size matrices (so the fixed-size entry points keep
/// their bits): each entry `t_j = sum_r phi_r (K_rj - lambda M_rj)` of the row, then
/// `sum_j t_j phi_j`, every sum in index order from its first term. Inlined, so that `n` is
/// a constant in the fixed-size entry point and its loops unroll as the fixed-size product's
/// did.
#[inline(always)]
fn quadratic_form(n: usize, phi: &[f64], k: &[f64], m: &[f64], lambda: f64) -> f64 {
    let phi = &phi[..n];
    let mut total = 0.0;
    for (j, (kj, mj)) in k.chunks_exact(n).zip(m.chunks_exact(n)).enumerate() {
        let mut terms = phi
            .iter()
            .zip(kj.iter().zip(mj))
            .map(|(p, (k, m))| p * (k - m * lambda));
        let first = terms.next().unwrap_or(0.0);
        let term = terms.fold(first, |t, x| x + t) * phi[j];
        total = if j == 0 { term } else { term + total };
    }
    total
}

/// The eigenvalue and frequency derivatives of `modes` (of `n >= 1` coordinates) in each
/// parameter whose `(dK0/dp, dM0/dp)` (column-major `n x n` slices, sizes checked by the
/// caller) `d` yields: the arithmetic of both entry points, on the slices of either kind of
/// matrix, so that the fixed-size one copies no derivative.
#[inline(always)]
fn differentiate<'a>(
    modes: Modes,
    n: usize,
    d: impl ExactSizeIterator<Item = (&'a [f64], &'a [f64])>,
) -> FrequencySensitivity {
    let Modes {
        eigenvalues,
        frequencies_hz,
        shapes,
    } = modes;
    let (eigenvalues, frequencies_hz) = (
        DVector::from_vec(eigenvalues),
        DVector::from_vec(frequencies_hz),
    );
    let mut d_eigenvalues = DMatrix::zeros(n, d.len());
    let mut d_frequencies_hz = DMatrix::zeros(n, d.len());
    let four_pi2 = 4.0 * std::f64::consts::PI * std::f64::consts::PI;
    for (k, (dk0, dm0)) in d.enumerate() {
        for (i, phi) in shapes.as_slice().chunks_exact(n).enumerate() {
            let dl = quadratic_form(n, phi, dk0, dm0, eigenvalues[i]);
            d_eigenvalues[(i, k)] = dl;
            d_frequencies_hz[(i, k)] = dl / (2.0 * four_pi2 * frequencies_hz[i]);
        }
    }
    FrequencySensitivity {
        eigenvalues,
        frequencies_hz,
        shapes,
        d_eigenvalues,
        d_frequencies_hz,
    }
}

/// Eigenvalue and frequency derivatives from a linearization of `n` coordinates and its
/// derivatives in `p` parameters (declaration order, as returned by
/// [`LinearSensitivity::linearize_with_sensitivities`]):
///
/// ```text
/// d lambda_i / dp_k = phi_i^T (dK0/dp_k - lambda_i dM0/dp_k) phi_i
/// d f_i / dp_k      = (d lambda_i / dp_k) / (8 pi^2 f_i)
/// ```
///
/// Every mode must be oscillatory (`lambda_i > 0`, else [`SensitivityError::NotOscillatory`])
/// and every eigenvalue simple (else [`SensitivityError::RepeatedEigenvalue`]); matrices of
/// other shapes than `lin.m0` and `lin.b0` imply are an error.
pub fn frequency_sensitivity_dyn(
    lin: &DynLinearization,
    d: &[DynLinearization],
) -> Result<FrequencySensitivity, SensitivityError> {
    let (n, _) = sizes::linearizations(lin, d)?;
    let modes = oscillatory_modes(&lin.m0, &lin.k0)?;
    Ok(differentiate(
        modes,
        n,
        d.iter().map(|x| (x.k0.as_slice(), x.m0.as_slice())),
    ))
}

/// [`frequency_sensitivity_dyn`] of a fixed-size linearization and its derivatives in `P`
/// parameters. Only `M0` and `K0` are copied, for the eigensolver; the derivatives are read
/// in place, since copying all `5 (P + 1)` matrices into a [`DynLinearization`] each would
/// cost more than the formula itself.
pub fn frequency_sensitivity<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
) -> Result<FrequencySensitivity, SensitivityError> {
    if N == 0 {
        // No coordinates: the dynamic core's error (nothing to differentiate).
        return frequency_sensitivity_dyn(&DynLinearization::from(lin), &[]);
    }
    let modes = oscillatory_modes(&dmatrix(&lin.m0), &dmatrix(&lin.k0))?;
    Ok(differentiate(
        modes,
        N,
        d.iter().map(|x| (x.k0.as_slice(), x.m0.as_slice())),
    ))
}

/// [`frequency_sensitivity`] of a model at the operating point `q0`: every natural frequency
/// differentiated in every declared parameter.
pub fn natural_frequency_sensitivities<
    M,
    const N: usize,
    const C: usize,
    const K: usize,
    const P: usize,
>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
) -> Result<FrequencySensitivity, SensitivityError>
where
    M: LinearSensitivity<N, C, K, P>,
{
    use crate::ParameterSet;
    p.validate()?;
    let (lin, d) = M::linearize_with_sensitivities(p, q0);
    frequency_sensitivity(&lin, &d)
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
    use super::*;
    use crate::models::{HeadNeck4, HeadNeck6};
    use nalgebra::SMatrix;

    /// Two masses on springs, `K = diag(k1 + k2, k2) - ...`: exact derivative of the
    /// eigenvalues of a 2-DOF chain in `k2` against central differences of the closed form.
    #[test]
    fn two_dof_chain_matches_the_closed_form() {
        let lin = |k1: f64, k2: f64| {
            let mut l = Linearization::<2, 0>::zeros();
            l.m0 = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, 2.0);
            l.k0 = SMatrix::<f64, 2, 2>::new(k1 + k2, -k2, -k2, k2);
            l
        };
        let (k1, k2) = (300.0, 100.0);
        let mut d = [Linearization::<2, 0>::zeros(); 2];
        d[0].k0 = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, 0.0);
        d[1].k0 = SMatrix::<f64, 2, 2>::new(1.0, -1.0, -1.0, 1.0);
        let s = frequency_sensitivity(&lin(k1, k2), &d).unwrap();
        // Closed form: eigenvalues of M^-1 K, a quadratic's roots.
        let roots = |k1: f64, k2: f64| {
            let (a, b, c) = (2.0, -(2.0 * (k1 + k2) + k2), k1 * k2);
            let disc = (b * b - 4.0 * a * c).sqrt();
            [(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)]
        };
        let h = 1e-4;
        for i in 0..2 {
            let fd1 = (roots(k1 + h, k2)[i] - roots(k1 - h, k2)[i]) / (2.0 * h);
            let fd2 = (roots(k1, k2 + h)[i] - roots(k1, k2 - h)[i]) / (2.0 * h);
            assert!((s.d_eigenvalues[(i, 0)] - fd1).abs() < 1e-8, "{i}");
            assert!((s.d_eigenvalues[(i, 1)] - fd2).abs() < 1e-8, "{i}");
        }
    }

    #[test]
    fn repeated_eigenvalues_are_an_error() {
        let mut l = Linearization::<2, 0>::zeros();
        l.m0 = SMatrix::<f64, 2, 2>::identity();
        l.k0 = SMatrix::<f64, 2, 2>::identity() * 50.0;
        let d = [Linearization::<2, 0>::zeros(); 1];
        let e = frequency_sensitivity(&l, &d).unwrap_err();
        assert!(matches!(
            e,
            SensitivityError::RepeatedEigenvalue {
                mode: 1,
                other: 0,
                ..
            }
        ));
    }

    #[test]
    fn an_unstable_mode_has_no_frequency_derivative() {
        let mut l = Linearization::<1, 0>::zeros();
        l.m0 = SMatrix::<f64, 1, 1>::new(1.0);
        l.k0 = SMatrix::<f64, 1, 1>::new(-4.0);
        let d = [Linearization::<1, 0>::zeros(); 1];
        let e = frequency_sensitivity(&l, &d).unwrap_err();
        assert!(matches!(
            e,
            SensitivityError::NotOscillatory { mode: 0, .. }
        ));
    }

    /// The dynamic core gives the fixed-size entry points' bits on HeadNeck4 and HeadNeck6.
    #[test]
    fn the_dynamic_core_is_the_fixed_size_entry_point() {
        let point = head_neck4_point();
        let fixed = frequency_sensitivity(&point.lin, &point.d).unwrap();
        let dy = point.dynamic();
        let dynamic = frequency_sensitivity_dyn(&dy.lin, &dy.d).unwrap();
        assert_eq!(bits(&dynamic), bits(&fixed));
        assert_eq!(dynamic.d_frequencies_hz.shape(), (4, P4));
        let (p, q0) = head_neck4();
        let model = natural_frequency_sensitivities::<HeadNeck4, 4, 3, 6, P4>(&p, &q0).unwrap();
        assert_eq!(bits(&model), bits(&fixed));
        let point = head_neck6_point();
        let fixed = frequency_sensitivity(&point.lin, &point.d).unwrap();
        let dy = point.dynamic();
        let dynamic = frequency_sensitivity_dyn(&dy.lin, &dy.d).unwrap();
        assert_eq!(bits(&dynamic), bits(&fixed));
        assert_eq!(dynamic.d_eigenvalues.shape(), (6, P6));
        let (p, q0) = head_neck6();
        let model = natural_frequency_sensitivities::<HeadNeck6, 6, 3, 6, P6>(&p, &q0).unwrap();
        assert_eq!(bits(&model), bits(&fixed));
    }

    /// Seven coordinates, a size no generated model has: every eigenvalue and frequency
    /// derivative in every spring and mass against central differences of the eigenvalues,
    /// relative step `1e-5`. Truncation ~`1e-10` relative, rounding ~`1e-16 lambda_max / h`
    /// (~`1e-11` relative here); the tolerance `1e-7 (lambda / p + |d lambda|)` is far above
    /// both and far below a wrong term.
    #[test]
    fn seven_masses_match_central_differences() {
        let p = chain7_parameters();
        let (lin, d) = chain7(&p);
        let s = frequency_sensitivity_dyn(&lin, &d).unwrap();
        assert_eq!(s.d_eigenvalues.shape(), (CHAIN, 2 * CHAIN));
        let modes = |p: &[f64]| {
            let (l, _) = chain7(p);
            undamped_modes_dyn(&l.m0, &l.k0).unwrap()
        };
        for k in 0..p.len() {
            let h = 1e-5 * p[k];
            let (mut up, mut down) = (p.clone(), p.clone());
            up[k] += h;
            down[k] -= h;
            let (a, b) = (modes(&up), modes(&down));
            for i in 0..CHAIN {
                let fd = (a.eigenvalues[i] - b.eigenvalues[i]) / (2.0 * h);
                let exact = s.d_eigenvalues[(i, k)];
                let tol = 1e-7 * (s.eigenvalues[i] / p[k] + exact.abs());
                assert!(
                    (exact - fd).abs() <= tol,
                    "dlambda{i}/dp{k}: {exact} vs {fd}"
                );
                let fd = (a.frequencies_hz[i] - b.frequencies_hz[i]) / (2.0 * h);
                let exact = s.d_frequencies_hz[(i, k)];
                let tol = 1e-7 * (s.frequencies_hz[i] / p[k] + exact.abs());
                assert!((exact - fd).abs() <= tol, "df{i}/dp{k}: {exact} vs {fd}");
            }
        }
    }

    /// Matrices of mismatched sizes, and no coordinates at all, are errors rather than
    /// panics.
    #[test]
    fn mismatched_sizes_are_errors() {
        let (lin, d) = chain7(&chain7_parameters());
        let invalid = |r| matches!(r, Err(SensitivityError::Analysis(_)));
        let mut bad = d.clone();
        bad[3].k0 = DMatrix::zeros(6, 7);
        assert!(invalid(frequency_sensitivity_dyn(&lin, &bad)));
        let mut bad = d.clone();
        bad[0].b0 = DMatrix::zeros(7, 2);
        assert!(invalid(frequency_sensitivity_dyn(&lin, &bad)));
        let mut bad = lin.clone();
        bad.r0 = DVector::zeros(3);
        assert!(invalid(frequency_sensitivity_dyn(&bad, &d)));
        let mut bad = lin.clone();
        bad.c0 = DMatrix::zeros(7, 6);
        assert!(invalid(frequency_sensitivity_dyn(&bad, &d)));
        let empty = DynLinearization::zeros(0, 1);
        assert!(invalid(frequency_sensitivity_dyn(&empty, &[])));
        assert!(
            frequency_sensitivity_dyn(&lin, &[]).is_ok(),
            "no parameters: n x 0"
        );
    }
}
