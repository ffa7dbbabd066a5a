//! The 24-DOF cervical spine: a symmetric positive definite mass matrix at random postures,
//! energy conservation in undamped free motion on a resting T1, the linear matrices about the
//! upright equilibrium against central finite differences of the nonlinear residual, and a
//! snapshot of the model's structure (its equation text is ~10^5 lines of sums, not reviewable,
//! so the snapshot holds its sizes, operation counts and a hash of the text instead).

use cervical_spine::{CervicalSpine, CervicalSpineParameters, CervicalSpineRequired};
use derivation::equality::SplitMix;
use model::analysis::simulate::{simulate, BaseMotion, SimulationOptions};
use model::{Base, Model, ParameterSet};
use nalgebra::SVector;

type Q = SVector<f64, 24>;

fn defaults() -> CervicalSpineParameters {
    CervicalSpineRequired {}.into()
}

/// The defaults with the head's CG over the condyles (`cx_h = 0`): then the upright posture
/// (every angle zero) is a static equilibrium, since every CG is straight above its joint.
fn upright_parameters() -> CervicalSpineParameters {
    let mut p = defaults();
    p.set("cx_h", 0.0).unwrap();
    p
}

/// The defaults with every damper removed.
fn undamped() -> CervicalSpineParameters {
    let mut p = defaults();
    for name in CervicalSpineParameters::NAMES {
        if name.starts_with("c_") {
            p.set(name, 0.0).unwrap();
        }
    }
    p
}

