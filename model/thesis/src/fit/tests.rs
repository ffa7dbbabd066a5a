//! Tests of the 1-DOF fit: the shipped 4-DOF fixture, CSV handling, recovery of known
//! parameters, standard errors against the scatter of repeated noisy fits, typed errors.

use super::*;
use crate::case::properties;
use crate::data::HelmetCase;
use crate::helmet_study::{beta_for_frequency, ModelKind};
use model::analysis::frf::frequency_response;
use model::analysis::modal::{damping_matrix, Damping};
use model::analysis::random::{box_muller, SplitMix64};
use model::models::HeadNeck4;

/// Adds complex Gaussian noise of RMS magnitude `level * |h|` to every point.
fn add_noise(clean: &[Complex64], level: f64, seed: u64) -> Vec<Complex64> {
    let mut rng = SplitMix64::new(seed);
    clean
        .iter()
        .map(|h| {
            // The fixture's stream: both uniforms in (0, 1] (not `normal_pair`'s 1 - u, u).
            let (n1, n2) = box_muller(rng.uniform_positive(), rng.uniform_positive());
            *h + Complex64::new(n1, n2) * (level * h.norm() / std::f64::consts::SQRT_2)
        })
        .collect()
}

const FIXTURE_NAME: &str = "headneck4_center_theta_h_frf.csv";
const FIXTURE: &str = include_str!("../../tests/fixtures/headneck4_center_theta_h_frf.csv");
const SEED: u64 = 1988;
const NOISE: f64 = 0.03;
const RATIO: f64 = 0.19;
/// Index of z in `ThetaH1::CHANNELS`.
const Z1: usize = 1;

fn grid() -> Vec<f64> {
    (0..=96).map(|i| 1.0 + 0.25 * f64::from(i)).collect()
}

fn center() -> (CaseProperties, Assumptions) {
    let a = Assumptions::default();
    (properties(HelmetCase::Center, &a).unwrap(), a)
}

struct Generated {
    data: MeasuredFrf,
    beta: f64,
    bobbing_hz: f64,
    comment: String,
}

/// The fixture: HeadNeck4's theta_H response to base z acceleration, center helmet, with
/// 19% modal damping and the head-bobbing mode at 5 Hz, plus seeded complex noise.
fn generate_fixture() -> Generated {
    let (props, a) = center();
    assert_eq!(ThetaH1::CHANNELS[Z1], "z");
    let target = beta_for_frequency(&props, ModelKind::FourDof, 5.0, &a).unwrap();
    let (_, bobbing_hz) = target.bobbing.unwrap();
    let params = props.head_neck4(target.beta, &a);
    let q0 = props.operating_point();
    let lin = HeadNeck4::linearize(&params, &q0);
    let c = damping_matrix(&lin.m0, &lin.c0, &lin.k0, Damping::Modal { ratio: RATIO }).unwrap();
    let f = grid();
    let frf = frequency_response(&lin, &c, &f).unwrap();
    let z = HeadNeck4::CHANNEL_Z;
    let value = add_noise(&frf.series(HeadNeck4::Q_THETA_H, z), NOISE, SEED);
    let modes = target
        .frequencies_hz
        .iter()
        .map(|v| format!("{v:.6}"))
        .collect::<Vec<_>>()
        .join(", ");
    let comment = format!(
        "Synthetic \"measured\" frequency response for model::analysis::fit. Do not edit; \
         regenerate with\n  \
         cargo test -p thesis --lib fit::tests::regenerate_fixture -- --ignored\n\
         Model: HeadNeck4 (4-DOF), HelmetCase::Center, Assumptions::default(), linearized \
         at the geometric operating point\n  \
         q0 = (theta_N0, phi_N0, theta_H0, phi_H0) = ({:.9}, 0, {:.9}, {:.9}) rad.\n\
         beta_thetaH = {:.9} N m/rad, from helmet_study::beta_for_frequency(.., FourDof, \
         5 Hz): head-bobbing mode at {bobbing_hz:.6} Hz.\n\
         Undamped modes: {modes} Hz.\n\
         Damping: modal, ratio {RATIO} in every mode (analysis::modal::Damping::Modal).\n\
         Response: theta_H (rad) per base z acceleration (m/s^2), \
         analysis::frf::frequency_response, 1 to 25 Hz in 0.25 Hz steps.\n\
         Noise: per point H + {NOISE} |H| (n1 + j n2) / sqrt(2), n1 and n2 standard normal \
         (RMS noise magnitude 3% of |H|),\n  \
         SplitMix64 seed {SEED}, Box-Muller, one (n1, n2) pair per frequency in order.",
        q0[0], q0[2], q0[3], target.beta,
    );
    Generated {
        data: MeasuredFrf::new(f, value).unwrap(),
        beta: target.beta,
        bobbing_hz,
        comment,
    }
}

