//! The generated code of the thesis models against the symbolic core: residual, mass matrix
//! and linear matrices agree at random points; linear matrices equal finite differences of the
//! generated residual; M is symmetric positive definite; free undamped motion conserves T + V.

use derivation::equality::SplitMix;
use headneck_tests::{bind_state, build_model, State, HEAD_NECK4_SOURCE, THETA_H1_SOURCE};
use model::models::{HeadNeck4, HeadNeck4Parameters, ThetaH1, ThetaH1Parameters};
use model::{Base, Model, ParameterSet};
use nalgebra::{SMatrix, SVector};

type V4 = SVector<f64, 4>;

#[allow(clippy::needless_update)]
fn random_params(rng: &mut SplitMix) -> HeadNeck4Parameters {
    HeadNeck4Parameters {
        m_n: rng.uniform(0.5, 2.0),
        m_h: rng.uniform(3.0, 7.0),
        l_n: rng.uniform(0.02, 0.08),
        len_n: rng.uniform(0.08, 0.15),
        len_h: rng.uniform(0.02, 0.08),
        i_yy_o: rng.uniform(0.001, 0.01),
        i_yz_o: rng.uniform(-0.0005, 0.0005),
        i_zz_o: rng.uniform(0.001, 0.01),
        i_yy_p: rng.uniform(0.02, 0.05),
        i_yz_p: rng.uniform(-0.002, 0.002),
        i_zz_p: rng.uniform(0.02, 0.05),
        beta_theta_n: rng.uniform(5.0, 50.0),
        beta_theta_h: rng.uniform(1.0, 10.0),
        beta_phi_n: rng.uniform(5.0, 50.0),
        beta_phi_h: rng.uniform(1.0, 10.0),
        g: 9.81,
        // Every value is given; the base sets any parameter added later with a default.
        ..model::models::HeadNeck4Required {}.into()
    }
}

fn random_state(rng: &mut SplitMix) -> (V4, V4, V4, Base<3>) {
    let v = |rng: &mut SplitMix, lo: f64, hi: f64| V4::from_fn(|_, _| rng.uniform(lo, hi));
    let q = v(rng, 0.2, 1.2);
    let qd = v(rng, -2.0, 2.0);
    let qdd = v(rng, -5.0, 5.0);
    let mut base = Base::<3>::at_rest();
    for c in 0..3 {
        base.position[c] = rng.uniform(-0.01, 0.01);
        base.velocity[c] = rng.uniform(-0.1, 0.1);
        base.acceleration[c] = rng.uniform(-3.0, 3.0);
    }
    (q, qd, qdd, base)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-10 * (1.0 + a.abs().max(b.abs()))
}

#[test]
fn generated_equals_symbolic_core() {
    let mut built = build_model(HEAD_NECK4_SOURCE, "HeadNeck4");
    let coords = HeadNeck4::COORDINATES;
    let channels = HeadNeck4::CHANNELS;
    let mut rng = SplitMix(42);
    for _ in 0..25 {
        let p = random_params(&mut rng);
        let (q, qd, qdd, base) = random_state(&mut rng);
        let state = State {
            coordinates: &coords,
            channels: &channels,
            q: q.as_slice(),
            qd: qd.as_slice(),
            qdd: qdd.as_slice(),
            base: (base.position, base.velocity, base.acceleration),
        };
        let env = bind_state(&built.pool, &|n| p.get(n), &state);
        let eq = &built.derived.equations;
        let r = HeadNeck4::residual(&p, &q, &qd, &qdd, &base);
        let m = HeadNeck4::mass_matrix(&p, &q);
        let lin = HeadNeck4::linearize(&p, &q);
        let l = &built.derived.linear;
        for i in 0..4 {
            let want = built.pool.eval(eq.residual[i], &env).unwrap();
            assert!(close(r[i], want), "residual {i}: {} vs {want}", r[i]);
            for j in 0..4 {
                let want = built.pool.eval(eq.mass[i][j], &env).unwrap();
                assert!(close(m[(i, j)], want), "M[{i}][{j}]");
                for (mat, sym) in [(&lin.m0, &l.m0), (&lin.c0, &l.c0), (&lin.k0, &l.k0)] {
                    let want = built.pool.eval(sym[i][j], &env).unwrap();
                    assert!(close(mat[(i, j)], want), "linear matrix [{i}][{j}]");
                }
            }
            for c in 0..3 {
                let want = built.pool.eval(l.b0[i][c], &env).unwrap();
                assert!(close(lin.b0[(i, c)], want), "B0[{i}][{c}]");
            }
            let want = built.pool.eval(l.r0[i], &env).unwrap();
            assert!(close(lin.r0[i], want), "r0[{i}]");
        }
        let e = HeadNeck4::energy(&p, &q, &qd, &base);
        let t = built.pool.eval(eq.kinetic, &env).unwrap();
        assert!(close(e.kinetic, t));
        let _ = &mut built;
    }
}

