//! The run-time tapes of every catalog model, loaded from its source file
//! (`derivation::lagrangian::file`), against the functions the macro compiled from the same
//! file: `mass_matrix`, `mass_matrix_and_rest` (and its lanes), `energy`, `linearize`,
//! `outputs`, `linearize_outputs`, and `linearize_with_sensitivities` /
//! `linearize_outputs_with_sensitivities` where the model generates them, at 100 random
//! parameter sets and states. Every entry is bit-identical: the tape runs the emission plan of
//! the generated code, operation for operation.

use derivation::equality::SplitMix;
use derivation::lagrangian::file;
use derivation::lagrangian::runtime::{self, InputLayout, Tapes};
use model::runtime::LinearSensitivity;
use model::{Base, Linearization, Model, OutputLinearization, ParameterSet};
use nalgebra::SVector;

/// One random point in both forms: the flat tape input and the compiled functions' arguments.
struct Point<M: Model<N, C, K>, const N: usize, const C: usize, const K: usize> {
    inputs: Vec<f64>,
    p: M::Parameters,
    q: SVector<f64, N>,
    qd: SVector<f64, N>,
    qdd: SVector<f64, N>,
    q0: SVector<f64, N>,
    base: Base<C>,
}

fn point<M, const N: usize, const C: usize, const K: usize>(
    layout: &InputLayout,
    rng: &mut SplitMix,
) -> Point<M, N, C, K>
where
    M: Model<N, C, K>,
    M::Parameters: Default,
{
    let mut inputs = vec![0.0; layout.len];
    let mut p = M::Parameters::default();
    for (i, name) in <M::Parameters as ParameterSet>::NAMES.iter().enumerate() {
        let v = rng.uniform(0.5, 1.5);
        p.set(name, v)
            .expect("a positive value satisfies every bound");
        inputs[layout.parameters.start + i] = v;
    }
    let mut vector = |range: &std::ops::Range<usize>, inputs: &mut Vec<f64>| {
        let v = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        inputs[range.clone()].copy_from_slice(v.as_slice());
        v
    };
    let q = vector(&layout.q, &mut inputs);
    let qd = vector(&layout.qd, &mut inputs);
    let qdd = vector(&layout.qdd, &mut inputs);
    let q0 = vector(&layout.q0, &mut inputs);
    let mut base = Base::<C>::at_rest();
    for c in 0..C {
        base.position[c] = rng.uniform(-1.0, 1.0);
        base.velocity[c] = rng.uniform(-1.0, 1.0);
        base.acceleration[c] = rng.uniform(-1.0, 1.0);
        inputs[layout.base_position.start + c] = base.position[c];
        inputs[layout.base_velocity.start + c] = base.velocity[c];
        inputs[layout.base_acceleration.start + c] = base.acceleration[c];
    }
    base.time = rng.uniform(0.0, 1.0);
    inputs[layout.time] = base.time;
    Point {
        inputs,
        p,
        q,
        qd,
        qdd,
        q0,
        base,
    }
}

/// Entries that differ in any bit, and the largest relative difference among them.
#[derive(Default)]
struct Differences {
    count: usize,
    compared: usize,
    largest: f64,
    first: Option<String>,
}

impl Differences {
    fn compare(&mut self, what: &str, tape: &[f64], compiled: &[f64]) {
        assert_eq!(tape.len(), compiled.len(), "{what}: lengths");
        for (k, (&a, &b)) in tape.iter().zip(compiled).enumerate() {
            self.compared += 1;
            if a.to_bits() != b.to_bits() {
                self.count += 1;
                let r = (a - b).abs() / a.abs().max(b.abs());
                self.largest = self.largest.max(r);
                self.first
                    .get_or_insert_with(|| format!("{what}[{k}]: tape {a:e}, compiled {b:e}"));
            }
        }
    }
}

fn run(tape: &derivation::codegen::bytecode::Tape, inputs: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; tape.output_len()];
    tape.run(inputs, &mut out, &mut Vec::new()).expect("runs");
    out
}

fn linearization<const N: usize, const C: usize>(lin: &Linearization<N, C>) -> Vec<f64> {
    let mut v = Vec::new();
    for m in [&lin.m0, &lin.c0, &lin.k0] {
        for i in 0..N {
            for j in 0..N {
                v.push(m[(i, j)]);
            }
        }
    }
    for i in 0..N {
        for j in 0..C {
            v.push(lin.b0[(i, j)]);
        }
    }
    v.extend(lin.r0.iter());
    v
}

