//! All 4 natural-frequency sensitivities of HeadNeck4 with respect to all 16 parameters
//! (64 derivatives), two ways side by side in one run: the generated linearization
//! derivatives with the eigenvalue-derivative formula, and central finite differences over
//! the same outputs (32 re-linearizations and eigen-solves, relative step 1e-4). Before
//! measuring, it prints the accuracy of each: the largest difference between the two, and
//! between finite differences at two steps (1e-4 and 1e-6), in units of `f_i / s_k`.

use criterion::{criterion_group, criterion_main, Criterion};
use model::analysis::modal::undamped_modes;
use model::analysis::sensitivity::natural_frequency_sensitivities;
use model::models::{HeadNeck4, HeadNeck4Parameters};
use model::ParameterSet;
use nalgebra::{SMatrix, Vector4};
use std::hint::black_box;
use std::time::Duration;

/// HeadNeck4's parameter count (16).
const P4: usize = HeadNeck4::PARAMETER_COUNT;

/// Central differences of the 4 frequencies in the 16 parameters, relative step `r`
/// (scale `max(|p_k|, 1e-3)`).
fn finite_differences(p: &HeadNeck4Parameters, q0: &Vector4<f64>, r: f64) -> SMatrix<f64, 4, P4> {
    let freqs = |p: &HeadNeck4Parameters| {
        let l = HeadNeck4::linearize(p, q0);
        undamped_modes(&l.m0, &l.k0).expect("stable").frequencies_hz
    };
    let mut out = SMatrix::<f64, 4, P4>::zeros();
    for k in 0..P4 {
        let v = p.value(k).expect("in range");
        let h = r * v.abs().max(1e-3);
        let (mut plus, mut minus) = (*p, *p);
        plus.set(HeadNeck4Parameters::NAMES[k], v + h)
            .expect("known");
        minus
            .set(HeadNeck4Parameters::NAMES[k], v - h)
            .expect("known");
        let (fp, fm) = (freqs(&plus), freqs(&minus));
        for i in 0..4 {
            out[(i, k)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    out
}

/// The largest `|a - b| / (f_i / s_k)` over modes and parameters.
fn worst(
    a: &SMatrix<f64, 4, P4>,
    b: &SMatrix<f64, 4, P4>,
    f: &[f64],
    p: &HeadNeck4Parameters,
) -> f64 {
    let mut w = 0.0f64;
    for k in 0..P4 {
        let s = p.value(k).expect("in range").abs().max(1e-3);
        for i in 0..4 {
            w = w.max((a[(i, k)] - b[(i, k)]).abs() / (f[i] / s));
        }
    }
    w
}

fn head_neck4_frequency_sensitivities(c: &mut Criterion) {
    let p = HeadNeck4Parameters::representative();
    // A flexed posture (not upright, where the spherical angles' phi terms vanish).
    let q0 = Vector4::new(0.1, 0.05, 0.15, 0.05);
    let exact = natural_frequency_sensitivities::<HeadNeck4, 4, 3, 6, P4>(&p, &q0)
        .expect("distinct, oscillatory modes");
    let f: Vec<f64> = exact.frequencies_hz.iter().copied().collect();
    let exact = SMatrix::<f64, 4, P4>::from_column_slice(exact.d_frequencies_hz.as_slice());
    let fd4 = finite_differences(&p, &q0, 1e-4);
    let fd6 = finite_differences(&p, &q0, 1e-6);
    eprintln!(
        "accuracy (units of f_i / s_k): |exact - fd(1e-4)| <= {:.1e}, |exact - fd(1e-6)| <= \
         {:.1e}, |fd(1e-4) - fd(1e-6)| <= {:.1e}",
        worst(&exact, &fd4, &f, &p),
        worst(&exact, &fd6, &f, &p),
        worst(&fd4, &fd6, &f, &p),
    );
    let mut g = c.benchmark_group("head_neck4_frequency_sensitivities_16_parameters");
    g.measurement_time(Duration::from_secs(5));
    g.bench_function("generated_exact", |b| {
        b.iter(|| {
            natural_frequency_sensitivities::<HeadNeck4, 4, 3, 6, P4>(black_box(&p), black_box(&q0))
                .expect("distinct, oscillatory modes")
                .d_frequencies_hz
        })
    });
    g.bench_function("central_differences", |b| {
        b.iter(|| finite_differences(black_box(&p), black_box(&q0), 1e-4))
    });
    g.finish();
}

criterion_group!(benches, head_neck4_frequency_sensitivities);
criterion_main!(benches);