#[test]
fn linear_matrices_are_finite_differences_of_the_generated_residual() {
    let mut rng = SplitMix(5);
    let h = 1e-6;
    for _ in 0..10 {
        let p = random_params(&mut rng);
        let (q0, _, _, _) = random_state(&mut rng);
        let zero = V4::zeros();
        let rest = Base::<3>::at_rest();
        let lin = HeadNeck4::linearize(&p, &q0);
        let r0 = HeadNeck4::residual(&p, &q0, &zero, &zero, &rest);
        assert!((r0 - lin.r0).norm() < 1e-12 * (1.0 + r0.norm()));
        let mut fd_k = SMatrix::<f64, 4, 4>::zeros();
        let mut fd_c = SMatrix::<f64, 4, 4>::zeros();
        let mut fd_m = SMatrix::<f64, 4, 4>::zeros();
        for j in 0..4 {
            let mut e = V4::zeros();
            e[j] = h;
            let d = |a: V4, b: V4| (a - b) / (2.0 * h);
            fd_k.set_column(
                j,
                &d(
                    HeadNeck4::residual(&p, &(q0 + e), &zero, &zero, &rest),
                    HeadNeck4::residual(&p, &(q0 - e), &zero, &zero, &rest),
                ),
            );
            fd_c.set_column(
                j,
                &d(
                    HeadNeck4::residual(&p, &q0, &e, &zero, &rest),
                    HeadNeck4::residual(&p, &q0, &(-e), &zero, &rest),
                ),
            );
            fd_m.set_column(
                j,
                &d(
                    HeadNeck4::residual(&p, &q0, &zero, &e, &rest),
                    HeadNeck4::residual(&p, &q0, &zero, &(-e), &rest),
                ),
            );
        }
        // Each matrix against its own size. The residual is linear in q'' and (at q' = 0)
        // even in q', so the central differences of M0 and C0 are exact but for rounding:
        // eps |r| / (2h) ~ 1e-10 |r0| per entry, 4e-10 |r0| over a 4 x 4 matrix (observed
        // at most 1.4e-10 |r0|, |r0| ~ 7-50 here). K0's also has the truncation error
        // h^2 |d3r/dq3| / 6 ~ 1e-11 |K0|. The bound 1e-9 (|matrix| + |r0|) still admits an
        // error of ~5e-8 (3e-7 of |M0| ~ 0.1, 1e-9 of |K0| ~ 50); the former common scale
        // 1e-6 (1 + |K0|) let M0 be wrong by 5e-5, 5e-4 of its size.
        let rounding = r0.norm();
        for (name, fd, m) in [
            ("K0", &fd_k, &lin.k0),
            ("C0", &fd_c, &lin.c0),
            ("M0", &fd_m, &lin.m0),
        ] {
            let (err, tol) = ((fd - m).norm(), 1e-9 * (m.norm() + rounding));
            assert!(
                err < tol,
                "{name}: |fd - {name}| = {err:e} >= {tol:e}\n{fd}\n{m}"
            );
        }
        for c in 0..3 {
            let mut plus = rest;
            plus.acceleration[c] = h;
            let mut minus = rest;
            minus.acceleration[c] = -h;
            let fd = (HeadNeck4::residual(&p, &q0, &zero, &zero, &plus)
                - HeadNeck4::residual(&p, &q0, &zero, &zero, &minus))
                / (2.0 * h);
            assert!(
                // Linear in the base acceleration: rounding only (see above).
                (fd - lin.b0.column(c)).norm() < 1e-9 * (fd.norm() + rounding),
                "B0 column {c}"
            );
        }
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = SplitMix(9);
    for _ in 0..200 {
        let p = random_params(&mut rng);
        let (q, _, _, _) = random_state(&mut rng);
        let m = HeadNeck4::mass_matrix(&p, &q);
        assert_eq!(m, m.transpose());
        assert!(m.cholesky().is_some(), "not positive definite at {q}");
    }
}

fn rk4_step<F: Fn(&V4, &V4) -> V4>(f: &F, q: &mut V4, v: &mut V4, h: f64) {
    let k1q = *v;
    let k1v = f(q, v);
    let k2q = *v + k1v * (h / 2.0);
    let k2v = f(&(*q + k1q * (h / 2.0)), &k2q);
    let k3q = *v + k2v * (h / 2.0);
    let k3v = f(&(*q + k2q * (h / 2.0)), &k3q);
    let k4q = *v + k3v * h;
    let k4v = f(&(*q + k3q * h), &k4q);
    *q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
    *v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
}

#[test]
fn free_undamped_motion_conserves_energy() {
    let mut rng = SplitMix(77);
    let p = random_params(&mut rng);
    let rest = Base::<3>::at_rest();
    let mut q = V4::new(0.4, 0.3, 0.6, -0.2);
    let mut v = V4::new(0.5, -0.8, 1.0, 0.7);
    let f = |q: &V4, v: &V4| HeadNeck4::accelerations(&p, q, v, &rest).unwrap();
    let e0 = HeadNeck4::energy(&p, &q, &v, &rest);
    let total0 = e0.kinetic + e0.potential;
    let mut worst: f64 = 0.0;
    for _ in 0..2000 {
        rk4_step(&f, &mut q, &mut v, 1e-4);
        let e = HeadNeck4::energy(&p, &q, &v, &rest);
        worst = worst.max((e.kinetic + e.potential - total0).abs());
    }
    assert!(
        worst < 1e-8 * total0.abs().max(1.0),
        "energy drift {worst} of {total0}"
    );
}

#[test]
fn singular_mass_matrix_is_an_error_not_nan() {
    // Upright neck with no rotational inertia: the phi_N row of M vanishes.
    let mut p = random_params(&mut SplitMix(1));
    p.i_zz_o = 0.0;
    p.i_yz_o = 0.0;
    p.i_zz_p = 0.0;
    p.i_yz_p = 0.0;
    let q = V4::zeros();
    let err = HeadNeck4::accelerations(&p, &q, &q, &Base::at_rest()).unwrap_err();
    assert_eq!(err, model::ModelError::SingularMassMatrix);
    let nan = V4::new(f64::NAN, 0.0, 0.0, 0.0);
    assert!(matches!(
        HeadNeck4::accelerations(&random_params(&mut SplitMix(2)), &nan, &q, &Base::at_rest()),
        Err(model::ModelError::NonFinite(_))
    ));
}

#[test]
fn parameter_validation_is_typed() {
    let mut p = random_params(&mut SplitMix(3));
    assert!(p.validate().is_ok());
    p.set("m_h", -1.0).unwrap();
    let e = p.validate().unwrap_err();
    assert!(e.to_string().contains("`m_h` = -1: must be > 0"), "{e}");
    p.set("m_h", f64::NAN).unwrap();
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains("must be finite"));
    assert!(p.set("nope", 1.0).is_err());
    assert_eq!(HeadNeck4Parameters::NAMES.len(), 16);
    assert_eq!(HeadNeck4Parameters::UNITS[0], "kg");
}