#[test]
#[ignore = "writes model/thesis/tests/fixtures/headneck4_center_theta_h_frf.csv"]
fn regenerate_fixture() {
    let g = generate_fixture();
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures");
    std::fs::create_dir_all(dir).unwrap();
    let path = format!("{dir}/{FIXTURE_NAME}");
    std::fs::write(&path, g.data.to_csv(&g.comment)).unwrap();
    println!("wrote {path}");
}

#[test]
fn the_shipped_fixture_matches_its_generator() {
    let shipped = read_frf_csv(FIXTURE).unwrap();
    let g = generate_fixture();
    assert_eq!(shipped.frequency_hz, g.data.frequency_hz);
    for (s, v) in shipped.value.iter().zip(&g.data.value) {
        assert!(
            (s - v).norm() <= 1e-9 * v.norm(),
            "the fixture is stale (the model changed?): regenerate it, see its header"
        );
    }
    // The header states how the data were made, exactly as the generator writes it.
    let header: String = FIXTURE
        .lines()
        .take_while(|l| l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect();
    let expected = g.data.to_csv(&g.comment);
    assert!(expected.starts_with(&header), "stale header:\n{header}");
    assert_eq!(header.lines().count(), g.comment.lines().count());
    for needle in [
        "HeadNeck4",
        "seed 1988",
        "ratio 0.19",
        "0.03 |H|",
        "beta_thetaH =",
    ] {
        assert!(FIXTURE.contains(needle), "header lacks `{needle}`");
    }
}

// ---- CSV ----

#[test]
fn csv_reads_comments_blank_lines_crlf_and_spaces() {
    let text = "# a comment\r\n\r\n Frequency_Hz , REAL, imag\r\n1, 0.5, -0.25\r\n  # mid \
                comment\n2,1e-3,-2E-3\n\n3.5,-0,4\n";
    let d = read_frf_csv(text).unwrap();
    assert_eq!(d.frequency_hz, vec![1.0, 2.0, 3.5]);
    assert_eq!(d.value[0], Complex64::new(0.5, -0.25));
    assert_eq!(d.value[1], Complex64::new(1e-3, -2e-3));
    assert_eq!(d.value[2], Complex64::new(0.0, 4.0));
    assert_eq!(d.len(), 3);
    assert!(!d.is_empty());
}

#[test]
fn csv_round_trips_exactly() {
    let d = MeasuredFrf::new(
        vec![0.1, 1.0 / 3.0, 7.25],
        vec![
            Complex64::new(1.0 / 7.0, -2e-300),
            Complex64::new(-0.0, 1e10),
            Complex64::new(std::f64::consts::PI, -std::f64::consts::E),
        ],
    )
    .unwrap();
    let text = d.to_csv("two\n\nline comment");
    assert!(text.starts_with("# two\n#\n# line comment\nfrequency_hz,real,imag\n"));
    assert_eq!(read_frf_csv(&text).unwrap(), d);
}

#[test]
fn csv_errors_name_the_line_and_the_problem() {
    let h = "frequency_hz,real,imag\n";
    let rows = "1,0,0\n2,0,0\n3,0,0\n";
    assert_eq!(read_frf_csv(""), Err(FitError::MissingHeader));
    assert_eq!(
        read_frf_csv("# only\n\n# comments\n"),
        Err(FitError::MissingHeader)
    );
    assert_eq!(
        read_frf_csv(&format!("# c\nf,re,im\n{rows}")),
        Err(FitError::BadHeader {
            line: 2,
            found: "f,re,im".into()
        })
    );
    // Data before a header reads as a bad header.
    assert!(matches!(
        read_frf_csv(rows),
        Err(FitError::BadHeader { line: 1, .. })
    ));
    assert!(matches!(
        read_frf_csv(&format!("{h}1,0,0\n2,0\n3,0,0\n")),
        Err(FitError::MalformedRow { line: 3, .. })
    ));
    assert!(matches!(
        read_frf_csv(&format!("{h}1,0,0,0\n")),
        Err(FitError::MalformedRow { line: 2, .. })
    ));
    let e = read_frf_csv(&format!("{h}1,0,0\n# c\n2,x1,0\n")).unwrap_err();
    assert!(matches!(e, FitError::MalformedRow { line: 4, .. }), "{e:?}");
    assert!(
        e.to_string().contains("line 4") && e.to_string().contains("`real`"),
        "{e}"
    );
    assert!(matches!(
        read_frf_csv(&format!("{h}1,0,\n")),
        Err(FitError::MalformedRow { line: 2, .. })
    ));
    assert_eq!(
        read_frf_csv(&format!("{h}1,0,0\n2,NaN,0\n3,0,0\n")),
        Err(FitError::NonFiniteValue {
            line: 3,
            column: "real"
        })
    );
    assert_eq!(
        read_frf_csv(&format!("{h}1,0,inf\n")),
        Err(FitError::NonFiniteValue {
            line: 2,
            column: "imag"
        })
    );
    assert_eq!(
        read_frf_csv(&format!("{h}-infinity,0,0\n")),
        Err(FitError::NonFiniteValue {
            line: 2,
            column: "frequency_hz"
        })
    );
    assert_eq!(
        read_frf_csv(&format!("{h}0,0,0\n1,0,0\n2,0,0\n")),
        Err(FitError::NonPositiveFrequency {
            line: 2,
            value: 0.0
        })
    );
    assert_eq!(
        read_frf_csv(&format!("{h}-1,0,0\n")),
        Err(FitError::NonPositiveFrequency {
            line: 2,
            value: -1.0
        })
    );
    assert_eq!(
        read_frf_csv(&format!("{h}1,0,0\n\n2,0,0\n2,0,0\n")),
        Err(FitError::NonIncreasingFrequency {
            line: 5,
            previous: 2.0,
            value: 2.0
        })
    );
    assert_eq!(
        read_frf_csv(&format!("{h}1,0,0\n3,0,0\n2,0,0\n")),
        Err(FitError::NonIncreasingFrequency {
            line: 4,
            previous: 3.0,
            value: 2.0
        })
    );
    assert_eq!(
        read_frf_csv(&format!("{h}1,0,0\n2,0,0\n")),
        Err(FitError::TooFewPoints {
            found: 2,
            required: 3
        })
    );
    assert_eq!(
        read_frf_csv(h),
        Err(FitError::TooFewPoints {
            found: 0,
            required: 3
        })
    );
    assert!(read_frf_csv(&format!("{h}{rows}")).is_ok());
}

#[test]
fn measured_data_built_in_code_is_checked() {
    let v = vec![Complex64::new(1.0, 0.0); 3];
    assert!(matches!(
        MeasuredFrf::new(vec![1.0, 2.0], v.clone()),
        Err(FitError::InvalidData(_))
    ));
    assert_eq!(
        MeasuredFrf::new(vec![1.0, 2.0, 2.0], v.clone()),
        Err(FitError::NonIncreasingFrequency {
            line: 2,
            previous: 2.0,
            value: 2.0
        })
    );
    let mut bad = v.clone();
    bad[1].im = f64::NAN;
    assert_eq!(
        MeasuredFrf::new(vec![1.0, 2.0, 3.0], bad),
        Err(FitError::NonFiniteValue {
            line: 1,
            column: "imag"
        })
    );
    assert!(matches!(
        MeasuredFrf::new(vec![1.0, 2.0], v[..2].to_vec()),
        Err(FitError::TooFewPoints { found: 2, .. })
    ));
}

// ---- fits on data from the fitted model itself ----

/// The 1-DOF model's own response: beta for a 5 Hz mode, 19% damping.
fn one_dof_data(channel: usize) -> (MeasuredFrf, f64, f64) {
    let (props, a) = center();
    let beta = beta_for_frequency(&props, ModelKind::OneDof, 5.0, &a)
        .unwrap()
        .beta;
    let d = theta_h1_frf(&props, &a, channel, beta, RATIO, &grid()).unwrap();
    (d, beta, RATIO)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn noise_free_one_dof_data_are_recovered_exactly() {
    let (props, a) = center();
    for channel in [Z1, 0] {
        let (d, beta, zeta) = one_dof_data(channel);
        let r = fit_theta_h1(&props, &a, &d, channel, (30.0, 0.1)).unwrap();
        assert!(rel(r.beta, beta) < 1e-6, "{r:?} vs {beta}");
        assert!(rel(r.zeta, zeta) < 1e-6, "{r:?} vs {zeta}");
        assert!((r.natural_frequency_hz - 5.0).abs() < 1e-6);
        assert!(
            r.beta_std < 1e-6 * beta && r.zeta_std < 1e-6 * zeta,
            "{r:?}"
        );
        assert!(r.relative_rms < 1e-8, "{r:?}");
        assert_eq!(r.gain, None);
        assert_eq!(r.points, d.len());
        assert!(r.termination.starts_with("Converged") || r.termination == "ResidualsZero");
        // Relative weights and a free gain recover the same (gain 1).
        let opts = ThetaH1FitOptions {
            fit: FitOptions {
                weights: Some(inverse_magnitude_weights(&d)),
                ..FitOptions::default()
            },
            free_gain: true,
        };
        let r = fit_theta_h1_with(&props, &a, &d, channel, (30.0, 0.1), &opts).unwrap();
        assert!(
            rel(r.beta, beta) < 1e-6 && rel(r.zeta, zeta) < 1e-6,
            "{r:?}"
        );
        let (g, g_std) = r.gain.unwrap();
        assert!((g - 1.0).abs() < 1e-6 && g_std < 1e-6, "{r:?}");
    }
}

#[test]
fn standard_errors_match_the_scatter_of_repeated_noisy_fits() {
    // Relative noise with relative weights: after weighting the errors are homoscedastic,
    // which is what s^2 (J^T J)^-1 assumes.
    let (props, a) = center();
    let (clean, beta, zeta) = one_dof_data(Z1);
    let opts = ThetaH1FitOptions {
        fit: FitOptions {
            weights: Some(inverse_magnitude_weights(&clean)),
            ..FitOptions::default()
        },
        free_gain: false,
    };
    let runs = 200;
    let (mut betas, mut zetas, mut beta_std, mut zeta_std) = (vec![], vec![], 0.0, 0.0);
    for seed in 0..runs {
        let noisy = MeasuredFrf::new(
            clean.frequency_hz.clone(),
            add_noise(&clean.value, NOISE, 1000 + seed),
        )
        .unwrap();
        let r = fit_theta_h1_with(&props, &a, &noisy, Z1, (30.0, 0.1), &opts).unwrap();
        betas.push(r.beta);
        zetas.push(r.zeta);
        beta_std += r.beta_std / runs as f64;
        zeta_std += r.zeta_std / runs as f64;
    }
    let scatter = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
        (m, var.sqrt())
    };
    let (mb, sb) = scatter(&betas);
    let (mz, sz) = scatter(&zetas);
    println!("beta {mb:.5} scatter {sb:.5} reported {beta_std:.5} (true {beta:.5})");
    println!("zeta {mz:.6} scatter {sz:.6} reported {zeta_std:.6} (true {zeta})");
    assert!((0.8..1.25).contains(&(sb / beta_std)), "{sb} vs {beta_std}");
    assert!((0.8..1.25).contains(&(sz / zeta_std)), "{sz} vs {zeta_std}");
    // Unbiased within the Monte-Carlo error of the mean.
    assert!((mb - beta).abs() < 4.0 * sb / (runs as f64).sqrt());
    assert!((mz - zeta).abs() < 4.0 * sz / (runs as f64).sqrt());
}

#[test]
fn the_generic_core_fits_other_models() {
    // A 1-DOF oscillator H = 1 / (k - w^2 m + j w c): all three parameters identifiable.
    let model = |p: &[f64], w: f64| {
        Complex64::new(1.0, 0.0) / Complex64::new(p[2] - w * w * p[0], w * p[1])
    };
    let truth = [2.0, 8.0, 800.0];
    let f: Vec<f64> = (1..=40).map(|i| 0.25 * f64::from(i)).collect();
    let value = f
        .iter()
        .map(|f| model(&truth, 2.0 * std::f64::consts::PI * f))
        .collect();
    let d = MeasuredFrf::new(f, value).unwrap();
    let fit =
        fit_frequency_response(&d, model, &[1.0, 3.0, 500.0], &FitOptions::default()).unwrap();
    for (p, t) in fit.params.iter().zip(&truth) {
        assert!(rel(*p, *t) < 1e-7, "{fit:?}");
    }
    assert_eq!(fit.dof, 2 * d.len() - 3);
    assert_eq!(fit.covariance.shape(), (3, 3));
    assert!(fit.iterations >= 1 && fit.evaluations >= 1);
    // Only the product of two parameters matters: not identifiable.
    let product = |p: &[f64], w: f64| model(&[p[0] * p[1], 8.0, 800.0], w);
    let e = fit_frequency_response(&d, product, &[1.0, 1.5], &FitOptions::default()).unwrap_err();
    assert!(matches!(e, FitError::Unidentifiable(_)), "{e:?}");
    // A parameter without effect.
    let idle = |p: &[f64], w: f64| model(&[p[0], 8.0, 800.0], w);
    let e = fit_frequency_response(&d, idle, &[1.5, 3.0], &FitOptions::default()).unwrap_err();
    assert!(matches!(e, FitError::Unidentifiable(_)), "{e:?}");
}

// ---- the 4-DOF fixture ----

#[test]
fn fit_of_the_4dof_fixture_with_the_input_gain_free_above_the_neck_modes() {
    let (props, a) = center();
    let d = read_frf_csv(FIXTURE).unwrap();
    assert_eq!(d.len(), 97);
    let g = generate_fixture();
    let opts = ThetaH1FitOptions {
        fit: FitOptions {
            weights: Some(band_weights(&d, 2.5, 25.0)),
            ..FitOptions::default()
        },
        free_gain: true,
    };
    let r = fit_theta_h1_with(&props, &a, &d, Z1, (37.6, 0.19), &opts).unwrap();
    let (gain, gain_std) = r.gain.unwrap();
    println!(
        "4-DOF fixture, 1-DOF fit (gain free, 2.5-25 Hz, {} points): beta = {:.3} +- {:.3} \
         N m/rad, zeta = {:.4} +- {:.4}, gain = {:.2} +- {:.2}, corr(beta, zeta) = {:.3}, \
         f_n = {:.3} +- {:.3} Hz, residual rms {:.3e} (relative {:.3}), {} iterations, \
         {}",
        r.points,
        r.beta,
        r.beta_std,
        r.zeta,
        r.zeta_std,
        gain,
        gain_std,
        r.correlation,
        r.natural_frequency_hz,
        r.natural_frequency_std_hz,
        r.residual_rms,
        r.relative_rms,
        r.iterations,
        r.termination
    );
    let beta_1dof_5hz = beta_for_frequency(&props, ModelKind::OneDof, 5.0, &a)
        .unwrap()
        .beta;
    println!(
        "compare: 4-DOF beta = {:.3} N m/rad with its head-bobbing mode at {:.3} Hz, \
         damping {RATIO}; the 1-DOF model needs beta = {beta_1dof_5hz:.3} for 5 Hz; 1-DOF \
         stability threshold {:.3}",
        g.beta, g.bobbing_hz, r.beta_min
    );
    for v in [
        r.beta,
        r.zeta,
        r.beta_std,
        r.zeta_std,
        r.residual_rms,
        gain,
        gain_std,
    ] {
        assert!(v.is_finite());
    }
    assert!(r.beta > r.beta_min);
    // Each estimate against what the fixture was made with, within 3 of its own standard
    // errors (the scatter of the noise, checked by
    // standard_errors_match_the_scatter_of_repeated_noisy_fits): the head-bobbing mode's
    // frequency, its modal damping, and the 1-DOF beta for its own 5 Hz mode (not the
    // 4-DOF's beta). The 1-DOF model's mismatch with the 4-DOF response in this band shows
    // as 1-1.5 standard errors (f_n 5.06 +- 0.04 Hz, zeta 0.202 +- 0.012, beta 38.5 +- 0.6);
    // 3 still admits f_n off by 2.4%, zeta by 20% and beta by 4.6% (formerly 10%, 0.1-0.3
    // and 10%).
    for (name, estimate, std, truth) in [
        (
            "f_n",
            r.natural_frequency_hz,
            r.natural_frequency_std_hz,
            g.bobbing_hz,
        ),
        ("zeta", r.zeta, r.zeta_std, RATIO),
        ("beta", r.beta, r.beta_std, beta_1dof_5hz),
    ] {
        assert!(
            (estimate - truth).abs() < 3.0 * std,
            "{name} = {estimate} +- {std}, made with {truth}: {r:?}"
        );
    }
    assert_eq!(r.points, 91);
}

#[test]
fn the_gain_free_estimate_depends_little_on_band_and_weighting() {
    let (props, a) = center();
    let d = read_frf_csv(FIXTURE).unwrap();
    let relative = inverse_magnitude_weights(&d);
    let beta_1dof_5hz = beta_for_frequency(&props, ModelKind::OneDof, 5.0, &a)
        .unwrap()
        .beta;
    for lo in [1.0, 2.0, 2.5, 3.0, 3.5] {
        let band = band_weights(&d, lo, 25.0);
        let band_relative: Vec<f64> = band.iter().zip(&relative).map(|(b, r)| b * r).collect();
        for (name, weights) in [("uniform", band), ("1/|H|", band_relative)] {
            let opts = ThetaH1FitOptions {
                fit: FitOptions {
                    weights: Some(weights),
                    ..FitOptions::default()
                },
                free_gain: true,
            };
            let r = fit_theta_h1_with(&props, &a, &d, Z1, (37.6, 0.19), &opts).unwrap();
            let (gain, gain_std) = r.gain.unwrap();
            println!(
                "{lo:3.1}-25 Hz {name:7}: beta = {:7.3} +- {:5.3}, zeta = {:.4} +- {:.4}, \
                 gain = {gain:6.2} +- {gain_std:4.2}, f_n = {:.3} Hz, relative rms {:.3}",
                r.beta, r.beta_std, r.zeta, r.zeta_std, r.natural_frequency_hz, r.relative_rms
            );
            // Over these bands and weightings the 1-DOF model's mismatch moves the estimates
            // (f_n 5.04-5.17 Hz, zeta 0.161-0.228, beta 38.2-40.1 against 5 Hz, 0.19 and
            // 37.6: the 1/|H| weighting lowers zeta, a higher band raises f_n); the bounds
            // admit f_n off by 4%, zeta by 0.045 and beta by 7% (formerly 10%, 0.1-0.3 and
            // no check of beta).
            assert!((r.natural_frequency_hz - 5.0).abs() < 0.2, "{r:?}");
            assert!((r.zeta - RATIO).abs() < 0.045, "{r:?}");
            assert!(rel(r.beta, beta_1dof_5hz) < 0.07, "{r:?}");
        }
    }
}

#[test]
fn fit_of_the_4dof_fixture_as_specified_locks_onto_the_neck_mode() {
    // The plain fit (beta, zeta; the 1-DOF model's own z coupling B0 = -m L sin theta_H0,
    // full band): the 4-DOF theta_H response to z is dominated by the neck modes near
    // 1 Hz and its head-bobbing peak is ~15x the 1-DOF's for the same damping, so the best
    // (beta, zeta) put a lightly damped 1-DOF resonance at the neck mode. A finding, kept
    // as a test so that nobody mistakes this estimate for the head spring.
    let (props, a) = center();
    let d = read_frf_csv(FIXTURE).unwrap();
    let r = fit_theta_h1(&props, &a, &d, Z1, (37.6, 0.19)).unwrap();
    println!(
        "4-DOF fixture, plain 1-DOF fit (full band): beta = {:.4} +- {:.4} N m/rad, zeta = \
         {:.4} +- {:.4}, f_n = {:.3} Hz, residual rms {:.3e} (relative {:.3}), {} \
         iterations, {}",
        r.beta,
        r.beta_std,
        r.zeta,
        r.zeta_std,
        r.natural_frequency_hz,
        r.residual_rms,
        r.relative_rms,
        r.iterations,
        r.termination
    );
    assert!(r.beta.is_finite() && r.beta_std.is_finite() && r.zeta_std.is_finite());
    assert!(r.beta > r.beta_min && r.zeta > 0.0);
    assert!(r.natural_frequency_hz < 2.0, "{r:?}");
    assert!(r.relative_rms > 0.5, "the misfit is gross: {r:?}");
    // Restricted to the band above the neck modes, the fixed-gain model cannot follow the
    // data at all and runs away to a vanishing response: a typed error, not an estimate.
    let opts = ThetaH1FitOptions {
        fit: FitOptions {
            weights: Some(band_weights(&d, 2.5, 25.0)),
            ..FitOptions::default()
        },
        free_gain: false,
    };
    let e = fit_theta_h1_with(&props, &a, &d, Z1, (37.6, 0.19), &opts).unwrap_err();
    println!("plain fit, 2.5-25 Hz: {e}");
    assert!(matches!(e, FitError::Unidentifiable(_)), "{e:?}");
}

// ---- bad guesses, bad input, non-physical estimates ----

#[test]
fn bad_initial_guesses_converge_or_fail_with_a_typed_error() {
    let (props, a) = center();
    let (exact, beta, zeta) = one_dof_data(Z1);
    let fixture = read_frf_csv(FIXTURE).unwrap();
    let band = ThetaH1FitOptions {
        fit: FitOptions {
            weights: Some(band_weights(&fixture, 2.5, 25.0)),
            ..FitOptions::default()
        },
        free_gain: true,
    };
    let guesses = [
        (5.0, 0.8),
        (200.0, 0.01),
        (1.0, 0.19),
        (2.0865, 0.0),
        (1e6, 50.0),
        (37.6, -0.5),
        (0.0, 0.0),
    ];
    let mut recovered = 0;
    for &guess in &guesses {
        for (data, opts) in [
            (&exact, ThetaH1FitOptions::default()),
            (&fixture, band.clone()),
        ] {
            match fit_theta_h1_with(&props, &a, data, Z1, guess, &opts) {
                Ok(r) => {
                    for v in [r.beta, r.zeta, r.beta_std, r.zeta_std, r.residual_rms] {
                        assert!(v.is_finite(), "{guess:?}: {r:?}");
                    }
                    assert!(r.beta > r.beta_min && r.zeta >= 0.0);
                    if !opts.free_gain && rel(r.beta, beta) < 1e-6 && rel(r.zeta, zeta) < 1e-6 {
                        recovered += 1;
                    }
                    println!("{guess:?} (gain free: {}): ok {r:?}", opts.free_gain);
                }
                Err(e) => {
                    assert!(
                        matches!(
                            e,
                            FitError::NotConverged { .. }
                                | FitError::NonPhysical { .. }
                                | FitError::Unidentifiable(_)
                                | FitError::ModelEvaluation { .. }
                        ),
                        "{guess:?}: {e:?}"
                    );
                    assert!(!e.to_string().is_empty());
                    println!("{guess:?} (gain free: {}): {e}", opts.free_gain);
                }
            }
        }
    }
    // Guesses on the right side of the threshold reach the exact answer.
    let (lo, hi) = (guesses[0], guesses[1]);
    for guess in [lo, hi] {
        let r = fit_theta_h1(&props, &a, &exact, Z1, guess).unwrap();
        assert!(
            rel(r.beta, beta) < 1e-6 && rel(r.zeta, zeta) < 1e-6,
            "{guess:?}: {r:?}"
        );
    }
    assert!(recovered >= 2);
}

#[test]
fn non_physical_estimates_are_typed_errors() {
    let (props, a) = center();
    let lin = ThetaH1Linear::new(&props, &a, Z1).unwrap();
    let f = grid();
    let data = |beta: f64, zeta: f64| {
        let v = f
            .iter()
            .map(|f| lin.response(beta, zeta, 2.0 * std::f64::consts::PI * f))
            .collect();
        MeasuredFrf::new(f.clone(), v).unwrap()
    };
    // Negative damping.
    let e = fit_theta_h1(&props, &a, &data(37.6, -0.1), Z1, (35.0, -0.05)).unwrap_err();
    assert!(
        matches!(e, FitError::NonPhysical { parameter: "zeta", value, .. } if value < 0.0),
        "{e:?}"
    );
    // A spring below the stability threshold (K0 < 0).
    let weak = 0.5 * lin.beta_min;
    let e = fit_theta_h1(&props, &a, &data(weak, 0.2), Z1, (1.5, 0.2)).unwrap_err();
    match e {
        FitError::NonPhysical {
            parameter: "beta",
            value,
            bound,
            ..
        } => {
            assert!(rel(value, weak) < 1e-6, "{value} vs {weak}");
            assert!(rel(bound, lin.beta_min) < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    assert!((lin.beta_min - 2.0864628540).abs() < 1e-6);
    assert_eq!(lin.natural_frequency_hz(weak), 0.0);
}

#[test]
fn invalid_arguments_are_typed_errors() {
    let (props, a) = center();
    let (d, _, _) = one_dof_data(Z1);
    let fit = |channel: usize, guess: (f64, f64), fit: FitOptions| {
        let opts = ThetaH1FitOptions {
            fit,
            free_gain: false,
        };
        fit_theta_h1_with(&props, &a, &d, channel, guess, &opts)
    };
    let ok = FitOptions::default();
    assert!(matches!(
        fit(2, (30.0, 0.1), ok.clone()),
        Err(FitError::InvalidInput(_))
    ));
    assert!(matches!(
        fit(Z1, (f64::NAN, 0.1), ok.clone()),
        Err(FitError::InvalidInput(_))
    ));
    assert!(matches!(
        fit(Z1, (30.0, f64::INFINITY), ok.clone()),
        Err(FitError::InvalidInput(_))
    ));
    let with = |f: fn(&mut FitOptions)| {
        let mut o = FitOptions::default();
        f(&mut o);
        o
    };
    for o in [
        with(|o| o.weights = Some(vec![1.0; 3])),
        with(|o| o.weights = Some(vec![-1.0; 97])),
        with(|o| o.weights = Some(vec![f64::NAN; 97])),
        with(|o| o.patience = 0),
        with(|o| o.tolerance = 0.0),
        with(|o| o.fd_step = 0.5),
    ] {
        assert!(matches!(
            fit(Z1, (30.0, 0.1), o),
            Err(FitError::InvalidInput(_))
        ));
    }
    assert_eq!(
        fit(Z1, (30.0, 0.1), with(|o| o.weights = Some(vec![0.0; 97]))),
        Err(FitError::TooFewPoints {
            found: 0,
            required: 2
        })
    );
    // One point with non-zero weight: 2 residuals for 2 parameters leave no degree of
    // freedom for s^2.
    let mut one = vec![0.0; 97];
    one[10] = 1.0;
    let o = FitOptions {
        weights: Some(one),
        ..FitOptions::default()
    };
    assert!(matches!(
        fit(Z1, (30.0, 0.1), o),
        Err(FitError::TooFewPoints { found: 1, .. })
    ));
    // An iteration budget too small: LM's reason is reported.
    let e = fit(Z1, (5.0, 0.8), with(|o| o.patience = 1)).unwrap_err();
    match &e {
        FitError::NotConverged {
            termination,
            evaluations,
            params,
        } => {
            assert!(termination.contains("LostPatience"), "{e}");
            assert!(*evaluations >= 1 && params.len() == 2);
        }
        other => panic!("{other:?}"),
    }
    // A model that is not finite at the initial guess.
    let nan = |_: &[f64], _: f64| Complex64::new(f64::NAN, 0.0);
    assert!(matches!(
        fit_frequency_response(&d, nan, &[1.0], &FitOptions::default()),
        Err(FitError::ModelEvaluation { .. })
    ));
    assert!(matches!(
        fit_frequency_response(&d, nan, &[], &FitOptions::default()),
        Err(FitError::InvalidInput(_))
    ));
}
