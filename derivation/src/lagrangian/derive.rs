//! Derive: from a checked definition, the outputs' time derivatives, Lagrange's equations with
//! their split and linearization ([`crate::pipeline`]), and the straight-line programs of every
//! generated function, each with its operation count. Nothing here produces Rust tokens; the
//! emitter ([`super::emit`]) only turns these programs into code.

use std::collections::HashMap;

use proc_macro2::Span;

use super::check::{self, Checked, Declarations};
use crate::codegen::{self, CompileOptions, Program};
use crate::expr::{Id, Pool, SymbolId};
use crate::lagrange::{self, MechanicalSystem};
use crate::pipeline::{self, Derived};
use crate::symbol::SymbolKind;

/// A scalar output channel: one component of a named output.
#[derive(Debug, Clone)]
pub struct OutputChannel {
    /// `head_position.x` style name (`name` alone for a scalar output).
    pub name: String,
    /// The output's doc comment lines.
    pub docs: Vec<String>,
    /// Value, first and second time derivative.
    pub value: [Id; 3],
}

/// Where an input symbol of a generated function is read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// The parameter of that index (`p.<name>`).
    Parameter(usize),
    /// Coordinate `i`'s derivative of order 0, 1 or 2 (`q[i]`, `qd[i]`, `qdd[i]`).
    Coordinate(usize, u8),
    /// Coordinate `i`'s operating point (`q0[i]`).
    OperatingPoint(usize),
    /// Channel `c`'s position, velocity or acceleration (`base.position[c]`, ...).
    Channel(usize, u8),
    /// Time (`base.time`).
    Time,
}

/// A straight-line program with its operation count.
#[derive(Debug, Clone)]
pub struct Compiled {
    /// The program.
    pub program: Program,
    /// Its operation count ([`Program::op_count`]).
    pub ops: usize,
}

/// The programs of the generated functions. Output names say where each value goes
/// (`M_i_j`, `rest_i`, `m0_i_j`, ...); the emitter relies on their order only.
#[derive(Debug, Clone)]
pub struct Programs {
    /// Upper triangle of the mass matrix, row by row: `mass_matrix`.
    pub mass: Compiled,
    /// The mass matrix's upper triangle, then `rest_i`: `mass_matrix_and_rest`.
    pub mass_and_rest: Compiled,
    /// `T`, `V`, `D`: `energy`.
    pub energy: Compiled,
    /// `M0`, `C0`, `K0` (n x n each), `B0` (n x c), row-major, then `r0`: `linearize`.
    pub linear: Compiled,
    /// Per output channel its value, rate and acceleration: `outputs`.
    pub outputs: Compiled,
    /// Per output channel: `value0`, then per coordinate `p_q`, `a_qdd`, `a_qd`, `a_q`, then
    /// per channel `p_base`, `a_base`: `linearize_outputs`.
    pub output_linear: Compiled,
    /// The linearization and its non-zero derivatives in the parameters, in one program:
    /// `linearize_with_sensitivities`; only with `generate { sensitivities }`.
    pub sensitivity: Option<Sensitivity>,
    /// The output linearization and its non-zero derivatives in the parameters:
    /// `linearize_outputs_with_sensitivities`; only with `generate { sensitivities }`.
    pub output_sensitivity: Option<OutputSensitivity>,
}

/// The program of `linearize_outputs_with_sensitivities`: the outputs of
/// [`Programs::output_linear`] in the same order, then one output per slot `(parameter,
/// index of the entry in that order)`, derivatives that simplify to zero left out.
#[derive(Debug, Clone)]
pub struct OutputSensitivity {
    /// The program.
    pub compiled: Compiled,
    /// `(parameter, entry index)` of each derivative output.
    pub slots: Vec<(usize, usize)>,
}

/// One of the five parts of the linearization `M0, C0, K0, B0, r0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// `M0`.
    Mass,
    /// `C0`.
    Damping,
    /// `K0`.
    Stiffness,
    /// `B0`.
    Input,
    /// `r0` (column 0).
    Residual,
}

impl Part {
    /// The field of `::model::Linearization` that holds this part.
    pub fn field(self) -> &'static str {
        match self {
            Part::Mass => "m0",
            Part::Damping => "c0",
            Part::Stiffness => "k0",
            Part::Input => "b0",
            Part::Residual => "r0",
        }
    }
}

