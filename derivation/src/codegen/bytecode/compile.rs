//! From a program's schedule to a tape: the operations [`walk`] issues recorded as
//! single-assignment instructions over virtual registers, fused into superinstructions
//! where a product feeds exactly one sum or product, then mapped onto a register file
//! (inputs, constants and outputs at fixed places, the rest reused once dead).

use std::collections::HashMap;

use super::{Ins, Tape, TapeError};
use crate::codegen::schedule::{walk, Call, Emitter, Name, Order, Schedule, Step};
use crate::codegen::Program;
use crate::expr::{Pool, SymbolId};

/// Which superinstructions [`compile`] may form (all by default; the benchmarks compare).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    /// `a * b ± c` and `c ± a * b` from a product read once by a sum.
    pub multiply_add: bool,
    /// `(a * b) * c` from a product read once by a product.
    pub multiply3: bool,
    /// The order of the schedule.
    pub order: Order,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            multiply_add: true,
            multiply3: true,
            order: Order::Interleaved,
        }
    }
}

/// A virtual register: written once.
type V = u32;

/// Where a virtual register lives before allocation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Home {
    /// Input slot `i` (register `i`).
    Input(usize),
    /// Constant `k`.
    Constant(usize),
    /// Computed by an instruction.
    Value,
}

/// A single-assignment instruction: the shape of [`Ins`] over virtual registers.
#[derive(Debug, Clone, Copy)]
enum Ir {
    Add(V, V, V),
    Sub(V, V, V),
    Mul(V, V, V),
    Div(V, V, V),
    /// `d = a * b + c`.
    MulAdd(V, V, V, V),
    /// `d = c + a * b`.
    AddMul(V, V, V, V),
    /// `d = a * b - c`.
    MulSub(V, V, V, V),
    /// `d = c - a * b`.
    SubMul(V, V, V, V),
    /// `d = (a * b) * c`.
    Mul3(V, V, V, V),
    Neg(V, V),
    Copy(V, V),
    Call(Call, V, V),
    Powf(V, V, V),
    /// `(s, c) = sincos(a)`.
    SinCos(V, V, V),
    /// Removed by fusion.
    Dead,
}

impl Ir {
    /// The registers written.
    fn defs(&self) -> [Option<V>; 2] {
        match *self {
            Ir::Add(d, ..)
            | Ir::Sub(d, ..)
            | Ir::Mul(d, ..)
            | Ir::Div(d, ..)
            | Ir::MulAdd(d, ..)
            | Ir::AddMul(d, ..)
            | Ir::MulSub(d, ..)
            | Ir::SubMul(d, ..)
            | Ir::Mul3(d, ..)
            | Ir::Neg(d, _)
            | Ir::Copy(d, _)
            | Ir::Call(_, d, _)
            | Ir::Powf(d, ..) => [Some(d), None],
            Ir::SinCos(s, c, _) => [Some(s), Some(c)],
            Ir::Dead => [None, None],
        }
    }

    /// The registers read.
    fn uses(&self) -> Vec<V> {
        match *self {
            Ir::Add(_, a, b) | Ir::Sub(_, a, b) | Ir::Mul(_, a, b) | Ir::Div(_, a, b) => {
                vec![a, b]
            }
            Ir::MulAdd(_, a, b, c)
            | Ir::AddMul(_, c, a, b)
            | Ir::MulSub(_, a, b, c)
            | Ir::SubMul(_, c, a, b)
            | Ir::Mul3(_, a, b, c) => vec![a, b, c],
            Ir::Neg(_, a) | Ir::Copy(_, a) | Ir::Call(_, _, a) | Ir::SinCos(_, _, a) => vec![a],
            Ir::Powf(_, a, e) => vec![a, e],
            Ir::Dead => Vec::new(),
        }
    }

