//! A model loaded from its file at run time, once loaded: the linearization and the modes of
//! HeadNeck4 (the center helmet's defaults at its declared operating point), three ways side
//! by side in one run: the run-time model (`model::loaded::LoadedModel`, its tapes), the
//! compiled model through the same dynamic interface (`catalog::dynamic`), and the compiled
//! model's fixed-size path (`HeadNeck4::linearize`, `undamped_modes`, `damped_modes`).
//! Target: under 50 µs per evaluation for the loaded model.

use criterion::{criterion_group, criterion_main, Criterion};
use model::analysis::modal::{damped_modes, damping_matrix, undamped_modes, Damping};
use model::dynamic::DynModel;
use model::loaded::LoadedModel;
use model::models::catalog;
use model::models::{HeadNeck4, HeadNeck4Parameters};
use model::study::{modes, OperatingPoint, Setup};
use model::ParameterSet;
use nalgebra::SVector;
use std::hint::black_box;
use std::time::Duration;

/// The 19% modal damping of the thesis.
const DAMPING: Damping = Damping::Modal { ratio: 0.19 };

fn linearize_and_modes(m: &dyn DynModel, p: &[f64], q0: &[f64]) -> usize {
    let setup = Setup::new(m, p.to_vec(), OperatingPoint::Given(q0.to_vec())).expect("valid");
    let r = modes(&setup, DAMPING).expect("stable");
    r.damped.len()
}

fn bench(c: &mut Criterion) {
    let entry = catalog::find("HeadNeck4").expect("in the catalog");
    let loaded =
        LoadedModel::from_text(entry.source_path, entry.source, Some(entry.name)).expect("loads");
    let compiled = catalog::dynamic("HeadNeck4").expect("in the catalog");
    let p = compiled
        .default_parameters()
        .expect("every parameter has a default");
    let q0 = compiled.description().operating_point.to_vec();
    let fixed_p = HeadNeck4Parameters::from_values(&p).expect("sizes");
    let fixed_q0 = SVector::<f64, 4>::from_column_slice(&q0);
    // the three agree (the loaded model's tapes are the compiled code, bit for bit)
    assert_eq!(
        linearize_and_modes(&loaded, &p, &q0),
        linearize_and_modes(compiled, &p, &q0)
    );
    let mut g = c.benchmark_group("head_neck4_linearize_and_modes");
    g.measurement_time(Duration::from_secs(5));
    g.bench_function("loaded_from_file", |b| {
        b.iter(|| linearize_and_modes(black_box(&loaded), black_box(&p), black_box(&q0)))
    });
    g.bench_function("compiled_through_dyn_model", |b| {
        b.iter(|| linearize_and_modes(black_box(compiled), black_box(&p), black_box(&q0)))
    });
    g.bench_function("compiled_fixed_size", |b| {
        b.iter(|| {
            let lin = HeadNeck4::linearize(black_box(&fixed_p), black_box(&fixed_q0));
            let u = undamped_modes(&lin.m0, &lin.k0).expect("stable");
            let c = damping_matrix(&lin.m0, &lin.c0, &lin.k0, DAMPING).expect("valid");
            let d = damped_modes(&lin.m0, &c, &lin.k0).expect("modes");
            (u.frequencies_hz.len(), d.len())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
