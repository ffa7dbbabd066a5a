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
//! ([`super::frequency_sensitivity_dyn`], [`super::damped_sensitivity_dyn`], the frequency
//! response, [`super::peak`]) gives that analysis's total derivative, because each is a
//! function of the matrices alone. The second-order information `dX/dq_j` is not generated;
//! it is a central difference of the (exact) linearization in `q` alone, the generated one
//! or any other a closure gives ([`total_sensitivity_dyn`]), with step
//! [`COORDINATE_STEP`]` max(1, |q_j|)`: the entries are smooth trigonometric polynomials of
//! the coordinates with derivatives of the entries' size, so truncation is ~`1e-12` and
//! rounding ~`1e-16 / 1e-6 = 1e-10` of an entry's size (tests: against central differences
//! of the re-solved equilibrium, to `1e-6` relative). The total `r0` derivative is zero up to
//! that error (`dr0/dp + K0 dq0/dp = 0`).

use nalgebra::{DMatrix, SVector};

use super::error::SensitivityError;
use super::sizes;
use super::statics::equilibrium_sensitivity_dyn;
use crate::dynamic::{DynLinearization, DynOutputLinearization};
use crate::runtime::LinearSensitivity;

/// The relative step of the central differences in the coordinates (see the module docs).
pub const COORDINATE_STEP: f64 = 1e-6;

/// The linearizations at a static equilibrium of `n` coordinates, `c` channels and `k`
/// outputs, and their total derivatives in each of `p` parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct TotalSensitivity {
    /// The linearization at the equilibrium.
    pub lin: DynLinearization,
    /// Its total derivatives, `p` of them, one per parameter in declaration order.
    pub d: Vec<DynLinearization>,
    /// The output linearization at the equilibrium.
    pub out: DynOutputLinearization,
    /// Its total derivatives, `p` of them.
    pub d_out: Vec<DynOutputLinearization>,
    /// `dq0_i / dp_k` (row: coordinate, column: parameter), the equilibrium's motion, `n x p`.
    pub dq0: DMatrix<f64>,
}

/// A model's linearization and output linearization at the coordinates `q` (base at rest),
/// what [`total_sensitivity_dyn`] differentiates in the coordinates.
pub type LinearizeAt<'a> =
    dyn Fn(&[f64]) -> Result<(DynLinearization, DynOutputLinearization), SensitivityError> + 'a;

/// `x += a y`, entrywise: each entry `x + y a`, as the fixed-size sums formed it.
fn add_scaled(x: &mut DMatrix<f64>, a: f64, y: &DMatrix<f64>) {
    x.zip_apply(y, |x, y| *x += y * a);
}

/// [`add_scaled`] on every matrix of a linearization (sizes checked by the caller).
fn lin_add_scaled(x: &mut DynLinearization, a: f64, y: &DynLinearization) {
    add_scaled(&mut x.m0, a, &y.m0);
    add_scaled(&mut x.c0, a, &y.c0);
    add_scaled(&mut x.k0, a, &y.k0);
    add_scaled(&mut x.b0, a, &y.b0);
    x.r0.zip_apply(&y.r0, |x, y| *x += y * a);
}

/// [`add_scaled`] on every matrix of an output linearization (sizes checked by the caller).
fn out_add_scaled(x: &mut DynOutputLinearization, a: f64, y: &DynOutputLinearization) {
    x.value0.zip_apply(&y.value0, |x, y| *x += y * a);
    add_scaled(&mut x.p_q, a, &y.p_q);
    add_scaled(&mut x.p_base, a, &y.p_base);
    add_scaled(&mut x.a_qdd, a, &y.a_qdd);
    add_scaled(&mut x.a_qd, a, &y.a_qd);
    add_scaled(&mut x.a_q, a, &y.a_q);
    add_scaled(&mut x.a_base, a, &y.a_base);
}

