//! From a program's schedule to a tape: the operations [`walk`] issues recorded as
//! single-assignment instructions over virtual registers, fused into superinstructions
//! where a product feeds exactly one sum or product, then mapped onto a register file
//! (inputs, constants and outputs at fixed places, the rest reused once dead).

use std::collections::HashMap;

use super::ins::{Ins, Kind};
use super::{Tape, TapeError};
use crate::codegen::schedule::{walk, Call, Emitter, Name, Order, Schedule, Step};
use crate::codegen::Program;
use crate::expr::{Pool, SymbolId};

/// Choices of [`compile`] (all on by default; the tests check that no choice changes a bit,
/// the benchmarks what each saves).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    /// Products read once by a product or a negation fused into it: `(a * b) * c`,
    /// `((a * b) * c) * d`, `-(a * b)`.
    pub fuse_products: bool,
    /// Products read once by a sum fused into it: `a * b ± c`, `c - a * b`, `a * b ± c * d`,
    /// `(a * b) * c ± d`, `d - (a * b) * c`.
    pub fuse_sums: bool,
    /// The order of the schedule.
    pub order: Order,
    /// Operands that are the previous instruction's result read from the interpreter's
    /// accumulator (`lower`).
    pub accumulator: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            fuse_products: true,
            fuse_sums: true,
            order: Order::Interleaved,
            accumulator: true,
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

/// The back end of [`walk`] that records instructions.
struct Builder<'a> {
    input_index: &'a dyn Fn(SymbolId) -> Option<usize>,
    homes: Vec<Home>,
    inputs: HashMap<usize, V>,
    constants: Vec<f64>,
    constant_of: HashMap<u64, V>,
    code: Vec<Ins>,
    names: HashMap<Name, V>,
    /// The first mistake met (the emitter's methods cannot fail).
    error: Option<TapeError>,
}

impl Builder<'_> {
    fn value(&mut self) -> V {
        self.homes.push(Home::Value);
        (self.homes.len() - 1) as V
    }

    fn push(&mut self, kind: Kind, sources: &[V]) -> V {
        let d = self.value();
        self.code.push(Ins::new(kind, d, sources));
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
        self.push(Kind::Add, &[a, b])
    }
    fn sub(&mut self, a: V, b: V) -> V {
        self.push(Kind::Sub, &[a, b])
    }
    fn mul(&mut self, a: V, b: V) -> V {
        self.push(Kind::Mul, &[a, b])
    }
    fn div(&mut self, a: V, b: V) -> V {
        self.push(Kind::Div, &[a, b])
    }
    fn neg(&mut self, a: V) -> V {
        self.push(Kind::Neg, &[a])
    }
    fn group(&mut self, a: V) -> V {
        a
    }
    fn call(&mut self, f: Call, a: V) -> V {
        self.push(Kind::Call(f), &[a])
    }
    fn powf(&mut self, a: V, e: f64) -> V {
        let e = self.constant(literal(e));
        self.push(Kind::Powf, &[a, e])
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
                let mut ins = Ins::new(Kind::SinCos, s, &[a]);
                ins.d2 = c;
                b.code.push(ins);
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
            None => b.fail(TapeError::Internal(
                "an output of the program has no statement in its schedule",
            )),
        })
        .collect()
}

