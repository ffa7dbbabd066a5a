//! Static equilibrium of any generated model: the configuration where the static residual
//! `r(q, 0, 0, base at rest)` vanishes, by Newton's method on the generated stiffness K0.

use std::fmt;

use nalgebra::{DVector, SVector};

use crate::dynamic::{DynBase, DynModel, GeneratedWithoutSensitivities};
use crate::{Model, ModelError, ParameterSet};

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
    /// Invalid parameters (the model's error is the [`std::error::Error::source`]).
    Model(ModelError),
    /// The starting configuration contains NaN or infinity.
    NonFiniteStart {
        /// Index of the first non-finite coordinate.
        index: usize,
    },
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
            EquilibriumError::NonFiniteStart { index } => write!(
                f,
                "the starting configuration is not finite (coordinate {index})"
            ),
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
///
/// Each iteration solves `K0(q) s = -r(q)` and takes `q + t s` with the largest
/// `t = 1, 1/2, 1/4, ...` (down to `1e-6`) that lowers `|r|`. It stops when
/// `|r| <= 1e-12 (1 + |r(start)|)`, after at most 100 iterations
/// ([`EquilibriumError::NoConvergence`]); a singular K0 is [`EquilibriumError::SingularStiffness`].
pub fn static_equilibrium<M, const N: usize, const C: usize, const K: usize>(
    p: &M::Parameters,
    start: SVector<f64, N>,
) -> Result<Equilibrium<N>, EquilibriumError>
where
    M: Model<N, C, K>,
{
    p.validate().map_err(EquilibriumError::Model)?;
    let mut values = vec![0.0; M::Parameters::NAMES.len()];
    p.write_values(&mut values);
    let model = GeneratedWithoutSensitivities::<M, N, C, K>::new();
    let e = static_equilibrium_dyn(&model, &values, start.as_slice())?;
    Ok(Equilibrium {
        q: SVector::<f64, N>::from_column_slice(e.q.as_slice()),
        iterations: e.iterations,
        residual_norm: e.residual_norm,
    })
}

/// [`Equilibrium`] of a model whose size is known at run time.
#[derive(Debug, Clone, PartialEq)]
pub struct DynEquilibrium {
    /// The equilibrium configuration.
    pub q: DVector<f64>,
    /// Newton iterations used.
    pub iterations: usize,
    /// Norm of the static residual at `q`.
    pub residual_norm: f64,
}