/// Where one output of the sensitivity program goes: `d part[row][col] / d parameter`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Slot {
    /// Parameter index (declaration order).
    pub parameter: usize,
    /// The matrix.
    pub part: Part,
    /// Row.
    pub row: usize,
    /// Column (0 for `r0`).
    pub col: usize,
}

/// The program of `linearize_with_sensitivities`: the outputs of [`Programs::linear`] in the
/// same order, then one output per [`Slot`] (parameter by parameter in declaration order, each
/// `M0, C0, K0, B0, r0` row-major). Derivatives that simplify to zero have no slot: the
/// generated function leaves them at zero. One joint CSE shares the sines, cosines and
/// products of the matrices with their derivatives.
#[derive(Debug, Clone)]
pub struct Sensitivity {
    /// The program.
    pub compiled: Compiled,
    /// Where each derivative output goes.
    pub slots: Vec<Slot>,
}

/// A checked and derived model: everything the emitter needs.
#[derive(Debug, Clone)]
pub struct Built {
    /// The pool holding every expression.
    pub pool: Pool,
    /// The declarations and their symbols, as checked.
    pub declarations: Declarations,
    /// The energies.
    pub system: MechanicalSystem,
    /// Equations, linearization and the mass/forcing program.
    pub derived: Derived,
    /// Scalar output channels.
    pub outputs: Vec<OutputChannel>,
    /// Every symbol the generated functions read, and where from.
    pub inputs: Vec<(SymbolId, Input)>,
    /// The programs of the generated functions.
    pub programs: Programs,
    /// Span of the kinetic energy (for errors found late).
    pub kinetic_span: Span,
}

/// Derives a checked model: outputs' derivatives, equations, linearization, programs.
pub fn derive(checked: Checked) -> Result<Built, syn::Error> {
    let Checked {
        mut pool,
        declarations,
        system,
        outputs,
        energy_tokens,
        kinetic_span,
    } = checked;
    let d = &declarations;
    let outputs = output_channels(&mut pool, &outputs);
    let derived = pipeline::run(&mut pool, &system, &d.channel_symbols)
        .map_err(|e| check::derivation_error(&energy_tokens, &e))?;
    check::derived_equations(&pool, &energy_tokens, &derived)?;
    let inputs = inputs(
        &mut pool,
        &d.parameter_symbols,
        &d.coordinate_symbols,
        &d.channel_symbols,
    );
    let programs = programs(
        &mut pool,
        &derived,
        &outputs,
        &d.coordinate_symbols,
        &d.channel_symbols,
        check::generates(&d.def, "sensitivities").then_some(&d.parameter_symbols[..]),
    );
    Ok(Built {
        pool,
        declarations,
        system,
        derived,
        outputs,
        inputs,
        programs,
        kinetic_span,
    })
}

/// Each output component with its first and second time derivative, simplified.
fn output_channels(pool: &mut Pool, outputs: &[check::OutputExpr]) -> Vec<OutputChannel> {
    let mut channels = Vec::new();
    for o in outputs {
        for (name, id) in &o.components {
            let v = pool.simplify(*id);
            let d1 = pool.dt(v);
            let d1 = pool.simplify(d1);
            let d2 = pool.dt(d1);
            let d2 = pool.simplify(d2);
            channels.push(OutputChannel {
                name: name.clone(),
                docs: o.docs.clone(),
                value: [v, d1, d2],
            });
        }
    }
    channels
}

/// The symbols the generated functions may read.
fn inputs(
    pool: &mut Pool,
    parameters: &[SymbolId],
    coordinates: &[SymbolId],
    channels: &[SymbolId],
) -> Vec<(SymbolId, Input)> {
    let mut map: Vec<(SymbolId, Input)> = parameters
        .iter()
        .enumerate()
        .map(|(i, &s)| (s, Input::Parameter(i)))
        .collect();
    for (i, &s) in coordinates.iter().enumerate() {
        for k in 0..=2u8 {
            let d = pool.differentiated_symbol(s, k);
            map.push((d, Input::Coordinate(i, k)));
        }
        let op = pool.symbol(s).operating_point();
        let op = pool.intern_symbol(op);
        map.push((op, Input::OperatingPoint(i)));
    }
    for (c, &s) in channels.iter().enumerate() {
        for k in 0..=2u8 {
            let d = pool.differentiated_symbol(s, k);
            map.push((d, Input::Channel(c, k)));
        }
    }
    if let Some(t) = pool.find_symbol("t", SymbolKind::Time, 0) {
        map.push((t, Input::Time));
    }
    map
}

