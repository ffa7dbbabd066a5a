//! Benchmarks of the derivation pipeline (derive + split + linearize + CSE) for the thesis's
//! 4-DOF model (from `model/src/models/head_neck4.rs`, the source the macro expands) and the
//! spherical chain with N = 1..8 links; each iteration starts from a fresh pool so no memo
//! table is reused.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use derivation::lagrangian::check::Checked;
use derivation::lagrangian::source;
use derivation::{pipeline, systems};
use std::hint::black_box;
use std::time::Duration;

const HEAD_NECK4: &str = include_str!("../../model/src/models/head_neck4.rs");

fn head_neck4() -> Checked {
    source::check(HEAD_NECK4, "HeadNeck4").unwrap()
}

fn all_stages(mut c: Checked) -> usize {
    let d = pipeline::run(&mut c.pool, &c.system, &c.declarations.channel_symbols).unwrap();
    d.mass_and_forcing.temporaries.len()
}

fn stages(c: &mut Criterion) {
    let mut g = c.benchmark_group("thesis_stages");
    g.bench_function("build_energies", |b| {
        b.iter(|| black_box(head_neck4().system.kinetic))
    });
    g.bench_function("build_and_derive", |b| {
        b.iter(|| {
            let mut c = head_neck4();
            black_box(
                derivation::lagrange::derive(&mut c.pool, &c.system)
                    .unwrap()
                    .residual[0],
            )
        })
    });
    g.bench_function("all_stages", |b| {
        b.iter(|| black_box(all_stages(head_neck4())))
    });
    g.finish();
}

fn chains(c: &mut Criterion) {
    let mut g = c.benchmark_group("spherical_chain_all_stages");
    g.warm_up_time(Duration::from_millis(500));
    for n in 1..=8usize {
        if n >= 5 {
            g.sample_size(10);
            g.measurement_time(Duration::from_secs(3));
        }
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| black_box(all_stages(systems::spherical_chain(n).unwrap())))
        });
    }
    g.finish();
}

criterion_group!(benches, stages, chains);
criterion_main!(benches);
