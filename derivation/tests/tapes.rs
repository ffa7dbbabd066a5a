//! The run-time tapes (`codegen::bytecode`) against the symbolic programs they are compiled
//! from: every program of every catalog model and of the 21-DOF pendulum on a cart, at 100
//! random inputs, agrees with `Program::eval` within 1e-13 relative (an entry that is the
//! cancellation of much larger terms, within 1e-15 of the program's largest output), and the
//! batched run is bit-identical to the single one lane by lane.

use derivation::codegen::bytecode::{Options, Tape, TapeError};
use derivation::codegen::schedule::Order;
use derivation::codegen::Program;
use derivation::equality::SplitMix;
use derivation::lagrangian::derive::Built;
use derivation::lagrangian::runtime::{self, InputLayout};
use derivation::lagrangian::source;
use derivation::Env;

const HEAD_NECK4: &str = include_str!("../../model/src/models/head_neck4.rs");
const HEAD_NECK6: &str = include_str!("../../model/src/models/head_neck6.rs");
const THETA_H1: &str = include_str!("../../model/src/models/theta_h1.rs");
const CHAINS: &str = include_str!("../../model/src/models/chains.rs");

/// A random input slice: parameters in [0.5, 1.5) (positive, as their bounds ask), angles
/// and the rest in [-1, 1).
fn random_inputs(layout: &InputLayout, rng: &mut SplitMix) -> Vec<f64> {
    (0..layout.len)
        .map(|i| {
            if layout.parameters.contains(&i) {
                rng.uniform(0.5, 1.5)
            } else {
                rng.uniform(-1.0, 1.0)
            }
        })
        .collect()
}

fn env(built: &Built, layout: &InputLayout, inputs: &[f64]) -> Env {
    let mut env = Env::new();
    for &(s, input) in &built.inputs {
        env.insert(s, inputs[layout.index(input).expect("a declared input")]);
    }
    env
}

/// Every program of a model with its name.
fn programs(built: &Built) -> Vec<(&'static str, Program)> {
    let p = &built.programs;
    let mut v = vec![
        ("mass", p.mass.program.clone()),
        ("mass_and_rest", p.mass_and_rest.program.clone()),
        ("energy", p.energy.program.clone()),
        ("linear", p.linear.program.clone()),
        ("outputs", p.outputs.program.clone()),
        ("output_linear", p.output_linear.program.clone()),
    ];
    if let Some(s) = &p.sensitivity {
        v.push(("sensitivity", s.compiled.program.clone()));
    }
    if let Some(s) = &p.output_sensitivity {
        v.push(("output_sensitivity", s.compiled.program.clone()));
    }
    v
}

/// A model of the catalog (read from its source file), with the sensitivity programs of every
/// one (as the run-time path offers them), or the 21-DOF pendulum on a cart with its declared
/// programs.
fn model(name: &str) -> Built {
    let src = match name {
        "HeadNeck4" => HEAD_NECK4.to_string(),
        "HeadNeck6" | "HeadNeck4Exact" => HEAD_NECK6.to_string(),
        "ThetaH1" => THETA_H1.to_string(),
        "PendulumOnCart20" => derivation::systems::pendulum_on_cart_source(20),
        _ => CHAINS.to_string(),
    };
    let mut built = source::build(&src, name).unwrap_or_else(|e| panic!("{name}: {e}"));
    if name != "PendulumOnCart20" {
        runtime::sensitivity_programs(&mut built);
    }
    built
}

/// `|a - b|` relative to the larger magnitude (0 when both are 0).
fn relative(a: f64, b: f64) -> f64 {
    let scale = a.abs().max(b.abs());
    if scale == 0.0 {
        0.0
    } else {
        (a - b).abs() / scale
    }
}

fn compile(built: &mut Built, program: &Program, layout: &InputLayout) -> Tape {
    compile_with(built, program, layout, Options::default())
}

fn compile_with(
    built: &mut Built,
    program: &Program,
    layout: &InputLayout,
    options: Options,
) -> Tape {
    let index: std::collections::HashMap<_, _> = built
        .inputs
        .iter()
        .map(|&(s, input)| (s, layout.index(input).expect("a declared input")))
        .collect();
    Tape::compile_with(
        program,
        &mut built.pool,
        &|s| index.get(&s).copied(),
        options,
    )
    .expect("compiles")
}

