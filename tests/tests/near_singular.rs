//! Near-singular mass matrices are errors, not answers. HeadNeck4's spherical coordinates are
//! singular at zero neck tilt (`theta_n = 0`) when the neck has no inertia about its own axis:
//! close to it the Cholesky factorization still succeeds, with a pivot of order
//! `sin(theta_n)^2` (8e-26 at a 1e-12 rad tilt). HeadNeck6's Euler angles are singular at
//! `theta = pi/2` (gimbal lock). `accelerations` must reject such states with
//! `ModelError::IllConditionedMass` (the rule and its threshold are
//! `model::runtime::solve_accelerations` and `MASS_PIVOT_RATIO_MIN`), and still solve the
//! ordinary states of the study.

use derivation::equality::SplitMix;
use model::models::{HeadNeck4, HeadNeck4Parameters, HeadNeck6, HeadNeck6Parameters};
use model::runtime::MASS_PIVOT_RATIO_MIN;
use model::{Base, Model, ModelError};
use nalgebra::{Cholesky, SMatrix, SVector};
use thesis::case::{properties, Assumptions};
use thesis::data::HelmetCase;

/// The thesis's parameters for every helmet case (13.5 N·m/rad head spring).
fn thesis_parameters() -> Vec<(HeadNeck4Parameters, HeadNeck6Parameters)> {
    let a = Assumptions::default();
    HelmetCase::ALL
        .iter()
        .map(|&case| {
            let p = properties(case, &a).unwrap();
            (p.head_neck4(13.5, &a), p.head_neck6(13.5, &a))
        })
        .collect()
}

/// HeadNeck4 with a slender neck: no inertia about the neck's own axis (z), so nothing but the
/// tilt gives the neck's axial rotation `phi_n` any inertia, and `M` is singular at
/// `theta_n = 0` (the spherical coordinates' pole). The product of inertia with z goes too.
/// (HeadNeck6 cannot be given a slender neck: its exact angular velocity makes the neck's spin
/// about its own axis a direction of zero inertia in every posture.)
fn slender_neck() -> Vec<HeadNeck4Parameters> {
    thesis_parameters()
        .into_iter()
        .map(|(mut p4, _)| {
            p4.i_zz_o = 0.0;
            p4.i_yz_o = 0.0;
            p4
        })
        .collect()
}

/// HeadNeck4 at neck tilt `tilt`, the other angles ordinary.
fn q4(tilt: f64) -> SVector<f64, 4> {
    SVector::<f64, 4>::new(tilt, 0.2, 0.3, 0.1)
}

/// HeadNeck6 with the neck at flexion `theta_n`, the other angles ordinary.
fn q6_neck(theta_n: f64) -> SVector<f64, 6> {
    SVector::<f64, 6>::from_column_slice(&[theta_n, 0.2, 0.0, 0.3, 0.1, 0.05])
}

/// HeadNeck6 with the head at flexion `theta_h`, the other angles ordinary.
fn q6_head(theta_h: f64) -> SVector<f64, 6> {
    SVector::<f64, 6>::from_column_slice(&[0.3, 0.2, 0.0, theta_h, 0.1, 0.05])
}

/// The ratio the rejection reports, after checking that it is one and that the old rule
/// (Cholesky pivots `<= 0` only) would have accepted this matrix.
fn rejected_ratio<const N: usize>(
    m: SMatrix<f64, N, N>,
    result: Result<SVector<f64, N>, ModelError>,
) -> f64 {
    assert!(
        Cholesky::new(m).is_some(),
        "the factorization fails here: this state does not test the conditioning rule"
    );
    match result {
        Err(ModelError::IllConditionedMass { ratio, threshold }) => {
            assert_eq!(threshold, MASS_PIVOT_RATIO_MIN);
            assert!(ratio > 0.0 && ratio < threshold, "ratio {ratio:e}");
            ratio
        }
        other => panic!("expected IllConditionedMass, got {other:?}"),
    }
}

#[test]
fn head_neck4_at_a_1e_12_rad_neck_tilt_is_ill_conditioned() {
    let rest = Base::<3>::at_rest();
    let z = SVector::<f64, 4>::zeros();
    for p in slender_neck() {
        let q = q4(1e-12);
        let m = HeadNeck4::mass_matrix(&p, &q);
        // The phi_n pivot is sin(1e-12)^2 times the neck's swing inertia (0.08 kg m^2):
        // 8e-26, against a largest diagonal entry of 0.08 kg m^2.
        assert!(m[(1, 1)] < 1e-24, "{m}");
        let ratio = rejected_ratio(m, HeadNeck4::accelerations(&p, &q, &z, &rest));
        assert!(ratio < 1e-20, "ratio {ratio:e}");
        // The same through the trait, which the analyses call.
        assert!(matches!(
            <HeadNeck4 as Model<4, 3, 6>>::accelerations(&p, &q, &z, &rest),
            Err(ModelError::IllConditionedMass { .. })
        ));
        // Exactly upright, the phi_n row is exactly zero and the factorization itself fails.
        assert_eq!(
            HeadNeck4::accelerations(&p, &q4(0.0), &z, &rest),
            Err(ModelError::SingularMassMatrix)
        );
    }
}

