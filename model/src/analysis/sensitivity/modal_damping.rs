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
//! With all `N` modes at hand the modal expansion of a shape derivative is exact (Fox and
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

use nalgebra::SMatrix;

use super::error::SensitivityError;
use super::frequencies::oscillatory_modes;
use super::frf::damping_and_derivatives_dyn;
use crate::analysis::modal::Damping;
use crate::analysis::AnalysisError;
use crate::runtime::Linearization;

/// The damping matrix of `damping` and its derivative in each of the `P` parameters: the
/// model's `C0`, Rayleigh's `alpha M0 + beta K0` (`alpha`, `beta` fixed) or modal damping
/// (see the module documentation; every mode must be oscillatory and simple).
pub fn damping_sensitivity<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
    damping: Damping,
) -> Result<(SMatrix<f64, N, N>, [SMatrix<f64, N, N>; P]), SensitivityError> {
    let Damping::Modal { ratio } = damping else {
        let (c, dc) = damping_and_derivatives_dyn(
            &crate::dynamic::DynLinearization::from(lin),
            &d.iter()
                .map(crate::dynamic::DynLinearization::from)
                .collect::<Vec<_>>(),
            damping,
        )?;
        return Ok((
            SMatrix::from_column_slice(c.as_slice()),
            std::array::from_fn(|k| SMatrix::from_column_slice(dc[k].as_slice())),
        ));
    };
    if !(ratio.is_finite() && ratio >= 0.0) {
        return Err(SensitivityError::Analysis(AnalysisError::Invalid(format!(
            "a modal damping ratio must be finite and >= 0, got {ratio}"
        ))));
    }
    let modes = oscillatory_modes(
        &crate::analysis::dense::dmatrix(&lin.m0),
        &crate::analysis::dense::dmatrix(&lin.k0),
    )?;
    let phi = SMatrix::<f64, N, N>::from_column_slice(modes.shapes.as_slice());
    let lambda = &modes.eigenvalues;
    let omega: Vec<f64> = lambda.iter().map(|l| l.sqrt()).collect();
    let diag =
        SMatrix::<f64, N, N>::from_fn(|i, j| if i == j { 2.0 * ratio * omega[i] } else { 0.0 });
    let m = lin.m0;
    let c = m * phi * diag * phi.transpose() * m;
    let dc = std::array::from_fn(|k| {
        let (dm, dk) = (d[k].m0, d[k].k0);
        let mut d_phi = SMatrix::<f64, N, N>::zeros();
        let mut d_diag = SMatrix::<f64, N, N>::zeros();
        for i in 0..N {
            let pi = phi.column(i);
            let rhs = (dk - dm * lambda[i]) * pi;
            let dl = pi.dot(&rhs);
            d_diag[(i, i)] = 2.0 * ratio * dl / (2.0 * omega[i]);
            let mut col = pi * (-0.5 * pi.dot(&(dm * pi)));
            for j in (0..N).filter(|&j| j != i) {
                let pj = phi.column(j);
                col += pj * (pj.dot(&rhs) / (lambda[i] - lambda[j]));
            }
            d_phi.set_column(i, &col);
        }
        let right = diag * phi.transpose() * m;
        dm * phi * right
            + m * d_phi * right
            + m * phi * d_diag * phi.transpose() * m
            + m * phi * diag * d_phi.transpose() * m
            + m * phi * diag * phi.transpose() * dm
    });
    Ok((c, dc))
}

#[cfg(test)]
mod tests {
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
        assert!((c - c_of(&p)).norm() <= 1e-12 * c.norm());
        for (k, name) in HeadNeck4Parameters::NAMES.iter().enumerate() {
            let v = p.value(k).unwrap();
            let s = v.abs().max(1e-3);
            let h = 1e-5 * s;
            let mut up = p;
            up.set(name, v + h).unwrap();
            let mut down = p;
            down.set(name, v - h).unwrap();
            let fd = (c_of(&up) - c_of(&down)) / (2.0 * h);
            let err = (fd - dc[k]).norm();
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
}