fn agreement(name: &str) {
    let mut worst = (0.0f64, String::new());
    let (mut compared, mut cancelled) = (0usize, 0usize);
    let mut built = model(name);
    {
        let layout = InputLayout::of(&built);
        let mut rng = SplitMix(7);
        let points: Vec<Vec<f64>> = (0..100).map(|_| random_inputs(&layout, &mut rng)).collect();
        for (program_name, program) in programs(&built) {
            let tape = compile(&mut built, &program, &layout);
            assert_eq!(tape.output_len(), program.outputs.len());
            assert!(tape.input_len() <= layout.len);
            let mut scratch = Vec::new();
            let mut singles = Vec::new();
            for x in &points {
                let expected = program
                    .eval(&built.pool, &env(&built, &layout, x))
                    .expect("every input bound");
                let mut out = vec![0.0; tape.output_len()];
                tape.run(x, &mut out, &mut scratch).expect("runs");
                for (k, (&a, &b)) in out.iter().zip(&expected).enumerate() {
                    let r = relative(a, b);
                    if r > worst.0 {
                        worst = (r, format!("{name} {program_name} output {k}: {a} vs {b}"));
                    }
                    // An entry that is the cancellation of much larger terms carries their
                    // rounding: it is compared relative to the program's largest output
                    // (normwise), and counted.
                    let scale = expected.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                    if r > 1e-13 {
                        cancelled += 1;
                        assert!(
                            (a - b).abs() <= 1e-15 * scale,
                            "{name} {program_name} output {k} ({}): tape {a}, program {b}",
                            program.outputs[k].0
                        );
                    }
                    compared += 1;
                }
                singles.push(out);
            }
            // four lanes at a time, bit for bit
            for (chunk, want) in points.chunks(4).zip(singles.chunks(4)) {
                let inputs: Vec<[f64; 4]> = (0..layout.len)
                    .map(|i| std::array::from_fn(|l| chunk[l][i]))
                    .collect();
                let mut out = vec![[0.0; 4]; tape.output_len()];
                let mut scratch = Vec::new();
                tape.run_lanes(&inputs, &mut out, &mut scratch)
                    .expect("runs");
                for (k, lanes) in out.iter().enumerate() {
                    for l in 0..4 {
                        assert_eq!(
                            lanes[l].to_bits(),
                            want[l][k].to_bits(),
                            "{name} {program_name} output {k} lane {l}"
                        );
                    }
                }
            }
        }
    }
    eprintln!(
        "{name}: {compared} entries compared; largest relative difference {:.3e} ({}); {cancelled} \
         beyond 1e-13 relative by cancellation, within 1e-15 of their program's largest output",
        worst.0, worst.1
    );
}

macro_rules! agreement {
    ($($test:ident = $name:literal),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                agreement($name);
            }
        )*
    };
}

agreement! {
    head_neck4_tapes_agree = "HeadNeck4",
    head_neck6_tapes_agree = "HeadNeck6",
    head_neck4_exact_tapes_agree = "HeadNeck4Exact",
    theta_h1_tapes_agree = "ThetaH1",
    chain1_tapes_agree = "Chain1",
    chain2_tapes_agree = "Chain2",
    chain3_tapes_agree = "Chain3",
    chain4_tapes_agree = "Chain4",
    pendulum_on_cart20_tapes_agree = "PendulumOnCart20",
}

