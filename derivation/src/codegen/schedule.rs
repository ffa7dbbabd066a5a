//! What a straight-line program computes, in which order, independent of how it is written
//! out: the one emission plan of every back end (the Rust tokens of [`super::rust`], the
//! register tape of [`super::bytecode`]).
//!
//! A [`Schedule`] is an ordered list of [`Step`]s: first the leading sine/cosine calls whose
//! arguments read inputs only, then the addition-theorem values, the temporaries and the
//! outputs. [`walk`] fixes the floating-point operations of one expression and their order
//! (the association of every sum and product) over a small back-end trait, [`Emitter`]. A back
//! end that renders every step and every [`Emitter`] call faithfully computes the same doubles
//! in the same order as any other: that is what makes the run-time tape bit-identical to the
//! compiled code.
//!
//! The emission choices ([`Program::to_rust`] documents why each pays):
//! - a sine and a cosine of the same argument come from one `sincos` call ([`Step::SinCos`]);
//! - every call whose argument reads inputs only comes first, before any arithmetic
//!   ([`Schedule::calls`]);
//! - the sine and cosine of `±x ± y`, with `x` and `y` inputs whose own sine or cosine the
//!   program computes anyway, come from the addition theorems ([`Step::Theorem`]);
//! - with [`Order::Interleaved`], each output right after the last temporary it needs, and
//!   each temporary where the first output that needs it is built.

use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};

use super::{Program, Shape};
use crate::expr::{Func, Id, Node, Pool, SymbolId};
use crate::number::{Number, Rational};
use crate::symbol::SymbolKind;

/// A value a step binds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Name {
    /// A temporary of the program.
    Temporary(SymbolId),
    /// The other value of a `sincos` call of which the program names only one: the cosine
    /// (`Func::Cos`) or the sine (`Func::Sin`) of the argument of the temporary. Rust names
    /// it after that temporary (`t_..._cos`, `t_..._sin`).
    Companion(SymbolId, Func),
}

/// `±(a * b ± c * d)`: a sine or cosine of `±x ± y` by the addition theorems, from the sines
/// and cosines of `x` and `y`, evaluated as `(a * b) ± (c * d)`, negated after if `negate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theorem {
    /// The first product's factors.
    pub first: (Name, Name),
    /// Whether the second product is subtracted.
    pub subtract: bool,
    /// The second product's factors.
    pub second: (Name, Name),
    /// Whether the result is negated.
    pub negate: bool,
}

/// One statement of a schedule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    /// `(sin, cos) = sincos(arg)`.
    SinCos {
        /// The argument.
        arg: Id,
        /// The sine.
        sin: Name,
        /// The cosine.
        cos: Name,
    },
    /// `out = sin(arg)`, a sine whose cosine nothing reads.
    Sin {
        /// The argument.
        arg: Id,
        /// The temporary bound.
        out: SymbolId,
    },
    /// `out = cos(arg)`, a cosine whose sine nothing reads.
    Cos {
        /// The argument.
        arg: Id,
        /// The temporary bound.
        out: SymbolId,
    },
    /// `out = ` an addition-theorem value.
    Theorem {
        /// The temporary bound.
        out: SymbolId,
        /// Its value.
        value: Theorem,
    },
    /// `out = expr`, evaluated by [`walk`].
    Let {
        /// The temporary bound.
        out: SymbolId,
        /// Its definition.
        expr: Id,
    },
    /// Output `index` of the program is `expr`, evaluated by [`walk`].
    Output {
        /// The output's position in [`Program::outputs`].
        index: usize,
        /// Its expression.
        expr: Id,
    },
}

impl Step {
    /// The values this step binds, in order (none for an output).
    pub fn binds(&self) -> Vec<Name> {
        match *self {
            Step::SinCos { sin, cos, .. } => vec![sin, cos],
            Step::Sin { out, .. }
            | Step::Cos { out, .. }
            | Step::Theorem { out, .. }
            | Step::Let { out, .. } => vec![Name::Temporary(out)],
            Step::Output { .. } => Vec::new(),
        }
    }
}

/// The order of the temporaries and outputs after the leading calls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    /// The addition-theorem values, then the temporaries in program order, then every output.
    Program,
    /// Output by output: the temporaries the output needs that are not computed yet (each
    /// after everything it reads), then the output.
    Interleaved,
}

