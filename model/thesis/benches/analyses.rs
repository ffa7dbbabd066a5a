//! Benchmarks of the linear analyses of HeadNeck4 (the center helmet, beta for a 5 Hz
//! head-bobbing mode): undamped modal analysis, damped modes, and a 10,000-point frequency
//! response with 19% modal damping.

use criterion::{criterion_group, criterion_main, Criterion};
use model::analysis::frf::{frequency_response, linear_grid};
use model::analysis::modal::{damped_modes, damping_matrix, undamped_modes, Damping};
use model::models::HeadNeck4;
use std::hint::black_box;
use thesis::case::{properties, Assumptions};
use thesis::data::HelmetCase;
use thesis::helmet_study::beta_for_frequency;
use thesis::study::{ModelKind, HEAD_BOBBING_FREQUENCY_HZ, THESIS_MODAL_DAMPING_RATIO};

fn analyses(c: &mut Criterion) {
    let a = Assumptions::default();
    let props = properties(HelmetCase::Center, &a).unwrap();
    let beta = beta_for_frequency(&props, ModelKind::FourDof, HEAD_BOBBING_FREQUENCY_HZ, &a)
        .unwrap()
        .beta;
    let p = props.head_neck4(beta, &a);
    let q0 = props.operating_point();
    let lin = HeadNeck4::linearize(&p, &q0);
    let damping = damping_matrix(
        &lin.m0,
        &lin.c0,
        &lin.k0,
        Damping::Modal {
            ratio: THESIS_MODAL_DAMPING_RATIO,
        },
    )
    .unwrap();
    let grid = linear_grid(0.1, 30.0, 10_000);
    let mut g = c.benchmark_group("head_neck4");
    g.bench_function("linearize_and_undamped_modes", |b| {
        b.iter(|| {
            let lin = HeadNeck4::linearize(black_box(&p), black_box(&q0));
            undamped_modes(&lin.m0, &lin.k0).unwrap()
        })
    });
    g.bench_function("damped_modes_19_percent", |b| {
        b.iter(|| {
            damped_modes(black_box(&lin.m0), black_box(&damping), black_box(&lin.k0)).unwrap()
        })
    });
    g.bench_function("frequency_response_10000_points", |b| {
        b.iter(|| {
            frequency_response(black_box(&lin), black_box(&damping), black_box(&grid)).unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, analyses);
criterion_main!(benches);
