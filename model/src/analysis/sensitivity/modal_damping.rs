//! Derivatives of the modal damping matrix, so that the frequency response under the modal
//! damping the case study uses ([`Damping::Modal`]) has exact parameter sensitivities too.
//!
//! Modal damping gives every undamped mode the same ratio `zeta`:
//!
//! ```text
//! C = M0 Phi D Phi^T M0,    D = diag(2 zeta omega_i),   omega_i = sqrt(lambda_i)
//! ```
//!
//! with the mass-normalised shapes `Phi` of `K0 phi = lambda M0 phi`
//! ([`crate::analysis::modal::damping_matrix`]). Its derivative needs those of the shapes.
//! With all `n` modes at hand the modal expansion of a shape derivative is exact (Fox and
//! Kapoor 1968; the shapes span the space), for simple eigenvalues:
//!
//! ```text
//! d phi_i = sum_{j != i} phi_j  phi_j^T (dK0 - lambda_i dM0) phi_i / (lambda_i - lambda_j)
//!           - 1/2 (phi_i^T dM0 phi_i) phi_i
//! d lambda_i = phi_i^T (dK0 - lambda_i dM0) phi_i,     d omega_i = d lambda_i / (2 omega_i)
//! dC = dM0 Phi D Phi^T M0 + M0 dPhi D Phi^T M0 + M0 Phi dD Phi^T M0
//!      + M0 Phi D dPhi^T M0 + M0 Phi D Phi^T dM0
//! ```
//!
//! The second term of `d phi_i` keeps the mass normalisation (`d(phi^T M0 phi) = 0`). A
//! shape's sign is arbitrary, but `C` is even in every `phi_i`, so the result is not. Repeated
//! eigenvalues are refused as in [`super::frequencies`]; `C` itself is smooth through them,
//! but the expansion divides by the gap.

use nalgebra::DMatrix;

use super::error::SensitivityError;
use super::frequencies::oscillatory_modes;
use super::frf::damping_and_derivatives_dyn;
use super::sizes;
use crate::analysis::dense::{dot, product};
use crate::analysis::modal::Damping;
use crate::analysis::AnalysisError;
use crate::dynamic::DynLinearization;
use crate::runtime::Linearization;

/// The `n x n` damping matrix of `damping` and its derivative in each of the `p` parameters,
/// for a linearization of `n` coordinates: the model's `C0`, Rayleigh's `alpha M0 + beta K0`
/// (`alpha`, `beta` fixed) or modal damping (see the module documentation for the formula;
/// every mode must be oscillatory and simple). Matrices of other shapes than `lin.m0` and
/// `lin.b0` imply are an error.
///
/// The products are [`product`] and the dot products [`dot`], in the order the fixed-size
/// arithmetic ran them, so that the fixed-size entry point and a model reached through the
/// dynamic interface keep the bits it gave.
pub fn damping_sensitivity_dyn(
    lin: &DynLinearization,
    d: &[DynLinearization],
    damping: Damping,
) -> Result<(DMatrix<f64>, Vec<DMatrix<f64>>), SensitivityError> {
    let (n, _) = sizes::linearizations(lin, d)?;
    let Damping::Modal { ratio } = damping else {
        return damping_and_derivatives_dyn(lin, d, damping);
    };
    if !(ratio.is_finite() && ratio >= 0.0) {
        return Err(SensitivityError::Analysis(AnalysisError::Invalid(format!(
            "a modal damping ratio must be finite and >= 0, got {ratio}"
        ))));
    }
    let modes = oscillatory_modes(&lin.m0, &lin.k0)?;
    let phi = &modes.shapes;
    let phi_t = phi.transpose();
    let lambda = &modes.eigenvalues;
    let omega: Vec<f64> = lambda.iter().map(|l| l.sqrt()).collect();
    let diag = DMatrix::from_fn(
        n,
        n,
        |i, j| if i == j { 2.0 * ratio * omega[i] } else { 0.0 },
    );
    let m = &lin.m0;
    // The left factors `M0 Phi`, `M0 Phi D` and `M0 Phi D Phi^T` recur in C and in every
    // term of dC: computed once, each the same product the left-to-right chains formed.
    let m_phi = product(m, phi);
    let m_phi_diag = product(&m_phi, &diag);
    let m_phi_diag_phi_t = product(&m_phi_diag, &phi_t);
    let c = product(&m_phi_diag_phi_t, m);
    let right = product(&product(&diag, &phi_t), m);
    let dc = d
        .iter()
        .map(|x| {
            let (dm, dk) = (&x.m0, &x.k0);
            let mut d_phi = DMatrix::<f64>::zeros(n, n);
            let mut d_diag = DMatrix::<f64>::zeros(n, n);
            for i in 0..n {
                let pi = phi.column(i);
                let rhs = (dk - dm * lambda[i]) * pi;
                let dl = dot(&pi, &rhs);
                d_diag[(i, i)] = 2.0 * ratio * dl / (2.0 * omega[i]);
                let mut col = pi * (-0.5 * dot(&pi, &(dm * pi)));
                for j in (0..n).filter(|&j| j != i) {
                    let pj = phi.column(j);
                    col += pj * (dot(&pj, &rhs) / (lambda[i] - lambda[j]));
                }
                d_phi.set_column(i, &col);
            }
            product(&product(dm, phi), &right)
                + product(&product(m, &d_phi), &right)
                + product(&product(&product(&m_phi, &d_diag), &phi_t), m)
                + product(&product(&m_phi_diag, &d_phi.transpose()), m)
                + product(&m_phi_diag_phi_t, dm)
        })
        .collect();
    Ok((c, dc))
}

