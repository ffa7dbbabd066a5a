//! The run-time tape of HeadNeck4's M + rest (`derivation::codegen::bytecode`, built from the
//! model's source file) against the compiled `mass_matrix_and_rest` the macro generated from
//! the same file, in the same run: per call, and per state in batches of 4 and 8
//! (`run_lanes` against `mass_matrix_and_rest_lanes`). The tape's inputs are its flat slice,
//! filled once; its outputs the upper triangle and the rest, as the program orders them.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use derivation::codegen::bytecode::Tape;
use derivation::lagrangian::{file, runtime};
use model::models::{HeadNeck4, HeadNeck4Parameters, HeadNeck4Required};
use model::{Base, ParameterSet};
use nalgebra::{SMatrix, SVector};
use std::hint::black_box;

const N: usize = 4;

fn thesis_parameters() -> HeadNeck4Parameters {
    #[allow(clippy::needless_update)]
    HeadNeck4Parameters {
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
        ..HeadNeck4Required {}.into()
    }
}

/// The M + rest tape of HeadNeck4 from its file, and its input layout.
fn tape() -> (Tape, runtime::InputLayout) {
    let path = "model/src/models/head_neck4.rs";
    let text = std::fs::read_to_string(format!("{}/../{path}", env!("CARGO_MANIFEST_DIR")))
        .expect("the model's file");
    let mut built = file::load(path, &text, Some("HeadNeck4")).expect("loads");
    let tapes = runtime::tapes(&mut built).expect("tapes");
    (tapes.mass_and_rest, tapes.layout)
}

/// The flat input of the tape at the arguments of the compiled call.
fn flat(
    layout: &runtime::InputLayout,
    p: &HeadNeck4Parameters,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    base: &Base<3>,
) -> Vec<f64> {
    let mut x = vec![0.0; layout.len];
    for (i, name) in <HeadNeck4Parameters as ParameterSet>::NAMES
        .iter()
        .enumerate()
    {
        x[layout.parameters.start + i] = p.get(name).expect("a parameter");
    }
    x[layout.q.clone()].copy_from_slice(q.as_slice());
    x[layout.qd.clone()].copy_from_slice(qd.as_slice());
    x[layout.base_position.clone()].copy_from_slice(&base.position);
    x[layout.base_velocity.clone()].copy_from_slice(&base.velocity);
    x[layout.base_acceleration.clone()].copy_from_slice(&base.acceleration);
    x[layout.time] = base.time;
    x
}

fn state() -> (
    HeadNeck4Parameters,
    SVector<f64, N>,
    SVector<f64, N>,
    Base<3>,
) {
    let p = thesis_parameters();
    let q = SVector::<f64, N>::new(0.2, 0.1, 0.4, -0.1);
    let qd = SVector::<f64, N>::new(0.3, -0.2, 0.5, 0.1);
    let mut base = Base::<3>::at_rest();
    base.acceleration = [0.5, -0.3, 4.9];
    (p, q, qd, base)
}

fn per_call(c: &mut Criterion) {
    let (tape, layout) = tape();
    let (p, q, qd, base) = state();
    let inputs = flat(&layout, &p, &q, &qd, &base);
    let mut out = vec![0.0; tape.output_len()];
    let mut scratch = Vec::new();
    let mut g = c.benchmark_group("tape_mass_and_rest");
    g.bench_function("HeadNeck4/compiled", |b| {
        b.iter(|| {
            let (p, q, qd, base) = black_box((&p, &q, &qd, &base));
            HeadNeck4::mass_matrix_and_rest(p, q, qd, base)
        })
    });
    g.bench_function("HeadNeck4/tape", |b| {
        b.iter(|| {
            tape.run(black_box(&inputs), &mut out, &mut scratch)
                .expect("runs");
            black_box(&out);
        })
    });
    g.finish();
}

fn batch<const L: usize>(c: &mut Criterion) {
    let (tape, layout) = tape();
    let (p, q1, qd1, base1) = state();
    let q: [SVector<f64, N>; L] = std::array::from_fn(|l| q1.add_scalar(1e-3 * l as f64));
    let qd = [qd1; L];
    let base = [base1; L];
    let flats: Vec<Vec<f64>> = (0..L)
        .map(|l| flat(&layout, &p, &q[l], &qd[l], &base[l]))
        .collect();
    let inputs: Vec<[f64; L]> = (0..layout.len)
        .map(|i| std::array::from_fn(|l| flats[l][i]))
        .collect();
    let mut out = vec![[0.0; L]; tape.output_len()];
    let mut scratch = Vec::new();
    let mut compiled = [(SMatrix::<f64, N, N>::zeros(), SVector::<f64, N>::zeros()); L];
    let mut g = c.benchmark_group("tape_mass_and_rest_lanes");
    g.throughput(Throughput::Elements(L as u64));
    g.bench_function(format!("HeadNeck4/compiled_lanes{L}"), |b| {
        b.iter(|| {
            let (p, q, qd, base) = black_box((&p, &q, &qd, &base));
            HeadNeck4::mass_matrix_and_rest_lanes(p, q, qd, base, &mut compiled);
            black_box(&compiled);
        })
    });
    g.bench_function(format!("HeadNeck4/tape_lanes{L}"), |b| {
        b.iter(|| {
            tape.run_lanes(black_box(&inputs), &mut out, &mut scratch)
                .expect("runs");
            black_box(&out);
        })
    });
    g.finish();
}

criterion_group!(benches, per_call, batch::<4>, batch::<8>);
criterion_main!(benches);