/// [`static_equilibrium`] of any [`DynModel`]: parameters in declaration order, the start one
/// value per coordinate.
pub fn static_equilibrium_dyn(
    model: &dyn DynModel,
    p: &[f64],
    start: &[f64],
) -> Result<DynEquilibrium, EquilibriumError> {
    model.validate(p).map_err(EquilibriumError::Model)?;
    let n = model.dof();
    if start.len() != n {
        return Err(EquilibriumError::Model(ModelError::Invalid(format!(
            "the start has {} values, the model has {n} coordinates",
            start.len()
        ))));
    }
    if let Some(index) = start.iter().position(|v| !v.is_finite()) {
        return Err(EquilibriumError::NonFiniteStart { index });
    }
    let zero = vec![0.0; n];
    let rest = DynBase::at_rest(model.channel_count());
    let residual = |q: &DVector<f64>| {
        model
            .residual(p, q.as_slice(), &zero, &zero, &rest)
            .map_err(EquilibriumError::Model)
    };
    // the norm summed as nalgebra sums a fixed-size vector's (`dense::dot`), so that a
    // generated model reached through the dynamic interface takes the same Newton steps
    let norm = |v: &DVector<f64>| crate::analysis::dense::dot(v, v).sqrt();
    let mut q = DVector::from_column_slice(start);
    let mut r = residual(&q)?;
    let scale = 1.0 + norm(&r);
    for it in 0..100 {
        let r_norm = norm(&r);
        if r_norm <= 1e-12 * scale {
            return Ok(DynEquilibrium {
                q,
                iterations: it,
                residual_norm: r_norm,
            });
        }
        let k0 = model
            .linearize(p, q.as_slice())
            .map_err(EquilibriumError::Model)?
            .k0;
        let step = k0
            .lu()
            .solve(&(-&r))
            .ok_or(EquilibriumError::SingularStiffness)?;
        let mut t = 1.0;
        loop {
            let trial = &q + &step * t;
            let rt = residual(&trial)?;
            if norm(&rt) < r_norm || t < 1e-6 {
                q = trial;
                r = rt;
                break;
            }
            t *= 0.5;
        }
    }
    Err(EquilibriumError::NoConvergence {
        residual_norm: norm(&r),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::{HeadNeck4, HeadNeck4Parameters};
    use crate::Base;

    crate::lagrangian! {
        /// A pendulum on a torsion spring of neutral angle `theta0`: the static equation is
        /// `k (theta - theta0) + m g l sin(theta) = 0`.
        SpringPendulum {
            coordinates { theta [rad] }
            parameters {
                m [kg] > 0, l [m] > 0, g [m / s^2] >= 0, k [N * m / rad] >= 0, theta0 [rad]
            }
            let bob = [l * sin(theta), 0, -l * cos(theta)];
            kinetic = m / 2 * dot(dt(bob), dt(bob));
            potential = k / 2 * (theta - theta0)^2 + m * g * bob.z;
        }
    }

    fn pendulum(k: f64) -> SpringPendulumParameters {
        SpringPendulumParameters {
            m: 2.0,
            l: 0.5,
            g: 9.81,
            k,
            theta0: 1.0,
        }
    }

    /// Central-difference Jacobian of the static residual at `q`.
    fn static_jacobian<M: Model<N, C, K>, const N: usize, const C: usize, const K: usize>(
        p: &M::Parameters,
        q: &SVector<f64, N>,
    ) -> nalgebra::SMatrix<f64, N, N> {
        let zero = SVector::<f64, N>::zeros();
        let r = |q: &SVector<f64, N>| M::residual(p, q, &zero, &zero, &Base::at_rest());
        let h = 1e-6;
        nalgebra::SMatrix::<f64, N, N>::from_fn(|i, j| {
            let mut e = SVector::<f64, N>::zeros();
            e[j] = h;
            (r(&(q + e))[i] - r(&(q - e))[i]) / (2.0 * h)
        })
    }

    #[test]
    fn spring_pendulum_equilibrium_solves_the_static_equation() {
        let p = pendulum(20.0);
        let eq = static_equilibrium::<SpringPendulum, 1, 0, 0>(&p, SVector::zeros()).unwrap();
        let th = eq.q[0];
        // Gravity pulls the bob back from the spring's neutral angle 1 rad.
        assert!(th > 0.0 && th < 1.0, "theta = {th}");
        let analytic = p.k * (th - p.theta0) + p.m * p.g * p.l * th.sin();
        assert!(analytic.abs() < 1e-10, "static equation {analytic:e}");
        assert!(eq.residual_norm < 1e-10 && eq.iterations > 0, "{eq:?}");
        // K0 is the Jacobian of the static residual: k + m g l cos(theta).
        let k0 = SpringPendulum::linearize(&p, &eq.q).k0;
        let fd = static_jacobian::<SpringPendulum, 1, 0, 0>(&p, &eq.q);
        let exact = p.k + p.m * p.g * p.l * th.cos();
        assert!((k0[(0, 0)] - exact).abs() < 1e-12 * exact, "{k0}");
        assert!(
            (k0[(0, 0)] - fd[(0, 0)]).abs() < 1e-7 * exact,
            "{k0} vs {fd}"
        );
        // Started at the answer, no iteration is needed.
        let again = static_equilibrium::<SpringPendulum, 1, 0, 0>(&p, eq.q).unwrap();
        assert_eq!(again.iterations, 0);
    }

    #[test]
    fn head_neck4_stiffness_is_the_jacobian_at_its_equilibrium() {
        let p = HeadNeck4Parameters::representative();
        let start = SVector::<f64, 4>::new(0.2, 0.1, 0.3, -0.1);
        let eq = static_equilibrium::<HeadNeck4, 4, 3, 6>(&p, start).unwrap();
        let zero = SVector::<f64, 4>::zeros();
        let r = HeadNeck4::residual(&p, &eq.q, &zero, &zero, &Base::at_rest());
        assert!(r.norm() < 1e-9, "residual {r}");
        let k0 = HeadNeck4::linearize(&p, &eq.q).k0;
        let fd = static_jacobian::<HeadNeck4, 4, 3, 6>(&p, &eq.q);
        let err = (k0 - fd).abs().max() / k0.abs().max();
        assert!(err < 1e-7, "K0 vs finite differences: {err:e}\n{k0}\n{fd}");
    }

    #[test]
    fn bad_starts_and_parameters_are_typed_errors() {
        let p = pendulum(20.0);
        let start = SVector::<f64, 1>::new(f64::NAN);
        let e = static_equilibrium::<SpringPendulum, 1, 0, 0>(&p, start).unwrap_err();
        assert_eq!(e, EquilibriumError::NonFiniteStart { index: 0 });
        assert!(e.to_string().contains("not finite"), "{e}");
        // No spring, horizontal: K0 = m g l cos(pi / 2) is zero up to rounding (6e-17 m g l,
        // so the factorization still succeeds), the Newton step is astronomically long and
        // the line search cannot recover: a typed failure, not a wrong answer.
        let start = SVector::<f64, 1>::new(std::f64::consts::FRAC_PI_2);
        let e = static_equilibrium::<SpringPendulum, 1, 0, 0>(&pendulum(0.0), start);
        let stuck = match e {
            Err(EquilibriumError::NoConvergence { residual_norm }) => residual_norm > 1.0,
            _ => false,
        };
        assert!(stuck, "{e:?}");
        // Invalid parameters are wrapped, with the model's error as the source.
        let bad = SpringPendulumParameters { m: -1.0, ..p };
        let e = static_equilibrium::<SpringPendulum, 1, 0, 0>(&bad, SVector::zeros()).unwrap_err();
        let inner = std::error::Error::source(&e).expect("the model error");
        let inner = inner.downcast_ref::<ModelError>().expect("a ModelError");
        assert!(matches!(inner, ModelError::InvalidParameter { name, .. } if name == "m"));
        assert_eq!(e, EquilibriumError::Model(inner.clone()));
    }
}