/// A program's statements in evaluation order.
#[derive(Debug, Clone)]
pub struct Schedule {
    /// The leading sine/cosine calls, whose arguments read inputs only.
    pub calls: Vec<Step>,
    /// Everything after the calls; every output exactly once, as a [`Step::Output`].
    pub body: Vec<Step>,
    /// The order of [`Self::body`].
    pub order: Order,
}

/// A trigonometric temporary: the sine and/or cosine of one argument.
#[derive(Debug, Clone, Default)]
struct Trig {
    sin: Option<SymbolId>,
    cos: Option<SymbolId>,
    /// Position of its first temporary in the program.
    first: usize,
}

/// `s1 * x + s2 * y` with `s1, s2` in {+1, -1} and `x`, `y` input symbols, if `arg` (or the
/// temporary it names) is such a sum.
fn signed_pair(
    pool: &mut Pool,
    arg: Id,
    definitions: &HashMap<SymbolId, Id>,
) -> Option<[(bool, Id); 2]> {
    let arg = match pool.node(arg) {
        Node::Symbol(s) => *definitions.get(s).unwrap_or(&arg),
        _ => arg,
    };
    let Shape::Sum { pos, neg } = pool.shape(arg) else {
        return None;
    };
    let terms: Vec<(bool, Id)> = pos
        .iter()
        .map(|&t| (false, t))
        .chain(neg.iter().map(|&t| (true, t)))
        .collect();
    let [a, b] = terms.as_slice() else {
        return None;
    };
    let input = |pool: &Pool, t: Id| matches!(pool.node(t), Node::Symbol(s) if pool.symbol(*s).kind != SymbolKind::Temporary);
    (input(pool, a.1) && input(pool, b.1)).then_some([*a, *b])
}

/// The temporaries `id` reads directly (not through other temporaries), as indices into the
/// program's temporaries, sorted.
fn temporaries_read(pool: &Pool, id: Id, index: &HashMap<SymbolId, usize>) -> Vec<usize> {
    let mut found = BTreeSet::new();
    let mut seen = HashSet::new();
    let mut stack = vec![id];
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        match pool.node(id) {
            Node::Symbol(s) => {
                if let Some(&k) = index.get(s) {
                    found.insert(k);
                }
            }
            Node::Rational(_) | Node::Float(_) => {}
            Node::Add(xs) | Node::Mul(xs) => stack.extend(xs.iter().copied()),
            Node::Pow(b, _) | Node::Func(_, b) => stack.push(*b),
        }
    }
    found.into_iter().collect()
}

/// Whether `id` reads no temporary (only inputs and numbers).
fn reads_inputs_only(pool: &Pool, id: Id) -> bool {
    match pool.node(id) {
        Node::Symbol(s) => pool.symbol(*s).kind != SymbolKind::Temporary,
        Node::Rational(_) | Node::Float(_) => true,
        Node::Add(xs) | Node::Mul(xs) => xs.iter().all(|&x| reads_inputs_only(pool, x)),
        Node::Pow(b, _) | Node::Func(_, b) => reads_inputs_only(pool, *b),
    }
}