    /// The instruction with every register renamed by `f`.
    fn map(&self, f: &mut dyn FnMut(V) -> u32) -> Option<Ins> {
        Some(match *self {
            Ir::Add(d, a, b) => Ins::Add {
                a: f(a),
                b: f(b),
                d: f(d),
            },
            Ir::Sub(d, a, b) => Ins::Sub {
                a: f(a),
                b: f(b),
                d: f(d),
            },
            Ir::Mul(d, a, b) => Ins::Mul {
                a: f(a),
                b: f(b),
                d: f(d),
            },
            Ir::Div(d, a, b) => Ins::Div {
                a: f(a),
                b: f(b),
                d: f(d),
            },
            Ir::MulAdd(d, a, b, c) => Ins::MulAdd {
                a: f(a),
                b: f(b),
                c: f(c),
                d: f(d),
            },
            Ir::AddMul(d, c, a, b) => Ins::AddMul {
                c: f(c),
                a: f(a),
                b: f(b),
                d: f(d),
            },
            Ir::MulSub(d, a, b, c) => Ins::MulSub {
                a: f(a),
                b: f(b),
                c: f(c),
                d: f(d),
            },
            Ir::SubMul(d, c, a, b) => Ins::SubMul {
                c: f(c),
                a: f(a),
                b: f(b),
                d: f(d),
            },
            Ir::Mul3(d, a, b, c) => Ins::Mul3 {
                a: f(a),
                b: f(b),
                c: f(c),
                d: f(d),
            },
            Ir::Neg(d, a) => Ins::Neg { a: f(a), d: f(d) },
            Ir::Copy(d, a) => Ins::Copy { a: f(a), d: f(d) },
            Ir::Call(call, d, a) => {
                let (a, d) = (f(a), f(d));
                match call {
                    Call::Sqrt => Ins::Sqrt { d, a },
                    Call::Exp => Ins::Exp { d, a },
                    Call::Ln => Ins::Ln { d, a },
                    Call::Sin => Ins::Sin { d, a },
                    Call::Cos => Ins::Cos { d, a },
                }
            }
            Ir::Powf(d, a, e) => Ins::Powf {
                a: f(a),
                e: f(e),
                d: f(d),
            },
            Ir::SinCos(s, c, a) => Ins::SinCos {
                a: f(a),
                s: f(s),
                c: f(c),
            },
            Ir::Dead => return None,
        })
    }
}

/// The back end of [`walk`] that records instructions.
struct Builder<'a> {
    input_index: &'a dyn Fn(SymbolId) -> Option<usize>,
    homes: Vec<Home>,
    inputs: HashMap<usize, V>,
    constants: Vec<f64>,
    constant_of: HashMap<u64, V>,
    code: Vec<Ir>,
    names: HashMap<Name, V>,
    /// The first mistake met (the emitter's methods cannot fail).
    error: Option<TapeError>,
}

impl Builder<'_> {
    fn value(&mut self) -> V {
        self.homes.push(Home::Value);
        (self.homes.len() - 1) as V
    }

    fn push(&mut self, make: impl FnOnce(V) -> Ir) -> V {
        let d = self.value();
        self.code.push(make(d));
        d
    }

    fn constant(&mut self, x: f64) -> V {
        if let Some(&v) = self.constant_of.get(&x.to_bits()) {
            return v;
        }
        self.homes.push(Home::Constant(self.constants.len()));
        self.constants.push(x);
        let v = (self.homes.len() - 1) as V;
        self.constant_of.insert(x.to_bits(), v);
        v
    }

    fn fail(&mut self, e: TapeError) -> V {
        self.error.get_or_insert(e);
        // any register: the tape is discarded
        self.constant(0.0)
    }

    fn name(&mut self, pool: &Pool, n: Name) -> V {
        match self.names.get(&n) {
            Some(&v) => v,
            None => {
                let s = match n {
                    Name::Temporary(s) | Name::Companion(s, _) => s,
                };
                let symbol = pool.symbol(s).name.clone();
                self.fail(TapeError::UnboundTemporary { symbol })
            }
        }
    }

    fn bind(&mut self, n: Name, v: V) {
        self.names.insert(n, v);
    }
}

/// The literal as the Rust back end writes it: its magnitude, negated when negative (so a
/// negative zero is written, and read back, as zero).
fn literal(x: f64) -> f64 {
    if x < 0.0 {
        -x.abs()
    } else {
        x.abs()
    }
}

impl Emitter for Builder<'_> {
    type Value = V;
    fn input(&mut self, pool: &Pool, s: SymbolId) -> V {
        match (self.input_index)(s) {
            Some(i) => *self.inputs.entry(i).or_insert_with(|| {
                self.homes.push(Home::Input(i));
                (self.homes.len() - 1) as V
            }),
            None => {
                let symbol = pool.symbol(s).source();
                self.fail(TapeError::UnmappedInput { symbol })
            }
        }
    }
    fn temporary(&mut self, pool: &Pool, s: SymbolId) -> V {
        self.name(pool, Name::Temporary(s))
    }
    fn number(&mut self, x: f64) -> V {
        self.constant(literal(x))
    }
    fn one(&mut self) -> V {
        self.constant(1.0)
    }
    fn add(&mut self, a: V, b: V) -> V {
        self.push(|d| Ir::Add(d, a, b))
    }
    fn sub(&mut self, a: V, b: V) -> V {
        self.push(|d| Ir::Sub(d, a, b))
    }
    fn mul(&mut self, a: V, b: V) -> V {
        self.push(|d| Ir::Mul(d, a, b))
    }
    fn div(&mut self, a: V, b: V) -> V {
        self.push(|d| Ir::Div(d, a, b))
    }
    fn neg(&mut self, a: V) -> V {
        self.push(|d| Ir::Neg(d, a))
    }
    fn group(&mut self, a: V) -> V {
        a
    }
    fn call(&mut self, f: Call, a: V) -> V {
        self.push(|d| Ir::Call(f, d, a))
    }
    fn powf(&mut self, a: V, e: f64) -> V {
        let e = self.constant(literal(e));
        self.push(|d| Ir::Powf(d, a, e))
    }
    fn square_in(&mut self, b: V, body: &mut dyn FnMut(&mut Self, V) -> V) -> V {
        let s = self.mul(b, b);
        body(self, s)
    }
}

