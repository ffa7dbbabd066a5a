//! Loading a model at run time: its file read into tokens, parsed, checked and derived
//! (`lagrangian::file::load`), and every program compiled into a tape
//! (`lagrangian::runtime::tapes`), for HeadNeck4 (`model/src/models/head_neck4.rs`) and the
//! 24-DOF cervical spine (`model/spine/src/cervical_spine.rs`). The peer in the same run is
//! the macro's expansion of the same file (`lagrangian::generate`: parse, check, derive and
//! emit Rust), the work the compile-time path does before rustc compiles the result.

use criterion::{criterion_group, criterion_main, Criterion};
use derivation::lagrangian::{self, file, runtime, source};
use std::hint::black_box;
use std::time::Duration;

const HEAD_NECK4: &str = include_str!("../../model/src/models/head_neck4.rs");
const SPINE: &str = include_str!("../../model/spine/src/cervical_spine.rs");

fn load_and_tapes(path: &str, text: &str, name: &str) -> usize {
    let mut built = file::load(path, text, Some(name)).expect("loads");
    let tapes = runtime::tapes(&mut built).expect("tapes");
    tapes.mass_and_rest.instructions()
}

fn bench(c: &mut Criterion, path: &str, text: &'static str, name: &str, slow: bool) {
    let mut g = c.benchmark_group("load_model_file");
    if slow {
        g.sample_size(10);
        g.warm_up_time(Duration::from_secs(1));
        g.measurement_time(Duration::from_secs(20));
    }
    g.bench_function(format!("{name}/load_derive_tapes"), |b| {
        b.iter(|| black_box(load_and_tapes(path, text, name)))
    });
    let tokens = source::find(text, name).expect("the model's invocation");
    g.bench_function(format!("{name}/macro_expansion"), |b| {
        b.iter(|| black_box(lagrangian::generate(tokens.clone())))
    });
    g.finish();
}

fn head_neck4(c: &mut Criterion) {
    bench(
        c,
        "model/src/models/head_neck4.rs",
        HEAD_NECK4,
        "HeadNeck4",
        false,
    );
}

fn spine(c: &mut Criterion) {
    bench(
        c,
        "model/spine/src/cervical_spine.rs",
        SPINE,
        "CervicalSpine",
        true,
    );
}

criterion_group!(benches, head_neck4, spine);
criterion_main!(benches);
