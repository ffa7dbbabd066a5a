//! Per-call cost of the 20-link pendulum on a cart (21 DOF, `PendulumOnCart20`), the unit of
//! PyDy's published figure (pydy PR #345: about 49.5 µs per right-hand-side call with Cython,
//! on other hardware): the generated `mass_matrix_and_rest` alone; PyDy's whole right-hand
//! side (M and the rest, the Cholesky solve of `M q'' = -rest`, `[q'; q'']`, `pendulum20::rhs`);
//! and the batched `mass_matrix_and_rest_lanes` at 4 states per call, reported per call of 4
//! (divide by 4 for a state; the throughput line is states per second). One fixed random
//! state: the straight-line code costs the same at any finite point.

use callgrind_harness::pendulum20::{rhs, State};
use callgrind_harness::{PendulumOnCart20, PendulumOnCart20Parameters};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use derivation::equality::SplitMix;
use model::{Base, ParameterSet};
use nalgebra::{SMatrix, SVector};
use std::hint::black_box;

const N: usize = 21;

/// Masses and lengths in `[0.5, 1.5)`, g = 9.81; angles in `[-pi, pi)`, rates in `[-1, 1)`,
/// the cart force 1 N.
fn point() -> (PendulumOnCart20Parameters, State, f64) {
    let mut rng = SplitMix(20);
    let mut p = PendulumOnCart20Parameters::default();
    for name in <PendulumOnCart20Parameters as ParameterSet>::NAMES {
        let v = if *name == "g" {
            9.81
        } else {
            rng.uniform(0.5, 1.5)
        };
        p.set(name, v)
            .expect("a positive value satisfies every bound");
    }
    let pi = std::f64::consts::PI;
    let x = State::from_fn(|i, _| match i {
        0 => 0.1,
        1..N => rng.uniform(-pi, pi),
        _ => rng.uniform(-1.0, 1.0),
    });
    (p, x, 1.0)
}

fn calls(c: &mut Criterion) {
    let (p, x, f) = point();
    let q = x.fixed_rows::<N>(0).into_owned();
    let qd = x.fixed_rows::<N>(N).into_owned();
    let mut base = Base::<1>::at_rest();
    base.position = [f];
    assert!(
        rhs(&p, &x, f).is_some(),
        "the benchmark state has a positive definite M"
    );

    let mut g = c.benchmark_group("pendulum_on_cart_20_call");
    g.bench_function("mass_matrix_and_rest", |b| {
        b.iter(|| {
            PendulumOnCart20::mass_matrix_and_rest(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&base),
            )
        })
    });
    g.bench_function("rhs_cholesky", |b| {
        b.iter(|| rhs(black_box(&p), black_box(&x), black_box(f)))
    });
    g.finish();

    const L: usize = 4;
    let qs: [SVector<f64, N>; L] = std::array::from_fn(|l| {
        let mut q = q;
        q[0] += l as f64 * 1e-3;
        q
    });
    let qds = [qd; L];
    let bases = [base; L];
    let mut out = [(SMatrix::<f64, N, N>::zeros(), SVector::<f64, N>::zeros()); L];
    let mut g = c.benchmark_group("pendulum_on_cart_20_lanes");
    g.throughput(Throughput::Elements(L as u64));
    g.bench_function(format!("lanes{L}"), |b| {
        b.iter(|| {
            let (p, qs, qds, bases) = black_box((&p, &qs, &qds, &bases));
            PendulumOnCart20::mass_matrix_and_rest_lanes(p, qs, qds, bases, &mut out);
            black_box(&out);
        })
    });
    g.finish();
}

criterion_group!(benches, calls);
criterion_main!(benches);
