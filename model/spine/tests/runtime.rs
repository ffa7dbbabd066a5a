//! The 24-DOF spine reaches every tool as a model file (it stays out of the catalog): loaded
//! at run time from its own source, derived again and run by its tapes, it is the compiled
//! `CervicalSpine` through the same dynamic interface, bit for bit, at random states: the mass
//! matrix and the rest of the residual, the energies, the linearization, the outputs and their
//! linearization; and the program fingerprint the macro compiled in is the loaded one's.

use cervical_spine::CervicalSpine;
use derivation::equality::SplitMix;
use derivation::lagrangian::runtime::fingerprint;
use model::dynamic::{DynBase, DynModel, GeneratedWithoutSensitivities};
use model::loaded::LoadedModel;
use model::Model;

const SOURCE: &str = include_str!("../src/cervical_spine.rs");

/// The wrapper of a generated model without sensitivities, its sizes inferred.
fn wrap<M: Model<N, C, K>, const N: usize, const C: usize, const K: usize>(
) -> GeneratedWithoutSensitivities<M, N, C, K> {
    GeneratedWithoutSensitivities::new()
}

fn bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn the_loaded_spine_is_the_compiled_one() {
    let loaded = LoadedModel::from_text("model/spine/src/cervical_spine.rs", SOURCE, None)
        .unwrap_or_else(|e| panic!("{e}"));
    let compiled = wrap::<CervicalSpine, _, _, _>();
    assert_eq!(loaded.description(), compiled.description());
    assert_eq!(loaded.equations(), compiled.equations());
    assert_eq!(
        fingerprint(&loaded.listing().unwrap()),
        CervicalSpine::PROGRAMS_FINGERPRINT
    );
    let p = compiled
        .default_parameters()
        .expect("every parameter has a default");
    let (n, c) = (compiled.dof(), compiled.channel_count());
    let mut rng = SplitMix(2024);
    for _ in 0..20 {
        let mut v = |k: usize, lo: f64, hi: f64| -> Vec<f64> {
            (0..k).map(|_| rng.uniform(lo, hi)).collect()
        };
        let (q, qd, qdd) = (v(n, -0.3, 0.3), v(n, -2.0, 2.0), v(n, -5.0, 5.0));
        let base = DynBase {
            time: 0.5,
            position: v(c, -0.01, 0.01),
            velocity: v(c, -0.1, 0.1),
            acceleration: v(c, -3.0, 3.0),
        };
        let (m1, r1) = compiled.mass_matrix_and_rest(&p, &q, &qd, &base).unwrap();
        let (m2, r2) = loaded.mass_matrix_and_rest(&p, &q, &qd, &base).unwrap();
        assert!(bits(m1.as_slice(), m2.as_slice()), "M");
        assert!(bits(r1.as_slice(), r2.as_slice()), "rest");
        let (e1, e2) = (
            compiled.energy(&p, &q, &qd, &base).unwrap(),
            loaded.energy(&p, &q, &qd, &base).unwrap(),
        );
        assert!(bits(
            &[e1.kinetic, e1.potential, e1.dissipation],
            &[e2.kinetic, e2.potential, e2.dissipation]
        ));
        let (l1, l2) = (
            compiled.linearize(&p, &q).unwrap(),
            loaded.linearize(&p, &q).unwrap(),
        );
        for (x, y) in [
            (&l1.m0, &l2.m0),
            (&l1.c0, &l2.c0),
            (&l1.k0, &l2.k0),
            (&l1.b0, &l2.b0),
        ] {
            assert!(bits(x.as_slice(), y.as_slice()), "linearization");
        }
        assert!(bits(l1.r0.as_slice(), l2.r0.as_slice()), "r0");
        let (o1, o2) = (
            compiled.outputs(&p, &q, &qd, &qdd, &base).unwrap(),
            loaded.outputs(&p, &q, &qd, &qdd, &base).unwrap(),
        );
        assert!(
            bits(o1.acceleration.as_slice(), o2.acceleration.as_slice()),
            "outputs"
        );
        let (ol1, ol2) = (
            compiled.linearize_outputs(&p, &q).unwrap(),
            loaded.linearize_outputs(&p, &q).unwrap(),
        );
        assert!(
            bits(ol1.a_q.as_slice(), ol2.a_q.as_slice()),
            "output linearization"
        );
        assert!(
            bits(ol1.a_qdd.as_slice(), ol2.a_qdd.as_slice()),
            "output linearization"
        );
    }
    // the compiled spine was built without sensitivities; asked for them, it says so
    let e = compiled
        .linearize_with_sensitivities(&p, &vec![0.0; n])
        .unwrap_err()
        .to_string();
    assert!(e.contains("without its parameter sensitivities"), "{e}");
}
