//! The run-time tape of the 20-link pendulum on a cart's M + rest (21 DOF), built from the
//! very source the compiled `PendulumOnCart20` expands (`derivation::systems::
//! pendulum_on_cart_source(20)`, loaded with `derivation::lagrangian::file`), against the
//! compiled `mass_matrix_and_rest` in the same run: per call, and per state in batches of 4
//! (`run_lanes` against `mass_matrix_and_rest_lanes`). The state is the one of `rhs.rs`
//! (SplitMix64 seed 20); the straight-line code costs the same at any finite point.

use callgrind_harness::{PendulumOnCart20, PendulumOnCart20Parameters};
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use derivation::codegen::bytecode::Tape;
use derivation::equality::SplitMix;
use derivation::lagrangian::{file, runtime};
use model::{Base, ParameterSet};
use nalgebra::{SMatrix, SVector};
use std::hint::black_box;

const N: usize = 21;

type Point = (
    PendulumOnCart20Parameters,
    SVector<f64, N>,
    SVector<f64, N>,
    Base<1>,
);

/// Masses and lengths in `[0.5, 1.5)`, g = 9.81; angles in `[-pi, pi)`, rates in `[-1, 1)`,
/// the cart force 1 N.
fn point() -> Point {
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
    let q = SVector::<f64, N>::from_fn(|i, _| match i {
        0 => 0.1,
        _ => rng.uniform(-pi, pi),
    });
    let qd = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
    let mut base = Base::<1>::at_rest();
    base.position = [1.0];
    (p, q, qd, base)
}

/// The M + rest tape from the pendulum's source, the flat input of `x`, and where `q[0]` sits
/// in it.
fn tape(x: &Point) -> (Tape, Vec<f64>, usize) {
    let source = derivation::systems::pendulum_on_cart_source(20);
    let mut built =
        file::load("pendulum_on_cart_20.rs", &source, Some("PendulumOnCart20")).expect("loads");
    let tapes = runtime::tapes(&mut built).expect("tapes");
    let layout = &tapes.layout;
    let (p, q, qd, base) = x;
    let mut inputs = vec![0.0; layout.len];
    for (i, name) in <PendulumOnCart20Parameters as ParameterSet>::NAMES
        .iter()
        .enumerate()
    {
        inputs[layout.parameters.start + i] = p.get(name).expect("a parameter");
    }
    inputs[layout.q.clone()].copy_from_slice(q.as_slice());
    inputs[layout.qd.clone()].copy_from_slice(qd.as_slice());
    inputs[layout.base_position.clone()].copy_from_slice(&base.position);
    inputs[layout.base_velocity.clone()].copy_from_slice(&base.velocity);
    inputs[layout.base_acceleration.clone()].copy_from_slice(&base.acceleration);
    inputs[layout.time] = base.time;
    (tapes.mass_and_rest, inputs, layout.q.start)
}

fn calls(c: &mut Criterion) {
    let x = point();
    let (tape, inputs, q_start) = tape(&x);
    let (p, q, qd, base) = x;
    let mut out = vec![0.0; tape.output_len()];
    let mut scratch = Vec::new();
    let mut g = c.benchmark_group("pendulum_on_cart_20_tape");
    g.bench_function("compiled", |b| {
        b.iter(|| {
            PendulumOnCart20::mass_matrix_and_rest(
                black_box(&p),
                black_box(&q),
                black_box(&qd),
                black_box(&base),
            )
        })
    });
    g.bench_function("tape", |b| {
        b.iter(|| {
            tape.run(black_box(&inputs), &mut out, &mut scratch)
                .expect("runs");
            black_box(&out);
        })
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
    let mut compiled = [(SMatrix::<f64, N, N>::zeros(), SVector::<f64, N>::zeros()); L];
    let lanes: Vec<[f64; L]> = inputs
        .iter()
        .enumerate()
        .map(|(i, &v)| std::array::from_fn(|l| if i == q_start { v + l as f64 * 1e-3 } else { v }))
        .collect();
    let mut out = vec![[0.0; L]; tape.output_len()];
    let mut scratch = Vec::new();
    let mut g = c.benchmark_group("pendulum_on_cart_20_tape_lanes");
    g.throughput(Throughput::Elements(L as u64));
    g.bench_function(format!("compiled_lanes{L}"), |b| {
        b.iter(|| {
            let (p, qs, qds, bases) = black_box((&p, &qs, &qds, &bases));
            PendulumOnCart20::mass_matrix_and_rest_lanes(p, qs, qds, bases, &mut compiled);
            black_box(&compiled);
        })
    });
    g.bench_function(format!("tape_lanes{L}"), |b| {
        b.iter(|| {
            tape.run_lanes(black_box(&lanes), &mut out, &mut scratch)
                .expect("runs");
            black_box(&out);
        })
    });
    g.finish();
}

criterion_group!(benches, calls);
criterion_main!(benches);