impl Schedule {
    /// The schedule of `program` in `order`.
    pub fn new(program: &Program, pool: &mut Pool, order: Order) -> Schedule {
        let definitions: HashMap<SymbolId, Id> = program.temporaries.iter().copied().collect();
        // The trigonometric temporaries by argument, in program order.
        let mut trig: HashMap<Id, Trig> = HashMap::new();
        let mut arguments: Vec<Id> = Vec::new();
        for (k, &(t, e)) in program.temporaries.iter().enumerate() {
            if let Node::Func(f @ (Func::Sin | Func::Cos), a) = *pool.node(e) {
                let entry = trig.entry(a).or_insert_with(|| {
                    arguments.push(a);
                    Trig {
                        first: k,
                        ..Trig::default()
                    }
                });
                if f == Func::Sin {
                    entry.sin = Some(t);
                } else {
                    entry.cos = Some(t);
                }
            }
        }
        // Sums of two inputs whose own trigonometric values are computed anyway.
        let mut composed: BTreeMap<usize, (Id, [(bool, Id); 2])> = BTreeMap::new();
        for &a in &arguments {
            if let Some(pair) = signed_pair(pool, a, &definitions) {
                if pair.iter().all(|(_, x)| trig.contains_key(x)) {
                    composed.insert(trig[&a].first, (a, pair));
                }
            }
        }
        let bases: HashSet<Id> = composed
            .values()
            .flat_map(|(_, pair)| pair.iter().map(|&(_, x)| x))
            .collect();
        // Both values of every base angle (a missing one is a companion: `sincos` computes
        // it anyway).
        let mut names: HashMap<Id, (Name, Name)> = HashMap::new();
        let mut done: HashSet<SymbolId> = HashSet::new();
        // 1. Every sine/cosine of an argument that reads inputs only, in program order.
        let mut calls = Vec::new();
        for &a in &arguments {
            if composed.values().any(|(c, _)| *c == a) || !reads_inputs_only(pool, a) {
                continue;
            }
            let t = trig[&a].clone();
            let both = match (t.sin, t.cos) {
                (Some(s), Some(c)) => Some((Name::Temporary(s), Name::Temporary(c))),
                (Some(s), None) if bases.contains(&a) => {
                    Some((Name::Temporary(s), Name::Companion(s, Func::Cos)))
                }
                (None, Some(c)) if bases.contains(&a) => {
                    Some((Name::Companion(c, Func::Sin), Name::Temporary(c)))
                }
                (Some(s), None) => {
                    calls.push(Step::Sin { arg: a, out: s });
                    None
                }
                (None, Some(c)) => {
                    calls.push(Step::Cos { arg: a, out: c });
                    None
                }
                (None, None) => unreachable!("a trig entry has a sine or a cosine"),
            };
            if let Some((sin, cos)) = both {
                calls.push(Step::SinCos { arg: a, sin, cos });
                names.insert(a, (sin, cos));
            }
            done.extend(t.sin.into_iter().chain(t.cos));
        }
        // 2. The sums of two angles, by the addition theorems: here, or (interleaved) each
        //    where it is first needed, like any other temporary (it reads only the calls'
        //    values, which are ready).
        let mut body = Vec::new();
        let mut deferred: HashMap<SymbolId, Step> = HashMap::new();
        for (a, [(neg_x, x), (neg_y, y)]) in composed.values() {
            let t = trig[a].clone();
            // the base angles read inputs only, so step 1 named both their values
            let (sx, cx) = names[x];
            let (sy, cy) = names[y];
            let theorem = |first, subtract, second, negate| Theorem {
                first,
                subtract,
                second,
                negate,
            };
            // sin(-x) = -sin x and cos(-x) = cos x; negation is exact, so each case is
            // the same double as the signed products summed
            let (sin, cos) = match (neg_x, neg_y) {
                (false, false) => (
                    theorem((sx, cy), false, (cx, sy), false),
                    theorem((cx, cy), true, (sx, sy), false),
                ),
                (false, true) => (
                    theorem((sx, cy), true, (cx, sy), false),
                    theorem((cx, cy), false, (sx, sy), false),
                ),
                (true, false) => (
                    theorem((cx, sy), true, (sx, cy), false),
                    theorem((cx, cy), false, (sx, sy), false),
                ),
                (true, true) => (
                    theorem((sx, cy), false, (cx, sy), true),
                    theorem((cx, cy), true, (sx, sy), false),
                ),
            };
            for (out, value) in [(t.sin, sin), (t.cos, cos)] {
                let Some(out) = out else { continue };
                let step = Step::Theorem { out, value };
                if order == Order::Interleaved {
                    // scheduled where the first output that needs it is built (step 3)
                    deferred.insert(out, step);
                } else {
                    body.push(step);
                    done.insert(out);
                }
            }
        }
        // 3. Everything else: in program order, or (interleaved) in the order the outputs
        //    need it, each output right after its last temporary. A sine or cosine of a
        //    computed argument comes where its argument is ready.
        let temporary = |pool: &Pool,
                         t: SymbolId,
                         e: Id,
                         done: &mut HashSet<SymbolId>,
                         body: &mut Vec<Step>| {
            if let Some(&step) = deferred.get(&t) {
                body.push(step);
                done.insert(t);
                return;
            }
            if let Node::Func(Func::Sin | Func::Cos, a) = *pool.node(e) {
                let entry = &trig[&a];
                body.push(match (entry.sin, entry.cos) {
                    (Some(s), Some(c)) => Step::SinCos {
                        arg: a,
                        sin: Name::Temporary(s),
                        cos: Name::Temporary(c),
                    },
                    (Some(_), None) => Step::Sin { arg: a, out: t },
                    _ => Step::Cos { arg: a, out: t },
                });
                done.extend(entry.sin.into_iter().chain(entry.cos));
                return;
            }
            body.push(Step::Let { out: t, expr: e });
            done.insert(t);
        };
        match order {
            Order::Program => {
                for &(t, e) in &program.temporaries {
                    if !done.contains(&t) {
                        temporary(pool, t, e, &mut done, &mut body);
                    }
                }
                for (index, &(_, expr)) in program.outputs.iter().enumerate() {
                    body.push(Step::Output { index, expr });
                }
            }
            Order::Interleaved => {
                let index: HashMap<SymbolId, usize> = program
                    .temporaries
                    .iter()
                    .enumerate()
                    .map(|(k, &(t, _))| (t, k))
                    .collect();
                // the temporaries each temporary reads, in program order
                // (an addition-theorem value reads the calls' values only, not its argument)
                let needs: Vec<Vec<usize>> = program
                    .temporaries
                    .iter()
                    .map(|&(t, e)| {
                        if deferred.contains_key(&t) {
                            Vec::new()
                        } else {
                            temporaries_read(pool, e, &index)
                        }
                    })
                    .collect();
                for (k, &(_, e)) in program.outputs.iter().enumerate() {
                    for root in temporaries_read(pool, e, &index) {
                        // iterative post-order: a temporary after everything it reads
                        let mut stack = vec![root];
                        while let Some(&top) = stack.last() {
                            let (t, e) = program.temporaries[top];
                            if done.contains(&t) {
                                stack.pop();
                                continue;
                            }
                            match needs[top]
                                .iter()
                                .find(|&&d| !done.contains(&program.temporaries[d].0))
                            {
                                Some(&d) => stack.push(d),
                                None => {
                                    stack.pop();
                                    temporary(pool, t, e, &mut done, &mut body);
                                }
                            }
                        }
                    }
                    body.push(Step::Output { index: k, expr: e });
                }
            }
        }
        Schedule { calls, body, order }
    }
}