/// The total derivatives at `q0` (`n` coordinates), which must be a static equilibrium of
/// the parameters, from the linearization `lin` and output linearization `out` there, their
/// partial derivatives `d`, `d_out` in `p` parameters, and `linearize`, which linearizes the
/// same model at other coordinates:
///
/// ```text
/// dq0/dp_k = -K0^-1 dr0/dp_k,
/// dX/dp_k (total) = dX/dp_k (partial) + sum_j (X(q0 + h_j e_j) - X(q0 - h_j e_j)) / 2 h_j
///                                          dq0_j/dp_k,      h_j = COORDINATE_STEP max(1, |q0_j|)
/// ```
///
/// for every matrix `X` of both linearizations (see the module documentation).
///
/// # Errors
/// A singular `K0` ([`SensitivityError::SingularStiffness`]: the equilibrium is not isolated,
/// so it does not move smoothly), sizes that do not agree (`q0`, the derivatives, or what
/// `linearize` returns), and the errors of `linearize`.
pub fn total_sensitivity_dyn(
    q0: &[f64],
    lin: &DynLinearization,
    d: &[DynLinearization],
    out: &DynOutputLinearization,
    d_out: &[DynOutputLinearization],
    linearize: &LinearizeAt<'_>,
) -> Result<TotalSensitivity, SensitivityError> {
    let (n, c) = sizes::linearizations(lin, d)?;
    let k = sizes::outputs(out, d_out, (n, c, d.len()))?;
    if q0.len() != n {
        return Err(sizes::mismatch(format!(
            "q0 has {} entries for a {n}-coordinate linearization",
            q0.len()
        )));
    }
    let dq0 = equilibrium_sensitivity_dyn(lin, d)?;
    let mut d = d.to_vec();
    let mut d_out = d_out.to_vec();
    let at = |q: &[f64], side: &str, j: usize| {
        let (l, o) = linearize(q)?;
        let what = || format!(" at q0 {side} the step in coordinate {j}");
        sizes::linearization(&l, (n, c), what)?;
        sizes::output(&o, (n, c, k), what)?;
        Ok::<_, SensitivityError>((l, o))
    };
    for j in 0..n {
        let h = COORDINATE_STEP * q0[j].abs().max(1.0);
        let (mut up, mut down) = (q0.to_vec(), q0.to_vec());
        up[j] += h;
        down[j] -= h;
        let scale = 1.0 / (2.0 * h);
        // X(up) - X(down), in place, as the difference `X(up) + X(down) (-1)` formed it.
        let (mut dx_dq, mut dy_dq) = at(&up, "plus", j)?;
        let (x_down, y_down) = at(&down, "minus", j)?;
        lin_add_scaled(&mut dx_dq, -1.0, &x_down);
        out_add_scaled(&mut dy_dq, -1.0, &y_down);
        for (kk, (dk, dk_out)) in d.iter_mut().zip(&mut d_out).enumerate() {
            lin_add_scaled(dk, scale * dq0[(j, kk)], &dx_dq);
            out_add_scaled(dk_out, scale * dq0[(j, kk)], &dy_dq);
        }
    }
    Ok(TotalSensitivity {
        lin: lin.clone(),
        d,
        out: out.clone(),
        d_out,
        dq0,
    })
}

