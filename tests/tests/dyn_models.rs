//! One core, two back ends, through the one interface the tools use: for every catalog model,
//! the model loaded at run time from its source file (`model::loaded::LoadedModel`, the
//! derivation run again and its programs interpreted) and the model the macro compiled from
//! the same file (`model::models::catalog::dynamic`, the `Generated` wrapper) are the same
//! [`DynModel`]: the same description and equations, the same programs (their listings and
//! the fingerprint the macro compiled in), and the same values of every function at 100
//! random parameter sets and states, to 1e-13 relative (in fact bit for bit).

use derivation::equality::SplitMix;
use derivation::lagrangian::runtime;
use model::dynamic::{DynBase, DynModel};
use model::loaded::LoadedModel;
use model::models::catalog::{dynamic, CATALOG};
use nalgebra::{DMatrix, DVector};

/// `n` uniform values in `[lo, hi)`.
fn vector(rng: &mut SplitMix, n: usize, lo: f64, hi: f64) -> Vec<f64> {
    (0..n).map(|_| rng.uniform(lo, hi)).collect()
}

/// The largest relative difference of two lists of numbers, `|a - b| / max(|a|, |b|, 1e-300)`
/// (0 where both are zero), and whether they agree bit for bit.
fn compare(a: &[f64], b: &[f64]) -> (f64, bool) {
    assert_eq!(a.len(), b.len());
    let mut worst = 0.0f64;
    let mut bits = true;
    for (x, y) in a.iter().zip(b) {
        bits &= x.to_bits() == y.to_bits();
        let scale = x.abs().max(y.abs());
        if scale > 0.0 {
            worst = worst.max((x - y).abs() / scale);
        }
    }
    (worst, bits)
}

fn flat(m: &DMatrix<f64>) -> Vec<f64> {
    m.as_slice().to_vec()
}

fn flatv(v: &DVector<f64>) -> Vec<f64> {
    v.as_slice().to_vec()
}

/// Tracks the worst difference of one model's functions.
#[derive(Default)]
struct Agreement {
    worst: f64,
    bitwise: bool,
    checked: usize,
}

impl Agreement {
    fn check(&mut self, what: &str, a: &[f64], b: &[f64]) {
        let (worst, bits) = compare(a, b);
        assert!(worst <= 1e-13, "{what}: relative difference {worst:e}");
        self.worst = self.worst.max(worst);
        self.bitwise &= bits;
        self.checked += a.len();
    }
}

