//! The generated parameter sensitivities and the analyses built on them, against central
//! finite differences at seeded random parameter points: the derivatives of the linearization
//! (every catalog model that has a parameter point here: HeadNeck4, HeadNeck6 and a
//! preloaded, damped double pendulum declared below), the natural frequencies, the damped
//! modes' frequencies and ratios, the frequency response, the transmissibility and the static
//! equilibrium.
//!
//! Step and tolerance. Parameter `k` is stepped by `h = r * s_k` with `s_k = max(|p_k|,
//! floor_k)` (the floor keeps the step meaningful for a product of inertia near zero). A
//! central difference errs by truncation `h^2 |f'''| / 6` and by rounding `eps_f |f| / h`,
//! where `eps_f` is the relative accuracy of the evaluated `f`:
//! - linearization entries are straight-line code (`eps_f ~ 1e-16`) and at most cubic in a
//!   parameter, so with `r = 1e-5` truncation is ~`1e-10 E / s_k` and rounding ~`2e-11 E / s_k`
//!   (`E` the largest entry of that matrix). The tolerance `1e-8 (E / s_k + D)` (`D` the largest
//!   derivative entry) sits two orders above both.
//! - eigenvalues, damped modes, the frequency response and the equilibrium come out of
//!   factorizations with `eps_f` up to ~`1e-12` for the smallest eigenvalue (it carries an
//!   absolute error of about `1e-16 lambda_max`); with `r = 1e-4` rounding is ~`1e-8 |f| / s_k`
//!   and truncation ~`1e-8 |f| / s_k`. The tolerance `1e-6 (|f| / s_k + |df|)` is 100x above.
//!   The frequency response is the exception: near a resonance it varies on the relative
//!   scale of the damping ratio `zeta`, so truncation grows to ~`(r / zeta)^2`; it is stepped
//!   with `r = 1e-5` (rounding, with `cond(A) ~ 1 / zeta`, stays ~`1e-8`).
//!
//! Each check can fail: `a_wrong_derivative_is_caught` corrupts one exact derivative by 1e-5
//! of its size and asserts that the same comparison rejects it.

// Index loops over parameters and modes of several parallel matrices read clearer than zips.
#![allow(clippy::needless_range_loop)]

use derivation::equality::SplitMix;
use model::analysis::modal::{damped_modes, undamped_modes, Damping};
use model::analysis::sensitivity::{
    damped_sensitivity, elasticities_dyn, equilibrium_sensitivity, natural_frequency_sensitivities,
    parameter_values, response_sensitivity, transmissibility_sensitivity, SensitivityError,
};
use model::analysis::statics::static_equilibrium;
use model::models::{HeadNeck4, HeadNeck4Parameters, HeadNeck6};
use model::runtime::LinearSensitivity;
use model::{lagrangian, Linearization, Model, ParameterSet};
use nalgebra::{Complex, SVector};
use thesis::case::{properties, Assumptions};
use thesis::data::HelmetCase;

/// HeadNeck4's parameter count (16), from the model: a parameter added to it (the README's
/// review-loop edit adds a damper) changes it here too.
const P4: usize = HeadNeck4::PARAMETER_COUNT;
/// HeadNeck6's parameter count (24).
const P6: usize = HeadNeck6::PARAMETER_COUNT;

lagrangian! {
    /// A double pendulum hanging from a moving base, with torsion springs preloaded to rest
    /// angles and joint dampers: its static equilibrium and its damping depend on the
    /// parameters (HeadNeck4's upright equilibrium does not, and it has no damper).
    pub Preloaded2 {
        coordinates { a [rad], b [rad] }
        parameters {
            m1 [kg] > 0, m2 [kg] > 0, l1 [m] > 0, l2 [m] > 0,
            k1 [N * m / rad] > 0, k2 [N * m / rad] > 0, a_rest [rad], b_rest [rad],
            c1 [N * m * s / rad] >= 0, c2 [N * m * s / rad] >= 0, g [m / s^2] >= 0,
        }
        excitation { x [m], z [m] }
        let p1 = [x + l1 * sin(a), 0, z - l1 * cos(a)];
        let p2 = p1 + [l2 * sin(b), 0, -l2 * cos(b)];
        kinetic = m1 / 2 * dot(dt(p1), dt(p1)) + m2 / 2 * dot(dt(p2), dt(p2));
        potential = k1 / 2 * (a - a_rest)^2 + k2 / 2 * (b - a - b_rest)^2
            + m1 * g * p1.z + m2 * g * p2.z;
        dissipation = c1 / 2 * dt(a)^2 + c2 / 2 * (dt(b) - dt(a))^2;
        generate { sensitivities }
        outputs { tip = p2 }
    }
}