fn output_linearization<const N: usize, const C: usize, const K: usize>(
    o: &OutputLinearization<N, C, K>,
) -> Vec<f64> {
    let mut v = Vec::new();
    for idx in 0..K {
        v.push(o.value0[idx]);
        for j in 0..N {
            v.extend([
                o.p_q[(idx, j)],
                o.a_qdd[(idx, j)],
                o.a_qd[(idx, j)],
                o.a_q[(idx, j)],
            ]);
        }
        for j in 0..C {
            v.extend([o.p_base[(idx, j)], o.a_base[(idx, j)]]);
        }
    }
    v
}

/// The model's tapes from its source file.
fn tapes_of(name: &str, file_name: &str) -> Tapes {
    let path = format!("model/src/models/{file_name}");
    let text = std::fs::read_to_string(format!("{}/../{path}", env!("CARGO_MANIFEST_DIR")))
        .expect("the model's file");
    let mut built = file::load(&path, &text, Some(name)).unwrap_or_else(|d| panic!("{d}"));
    runtime::tapes(&mut built).expect("tapes")
}

const POINTS: usize = 100;

/// The generated functions every model has.
fn agree<M, const N: usize, const C: usize, const K: usize>(file_name: &str) -> Differences
where
    M: Model<N, C, K>,
    M::Parameters: Default,
{
    let t = tapes_of(M::NAME, file_name);
    let mut d = Differences::default();
    let mut rng = SplitMix(3);
    let mut lanes: Vec<Point<M, N, C, K>> = Vec::new();
    for _ in 0..POINTS {
        let x = point::<M, N, C, K>(&t.layout, &mut rng);
        let upper = |m: &nalgebra::SMatrix<f64, N, N>| {
            (0..N)
                .flat_map(|i| (i..N).map(move |j| (i, j)))
                .map(|(i, j)| m[(i, j)])
                .collect::<Vec<f64>>()
        };
        let m = M::mass_matrix(&x.p, &x.q);
        d.compare("mass", &run(&t.mass, &x.inputs), &upper(&m));
        let (m, rest) = M::mass_matrix_and_rest(&x.p, &x.q, &x.qd, &x.base);
        let mut expected = upper(&m);
        expected.extend(rest.iter());
        d.compare(
            "mass_and_rest",
            &run(&t.mass_and_rest, &x.inputs),
            &expected,
        );
        let e = M::energy(&x.p, &x.q, &x.qd, &x.base);
        d.compare(
            "energy",
            &run(&t.energy, &x.inputs),
            &[e.kinetic, e.potential, e.dissipation],
        );
        let lin = M::linearize(&x.p, &x.q0);
        d.compare("linear", &run(&t.linear, &x.inputs), &linearization(&lin));
        let o = M::outputs(&x.p, &x.q, &x.qd, &x.qdd, &x.base);
        let values: Vec<f64> = (0..K)
            .flat_map(|k| [o.value[k], o.rate[k], o.acceleration[k]])
            .collect();
        d.compare("outputs", &run(&t.outputs, &x.inputs), &values);
        let ol = M::linearize_outputs(&x.p, &x.q0);
        d.compare(
            "output_linear",
            &run(&t.output_linear, &x.inputs),
            &output_linearization(&ol),
        );
        lanes.push(x);
    }
    // M + rest at four states per call, tape lanes against the compiled lanes, with the
    // parameters of the first state of each group (the compiled lanes share one set)
    for group in lanes.chunks_exact(4) {
        let p = &group[0].p;
        let mut inputs: Vec<[f64; 4]> = (0..t.layout.len)
            .map(|i| std::array::from_fn(|l| group[l].inputs[i]))
            .collect();
        for row in &mut inputs[t.layout.parameters.clone()] {
            *row = [row[0]; 4];
        }
        let q: [SVector<f64, N>; 4] = std::array::from_fn(|l| group[l].q);
        let qd: [SVector<f64, N>; 4] = std::array::from_fn(|l| group[l].qd);
        let base: [Base<C>; 4] = std::array::from_fn(|l| group[l].base);
        let mut out = [(
            nalgebra::SMatrix::<f64, N, N>::zeros(),
            SVector::<f64, N>::zeros(),
        ); 4];
        M::mass_matrix_and_rest_lanes(p, &q, &qd, &base, &mut out);
        let mut tape_out = vec![[0.0; 4]; t.mass_and_rest.output_len()];
        t.mass_and_rest
            .run_lanes(&inputs, &mut tape_out, &mut Vec::new())
            .expect("runs");
        for (l, (m, rest)) in out.iter().enumerate() {
            let mut expected: Vec<f64> = (0..N)
                .flat_map(|i| (i..N).map(move |j| (i, j)))
                .map(|(i, j)| m[(i, j)])
                .collect();
            expected.extend(rest.iter());
            let got: Vec<f64> = tape_out.iter().map(|v| v[l]).collect();
            d.compare("mass_and_rest_lanes", &got, &expected);
        }
    }
    d
}