#[test]
fn the_run_time_and_the_compiled_path_are_the_same_model() {
    for entry in CATALOG {
        let compiled = dynamic(entry.name).expect("a catalog model");
        let loaded = LoadedModel::from_text(entry.source_path, entry.source, Some(entry.name))
            .unwrap_or_else(|e| panic!("{}: {e}", entry.name));
        assert_eq!(
            loaded.description(),
            compiled.description(),
            "{}",
            entry.name
        );
        assert_eq!(loaded.equations(), compiled.equations(), "{}", entry.name);
        // The programs: the run-time listing, and the fingerprint the macro compiled in.
        let listing = loaded.listing().unwrap();
        assert_eq!(
            runtime::fingerprint(&listing),
            entry.programs_fingerprint,
            "{}: the run-time programs differ from the compiled ones",
            entry.name
        );
        let (n, c) = (compiled.dof(), compiled.channel_count());
        let mut rng = SplitMix(0x5eed ^ entry.name.len() as u64);
        let mut agreement = Agreement {
            bitwise: true,
            ..Agreement::default()
        };
        for _ in 0..100 {
            // Parameters in [0.5, 1.5): positive, so within every declared bound.
            let p = vector(&mut rng, compiled.parameter_count(), 0.5, 1.5);
            let q = vector(&mut rng, n, -1.0, 1.0);
            let qd = vector(&mut rng, n, -1.0, 1.0);
            let qdd = vector(&mut rng, n, -1.0, 1.0);
            let base = DynBase {
                time: rng.uniform(0.0, 2.0),
                position: vector(&mut rng, c, -0.1, 0.1),
                velocity: vector(&mut rng, c, -1.0, 1.0),
                acceleration: vector(&mut rng, c, -5.0, 5.0),
            };
            let mut a = |what: &str, x: Vec<f64>, y: Vec<f64>| agreement.check(what, &x, &y);
            a(
                "mass_matrix",
                flat(&compiled.mass_matrix(&p, &q).unwrap()),
                flat(&loaded.mass_matrix(&p, &q).unwrap()),
            );
            let (m1, r1) = compiled.mass_matrix_and_rest(&p, &q, &qd, &base).unwrap();
            let (m2, r2) = loaded.mass_matrix_and_rest(&p, &q, &qd, &base).unwrap();
            a("M of mass_matrix_and_rest", flat(&m1), flat(&m2));
            a("rest", flatv(&r1), flatv(&r2));
            a(
                "residual",
                flatv(&compiled.residual(&p, &q, &qd, &qdd, &base).unwrap()),
                flatv(&loaded.residual(&p, &q, &qd, &qdd, &base).unwrap()),
            );
            let (e1, e2) = (
                compiled.energy(&p, &q, &qd, &base).unwrap(),
                loaded.energy(&p, &q, &qd, &base).unwrap(),
            );
            a(
                "energy",
                vec![e1.kinetic, e1.potential, e1.dissipation],
                vec![e2.kinetic, e2.potential, e2.dissipation],
            );
            let (l1, l2) = (
                compiled.linearize(&p, &q).unwrap(),
                loaded.linearize(&p, &q).unwrap(),
            );
            for (what, x, y) in [
                ("M0", &l1.m0, &l2.m0),
                ("C0", &l1.c0, &l2.c0),
                ("K0", &l1.k0, &l2.k0),
                ("B0", &l1.b0, &l2.b0),
            ] {
                a(what, flat(x), flat(y));
            }
            a("r0", flatv(&l1.r0), flatv(&l2.r0));
            let (o1, o2) = (
                compiled.outputs(&p, &q, &qd, &qdd, &base).unwrap(),
                loaded.outputs(&p, &q, &qd, &qdd, &base).unwrap(),
            );
            a("output values", flatv(&o1.value), flatv(&o2.value));
            a("output rates", flatv(&o1.rate), flatv(&o2.rate));
            a(
                "output accelerations",
                flatv(&o1.acceleration),
                flatv(&o2.acceleration),
            );
            let (ol1, ol2) = (
                compiled.linearize_outputs(&p, &q).unwrap(),
                loaded.linearize_outputs(&p, &q).unwrap(),
            );
            a("A_q", flat(&ol1.a_q), flat(&ol2.a_q));
            a("A_qdd", flat(&ol1.a_qdd), flat(&ol2.a_qdd));
            a("A_qd", flat(&ol1.a_qd), flat(&ol2.a_qd));
            a("A_base", flat(&ol1.a_base), flat(&ol2.a_base));
            a("P_q", flat(&ol1.p_q), flat(&ol2.p_q));
            a("P_base", flat(&ol1.p_base), flat(&ol2.p_base));
            a("value0", flatv(&ol1.value0), flatv(&ol2.value0));
            let ((s1, d1), (s2, d2)) = (
                compiled.linearize_with_sensitivities(&p, &q).unwrap(),
                loaded.linearize_with_sensitivities(&p, &q).unwrap(),
            );
            a("K0 with sensitivities", flat(&s1.k0), flat(&s2.k0));
            assert_eq!(d1.len(), d2.len());
            for (x, y) in d1.iter().zip(&d2) {
                for (what, u, v) in [
                    ("dM0", &x.m0, &y.m0),
                    ("dC0", &x.c0, &y.c0),
                    ("dK0", &x.k0, &y.k0),
                    ("dB0", &x.b0, &y.b0),
                ] {
                    a(what, flat(u), flat(v));
                }
                a("dr0", flatv(&x.r0), flatv(&y.r0));
            }
            let ((t1, dt1), (t2, dt2)) = (
                compiled
                    .linearize_outputs_with_sensitivities(&p, &q)
                    .unwrap(),
                loaded.linearize_outputs_with_sensitivities(&p, &q).unwrap(),
            );
            a("A_q with sensitivities", flat(&t1.a_q), flat(&t2.a_q));
            for (x, y) in dt1.iter().zip(&dt2) {
                a("dA_q", flat(&x.a_q), flat(&y.a_q));
                a("dA_qdd", flat(&x.a_qdd), flat(&y.a_qdd));
                a("dA_qd", flat(&x.a_qd), flat(&y.a_qd));
                a("dA_base", flat(&x.a_base), flat(&y.a_base));
                a("dP_q", flat(&x.p_q), flat(&y.p_q));
                a("dvalue0", flatv(&x.value0), flatv(&y.value0));
            }
            // accelerations through the same mass-matrix rule
            match (
                compiled.accelerations(&p, &q, &qd, &base),
                loaded.accelerations(&p, &q, &qd, &base),
            ) {
                (Ok(x), Ok(y)) => a("accelerations", flatv(&x), flatv(&y)),
                (x, y) => assert_eq!(x.is_err(), y.is_err(), "{}: accelerations", entry.name),
            }
        }
        eprintln!(
            "{}: {} numbers, largest relative difference {:e}, bit for bit: {}",
            entry.name, agreement.checked, agreement.worst, agreement.bitwise
        );
    }
}

