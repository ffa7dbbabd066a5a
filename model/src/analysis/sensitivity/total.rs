//! Total derivatives at a static equilibrium that moves with the parameters.
//!
//! The generated derivatives ([`crate::runtime::LinearSensitivity`]) are partial: `q0` held
//! fixed. When the analyses linearize about a static equilibrium `q0(p)` (`r0(q0(p), p) = 0`),
//! every matrix `X` of the linearization (and of the outputs') moves with `q0` as well:
//!
//! ```text
//! dX/dp_k (total) = dX/dp_k (partial) + sum_j dX/dq_j  dq0_j/dp_k,
//! dq0/dp = -K0^-1 dr0/dp                              (super::statics, implicit function theorem)
//! ```
//!
//! Substituting these total derivatives for the partial ones in any analysis of this module
//! ([`super::frequency_sensitivity`], [`super::damped_sensitivity`], the frequency response,
//! [`super::peak`]) gives that analysis's total derivative, because each is a function of the
//! matrices alone. The second-order information `dX/dq_j` is not generated; it is a central
//! difference of the generated (exact) linearization in `q` alone, with step
//! [`COORDINATE_STEP`]` max(1, |q_j|)`: the entries are smooth trigonometric polynomials of
//! the coordinates with derivatives of the entries' size, so truncation is ~`1e-12` and
//! rounding ~`1e-16 / 1e-6 = 1e-10` of an entry's size (tests: against central differences
//! of the re-solved equilibrium, to `1e-6` relative). The total `r0` derivative is zero up to
//! that error (`dr0/dp + K0 dq0/dp = 0`).

use nalgebra::{SMatrix, SVector};

use super::error::SensitivityError;
use super::statics::equilibrium_sensitivity;
use crate::runtime::{LinearSensitivity, Linearization, OutputLinearization};

/// The relative step of the central differences in the coordinates (see the module docs).
pub const COORDINATE_STEP: f64 = 1e-6;

/// The linearizations at a static equilibrium and their total derivatives in each of `P`
/// parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct TotalSensitivity<const N: usize, const C: usize, const K: usize, const P: usize> {
    /// The linearization at the equilibrium.
    pub lin: Linearization<N, C>,
    /// Its total derivatives, one per parameter in declaration order.
    pub d: [Linearization<N, C>; P],
    /// The output linearization at the equilibrium.
    pub out: OutputLinearization<N, C, K>,
    /// Its total derivatives.
    pub d_out: [OutputLinearization<N, C, K>; P],
    /// `dq0_i / dp_k` (row: coordinate, column: parameter), the equilibrium's motion.
    pub dq0: SMatrix<f64, N, P>,
}

/// `x + a y`, entrywise.
fn lin_axpy<const N: usize, const C: usize>(
    x: &Linearization<N, C>,
    a: f64,
    y: &Linearization<N, C>,
) -> Linearization<N, C> {
    Linearization {
        m0: x.m0 + y.m0 * a,
        c0: x.c0 + y.c0 * a,
        k0: x.k0 + y.k0 * a,
        b0: x.b0 + y.b0 * a,
        r0: x.r0 + y.r0 * a,
    }
}

/// `x + a y`, entrywise.
fn out_axpy<const N: usize, const C: usize, const K: usize>(
    x: &OutputLinearization<N, C, K>,
    a: f64,
    y: &OutputLinearization<N, C, K>,
) -> OutputLinearization<N, C, K> {
    OutputLinearization {
        value0: x.value0 + y.value0 * a,
        p_q: x.p_q + y.p_q * a,
        p_base: x.p_base + y.p_base * a,
        a_qdd: x.a_qdd + y.a_qdd * a,
        a_qd: x.a_qd + y.a_qd * a,
        a_q: x.a_q + y.a_q * a,
        a_base: x.a_base + y.a_base * a,
    }
}