/// A HeadNeck4 point around the case study's sizes, springs stiff enough for a stable upright
/// posture at every draw.
#[allow(clippy::needless_update)]
fn head_neck4_params(rng: &mut SplitMix) -> HeadNeck4Parameters {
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
        beta_theta_n: rng.uniform(40.0, 80.0),
        beta_theta_h: rng.uniform(8.0, 15.0),
        beta_phi_n: rng.uniform(5.0, 50.0),
        beta_phi_h: rng.uniform(1.0, 10.0),
        g: 9.81,
        // Every value is given; the base sets any parameter added later with a default.
        ..model::models::HeadNeck4Required {}.into()
    }
}

fn head_neck4_q0(rng: &mut SplitMix) -> SVector<f64, 4> {
    SVector::<f64, 4>::from_fn(|_, _| rng.uniform(0.05, 0.3))
}

fn preloaded2_params(rng: &mut SplitMix) -> Preloaded2Parameters {
    Preloaded2Parameters {
        m1: rng.uniform(0.5, 2.0),
        m2: rng.uniform(0.5, 2.0),
        l1: rng.uniform(0.2, 0.6),
        l2: rng.uniform(0.2, 0.6),
        k1: rng.uniform(20.0, 60.0),
        k2: rng.uniform(10.0, 40.0),
        a_rest: rng.uniform(0.1, 0.4),
        b_rest: rng.uniform(-0.3, 0.3),
        c1: rng.uniform(0.1, 0.5),
        c2: rng.uniform(0.05, 0.3),
        g: 9.81,
    }
}

/// The case study's HeadNeck6 (side helmet) with every parameter scaled by a random factor
/// in [0.9, 1.1], and its operating point.
fn head_neck6_point(
    rng: &mut SplitMix,
) -> (<HeadNeck6 as Model<6, 3, 6>>::Parameters, SVector<f64, 6>) {
    let a = Assumptions::default();
    let props = properties(HelmetCase::Side, &a).unwrap();
    let mut p = props.head_neck6(13.5, &a);
    for (k, name) in <HeadNeck6 as Model<6, 3, 6>>::Parameters::NAMES
        .iter()
        .enumerate()
    {
        let v = p.value(k).unwrap();
        p.set(name, v * rng.uniform(0.9, 1.1)).unwrap();
    }
    (p, props.operating_point6())
}

/// The step scale `s_k = max(|p_k|, floor)` of parameter `k`.
fn scale(value: f64, floor: f64) -> f64 {
    value.abs().max(floor)
}

/// The parameter set with parameter `k` moved by `delta`.
fn moved<S: ParameterSet>(p: &S, k: usize, delta: f64) -> S {
    let mut q = p.clone();
    q.set(S::NAMES[k], p.value(k).unwrap() + delta).unwrap();
    q
}

fn flat<const N: usize, const C: usize>(l: &Linearization<N, C>) -> Vec<f64> {
    l.m0.iter()
        .chain(l.c0.iter())
        .chain(l.k0.iter())
        .chain(l.b0.iter())
        .chain(l.r0.iter())
        .copied()
        .collect()
}

