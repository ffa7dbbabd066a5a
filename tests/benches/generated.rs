//! Benchmarks of the `lagrangian!` path: expansion time of each model (the whole macro
//! pipeline, parse -> check -> derive -> emit, run on the model's own source), and the per-call
//! cost of the generated mass matrix + residual against the hand-written 4-DOF version.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use headneck_tests::{
    lagrangian_input, CHAINS_SOURCE, HEAD_NECK4_SOURCE, HEAD_NECK6_SOURCE, THETA_H1_SOURCE,
};
use model::models::{
    Chain1, Chain2, Chain3, Chain4, HeadNeck4, HeadNeck4Parameters, HeadNeck4Required,
};
use model::{Base, Model, ParameterSet};
use nalgebra::SVector;
use std::hint::black_box;

fn expansion(c: &mut Criterion) {
    let mut g = c.benchmark_group("macro_expansion");
    let cases = [
        ("HeadNeck4", HEAD_NECK4_SOURCE),
        ("HeadNeck6", HEAD_NECK6_SOURCE),
        ("ThetaH1", THETA_H1_SOURCE),
        ("Chain1", CHAINS_SOURCE),
        ("Chain2", CHAINS_SOURCE),
        ("Chain3", CHAINS_SOURCE),
        ("Chain4", CHAINS_SOURCE),
    ];
    for (name, src) in cases {
        let tokens = lagrangian_input(src, name);
        g.bench_with_input(BenchmarkId::from_parameter(name), &tokens, |b, t| {
            b.iter(|| black_box(derivation::lagrangian::generate(t.clone())))
        });
    }
    g.finish();
}

fn thesis_parameters() -> HeadNeck4Parameters {
    HeadNeck4Required {
        m_n: 1.06,
        m_h: 6.276,
        l_n: 0.051,
        len_n: 0.114,
        len_h: 0.045,
        i_yy_o: 0.0021,
        i_yz_o: 0.0,
        i_zz_o: 0.0026,
        i_yy_p: 0.0335,
        i_yz_p: 0.0001,
        i_zz_p: 0.0443,
        beta_theta_n: 30.0,
        beta_theta_h: 1.5,
        beta_phi_n: 20.0,
        beta_phi_h: 2.0,
        g: 9.81,
    }
    .into()
}

fn per_call(c: &mut Criterion) {
    let mut g = c.benchmark_group("mass_matrix_plus_residual");
    let p = thesis_parameters();
    let q = SVector::<f64, 4>::new(0.2, 0.1, 0.4, -0.1);
    let qd = SVector::<f64, 4>::new(0.3, -0.2, 0.5, 0.1);
    let qdd = SVector::<f64, 4>::new(1.0, 0.5, -2.0, 0.3);
    let mut base = Base::<3>::at_rest();
    base.acceleration = [0.5, -0.3, 4.9];
    g.bench_function("HeadNeck4/generated", |b| {
        b.iter(|| {
            let (p, q, qd, qdd, base) = black_box((&p, &q, &qd, &qdd, &base));
            let (m, rest) = HeadNeck4::mass_matrix_and_rest(p, q, qd, base);
            (m, m * qdd + rest)
        })
    });
    g.bench_function("HeadNeck4/generated_separate_calls", |b| {
        b.iter(|| {
            let (p, q, qd, qdd, base) = black_box((&p, &q, &qd, &qdd, &base));
            (
                HeadNeck4::mass_matrix(p, q),
                HeadNeck4::residual(p, q, qd, qdd, base),
            )
        })
    });
    {
        use model::models::HeadNeck6;
        let a = thesis::case::Assumptions::default();
        let props = thesis::case::properties(thesis::data::HelmetCase::Side, &a).unwrap();
        let p6 = props.head_neck6(13.5, &a);
        let q6 = SVector::<f64, 6>::from_column_slice(&[0.2, 0.1, -0.05, 0.4, -0.1, 0.1]);
        let qd6 = SVector::<f64, 6>::from_column_slice(&[0.3, -0.2, 0.1, 0.5, 0.1, -0.2]);
        let qdd6 = SVector::<f64, 6>::from_column_slice(&[1.0, 0.5, -0.3, -2.0, 0.3, 0.4]);
        g.bench_function("HeadNeck6/generated", |b| {
            b.iter(|| {
                let (p, q, qd, qdd, base) = black_box((&p6, &q6, &qd6, &qdd6, &base));
                let (m, rest) = HeadNeck6::mass_matrix_and_rest(p, q, qd, base);
                (m, m * qdd + rest)
            })
        });
    }
    g.bench_function("HeadNeck4/hand_written", |b| {
        b.iter(|| {
            let (p, q, qd, qdd, base) = black_box((&p, &q, &qd, &qdd, &base));
            headneck_tests::hand_written::mass_and_residual(p, q, qd, qdd, base)
        })
    });
    macro_rules! chain {
        ($model:ty, $n:literal) => {{
            let mut p = <$model as Model<{ 2 * $n }, 3, 0>>::Parameters::default();
            for name in <<$model as Model<{ 2 * $n }, 3, 0>>::Parameters as ParameterSet>::NAMES {
                p.set(name, if *name == "g" { 9.81 } else { 0.7 }).unwrap();
            }
            let q = SVector::<f64, { 2 * $n }>::from_fn(|i, _| 0.2 + 0.05 * i as f64);
            let qd = SVector::<f64, { 2 * $n }>::from_fn(|i, _| 0.1 * i as f64 - 0.3);
            let qdd = SVector::<f64, { 2 * $n }>::from_fn(|i, _| 0.5 - 0.1 * i as f64);
            g.bench_function(concat!("Chain", $n, "/generated"), |b| {
                b.iter(|| {
                    let (p, q, qd, qdd, base) = black_box((&p, &q, &qd, &qdd, &base));
                    let (m, rest) = <$model>::mass_matrix_and_rest(p, q, qd, base);
                    (m, m * qdd + rest)
                })
            });
        }};
    }
    chain!(Chain1, 1);
    chain!(Chain2, 2);
    chain!(Chain3, 3);
    chain!(Chain4, 4);
    g.finish();
}

criterion_group!(benches, per_call, expansion);
criterion_main!(benches);