/// The sensitivity functions of a model that generates them.
fn agree_sensitivities<M, const N: usize, const C: usize, const K: usize, const P: usize>(
    file_name: &str,
) -> Differences
where
    M: LinearSensitivity<N, C, K, P>,
    M::Parameters: Default,
{
    let t = tapes_of(M::NAME, file_name);
    let s = t
        .sensitivity
        .as_ref()
        .expect("the model generates sensitivities");
    let os = t
        .output_sensitivity
        .as_ref()
        .expect("and output sensitivities");
    let mut d = Differences::default();
    let mut rng = SplitMix(5);
    for _ in 0..POINTS {
        let x = point::<M, N, C, K>(&t.layout, &mut rng);
        let (lin, dlin) = M::linearize_with_sensitivities(&x.p, &x.q0);
        // the tape's values placed where the generated function puts them, zero elsewhere
        let got = run(&s.tape, &x.inputs);
        let entries = linearization(&lin).len();
        let mut placed = vec![Linearization::<N, C>::zeros(); P];
        for (slot, &v) in s.slots.iter().zip(&got[entries..]) {
            let l = &mut placed[slot.parameter];
            match slot.part {
                derivation::lagrangian::derive::Part::Mass => l.m0[(slot.row, slot.col)] = v,
                derivation::lagrangian::derive::Part::Damping => l.c0[(slot.row, slot.col)] = v,
                derivation::lagrangian::derive::Part::Stiffness => l.k0[(slot.row, slot.col)] = v,
                derivation::lagrangian::derive::Part::Input => l.b0[(slot.row, slot.col)] = v,
                derivation::lagrangian::derive::Part::Residual => l.r0[slot.row] = v,
            }
        }
        d.compare("sensitivity", &got[..entries], &linearization(&lin));
        for k in 0..P {
            d.compare(
                "sensitivity d",
                &linearization(&placed[k]),
                &linearization(&dlin[k]),
            );
        }
        let (ol, dol) = M::linearize_outputs_with_sensitivities(&x.p, &x.q0);
        let got = run(&os.tape, &x.inputs);
        let entries = output_linearization(&ol).len();
        d.compare(
            "output_sensitivity",
            &got[..entries],
            &output_linearization(&ol),
        );
        let mut placed = vec![vec![0.0; entries]; P];
        for (&(k, index), &v) in os.slots.iter().zip(&got[entries..]) {
            placed[k][index] = v;
        }
        for k in 0..P {
            d.compare(
                "output_sensitivity d",
                &placed[k],
                &output_linearization(&dol[k]),
            );
        }
    }
    d
}

#[test]
fn every_catalog_tape_is_bit_identical_to_the_compiled_functions() {
    let mut report = Vec::new();
    macro_rules! each {
        ($($ty:ident = $file:literal),* $(,)?) => {
            $(report.push((stringify!($ty), agree::<model::models::$ty, _, _, _>($file)));)*
        };
    }
    model::for_each_model!(each);
    use model::models::{HeadNeck4, HeadNeck4Exact, HeadNeck6, ThetaH1};
    report.push((
        "HeadNeck4 sensitivities",
        agree_sensitivities::<HeadNeck4, _, _, _, _>("head_neck4.rs"),
    ));
    report.push((
        "HeadNeck6 sensitivities",
        agree_sensitivities::<HeadNeck6, _, _, _, _>("head_neck6.rs"),
    ));
    report.push((
        "HeadNeck4Exact sensitivities",
        agree_sensitivities::<HeadNeck4Exact, _, _, _, _>("head_neck6.rs"),
    ));
    report.push((
        "ThetaH1 sensitivities",
        agree_sensitivities::<ThetaH1, _, _, _, _>("theta_h1.rs"),
    ));
    let differing: Vec<String> = report
        .iter()
        .filter(|(_, d)| d.count > 0)
        .map(|(name, d)| {
            format!(
                "{name}: {} of {} entries differ, largest relative difference {:.3e}; first: {}",
                d.count,
                d.compared,
                d.largest,
                d.first.as_deref().unwrap_or("")
            )
        })
        .collect();
    let compared: usize = report.iter().map(|(_, d)| d.compared).sum();
    assert!(compared > 100_000, "{compared} entries");
    assert!(differing.is_empty(), "{}", differing.join("\n"));
}