#[test]
fn head_neck4_threshold_falls_between_a_1e_5_and_a_1e_7_rad_neck_tilt() {
    // What the documented threshold admits: the ratio goes as tilt^2 and crosses 1e-12 near
    // a 1e-6 rad tilt. At 1e-5 rad (ratio ~1e-10) the accelerations keep about six digits and
    // are returned; at 1e-7 rad (ratio ~1e-14) they are refused.
    let rest = Base::<3>::at_rest();
    let z = SVector::<f64, 4>::zeros();
    for p in slender_neck() {
        assert!(HeadNeck4::accelerations(&p, &q4(1e-5), &z, &rest).is_ok());
        let q = q4(1e-7);
        let m = HeadNeck4::mass_matrix(&p, &q);
        rejected_ratio(m, HeadNeck4::accelerations(&p, &q, &z, &rest));
    }
}

#[test]
fn head_neck6_near_gimbal_lock_is_ill_conditioned() {
    // HeadNeck6's orientation Rz(phi) Ry(theta) Rx(psi) is regular at theta = 0 (there phi
    // and psi turn about z and x) and singular at theta = pi/2, where both turn about the
    // same axis: that is where its mass matrix loses rank, for the neck and for the head.
    let rest = Base::<3>::at_rest();
    let z = SVector::<f64, 6>::zeros();
    let lock = std::f64::consts::FRAC_PI_2;
    for (_, p) in thesis_parameters() {
        for q in [q6_neck(0.0), q6_neck(1e-12), q6_head(0.0), q6_head(1e-12)] {
            assert!(HeadNeck6::accelerations(&p, &q, &z, &rest).is_ok(), "{q}");
        }
        // 1e-7 rad from the lock: the factorization succeeds, the ratio is ~1e-15.
        for q in [q6_neck(lock - 1e-7), q6_head(lock - 1e-7)] {
            let m = HeadNeck6::mass_matrix(&p, &q);
            rejected_ratio(m, HeadNeck6::accelerations(&p, &q, &z, &rest));
        }
        // Closer still, rounding decides whether a pivot comes out tiny or negative: either
        // way an error, never accelerations.
        for q in [q6_neck(lock - 1e-12), q6_head(lock - 1e-12), q6_neck(lock)] {
            assert!(
                matches!(
                    HeadNeck6::accelerations(&p, &q, &z, &rest),
                    Err(ModelError::SingularMassMatrix | ModelError::IllConditionedMass { .. })
                ),
                "{q}"
            );
        }
        // 1e-3 rad from it (ratio ~1e-8) is still an ordinary, solvable state.
        for q in [q6_neck(lock - 1e-3), q6_head(lock - 1e-3)] {
            assert!(HeadNeck6::accelerations(&p, &q, &z, &rest).is_ok(), "{q}");
        }
    }
}

#[test]
fn ordinary_states_still_solve_and_satisfy_the_equations() {
    // Tilts of 0.1 to 1 rad, any axial rotation and lateral bending, velocities and base
    // accelerations: accepted, and the accelerations make the residual vanish.
    let mut rng = SplitMix(12);
    let mut cases: Vec<(HeadNeck4Parameters, Option<HeadNeck6Parameters>)> = thesis_parameters()
        .into_iter()
        .map(|(p4, p6)| (p4, Some(p6)))
        .collect();
    cases.extend(slender_neck().into_iter().map(|p4| (p4, None)));
    for (p4, p6) in cases {
        for _ in 0..40 {
            let mut u = |lo: f64, hi: f64| rng.uniform(lo, hi);
            let mut base = Base::<3>::at_rest();
            base.acceleration = [u(-5.0, 5.0), u(-5.0, 5.0), u(-5.0, 5.0)];
            let q = SVector::<f64, 4>::new(u(0.1, 1.0), u(-1.0, 1.0), u(0.1, 1.0), u(-1.0, 1.0));
            let qd = SVector::<f64, 4>::from_fn(|_, _| u(-2.0, 2.0));
            let a = HeadNeck4::accelerations(&p4, &q, &qd, &base).unwrap();
            let r = HeadNeck4::residual(&p4, &q, &qd, &a, &base);
            let scale = HeadNeck4::mass_matrix_and_rest(&p4, &q, &qd, &base)
                .1
                .norm()
                + 1.0;
            assert!(r.norm() < 1e-10 * scale, "HeadNeck4 residual {r} at {q}");

            let Some(p6) = &p6 else { continue };
            let q = SVector::<f64, 6>::from_column_slice(&[
                u(0.1, 1.0),
                u(-1.0, 1.0),
                u(-0.5, 0.5),
                u(0.1, 1.0),
                u(-1.0, 1.0),
                u(-0.5, 0.5),
            ]);
            let qd = SVector::<f64, 6>::from_fn(|_, _| u(-2.0, 2.0));
            let a = HeadNeck6::accelerations(p6, &q, &qd, &base).unwrap();
            let r = HeadNeck6::residual(p6, &q, &qd, &a, &base);
            let scale = HeadNeck6::mass_matrix_and_rest(p6, &q, &qd, &base).1.norm() + 1.0;
            assert!(r.norm() < 1e-10 * scale, "HeadNeck6 residual {r} at {q}");
        }
    }
}