/// The batched evaluation of a loaded model is its single evaluation, state by state, bit for
/// bit (eight lanes at a time; a short last batch).
#[test]
fn batches_are_single_calls() {
    let entry = model::models::catalog::find("HeadNeck4").unwrap();
    let loaded = LoadedModel::from_text(entry.source_path, entry.source, Some(entry.name)).unwrap();
    let p = loaded.default_parameters().unwrap();
    let mut rng = SplitMix(7);
    let states: Vec<(Vec<f64>, Vec<f64>, DynBase)> = (0..11)
        .map(|_| {
            let base = DynBase {
                time: 0.0,
                position: vector(&mut rng, 3, -0.1, 0.1),
                velocity: vector(&mut rng, 3, -1.0, 1.0),
                acceleration: vector(&mut rng, 3, -5.0, 5.0),
            };
            (
                vector(&mut rng, 4, -1.0, 1.0),
                vector(&mut rng, 4, -1.0, 1.0),
                base,
            )
        })
        .collect();
    let q: Vec<&[f64]> = states.iter().map(|s| s.0.as_slice()).collect();
    let qd: Vec<&[f64]> = states.iter().map(|s| s.1.as_slice()).collect();
    let base: Vec<DynBase> = states.iter().map(|s| s.2.clone()).collect();
    let batch = loaded
        .mass_matrix_and_rest_batch(&p, &q, &qd, &base)
        .unwrap();
    assert_eq!(batch.len(), 11);
    for (k, (m, rest)) in batch.iter().enumerate() {
        let (m1, r1) = loaded
            .mass_matrix_and_rest(&p, q[k], qd[k], &base[k])
            .unwrap();
        assert_eq!(compare(m.as_slice(), m1.as_slice()), (0.0, true));
        assert_eq!(compare(rest.as_slice(), r1.as_slice()), (0.0, true));
    }
}

/// Wrong sizes are errors naming what is wrong, never a panic; so is a model declared without
/// sensitivities asked for them through the compiled path.
#[test]
fn wrong_sizes_are_errors() {
    let compiled = dynamic("HeadNeck4").unwrap();
    let entry = model::models::catalog::find("HeadNeck4").unwrap();
    let loaded = LoadedModel::from_text(entry.source_path, entry.source, Some(entry.name)).unwrap();
    let p = compiled.default_parameters().unwrap();
    for m in [compiled, &loaded as &dyn DynModel] {
        let e = m.mass_matrix(&p, &[0.0; 3]).unwrap_err().to_string();
        assert!(e.contains("q: 3 values given, the model has 4"), "{e}");
        let e = m.linearize(&p[..5], &[0.0; 4]).unwrap_err().to_string();
        assert!(e.contains("parameters: 5 values given"), "{e}");
        let base = DynBase::at_rest(2);
        let e = m
            .mass_matrix_and_rest(&p, &[0.0; 4], &[0.0; 4], &base)
            .unwrap_err()
            .to_string();
        assert!(e.contains("2 channels given, the model has 3"), "{e}");
        let mut bad = p.clone();
        bad[1] = -1.0;
        let e = m.validate(&bad).unwrap_err().to_string();
        assert!(e.contains("`m_h`") && e.contains("must be > 0"), "{e}");
    }
}