#[test]
fn outputs_are_the_head_cg_with_its_derivatives() {
    let mut rng = SplitMix(8);
    let p = random_params(&mut rng);
    let (q, qd, qdd, base) = random_state(&mut rng);
    let o = HeadNeck4::outputs(&p, &q, &qd, &qdd, &base);
    assert_eq!(HeadNeck4::OUTPUTS[0], "head.x");
    // Finite differences along the trajectory q(t) = q + qd t + qdd t^2 / 2, base likewise.
    let at = |t: f64| {
        let qt = q + qd * t + qdd * (t * t / 2.0);
        let mut b = base;
        for c in 0..3 {
            b.position[c] =
                base.position[c] + base.velocity[c] * t + base.acceleration[c] * t * t / 2.0;
        }
        HeadNeck4::outputs(&p, &qt, &qd, &qdd, &b).value
    };
    let h = 1e-4;
    let rate = (at(h) - at(-h)) / (2.0 * h);
    let acc = (at(h) - at(0.0) * 2.0 + at(-h)) / (h * h);
    assert!((rate - o.rate).norm() < 1e-6);
    assert!((acc - o.acceleration).norm() < 1e-4 * (1.0 + o.acceleration.norm()));
}

#[test]
fn one_dof_model_is_the_thesis_theta_h_equation() {
    let p = ThetaH1Parameters {
        m_h: 6.3,
        len_h: 0.05,
        i_yy_p: 0.03,
        beta_theta_h: 1.5,
        g: 9.81,
    };
    let th0 = 0.3;
    let q0 = SVector::<f64, 1>::new(th0);
    let lin = ThetaH1::linearize(&p, &q0);
    // (m L^2 + I) theta'' + (beta - m g L cos th0) theta + m L (x'' cos th0 - z'' sin th0) + r0
    assert!((lin.m0[(0, 0)] - (6.3 * 0.05f64.powi(2) + 0.03)).abs() < 1e-12);
    assert!((lin.k0[(0, 0)] - (1.5 - 6.3 * 9.81 * 0.05 * th0.cos())).abs() < 1e-12);
    assert!((lin.b0[(0, 0)] - 6.3 * 0.05 * th0.cos()).abs() < 1e-12);
    assert!((lin.b0[(0, 1)] + 6.3 * 0.05 * th0.sin()).abs() < 1e-12);
    assert!((lin.r0[0] - (1.5 * th0 - 6.3 * 9.81 * 0.05 * th0.sin())).abs() < 1e-12);
    let built = build_model(THETA_H1_SOURCE, "ThetaH1");
    assert_eq!(built.declarations.coordinates.len(), 1);
}

#[test]
fn hand_written_peer_agrees_with_generated_code() {
    let mut rng = SplitMix(21);
    for _ in 0..50 {
        let p = random_params(&mut rng);
        let (q, qd, qdd, base) = random_state(&mut rng);
        let (m, r) = headneck_tests::hand_written::mass_and_residual(&p, &q, &qd, &qdd, &base);
        let mg = HeadNeck4::mass_matrix(&p, &q);
        let rg = HeadNeck4::residual(&p, &q, &qd, &qdd, &base);
        assert!((m - mg).norm() < 1e-12 * (1.0 + m.norm()));
        assert!((r - rg).norm() < 1e-10 * (1.0 + r.norm()), "{r} vs {rg}");
    }
}
