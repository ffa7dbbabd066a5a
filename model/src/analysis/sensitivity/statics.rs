//! Sensitivity of the static equilibrium, by the implicit function theorem.
//!
//! At a static equilibrium `r0(q0(p), p) = 0`. Differentiating in `p` (with `K0 = dr0/dq0`):
//!
//! ```text
//! K0 dq0/dp + dr0/dp = 0    =>    dq0/dp = -K0^-1 dr0/dp
//! ```
//!
//! It exists where `K0` is non-singular (an isolated equilibrium). `q0` must be an
//! equilibrium of the parameters, e.g. from [`crate::analysis::statics::static_equilibrium`];
//! elsewhere the formula differentiates nothing meaningful.

use nalgebra::DMatrix;

use super::error::SensitivityError;
use super::sizes;
use crate::dynamic::DynLinearization;
use crate::runtime::Linearization;

/// `dq0_i / dp_k = -(K0^-1 dr0/dp_k)_i` (`n x p`; row: coordinate, column: parameter in
/// declaration order) at the static equilibrium a linearization of `n` coordinates is taken
/// about, from its derivatives in `p` parameters. A singular `K0` is
/// [`SensitivityError::SingularStiffness`]; matrices of other shapes than `lin.m0` and
/// `lin.b0` imply are an error.
pub fn equilibrium_sensitivity_dyn(
    lin: &DynLinearization,
    d: &[DynLinearization],
) -> Result<DMatrix<f64>, SensitivityError> {
    let (n, _) = sizes::linearizations(lin, d)?;
    let lu = lin.k0.clone().lu();
    let mut out = DMatrix::zeros(n, d.len());
    for (k, dk) in d.iter().enumerate() {
        let dq = lu
            .solve(&(-&dk.r0))
            .ok_or(SensitivityError::SingularStiffness)?;
        if !dq.iter().all(|v| v.is_finite()) {
            return Err(SensitivityError::SingularStiffness);
        }
        out.set_column(k, &dq);
    }
    Ok(out)
}

/// [`equilibrium_sensitivity_dyn`] of a fixed-size linearization and its derivatives in `P`
/// parameters.
pub fn equilibrium_sensitivity<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
) -> Result<DMatrix<f64>, SensitivityError> {
    equilibrium_sensitivity_dyn(&DynLinearization::from(lin), &sizes::dynamic(d))
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
    use super::*;
    use nalgebra::DVector;

    /// A spring `k (q - q_rest)` against a constant load `f`: `q0 = q_rest + f / k`, so
    /// `dq0/dk = -f / k^2` and `dq0/df = 1 / k`.
    #[test]
    fn a_preloaded_spring_moves_as_the_closed_form() {
        let (k, f) = (200.0, 30.0);
        let mut lin = Linearization::<1, 0>::zeros();
        lin.k0[(0, 0)] = k;
        let q0 = 0.1 + f / k;
        // r0 = k (q0 - q_rest) - f: dr0/dk = q0 - q_rest, dr0/df = -1.
        let mut d = [Linearization::<1, 0>::zeros(); 2];
        d[0].r0[0] = q0 - 0.1;
        d[1].r0[0] = -1.0;
        let s = equilibrium_sensitivity(&lin, &d).unwrap();
        assert!((s[(0, 0)] + f / (k * k)).abs() < 1e-15);
        assert!((s[(0, 1)] - 1.0 / k).abs() < 1e-15);
    }

    #[test]
    fn a_singular_stiffness_is_an_error() {
        let lin = Linearization::<1, 0>::zeros();
        let mut d = [Linearization::<1, 0>::zeros(); 1];
        d[0].r0[0] = 1.0;
        assert_eq!(
            equilibrium_sensitivity(&lin, &d),
            Err(SensitivityError::SingularStiffness)
        );
    }

    /// The dynamic core gives the fixed-size entry point's bits on HeadNeck4 and HeadNeck6
    /// (the postures are not equilibria, which the formula does not check: the bits are the
    /// point).
    #[test]
    fn the_dynamic_core_is_the_fixed_size_entry_point() {
        let point = head_neck4_point();
        let dy = point.dynamic();
        let fixed = equilibrium_sensitivity(&point.lin, &point.d).unwrap();
        assert_eq!(fixed.shape(), (4, P4));
        assert_eq!(
            bits(&equilibrium_sensitivity_dyn(&dy.lin, &dy.d).unwrap()),
            bits(&fixed)
        );
        let point = head_neck6_point();
        let dy = point.dynamic();
        let fixed = equilibrium_sensitivity(&point.lin, &point.d).unwrap();
        assert_eq!(
            bits(&equilibrium_sensitivity_dyn(&dy.lin, &dy.d).unwrap()),
            bits(&fixed)
        );
    }

    /// Seven coordinates, a size no generated model has: the chain of
    /// [`chain7`] hanging under its weights, `r0 = K q0 - g M 1`, at its equilibrium
    /// `q0 = g K^-1 M 1`, so `dr0/dk_i = (dK/dk_i) q0` and `dr0/dm_i = -g e_i`. The
    /// equilibrium's derivatives against central differences of `q0(p)`, relative step
    /// `1e-5` (the solve is exact to rounding: tolerance `1e-8` relative).
    #[test]
    fn seven_masses_match_central_differences() {
        let g = 9.81;
        let p = chain7_parameters();
        let q_of = |p: &[f64]| {
            let (l, _) = chain7(p);
            l.k0.clone().lu().solve(&(l.m0.column_sum() * g)).unwrap()
        };
        let q0 = q_of(&p);
        let (mut lin, mut d) = chain7(&p);
        lin.r0 = &lin.k0 * &q0 - lin.m0.column_sum() * g;
        assert!(lin.r0.norm() < 1e-12 * q0.norm() * lin.k0.norm());
        for (k, dk) in d.iter_mut().enumerate() {
            dk.r0 = if k < CHAIN {
                &dk.k0 * &q0
            } else {
                DVector::from_fn(CHAIN, |i, _| if i == k - CHAIN { -g } else { 0.0 })
            };
        }
        let s = equilibrium_sensitivity_dyn(&lin, &d).unwrap();
        assert_eq!(s.shape(), (CHAIN, 2 * CHAIN));
        for k in 0..p.len() {
            let h = 1e-5 * p[k];
            let (mut up, mut down) = (p.clone(), p.clone());
            up[k] += h;
            down[k] -= h;
            let fd = (q_of(&up) - q_of(&down)) / (2.0 * h);
            let err = (&fd - s.column(k)).norm();
            assert!(
                err <= 1e-8 * (q0.norm() / p[k] + fd.norm()),
                "dq0/dp{k}: error {err:e}"
            );
        }
    }

    #[test]
    fn mismatched_sizes_are_errors() {
        let (lin, mut d) = chain7(&chain7_parameters());
        d[1].r0 = DVector::zeros(6);
        assert!(matches!(
            equilibrium_sensitivity_dyn(&lin, &d),
            Err(SensitivityError::Analysis(_))
        ));
    }
}