/// [`total_sensitivity_dyn`] of a generated model at `q0`, which must be a static
/// equilibrium of `p` (e.g. from [`crate::analysis::statics::static_equilibrium`]): the
/// partial derivatives from [`LinearSensitivity`], the linearizations at the stepped
/// coordinates from `M::linearize` and `M::linearize_outputs`.
///
/// # Errors
/// Invalid parameters, and those of [`total_sensitivity_dyn`].
pub fn total_sensitivity<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
) -> Result<TotalSensitivity, SensitivityError>
where
    M: LinearSensitivity<N, C, K, P>,
{
    use crate::ParameterSet;
    p.validate()?;
    let (lin, partial) = M::linearize_with_sensitivities(p, q0);
    let (out, partial_out) = M::linearize_outputs_with_sensitivities(p, q0);
    let linearize = |q: &[f64]| {
        if q.len() != N {
            return Err(sizes::mismatch(format!(
                "{} coordinates for a {N}-coordinate model",
                q.len()
            )));
        }
        let q = SVector::<f64, N>::from_column_slice(q);
        Ok((
            DynLinearization::from(&M::linearize(p, &q)),
            DynOutputLinearization::from(&M::linearize_outputs(p, &q)),
        ))
    };
    total_sensitivity_dyn(
        q0.as_slice(),
        &DynLinearization::from(&lin),
        &sizes::dynamic(&partial),
        &DynOutputLinearization::from(&out),
        &sizes::dynamic_outputs(&partial_out),
        &linearize,
    )
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
    use super::*;
    use crate::analysis::modal::{undamped_modes, undamped_modes_dyn};
    use crate::analysis::sensitivity::{frequency_sensitivity, frequency_sensitivity_dyn};
    use crate::analysis::statics::static_equilibrium;
    use crate::models::{HeadNeck4, HeadNeck6};
    use crate::{lagrangian, ParameterSet};
    use nalgebra::DVector;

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
        let total = frequency_sensitivity_dyn(&t.lin, &t.d).unwrap();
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

    /// The dynamic core, given the generated model as a closure, gives the fixed-size entry
    /// point's bits on HeadNeck4 and HeadNeck6 (at flexed postures, not equilibria: the
    /// formula does not check, and the bits are the point).
    #[test]
    fn the_dynamic_core_is_the_fixed_size_entry_point() {
        fn check<M, const N: usize, const C: usize, const K: usize, const P: usize>(
            p: &M::Parameters,
            q0: &SVector<f64, N>,
        ) where
            M: LinearSensitivity<N, C, K, P>,
        {
            let fixed = total_sensitivity::<M, N, C, K, P>(p, q0).unwrap();
            let (lin, d) = M::linearize_with_sensitivities(p, q0);
            let (out, d_out) = M::linearize_outputs_with_sensitivities(p, q0);
            let linearize = |q: &[f64]| {
                let q = SVector::<f64, N>::from_column_slice(q);
                Ok((
                    DynLinearization::from(&M::linearize(p, &q)),
                    DynOutputLinearization::from(&M::linearize_outputs(p, &q)),
                ))
            };
            let dynamic = total_sensitivity_dyn(
                q0.as_slice(),
                &DynLinearization::from(&lin),
                &sizes::dynamic(&d),
                &DynOutputLinearization::from(&out),
                &sizes::dynamic_outputs(&d_out),
                &linearize,
            )
            .unwrap();
            assert_eq!(bits(&dynamic), bits(&fixed));
            assert_eq!((fixed.d.len(), fixed.dq0.shape()), (P, (N, P)));
        }
        let (p, q0) = head_neck4();
        check::<HeadNeck4, 4, 3, 6, P4>(&p, &q0);
        let (p, q0) = head_neck6();
        check::<HeadNeck6, 6, 3, 6, P6>(&p, &q0);
    }

    /// Arm length of [`Hanging7`], m.
    const ARM: f64 = 0.3;
    /// Gravity of [`Hanging7`], m/s^2.
    const G: f64 = 9.81;

    /// Seven pendulums in a row, built by hand as matrices: coordinate `q_i` is the angle of
    /// arm `i` (length [`ARM`], mass `m_i` at its end, inertia `m_i ARM^2`), torsion spring
    /// `k_i` (N*m/rad) between arm `i - 1` (the base for the first) and arm `i`, preloaded to
    /// the rest angle `a_i = 0.1 (i + 1)`:
    ///
    /// ```text
    /// V = sum_i k_i / 2 (q_i - q_(i-1) - a_i)^2 + sum_i m_i G ARM (1 - cos q_i)
    /// ```
    ///
    /// so the equilibrium moves with every spring and mass, and `K0` with it. Parameters as
    /// [`chain7_parameters`] (the springs in N*m/rad). Outputs: the arm ends' horizontal
    /// positions `ARM sin q_i`.
    struct Hanging7;

    impl Hanging7 {
        fn rest(i: usize) -> f64 {
            0.1 * (i + 1) as f64
        }

        /// The stretch `q_i - q_(i-1) - a_i` of spring `i`.
        fn stretch(q: &[f64], i: usize) -> f64 {
            q[i] - if i > 0 { q[i - 1] } else { 0.0 } - Self::rest(i)
        }

        /// The linearization and outputs at `q`, and their exact partial derivatives in the
        /// 14 parameters.
        fn at(
            p: &[f64],
            q: &[f64],
        ) -> (
            DynLinearization,
            Vec<DynLinearization>,
            DynOutputLinearization,
            Vec<DynOutputLinearization>,
        ) {
            let (k, m) = (&p[..CHAIN], &p[CHAIN..]);
            let (lin_springs, d_springs) = chain7(p);
            let mut lin = DynLinearization::zeros(CHAIN, 1);
            lin.k0 = lin_springs.k0.clone();
            let mut d: Vec<DynLinearization> = (0..2 * CHAIN)
                .map(|_| DynLinearization::zeros(CHAIN, 1))
                .collect();
            for i in 0..CHAIN {
                let (s, c) = q[i].sin_cos();
                let e = Self::stretch(q, i);
                lin.m0[(i, i)] = m[i] * ARM * ARM;
                lin.k0[(i, i)] += m[i] * G * ARM * c;
                lin.r0[i] += k[i] * e + m[i] * G * ARM * s;
                d[i].k0 = d_springs[i].k0.clone();
                d[i].r0[i] += e;
                if i > 0 {
                    lin.r0[i - 1] -= k[i] * e;
                    d[i].r0[i - 1] -= e;
                }
                let dm = &mut d[CHAIN + i];
                dm.m0[(i, i)] = ARM * ARM;
                dm.k0[(i, i)] = G * ARM * c;
                dm.r0[i] = G * ARM * s;
            }
            let mut out = DynOutputLinearization::zeros(CHAIN, 1, CHAIN);
            for i in 0..CHAIN {
                let (s, c) = q[i].sin_cos();
                out.value0[i] = ARM * s;
                out.p_q[(i, i)] = ARM * c;
                out.a_qdd[(i, i)] = ARM * c;
            }
            let d_out = vec![DynOutputLinearization::zeros(CHAIN, 1, CHAIN); 2 * CHAIN];
            (lin, d, out, d_out)
        }

        /// The static equilibrium by Newton from the rest angles' posture.
        fn equilibrium(p: &[f64]) -> DVector<f64> {
            let mut q = DVector::from_fn(CHAIN, |i, _| (0..=i).map(Self::rest).sum::<f64>());
            for _ in 0..50 {
                let (lin, ..) = Self::at(p, q.as_slice());
                if lin.r0.norm() < 1e-13 {
                    break;
                }
                q -= lin.k0.clone().lu().solve(&lin.r0).unwrap();
            }
            q
        }
    }

    /// Seven coordinates, a size no fixed-size path covers, the model a closure over
    /// matrices: the total derivatives of the equilibrium, of the natural frequencies and of
    /// the outputs' values against central differences at the re-solved equilibrium, relative
    /// step `1e-4` (truncation and rounding ~`1e-8` relative; tolerance `1e-6`). The partial
    /// frequency derivatives alone fail the same check, so it can fail.
    #[test]
    fn seven_pendulums_match_central_differences_of_the_resolved_equilibrium() {
        let p = chain7_parameters();
        let q0 = Hanging7::equilibrium(&p);
        let (lin, d, out, d_out) = Hanging7::at(&p, q0.as_slice());
        assert!(lin.r0.norm() < 1e-12, "an equilibrium");
        let linearize = |q: &[f64]| {
            let (l, _, o, _) = Hanging7::at(&p, q);
            Ok((l, o))
        };
        let t = total_sensitivity_dyn(q0.as_slice(), &lin, &d, &out, &d_out, &linearize).unwrap();
        assert!(t.d.iter().all(|d| d.r0.norm() < 1e-6), "r0 stays zero");
        let total = frequency_sensitivity_dyn(&t.lin, &t.d).unwrap();
        let partial = frequency_sensitivity_dyn(&lin, &d).unwrap();
        let at = |p: &[f64]| {
            let q = Hanging7::equilibrium(p);
            let (l, ..) = Hanging7::at(p, q.as_slice());
            (q, undamped_modes_dyn(&l.m0, &l.k0).unwrap().frequencies_hz)
        };
        let mut partial_fails = false;
        for k in 0..p.len() {
            let h = 1e-4 * p[k];
            let (mut up, mut down) = (p.clone(), p.clone());
            up[k] += h;
            down[k] -= h;
            let ((qa, fa), (qb, fb)) = (at(&up), at(&down));
            let dq_fd = (&qa - &qb) / (2.0 * h);
            let err = (&dq_fd - t.dq0.column(k)).norm();
            assert!(
                err <= 1e-6 * (q0.norm() / p[k] + dq_fd.norm()),
                "dq0/dp{k}: {err:e}"
            );
            let value = |q: &DVector<f64>| q.map(|a| ARM * a.sin());
            let dv_fd = (value(&qa) - value(&qb)) / (2.0 * h);
            let err = (&dv_fd - &t.d_out[k].value0).norm();
            assert!(
                err <= 1e-6 * (value(&q0).norm() / p[k] + dv_fd.norm()),
                "dvalue/dp{k}: {err:e}"
            );
            for i in 0..CHAIN {
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                let tol = 1e-6 * (total.frequencies_hz[i] / p[k] + fd.abs());
                let exact = total.d_frequencies_hz[(i, k)];
                assert!(
                    (exact - fd).abs() <= tol,
                    "df{i}/dp{k}: total {exact:e}, fd {fd:e}"
                );
                partial_fails |= (partial.d_frequencies_hz[(i, k)] - fd).abs() > 1e3 * tol;
            }
        }
        assert!(partial_fails, "the equilibrium's motion must matter here");
    }

    /// Sizes that do not agree, from the inputs or from the closure, are errors, never
    /// panics; the closure's own errors pass through.
    #[test]
    fn mismatched_sizes_and_closure_errors_are_errors() {
        let p = chain7_parameters();
        let q0 = Hanging7::equilibrium(&p);
        let (lin, d, out, d_out) = Hanging7::at(&p, q0.as_slice());
        let good = |q: &[f64]| {
            let (l, _, o, _) = Hanging7::at(&p, q);
            Ok((l, o))
        };
        let run = |q0: &[f64], d_out: &[DynOutputLinearization], f: &LinearizeAt<'_>| {
            total_sensitivity_dyn(q0, &lin, &d, &out, d_out, f)
        };
        assert!(run(q0.as_slice(), &d_out, &good).is_ok());
        assert!(run(&q0.as_slice()[1..], &d_out, &good).is_err());
        assert!(run(q0.as_slice(), &d_out[1..], &good).is_err());
        let smaller = |q: &[f64]| {
            let (_, _, o, _) = Hanging7::at(&p, q);
            Ok((DynLinearization::zeros(CHAIN - 1, 1), o))
        };
        assert!(run(q0.as_slice(), &d_out, &smaller).is_err());
        let fewer_outputs = |q: &[f64]| {
            let (l, ..) = Hanging7::at(&p, q);
            Ok((l, DynOutputLinearization::zeros(CHAIN, 1, 2)))
        };
        assert!(run(q0.as_slice(), &d_out, &fewer_outputs).is_err());
        let failing = |_: &[f64]| Err(SensitivityError::SingularStiffness);
        assert_eq!(
            run(q0.as_slice(), &d_out, &failing),
            Err(SensitivityError::SingularStiffness)
        );
    }
}
