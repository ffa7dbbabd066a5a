//! HeadNeck6 (lateral bending): consistency with the 4-DOF model of the same kinematics when the
//! lateral angles are held at zero, symmetric positive definite mass matrix, energy conservation,
//! linear matrices as finite differences, and the term list by which the exact angular velocity
//! differs from the thesis's simplification.

use derivation::equality::SplitMix;
use headneck_tests::thesis_tables::{compare_equation, label};
use headneck_tests::{build_model, HEAD_NECK4_SOURCE};
use model::analysis::simulate::{simulate, BaseMotion, SimulationOptions};
use model::models::{HeadNeck4Exact, HeadNeck6};
use model::Base;
use nalgebra::SVector;
use thesis::case::{properties, Assumptions};
use thesis::data::HelmetCase;

const SOURCE6: &str = include_str!("../../model/src/models/head_neck6.rs");

fn params(
    case: HelmetCase,
) -> (
    model::models::HeadNeck6Parameters,
    model::models::HeadNeck4ExactParameters,
) {
    let a = Assumptions::default();
    let p = properties(case, &a).unwrap();
    (p.head_neck6(13.5, &a), p.head_neck4_exact(13.5, &a))
}

#[test]
fn with_lateral_angles_held_at_zero_it_reduces_to_the_4dof_model_of_the_same_kinematics() {
    let (p6, p4) = params(HelmetCase::Side);
    let mut rng = SplitMix(6);
    for _ in 0..50 {
        let v = |rng: &mut SplitMix, lo, hi| rng.uniform(lo, hi);
        let (tn, pn, th, ph) = (
            v(&mut rng, 0.1, 1.0),
            v(&mut rng, -1.0, 1.0),
            v(&mut rng, 0.1, 1.0),
            v(&mut rng, -1.0, 1.0),
        );
        let d: [f64; 4] = [
            v(&mut rng, -1.0, 1.0),
            v(&mut rng, -1.0, 1.0),
            v(&mut rng, -1.0, 1.0),
            v(&mut rng, -1.0, 1.0),
        ];
        let dd: [f64; 4] = [
            v(&mut rng, -3.0, 3.0),
            v(&mut rng, -3.0, 3.0),
            v(&mut rng, -3.0, 3.0),
            v(&mut rng, -3.0, 3.0),
        ];
        let mut base = Base::<3>::at_rest();
        base.acceleration = [
            v(&mut rng, -2.0, 2.0),
            v(&mut rng, -2.0, 2.0),
            v(&mut rng, -2.0, 2.0),
        ];
        let q6 = SVector::<f64, 6>::from_column_slice(&[tn, pn, 0.0, th, ph, 0.0]);
        let qd6 = SVector::<f64, 6>::from_column_slice(&[d[0], d[1], 0.0, d[2], d[3], 0.0]);
        let qdd6 = SVector::<f64, 6>::from_column_slice(&[dd[0], dd[1], 0.0, dd[2], dd[3], 0.0]);
        let r6 = HeadNeck6::residual(&p6, &q6, &qd6, &qdd6, &base);
        let q4 = SVector::<f64, 4>::new(tn, pn, th, ph);
        let r4 = HeadNeck4Exact::residual(&p4, &q4, &SVector::from(d), &SVector::from(dd), &base);
        let map = [(0, 0), (1, 1), (3, 2), (4, 3)];
        for (i6, i4) in map {
            assert!(
                (r6[i6] - r4[i4]).abs() < 1e-10 * (1.0 + r4[i4].abs()),
                "equation {i6}: {} vs {}",
                r6[i6],
                r4[i4]
            );
        }
        // The mass matrix of the four shared coordinates is the 4-DOF one.
        let m6 = HeadNeck6::mass_matrix(&p6, &q6);
        let m4 = HeadNeck4Exact::mass_matrix(&p4, &q4);
        for (a6, a4) in map {
            for (b6, b4) in map {
                assert!((m6[(a6, b6)] - m4[(a4, b4)]).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn mass_matrix_spd_and_free_motion_conserves_energy() {
    let (p6, _) = params(HelmetCase::Side);
    let mut rng = SplitMix(7);
    for _ in 0..100 {
        let q = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-0.8, 0.8));
        let m = HeadNeck6::mass_matrix(&p6, &q);
        assert!((m - m.transpose()).norm() < 1e-15);
        assert!(m.cholesky().is_some(), "M not positive definite at {q}");
    }
    let q0 = SVector::<f64, 6>::from_column_slice(&[0.3, 0.2, -0.1, 0.4, -0.3, 0.2]);
    let qd0 = SVector::<f64, 6>::from_column_slice(&[0.5, -0.4, 0.3, -0.6, 0.7, -0.2]);
    let opts = SimulationOptions {
        t_end: 2.0,
        output_step: 0.01,
        rtol: 1e-10,
        atol: 1e-12,
        ..SimulationOptions::default()
    };
    let traj = simulate::<HeadNeck6, 6, 3, 6>(&p6, q0, qd0, &BaseMotion::at_rest(), &opts).unwrap();
    let e = traj.total_energy();
    let kmax = traj.energy.iter().map(|e| e.kinetic).fold(0.0f64, f64::max);
    let drift = e.iter().map(|v| (v - e[0]).abs()).fold(0.0f64, f64::max);
    assert!(
        drift < 1e-7 * kmax,
        "energy drift {drift} of peak kinetic energy {kmax}"
    );
}

#[test]
fn linear_matrices_are_finite_differences_of_the_residual() {
    let (p6, _) = params(HelmetCase::Side);
    let a = Assumptions::default();
    let q0 = properties(HelmetCase::Side, &a).unwrap().operating_point6();
    let lin = HeadNeck6::linearize(&p6, &q0);
    let zero = SVector::<f64, 6>::zeros();
    let rest = Base::<3>::at_rest();
    let h = 1e-6;
    let r0 = HeadNeck6::residual(&p6, &q0, &zero, &zero, &rest);
    assert!((r0 - lin.r0).norm() < 1e-12 * (1.0 + r0.norm()), "r0");
    // Central differences with h = 1e-6: rounding eps |r| / h ~ 1e-10 |r0|, and for K0 the
    // truncation h^2 |d3r/dq3| / 6 ~ 1e-12 |K0|; the residual is linear in q'' and in the base
    // acceleration and even in q' at q' = 0, so M0, B0 and C0 have rounding error only. Each
    // column is checked against its own matrix's size: 1e-9 (|matrix| + |r0|), which admits
    // an error of about 1e-9 of the matrix (r0 ~ 0 at this equilibrium; the former
    // 1e-6 (1 + |K0|) for M0 let it be wrong by ~1e-4).
    let tol = |m: f64| 1e-9 * (m + r0.norm());
    let column = |m: &dyn Fn(&SVector<f64, 6>) -> SVector<f64, 6>, e: SVector<f64, 6>| {
        (m(&e) - m(&(-e))) / (2.0 * h)
    };
    for j in 0..6 {
        let mut e = zero;
        e[j] = h;
        let fd = column(
            &|d| HeadNeck6::residual(&p6, &(q0 + d), &zero, &zero, &rest),
            e,
        );
        let err = (fd - lin.k0.column(j)).norm();
        assert!(err < tol(lin.k0.norm()), "K0 column {j}: {err:e}");
        let fd = column(&|d| HeadNeck6::residual(&p6, &q0, d, &zero, &rest), e);
        let err = (fd - lin.c0.column(j)).norm();
        assert!(err < tol(lin.c0.norm()), "C0 column {j}: {err:e}");
        let fd = column(&|d| HeadNeck6::residual(&p6, &q0, &zero, d, &rest), e);
        let err = (fd - lin.m0.column(j)).norm();
        assert!(err < tol(lin.m0.norm()), "M0 column {j}: {err:e}");
    }
    for c in 0..3 {
        let at = |a: f64| {
            let mut base = rest;
            base.acceleration[c] = a;
            HeadNeck6::residual(&p6, &q0, &zero, &zero, &base)
        };
        let fd = (at(h) - at(-h)) / (2.0 * h);
        let err = (fd - lin.b0.column(c)).norm();
        assert!(err < tol(lin.b0.norm()), "B0 column {c}: {err:e}");
        assert!(fd.norm() > 0.1, "channel {c} excites the model: {fd}");
    }
}

/// The terms by which the exact kinematics (HeadNeck4Exact) differ from the thesis's 4-DOF
/// simplification (HeadNeck4, angular velocity (0, theta', phi')), equation by equation, as a
/// snapshot: a finding about the thesis's model.
#[test]
fn exact_angular_velocity_versus_the_thesis_simplification() {
    let thesis = build_model(HEAD_NECK4_SOURCE, "HeadNeck4");
    let mut exact = build_model(SOURCE6, "HeadNeck4Exact");
    // Express the thesis's equations in the exact model's pool by their text.
    let scope = {
        let mut s = derivation::parse::Scope::new();
        for (_, sym) in exact.pool.symbols() {
            let declarable = matches!(
                sym.kind,
                derivation::SymbolKind::Coordinate
                    | derivation::SymbolKind::Parameter
                    | derivation::SymbolKind::Excitation
                    | derivation::SymbolKind::Time
            );
            if sym.order == 0 && declarable {
                s.declare(sym.clone());
            }
        }
        for extra in ["i_yy_o", "i_yz_o", "i_zz_o", "i_yy_p", "i_yz_p", "i_zz_p"] {
            s.declare(derivation::Symbol::parameter(extra, 100));
        }
        s
    };
    let mut thesis_pool = thesis.pool.clone();
    let mut out = String::from(
        "Terms of the exact 4-DOF equations (rotation Rz(phi) Ry(theta), body angular velocity, \
         full inertia tensors i_??_n, i_??_h in body axes) that differ from the thesis's \
         simplified ones (angular velocity (0, theta', phi'), inertias I^O, I^P):\n\n",
    );
    for (i, q) in ["theta_n", "phi_n", "theta_h", "phi_h"].iter().enumerate() {
        let text = thesis_pool.to_plain(thesis.derived.equations.residual[i]);
        let printed = derivation::parse::parse_scalar(&mut exact.pool, &scope, &text).unwrap();
        let derived = exact.derived.equations.residual[i];
        let c = compare_equation(&mut exact.pool, q, printed, derived);
        out.push_str(&format!("{q}:\n"));
        for g in c.groups.iter().filter(|g| !g.equal) {
            out.push_str(&format!(
                "  {}\n    thesis: {}\n    exact:  {}\n",
                label(&g.group),
                g.printed,
                g.derived
            ));
        }
    }
    let mut s = insta::Settings::clone_current();
    s.set_prepend_module_to_snapshot(false);
    s.set_omit_expression(true);
    s.set_description(
        "Exact angular velocity vs the thesis's (0, theta', phi') in the 4-DOF equations",
    );
    s.bind(|| insta::assert_snapshot!("exact_vs_thesis_angular_velocity", out));
}