/// The worst violation of the linearization tolerance (module docs) over the parameters:
/// `max |exact - fd| / (1e-8 (E / s_k + D))`; at most 1 passes.
fn linearization_violation<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
    corrupt: &dyn Fn(&mut [Linearization<N, C>; P]),
) -> (f64, String)
where
    M: LinearSensitivity<N, C, K, P>,
{
    let (lin, mut d) = M::linearize_with_sensitivities(p, q0);
    corrupt(&mut d);
    // The same linearization up to rounding: the two functions are separate programs, and the
    // code generator shares sub-products per program (`derivation::codegen::share`), so the
    // same entry may be multiplied in another order (a few ulp).
    for (a, b) in flat(&lin).iter().zip(flat(&M::linearize(p, q0))) {
        assert!(
            (a - b).abs() <= 1e-13 * a.abs().max(b.abs()),
            "the same linearization: {a} vs {b}"
        );
    }
    let e = flat(&lin).iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut worst = (0.0, String::new());
    for k in 0..P {
        let s = scale(p.value(k).unwrap(), 1e-3);
        let h = 1e-5 * s;
        let plus = flat(&M::linearize(&moved(p, k, h), q0));
        let minus = flat(&M::linearize(&moved(p, k, -h), q0));
        let exact = flat(&d[k]);
        let dmax = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let tol = 1e-8 * (e / s + dmax);
        for j in 0..exact.len() {
            let fd = (plus[j] - minus[j]) / (2.0 * h);
            let v = (exact[j] - fd).abs() / tol;
            if v > worst.0 {
                worst = (
                    v,
                    format!(
                        "{}: d/d{} entry {j}: exact {} vs fd {fd}",
                        M::NAME,
                        M::Parameters::NAMES[k],
                        exact[j]
                    ),
                );
            }
        }
    }
    worst
}

fn no_corruption<const N: usize, const C: usize, const P: usize>(_: &mut [Linearization<N, C>; P]) {
}

#[test]
fn generated_linearization_derivatives_are_central_differences() {
    let mut rng = SplitMix(13);
    for _ in 0..10 {
        let (p, q0) = (head_neck4_params(&mut rng), head_neck4_q0(&mut rng));
        let (v, at) = linearization_violation::<HeadNeck4, 4, 3, 6, P4>(&p, &q0, &no_corruption);
        assert!(v <= 1.0, "{at} ({v:.2} x tolerance)");
        let p = preloaded2_params(&mut rng);
        let q0 = SVector::<f64, 2>::new(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
        let (v, at) = linearization_violation::<Preloaded2, 2, 2, 3, 11>(&p, &q0, &no_corruption);
        assert!(v <= 1.0, "{at} ({v:.2} x tolerance)");
    }
    for _ in 0..3 {
        let (p, q0) = head_neck6_point(&mut rng);
        let (v, at) = linearization_violation::<HeadNeck6, 6, 3, 6, P6>(&p, &q0, &no_corruption);
        assert!(v <= 1.0, "{at} ({v:.2} x tolerance)");
    }
}

/// The comparison above rejects a derivative that is wrong by 1e-5 of its size: the largest
/// entry of dK0/d beta_theta_h (a spring: its entries are +-1, so the corruption is 1e-5).
#[test]
fn a_wrong_derivative_is_caught() {
    let mut rng = SplitMix(14);
    let (p, q0) = (head_neck4_params(&mut rng), head_neck4_q0(&mut rng));
    let k = HeadNeck4Parameters::NAMES
        .iter()
        .position(|n| *n == "beta_theta_h")
        .unwrap();
    let corrupt = |d: &mut [Linearization<4, 3>; P4]| {
        let (i, j) = d[k].k0.iamax_full();
        d[k].k0[(i, j)] *= 1.0 + 1e-5;
    };
    let (v, _) = linearization_violation::<HeadNeck4, 4, 3, 6, P4>(&p, &q0, &corrupt);
    assert!(v > 1.0, "a 1e-5 error passed ({v:.2} x tolerance)");
}

/// `|exact - fd| <= 1e-6 (|f| / s_k + |exact|)` (module docs), as a violation ratio.
fn violation(exact: f64, fd: f64, f: f64, s: f64) -> f64 {
    (exact - fd).abs() / (1e-6 * (f.abs() / s + exact.abs()))
}

/// Central differences of the undamped natural frequencies of `M` in every parameter against
/// the eigenvalue-derivative formula; returns the worst violation ratio.
fn frequency_violation<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
) -> f64
where
    M: LinearSensitivity<N, C, K, P>,
{
    let s = natural_frequency_sensitivities::<M, N, C, K, P>(p, q0).unwrap();
    let freqs = |p: &M::Parameters| {
        let l = M::linearize(p, q0);
        undamped_modes(&l.m0, &l.k0).unwrap().frequencies_hz
    };
    let mut worst = 0.0f64;
    for k in 0..P {
        let sk = scale(p.value(k).unwrap(), 1e-3);
        let h = 1e-4 * sk;
        let (fp, fm) = (freqs(&moved(p, k, h)), freqs(&moved(p, k, -h)));
        for i in 0..N {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let v = violation(s.d_frequencies_hz[(i, k)], fd, s.frequencies_hz[i], sk);
            assert!(
                v <= 1.0,
                "{}: df{i}/d{}: {} vs {fd}",
                M::NAME,
                M::Parameters::NAMES[k],
                s.d_frequencies_hz[(i, k)]
            );
            worst = worst.max(v);
        }
    }
    worst
}