/// Every choice of superinstructions and of the schedule's order computes the same bits.
#[test]
fn superinstructions_and_orders_change_no_bit() {
    let mut built = source::build(HEAD_NECK6, "HeadNeck6").expect("builds");
    let layout = InputLayout::of(&built);
    let mut rng = SplitMix(11);
    let points: Vec<Vec<f64>> = (0..20).map(|_| random_inputs(&layout, &mut rng)).collect();
    for (_, program) in programs(&built) {
        let reference = compile_with(
            &mut built,
            &program,
            &layout,
            Options {
                fuse_sums: false,
                fuse_products: false,
                order: Order::Program,
                accumulator: false,
            },
        );
        for (fuse_sums, fuse_products, order, accumulator) in [
            (true, true, Order::Interleaved, true),
            (true, false, Order::Program, true),
            (false, true, Order::Interleaved, false),
            (true, true, Order::Program, false),
        ] {
            let options = Options {
                fuse_sums,
                fuse_products,
                order,
                accumulator,
            };
            let tape = compile_with(&mut built, &program, &layout, options);
            assert!(tape.instructions() <= reference.instructions());
            let (mut a, mut b) = (vec![0.0; tape.output_len()], vec![0.0; tape.output_len()]);
            let mut scratch = Vec::new();
            for x in &points {
                reference.run(x, &mut a, &mut scratch).expect("runs");
                tape.run(x, &mut b, &mut scratch).expect("runs");
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&a), bits(&b), "{options:?}");
            }
        }
    }
}

#[test]
fn wrong_lengths_are_errors_and_an_unmapped_input_fails_to_compile() {
    let mut built = source::build(THETA_H1, "ThetaH1").expect("builds");
    let t = runtime::tapes(&mut built).expect("tapes");
    let tape = &t.mass_and_rest;
    let mut scratch = Vec::new();
    let short = vec![0.0; tape.input_len() - 1];
    let mut out = vec![0.0; tape.output_len()];
    assert_eq!(
        tape.run(&short, &mut out, &mut scratch),
        Err(TapeError::InputLength {
            needed: tape.input_len(),
            given: tape.input_len() - 1
        })
    );
    let inputs = vec![0.5; t.layout.len];
    let mut long = vec![0.0; tape.output_len() + 1];
    assert!(matches!(
        tape.run(&inputs, &mut long, &mut scratch),
        Err(TapeError::OutputLength { .. })
    ));
    let mut lanes = vec![[0.0; 2]; tape.output_len()];
    assert!(matches!(
        tape.run_lanes(&[[0.0; 2]; 1], &mut lanes, &mut Vec::new()),
        Err(TapeError::InputLength { .. })
    ));
    // longer inputs are the whole layout: fine
    tape.run(&inputs, &mut out, &mut scratch).expect("runs");
    let program = built.programs.mass_and_rest.program.clone();
    let e = Tape::compile(&program, &mut built.pool, &|_| None).unwrap_err();
    assert!(matches!(e, TapeError::UnmappedInput { .. }), "{e}");
    assert!(e.to_string().contains("no place in the inputs"), "{e}");
}

/// The sensitivity programs derived on demand are the ones `generate { sensitivities }`
/// derives, and a model declared without it gets them too.
#[test]
fn sensitivities_on_demand_are_the_declared_ones() {
    let mut declared = source::build(HEAD_NECK4, "HeadNeck4").expect("builds");
    assert!(declared.programs.sensitivity.is_some());
    let without = HEAD_NECK4.replace("generate { sensitivities }", "");
    let mut derived = source::build(&without, "HeadNeck4").expect("builds");
    assert!(derived.programs.sensitivity.is_none());
    runtime::sensitivity_programs(&mut derived);
    assert_eq!(
        runtime::listing(&mut declared),
        runtime::listing(&mut derived)
    );
    let t = runtime::tapes(&mut derived).expect("tapes");
    let s = t.sensitivity.expect("derived");
    assert_eq!(
        s.slots,
        declared
            .programs
            .sensitivity
            .as_ref()
            .expect("declared")
            .slots
    );
    assert!(t.output_sensitivity.is_some());
}

#[test]
fn a_tape_is_shared_across_threads() {
    fn check<T: Clone + std::fmt::Debug + Send + Sync>() {}
    check::<Tape>();
    check::<runtime::Tapes>();
}

#[test]
fn the_layout_is_the_documented_one() {
    let l = InputLayout::new(3, 2, 1);
    assert_eq!(
        (l.parameters, l.q, l.qd, l.qdd, l.q0),
        (0..3, 3..5, 5..7, 7..9, 9..11)
    );
    assert_eq!(
        (l.base_position, l.base_velocity, l.base_acceleration),
        (11..12, 12..13, 13..14)
    );
    assert_eq!((l.time, l.len), (14, 15));
}
