//! Benchmarks of every stage of the derivation pipeline for the n-link pendulum on a cart
//! (`derivation::systems::pendulum_on_cart`, SymPy's `n_link_pendulum_on_cart` model):
//!
//! | group | measures | starts from |
//! |---|---|---|
//! | `pendulum_check` | parse and check the `lagrangian!` source, energies into a fresh pool | the text |
//! | `pendulum_derive_split` | Lagrange's equations and their split (`lagrange::derive`) | checked |
//! | `pendulum_linearize` | M0, C0, K0, B0, r0 (`linearize::linearize`) | derived |
//! | `pendulum_cse` | Horner + CSE of M and F (`pipeline::mass_and_forcing`) | derived |
//! | `pendulum_all_stages` | all of the above in one go (`pipeline::run`) | the text |
//!
//! Each stage's input is rebuilt outside the timed region for every iteration
//! (`iter_batched`), so no memo table is reused across iterations. Sizes n = 1, 2, 5, 10, 20 by
//! default; `PENDULUM_BENCH_MAX_N=60` adds 40 and 60 (each iteration of those takes seconds to
//! minutes, so they are opt-in; `examples/pendulum_scale.rs` times them once).

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, SamplingMode};
use derivation::lagrange::{self, Equations};
use derivation::lagrangian::check::Checked;
use derivation::{linearize, pipeline, systems};
use std::hint::black_box;
use std::time::Duration;

fn sizes() -> Vec<usize> {
    let max: usize = std::env::var("PENDULUM_BENCH_MAX_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    [1, 2, 5, 10, 20, 40, 60]
        .into_iter()
        .filter(|&n| n <= max)
        .collect()
}

fn checked(n: usize) -> Checked {
    systems::pendulum_on_cart(n).expect("the generated source passes the checks")
}

fn derived(n: usize) -> (Checked, Equations) {
    let mut c = checked(n);
    let eq = lagrange::derive(&mut c.pool, &c.system).expect("the derivation succeeds");
    (c, eq)
}

/// Sample size and sampling for size `n`: few flat samples once an iteration takes long.
fn configure(g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>, n: usize) {
    if n >= 10 {
        g.sample_size(10);
        g.sampling_mode(SamplingMode::Flat);
        g.warm_up_time(Duration::from_millis(100));
        g.measurement_time(Duration::from_secs(1));
    } else {
        g.sample_size(20);
        g.warm_up_time(Duration::from_millis(300));
        g.measurement_time(Duration::from_secs(1));
    }
}

fn check(c: &mut Criterion) {
    let mut g = c.benchmark_group("pendulum_check");
    for n in sizes() {
        configure(&mut g, n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| black_box(checked(n)))
        });
    }
    g.finish();
}

fn derive_split(c: &mut Criterion) {
    let mut g = c.benchmark_group("pendulum_derive_split");
    for n in sizes() {
        configure(&mut g, n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter_batched(
                || checked(n),
                |mut c| {
                    let eq = lagrange::derive(&mut c.pool, &c.system).unwrap();
                    (c, eq)
                },
                BatchSize::PerIteration,
            )
        });
    }
    g.finish();
}

fn linearize(c: &mut Criterion) {
    let mut g = c.benchmark_group("pendulum_linearize");
    for n in sizes() {
        configure(&mut g, n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter_batched(
                || derived(n),
                |(mut c, eq)| {
                    let lin =
                        linearize::linearize(&mut c.pool, &eq, &c.declarations.channel_symbols);
                    (c, eq, lin)
                },
                BatchSize::PerIteration,
            )
        });
    }
    g.finish();
}

fn cse(c: &mut Criterion) {
    let mut g = c.benchmark_group("pendulum_cse");
    for n in sizes() {
        configure(&mut g, n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter_batched(
                || derived(n),
                |(mut c, eq)| {
                    let prog = pipeline::mass_and_forcing(&mut c.pool, &eq);
                    (c, eq, prog)
                },
                BatchSize::PerIteration,
            )
        });
    }
    g.finish();
}

fn all_stages(c: &mut Criterion) {
    let mut g = c.benchmark_group("pendulum_all_stages");
    for n in sizes() {
        configure(&mut g, n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| {
                let mut c = checked(n);
                let d =
                    pipeline::run(&mut c.pool, &c.system, &c.declarations.channel_symbols).unwrap();
                black_box((c, d))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, check, derive_split, linearize, cse, all_stages);
criterion_main!(benches);
