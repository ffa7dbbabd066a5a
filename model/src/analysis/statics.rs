//! Static equilibrium of any generated model: the configuration where the static residual
//! `r(q, 0, 0, base at rest)` vanishes, by Newton's method on the generated stiffness K0.

use std::fmt;

use nalgebra::SVector;

use crate::analysis::dense;
use crate::{Base, Model, ModelError, ParameterSet};

/// A static equilibrium found by Newton's method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium<const N: usize> {
    /// The equilibrium configuration.
    pub q: SVector<f64, N>,
    /// Newton iterations used.
    pub iterations: usize,
    /// Norm of the static residual at `q`.
    pub residual_norm: f64,
}

/// Why the static equilibrium could not be found.
#[derive(Debug, Clone, PartialEq)]
pub enum EquilibriumError {
    /// Invalid parameters.
    Model(ModelError),
    /// The stiffness matrix K0 is singular along the way.
    SingularStiffness,
    /// No convergence within the iteration limit.
    NoConvergence {
        /// Residual norm at the last iterate.
        residual_norm: f64,
    },
}

impl fmt::Display for EquilibriumError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EquilibriumError::Model(e) => write!(f, "{e}"),
            EquilibriumError::SingularStiffness => {
                write!(
                    f,
                    "the stiffness matrix is singular: no unique static equilibrium nearby"
                )
            }
            EquilibriumError::NoConvergence { residual_norm } => write!(
                f,
                "Newton's method did not converge (static residual {residual_norm:.3e})"
            ),
        }
    }
}

impl std::error::Error for EquilibriumError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            EquilibriumError::Model(e) => Some(e),
            _ => None,
        }
    }
}

/// Solves `r(q, 0, 0, base at rest) = 0` by Newton's method with the exact Jacobian K0 of the
/// generated linearization and a backtracking line search, from `start`.
pub fn static_equilibrium<M, const N: usize, const C: usize, const K: usize>(
    p: &M::Parameters,
    start: SVector<f64, N>,
) -> Result<Equilibrium<N>, EquilibriumError>
where
    M: Model<N, C, K>,
{
    p.validate().map_err(EquilibriumError::Model)?;
    if !start.iter().all(|v| v.is_finite()) {
        return Err(EquilibriumError::Model(ModelError::NonFinite(
            "the starting configuration",
        )));
    }
    let zero = SVector::<f64, N>::zeros();
    let rest = Base::<C>::at_rest();
    let residual = |q: &SVector<f64, N>| M::residual(p, q, &zero, &zero, &rest);
    let mut q = start;
    let mut r = residual(&q);
    let scale = 1.0 + r.norm();
    for it in 0..100 {
        let norm = r.norm();
        if norm <= 1e-12 * scale {
            return Ok(Equilibrium {
                q,
                iterations: it,
                residual_norm: norm,
            });
        }
        let k0 = dense::dmatrix(&M::linearize(p, &q).k0);
        let step = k0
            .lu()
            .solve(&dense::dvector(&(-r)))
            .and_then(|s| dense::svector::<N>(&s))
            .ok_or(EquilibriumError::SingularStiffness)?;
        let mut t = 1.0;
        loop {
            let trial = q + step * t;
            let rt = residual(&trial);
            if rt.norm() < norm || t < 1e-6 {
                q = trial;
                r = rt;
                break;
            }
            t *= 0.5;
        }
    }
    Err(EquilibriumError::NoConvergence {
        residual_norm: r.norm(),
    })
}