/// A function of one operand, as the back ends call it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// `f64::sqrt`.
    Sqrt,
    /// `f64::exp`.
    Exp,
    /// `f64::ln`.
    Ln,
    /// `libm::sin`.
    Sin,
    /// `libm::cos`.
    Cos,
}

/// The operations of one expression, as [`walk`] issues them. Each method is one
/// floating-point operation (or none: [`Self::group`], [`Self::one`]); a back end computes or
/// writes exactly that operation on the operands given, so every back end computes the same
/// doubles. `Value` is what a back end makes of a value: tokens, a register.
pub trait Emitter {
    /// A computed value.
    type Value: Clone;
    /// An input symbol of the program.
    fn input(&mut self, pool: &Pool, s: SymbolId) -> Self::Value;
    /// A temporary of the program, bound by an earlier step.
    fn temporary(&mut self, pool: &Pool, s: SymbolId) -> Self::Value;
    /// A numeric literal.
    fn number(&mut self, x: f64) -> Self::Value;
    /// The value of a product without factors, 1.
    fn one(&mut self) -> Self::Value;
    /// `a + b`.
    fn add(&mut self, a: Self::Value, b: Self::Value) -> Self::Value;
    /// `a - b`.
    fn sub(&mut self, a: Self::Value, b: Self::Value) -> Self::Value;
    /// `a * b`.
    fn mul(&mut self, a: Self::Value, b: Self::Value) -> Self::Value;
    /// `a / b`.
    fn div(&mut self, a: Self::Value, b: Self::Value) -> Self::Value;
    /// `-a` (exact).
    fn neg(&mut self, a: Self::Value) -> Self::Value;
    /// A complete sum or product (no operation; Rust parenthesizes it).
    fn group(&mut self, a: Self::Value) -> Self::Value;
    /// `f(a)`.
    fn call(&mut self, f: Call, a: Self::Value) -> Self::Value;
    /// `a.powf(e)`.
    fn powf(&mut self, a: Self::Value, e: f64) -> Self::Value;
    /// `body(s)` with `s = b * b` (Rust binds `s` in a block).
    fn square_in(
        &mut self,
        b: Self::Value,
        body: &mut dyn FnMut(&mut Self, Self::Value) -> Self::Value,
    ) -> Self::Value;
}