#[test]
fn natural_frequency_sensitivities_are_central_differences() {
    let mut rng = SplitMix(15);
    for _ in 0..10 {
        let (p, q0) = (head_neck4_params(&mut rng), head_neck4_q0(&mut rng));
        frequency_violation::<HeadNeck4, 4, 3, 6, P4>(&p, &q0);
        let p = preloaded2_params(&mut rng);
        let q0 = SVector::<f64, 2>::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        frequency_violation::<Preloaded2, 2, 2, 3, 11>(&p, &q0);
    }
    let (p, q0) = head_neck6_point(&mut rng);
    frequency_violation::<HeadNeck6, 6, 3, 6, P6>(&p, &q0);
}

/// Damped natural frequencies and ratios with `damping`, against central differences of
/// [`damped_modes`].
fn damped_violation<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
    damping: Damping,
) where
    M: LinearSensitivity<N, C, K, P>,
{
    let (lin, d) = M::linearize_with_sensitivities(p, q0);
    let s = damped_sensitivity(&lin, &d, damping).unwrap();
    // The values differentiated are the refined eigenvalues the analysis reports (see
    // `model::analysis::sensitivity::damping`): the state-matrix eigenvalues of
    // `damped_modes` carry relative errors up to ~1e-10 in a small Re(s), which a central
    // difference would divide by 2h. That they agree with `damped_modes` is checked below.
    let modes = |p: &M::Parameters| {
        let (l, d) = M::linearize_with_sensitivities(p, q0);
        damped_sensitivity(&l, &d, damping).unwrap()
    };
    let plain = {
        let c = model::analysis::modal::damping_matrix(&lin.m0, &lin.c0, &lin.k0, damping).unwrap();
        damped_modes(&lin.m0, &c, &lin.k0).unwrap()
    };
    for i in 0..N {
        assert!((plain[i].natural_hz - s.natural_hz[i]).abs() <= 1e-9 * s.natural_hz[i]);
        assert!((plain[i].ratio - s.ratios[i]).abs() <= 1e-9);
    }
    for k in 0..P {
        let sk = scale(p.value(k).unwrap(), 1e-3);
        let h = 1e-4 * sk;
        let (mp, mm) = (modes(&moved(p, k, h)), modes(&moved(p, k, -h)));
        for i in 0..N {
            let fd_f = (mp.natural_hz[i] - mm.natural_hz[i]) / (2.0 * h);
            let fd_z = (mp.ratios[i] - mm.ratios[i]) / (2.0 * h);
            let name = M::Parameters::NAMES[k];
            let v = violation(s.d_natural_hz[(i, k)], fd_f, s.natural_hz[i], sk);
            assert!(
                v <= 1.0,
                "{}: dfn{i}/d{name}: {} vs {fd_f}",
                M::NAME,
                s.d_natural_hz[(i, k)]
            );
            let v = violation(s.d_ratios[(i, k)], fd_z, s.ratios[i], sk);
            assert!(
                v <= 1.0,
                "{}: dzeta{i}/d{name}: {} vs {fd_z}",
                M::NAME,
                s.d_ratios[(i, k)]
            );
        }
    }
}