/// Records the schedule's steps; returns the value of every output.
fn record(pool: &mut Pool, schedule: &Schedule, b: &mut Builder, outputs: usize) -> Vec<V> {
    let mut values = vec![None; outputs];
    for step in schedule.calls.iter().chain(&schedule.body) {
        match *step {
            Step::SinCos { arg, sin, cos } => {
                let a = walk(pool, arg, b);
                let (s, c) = (b.value(), b.value());
                b.code.push(Ir::SinCos(s, c, a));
                b.bind(sin, s);
                b.bind(cos, c);
            }
            Step::Sin { arg, out } | Step::Cos { arg, out } => {
                let a = walk(pool, arg, b);
                let f = if matches!(step, Step::Sin { .. }) {
                    Call::Sin
                } else {
                    Call::Cos
                };
                let v = b.call(f, a);
                b.bind(Name::Temporary(out), v);
            }
            Step::Theorem { out, value } => {
                let (x, y) = (b.name(pool, value.first.0), b.name(pool, value.first.1));
                let (z, w) = (b.name(pool, value.second.0), b.name(pool, value.second.1));
                let p = b.mul(x, y);
                let q = b.mul(z, w);
                let mut v = if value.subtract {
                    b.sub(p, q)
                } else {
                    b.add(p, q)
                };
                if value.negate {
                    v = b.neg(v);
                }
                b.bind(Name::Temporary(out), v);
            }
            Step::Let { out, expr } => {
                let v = walk(pool, expr, b);
                b.bind(Name::Temporary(out), v);
            }
            Step::Output { index, expr } => {
                let v = walk(pool, expr, b);
                if let Some(slot) = values.get_mut(index) {
                    *slot = Some(v);
                }
            }
        }
    }
    values
        .into_iter()
        .map(|v| match v {
            Some(v) => v,
            // every output is one step of the schedule
            None => b.fail(TapeError::UnboundTemporary {
                symbol: "an output".into(),
            }),
        })
        .collect()
}

/// Fuses a product read by exactly one instruction, a sum or a product, into that
/// instruction. The fused instruction rounds exactly as the pair did (`a * b` rounded, then
/// the sum or product rounded): no fused multiply-add.
fn fuse(code: &mut [Ir], homes: &[Home], outputs: &[V], options: Options) {
    let mut uses = vec![0usize; homes.len()];
    for ins in code.iter() {
        for v in ins.uses() {
            uses[v as usize] += 1;
        }
    }
    for &v in outputs {
        uses[v as usize] += 1;
    }
    let mut def: Vec<Option<usize>> = vec![None; homes.len()];
    for (i, ins) in code.iter().enumerate() {
        for d in ins.defs().into_iter().flatten() {
            def[d as usize] = Some(i);
        }
    }
    // the product defining `v`, if only one instruction reads `v`
    let product = |code: &[Ir], v: V| -> Option<(usize, V, V)> {
        if uses[v as usize] != 1 {
            return None;
        }
        let j = def[v as usize]?;
        match code[j] {
            Ir::Mul(_, a, b) => Some((j, a, b)),
            _ => None,
        }
    };
    for i in 0..code.len() {
        let fused = match code[i] {
            Ir::Add(d, x, y) if options.multiply_add => {
                if let Some((j, a, b)) = product(code, y) {
                    Some((j, Ir::AddMul(d, x, a, b)))
                } else {
                    product(code, x).map(|(j, a, b)| (j, Ir::MulAdd(d, a, b, y)))
                }
            }
            Ir::Sub(d, x, y) if options.multiply_add => {
                if let Some((j, a, b)) = product(code, y) {
                    Some((j, Ir::SubMul(d, x, a, b)))
                } else {
                    product(code, x).map(|(j, a, b)| (j, Ir::MulSub(d, a, b, y)))
                }
            }
            Ir::Mul(d, x, y) if options.multiply3 => {
                product(code, x).map(|(j, a, b)| (j, Ir::Mul3(d, a, b, y)))
            }
            _ => None,
        };
        if let Some((j, ins)) = fused {
            code[j] = Ir::Dead;
            code[i] = ins;
        }
    }
}