fn compile(pool: &mut Pool, outs: &[(String, Id)]) -> Compiled {
    let program = codegen::compile(pool, outs, CompileOptions::default());
    let ops = program.op_count(pool);
    Compiled { program, ops }
}

/// The programs of every generated function.
fn programs(
    pool: &mut Pool,
    derived: &Derived,
    outputs: &[OutputChannel],
    coordinates: &[SymbolId],
    channels: &[SymbolId],
    sensitivity_parameters: Option<&[SymbolId]>,
) -> Programs {
    let eq = &derived.equations;
    let n = coordinates.len();
    let mut mass_outs = Vec::new();
    for i in 0..n {
        for j in i..n {
            mass_outs.push((format!("M_{i}_{j}"), eq.mass[i][j]));
        }
    }
    let mass = compile(pool, &mass_outs);
    let rest = lagrange::rest_of_residual(pool, eq);
    let mut rest_outs = mass_outs;
    rest_outs.extend(
        rest.iter()
            .enumerate()
            .map(|(i, &r)| (format!("rest_{i}"), r)),
    );
    let mass_and_rest = compile(pool, &rest_outs);
    let energy = compile(
        pool,
        &[
            ("T".into(), eq.kinetic),
            ("V".into(), eq.potential),
            ("D".into(), eq.dissipation),
        ],
    );
    let linear = compile(pool, &linearization_outputs(derived));
    let mut value_outs = Vec::new();
    for (idx, o) in outputs.iter().enumerate() {
        for (d, &e) in o.value.iter().enumerate() {
            value_outs.push((format!("o_{idx}_{d}"), e));
        }
    }
    let outputs_prog = compile(pool, &value_outs);
    let output_entries = output_linearization(pool, derived, outputs, coordinates, channels);
    let output_linear = compile(pool, &output_entries);
    let sensitivity = sensitivity_parameters.map(|ps| sensitivity(pool, derived, ps));
    let output_sensitivity =
        sensitivity_parameters.map(|ps| output_sensitivity(pool, &output_entries, ps));
    Programs {
        mass,
        mass_and_rest,
        energy,
        linear,
        outputs: outputs_prog,
        output_linear,
        sensitivity,
        output_sensitivity,
    }
}

/// The output linearization's entries (in [`Programs::output_linear`]'s order) and their
/// non-zero derivatives in every parameter, compiled jointly.
pub(crate) fn output_sensitivity(
    pool: &mut Pool,
    entries: &[(String, Id)],
    parameters: &[SymbolId],
) -> OutputSensitivity {
    let mut outs = entries.to_vec();
    let mut slots = Vec::new();
    let zero = pool.zero();
    for (k, &p) in parameters.iter().enumerate() {
        for (index, (name, e)) in entries.iter().enumerate() {
            let d = pool.diff(*e, p);
            let d = pool.simplify(d);
            if d != zero {
                outs.push((format!("d{k}_{name}"), d));
                slots.push((k, index));
            }
        }
    }
    OutputSensitivity {
        compiled: compile(pool, &outs),
        slots,
    }
}

