//! A 10^6-sample Monte Carlo of HeadNeck4's natural frequencies (issue #13's target: under
//! 10 s on the 2-core machine), with 1 and 2 threads side by side, end to end: sampling,
//! parameters, linearization, the allocation-free eigenvalues, and the exact percentile
//! bands of the four frequencies and the stability margin.
//!
//! The nominal point is the center helmet's HeadNeck4 parameters under the default
//! assumptions, with `beta_thetaH` for head bobbing at 5 Hz (what `thesis::case` and
//! `thesis::helmet_study::beta_for_frequency` give, to four digits; modes 0.897, 1.11, 5.00
//! and 5.87 Hz) at its geometric operating point. Around it: the head/helmet mass, its
//! distance from the pivot and its pitch inertia as anthropometric normals (mean +- SD,
//! about 5-10%), the head spring uniform over +-25% and the neck spring a truncated normal.
//!
//! Two sizes: 10^5 samples (criterion's default statistics), and 10^6 samples measured ten
//! times per thread count (the target's size).

use criterion::{criterion_group, criterion_main, Criterion};
use model::analysis::sweep::{
    bands, evaluate_sample, run, Design, Distribution, Failure, Layout, Shard, SweepSpec, Variable,
    DEFAULT_PERCENTILES,
};
use model::models::{HeadNeck4, HeadNeck4Parameters};
use nalgebra::Vector4;
use std::hint::black_box;
use std::time::Duration;

/// Table 5's head plus Table 6's center helmet, kg.
const HEAD_HELMET_KG: f64 = 4.24 + 2.04;

/// The center helmet's parameters (module documentation), SI.
#[allow(clippy::needless_update)]
fn nominal() -> HeadNeck4Parameters {
    HeadNeck4Parameters {
        m_n: 1.06,
        m_h: HEAD_HELMET_KG,
        l_n: 0.05116,
        len_n: 0.1118,
        len_h: 0.03389,
        i_yy_o: 0.0021,
        i_yz_o: 0.0,
        i_zz_o: 0.0026,
        i_yy_p: 0.0288,
        i_yz_p: 0.0,
        i_zz_p: 0.04444,
        beta_theta_n: 20.0,
        beta_theta_h: 13.54,
        beta_phi_n: 5.0,
        beta_phi_h: 2.0,
        g: 9.80665,
        // Every value is given; the base sets any parameter added later with a default.
        ..model::models::HeadNeck4Required {}.into()
    }
}

fn normal(name: &str, mean: f64, sd: f64) -> Variable {
    Variable {
        name: name.into(),
        unit: String::new(),
        distribution: Distribution::Normal {
            mean,
            sd,
            min: None,
            max: None,
        },
    }
}

fn spec(samples: u64) -> SweepSpec {
    let mut variables = vec![
        normal("m_h", HEAD_HELMET_KG, 0.3),
        normal("len_h", 0.03389, 0.003),
        normal("i_yy_p", 0.0288, 0.002),
        Variable {
            name: "beta_theta_h".into(),
            unit: String::new(),
            distribution: Distribution::Uniform {
                low: 10.0,
                high: 17.0,
            },
        },
    ];
    variables.push(Variable {
        distribution: Distribution::Normal {
            mean: 20.0,
            sd: 3.0,
            min: Some(10.0),
            max: Some(30.0),
        },
        ..normal("beta_theta_n", 0.0, 1.0)
    });
    SweepSpec {
        variables,
        design: Design::MonteCarlo { samples },
        seed: 1988,
        percentiles: DEFAULT_PERCENTILES.to_vec(),
    }
}

/// The whole sweep on the current rayon pool: samples, modes, margin, and their bands (the
/// median head-bobbing frequency is returned so nothing is optimised away).
fn sweep(spec: &SweepSpec, p0: &HeadNeck4Parameters, q0: &Vector4<f64>) -> f64 {
    let layout = Layout::modes_only(4);
    let evaluate = |x: &[f64], row: &mut [f64]| -> Result<(), Failure> {
        let mut p = *p0;
        p.m_h = x[0];
        p.len_h = x[1];
        p.i_yy_p = x[2];
        p.beta_theta_h = x[3];
        p.beta_theta_n = x[4];
        evaluate_sample::<HeadNeck4, 4, 3, 6>(&p, q0, None, row)
    };
    let results = run(spec, &layout, Shard::WHOLE, evaluate).expect("runs");
    let b = bands(&layout, &results, &spec.percentiles);
    b.frequencies.expect("some samples succeed")[2].percentiles[2]
}

fn monte_carlo(c: &mut Criterion) {
    let p0 = nominal();
    let q0 = Vector4::new(0.17985, 0.0, 0.022181, 0.0);
    // One pool per thread count, built once: the samples and the bands' sorts both run on it.
    let pools: Vec<(usize, rayon::ThreadPool)> = [1usize, 2]
        .into_iter()
        .map(|t| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .expect("pool");
            (t, pool)
        })
        .collect();
    for (samples, label, runs) in [(100_000u64, "1e5", 20usize), (1_000_000, "1e6", 10)] {
        let s = spec(samples);
        // The result itself, once: the same with both thread counts.
        let medians: Vec<u64> = pools
            .iter()
            .map(|(_, pool)| pool.install(|| sweep(&s, &p0, &q0)).to_bits())
            .collect();
        assert_eq!(medians[0], medians[1], "deterministic across threads");
        eprintln!(
            "{label} samples: median frequency of mode 3 = {:.4} Hz",
            f64::from_bits(medians[0])
        );
        let mut g = c.benchmark_group(format!("monte_carlo_head_neck4_modes_{label}"));
        g.sample_size(runs);
        g.warm_up_time(Duration::from_millis(if samples > 100_000 {
            1
        } else {
            500
        }));
        g.measurement_time(Duration::from_secs(if samples > 100_000 { 60 } else { 10 }));
        for (threads, pool) in &pools {
            let name = format!("{threads}_thread{}", if *threads > 1 { "s" } else { "" });
            g.bench_function(name, |b| {
                b.iter(|| pool.install(|| sweep(black_box(&s), &p0, &q0)))
            });
        }
        g.finish();
    }
}

criterion_group!(benches, monte_carlo);
criterion_main!(benches);