/// Issues the operations of `id` with exactly the operations counted by [`super::shape`], in
/// the order that fixes every rounding:
/// - a sum: its positive terms chained with `+` left to right, then `- t` for each negative
///   term; with no positive term, `-(first) - t ...`;
/// - a product: the coefficient first unless it is 1 or only a negation, the numerator's
///   factors chained with `*`, then `/` the denominator's factors chained with `*`; a lone
///   coefficient -1 negates the result;
/// - an integer power by binary exponentiation ([`powi`]);
/// - `sqrt`, `powf`, `exp`, `ln`, `sin`, `cos` as calls.
pub fn walk<E: Emitter>(pool: &mut Pool, id: Id, e: &mut E) -> E::Value {
    match pool.shape(id) {
        Shape::Leaf => match pool.node(id) {
            Node::Symbol(s) => {
                let s = *s;
                if pool.symbol(s).kind == SymbolKind::Temporary {
                    e.temporary(pool, s)
                } else {
                    e.input(pool, s)
                }
            }
            _ => match pool.as_number(id) {
                Some(n) => e.number(n.to_f64()),
                None => unreachable!("leaf shapes are symbols or numbers"),
            },
        },
        Shape::Sum { pos, neg } => {
            if pos.is_empty() {
                let first = walk(pool, neg[0], e);
                let mut acc = e.neg(first);
                for &t in &neg[1..] {
                    let r = walk(pool, t, e);
                    acc = e.sub(acc, r);
                }
                return e.group(acc);
            }
            let mut acc = walk(pool, pos[0], e);
            for &t in &pos[1..] {
                let x = walk(pool, t, e);
                acc = e.add(acc, x);
            }
            for &t in &neg {
                let r = walk(pool, t, e);
                acc = e.sub(acc, r);
            }
            e.group(acc)
        }
        Shape::Product { coeff, num, den } => {
            let negate_only =
                matches!(coeff, Number::Rational(r) if r == Rational::MINUS_ONE) && !num.is_empty();
            let mut numer = None;
            let times = |e: &mut E, acc: Option<E::Value>, x: E::Value| match acc {
                None => Some(x),
                Some(a) => Some(e.mul(a, x)),
            };
            if (!coeff.is_one() && !negate_only) || (num.is_empty() && !den.is_empty()) {
                let c = e.number(coeff.to_f64());
                numer = times(e, numer, c);
            }
            for &f in &num {
                let x = walk(pool, f, e);
                numer = times(e, numer, x);
            }
            let numer = match numer {
                Some(v) => v,
                None => e.one(),
            };
            let body = if den.is_empty() {
                numer
            } else {
                let mut d = None;
                for &f in &den {
                    let x = walk(pool, f, e);
                    d = times(e, d, x);
                }
                let d = match d {
                    Some(v) => v,
                    None => unreachable!("the denominator has a factor"),
                };
                e.div(numer, d)
            };
            if negate_only {
                e.neg(body)
            } else {
                e.group(body)
            }
        }
        Shape::PowI { base, n } => {
            let b = walk(pool, base, e);
            powi(e, b, n)
        }
        Shape::Sqrt(b) => {
            let b = walk(pool, b, e);
            e.call(Call::Sqrt, b)
        }
        Shape::Powf(b, x) => {
            let b = walk(pool, b, e);
            e.powf(b, x)
        }
        Shape::Call(f, a) => {
            let a = walk(pool, a, e);
            let f = match f {
                Func::Sin => Call::Sin,
                Func::Cos => Call::Cos,
                Func::Exp => Call::Exp,
                Func::Ln => Call::Ln,
            };
            e.call(f, a)
        }
    }
}

/// `b^n` by binary exponentiation, spending [`super::powi_cost`]`(n)` multiplications:
/// `b * b`, `(b * b) * b`, and above 3 `s = b * b` raised to `n / 2` (times `b` for odd `n`).
pub fn powi<E: Emitter>(e: &mut E, b: E::Value, n: u32) -> E::Value {
    match n {
        0 => e.one(),
        1 => b,
        2 => {
            let m = e.mul(b.clone(), b);
            e.group(m)
        }
        3 => {
            let m = e.mul(b.clone(), b.clone());
            let m = e.mul(m, b);
            e.group(m)
        }
        _ => {
            let half = e.square_in(b.clone(), &mut |e, s| powi(e, s, n / 2));
            if n.is_multiple_of(2) {
                half
            } else {
                let m = e.mul(half, b);
                e.group(m)
            }
        }
    }
}