#[test]
fn damped_mode_sensitivities_are_central_differences() {
    let mut rng = SplitMix(16);
    let rayleigh = Damping::Rayleigh {
        alpha: 0.8,
        beta: 0.002,
    };
    for _ in 0..5 {
        let (p, q0) = (head_neck4_params(&mut rng), head_neck4_q0(&mut rng));
        damped_violation::<HeadNeck4, 4, 3, 6, P4>(&p, &q0, rayleigh);
        damped_violation::<HeadNeck4, 4, 3, 6, P4>(&p, &q0, Damping::Modal { ratio: 0.19 });
        let p = preloaded2_params(&mut rng);
        let q0 = SVector::<f64, 2>::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        damped_violation::<Preloaded2, 2, 2, 3, 11>(&p, &q0, Damping::Model);
        damped_violation::<Preloaded2, 2, 2, 3, 11>(&p, &q0, rayleigh);
    }
}

/// `dH/dp` at `frequency_hz` against central differences of `H`.
fn response_violation<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    p: &M::Parameters,
    q0: &SVector<f64, N>,
    damping: Damping,
    frequency_hz: f64,
) where
    M: LinearSensitivity<N, C, K, P>,
{
    let (lin, d) = M::linearize_with_sensitivities(p, q0);
    let s = response_sensitivity(&lin, &d, damping, frequency_hz).unwrap();
    let h_of = |p: &M::Parameters| {
        let (l, d) = M::linearize_with_sensitivities(p, q0);
        response_sensitivity(&l, &d, damping, frequency_hz)
            .unwrap()
            .h
    };
    let hmax = s.h.iter().fold(0.0f64, |m, z| m.max(z.norm()));
    let (out, d_out) = M::linearize_outputs_with_sensitivities(p, q0);
    assert_eq!(
        out,
        M::linearize_outputs(p, q0),
        "the same output linearization"
    );
    let (t, d_t) = transmissibility_sensitivity(&s, &out, &d_out).unwrap();
    let t_of = |p: &M::Parameters| {
        let (l, d) = M::linearize_with_sensitivities(p, q0);
        let r = response_sensitivity(&l, &d, damping, frequency_hz).unwrap();
        let (o, d_o) = M::linearize_outputs_with_sensitivities(p, q0);
        transmissibility_sensitivity(&r, &o, &d_o).unwrap().0
    };
    let tmax = t.iter().fold(0.0f64, |m, z| m.max(z.norm()));
    for k in 0..P {
        let sk = scale(p.value(k).unwrap(), 1e-3);
        let step = 1e-5 * sk;
        let fd =
            (h_of(&moved(p, k, step)) - h_of(&moved(p, k, -step))) / Complex::new(2.0 * step, 0.0);
        let exact = &s.d_h[k];
        let dmax = exact.iter().fold(0.0f64, |m, z| m.max(z.norm()));
        let err = (exact - fd).iter().fold(0.0f64, |m, z| m.max(z.norm()));
        assert!(
            err <= 1e-6 * (hmax / sk + dmax),
            "{}: dH/d{} at {frequency_hz} Hz: error {err:e}, |dH| {dmax:e}",
            M::NAME,
            M::Parameters::NAMES[k]
        );
        let fd =
            (t_of(&moved(p, k, step)) - t_of(&moved(p, k, -step))) / Complex::new(2.0 * step, 0.0);
        let dmax = d_t[k].iter().fold(0.0f64, |m, z| m.max(z.norm()));
        let err = (&d_t[k] - fd).iter().fold(0.0f64, |m, z| m.max(z.norm()));
        assert!(
            err <= 1e-6 * (tmax / sk + dmax),
            "{}: dT/d{} at {frequency_hz} Hz: error {err:e}, |dT| {dmax:e}",
            M::NAME,
            M::Parameters::NAMES[k]
        );
    }
}