/// Compiles `program` (see [`Tape::compile`]) with `options`.
pub(super) fn compile(
    program: &Program,
    pool: &mut Pool,
    input_index: &dyn Fn(SymbolId) -> Option<usize>,
    options: Options,
) -> Result<Tape, TapeError> {
    let schedule = Schedule::new(program, pool, options.order);
    let mut b = Builder {
        input_index,
        homes: Vec::new(),
        inputs: HashMap::new(),
        constants: Vec::new(),
        constant_of: HashMap::new(),
        code: Vec::new(),
        names: HashMap::new(),
        error: None,
    };
    let outputs = record(pool, &schedule, &mut b, program.outputs.len());
    if let Some(e) = b.error {
        return Err(e);
    }
    let Builder {
        homes,
        constants,
        mut code,
        ..
    } = b;
    fuse(&mut code, &homes, &outputs, options);
    let mut code: Vec<Ir> = code
        .into_iter()
        .filter(|i| !matches!(i, Ir::Dead))
        .collect();
    let input_len = homes
        .iter()
        .filter_map(|h| match h {
            Home::Input(i) => Some(i + 1),
            _ => None,
        })
        .max()
        .unwrap_or(0);
    // The register file: inputs, constants, outputs, then the values.
    let constant_base = input_len;
    let output_base = constant_base + constants.len();
    let value_base = output_base + outputs.len();
    let mut place: Vec<Option<usize>> = homes
        .iter()
        .map(|h| match *h {
            Home::Input(i) => Some(i),
            Home::Constant(k) => Some(constant_base + k),
            Home::Value => None,
        })
        .collect();
    // An output computed by an instruction is written into its output register directly; an
    // input, a constant or a value another output already holds is copied there at the end.
    let mut copies = Vec::new();
    for (k, &v) in outputs.iter().enumerate() {
        if homes[v as usize] == Home::Value && place[v as usize].is_none() {
            place[v as usize] = Some(output_base + k);
        } else {
            copies.push((k, v));
        }
    }
    for (k, v) in copies {
        // a fresh virtual register placed at the output
        code.push(Ir::Copy(place.len() as V, v));
        place.push(Some(output_base + k));
    }
    // Linear scan over the values: a register is free again after its last reader.
    let mut last = vec![usize::MAX; place.len()];
    for (i, ins) in code.iter().enumerate() {
        for v in ins.uses() {
            last[v as usize] = i;
        }
    }
    let mut free: Vec<usize> = Vec::new();
    let mut registers = value_base;
    for (i, ins) in code.iter().enumerate() {
        let mut reads = ins.uses();
        reads.sort_unstable();
        reads.dedup();
        for v in reads {
            let v = v as usize;
            if last[v] == i {
                if let Some(r) = place[v].filter(|&r| r >= value_base) {
                    free.push(r);
                }
            }
        }
        let defs = ins.defs();
        for d in defs.into_iter().flatten() {
            let d = d as usize;
            if place[d].is_none() {
                let r = free.pop().unwrap_or_else(|| {
                    registers += 1;
                    registers - 1
                });
                place[d] = Some(r);
            }
        }
        // a value nothing reads (one half of a `sincos`) is dead at once
        for d in defs.into_iter().flatten() {
            let d = d as usize;
            if last[d] == usize::MAX {
                if let Some(r) = place[d].filter(|&r| r >= value_base) {
                    free.push(r);
                }
            }
        }
    }
    if u32::try_from(registers).is_err() {
        return Err(TapeError::TooLarge { registers });
    }
    let mut unplaced = false;
    let code: Vec<Ins> = code
        .iter()
        .filter_map(|ins| {
            ins.map(&mut |v| match place[v as usize] {
                Some(r) => r as u32,
                None => {
                    unplaced = true;
                    0
                }
            })
        })
        .collect();
    // every register read or written is placed below `registers`: what makes `run` sound
    let valid = !unplaced
        && code
            .iter()
            .all(|ins| ins.registers().iter().all(|&r| (r as usize) < registers));
    if !valid {
        return Err(TapeError::Internal(
            "a register of the tape is outside its register file",
        ));
    }
    Ok(Tape {
        code,
        constants,
        input_len,
        constant_base,
        output_base,
        output_len: outputs.len(),
        registers,
    })
}
