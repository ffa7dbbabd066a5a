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

use nalgebra::SMatrix;

use crate::analysis::dense::{dmatrix, dvector};

use super::error::SensitivityError;
use crate::runtime::Linearization;

/// `dq0_i / dp_k` (row: coordinate, column: parameter in declaration order) at the static
/// equilibrium the linearization is taken about.
pub fn equilibrium_sensitivity<const N: usize, const C: usize, const P: usize>(
    lin: &Linearization<N, C>,
    d: &[Linearization<N, C>; P],
) -> Result<SMatrix<f64, N, P>, SensitivityError> {
    // A dynamic copy: see `crate::analysis::dense`.
    let lu = dmatrix(&lin.k0).lu();
    let mut out = SMatrix::<f64, N, P>::zeros();
    for (k, dk) in d.iter().enumerate() {
        let dq = lu
            .solve(&(-dvector(&dk.r0)))
            .ok_or(SensitivityError::SingularStiffness)?;
        if !dq.iter().all(|v| v.is_finite()) {
            return Err(SensitivityError::SingularStiffness);
        }
        for i in 0..N {
            out[(i, k)] = dq[i];
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
