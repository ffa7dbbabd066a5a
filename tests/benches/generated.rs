//! Benchmarks of the `lagrangian!` path, over every model of the catalog
//! (`model::for_each_model!`): expansion time (the whole macro pipeline, parse -> check ->
//! derive -> emit, run on the model's own source) and the per-call cost of the generated mass
//! matrix + residual; and for HeadNeck4 at the thesis's parameters, the generated code against
//! the hand-written 4-DOF version; and the batched `mass_matrix_and_rest_lanes` (L = 4 and 8
//! states per call) beside L single calls, as throughput in states per second.

use criterion::measurement::WallTime;
use criterion::{
    criterion_group, criterion_main, BenchmarkGroup, BenchmarkId, Criterion, Throughput,
};
use headneck_tests::lagrangian_input;
use model::models::{HeadNeck4, HeadNeck4Parameters, CATALOG};
use model::{Base, Model, ParameterSet};
use nalgebra::{SMatrix, SVector};
use std::hint::black_box;

fn expansion(c: &mut Criterion) {
    let mut g = c.benchmark_group("macro_expansion");
    for e in CATALOG {
        let tokens = lagrangian_input(e.source, e.name);
        g.bench_with_input(BenchmarkId::from_parameter(e.name), &tokens, |b, t| {
            b.iter(|| black_box(derivation::lagrangian::generate(t.clone())))
        });
    }
    g.finish();
}

/// `M + residual` of model `M` at a fixed benchmark point: every parameter 0.7 (g = 9.81),
/// coordinates, rates and accelerations spread over the range, the base accelerating. The
/// straight-line code costs the same at any finite point, so one point per model suffices.
fn mass_plus_residual<M, const N: usize, const C: usize, const K: usize>(
    g: &mut BenchmarkGroup<'_, WallTime>,
) where
    M: Model<N, C, K>,
    M::Parameters: Default,
{
    let mut p = M::Parameters::default();
    for name in <M::Parameters as ParameterSet>::NAMES {
        p.set(name, if *name == "g" { 9.81 } else { 0.7 })
            .expect("0.7 satisfies every declared bound");
    }
    let q = SVector::<f64, N>::from_fn(|i, _| 0.2 + 0.05 * i as f64);
    let qd = SVector::<f64, N>::from_fn(|i, _| 0.1 * i as f64 - 0.3);
    let qdd = SVector::<f64, N>::from_fn(|i, _| 0.5 - 0.1 * i as f64);
    let mut base = Base::<C>::at_rest();
    for (i, a) in base.acceleration.iter_mut().enumerate() {
        *a = 0.5 - 0.3 * i as f64;
    }
    g.bench_function(format!("{}/generated", M::NAME), |b| {
        b.iter(|| {
            let (p, q, qd, qdd, base) = black_box((&p, &q, &qd, &qdd, &base));
            let (m, rest) = M::mass_matrix_and_rest(p, q, qd, base);
            (m, m * qdd + rest)
        })
    });
}

fn catalog_per_call(c: &mut Criterion) {
    let mut g = c.benchmark_group("catalog_mass_matrix_plus_residual");
    macro_rules! each {
        ($($ty:ident = $file:literal),* $(,)?) => {
            $(mass_plus_residual::<model::models::$ty, _, _, _>(&mut g);)*
        };
    }
    model::for_each_model!(each);
    g.finish();
}

#[allow(clippy::needless_update)]
fn thesis_parameters() -> HeadNeck4Parameters {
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
        // Every value is given; the base sets any parameter added later with a default.
        ..model::models::HeadNeck4Required {}.into()
    }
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
    g.bench_function("HeadNeck4/hand_written", |b| {
        b.iter(|| {
            let (p, q, qd, qdd, base) = black_box((&p, &q, &qd, &qdd, &base));
            headneck_tests::hand_written::mass_and_residual(p, q, qd, qdd, base)
        })
    });
    g.finish();
}

/// `L` states at the benchmark point of [`mass_plus_residual`], `q[0]` moved by `l * 1e-3` in
/// lane `l`: L single calls against one batched call, both reported per state.
fn lanes<M, const N: usize, const C: usize, const K: usize, const L: usize>(
    g: &mut BenchmarkGroup<'_, WallTime>,
) where
    M: Model<N, C, K>,
    M::Parameters: Default,
{
    let mut p = M::Parameters::default();
    for name in <M::Parameters as ParameterSet>::NAMES {
        p.set(name, if *name == "g" { 9.81 } else { 0.7 })
            .expect("0.7 satisfies every declared bound");
    }
    let q: [SVector<f64, N>; L] =
        std::array::from_fn(|l| SVector::from_fn(|i, _| 0.2 + 0.05 * i as f64 + 1e-3 * l as f64));
    let qd = [SVector::<f64, N>::from_fn(|i, _| 0.1 * i as f64 - 0.3); L];
    let mut base = [Base::<C>::at_rest(); L];
    for b in base.iter_mut() {
        for (i, a) in b.acceleration.iter_mut().enumerate() {
            *a = 0.5 - 0.3 * i as f64;
        }
    }
    let mut out = [(SMatrix::<f64, N, N>::zeros(), SVector::<f64, N>::zeros()); L];
    g.throughput(Throughput::Elements(L as u64));
    g.bench_function(format!("{}/single_x{L}", M::NAME), |b| {
        b.iter(|| {
            let (p, q, qd, base) = black_box((&p, &q, &qd, &base));
            for l in 0..L {
                out[l] = M::mass_matrix_and_rest(p, &q[l], &qd[l], &base[l]);
            }
            black_box(&out);
        })
    });
    g.bench_function(format!("{}/lanes{L}", M::NAME), |b| {
        b.iter(|| {
            let (p, q, qd, base) = black_box((&p, &q, &qd, &base));
            M::mass_matrix_and_rest_lanes(p, q, qd, base, &mut out);
            black_box(&out);
        })
    });
}

fn batched(c: &mut Criterion) {
    let mut g = c.benchmark_group("mass_matrix_and_rest_lanes");
    lanes::<HeadNeck4, 4, 3, 6, 4>(&mut g);
    lanes::<HeadNeck4, 4, 3, 6, 8>(&mut g);
    lanes::<model::models::HeadNeck6, 6, 3, 6, 4>(&mut g);
    lanes::<model::models::HeadNeck6, 6, 3, 6, 8>(&mut g);
    lanes::<model::models::Chain4, 8, 3, 0, 4>(&mut g);
    lanes::<model::models::Chain4, 8, 3, 0, 8>(&mut g);
    g.finish();
}

criterion_group!(benches, per_call, catalog_per_call, batched, expansion);
criterion_main!(benches);