/// [`damping_sensitivity_dyn`] of a fixed-size linearization and its derivatives in `P`
/// parameters.
pub fn damping_sensitivity<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
    damping: Damping,
) -> Result<(DMatrix<f64>, Vec<DMatrix<f64>>), SensitivityError> {
    damping_sensitivity_dyn(&DynLinearization::from(lin), &sizes::dynamic(d), damping)
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
    use super::*;
    use crate::analysis::modal::damping_matrix;
    use crate::models::{HeadNeck4, HeadNeck4Parameters};
    use crate::ParameterSet;
    use nalgebra::Vector4;

    /// The exact `dC/dp` against central differences of
    /// [`crate::analysis::modal::damping_matrix`] for every parameter of HeadNeck4 at a flexed
    /// posture. Step `1e-5` of the parameter's size: truncation ~`1e-10 |C|`, rounding of the
    /// eigensolver ~`1e-16 / 1e-5 = 1e-11` relative; the tolerance `1e-7` relative to
    /// `|C| / s + |dC|` is far above both and far below a wrong term (each is of size `|dC|`).
    #[test]
    fn modal_damping_derivatives_are_central_differences() {
        let p = HeadNeck4Parameters::representative();
        let q0 = Vector4::new(0.1, 0.05, 0.15, 0.05);
        let damping = Damping::Modal { ratio: 0.19 };
        let (lin, d) = HeadNeck4::linearize_with_sensitivities(&p, &q0);
        let (c, dc) = damping_sensitivity(&lin, &d, damping).unwrap();
        let c_of = |p: &HeadNeck4Parameters| {
            let l = HeadNeck4::linearize(p, &q0);
            damping_matrix(&l.m0, &l.c0, &l.k0, damping).unwrap()
        };
        assert!((&c - c_of(&p)).norm() <= 1e-12 * c.norm());
        for (k, name) in HeadNeck4Parameters::NAMES.iter().enumerate() {
            let v = p.value(k).unwrap();
            let s = v.abs().max(1e-3);
            let h = 1e-5 * s;
            let mut up = p;
            up.set(name, v + h).unwrap();
            let mut down = p;
            down.set(name, v - h).unwrap();
            let fd = (c_of(&up) - c_of(&down)) / (2.0 * h);
            let err = (fd - &dc[k]).norm();
            assert!(
                err <= 1e-7 * (c.norm() / s + dc[k].norm()),
                "dC/d{name}: error {err:e}, |dC| {:e}",
                dc[k].norm()
            );
        }
    }

    #[test]
    fn other_dampings_and_bad_ratios() {
        let p = HeadNeck4Parameters::representative();
        let q0 = Vector4::new(0.1, 0.05, 0.15, 0.05);
        let (lin, d) = HeadNeck4::linearize_with_sensitivities(&p, &q0);
        let rayleigh = Damping::Rayleigh {
            alpha: 0.5,
            beta: 0.01,
        };
        let (c, dc) = damping_sensitivity(&lin, &d, rayleigh).unwrap();
        assert_eq!(c, lin.m0 * 0.5 + lin.k0 * 0.01);
        assert_eq!(dc[0], d[0].m0 * 0.5 + d[0].k0 * 0.01);
        let bad = Damping::Modal { ratio: -0.1 };
        assert!(damping_sensitivity(&lin, &d, bad).is_err());
    }

    /// The dynamic core gives the fixed-size entry point's bits on HeadNeck4 and HeadNeck6
    /// for every kind of damping (HeadNeck6's products are 6 x 6, where nalgebra's own
    /// dynamic product would sum in another order).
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
            for damping in [Damping::Modal { ratio: 0.19 }, rayleigh, Damping::Model] {
                let fixed = damping_sensitivity(&point.lin, &point.d, damping).unwrap();
                let dynamic = damping_sensitivity_dyn(&dy.lin, &dy.d, damping).unwrap();
                assert_eq!(bits(&dynamic), bits(&fixed), "{damping:?}");
                assert_eq!((fixed.0.shape(), fixed.1.len()), ((N, N), P));
            }
        }
        check(&head_neck4_point());
        check(&head_neck6_point());
    }

    /// Seven coordinates, a size no generated model has (every product of the formula 7 x 7):
    /// the modal damping matrix's derivatives in every spring and mass against central
    /// differences of [`crate::analysis::modal::damping_matrix_dyn`], with the step and
    /// tolerance of the HeadNeck4 test above.
    #[test]
    fn seven_masses_match_central_differences() {
        let p = chain7_parameters();
        let (lin, d) = chain7(&p);
        let damping = Damping::Modal { ratio: 0.19 };
        let (c, dc) = damping_sensitivity_dyn(&lin, &d, damping).unwrap();
        assert_eq!((dc.len(), dc[0].shape()), (2 * CHAIN, (CHAIN, CHAIN)));
        let c_of = |p: &[f64]| {
            let (l, _) = chain7(p);
            crate::analysis::modal::damping_matrix_dyn(&l.m0, &l.c0, &l.k0, damping).unwrap()
        };
        assert!((&c - c_of(&p)).norm() <= 1e-12 * c.norm());
        for k in 0..p.len() {
            let h = 1e-5 * p[k];
            let (mut up, mut down) = (p.clone(), p.clone());
            up[k] += h;
            down[k] -= h;
            let fd = (c_of(&up) - c_of(&down)) / (2.0 * h);
            let err = (fd - &dc[k]).norm();
            assert!(
                err <= 1e-7 * (c.norm() / p[k] + dc[k].norm()),
                "dC/dp{k}: error {err:e}, |dC| {:e}",
                dc[k].norm()
            );
        }
    }

    /// Sizes that do not agree are errors, never panics, for every kind of damping.
    #[test]
    fn mismatched_sizes_are_errors() {
        let (lin, mut d) = chain7(&chain7_parameters());
        d[5].m0 = DMatrix::zeros(7, 5);
        for damping in [Damping::Modal { ratio: 0.19 }, Damping::Model] {
            assert!(matches!(
                damping_sensitivity_dyn(&lin, &d, damping),
                Err(SensitivityError::Analysis(AnalysisError::Invalid(_)))
            ));
        }
    }
}
