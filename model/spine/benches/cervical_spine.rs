//! Benchmarks of the 24-DOF cervical spine, all in one run so their ratios are side by side:
//!
//! | group | measures |
//! |---|---|
//! | `cervical_spine_expansion/derive` | parse, check and derive the `lagrangian!` block (`lagrangian::source::build`): Lagrange's equations, split, linearization, Horner + CSE of every generated function |
//! | `cervical_spine_expansion/generate` | the whole macro expansion (`lagrangian::generate`: the above plus emitting the Rust tokens) |
//! | `cervical_spine_call/mass_and_rest` | one call of the generated `M + rest` at a random state |
//! | `cervical_spine_call/linearize` | one call of the generated `linearize` (M0, C0, K0, B0, r0) |
//! | `cervical_spine_call/accelerations` | `M + rest` and the Cholesky solve |
//!
//! The expansion groups run the derivation as a library (optimised, as the proc macro is built
//! with `opt-level = 3` in both profiles), from the very source text the macro sees.

use cervical_spine::{CervicalSpine, CervicalSpineParameters, CervicalSpineRequired};
use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use derivation::equality::SplitMix;
use derivation::lagrangian;
use model::Base;
use nalgebra::SVector;
use std::hint::black_box;
use std::time::Duration;

const SOURCE: &str = include_str!("../src/cervical_spine.rs");

fn expansion(c: &mut Criterion) {
    let mut g = c.benchmark_group("cervical_spine_expansion");
    g.sample_size(10);
    g.sampling_mode(SamplingMode::Flat);
    g.warm_up_time(Duration::from_millis(100));
    g.measurement_time(Duration::from_secs(5));
    g.bench_function("derive", |b| {
        b.iter(|| black_box(lagrangian::source::build(SOURCE, "CervicalSpine").unwrap()))
    });
    let tokens = lagrangian::source::find(SOURCE, "CervicalSpine").unwrap();
    g.bench_function("generate", |b| {
        b.iter(|| black_box(lagrangian::generate(tokens.clone())))
    });
    g.finish();
}

fn calls(c: &mut Criterion) {
    let p: CervicalSpineParameters = CervicalSpineRequired {}.into();
    let mut rng = SplitMix(11);
    let q = SVector::<f64, 24>::from_fn(|_, _| rng.uniform(-0.3, 0.3));
    let qd = SVector::<f64, 24>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
    let mut base = Base::<3>::at_rest();
    base.acceleration = [1.0, -0.5, 0.3];
    base.velocity = [0.2, 0.1, -0.1];
    let mut g = c.benchmark_group("cervical_spine_call");
    g.bench_function("mass_and_rest", |b| {
        b.iter(|| {
            CervicalSpine::mass_matrix_and_rest(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&base),
            )
        })
    });
    g.bench_function("linearize", |b| {
        b.iter(|| CervicalSpine::linearize(black_box(&p), black_box(&q)))
    });
    g.bench_function("accelerations", |b| {
        b.iter(|| {
            CervicalSpine::accelerations(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&base),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, expansion, calls);
criterion_main!(benches);