#[test]
fn frequency_response_sensitivities_are_central_differences() {
    let mut rng = SplitMix(17);
    let rayleigh = Damping::Rayleigh {
        alpha: 0.8,
        beta: 0.002,
    };
    for _ in 0..5 {
        let (p, q0) = (head_neck4_params(&mut rng), head_neck4_q0(&mut rng));
        let f1 = natural_frequency_sensitivities::<HeadNeck4, 4, 3, 6, P4>(&p, &q0)
            .unwrap()
            .frequencies_hz[0];
        for f in [0.5 * f1, f1, 1.7 * f1] {
            response_violation::<HeadNeck4, 4, 3, 6, P4>(&p, &q0, rayleigh, f);
        }
        let p = preloaded2_params(&mut rng);
        let q0 = SVector::<f64, 2>::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        response_violation::<Preloaded2, 2, 2, 3, 11>(&p, &q0, Damping::Model, 1.3);
    }
    let (p, q0) = (head_neck4_params(&mut rng), head_neck4_q0(&mut rng));
    let (lin, d) = HeadNeck4::linearize_with_sensitivities(&p, &q0);
    assert!(matches!(
        response_sensitivity(&lin, &d, Damping::Modal { ratio: 0.19 }, 2.0),
        Err(SensitivityError::Analysis(_))
    ));
}

#[test]
fn equilibrium_sensitivity_is_central_differences_of_newton() {
    let mut rng = SplitMix(18);
    for _ in 0..10 {
        let p = preloaded2_params(&mut rng);
        let start = SVector::<f64, 2>::new(p.a_rest, p.a_rest + p.b_rest);
        let solve = |p: &Preloaded2Parameters| {
            static_equilibrium::<Preloaded2, 2, 2, 3>(p, start)
                .unwrap()
                .q
        };
        let q0 = solve(&p);
        let (lin, d) = Preloaded2::linearize_with_sensitivities(&p, &q0);
        let s = equilibrium_sensitivity(&lin, &d).unwrap();
        let qmax = q0.amax();
        for k in 0..11 {
            let sk = scale(p.value(k).unwrap(), 1e-3);
            let h = 1e-4 * sk;
            let fd = (solve(&moved(&p, k, h)) - solve(&moved(&p, k, -h))) / (2.0 * h);
            for i in 0..2 {
                let v = violation(s[(i, k)], fd[i], qmax, sk);
                assert!(
                    v <= 1.0,
                    "dq{i}/d{}: {} vs {}",
                    Preloaded2Parameters::NAMES[k],
                    s[(i, k)],
                    fd[i]
                );
            }
        }
        // The preload moves it: a test of a zero derivative would prove nothing.
        assert!(s.amax() > 1e-3);
    }
}

/// Elasticities of the head-mode frequencies: `sum_k e_k` over the parameters is the
/// frequency's degree of homogeneity in them (Euler). Scaling every mass, inertia and spring
/// by `t` leaves the frequencies unchanged, so the elasticities in those parameters sum to
/// zero.
#[test]
fn elasticities_obey_the_scaling_laws() {
    let mut rng = SplitMix(19);
    let names = HeadNeck4Parameters::NAMES;
    let is = |n: &str, set: &[&str]| set.iter().any(|s| n.starts_with(s));
    for _ in 0..5 {
        let (p, q0) = (head_neck4_params(&mut rng), head_neck4_q0(&mut rng));
        let s = natural_frequency_sensitivities::<HeadNeck4, 4, 3, 6, P4>(&p, &q0).unwrap();
        let values: [f64; P4] = parameter_values(&p);
        let e = elasticities_dyn(&s.frequencies_hz, &s.d_frequencies_hz, &values).unwrap();
        for i in 0..4 {
            // Mass, inertia and spring scale together (g fixed: gravity's stiffness m g L
            // scales with the masses as the springs do).
            let sum: f64 = (0..P4)
                .filter(|&k| is(names[k], &["m_", "i_", "beta_"]))
                .map(|k| e[(i, k)])
                .sum();
            assert!(
                sum.abs() < 1e-9,
                "mode {i}: mass-spring elasticities sum to {sum}"
            );
        }
    }
}