/// The linearization and its derivatives in every parameter: `d/dp` of each entry of `M0`,
/// `C0`, `K0`, `B0` and `r0` (exact: the entries are closed-form in the parameters and the
/// operating point), simplified, compiled jointly with the entries themselves.
pub fn sensitivity(pool: &mut Pool, derived: &Derived, parameters: &[SymbolId]) -> Sensitivity {
    let lin = &derived.linear;
    let mut outs = linearization_outputs(derived);
    let mut slots = Vec::new();
    let residual: Vec<Vec<Id>> = lin.r0.iter().map(|&r| vec![r]).collect();
    let zero = pool.zero();
    for (k, &p) in parameters.iter().enumerate() {
        for (part, matrix) in [
            (Part::Mass, &lin.m0),
            (Part::Damping, &lin.c0),
            (Part::Stiffness, &lin.k0),
            (Part::Input, &lin.b0),
            (Part::Residual, &residual),
        ] {
            for (row, entries) in matrix.iter().enumerate() {
                for (col, &e) in entries.iter().enumerate() {
                    let d = pool.diff(e, p);
                    let d = pool.simplify(d);
                    if d == zero {
                        continue;
                    }
                    let name = format!("d{k}_{}_{row}_{col}", part.field());
                    outs.push((name, d));
                    slots.push(Slot {
                        parameter: k,
                        part,
                        row,
                        col,
                    });
                }
            }
        }
    }
    Sensitivity {
        compiled: compile(pool, &outs),
        slots,
    }
}

/// `M0`, `C0`, `K0`, `B0` row-major, then `r0`.
fn linearization_outputs(derived: &Derived) -> Vec<(String, Id)> {
    let lin = &derived.linear;
    let mut outs = Vec::new();
    for (name, matrix) in [
        ("m0", &lin.m0),
        ("c0", &lin.c0),
        ("k0", &lin.k0),
        ("b0", &lin.b0),
    ] {
        for (i, row) in matrix.iter().enumerate() {
            for (j, &e) in row.iter().enumerate() {
                outs.push((format!("{name}_{i}_{j}"), e));
            }
        }
    }
    for (i, &r) in lin.r0.iter().enumerate() {
        outs.push((format!("r0_{i}"), r));
    }
    outs
}

/// The substitution to the operating point with the base at rest: `q = q0`, every velocity,
/// acceleration and excitation zero.
fn at_operating_point(
    pool: &mut Pool,
    derived: &Derived,
    coordinates: &[SymbolId],
    channels: &[SymbolId],
) -> HashMap<SymbolId, Id> {
    let zero = pool.zero();
    let mut map = HashMap::new();
    for (i, &q) in coordinates.iter().enumerate() {
        let op = pool.sym(derived.linear.operating_point[i]);
        map.insert(q, op);
        for k in 1..=2 {
            let d = pool.differentiated_symbol(q, k);
            map.insert(d, zero);
        }
    }
    for &c in channels {
        for k in 0..=2 {
            let d = pool.differentiated_symbol(c, k);
            map.insert(d, zero);
        }
    }
    map
}

/// Jacobians of the outputs' values and accelerations at the operating point, in the order
/// [`Programs::output_linear`] documents.
pub(crate) fn output_linearization(
    pool: &mut Pool,
    derived: &Derived,
    outputs: &[OutputChannel],
    coordinates: &[SymbolId],
    channels: &[SymbolId],
) -> Vec<(String, Id)> {
    let at_op = at_operating_point(pool, derived, coordinates, channels);
    let jac = |pool: &mut Pool, e: Id, s: SymbolId| {
        let d = pool.diff(e, s);
        let d = pool.substitute(d, &at_op);
        pool.simplify(d)
    };
    let mut outs = Vec::new();
    for (idx, o) in outputs.iter().enumerate() {
        let [v, _, a] = o.value;
        let v0 = pool.substitute(v, &at_op);
        outs.push((format!("v0_{idx}"), pool.simplify(v0)));
        for (j, &q) in coordinates.iter().enumerate() {
            let qd = pool.differentiated_symbol(q, 1);
            let qdd = pool.differentiated_symbol(q, 2);
            outs.push((format!("pq_{idx}_{j}"), jac(pool, v, q)));
            outs.push((format!("aqdd_{idx}_{j}"), jac(pool, a, qdd)));
            outs.push((format!("aqd_{idx}_{j}"), jac(pool, a, qd)));
            outs.push((format!("aq_{idx}_{j}"), jac(pool, a, q)));
        }
        for (j, &ch) in channels.iter().enumerate() {
            outs.push((format!("pb_{idx}_{j}"), jac(pool, v, ch)));
            let chdd = pool.differentiated_symbol(ch, 2);
            outs.push((format!("ab_{idx}_{j}"), jac(pool, a, chdd)));
        }
    }
    outs
}