#[test]
fn the_defaults_are_valid_and_every_parameter_has_one() {
    let p = defaults();
    p.validate().unwrap();
    assert_eq!(
        CervicalSpineParameters::NAMES.len(),
        CervicalSpineParameters::DEFAULTS.len()
    );
    assert_eq!(
        <CervicalSpine as Model<24, 3, 6>>::COORDINATES[..3],
        ["th_c7", "ps_c7", "ph_c7"]
    );
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_at_random_postures() {
    let p = defaults();
    let mut rng = SplitMix(24);
    for _ in 0..50 {
        let q = Q::from_fn(|_, _| rng.uniform(-0.8, 0.8));
        let m = CervicalSpine::mass_matrix(&p, &q);
        let asym = (m - m.transpose()).norm();
        assert!(asym <= 1e-15 * m.norm(), "asymmetry {asym:e} at {q}");
        let eig = m.symmetric_eigen().eigenvalues;
        let (lo, hi) = (eig.min(), eig.max());
        assert!(
            lo > 1e-9 * hi,
            "M not positive definite at {q}: eigenvalues {lo:e} .. {hi:e}"
        );
    }
}

#[test]
fn undamped_free_motion_on_a_resting_t1_conserves_energy() {
    let p = undamped();
    let mut rng = SplitMix(7);
    let q0 = Q::from_fn(|_, _| rng.uniform(-0.15, 0.15));
    let qd0 = Q::from_fn(|_, _| rng.uniform(-1.0, 1.0));
    let opts = SimulationOptions {
        t_end: 0.15,
        output_step: 0.01,
        rtol: 1e-10,
        atol: 1e-12,
        ..SimulationOptions::default()
    };
    let traj =
        simulate::<CervicalSpine, 24, 3, 6>(&p, q0, qd0, &BaseMotion::at_rest(), &opts).unwrap();
    let e = traj.total_energy();
    let kmax = traj.energy.iter().map(|e| e.kinetic).fold(0.0f64, f64::max);
    let drift = e.iter().map(|v| (v - e[0]).abs()).fold(0.0f64, f64::max);
    eprintln!("energy drift {drift:e} J against peak kinetic energy {kmax:e} J");
    assert!(
        kmax > 1e-3,
        "the motion is not trivial: peak kinetic energy {kmax}"
    );
    // It moves: the head's flexion angle changes by more than its initial value's scale.
    let moved = traj
        .q
        .iter()
        .map(|q| (q[21] - q0[21]).abs())
        .fold(0.0f64, f64::max);
    assert!(moved > 0.01, "head flexion moved {moved}");
    assert!(
        drift < 1e-7 * kmax,
        "energy drift {drift:e} of peak kinetic energy {kmax}"
    );
    // And with the dampers the same motion loses energy.
    let damped =
        simulate::<CervicalSpine, 24, 3, 6>(&defaults(), q0, qd0, &BaseMotion::at_rest(), &opts)
            .unwrap();
    let ed = damped.total_energy();
    assert!(
        ed[ed.len() - 1] < ed[0] - 0.01 * kmax,
        "damped: {} -> {}",
        ed[0],
        ed[ed.len() - 1]
    );
}

#[test]
fn upright_is_a_stable_equilibrium_and_the_linear_matrices_are_finite_differences() {
    let p = upright_parameters();
    let q0 = Q::zeros();
    let zero = Q::zeros();
    let rest = Base::<3>::at_rest();
    let lin = CervicalSpine::linearize(&p, &q0);
    let r0 = CervicalSpine::residual(&p, &q0, &zero, &zero, &rest);
    assert!(r0.norm() < 1e-12, "upright is an equilibrium: r0 = {r0}");
    assert!((r0 - lin.r0).norm() < 1e-12, "r0");
    let k_sym = (lin.k0 + lin.k0.transpose()) / 2.0;
    assert!(
        k_sym.symmetric_eigen().eigenvalues.min() > 0.0,
        "the springs hold the stack up: K0 positive definite"
    );
    // A posture away from equilibrium too (its r0 is not zero), to test the linearization of
    // the gravity and spring terms where they do not cancel.
    let mut rng = SplitMix(3);
    let q1 = Q::from_fn(|_, _| rng.uniform(-0.3, 0.3));
    for (q0, label) in [(q0, "upright"), (q1, "bent")] {
        check_against_finite_differences(&defaults(), &q0, label);
        check_against_finite_differences(&p, &q0, label);
    }
}

/// M0, C0, K0, B0 of the linearization at `q0` (zero rates, T1 at rest) against central
/// differences of the residual with h = 1e-6: rounding ~ eps |r| / h ~ 1e-10 |r|, truncation
/// for K0 ~ h^2 |d3r/dq3| / 6 ~ 1e-12; the residual is linear in q'' and the base
/// acceleration and even in q' at q' = 0, so M0, B0 and C0 have rounding error only.
fn check_against_finite_differences(p: &CervicalSpineParameters, q0: &Q, label: &str) {
    let lin = CervicalSpine::linearize(p, q0);
    let zero = Q::zeros();
    let rest = Base::<3>::at_rest();
    let h = 1e-6;
    let r0 = CervicalSpine::residual(p, q0, &zero, &zero, &rest);
    assert!(
        (r0 - lin.r0).norm() <= 1e-12 * (1.0 + r0.norm()),
        "{label}: r0"
    );
    let tol = |m: f64| 1e-8 * (m + r0.norm());
    let column = |f: &dyn Fn(&Q) -> Q, e: Q| (f(&e) - f(&(-e))) / (2.0 * h);
    let mut worst = 0.0f64;
    for j in 0..24 {
        let mut e = zero;
        e[j] = h;
        let fd = column(
            &|d| CervicalSpine::residual(p, &(q0 + d), &zero, &zero, &rest),
            e,
        );
        let err = (fd - lin.k0.column(j)).norm();
        worst = worst.max(err / lin.k0.norm());
        assert!(err < tol(lin.k0.norm()), "{label}: K0 column {j}: {err:e}");
        let fd = column(&|d| CervicalSpine::residual(p, q0, d, &zero, &rest), e);
        let err = (fd - lin.c0.column(j)).norm();
        assert!(err < tol(lin.c0.norm()), "{label}: C0 column {j}: {err:e}");
        let fd = column(&|d| CervicalSpine::residual(p, q0, &zero, d, &rest), e);
        let err = (fd - lin.m0.column(j)).norm();
        assert!(err < tol(lin.m0.norm()), "{label}: M0 column {j}: {err:e}");
    }
    eprintln!("{label}: largest K0 column error {worst:e} of |K0|");
    assert!(lin.c0.norm() > 0.1, "{label}: the dampers enter C0");
    for c in 0..3 {
        let at = |a: f64| {
            let mut base = rest;
            base.acceleration[c] = a;
            CervicalSpine::residual(p, q0, &zero, &zero, &base)
        };
        let fd = (at(h) - at(-h)) / (2.0 * h);
        let err = (fd - lin.b0.column(c)).norm();
        assert!(err < tol(lin.b0.norm()), "{label}: B0 column {c}: {err:e}");
    }
}

/// FNV-1a, 64 bit: a stable hash of the equation text for the snapshot.
fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

#[test]
fn structure_operation_counts_and_equation_hash_snapshot() {
    type M = CervicalSpine;
    let mut s = String::new();
    s.push_str(&format!(
        "dof {}, channels {}, outputs {}, parameters {}\n",
        M::COORDINATES.len(),
        <M as Model<24, 3, 6>>::CHANNELS.len(),
        <M as Model<24, 3, 6>>::OUTPUTS.len(),
        CervicalSpineParameters::NAMES.len()
    ));
    s.push_str(&format!("coordinates {}\n", M::COORDINATES.join(" ")));
    s.push_str(&format!(
        "outputs {}\n",
        <M as Model<24, 3, 6>>::OUTPUTS.join(" ")
    ));
    for (name, ops) in M::OPERATION_COUNTS {
        s.push_str(&format!("operations {name} {ops}\n"));
    }
    for (name, text) in [
        ("equations", <M as Model<24, 3, 6>>::EQUATIONS),
        ("equations_latex", <M as Model<24, 3, 6>>::EQUATIONS_LATEX),
        ("linear_equations", <M as Model<24, 3, 6>>::LINEAR_EQUATIONS),
        (
            "linear_equations_latex",
            <M as Model<24, 3, 6>>::LINEAR_EQUATIONS_LATEX,
        ),
    ] {
        s.push_str(&format!(
            "{name}: {} lines, {} bytes, fnv1a {:016x}\n",
            text.lines().count(),
            text.len(),
            fnv1a(text)
        ));
    }
    insta::assert_snapshot!("cervical_spine_structure", s);
}