/// The total derivatives at `q0`, which must be a static equilibrium of `p` (e.g. from
/// [`crate::analysis::statics::static_equilibrium`]); see the module documentation.
///
/// # Errors
/// Invalid parameters, and a singular `K0` ([`SensitivityError::SingularStiffness`]: the
/// equilibrium is not isolated, so it does not move smoothly).
pub fn total_sensitivity<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
) -> Result<TotalSensitivity<N, C, K, P>, SensitivityError>
where
    M: LinearSensitivity<N, C, K, P>,
{
    use crate::ParameterSet;
    p.validate()?;
    let (lin, partial) = M::linearize_with_sensitivities(p, q0);
    let (out, partial_out) = M::linearize_outputs_with_sensitivities(p, q0);
    let dq0 = equilibrium_sensitivity(&lin, &partial)?;
    let mut d = partial;
    let mut d_out = partial_out;
    for j in 0..N {
        let h = COORDINATE_STEP * q0[j].abs().max(1.0);
        let (mut up, mut down) = (*q0, *q0);
        up[j] += h;
        down[j] -= h;
        let scale = 1.0 / (2.0 * h);
        let dx_dq = lin_axpy(&M::linearize(p, &up), -1.0, &M::linearize(p, &down));
        let dy_dq = out_axpy(
            &M::linearize_outputs(p, &up),
            -1.0,
            &M::linearize_outputs(p, &down),
        );
        for k in 0..P {
            d[k] = lin_axpy(&d[k], scale * dq0[(j, k)], &dx_dq);
            d_out[k] = out_axpy(&d_out[k], scale * dq0[(j, k)], &dy_dq);
        }
    }
    Ok(TotalSensitivity {
        lin,
        d,
        out,
        d_out,
        dq0: SMatrix::from_column_slice(dq0.as_slice()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::modal::undamped_modes;
    use crate::analysis::sensitivity::frequency_sensitivity;
    use crate::analysis::statics::static_equilibrium;
    use crate::{lagrangian, ParameterSet};

    lagrangian! {
        /// A double pendulum with torsion springs preloaded to rest angles: its static
        /// equilibrium, and so its linearization, moves with every parameter.
        pub Sagging2 {
            coordinates { a [rad], b [rad] }
            parameters {
                m1 [kg] > 0, m2 [kg] > 0, l1 [m] > 0, l2 [m] > 0,
                k1 [N * m / rad] > 0, k2 [N * m / rad] > 0, a_rest [rad], b_rest [rad],
                g [m / s^2] >= 0,
            }
            excitation { x [m] }
            generate { sensitivities }
            let r1 = [x + l1 * sin(a), 0, -l1 * cos(a)];
            let r2 = r1 + [l2 * sin(b), 0, -l2 * cos(b)];
            kinetic = m1 / 2 * dot(dt(r1), dt(r1)) + m2 / 2 * dot(dt(r2), dt(r2));
            potential = k1 / 2 * (a - a_rest)^2 + k2 / 2 * (b - a - b_rest)^2
                + m1 * g * r1.z + m2 * g * r2.z;
            outputs { tip = r2 }
        }
    }

    fn params() -> Sagging2Parameters {
        Sagging2Required {
            m1: 1.3,
            m2: 0.7,
            l1: 0.4,
            l2: 0.3,
            k1: 9.0,
            k2: 4.0,
            a_rest: 0.5,
            b_rest: 0.3,
            g: 9.81,
        }
        .into()
    }

    fn equilibrium(p: &Sagging2Parameters) -> SVector<f64, 2> {
        static_equilibrium::<Sagging2, 2, 1, 3>(p, SVector::<f64, 2>::new(0.3, 0.5))
            .unwrap()
            .q
    }

    /// Total natural-frequency derivatives at the moving equilibrium against central
    /// differences of the frequencies at the re-solved equilibrium (Newton to `1e-12`), step
    /// `1e-4` of each parameter's size: truncation and rounding ~`1e-8` relative, tolerance
    /// `1e-6`. The partial derivatives alone fail the same check (the equilibrium's motion
    /// matters for this model), so the check can fail.
    #[test]
    fn total_frequency_derivatives_are_central_differences_of_the_resolved_equilibrium() {
        let p = params();
        let q = equilibrium(&p);
        let t =
            total_sensitivity::<Sagging2, 2, 1, 3, { Sagging2::PARAMETER_COUNT }>(&p, &q).unwrap();
        assert!(t.d.iter().all(|d| d.r0.norm() < 1e-7), "r0 stays zero");
        let total = frequency_sensitivity(&t.lin, &t.d).unwrap();
        let (lin, partial) = Sagging2::linearize_with_sensitivities(&p, &q);
        let partial = frequency_sensitivity(&lin, &partial).unwrap();
        let f_of = |p: &Sagging2Parameters| {
            let l = Sagging2::linearize(p, &equilibrium(p));
            undamped_modes(&l.m0, &l.k0).unwrap().frequencies_hz
        };
        let mut partial_fails = false;
        for (k, name) in Sagging2Parameters::NAMES.iter().enumerate() {
            let v = p.value(k).unwrap();
            let s = v.abs().max(1e-3);
            let h = 1e-4 * s;
            let (mut up, mut down) = (p, p);
            up.set(name, v + h).unwrap();
            down.set(name, v - h).unwrap();
            let (a, b) = (f_of(&up), f_of(&down));
            let dq_fd = (equilibrium(&up) - equilibrium(&down)) / (2.0 * h);
            assert!((dq_fd - t.dq0.column(k)).norm() <= 1e-6 * (q.norm() / s + dq_fd.norm()));
            for i in 0..2 {
                let fd = (a[i] - b[i]) / (2.0 * h);
                let tol = 1e-6 * (total.frequencies_hz[i] / s + fd.abs());
                let exact = total.d_frequencies_hz[(i, k)];
                assert!(
                    (exact - fd).abs() <= tol,
                    "df{i}/d{name}: total {exact:e}, fd {fd:e}"
                );
                partial_fails |= (partial.d_frequencies_hz[(i, k)] - fd).abs() > 1e3 * tol;
            }
        }
        assert!(partial_fails, "the equilibrium's motion must matter here");
    }
}