/// Fuses products read by exactly one instruction into it: a product or a negation
/// (`fuse_products`), a sum (`fuse_sums`). The fused instruction performs the same roundings
/// in the same order as the pair did (`a * b` rounded, then the sum rounded: no fused
/// multiply-add); only the commutativity of IEEE addition and multiplication is used
/// (`x + a * b` is `a * b + x`, `x * (a * b)` is `(a * b) * x`, bit for bit).
fn fuse(code: &mut [Ins], values: usize, outputs: &[V], options: Options) {
    let mut uses = vec![0usize; values];
    for ins in code.iter() {
        for &v in ins.sources() {
            uses[v as usize] += 1;
        }
    }
    for &v in outputs {
        uses[v as usize] += 1;
    }
    let mut def: Vec<Option<usize>> = vec![None; values];
    for (i, ins) in code.iter().enumerate() {
        for d in ins.dests() {
            def[d as usize] = Some(i);
        }
    }
    // the product of `kind` defining `v`, if only one instruction reads `v`
    let producer = |code: &[Ins], v: V, kind: Kind| -> Option<(usize, [V; 4])> {
        if uses[v as usize] != 1 {
            return None;
        }
        let j = def[v as usize]?;
        (code[j].kind == kind).then_some((j, code[j].s))
    };
    for i in 0..code.len() {
        let Ins { kind, d, s, .. } = code[i];
        let [x, y, ..] = s;
        let p2 = |v| producer(code, v, Kind::Mul);
        let p3 = |v| producer(code, v, Kind::Mul3);
        // (consumed instructions, new instruction)
        let fused: Option<(Vec<usize>, Kind, Vec<V>)> = match kind {
            Kind::Mul if options.fuse_products => {
                if let Some((j, [a, b, c, _])) = p3(x) {
                    Some((vec![j], Kind::Mul4, vec![a, b, c, y]))
                } else if let Some((j, [a, b, c, _])) = p3(y) {
                    Some((vec![j], Kind::Mul4, vec![a, b, c, x]))
                } else if let Some((j, [a, b, ..])) = p2(x) {
                    Some((vec![j], Kind::Mul3, vec![a, b, y]))
                } else {
                    p2(y).map(|(j, [a, b, ..])| (vec![j], Kind::Mul3, vec![a, b, x]))
                }
            }
            Kind::Neg if options.fuse_products => {
                p2(x).map(|(j, [a, b, ..])| (vec![j], Kind::NegMul, vec![a, b]))
            }
            Kind::Add if options.fuse_sums => match (p2(x), p2(y)) {
                (Some((j, [a, b, ..])), Some((k, [c, e, ..]))) => {
                    Some((vec![j, k], Kind::Dot, vec![a, b, c, e]))
                }
                _ => {
                    if let Some((j, [a, b, c, _])) = p3(x) {
                        Some((vec![j], Kind::Mul3Add, vec![a, b, c, y]))
                    } else if let Some((j, [a, b, c, _])) = p3(y) {
                        Some((vec![j], Kind::Mul3Add, vec![a, b, c, x]))
                    } else if let Some((j, [a, b, ..])) = p2(y) {
                        Some((vec![j], Kind::MulAdd, vec![a, b, x]))
                    } else {
                        p2(x).map(|(j, [a, b, ..])| (vec![j], Kind::MulAdd, vec![a, b, y]))
                    }
                }
            },
            Kind::Sub if options.fuse_sums => match (p2(x), p2(y)) {
                (Some((j, [a, b, ..])), Some((k, [c, e, ..]))) => {
                    Some((vec![j, k], Kind::DotSub, vec![a, b, c, e]))
                }
                _ => {
                    if let Some((j, [a, b, c, _])) = p3(y) {
                        Some((vec![j], Kind::SubMul3, vec![a, b, c, x]))
                    } else if let Some((j, [a, b, ..])) = p2(y) {
                        Some((vec![j], Kind::SubMul, vec![a, b, x]))
                    } else if let Some((j, [a, b, c, _])) = p3(x) {
                        Some((vec![j], Kind::Mul3Sub, vec![a, b, c, y]))
                    } else {
                        p2(x).map(|(j, [a, b, ..])| (vec![j], Kind::MulSub, vec![a, b, y]))
                    }
                }
            },
            _ => None,
        };
        if let Some((consumed, kind, sources)) = fused {
            for j in consumed {
                code[j].kind = Kind::Dead;
            }
            code[i] = Ins::new(kind, d, &sources);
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
    fuse(&mut code, homes.len(), &outputs, options);
    let mut code: Vec<Ins> = code.into_iter().filter(|i| i.kind != Kind::Dead).collect();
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
        code.push(Ins::new(Kind::Copy, place.len() as V, &[v]));
        place.push(Some(output_base + k));
    }
    // Linear scan over the values: a register is free again after its last reader.
    let mut last = vec![usize::MAX; place.len()];
    for (i, ins) in code.iter().enumerate() {
        for &v in ins.sources() {
            last[v as usize] = i;
        }
    }
    let mut free: Vec<usize> = Vec::new();
    let mut registers = value_base;
    let work = |place: &[Option<usize>], v: usize| place[v].filter(|&r| r >= value_base);
    for (i, ins) in code.iter().enumerate() {
        let mut reads = ins.sources().to_vec();
        reads.sort_unstable();
        reads.dedup();
        for v in reads {
            if last[v as usize] == i {
                free.extend(work(&place, v as usize));
            }
        }
        for d in ins.dests() {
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
        for d in ins.dests() {
            if last[d as usize] == usize::MAX {
                free.extend(work(&place, d as usize));
            }
        }
    }
    if u32::try_from(registers).is_err() {
        return Err(TapeError::TooLarge { registers });
    }
    // every register read or written is placed below `registers`: what makes `run` sound
    let mut valid = true;
    let mut physical = |v: u32| match place[v as usize] {
        Some(r) if r < registers => r as u32,
        _ => {
            valid = false;
            0
        }
    };
    let code: Vec<Ins> = code
        .iter()
        .map(|ins| {
            let mut out = *ins;
            for k in 0..ins.kind.arity() {
                out.s[k] = physical(ins.s[k]);
            }
            out.d = physical(ins.d);
            out.d2 = if ins.kind == Kind::SinCos {
                physical(ins.d2)
            } else {
                out.d
            };
            out
        })
        .collect();
    if !valid {
        return Err(TapeError::Internal(
            "a register of the tape is outside its register file",
        ));
    }
    let code = super::lower::lower(&code, options.accumulator);
    Ok(Tape {
        threaded: super::run::thread(&code),
        code,
        constants,
        input_len,
        constant_base,
        output_base,
        output_len: outputs.len(),
        registers,
    })
}
